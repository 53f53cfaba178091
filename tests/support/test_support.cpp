#include "rt_test.h"

#include <cstdio>
#include <iostream>

#include "rt/todo.h"

// An unfinished exercise: besides Catch2's report (which wraps long lines), one line on
// standard output exactly as thrown, which tools/rt_progress reads.
CATCH_TRANSLATE_EXCEPTION(const rt::not_implemented& e) {
  std::cout << "[rt-progress] " << e.what() << std::endl;
  return e.what();
}

namespace rt::test {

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

std::string Failures::report() const {
  std::ostringstream out;
  out << property_ << ": " << failed_ << " of " << cases_ << " cases fail";
  if (failed_ > 0) out << "; the worst:\n" << worst_;
  return out.str();
}

}  // namespace rt::test

std::string Catch::StringMaker<rt::vec3>::convert(const rt::vec3& v) { return rt::test::str(v); }
