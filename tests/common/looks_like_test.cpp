// rt::test::looks_like: what a wrong answer looks like when no model of a mistake reproduces it.
#include <cmath>

#include "support/hit_outputs.h"
#include "support/rt_test.h"

using namespace rt;
using rt::test::looks_like;

TEST_CASE("a wrong number is named by its relation to the right one", "[common]") {
  CHECK_THAT(looks_like(-2.75, 2.75, "t"), test::contains("-1 times the right one: a sign"));
  CHECK_THAT(looks_like(5.5, 2.75, "t"), test::contains("2 times the right one"));
  CHECK_THAT(looks_like(1.375, 2.75, "t"), test::contains("1/2 of the right one"));
  CHECK_THAT(looks_like(std::nan(""), 2.75, "t"), test::contains("NaN"));
  CHECK_THAT(looks_like(0.0, 2.75, "t"), test::contains("is 0"));
  CHECK_THAT(looks_like(double(float(0.1)), 0.1, "t"), test::contains("computed in float"));
  CHECK_THAT(looks_like(35.0 * k_pi / 180, 35.0, "the angle"), test::contains("pi/180"));
  // A value no float holds: a float step inside, or a constant with too few digits.
  CHECK_THAT(looks_like(2 * 3.14159, 2 * k_pi, "the angle"), test::contains("too few digits"));
  CHECK_THAT(looks_like(double(float(0.1)), 0.1, "t"), !test::contains("too few digits"));
  // Nothing to say: a different value altogether, or a double's last bit.
  CHECK(looks_like(3.1, 2.75, "t").empty());
  CHECK(looks_like(std::nextafter(2.75, 3.0), 2.75, "t").empty());
}

TEST_CASE("a wrong vector is named: not normalized, a component's sign, two swapped, float",
          "[common]") {
  const vec3 n = glm::normalize(vec3(0.3, -0.8, 0.52));
  CHECK_THAT(looks_like(3.5 * n, n, "n"), test::contains("parallel to the right one"));
  CHECK_THAT(looks_like(-n, n, "n"), test::contains("a sign is reversed"));
  CHECK_THAT(looks_like(vec3(n.x, -n.y, n.z), n, "n"),
             test::contains("the sign of its y reversed"));
  CHECK_THAT(looks_like(vec3(n.z, n.y, n.x), n, "n"), test::contains("x and z swapped"));
  CHECK_THAT(looks_like(vec3(glm::vec3(n)), n, "n"), test::contains("computed in float"));
  CHECK(looks_like(glm::normalize(vec3(0.31, -0.8, 0.52)), n, "n").empty());
}

TEST_CASE("looks_like names an input's length before calling a ratio a constant", "[common]") {
  const std::vector<rt::test::Quantity> lengths = {{"|d|", 2.5}};
  CHECK_THAT(looks_like(6.875, 2.75, "t", lengths), test::contains("times |d| = 2.5"));
  CHECK_THAT(looks_like(1.1, 2.75, "t", lengths), test::contains("divided by |d| = 2.5"));
  CHECK_THAT(looks_like(2.75 * 6.25, 2.75, "t", lengths), test::contains("(|d| = 2.5)^2"));
  // No input explains it: the constant factors still speak.
  CHECK_THAT(looks_like(-2.75, 2.75, "t", lengths), test::contains("-1 times"));
  CHECK_THAT(looks_like(rt::vec3(2.5, -5, 7.5), rt::vec3(1, -2, 3), "p", lengths),
             test::contains("times |d| = 2.5"));
  // A quantity whose square overflows names nothing: half the right t is a factor 1/2, not
  // "the right one times (r = 1e200)^2" (an infinite candidate is near every answer).
  const std::vector<rt::test::Quantity> huge = {{"r", 1e200}};
  CHECK_THAT(looks_like(1.375, 2.75, "t", huge), test::contains("1/2 of the right one"));
  CHECK_THAT(looks_like(1.375, 2.75, "t", huge), !test::contains("(r = "));
}

TEST_CASE("which_wrong says which outputs of a hit are wrong and which are right", "[common]") {
  const Hit right{2, vec3(1, 2, 3), vec3(0, 0, 1), true};
  Hit only_point = right;
  only_point.point = vec3(1, 2, 4);
  CHECK(test::which_wrong(only_point, right, 1e-12) ==
        "only your point is wrong (t, normal and front_face are right)");
  Hit two = only_point;
  two.front_face = false;
  CHECK(test::which_wrong(two, right, 1e-12) ==
        "your point and front_face are wrong (t and normal are right)");
  CHECK(test::which_wrong(right, right, 1e-12).empty());
}

TEST_CASE("a failing check's long line is broken at spaces, never inside a number or a link",
          "[common]") {
  const std::string number = "-1.2345678901234567e-300";
  const std::string link = "docs/05_triangle_barycentric.md#exercise-1-barycentric-coordinates";
  std::string line = "hint:";
  while (line.size() < 3 * test::k_message_width) line += " " + number + " " + link;
  const std::string message = "first line\n" + line;
  const std::string out = test::unbroken_lines(message);
  std::size_t start = 0, pieces = 0;
  std::string joined;
  while (start < out.size()) {
    std::size_t end = out.find('\n', start);
    if (end == std::string::npos) end = out.size();
    const std::string piece = out.substr(start, end - start);
    CHECK(piece.size() <= test::k_message_width);
    joined += (pieces++ ? " " : "") + piece;
    start = end + 1;
  }
  CHECK(pieces >= 4);                               // the first line and the long one in three
  CHECK(joined == "first line " + line);            // only spaces became line breaks
  CHECK(test::unbroken_lines("short") == "short");  // short lines as they were
}
