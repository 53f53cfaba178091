#pragma once
// rt_test.h: what every test file includes, and the only place that names a Catch2 header
// or a Catch2 API that differs between Catch2 2 (Debian 12) and Catch2 3 (most other
// systems): tests use the macros (TEST_CASE, CHECK, INFO, ...) and the matchers below.
// The check "common: tests reach Catch2 only through rt_test.h" (cmake/check_catch2_api.cmake)
// fails when a test names Catch::, Approx or a version's own header or matcher directly.
#if RT_CATCH2_MAJOR >= 3
#include <catch2/catch_all.hpp>
#else
#include <catch2/catch.hpp>
#endif

#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "rt/random.h"
#include "rt/real.h"

namespace Catch {
template <>
struct StringMaker<rt::vec3> {
  static std::string convert(const rt::vec3& v);
};
}  // namespace Catch

namespace rt::test {

// --- Matchers, for CHECK_THAT and CHECK_THROWS_WITH ------------------------------------
// Catch2 2 spells them Catch::Contains, Catch::StartsWith, ...; Catch2 3
// Catch::Matchers::ContainsSubstring, StartsWith, ... in other headers.
#if RT_CATCH2_MAJOR >= 3
inline auto contains(const std::string& text) { return Catch::Matchers::ContainsSubstring(text); }
inline auto starts_with(const std::string& text) { return Catch::Matchers::StartsWith(text); }
inline auto ends_with(const std::string& text) { return Catch::Matchers::EndsWith(text); }
inline auto matches_regex(const std::string& regex) { return Catch::Matchers::Matches(regex); }
#else
inline auto contains(const std::string& text) { return Catch::Contains(text); }
inline auto starts_with(const std::string& text) { return Catch::StartsWith(text); }
inline auto ends_with(const std::string& text) { return Catch::EndsWith(text); }
inline auto matches_regex(const std::string& regex) { return Catch::Matches(regex); }
#endif

using rt::Random;  // fixed seeds: rt/random.h

// The chapter whose tests this executable holds ("05"), from RT_TEST_CHAPTER (set by
// rt_chapter_tests); empty for the tests of common/.
std::string& test_chapter();
bool set_test_chapter(const char* chapter);
#ifdef RT_TEST_CHAPTER
inline const bool k_test_chapter_known = set_test_chapter(RT_TEST_CHAPTER);
#endif

// Numbers in full precision, so that a case can be pasted back: %.17g.
std::string str(const vec3& v);
std::string num(real x);

// How far a is from b, relative to b's size (absolute where |b| < 1); infinite for NaN, so
// that a NaN answer is always the worst case.
real relative_distance(real a, real b);
real relative_distance(const vec3& a, const vec3& b);

// --- Diagnosis: which typical mistake explains a wrong answer ---------------------------
// A check that fails prints what was asked, what came back, and one hint. The hint comes
// from comparing the answer with small models of the exercise's typical mistakes, each
// evaluated on the same input: the first model that reproduces the answer names the
// mistake. When none does, the fallback says which property fails and where to read.
//
//   const std::string why = rt::test::diagnose(
//       [&](const Model& m) { return same(m.answer(), got); },          // does it reproduce?
//       {{"the pixel's corner", corner_model, "hint: use the pixel's centre, x + 0.5 ..."}, ...},
//       "hint: the ray must pass through the pixel's centre; see docs/01_rays.md#...");
template <class Answer>
struct Mistake {
  const char* name;                // "the textbook discriminant"
  std::function<Answer()> answer;  // what code with that mistake returns on this input
  std::string hint;                // "hint: ..." in the page's notation, with where to read
};

template <class Answer, class Reproduces>
std::string diagnose(Reproduces&& reproduces, const std::vector<Mistake<Answer>>& mistakes,
                     const std::string& otherwise) {
  for (const Mistake<Answer>& m : mistakes)
    if (reproduces(m.answer())) return m.hint;
  return otherwise;
}

// When no model reproduces a wrong answer, how it relates to the right one, in words, for
// the hint ("your t is exactly -1 times the right one: a sign"). Tried in this order:
//  - NaN, infinite, or exactly 0 where the right value is not;
//  - right to only about 7 significant digits (float has 24 bits): float somewhere;
//  - exactly k times the right value, k in -1, 2, 1/2, -2, -1/2, 4, 1/4, 1/pi, pi/180 ...;
//  - vectors: parallel to the right one with another length (a missing normalize), the
//    right one with two components swapped, or with one component's sign flipped.
// `what` names the value in the page's notation ("t", "the normal n"). Empty when none
// applies: then the caller's fallback says which property fails.
std::string looks_like(real got, real expected, const std::string& what);
std::string looks_like(const vec3& got, const vec3& expected, const std::string& what);

// A quantity of the input that a wrong answer may carry as a factor: {"|d|", 2.5}.
struct Quantity {
  std::string name;
  real value;
};
// As above, but first: is the answer the right one times or divided by one of `inputs`, or
// by its square ("your t (3.75) is the right one times |d| = 2.5: |d| is in it once too
// often, or divided out once too few")? A test whose direction has length 2 would otherwise
// hear "a factor 2": name the input lengths, and choose them unlike 2, 4 or 1/2.
std::string looks_like(real got, real expected, const std::string& what,
                       const std::vector<Quantity>& inputs);
std::string looks_like(const vec3& got, const vec3& expected, const std::string& what,
                       const std::vector<Quantity>& inputs);

// One check, one message: fails the test case (and goes on) with `message()` when !ok. The
// message is built only for a failing check. RT_EXPECT(ok, [&] { return ...; }) reports the
// test's own line; rt::test::expect the same from a function of the tests' own.
// The message's lines are broken at spaces to k_message_width (unbroken_lines), so that
// Catch2, which breaks longer lines also after '.', '-', ':' and '/', never cuts a number to
// paste back or a link to a page.
inline constexpr std::size_t k_message_width = 110;  // within Catch2's console width, 120
std::string unbroken_lines(const std::string& message);
template <class Message>
void expect(bool ok, Message&& message) {
  if (!ok)
    FAIL_CHECK(unbroken_lines(message()));
  else
    SUCCEED("");
}
#define RT_EXPECT(ok, ...)                                   \
  do {                                                       \
    if (!(ok))                                               \
      FAIL_CHECK(rt::test::unbroken_lines((__VA_ARGS__)())); \
    else                                                     \
      SUCCEED("");                                           \
  } while (false)

// --- Many cases, one message ------------------------------------------------------------
// A property checked over many cases fails once: how many cases fail, and the worst one in
// full, with its hint. record() keeps the case with the largest `badness`.
class Failures {
 public:
  explicit Failures(std::string property) : property_(std::move(property)) {}
  // One case; `describe` is called only for a failing case that is the worst so far, and
  // returns what was asked, what came back and the hint of the mistake it shows.
  template <class Describe>
  void record(bool ok, real badness, Describe&& describe) {
    ++cases_;
    if (ok) return;
    ++failed_;
    if (failed_ == 1 || badness > worst_badness_) {
      worst_badness_ = badness;
      worst_ = describe();
    }
  }
  bool none() const { return failed_ == 0; }
  int failed() const { return failed_; }
  // "<property>: 37 of 2000 cases fail; the worst:\n<its description>"
  std::string report() const;

 private:
  std::string property_;
  int cases_ = 0, failed_ = 0;
  real worst_badness_ = 0;
  std::string worst_;
};

}  // namespace rt::test
