// The minimal tracer: Heckbert's 1987 contest tracer, written to be read. Each step names the
// part of the contest's shading formula it computes,
//   C = kd S (AMBIENT + sum_j lit(j) kl_j S_j max(0, N.L)) + ks CS + kt CT + kl S,
// and the arithmetic comes in the order of Heckbert's minray.c, so that test1.double.ap is
// reproduced to the last digit. Spheres are visited from last to first, as there.
#include "06_minimal_tracer/minimal_tracer.h"

#include <cmath>

namespace rt {

std::optional<ContestHit> contest_first_hit(const ContestScene& scene, const vec3& origin,
                                            const vec3& direction) {
  std::optional<ContestHit> nearest;
  real t_nearest = 1e30;  // the contest's "infinitely far"
  for (std::size_t i = scene.spheres.size(); i-- > 0;) {
    const ContestSphere& s = scene.spheres[i];
    // |o + t d - c|^2 = r^2 with |d| = 1: t = b -+ sqrt(b^2 - |c - o|^2 + r^2), b = d.(c - o).
    const vec3 to_centre = s.centre - origin;
    const real b = glm::dot(direction, to_centre);
    const real discriminant = b * b - glm::dot(to_centre, to_centre) + s.radius * s.radius;
    if (!(discriminant > 0)) continue;  // a miss (a tangent counts as one, too)
    const real root = std::sqrt(discriminant);
    const real t =
        b - root > k_contest_tolerance ? b - root : b + root;  // the near root, unless it is behind
    if (t >= k_contest_tolerance && t < t_nearest) {
      t_nearest = t;
      nearest = ContestHit{i, t};
    }
  }
  return nearest;
}

radiance trace_minimal(const ContestScene& scene, int level, const vec3& origin,
                       const vec3& direction, RayCounts& counts) {
  if (level-- == 0) return radiance(0);  // the ray tree is deep enough: black
  const std::optional<ContestHit> hit = contest_first_hit(scene, origin, direction);
  if (!hit) return scene.ambient;  // a miss returns AMBIENT
  const ContestSphere& sphere = scene.spheres[hit->sphere];

  // The hit point, and the normal N facing the ray: outward from outside, inward from inside
  // (eta = n1 / n2: from air into the sphere 1 / ir, from inside out ir).
  const vec3 point = origin + hit->t * direction;
  const vec3 outward = glm::normalize(point - sphere.centre);
  const bool from_outside = glm::dot(direction, outward) < 0;
  const vec3 normal = from_outside ? outward : -outward;
  const real eta = from_outside ? 1 / sphere.ir : sphere.ir;

  // AMBIENT + sum over the lights j of lit(j) kl_j S_j max(0, N.L).
  radiance incoming = scene.ambient;
  const FirstHit first_hit = [&](const Ray& ray) -> std::optional<std::size_t> {
    ++counts.shadow;
    const auto h = contest_first_hit(scene, ray.origin, ray.direction);
    return h ? std::optional<std::size_t>(h->sphere) : std::nullopt;
  };
  for (std::size_t j = scene.spheres.size(); j-- > 0;) {
    const ContestSphere& light = scene.spheres[j];
    const real strength =
        light.kl * glm::dot(normal, glm::normalize(light.centre - point));  // kl_j N.L
    if (strength > 0 && lit(point, light.centre, j, first_hit)) incoming += strength * light.colour;
  }

  // CT: the refracted ray (black under total internal reflection); CS: the reflected ray.
  radiance transmitted(0);
  // A ray is counted when it is intersected with the scene: not at the last level.
  if (const std::optional<vec3> refracted = refract(direction, normal, eta)) {
    counts.refraction += level > 0;
    transmitted = trace_minimal(scene, level, point, *refracted, counts);
  }
  counts.reflection += level > 0;
  const radiance reflected = trace_minimal(scene, level, point, reflect(direction, normal), counts);

  return shade({sphere.colour, sphere.kd, sphere.ks, sphere.kt, sphere.kl}, incoming, reflected,
               transmitted);
}

ContestPicture render_minimal(const ContestScene& scene, RayCounts& counts) {
  ContestPicture picture{scene.size, {}};
  picture.values.reserve(std::size_t(scene.size) * std::size_t(scene.size));
  for (int y = 0; y < scene.size; ++y)
    for (int x = 0; x < scene.size; ++x) {
      ++counts.primary;
      const radiance c =
          trace_minimal(scene, scene.depth, vec3(0),
                        contest_primary_direction(scene.size, scene.aov, x, y), counts);
      picture.values.push_back(255.0 * c);
    }
  return picture;
}

}  // namespace rt
