#pragma once
// plane_cases.h: the hard cases of ray-plane intersection, as seeded sets of rays.
//
// Not an exercise: the tests, the chapter's executable and chapter 08 measure on these same
// sets. Each case carries the reference t from rt::reference_plane_t (double-double).
#include <algorithm>
#include <cstdint>
#include <vector>

#include "03_plane/plane.h"
#include "03_plane/plane_variants.h"
#include "rt/random.h"

namespace rt {

struct PlaneCase {
  Ray ray;
  Plane plane;
  real t = 0;  // reference, rounded to double
};

// Rays that meet a random plane at a grazing angle (n . dir / |n| |dir| between 1e-12 and
// 1e-6), so that the hit is 1e6 to 1e12 ray lengths away; the direction is built to cancel
// in n . dir.
std::vector<PlaneCase> grazing_plane_cases(int count, std::uint64_t seed);

// Origins a relative 1e-15 to 1e-9 of their size off a plane far from the world origin
// (distance 1e3 to 1e6), rays leaving at a steep angle: the hit is right next to the origin.
std::vector<PlaneCase> near_plane_origin_cases(int count, std::uint64_t seed);

// Planes whose normals are 1e-300 to 1e-150 or 1e150 to 1e300 long.
std::vector<PlaneCase> extreme_normal_cases(int count, std::uint64_t seed);

// The largest relative error of t over a set; a miss counts as an error of 1.
template <class Intersect>
real worst_relative_error(const std::vector<PlaneCase>& cases, Intersect&& intersect_under_test) {
  real worst = 0;
  for (const PlaneCase& c : cases) {
    const HitResult hit =
        intersect_under_test(c.ray, c.plane, Interval::closed(-k_infinity, k_infinity));
    worst = std::max(
        worst, hit && std::isfinite(hit->t) ? std::abs(hit->t - c.t) / std::abs(c.t) : real(1));
  }
  return worst;
}

}  // namespace rt
