#include "rt/basis.h"

#include "support/rt_test.h"

using namespace rt;

TEST_CASE("the orthonormal basis around any unit vector is orthonormal and right-handed",
          "[common]") {
  Random rng(0xba515);
  std::vector<vec3> normals = {{0, 0, 1}, {0, 0, -1}, {1, 0, 0}, {0, -1, 0}, {0, 1e-300, -1}};
  for (int i = 0; i < 1000; ++i) normals.push_back(rng.unit_vector());
  for (const vec3& n : normals) {
    const Basis b = orthonormal_basis(n);
    CHECK(std::abs(glm::length(b.tangent) - 1) < 1e-14);
    CHECK(std::abs(glm::length(b.bitangent) - 1) < 1e-14);
    CHECK(std::abs(glm::dot(b.tangent, b.bitangent)) < 1e-14);
    CHECK(std::abs(glm::dot(b.tangent, n)) < 1e-14);
    CHECK(glm::length(glm::cross(b.tangent, b.bitangent) - n) < 1e-14);
  }
}

TEST_CASE("unit_vector_of survives tiny and huge vectors and refuses zero and NaN", "[common]") {
  for (real scale : {1e-310, 1e-200, 1.0, 1e200, 1e307}) {
    const vec3 u = unit_vector_of(vec3(3, -4, 0) * scale);
    CHECK(std::abs(u.x - 0.6) < 1e-15);
    CHECK(std::abs(u.y + 0.8) < 1e-15);
  }
  CHECK(std::isnan(unit_vector_of({0, 0, 0}).x));
  CHECK(std::isnan(unit_vector_of({std::nan(""), 1, 0}).x));
  CHECK(std::isnan(unit_vector_of({k_infinity, 1, 0}).x));
}
