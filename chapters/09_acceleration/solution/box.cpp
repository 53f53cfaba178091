// Chapter 09, reference solution: the rounding-safe slab test.
#include "09_acceleration/box.h"

#include <cmath>

namespace rt {
namespace {
// gamma(n) = n u / (1 - n u), u = k_epsilon / 2: the bound on the relative error of n rounded
// operations in a row (Higham, "Accuracy and Stability of Numerical Algorithms", 3.1).
constexpr real gamma(int n) {
  const real u = k_epsilon / 2;
  return n * u / (1 - n * u);
}
// Each end t = (b - o) * (1 / d) is three roundings (the difference, the reciprocal, the
// product) from its exact value: relatively at most gamma(3) off, and the exact value at most
// gamma(3) / (1 - gamma(3)) |t| from the computed one. 2 gamma(3) is a little more than that,
// the bound pbrt-v4 uses for its far end.
constexpr real k_slab_slack = 2 * gamma(3);
}  // namespace

std::optional<BoxSpan> intersect(const Ray& ray, const Box& box, const Interval& interval) {
  if (!is_finite(ray.origin) || !is_finite(ray.direction) || !is_finite(box.lo) ||
      !is_finite(box.hi) || std::isnan(interval.min) || std::isnan(interval.max))
    return std::nullopt;
  real t_enter = -k_infinity, t_exit = k_infinity;
  for (int axis = 0; axis < 3; ++axis) {
    const real o = ray.origin[axis], d = ray.direction[axis];
    const real lo = box.lo[axis], hi = box.hi[axis];
    if (!(lo <= hi)) return std::nullopt;
    // +0 and -0 alike: parallel to the slab, inside it for every t or for none. Decided here,
    // because (lo - o) * (1 / d) is 0 * inf = NaN for an origin in a face's plane.
    if (d == 0) {
      if (o < lo || o > hi) return std::nullopt;
      continue;
    }
    const real inverse = 1 / d;
    // The ray enters the slab through its near face: lo for d > 0, hi for d < 0.
    const real t_near = ((d > 0 ? lo : hi) - o) * inverse;
    const real t_far = ((d > 0 ? hi : lo) - o) * inverse;
    t_enter = std::max(t_enter, t_near);
    t_exit = std::min(t_exit, t_far);
  }
  // Outward by the bound on their rounding errors, so that a grazing ray is never missed.
  t_enter -= k_slab_slack * std::abs(t_enter);
  t_exit += k_slab_slack * std::abs(t_exit);
  const BoxSpan span{std::max(t_enter, interval.min), std::min(t_exit, interval.max)};
  if (!(span.t_enter <= span.t_exit)) return std::nullopt;
  return span;
}

}  // namespace rt
