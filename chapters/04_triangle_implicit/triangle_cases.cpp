#include "04_triangle_implicit/triangle_cases.h"

#include <algorithm>
#include <cmath>

#include "03_plane/plane_variants.h"

namespace rt {

std::vector<Ray> seam_rays(const Mesh& mesh, const vec3& inside, int points_per_edge,
                           std::uint64_t seed) {
  Random random(seed);
  real size = 0;
  for (const vec3& v : mesh.vertices) size = std::max(size, glm::length(v - inside));
  const auto from_near_inside = [&](const vec3& target) {
    const vec3 origin = inside + random.in_cube(1e-3 * size);
    return Ray{origin, target - origin};
  };
  std::vector<Ray> rays;
  for (const vec3& v : mesh.vertices) rays.push_back(from_near_inside(v));
  for (const auto& [i, j] : edges(mesh))
    for (int k = 0; k < points_per_edge; ++k) {
      const real s = random.uniform(0, 1);
      rays.push_back(from_near_inside((1 - s) * mesh.vertices[i] + s * mesh.vertices[j]));
    }
  return rays;
}

std::vector<TriangleProbe> scaled_triangle_probes(real size, real distance, int count,
                                                  std::uint64_t seed) {
  Random random(seed);
  std::vector<TriangleProbe> probes;
  for (int i = 0; i < count; ++i) {
    const vec3 base = distance * random.unit_vector();
    const Triangle t{base, base + size * random.unit_vector(), base + size * random.unit_vector()};
    const vec3 n = glm::cross(t.b - t.a, t.c - t.a);
    if (glm::length(n) < 0.1 * size * size) continue;  // too thin a draw
    const real beta = random.uniform(0.05, 0.9), gamma = random.uniform(0.05, 0.95 - beta);
    const bool inside = i % 2 == 0;
    const real b = inside ? beta : -beta, g = inside ? gamma : 1.2;
    const vec3 target = (1 - b - g) * t.a + b * t.b + g * t.c;
    const vec3 origin = target + 3 * size * glm::normalize(n) + 0.5 * size * random.unit_vector();
    probes.push_back({{origin, target - origin}, t, inside});
  }
  return probes;
}

std::optional<ReferenceTriangleHit> reference_triangle_hit(const Ray& ray,
                                                           const Triangle& triangle) {
  using dd = double_double;
  struct V {
    dd x, y, z;
  };
  const auto sub = [](const vec3& p, const vec3& q) {
    return V{dd(p.x) - dd(q.x), dd(p.y) - dd(q.y), dd(p.z) - dd(q.z)};
  };
  const auto cross = [](const V& p, const V& q) {
    return V{p.y * q.z - p.z * q.y, p.z * q.x - p.x * q.z, p.x * q.y - p.y * q.x};
  };
  const auto dot = [](const V& p, const V& q) { return p.x * q.x + p.y * q.y + p.z * q.z; };
  const V d{dd(ray.direction.x), dd(ray.direction.y), dd(ray.direction.z)};
  const V a = sub(triangle.a, ray.origin), b = sub(triangle.b, ray.origin),
          c = sub(triangle.c, ray.origin);
  const V n = cross(sub(triangle.b, triangle.a), sub(triangle.c, triangle.a));
  const dd approach = dot(n, d);
  if (approach == dd(0)) return std::nullopt;
  const dd wa = dot(d, cross(b, c)), wb = dot(d, cross(c, a)), wc = dot(d, cross(a, b));
  const dd sum = wa + wb + wc;
  return ReferenceTriangleHit{dot(n, a) / approach, wa / sum, wb / sum, wc / sum};
}

HitResult intersect_implicit_textbook(const Ray& ray, const Triangle& triangle,
                                      const Interval& interval) {
  const vec3 area_normal = glm::cross(triangle.b - triangle.a, triangle.c - triangle.a);
  const vec3 n = glm::normalize(area_normal);
  HitResult hit = intersect_plain(ray, Plane{n, glm::dot(n, triangle.a)}, interval);
  if (!hit) return std::nullopt;
  const vec3 m = glm::abs(n);
  const int axis = m.x >= m.y && m.x >= m.z ? 0 : (m.y >= m.z ? 1 : 2);
  const auto project = [axis](const vec3& v) { return vec2(v[(axis + 1) % 3], v[(axis + 2) % 3]); };
  const vec2 p = project(hit->point), a = project(triangle.a), b = project(triangle.b),
             c = project(triangle.c);
  const auto edge = [](const vec2& from, const vec2& to, const vec2& q) {
    return (to.x - from.x) * (q.y - from.y) - (to.y - from.y) * (q.x - from.x);
  };
  const real area = edge(a, b, c);
  const real e0 = edge(a, b, p) * area, e1 = edge(b, c, p) * area, e2 = edge(c, a, p) * area;
  if (e0 < 0 || e1 < 0 || e2 < 0) return std::nullopt;
  hit->barycentric = {edge(b, c, p) / area, edge(c, a, p) / area, edge(a, b, p) / area};
  return hit;
}

}  // namespace rt
