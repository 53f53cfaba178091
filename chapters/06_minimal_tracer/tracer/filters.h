#pragma once
// filters.h: the course tracer's filters. A filter may only skip work it proves cannot change
// the picture: it answers "certainly no hit" or "ask the chapter's routine", never a hit of
// its own, and its rounding is accounted for (the speed rule of docs/06_minimal_tracer.md).
#include <limits>

#include "02_sphere/sphere.h"

namespace rt {

// True only when the ray certainly has no hit on the sphere with t >= t_min (t_min >= 0): its
// line misses it, or the sphere lies wholly behind, or the ray leaves the surface it starts
// on and its only root ahead is below t_min. A cheap, conservative test for tracers to skip a
// sphere before the careful intersection. It never says "miss" where rt::intersect reports a
// hit with t >= t_min, except for a root within a relative 1e-9 of t_min itself. The
// textbook discriminant b^2 - a c must be negative by more than its rounding error, which is
// below 16 epsilon times the size of its terms; with b = f.d > 0 and c = f.f - r^2 < 0 the
// root ahead is -c / (b + sqrt(b^2 - a c)) <= -c / 2b. About two dozen flops, no division,
// no square root.
inline bool clearly_missed(const Ray& ray, const Sphere& sphere, real t_min = 0) {
  constexpr real k_guard = 16 * std::numeric_limits<real>::epsilon();
  constexpr real k_below = 1 - 1e-9;
  const vec3 f = ray.origin - sphere.centre;
  const vec3& d = ray.direction;
  const real a = glm::dot(d, d), b = glm::dot(f, d), ff = glm::dot(f, f),
             rr = sphere.radius * sphere.radius;
  const real c = ff - rr, c_error = k_guard * (ff + rr);
  if (b * b - a * c < -k_guard * (b * b + a * (ff + rr))) return true;  // the line misses it
  return b > 0 && c - c_error > -2 * b * t_min * k_below;  // behind, or only a root below t_min
}

}  // namespace rt
