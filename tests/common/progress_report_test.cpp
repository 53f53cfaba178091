// The student progress report reads ctest's JUnit file and Catch2's wrapped output.
#include "tools/progress_report.h"

#include "support/rt_test.h"

using namespace rt::progress;

TEST_CASE("the progress report reads each ctest test case, its status and its output", "[common]") {
  const std::string xml =
      "<?xml version=\"1.0\"?>\n<testsuite tests=\"2\">\n"
      "\t<testcase name=\"ch01: a &quot;quoted&quot; &amp; ok test\" classname=\"x\" time=\"0.1\" "
      "status=\"run\">\n"
      "\t\t<system-out>all good</system-out>\n\t</testcase>\n"
      "\t<testcase name=\"ch02: the far side\" classname=\"y\" time=\"0.1\" status=\"fail\">\n"
      "\t\t<failure message=\"\"/>\n\t\t<system-out>a &lt; b</system-out>\n\t</testcase>\n"
      "</testsuite>\n";
  const auto results = parse_ctest_junit(xml);
  REQUIRE(results.size() == 2);
  CHECK(results[0].name == "ch01: a \"quoted\" & ok test");
  CHECK(results[0].passed);
  CHECK(results[0].output == "all good");
  CHECK_FALSE(results[1].passed);
  CHECK(results[1].output == "a < b");
  CHECK(chapter_of(results[1].name) == "ch02");
}

TEST_CASE("each NOT IMPLEMENTED is read from its one unwrapped line, once per function",
          "[common]") {
  const std::string output =
      "[rt-progress] NOT IMPLEMENTED: chapter 01, rt::point_at(ray, t) -- the exercise is "
      "explained in "
      "docs/01_rays.md#exercise-1-the-point-on-a-ray\n"
      "/x/rays_test.cpp:69: FAILED:\n  CHECK( point_at(ray, 0) == ray.origin )\n"
      "due to unexpected exception with message:\n"
      "  NOT IMPLEMENTED: chapter 01, rt::point_at(ray, t) -- the exercise is\n"
      "  explained in docs/01_rays.md#exercise-1-the-point-on-a-ray\n\n"
      "[rt-progress] NOT IMPLEMENTED: chapter 01, rt::point_at(ray, t) -- the exercise is "
      "explained in "
      "docs/01_rays.md#exercise-1-the-point-on-a-ray\n"
      "/x/rays_test.cpp:70: FAILED:\n  CHECK( point_at(ray, 1) == vec3(5, -3, 9) )\n"
      "due to unexpected exception with message:\n"
      "  NOT IMPLEMENTED: chapter 01, rt::point_at(ray, t) -- the exercise is\n"
      "  explained in docs/01_rays.md#exercise-1-the-point-on-a-ray\n";
  const auto found = find_not_implemented(output);
  REQUIRE(found.size() == 1);
  CHECK(found[0].chapter == "01");
  CHECK(found[0].function == "rt::point_at(ray, t)");
  CHECK(found[0].section == "docs/01_rays.md#exercise-1-the-point-on-a-ray");
  const FailureCount counts = count_failures(output);
  CHECK(counts.failed == 2);
  CHECK(counts.not_implemented == 2);
}

TEST_CASE("a section with hyphens and dots comes out whole, whatever Catch2's wrapping did",
          "[common]") {
  const auto found = find_not_implemented(
      "[rt-progress] NOT IMPLEMENTED: chapter 06, rt::shade(surface, incoming, reflected, "
      "transmitted) -- the exercise "
      "is explained in docs/06_minimal_tracer.md#exercise-4-the-shading-formula\n"
      "  NOT IMPLEMENTED: chapter 06, rt::shade(surface, incoming, reflected, transmitted) -- the "
      "exercise is\n"
      "  explained in docs/06_minimal_tracer.\n  md#exercise-4-the-shading-formula\n");
  REQUIRE(found.size() == 1);
  CHECK(found[0].section == "docs/06_minimal_tracer.md#exercise-4-the-shading-formula");
}

