#pragma once
// Chapter 07: the finite cylinder, the lecture's exercise (docs/07_more_primitives.md).
//
// A cylinder is every point whose distance from the axis segment base-top is radius, between
// the two planes through base and top perpendicular to the axis; with caps, also the two
// discs of that radius in those planes. The side is chapter 02's problem in the plane
// perpendicular to the axis (a circle is a sphere seen along the axis), the caps are chapter
// 03's planes: the solution calls both. exercise/cylinder.cpp is where you write it.
#include "07_more_primitives/rim.h"  // within_ends, within_disc: the rim allowance k_rim_ulps
#include "rt/hit.h"
#include "rt/interval.h"
#include "rt/ray.h"

namespace rt {

struct Cylinder {
  vec3 base{0, 0, 0};  // the centre of one end
  vec3 top{0, 0, 1};   // the centre of the other end: any direction, not only z
  real radius = 1;
  bool capped = true;  // false: an open tube, seen from inside through its ends
};

// --- Exercise: the nearest hit ----------------------------------------------------------
// The intersection of ray with cylinder with the smallest t among those inside interval, or
// std::nullopt on a miss (for an interval from 0 on: the hit nearest to the ray's origin).
// With u = (top - base) / h, h = |top - base|, f = origin - base and s(t) = f.u + t d.u
// (docs/07_more_primitives.md#the-contract):
//  - The nearest of the side's hit and the two caps' hits: search each cap only up to the
//    best hit so far. The interval's open ends exclude, its closed ends include. t counts
//    lengths of the direction as given (point = origin + t direction; do not normalize it).
//  - The side is |f_across + t d_across| = r (r itself, not r^2) where 0 <= s(t) <= h: the
//    near root when it passes that test, else the far one (through an open end or a cap's
//    plane the ray may meet the far wall). A tangent ray is a hit, entering. rim.h's
//    within_ends(s, 0, h, reach) is that test with the rim allowance.
//  - On the side the point is base + r n + s(t) u and the normal n the unit vector from the
//    axis to the point: perpendicular to the axis (to a few eps, also for a cylinder a
//    billion times longer than wide), outward. A cap is the disc |f_across + t d_across|^2
//    <= r^2 in its end's plane (rim.h's within_disc, with the allowance); there the point is
//    origin + t direction and the normal the axis direction, outward: -u at base, +u at top.
//  - front_face = true when the ray arrives from outside (direction . normal < 0); false from
//    inside and at the far wall of an open tube (the normal still outward).
//  - A ray along the axis hits only the caps (an open tube: nothing, never a NaN); a ray
//    aimed at a rim hits (side or cap), never slips through; from inside the nearest wall is
//    hit from within. Hit or miss is right for a thin tube far from the origin (r = 1e-7 at
//    1e8): solve the circle about 0, not base + f_across about base.
//  - The whole range of double, as for chapter 02's sphere: any size and any direction length,
//    with coordinates (of origin, direction, base and top) and radius each below
//    k_max_coordinate (1e150, sphere.h) and a t that is a finite double (a cylinder 1e-300
//    small and a direction 1e149 long are valid). |top - base|^2 and r^2 leave double's range
//    long before a coordinate does, and the projected ray's coordinates may sum to more than
//    chapter 02 takes: scale by powers of two
//    (docs/07_more_primitives.md#the-whole-range-of-double).
//  - Degenerate input is a miss, never a NaN: a radius that is not a positive finite number,
//    base == top, NaN or infinite components, a zero direction.
HitResult intersect(const Ray& ray, const Cylinder& cylinder, const Interval& interval);

}  // namespace rt
