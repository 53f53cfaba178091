// Chapter 06, reference solution. The operations come in the order of Heckbert's minray.c,
// so that the contest's reference picture test1.double.ap comes out to the last digit.
#include "06_minimal_tracer/shading.h"

#include <cmath>

namespace rt {

vec3 reflect(const vec3& d, const vec3& n) { return d - (2 * glm::dot(d, n)) * n; }

std::optional<vec3> refract(const vec3& d, const vec3& n, real eta) {
  // With c = cos(angle in) = -d.n, Snell's law gives cos^2(angle out) = 1 - eta^2 (1 - c^2);
  // below zero there is no angle out: total internal reflection.
  const real c = -glm::dot(d, n);
  const real cos_out_squared = 1 - eta * eta * (1 - c * c);
  if (!(cos_out_squared > 0)) return std::nullopt;
  // The part of d along the surface scales by eta; the part along -n becomes cos(angle out).
  return (eta * c - std::sqrt(cos_out_squared)) * n + eta * d;
}

bool lit(const vec3& point, const vec3& light_centre, std::size_t light,
         const FirstHit& first_hit) {
  const std::optional<std::size_t> hit = first_hit({point, glm::normalize(light_centre - point)});
  return hit && *hit == light;
}

radiance shade(const Surface& surface, const radiance& incoming, const radiance& reflected,
               const radiance& transmitted) {
  const radiance& s = surface.colour;
  return surface.kl * s + surface.kd * (incoming * s) + surface.ks * reflected +
         surface.kt * transmitted;
}

}  // namespace rt