TEST_CASE(
    "a test that prints one enormous line is read, not a crash (std::regex overflowed its stack on "
    "50 kB)",
    "[common]") {
  const std::string huge(200000, 'x');
  const auto found =
      find_not_implemented("[rt-progress] NOT IMPLEMENTED: chapter 1, " + huge +
                           " -- the exercise is explained in docs/01_rays.md#x\n" +
                           "[rt-progress] NOT IMPLEMENTED: chapter 2, " + huge + "\n");
  REQUIRE(found.size() == 1);  // the second has no page: not an exercise marker
  CHECK(found[0].chapter == "1");
  CHECK(found[0].function == huge);
  CHECK(found[0].section == "docs/01_rays.md#x");
}

TEST_CASE("a wrong value is a failure that is not NOT IMPLEMENTED", "[common]") {
  const FailureCount counts =
      count_failures("/x/t.cpp:12: FAILED:\n  CHECK( a == b )\nwith expansion:\n  1 == 2\n");
  CHECK(counts.failed == 1);
  CHECK(counts.not_implemented == 0);
}

TEST_CASE("the first hint a failing test prints is read whole, Catch2's wrapping undone",
          "[common]") {
  const std::string output =
      "/x/sphere_test.cpp:52: FAILED:\n"
      "explicitly with message:\n"
      "  3 of 40 rays aimed at the centre: worst t = 2, expected 4\n"
      "  hint: a lost factor 2 in b: with b = f.d the roots are -b +- sqrt(b^2 - ac), over\n"
      "  a; read docs/02_sphere.md#solving-it\n"
      "\n"
      "/x/sphere_test.cpp:60: FAILED:\n"
      "explicitly with message:\n"
      "  hint: a second hint\n";
  CHECK(first_hint(output) ==
        "hint: a lost factor 2 in b: with b = f.d the roots are -b +- sqrt(b^2 - ac), over a; "
        "read docs/02_sphere.md#solving-it");
  CHECK(first_hint("/x/t.cpp:12: FAILED:\n  CHECK( a == b )\n") == "");
  CHECK(first_hint("  hint: the last line\n===============\n") == "hint: the last line");
}

TEST_CASE("a chapter's status: done, failing, not implemented, or waiting for an earlier one",
          "[common]") {
  const std::string waiting =
      "[rt-progress] NOT IMPLEMENTED: chapter 01, rt::point_at(ray, t) -- the exercise is "
      "explained in docs/01_rays.md#exercise-1\n";
  const std::string own =
      "[rt-progress] NOT IMPLEMENTED: chapter 03, rt::intersect(ray, plane, interval) -- the "
      "exercise is explained in docs/03_plane.md#the-exercise\n";
  const std::string wrong = "/x/t.cpp:12: FAILED:\nwith message:\n  hint: a sign\n";
  const auto chapters = by_chapter({{"ch01: a", true, ""},
                                    {"ch02: b", false, waiting},
                                    {"ch03: c", false, waiting},
                                    {"ch03: d", false, own},
                                    {"ch04: e", true, ""},
                                    {"ch04: f", false, wrong}});
  CHECK(status_of("ch01", chapters.at("ch01")) == "done");
  CHECK(status_of("ch02", chapters.at("ch02")) == "waiting");
  CHECK(status_of("ch03", chapters.at("ch03")) == "not implemented");
  CHECK(status_of("ch04", chapters.at("ch04")) == "failing");
  CHECK(chapters.at("ch04").hints == std::vector<std::string>{"hint: a sign"});
  CHECK(chapters.at("ch04").wrong == std::vector<std::string>{"ch04: f"});
  CHECK(chapters.at("ch03").own_missing("ch03").size() == 1);
  CHECK(chapters.at("ch03").missing.size() == 2);
  CHECK(status_of("ch05", ChapterProgress{}) == "no tests");
}
