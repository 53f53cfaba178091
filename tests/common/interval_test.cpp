#include "rt/interval.h"

#include "support/rt_test.h"

using namespace rt;

TEST_CASE("a closed interval contains its ends, an open one does not", "[common]") {
  CHECK(Interval::closed(1, 2).contains(1));
  CHECK(Interval::closed(1, 2).contains(2));
  CHECK_FALSE(Interval::open(1, 2).contains(1));
  CHECK_FALSE(Interval::open(1, 2).contains(2));
  CHECK(Interval::open(1, 2).contains(1.5));
  CHECK_FALSE(Interval::open_closed(1, 2).contains(1));
  CHECK(Interval::open_closed(1, 2).contains(2));
  CHECK(Interval::closed_open(1, 2).contains(1));
  CHECK_FALSE(Interval::closed_open(1, 2).contains(2));
}

TEST_CASE("in front of the ray means t > 0, up to infinity but not at it", "[common]") {
  const Interval front = Interval::in_front();
  CHECK_FALSE(front.contains(0));
  CHECK_FALSE(front.contains(-0.0));
  CHECK(front.contains(std::numeric_limits<real>::denorm_min()));
  CHECK(front.contains(1e300));
  CHECK_FALSE(front.contains(k_infinity));
  CHECK_FALSE(front.contains(-1));
}

TEST_CASE("NaN is in no interval", "[common]") {
  const real nan = std::nan("");
  CHECK_FALSE(Interval::closed(-k_infinity, k_infinity).contains(nan));
  CHECK_FALSE(Interval::in_front().contains(nan));
  CHECK(Interval::closed(nan, 1).is_empty());
}

TEST_CASE("an interval is empty when nothing fits between its ends", "[common]") {
  CHECK(Interval::closed(2, 1).is_empty());
  CHECK(Interval::open(1, 1).is_empty());
  CHECK(Interval::open_closed(1, 1).is_empty());
  CHECK_FALSE(Interval::closed(1, 1).is_empty());
  CHECK_FALSE(Interval::in_front().is_empty());
}

TEST_CASE("up_to keeps the lower end and closes the new upper end", "[common]") {
  const Interval i = Interval::in_front().up_to(5);
  CHECK(i.contains(5));
  CHECK_FALSE(i.contains(5.000001));
  CHECK_FALSE(i.contains(0));
}
