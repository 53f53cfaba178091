// Not compiled: the checker's own test (tests/common/CMakeLists.txt) expects it to flag
// each line below, one per version-specific name.
#include <catch2/catch_test_macros.hpp>

#include "support/rt_test.h"

TEST_CASE("a fixture") {
  CHECK_THROWS_WITH(throw 1, Catch::Contains("one"));
  CHECK(1.0 == Approx(1.0));
  CHECK_THAT(std::string("a"), ContainsSubstring("a"));
  SKIP("not in Catch2 2");
  CHECK(true);  // Catch::Contains in a comment is fine
}
