// Chapter 08, reference solution: the error-bound offset (pbrt-v4's OffsetRayOrigin idea).
#include "08_accuracy_vs_time/spawn.h"

#include <cmath>
#include <limits>

namespace rt::study {

template <class T>
V3<T> offset_ray_origin(const V3<T>& p, const V3<T>& error, const V3<T>& n, const V3<T>& d) {
  // The error box's farthest reach along n: the support function of the box in direction n.
  const T distance = glm::dot(glm::abs(n), error);
  const V3<T> offset = (glm::dot(d, n) > T(0) ? distance : -distance) * n;
  V3<T> origin = p + offset;
  // p + offset is rounded too, possibly back toward the surface: one more step outward.
  for (int i = 0; i < 3; ++i) {
    if (offset[i] > T(0))
      origin[i] = std::nextafter(origin[i], std::numeric_limits<T>::infinity());
    else if (offset[i] < T(0))
      origin[i] = std::nextafter(origin[i], -std::numeric_limits<T>::infinity());
  }
  return origin;
}

template V3<float> offset_ray_origin(const V3<float>&, const V3<float>&, const V3<float>&,
                                     const V3<float>&);
template V3<double> offset_ray_origin(const V3<double>&, const V3<double>&, const V3<double>&,
                                      const V3<double>&);
template V3<long double> offset_ray_origin(const V3<long double>&, const V3<long double>&,
                                           const V3<long double>&, const V3<long double>&);

}  // namespace rt::study
