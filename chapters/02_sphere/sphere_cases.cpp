#include "02_sphere/sphere_cases.h"

#include <cmath>

namespace rt {

SphereCase reference_case(const Ray& ray, const Sphere& sphere) {
  using dd = double_double;
  const SphereRoots<dd> roots = reference_sphere_roots(ray, sphere);
  // The closest approach, in double-double: |f + t_c d| with t_c = -f.d / d.d.
  dd f[3], d[3];
  for (int i = 0; i < 3; ++i) {
    f[i] = dd(ray.origin[i]) - dd(sphere.centre[i]);
    d[i] = dd(ray.direction[i]);
  }
  const dd t_closest =
      -(f[0] * d[0] + f[1] * d[1] + f[2] * d[2]) / (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  dd l_squared = 0;
  for (int i = 0; i < 3; ++i) l_squared += (f[i] + t_closest * d[i]) * (f[i] + t_closest * d[i]);
  return {ray,
          sphere,
          roots.real_roots,
          real(roots.t_near),
          real(roots.t_far),
          real(sqrt(l_squared) / dd(sphere.radius))};
}

Ray ray_with_impact(const vec3& origin, const Sphere& sphere, real impact, Random& random) {
  const vec3 view = glm::normalize(sphere.centre - origin);
  const vec3 side = glm::normalize(glm::cross(view, random.unit_vector()));
  return {origin, sphere.centre + impact * side - origin};
}

std::vector<SphereCase> far_sphere_cases(real distance, real radius, int count,
                                         std::uint64_t seed) {
  constexpr real k_silhouette_band = 1e-9;
  Random random(seed);
  std::vector<SphereCase> cases;
  while (int(cases.size()) < count) {
    const Sphere sphere{distance * random.unit_vector(), radius};
    const vec3 origin = random.unit_vector() * random.uniform(0, 10);
    const SphereCase c = reference_case(
        ray_with_impact(origin, sphere, random.uniform(0, 1.5) * radius, random), sphere);
    if (std::abs(c.impact - 1) >= k_silhouette_band) cases.push_back(c);
  }
  return cases;
}

std::vector<SphereCase> near_surface_cases(real scale, real hair, int count, std::uint64_t seed) {
  Random random(seed);
  std::vector<SphereCase> cases;
  for (int i = 0; i < count; ++i) {
    const Sphere sphere{random.in_cube(scale), scale * random.uniform(0.5, 2)};
    const vec3 n = random.unit_vector();
    vec3 d = random.unit_vector();
    if (glm::dot(d, n) > -0.2) d = glm::normalize(d - 1.2 * n);  // inward, and not grazing
    cases.push_back(reference_case({sphere.centre + n * (sphere.radius * (1 + hair)), d}, sphere));
  }
  return cases;
}

std::vector<SphereCase> ground_cases(real radius, int count, std::uint64_t seed) {
  Random random(seed);
  std::vector<SphereCase> cases;
  for (int i = 0; i < count; ++i) {
    const Sphere sphere{{0, -radius, 0}, radius};
    const vec3 eye{random.uniform(-1, 1), random.uniform(0.5, 2), random.uniform(-1, 1)};
    vec3 d = random.unit_vector();
    d.y = -std::abs(d.y) - 0.05;  // looking down, at least a little
    cases.push_back(reference_case({eye, d}, sphere));
  }
  return cases;
}

std::vector<SphereCase> grazing_cases(int count, std::uint64_t seed) {
  Random random(seed);
  std::vector<SphereCase> cases;
  for (int i = 0; int(cases.size()) < count; ++i) {
    const Sphere sphere{random.in_cube(5), random.uniform(0.5, 2)};
    const vec3 origin =
        sphere.centre + random.uniform(1e4, 1e5) * sphere.radius * random.unit_vector();
    const real offset = (i % 2 ? 1 : -1) * std::pow(10.0, random.uniform(-10, -7));
    const SphereCase c = reference_case(
        ray_with_impact(origin, sphere, sphere.radius * (1 + offset), random), sphere);
    if (std::abs(c.impact - 1) >=
        16 * k_epsilon * glm::length(origin - sphere.centre) / sphere.radius)
      cases.push_back(c);
  }
  return cases;
}

}  // namespace rt
