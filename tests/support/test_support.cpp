#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>

#include "rt/cli.h"
#include "rt/todo.h"
#include "rt_test.h"

// An unfinished exercise: one line on standard output exactly as thrown, which
// tools/rt_progress reads, and the test ends there. (ctest runs one test case per process; a
// test that checks 2000 rays would otherwise print the same NOT IMPLEMENTED 2000 times.) A
// test of chapter 05 that stops at chapter 04's exercise says it waits for it.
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

std::string Failures::report() const {
  std::ostringstream out;
  out << property_ << ": " << failed_ << " of " << cases_ << " cases fail";
  if (failed_ > 0) out << "; the worst:\n" << worst_;
  return out.str();
}

}  // namespace rt::test

std::string Catch::StringMaker<rt::vec3>::convert(const rt::vec3& v) { return rt::test::str(v); }
