#pragma once
// Chapter 03: ray-plane intersection (docs/03_plane.md).
//
// A plane is every point x with n . x = d. This header is the contract of the chapter's two
// exercises; exercise/plane.cpp is where you write them, solution/plane.cpp the reference.
#include "rt/hit.h"
#include "rt/interval.h"
#include "rt/ray.h"

namespace rt {

// The lecture's second form: a normal n and a distance d, the plane n . x = d. The normal
// need not be unit length; when it is, |d| is the plane's distance from the world origin.
// (n, d) and (s n, s d) are the same plane for any s > 0, and the side n points to is the
// plane's front.
struct Plane {
  vec3 normal{0, 1, 0};
  real distance = 0;
};

// --- Exercise 1: from a point and a normal ---------------------------------------------
// The lecture's first form, a normal n and a point p on the plane, n . (x - p) = 0, written
// in the second form: the same normal, unchanged (not normalized), and d = n . p (not -n . p,
// and not n . p / |n|: that is the plane's distance from the origin only for a unit n).
Plane plane_through(const vec3& point, const vec3& normal);

// --- Exercise 2: the hit ------------------------------------------------------------------
// The intersection of ray with plane if its t lies inside interval, else std::nullopt.
//  - t = (d - n . o) / (n . dir) counts lengths of the ray's direction as given; a hit counts
//    only if interval.contains(t) (its open and closed ends as it says), with this t, also
//    when the direction was scaled (not t' of dir' = dir 2^-k).
//  - A hit has t, the point o + t dir, the plane's unit normal n / |n| (the side n points to,
//    whichever side the ray comes from) and front_face = (n . dir < 0): true when the ray
//    arrives on that side (also for a hit behind the origin, t < 0, whose origin is on the
//    other side).
//  - A ray parallel to the plane (n . dir == 0 exactly; no epsilon: a grazing ray is a hit far
//    away) misses it, also one that lies in the plane (0 / 0).
//  - The whole range of double: the normal and the direction may have any length (1e-300
//    and 1e300 alike; scale them by powers of two, docs/03_plane.md "Tiny and huge normals
//    and directions"), coordinates up to 1e150 as everywhere in the course. A t beyond the
//    largest double is a miss, and so is a finite t whose point o + t dir is not finite (a
//    grazing ray with a long direction): every output of a hit is finite.
//  - Degenerate input is a miss, never a NaN: a zero or non-finite normal, a non-finite
//    distance, NaN or infinite ray components, a zero direction. A distance of 0 is not
//    degenerate: n . x = 0 is a plane through the origin, hit like any other.
HitResult intersect(const Ray& ray, const Plane& plane, const Interval& interval);

}  // namespace rt
