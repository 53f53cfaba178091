#include "07_more_primitives/primitive_cases.h"

#include <algorithm>
#include <cmath>

#include "rt/basis.h"
#include "rt/random.h"

namespace rt {

std::vector<AimedRay> rays_at_torus(const Torus& torus, const vec3& eye, int count,
                                    std::uint64_t seed) {
  Random random(seed);
  const Basis b = orthonormal_basis(unit_vector_of(torus.axis));
  const real R = torus.major_radius, r = torus.minor_radius;
  std::vector<AimedRay> rays;
  while (int(rays.size()) < count) {
    const real around = random.uniform(0, 2 * k_pi), tube = random.uniform(0, 2 * k_pi);
    const vec3 radial = std::cos(around) * b.tangent + std::sin(around) * b.bitangent;
    const vec3 aim =
        torus.centre + (R + r * std::cos(tube)) * radial + r * std::sin(tube) * b.normal;
    const vec3 outward = std::cos(tube) * radial + std::sin(tube) * b.normal;
    const vec3 to_aim = aim - eye;
    const real distance = glm::length(to_aim);
    // Only points the eye sees from outside the tube: from behind the surface the ray would
    // be aimed through the tube's wall first, which is not the case being measured.
    if (!(glm::dot(to_aim, outward) < 0)) continue;
    rays.push_back({{eye, to_aim / distance}, distance});
  }
  return rays;
}

std::vector<TorusCase> torus_cases() {
  const Torus ring{{0, 0, 0}, {0, 0, 1}, 1, 0.25};
  const Torus thin{{0, 0, 0}, {0, 0, 1}, 1, 1e-3};
  const Torus tilted{{2, -1, 3}, {1, 2, 2}, 1, 0.25};
  return {
      {"ring R = 1, r = 0.25, eye at distance 5", ring, {0, -4, 3}},
      {"tilted, off-centre, eye at distance 6", tilted, {2, -7, 4}},
      {"thin: r / R = 1e-3, eye at distance 5", thin, {0, -4, 3}},
      {"edge-on from distance 1e3", ring, {0, -1e3, 0.1}},
      {"edge-on from distance 1e4", ring, {0, -1e4, 0.1}},
      {"edge-on from distance 1e5", ring, {0, -1e5, 0.1}},
      {"thin, edge-on from distance 1e3", thin, {0, -1e3, 1e-4}},
  };
}

TorusScore score(const TorusCase& c, TorusIntersect method, int count, std::uint64_t seed) {
  TorusScore s;
  std::vector<real> distances;
  for (const AimedRay& a : rays_at_torus(c.torus, c.eye, count, seed)) {
    ++s.rays;
    const HitResult hit = method(a.ray, c.torus, Interval::in_front());
    // A hit beyond the aim point (by more than its rounding) skipped the surface there.
    const real beyond = 1e-9 * (a.t_aim + c.torus.major_radius);
    if (!hit || hit->t > a.t_aim + beyond) {
      ++s.wrong;
      continue;
    }
    distances.push_back(std::abs(distance_to_surface(hit->point, c.torus)) / c.torus.minor_radius);
  }
  if (!distances.empty()) {
    std::sort(distances.begin(), distances.end());
    s.median_distance = distances[distances.size() / 2];
    s.max_distance = distances.back();
  }
  return s;
}

}  // namespace rt
