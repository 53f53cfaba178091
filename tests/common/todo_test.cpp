#include "rt/todo.h"

#include "support/rt_test.h"

TEST_CASE("an unfinished exercise says NOT IMPLEMENTED, where, and what to read", "[common]") {
  try {
    RT_TODO("02", "rt::intersect(ray, sphere, interval)", "docs/02_sphere.md#exercise");
  } catch (const rt::not_implemented& e) {
    const std::string message = e.what();
    CHECK(message.rfind("NOT IMPLEMENTED: ", 0) == 0);
    CHECK(message.find("chapter 02") != std::string::npos);
    CHECK(message.find("rt::intersect(ray, sphere, interval)") != std::string::npos);
    CHECK(message.find("docs/02_sphere.md#exercise") != std::string::npos);
    CHECK(e.chapter() == "02");
    return;
  }
  FAIL("RT_TODO did not throw");
}
