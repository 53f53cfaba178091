#pragma once
// Chapter 07: the torus (docs/07_more_primitives.md#the-torus). Not an exercise.
//
// In the torus's own frame (centre at the origin, axis z) the lecture's implicit equation is
//   (R - sqrt(x^2 + y^2))^2 + z^2 = r^2,
// a tube of radius r around a circle of radius R. Squared twice it becomes
//   (|p|^2 + R^2 - r^2)^2 = 4 R^2 (x^2 + y^2),
// and the ray p = o + t d turns it into a quartic in t.
#include "07_more_primitives/quartic.h"
#include "rt/hit.h"
#include "rt/interval.h"
#include "rt/ray.h"

namespace rt {

// The thinnest tube this solver resolves, as r / R. Inside the tube the quartic dips only to
// about -4 R^2 r^2 below zero, while its value carries a rounding error of about 1e-15 R^4
// (Horner's bound on coefficients of size R^4): below r / R = 3e-7 the dip drowns in it, and
// rays beside the tube were taken for grazes (19 false hits in 400 rays at 1e-7). A tube
// thinner than 1e-6 R is treated as degenerate; the scene reader refuses it with its line.
inline constexpr real k_min_tube_ratio = 1e-6;

struct Torus {
  vec3 centre{0, 0, 0};
  vec3 axis{0, 0, 1};        // need not be unit length
  real major_radius = 1;     // R: from the centre to the middle of the tube
  real minor_radius = 0.25;  // r: of the tube, k_min_tube_ratio R <= r < R (a ring with a hole)
};

// The nearest hit of ray with torus whose t lies inside interval, or std::nullopt. The normal
// is the outward unit normal; front_face = true when the ray arrives from outside the tube.
// A ray that grazes the tube (a double root) hits it once. Degenerate input (radii not
// positive and finite, r >= R, r < k_min_tube_ratio R, a zero axis or direction, NaN or
// infinite components) is a miss. The whole range of double: a torus of any size (radii and
// coordinates from 1e-290 to k_max_coordinate, 1e150, sphere.h) and a direction of any length,
// with t a finite double: the solver scales lengths and the direction by powers of two and
// forms t, the point and the normal from the scaled problem.
//
// How it keeps its digits (the page shows the closed form losing them): the ray is moved to
// the torus's frame and its origin slid along it to the point nearest the centre, where the
// quartic's coefficients are of the torus's size, whatever the distance of the eye; the
// roots are then isolated with polynomial_roots_in() inside the bounding sphere's chord and
// polished by Newton steps on the unsquared distance to the tube.
HitResult intersect(const Ray& ray, const Torus& torus, const Interval& interval);

// The same hit by the textbook route: the quartic's coefficients from the ray as given, its
// roots by Ferrari's closed form. For the page and the tests, which show what it loses.
HitResult intersect_closed_form(const Ray& ray, const Torus& torus, const Interval& interval);

// The distance from point to the torus's surface (negative inside the tube), computed in a
// way that loses no digits: for the tests' "the hit point lies on the surface".
real distance_to_surface(const vec3& point, const Torus& torus);

}  // namespace rt
