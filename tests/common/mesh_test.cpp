#include "rt/mesh.h"

#include "rt/error.h"
#include "support/rt_test.h"

using namespace rt;

namespace {
// Every triangle's (b - a) x (c - a) points away from the given inside point.
bool wound_outward(const Mesh& mesh, const vec3& inside) {
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
    const auto [a, b, c] = mesh.corners(i);
    if (!(glm::dot(glm::cross(b - a, c - a), (a + b + c) / 3.0 - inside) > 0)) return false;
  }
  return true;
}
}  // namespace

TEST_CASE("an icosphere is closed, wound outward, and has 20 * 4^n triangles on the sphere",
          "[common]") {
  for (int n = 0; n <= 3; ++n) {
    const Mesh mesh = icosphere(n, {1, 2, 3}, 2);
    CHECK(mesh.triangles.size() == 20u << (2 * n));
    CHECK(mesh.vertices.size() == 10 * (std::size_t(1) << (2 * n)) + 2);  // Euler: V = F / 2 + 2
    CHECK(is_closed(mesh));
    CHECK(wound_outward(mesh, {1, 2, 3}));
    for (const vec3& v : mesh.vertices) CHECK(std::abs(glm::length(v - vec3(1, 2, 3)) - 2) < 1e-14);
  }
  CHECK_THROWS_AS(icosphere(8), invalid_input);
  CHECK_THROWS_AS(icosphere(1, {0, 0, 0}, 0), invalid_input);
}

TEST_CASE("a box is closed and wound outward; a quad is two triangles sharing a diagonal",
          "[common]") {
  const Mesh b = box({-1, -2, -3}, {1, 2, 3});
  CHECK(b.triangles.size() == 12);
  CHECK(is_closed(b));
  CHECK(wound_outward(b, {0, 0, 0}));
  CHECK(edges(b).size() == 18);
  const Mesh q = quad({0, 0, 0}, {1, 0, 0}, {0, 1, 0});
  CHECK(q.triangles.size() == 2);
  CHECK_FALSE(is_closed(q));
  for (std::size_t i = 0; i < 2; ++i) {
    const auto [p0, p1, p2] = q.corners(i);
    CHECK(glm::cross(p1 - p0, p2 - p0).z > 0);
  }
}
