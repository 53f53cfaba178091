// The build's floating-point promises, checked on the machine that runs the tests.
#include <cfloat>
#include <cmath>

#include "rt/real.h"
#include "support/rt_test.h"

namespace {
// volatile keeps the compiler from folding the expression at compile time.
volatile double a_value = 1.0 + 0x1.0p-27;
volatile double c_value = -(1.0 + 0x1.0p-26);
}  // namespace

TEST_CASE("a * b + c is rounded twice: the compiler does not fuse it into an FMA", "[common]") {
  const double a = a_value, c = c_value;
  // a*a = 1 + 2^-26 + 2^-54 exactly; rounded to double the 2^-54 is lost, so a*a + c is 0.
  // A fused multiply-add keeps it and returns 2^-54. -ffp-contract=off forbids the fusion.
  const double written = a * a + c;
  INFO("a * a + c = " << written << "; a fused multiply-add gives " << std::fma(a, a, c));
  INFO("hint: build with -ffp-contract=off (cmake/RtFlags.cmake)");
  CHECK(written == 0.0);
  CHECK(std::fma(a, a, c) == 0x1.0p-54);
}

TEST_CASE("real is IEEE double with NaN and infinity, evaluated in double", "[common]") {
  STATIC_REQUIRE(std::is_same_v<rt::real, double>);
  STATIC_REQUIRE(std::numeric_limits<rt::real>::is_iec559);
  STATIC_REQUIRE(FLT_EVAL_METHOD == 0);
  const volatile double zero = 0.0;
  CHECK(std::isnan(zero / zero));
  CHECK(std::isinf(1.0 / zero));
}
