#include "07_more_primitives/cone.h"

#include <cmath>

#include "07_more_primitives/quadric.h"

namespace rt {

HitResult intersect(const Ray& ray, const Cone& cone, const Interval& interval) {
  if (!(cone.radius > 0) || !std::isfinite(cone.radius) || !is_finite(cone.apex) ||
      !is_finite(cone.base))
    return std::nullopt;
  // Not |base - apex| > 0, which underflows for a cone 1e-170 tall (quadric_of scales it).
  if (!(largest_coordinate(cone.base - cone.apex) > 0)) return std::nullopt;
  return intersect(ray, quadric_of(cone), interval);  // rho^2 = k^2 z^2: a quadric of revolution
}

}  // namespace rt
