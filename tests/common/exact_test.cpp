// Error-free transformations and the accurate quantities built on them, against
// double-double references and exactly known values.
#include "rt/exact.h"

#include "rt/double_double.h"
#include "support/rt_test.h"

using namespace rt;

TEST_CASE("two_sum and two_product lose nothing: hi + lo is the exact result", "[common]") {
  const Expansion s = two_sum(1.0, 0x1.0p-60);
  CHECK(s.hi == 1.0);
  CHECK(s.lo == 0x1.0p-60);
  const real a = 1 + 0x1.0p-30, b = 1 - 0x1.0p-30;  // a * b = 1 - 2^-60 exactly
  const Expansion p = two_product(a, b);
  CHECK(p.hi == 1.0);
  CHECK(p.lo == -0x1.0p-60);
  Random rng(0xe4ac7);
  for (int i = 0; i < 10000; ++i) {
    const real x = rng.uniform(-1e10, 1e10), y = rng.uniform(-1e-5, 1e5);
    const Expansion q = two_product(x, y);
    CHECK(q.hi == x * y);
    CHECK(std::abs(q.lo) <= std::abs(q.hi) * 0x1.0p-53);
  }
}

TEST_CASE("the power of a point is accurate where the plain formula cancels", "[common]") {
  // A point 1e-12 outside a sphere of radius 1 around (1e3, -2e3, 5e2), in a general direction.
  const vec3 centre{1e3, -2e3, 5e2};
  const vec3 p = centre + glm::normalize(vec3(1, 2, 3)) * (1 + 1e-12);
  using dd = double_double;
  dd f_squared = 0;
  for (int i = 0; i < 3; ++i) f_squared += (dd(p[i]) - dd(centre[i])) * (dd(p[i]) - dd(centre[i]));
  const real exact = real(f_squared - dd(1));
  const real accurate = power_of_point(p, centre, 1);
  const real plain = glm::dot(p - centre, p - centre) - 1;
  CHECK(std::abs(accurate - exact) <= 4e-16 * std::abs(exact));
  CHECK(std::abs(plain - exact) > 1e-6 * std::abs(exact));  // the plain one really is off
}

TEST_CASE("accurate and adaptive dot products agree with the reference when the terms cancel",
          "[common]") {
  Random rng(0xd072);
  for (int i = 0; i < 5000; ++i) {
    const vec3 a = rng.in_cube(1e3);
    vec3 b = rng.in_cube(1);
    b -= glm::dot(a, b) / glm::dot(a, a) * a;  // nearly perpendicular: a . b cancels
    using dd = double_double;
    const real exact = real(dd(a.x) * dd(b.x) + dd(a.y) * dd(b.y) + dd(a.z) * dd(b.z));
    const real tolerance = 1e-15 * std::abs(exact) + 1e-30 * glm::length(a) * glm::length(b);
    CHECK(std::abs(dot_accurate(a, b) - exact) <= tolerance);
    CHECK(std::abs(dot_adaptive(a, b) - exact) <= 50 * tolerance);
    CHECK(std::abs(dot_minus_accurate(a, b, 0.5) - real(dd(exact) - dd(0.5))) <= 1e-15);
  }
}

TEST_CASE("the adaptive triple product has the exact sign, and is exactly antisymmetric",
          "[common]") {
  // d . (b x c) is exactly 0 when d equals b: every rounding error must be absent.
  Random rng(0x7219);
  for (int i = 0; i < 2000; ++i) {
    const vec3 b = rng.in_cube(1e6), c = rng.in_cube(1e6);
    CHECK(triple_product_adaptive(b, b, c) == 0);
    CHECK(triple_product_adaptive(c, b, c) == 0);
    const vec3 d = rng.in_cube(1);
    CHECK(triple_product_adaptive(d, c, b) == -triple_product_adaptive(d, b, c));
  }
  // A tiny positive value under huge terms: d . (b x c) = 2^-60 for these exact inputs.
  const vec3 b{1, 0, 0}, c{0, 1, 0}, d{1e6, -1e6, 0x1.0p-60};
  CHECK(triple_product_adaptive(d, b, c) == 0x1.0p-60);
}
