#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <limits>
#include <string_view>
#include <utility>

#if RT_CATCH2_MAIN_HERE
#define CATCH_CONFIG_MAIN  // Catch2 2's main and reporters, at the tests' console width
#endif
#include "rt/cli.h"
#include "rt/todo.h"
#include "support/rt_test.h"

// An unfinished exercise: one line on standard output exactly as thrown, which
// rt_progress (tools/progress.cpp) reads, and the test ends there. (ctest runs one test case per
// process; a test that checks 2000 rays would otherwise print the same NOT IMPLEMENTED 2000 times.)
// A test of chapter 05 that stops at chapter 04's exercise says it waits for it.
CATCH_TRANSLATE_EXCEPTION(const rt::not_implemented& e) {
  std::cout << "[rt-progress] " << e.what() << "\n";
  const std::string& chapter = rt::test::test_chapter();
  if (!chapter.empty() && chapter != e.chapter())
    std::cout << "waiting: this chapter " << chapter << " test uses chapter " << e.chapter()
              << "'s exercise, and runs once that is written\n";
  std::cout << std::flush;
  std::_Exit(rt::k_exit_not_implemented);
}

namespace rt::test {

std::string& test_chapter() {
  static std::string chapter;
  return chapter;
}

bool set_test_chapter(const char* chapter) {
  test_chapter() = chapter;
  return true;
}

std::string str(const vec3& v) {
  char buffer[128];
  std::snprintf(buffer, sizeof buffer, "(%.17g, %.17g, %.17g)", v.x, v.y, v.z);
  return buffer;
}

std::string unbroken_lines(const std::string& message) {
  std::string out;
  std::size_t start = 0;
  while (start <= message.size()) {
    std::size_t end = message.find('\n', start);
    if (end == std::string::npos) end = message.size();
    std::string_view line(message.data() + start, end - start);
    while (line.size() > k_message_width) {
      const std::size_t cut = line.rfind(' ', k_message_width);
      if (cut == std::string_view::npos || cut == 0) break;  // one long word: left whole
      out.append(line.substr(0, cut)).push_back('\n');
      line.remove_prefix(cut + 1);
    }
    out.append(line);
    if (end == message.size()) break;
    out.push_back('\n');
    start = end + 1;
  }
  return out;
}

std::string num(real x) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.17g", x);
  return buffer;
}

real relative_distance(real a, real b) {
  const real d = std::abs(a - b) / std::max(real(1), std::abs(b));
  return std::isnan(d) ? k_infinity : d;
}

real relative_distance(const vec3& a, const vec3& b) {
  const real d = glm::length(a - b) / std::max(real(1), glm::length(b));
  return std::isnan(d) ? k_infinity : d;
}

namespace {

// The factors a slip of sign, of a 2 or of units makes: the right value times one of them.
struct Factor {
  real k;
  const char* says;
};
const Factor k_slip_factors[] = {
    {-1, "exactly -1 times the right one: a sign is reversed"},
    {2, "exactly 2 times the right one: a factor 2 too many (or a 1/2 missing)"},
    {0.5, "exactly 1/2 of the right one: a factor 2 missing (or a 1/2 too many)"},
    {-2, "exactly -2 times the right one: a sign and a factor 2"},
    {-0.5, "exactly -1/2 of the right one: a sign and a factor 2"},
    {4, "exactly 4 times the right one: a factor 4 (2 squared?) too many"},
    {0.25, "exactly 1/4 of the right one: a factor 4 (2 squared?) missing"},
    {k_pi / 180, "the right one times pi/180: degrees converted to radians once too often"},
    {180 / k_pi, "the right one times 180/pi: radians where degrees were meant"},
};

// Float keeps 24 bits: a value computed through one is off by about 6e-8 relative, far more
// than the few ulps of double arithmetic and far less than a wrong formula.
constexpr real k_float_like_low = 1e-10, k_float_like_high = 1e-5;
// A factor counts when the answer equals k times the right value to this relative distance.
constexpr real k_factor_match = 1e-9;

// What a value right to about 7 digits says: a float holds every value that was stored in
// one; a value a float cannot hold came from a float step inside, or from a constant written
// with too few digits.
std::string float_cause(bool float_holds_it) {
  return float_holds_it
             ? "computed in float somewhere; rt::real is double"
             : "computed in float somewhere, or with a constant written with too few digits "
               "(3.14159 for pi); rt::real is double, k_pi has all of its digits";
}

// A relative distance in float's band: beyond double's rounding, within float's.
bool in_float_band(real relative) {
  return relative > k_float_like_low && relative < k_float_like_high;
}

bool float_like(real got, real expected) {
  return in_float_band(std::abs(got - expected) /
                       std::max(std::abs(expected), std::numeric_limits<real>::min()));
}

}  // namespace

