#pragma once
// Chapter 07: quadrics of revolution, the rest of the lecture's list: the cone, the paraboloid
// and the hyperboloid (docs/07_more_primitives.md#quadrics-of-revolution). Not an exercise.
//
// Around an axis through `origin` with unit direction u, a point at height z = (x - origin) . u
// and distance rho from the axis is on the surface when
//   rho^2 = a z^2 + b z + c,   z_min <= z <= z_max,
// with the discs at z_min and z_max (where their radius is not 0) as caps. The cylinder is
// a = b = 0 (chapter 07's exercise solves it with chapters 02 and 03 instead), the cone
// a = k^2, the paraboloid b > 0, the hyperboloid of one sheet a > 0 with c > 0. Inserting the
// ray gives a quadratic in t, solved as for the sphere: the discriminant by Kahan's difference
// of products, the roots by the stable q-form.
#include "07_more_primitives/cone.h"
#include "rt/hit.h"
#include "rt/interval.h"
#include "rt/ray.h"

namespace rt {

struct Quadric {
  vec3 origin{0, 0, 0};
  vec3 axis{0, 0, 1};  // need not be unit length
  real a = 0, b = 0, c = 1;
  real z_min = 0, z_max = 1;
  bool capped = true;
};

// A paraboloid with its vertex at `vertex`, opening toward top_centre, where its radius is
// top_radius: rho^2 = (top_radius^2 / height) z for 0 <= z <= height.
Quadric paraboloid(const vec3& vertex, const vec3& top_centre, real top_radius, bool capped);

// A hyperboloid of one sheet with its waist (radius waist_radius) at centre and its two ends
// (radius end_radius > waist_radius) at centre -+ (end - centre). c = waist_radius^2: a waist
// below k_min_length makes it subnormal (see intersect).
Quadric hyperboloid(const vec3& centre, const vec3& end, real waist_radius, real end_radius,
                    bool capped);

// The cone as a quadric: apex at z = 0, rho^2 = k^2 z^2 up to the base at z = height.
Quadric quadric_of(const Cone& cone);

// The nearest hit whose t lies in interval, or std::nullopt. The normal is the outward unit
// normal (the gradient's direction; where the gradient is 0, as at a cone's apex, -u);
// front_face = true when the ray arrives from outside. Degenerate input (a zero or non-finite
// axis, non-finite coefficients, z_min > z_max, NaN or infinite rays, a zero direction) is a miss.
//
// The whole range of double: a direction of any length and a quadric of any size, with
// coordinates, heights and radii up to k_max_coordinate (1e150, sphere.h) and a t that is a
// finite double; the problem is solved scaled by powers of two where products of lengths
// would leave double's range (docs/07_more_primitives.md#the-whole-range-of-double). One floor:
// c is stored as an area, so a hyperboloid's waist radius must be at least k_min_length
// (1e-150, real.h), where c = w^2 is still a normal double; the builders keep every other
// coefficient in range at any size.
HitResult intersect(const Ray& ray, const Quadric& quadric, const Interval& interval);

}  // namespace rt
