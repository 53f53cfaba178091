// Chapter 03, reference solution: the guarded ray-plane intersection.
#include "03_plane/plane.h"

#include <cmath>

#include "rt/basis.h"
#include "rt/exact.h"

namespace rt {
namespace {
// Normals and directions with components in this range are used as they are: products with
// each other and with coordinates up to 1e150 stay far from overflow, and rt::two_product's
// error terms from underflow.
constexpr real k_min_unscaled = 1e-100;
constexpr real k_max_unscaled = 1e100;
}  // namespace

Plane plane_through(const vec3& point, const vec3& normal) {
  return {normal, dot_accurate(normal, point)};
}

HitResult intersect(const Ray& ray, const Plane& plane, const Interval& interval) {
  if (!is_finite(ray.origin) || !is_finite(ray.direction) || !is_finite(plane.normal) ||
      !std::isfinite(plane.distance))
    return std::nullopt;
  // A tiny or huge normal is scaled by a power of two (exact) to about 1 long, so that the
  // products below neither underflow nor overflow; (s n, s d) is the same plane.
  const real largest = largest_coordinate(plane.normal);
  if (!(largest > 0)) return std::nullopt;
  const bool in_range = largest > k_min_unscaled && largest < k_max_unscaled;
  const int exponent = in_range ? 0 : -std::ilogb(largest);
  const vec3 n = in_range ? plane.normal : scale_by_power_of_two(plane.normal, exponent);
  const real d = in_range ? plane.distance : std::ldexp(plane.distance, exponent);
  // The same for a tiny or huge direction: with dir' = dir 2^-k the ray o + t' dir' is the
  // same, and t = t' 2^-k exactly. (Else n . dir underflows for |n| |dir| below 1e-300.)
  const real steep = largest_coordinate(ray.direction);
  if (!(steep > 0)) return std::nullopt;
  const bool direction_in_range = steep > k_min_unscaled && steep < k_max_unscaled;
  const int k = direction_in_range ? 0 : std::ilogb(steep);
  const vec3 dir = direction_in_range ? ray.direction : scale_by_power_of_two(ray.direction, -k);

  // n . (o + t dir) = d  gives  t = (d - n . o) / (n . dir).
  // Both dot products cancel in the hard cases: n . o - d when the origin is near the plane,
  // n . dir when the ray grazes it. Where they do, they are computed as if in twice the
  // precision (the adaptive versions check, and pay only then).
  const real approach = dot_adaptive(n, dir);
  // Parallel (0 in the denominator), or lying in the plane (0 / 0): no single hit point.
  if (approach == 0) return std::nullopt;
  const real t_solved = -dot_minus_adaptive(n, ray.origin, d) / approach;
  const real t = direction_in_range ? t_solved : std::ldexp(t_solved, -k);
  if (!interval.contains(t) || !std::isfinite(t)) return std::nullopt;

  Hit hit{t, ray.origin + t_solved * dir, unit_vector_of(n), approach < 0};
  if (!is_finite(hit.point) || !is_finite(hit.normal)) return std::nullopt;
  return hit;
}

}  // namespace rt