std::string looks_like(real got, real expected, const std::string& what) {
  const std::string yours = "your " + what + " (" + num(got) + ") is ";
  if (std::isnan(got) && !std::isnan(expected))
    return yours + "NaN: a 0/0, inf - inf or sqrt of a negative number";
  if (std::isinf(got) && std::isfinite(expected))
    return yours + "infinite: a division by 0 or an overflow";
  if (got == 0 && expected != 0) return yours + "0: a term or a whole step left out";
  if (!std::isfinite(got) || !std::isfinite(expected) || expected == 0) return "";
  for (const Factor& f : k_slip_factors)
    if (std::abs(got - f.k * expected) <= k_factor_match * std::abs(expected))
      return yours + f.says;
  if (float_like(got, expected))
    return yours + "right to only about 7 digits (the right one is " + num(expected) +
           "): " + float_cause(real(float(got)) == got);
  return "";
}

std::string looks_like(const vec3& got, const vec3& expected, const std::string& what) {
  const std::string yours = "your " + what + " " + str(got) + " is ";
  if (glm::any(glm::isnan(got)) && !glm::any(glm::isnan(expected)))
    return yours + "NaN: a 0/0, inf - inf or sqrt of a negative number";
  if (!is_finite(got) || !is_finite(expected) || expected == vec3(0)) return "";
  if (got == vec3(0)) return yours + "zero: a term or a whole step left out";
  const real size = glm::length(expected);
  const auto near = [&](const vec3& a) { return glm::length(a - got) <= k_factor_match * size; };
  for (const Factor& f : k_slip_factors)
    if (near(f.k * expected)) return yours + f.says;
  const real length = glm::length(got);
  if (std::abs(length / size - 1) > k_float_like_high && near(expected * (length / size)))
    return yours + "parallel to the right one " + str(expected) + " but " + num(length / size) +
           " times as long: a normalize missing, or applied to the wrong vector";
  const char* axis = "xyz";
  for (int i = 0; i < 3; ++i) {
    vec3 flipped = expected;
    flipped[i] = -flipped[i];
    if (expected[i] != 0 && near(flipped))
      return yours + "the right one " + str(expected) + " with the sign of its " + axis[i] +
             " reversed";
    for (int j = i + 1; j < 3; ++j) {
      vec3 swapped = expected;
      std::swap(swapped[i], swapped[j]);
      if (expected[i] != expected[j] && near(swapped))
        return yours + "the right one " + str(expected) + " with its " + axis[i] + " and " +
               axis[j] + " swapped";
    }
  }
  if (in_float_band(glm::length(got - expected) / size))
    return yours + "right to only about 7 digits (the right one is " + str(expected) +
           "): " + float_cause(vec3(glm::vec3(got)) == got);
  return "";
}

namespace {

bool finite_value(real v) { return std::isfinite(v); }
bool finite_value(const vec3& v) { return is_finite(v); }

// The first input quantity q (or q^2) that turns the right value into the answer, in words.
// A product or quotient that overflows names nothing (an infinite candidate is "near" every
// answer: inf - x <= inf).
template <class Value, class Near>
std::string quantity_factor(const Value& expected, const std::string& yours,
                            const std::vector<Quantity>& inputs, Near&& near_value) {
  const auto near = [&](const Value& v) { return finite_value(v) && near_value(v); };
  for (const Quantity& q : inputs) {
    if (!std::isfinite(q.value) || q.value == 0 ||
        std::abs(std::abs(q.value) - 1) <= k_factor_match)
      continue;  // a quantity of 1 tells nothing apart
    const std::string named = q.name + " = " + num(q.value);
    if (near(expected * q.value))
      return yours + "the right one times " + named + ": " + q.name +
             " is in it once too often, or divided out once too few";
    if (near(expected / q.value))
      return yours + "the right one divided by " + named + ": " + q.name +
             " is divided out once too often, or a factor " + q.name + " is missing";
    if (near(expected * (q.value * q.value)))
      return yours + "the right one times (" + named + ")^2: " + q.name +
             "^2 is in it once too often";
    if (near(expected / (q.value * q.value)))
      return yours + "the right one divided by (" + named + ")^2: " + q.name +
             "^2 is divided out once too often";
  }
  return "";
}

}  // namespace

std::string looks_like(real got, real expected, const std::string& what,
                       const std::vector<Quantity>& inputs) {
  if (std::isfinite(got) && std::isfinite(expected) && expected != 0) {
    const std::string by =
        quantity_factor(expected, "your " + what + " (" + num(got) + ") is ", inputs,
                        [&](real v) { return std::abs(got - v) <= k_factor_match * std::abs(v); });
    if (!by.empty()) return by;
  }
  return looks_like(got, expected, what);
}

std::string looks_like(const vec3& got, const vec3& expected, const std::string& what,
                       const std::vector<Quantity>& inputs) {
  if (is_finite(got) && is_finite(expected) && expected != vec3(0)) {
    const std::string by = quantity_factor(
        expected, "your " + what + " " + str(got) + " is ", inputs,
        [&](const vec3& v) { return glm::length(got - v) <= k_factor_match * glm::length(v); });
    if (!by.empty()) return by;
  }
  return looks_like(got, expected, what);
}

std::string Failures::report() const {
  std::ostringstream out;
  out << property_ << ": " << failed_ << " of " << cases_ << " cases fail";
  if (failed_ > 0) out << "; the worst:\n" << worst_;
  return out.str();
}

}  // namespace rt::test

std::string Catch::StringMaker<rt::vec3>::convert(const rt::vec3& v) { return rt::test::str(v); }
