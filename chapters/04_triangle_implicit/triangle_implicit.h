#pragma once
// Chapter 04: ray-triangle intersection, the implicit way (docs/04_triangle_implicit.md).
//
// The lecture's first method: the triangle's supporting plane (chapter 03), then whether the
// point on it is inside, decided in 2D after dropping the normal's dominant axis. This header
// is the contract of the chapter's four exercises; exercise/triangle_implicit.cpp is where
// you write them, solution/triangle_implicit.cpp the reference.
#include "03_plane/plane.h"
#include "rt/hit.h"
#include "rt/interval.h"
#include "rt/ray.h"

namespace rt {

// Corners a, b, c; the front is the side that sees them counter-clockwise, the side that
// (b - a) x (c - a) points to.
struct Triangle {
  vec3 a, b, c;
};

// --- Exercise 1: the supporting plane ------------------------------------------------------
// The plane the triangle lies in: the unit normal n = (b - a) x (c - a) / |(b - a) x (c - a)|
// and the distance d = n . a. A degenerate triangle (two corners equal, or all three on one
// line) has no plane: its normal is (0, 0, 0), which chapter 03's intersect reports as a miss.
// Any size: the cross product is about |edge|^2, 0 for edges of 1e-170 and infinite for
// edges of 1e160; scale both edges by the same power of two first (docs/04_triangle_implicit.md,
// "The whole range of double"). A tiny triangle is not a degenerate one.
Plane supporting_plane(const Triangle& triangle);

// --- Exercise 2: the projection ------------------------------------------------------------
// The axis (0 = x, 1 = y, 2 = z) along which |normal| is largest; the first one on a tie.
// Dropping it projects the triangle onto the coordinate plane where it looks largest.
int dominant_axis(const vec3& normal);

// The point without its coordinate `axis`: (p[(axis + 1) % 3], p[(axis + 2) % 3]).
vec2 drop_axis(const vec3& point, int axis);

// --- Exercise 3: inside, in 2D ---------------------------------------------------------------
// True when p lies inside the triangle (a, b, c) or outside it by at most `margin` (a distance,
// >= 0) from its edges' lines, each edge function compared with -margin * |edge| (it is the
// edge's length times the distance); a point on an edge (edge function exactly 0) is inside. The
// answer does not depend on the winding (a, b, c or a, c, b). A degenerate triangle (zero area)
// contains nothing. The edge functions are products of two coordinate differences: for differences
// below about 1e-150 they underflow (the triangle looks degenerate), so exercise 4 scales the 2D
// points and the margin by a power of two before it calls this (exact: the answer does not change).
bool inside_triangle_2d(const vec2& p, const vec2& a, const vec2& b, const vec2& c, real margin);

// --- Exercise 4: the hit -----------------------------------------------------------------------
// How far outside its edges a hit point may be and still count, in units of its own rounding
// error. Each triangle computes the point from its own plane, so two neighbours compute two
// slightly different points for a ray through their shared edge; an exact inside test would
// let some such rays slip through both (a leak). The margin passed to inside_triangle_2d is
//   k_seam_margin_ulps * epsilon * (M + |p|) * (1 + 1 / |cos angle|)
// with M the largest corner coordinate, |p| the largest coordinate of the point, epsilon
// 2^-52 (double's, std::numeric_limits<real>::epsilon()) and angle the one between the ray and
// the normal, |cos angle| = |n . dir| / |dir| for a direction of any length: the plane's and
// the point's rounding error, and how much a grazing ray stretches the plane's error along
// itself. The tests check this margin itself (a point 0.4 margins outside an edge hits, one 3
// margins outside misses), from the front and the back.
inline constexpr real k_seam_margin_ulps = 32;

namespace implicit {

// The ray's hit on the triangle if its t lies in interval, else std::nullopt: chapter 03's
// intersection with the supporting plane, then the 2D inside test in the projection that
// drops the dominant axis. The hit has the plane's unit normal n (also on a back-face hit: it
// is not turned towards the ray), front_face = the ray comes from the front (n . dir < 0), and
// the barycentric weights of a, b, c in this order, (E_bc(p), E_ca(p), E_ab(p)) / E_ab(c) with
// the 2D edge functions of exercise 3 (they sum to 1). Degenerate triangles, rays lying in
// the triangle's plane or parallel to it, NaN and infinity give a miss, never a NaN.
// The whole range of double: a triangle of any size anywhere, with coordinates below
// k_max_coordinate (1e150, chapter 02) and edges and distances no shorter than the smallest
// normal double (2.2e-308; below it the numbers themselves have fewer digits, and so has the
// answer), and a direction of any length that is not zero (1e-300 and 1e140 alike; its
// components below k_max_coordinate too). Products of two edges and a direction's squared length
// leave double's range long before a coordinate does: scale by powers of two (exact; see
// docs/04_triangle_implicit.md, "The whole range of double"). A hit whose t is beyond the
// largest double is a miss.
HitResult intersect(const Ray& ray, const Triangle& triangle, const Interval& interval);

}  // namespace implicit
}  // namespace rt
