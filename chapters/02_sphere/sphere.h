#pragma once
// Chapter 02: ray-sphere intersection (docs/02_sphere.md).
//
// The sphere's implicit form |x - c| - r = 0 with the ray x = o + t d inserted gives a
// quadratic in t: a t^2 + b t + c = 0 with a = d.d, b = 2 f.d, c = f.f - r^2 and f = o - c
// (the textbook form), or a t^2 + 2 b' t + c = 0 with b' = f.d (the half-b form the solution
// uses). This header is the contract of the chapter's exercise; exercise/sphere.cpp is where
// you write it, solution/sphere.cpp the reference.
#include "rt/hit.h"
#include "rt/interval.h"
#include "rt/ray.h"
#include "rt/real.h"  // k_max_coordinate (1e150), the largest coordinate the course reads

namespace rt {

struct Sphere {
  vec3 centre{0, 0, 0};
  real radius = 1;
};

// --- Exercise: the nearest hit ----------------------------------------------------------
// The intersection of ray with sphere with the smallest t among those inside interval (ends
// open or closed as interval says), or std::nullopt on a miss. For an interval that starts
// at 0 or later, as a tracer's does, that is the hit nearest to the ray's origin; an
// interval below 0 (closed(-10, 0)) asks for the roots behind the origin, and gets them. A
// shortcut that answers "miss" early must not change any answer (an origin outside moving
// away from the centre, b' = f.d > 0, misses only when interval.min >= 0), and when the
// problem is solved scaled, the interval is tested on the world's t, not on t'.
//  - A hit has the point on the surface, the outward unit normal, and front_face = true
//    when the ray enters the sphere there (false when it leaves: a ray that starts inside
//    hits the far side from within).
//  - In double, not only on paper: the normal has unit length to within rounding (the tests
//    allow |n| - 1 up to 4 epsilon), and the point lies on the sphere to within the rounding
//    of coordinates of size |centre| + r + |origin| (64 of their ulps). (p - c) / r with
//    p = o + t d is unit only on paper: p carries the rounding error of |o| and |t d|, and
//    |n| is off 1 by that error / r. Compute n = normalize(f + t d) and the point
//    centre + r n (docs/02_sphere.md, "The normal and front_face").
//  - A ray tangent to the sphere hits it once, as its near root (front_face = true). That
//    includes q = 0 (b' = 0 and D' = 0: the origin on the surface to within rounding, the ray
//    along the tangent plane), where the other root c / q is infinite or NaN: take t2 = t1.
//  - The whole range of double: the direction may have any length and the sphere any size,
//    as long as the sum of the absolute coordinates of origin, direction and centre and the
//    radius stays below k_max_coordinate (a direction 1e-300 long and a radius of 1e-300
//    are valid; so are a direction 1e140 long and a radius of 1e140). Products such as
//    |d|^2 r^2 leave double's range long before a coordinate does: scale by powers of two
//    (docs/02_sphere.md, "(d) The whole range of double"). Only t is scaled back; the point
//    is c + r n with the world's c and r, and c' near the surface is power_of_point(o, c, r,
//    -m) = c 4^-m for the scene scaled by 2^-m.
//  - Degenerate input is a miss, never a NaN: a radius that is not a positive finite number,
//    NaN or infinite components, a zero direction, coordinates beyond k_max_coordinate, and
//    a hit whose t is beyond the largest double (1.8e308, a direction far too short for the
//    distance), whatever the interval (Interval::closed(0, infinity) contains infinity).
HitResult intersect(const Ray& ray, const Sphere& sphere, const Interval& interval);

}  // namespace rt
