#pragma once
// sphere_cases.h: the hard cases of ray-sphere intersection, as seeded sets of rays.
//
// Not an exercise: the tests, the chapter's executable (which prints the numbers that
// docs/02_sphere.md quotes) and chapter 08 all measure on these same sets. Each set comes
// with the reference answer from rt::reference_sphere_roots (double-double).
#include <algorithm>
#include <cstdint>
#include <vector>

#include "02_sphere/sphere.h"
#include "02_sphere/sphere_variants.h"
#include "rt/random.h"

namespace rt {

struct SphereCase {
  Ray ray;
  Sphere sphere;
  bool hit = false;  // reference: does the line meet the sphere
  real t_near = 0;   // reference roots, rounded to double
  real t_far = 0;
  real impact = 0;  // reference distance of the centre from the line, over the radius
};

// The reference for one ray and sphere.
SphereCase reference_case(const Ray& ray, const Sphere& sphere);

// A ray from origin that passes the sphere's centre at distance `impact` (a random side).
Ray ray_with_impact(const vec3& origin, const Sphere& sphere, real impact, Random& random);

// --- The sets -------------------------------------------------------------------------------
// A sphere of `radius` at `distance` from the world origin, rays from near the origin with
// impacts spread over [0, 1.5] radii. Rays closer than 1e-9 radii to the silhouette are left
// out: there the answer hangs on the last bits of the input, for any method.
std::vector<SphereCase> far_sphere_cases(real distance, real radius, int count, std::uint64_t seed);

// Origins at relative height `hair` above the surface (0: on it, as rounded), rays inward.
std::vector<SphereCase> near_surface_cases(real scale, real hair, int count, std::uint64_t seed);

// A sphere of `radius` under the eye as the ground, the eye 0.5 to 2 above it, looking down.
std::vector<SphereCase> ground_cases(real radius, int count, std::uint64_t seed);

// Rays from 1e4 to 1e5 radii away that pass within a relative 1e-10 to 1e-7 of the
// silhouette, inside and outside. Rays closer to it than 16 ulps of |o - centre| are left
// out: the closest-approach vector itself is only that accurate in double.
std::vector<SphereCase> grazing_cases(int count, std::uint64_t seed);

// --- What is measured on them -------------------------------------------------------------
// How many rays get the wrong hit/miss answer (t > 0 counts as a hit).
template <class Intersect>
int wrong_decisions(const std::vector<SphereCase>& cases, Intersect&& intersect_under_test) {
  int wrong = 0;
  for (const SphereCase& c : cases) {
    const bool expected = c.hit && (c.t_near > 0 || c.t_far > 0);
    wrong += intersect_under_test(c.ray, c.sphere, Interval::in_front()).has_value() != expected;
  }
  return wrong;
}

// The largest relative error of t against the near (or far) reference root, over all t;
// a missed root counts as an error of 1.
template <class Intersect>
real worst_relative_error(const std::vector<SphereCase>& cases, bool far_root,
                          Intersect&& intersect_under_test) {
  real worst = 0;
  for (const SphereCase& c : cases) {
    const real expected = far_root ? c.t_far : c.t_near;
    const Interval interval = far_root
                                  ? Interval::open(c.t_near + (c.t_far - c.t_near) / 2, k_infinity)
                                  : Interval::closed(-k_infinity, k_infinity);
    const HitResult hit = intersect_under_test(c.ray, c.sphere, interval);
    worst = std::max(worst, hit ? std::abs(hit->t - expected) / std::abs(expected) : real(1));
  }
  return worst;
}

}  // namespace rt
