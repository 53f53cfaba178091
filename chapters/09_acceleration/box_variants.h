#pragma once
// box_variants.h: the naive slab test, and the reference.
//
// Not an exercise: what the page, the measurement and the tests compare the solution with.
//  - naive: the slab test as most books write it, with 1 / d per axis and min / max, and no
//    enlargement: rounded t_enter and t_exit are compared as they come, so a ray that grazes
//    an edge can come out with t_enter > t_exit and miss a box it touches. Its d = 0 case is
//    the same as the solution's, so that the two differ in the rounding only.
//  - reference: the same span in rt::double_double, from the same double inputs: each end
//    (b - o) / d with b - o exact (two_sum) and a relative error below 1e-30, far below any
//    double's rounding, so "the ray touches the box" is decided right for the tests' rays.
#include <cmath>
#include <cstdint>
#include <optional>
#include <vector>

#include "09_acceleration/box.h"
#include "rt/double_double.h"
#include "rt/random.h"

namespace rt {

std::optional<BoxSpan> intersect_naive(const Ray& ray, const Box& box, const Interval& interval);

// `count` rays from eye (jittered by up to eye_jitter per axis) aimed at points on the box's
// edges: in real numbers each touches the box; with the origin and direction rounded about
// half of them touch it and half pass a hair beside it, and both are what a BVH meets when a
// ray grazes the box of a mesh. Seeded: the same rays on every machine.
std::vector<Ray> rays_at_box_edges(const Box& box, const vec3& eye, real eye_jitter, int count,
                                   std::uint64_t seed);

struct ReferenceSpan {
  double_double t_enter, t_exit;
};

// The span of the contract (clipped to the interval's ends as closed ends) in double-double,
// each axis's ends moved outward by slack |t| (0: the exact span); nullopt for a miss and for
// input the contract calls a miss.
inline std::optional<ReferenceSpan> reference_box_span(const Ray& ray, const Box& box,
                                                       const Interval& interval, real slack = 0) {
  using dd = double_double;
  if (!is_finite(ray.origin) || !is_finite(ray.direction) || !is_finite(box.lo) ||
      !is_finite(box.hi) || std::isnan(interval.min) || std::isnan(interval.max))
    return std::nullopt;
  dd t_enter = interval.min, t_exit = interval.max;
  for (int axis = 0; axis < 3; ++axis) {
    const real o = ray.origin[axis], d = ray.direction[axis];
    const real lo = box.lo[axis], hi = box.hi[axis];
    if (!(lo <= hi)) return std::nullopt;
    if (d == 0) {
      if (o < lo || o > hi) return std::nullopt;
      continue;
    }
    const dd t_lo = dd(two_sum(lo, -o)) / dd(d), t_hi = dd(two_sum(hi, -o)) / dd(d);
    dd t_near = d > 0 ? t_lo : t_hi, t_far = d > 0 ? t_hi : t_lo;
    if (slack > 0 && std::isfinite(t_near.hi())) t_near -= abs(t_near) * slack;
    if (slack > 0 && std::isfinite(t_far.hi())) t_far += abs(t_far) * slack;
    if (t_enter < t_near) t_enter = t_near;
    if (t_far < t_exit) t_exit = t_far;
  }
  if (!(t_enter <= t_exit)) return std::nullopt;
  return ReferenceSpan{t_enter, t_exit};
}

}  // namespace rt
