// search.h: the nearest hit among a list of objects, ties to the smaller id, and the first
// blocker of a shadow ray.
#include "rt/search.h"

#include <limits>
#include <vector>

#include "support/rt_test.h"

using namespace rt;

namespace {

// Objects that are hit at given t (NaN: missed), each answering only inside the interval it
// is asked with, as every rt::intersect does; it also records the intervals it was asked.
struct Objects {
  std::vector<real> t;
  std::vector<Interval> asked;
  HitResult operator()(std::size_t id, const Interval& interval) {
    asked.push_back(interval);
    if (!interval.contains(t[id])) return std::nullopt;
    return Hit{t[id], {}, {0, 0, 1}, true, {}};
  }
};

struct Candidate {
  float t;
};

constexpr real k_miss = std::numeric_limits<real>::quiet_NaN();  // in no interval

}  // namespace

TEST_CASE("the nearest hit is the one with the smallest t, whatever the order of the list",
          "[common]") {
  for (const std::vector<real>& t : {std::vector<real>{3.5, 1.25, k_miss, 2.0},
                                     {k_miss, 2.0, 1.25, 3.5},
                                     {1.25, k_miss, 3.5, 2.0}}) {
    Objects objects{t, {}};
    const std::optional<NearestHit> found = nearest(t.size(), Interval::in_front(), objects);
    RT_EXPECT(found && found->hit.t == 1.25 && t[found->id] == 1.25, [&] {
      return "expected the hit at t = 1.25, got " +
             (found ? "t = " + test::num(found->hit.t) : std::string("none"));
    });
  }
}

TEST_CASE("each object is asked only for hits no farther than the nearest so far", "[common]") {
  Objects objects{{4.0, 2.0, 3.0, 2.0}, {}};
  const std::optional<NearestHit> found = nearest(4, Interval::open(0.5, 10), objects);
  REQUIRE(objects.asked.size() == 4);
  RT_EXPECT(objects.asked[0].max == 10 && objects.asked[1].max == 4 && objects.asked[2].max == 2 &&
                objects.asked[3].max == 2,
            [&] { return "the interval's end must follow the nearest hit: 10, 4, 2, 2"; });
  RT_EXPECT(objects.asked[3].max_end == End::closed, [] {
    return "the narrowed interval must be closed at the nearest t, so that a tie can still be "
           "found";
  });
  RT_EXPECT(objects.asked[0].min == 0.5 && objects.asked[3].min == 0.5,
            [] { return "the interval's start must stay"; });
  RT_EXPECT(found && found->id == 1,
            [&] { return "two hits at t = 2 (ids 1 and 3): expected id 1"; });
}

TEST_CASE("two objects hit at the same t: the smaller id wins, in whichever order they are offered",
          "[common]") {
  // A BVH visits objects out of order; the answer must not depend on it.
  for (const std::vector<std::size_t>& order :
       {std::vector<std::size_t>{2, 5, 7}, {7, 5, 2}, {5, 7, 2}, {5, 2, 7}}) {
    NearestSoFar<Candidate> search;
    for (std::size_t id : order) search.offer(Candidate{0.75f}, id);
    RT_EXPECT(search.best() && search.best()->id == 2, [&] {
      return "offered ids " + std::to_string(order[0]) + ", " + std::to_string(order[1]) + ", " +
             std::to_string(order[2]) + " at the same t: expected id 2, got " +
             std::to_string(search.best() ? search.best()->id : 99);
    });
  }
  NearestSoFar<Candidate> search;
  search.offer(Candidate{0.75f}, 2);
  RT_EXPECT(search.offer(Candidate{0.5f}, 9) && search.best()->id == 9,
            [] { return "a nearer hit wins whatever its id"; });
  RT_EXPECT(!search.offer(std::optional<Candidate>(), 0) && search.best()->id == 9,
            [] { return "a miss changes nothing"; });
}

TEST_CASE("nothing hit: no nearest hit and no blocker", "[common]") {
  Objects objects{{k_miss, -1.0, 20.0}, {}};
  CHECK_FALSE(nearest(3, Interval::open(0, 10), objects).has_value());
  const auto is_hit = [&](std::size_t id, const Interval& interval) {
    return objects(id, interval).has_value();
  };
  CHECK_FALSE(first_blocker(3, Interval::open(0, 10), is_hit).has_value());
  CHECK_FALSE(nearest(0, Interval::in_front(), objects).has_value());
}

TEST_CASE("a shadow ray stops at the first object that blocks it, by id, and asks no further",
          "[common]") {
  Objects objects{{k_miss, 0.9, 0.2, 0.5}, {}};
  const auto is_hit = [&](std::size_t id, const Interval& interval) {
    return objects(id, interval).has_value();
  };
  const std::optional<std::size_t> blocker = first_blocker(4, Interval::open(0, 1), is_hit);
  RT_EXPECT(blocker == std::optional<std::size_t>(1),
            [] { return "expected object 1, the first with a hit in (0, 1)"; });
  RT_EXPECT(objects.asked.size() == 2, [&] {
    return "asked " + std::to_string(objects.asked.size()) + " objects; expected 2";
  });
}
