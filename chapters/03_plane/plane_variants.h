#pragma once
// plane_variants.h: the plain ray-plane division, and the reference.
//
// Not an exercise: what the page and the tests compare the solution with.
//  - plain: t = (d - n.o) / (n.dir) as most books write it, with the interval test written
//    as a rejection (t < min || t > max), the common form that lets a NaN t through. On the
//    scalar T, so that chapter 08 runs it in float too.
//  - reference: the same quotient in rt::double_double, from the same double inputs.
#include <cmath>
#include <optional>

#include "03_plane/plane.h"
#include "rt/double_double.h"

namespace rt {

// The plain quotient on the scalar T, written once: chapter 08 runs it in float and double.
template <class T>
T plain_plane_t(const glm::vec<3, T>& normal, T distance, const glm::vec<3, T>& origin,
                const glm::vec<3, T>& direction) {
  return (distance - glm::dot(normal, origin)) / glm::dot(normal, direction);
}

inline HitResult intersect_plain(const Ray& ray, const Plane& plane, const Interval& interval) {
  const real t = plain_plane_t(plane.normal, plane.distance, ray.origin, ray.direction);
  if (t < interval.min || t > interval.max) return std::nullopt;  // NaN passes this test
  const vec3 n = glm::normalize(plane.normal);
  return Hit{t, ray.origin + t * ray.direction, n, glm::dot(n, ray.direction) < 0};
}

// The reference t, or nullopt where the ray is parallel (also in the plane).
inline std::optional<double_double> reference_plane_t(const Ray& ray, const Plane& plane) {
  using dd = double_double;
  // Scaling the plane by a power of two changes nothing but keeps tiny normals' products
  // out of the subnormal range, where even double-double loses digits.
  const real largest = largest_coordinate(plane.normal);
  const int exponent = largest > 0 ? -std::ilogb(largest) : 0;
  const vec3 n = scale_by_power_of_two(plane.normal, exponent);
  dd approach = 0, offset = -dd(std::ldexp(plane.distance, exponent));
  for (int i = 0; i < 3; ++i) {
    approach += dd(n[i]) * dd(ray.direction[i]);
    offset += dd(n[i]) * dd(ray.origin[i]);
  }
  if (approach == dd(0)) return std::nullopt;
  return -offset / approach;
}

}  // namespace rt
