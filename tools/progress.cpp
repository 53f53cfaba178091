// rt_progress: what a student has done and what is left, per chapter.
//
//   cmake --build --preset student --target progress      (or: rt_progress --build-dir DIR)
//   cmake --build --preset student --target report        (or: ... --html DIR)
//
// Runs the build's exercise and framework tests through ctest and reads its JUnit output.
// --html also runs every chapter's program and writes a page of it all (tools/progress_html.h).
// --check-student is for CI: it fails unless the framework tests pass and every exercise
// test fails only because its exercise is NOT IMPLEMENTED (never a crash or a wrong value).
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "rt/cli.h"
#include "rt/error.h"
#include "rt/image.h"  // prepare_output_path
#include "tools/progress_html.h"
#include "tools/progress_report.h"
#include "tools/tool_command_lines.h"

using rt::progress::ChapterProgress;
using rt::progress::TestResult;

namespace {

// The build folder made absolute, after checking that it is one: ctest would run nothing and
// write no report; say what is wrong instead.
std::string checked_build_dir(const std::string& build_dir) {
  if (!std::filesystem::is_directory(build_dir))
    throw rt::io_error(build_dir +
                       ": is not a folder; expected a configured and built build folder");
  if (!std::filesystem::exists(std::filesystem::path(build_dir) / "CTestTestfile.cmake"))
    throw rt::io_error(
        build_dir + ": has no CTestTestfile.cmake; expected a configured and built build folder");
  return std::filesystem::absolute(build_dir).lexically_normal().string();
}

struct Tests {
  std::vector<TestResult> exercises, framework;
  std::map<std::string, ChapterProgress> chapters;  // the exercise tests, by chapter
};

Tests run_tests(const std::string& build_dir) {
  Tests tests;
  tests.exercises = rt::progress::run_ctest(RT_CTEST_COMMAND, build_dir, "exercise");
  tests.framework = rt::progress::run_ctest(RT_CTEST_COMMAND, build_dir, "framework");
  tests.chapters = rt::progress::by_chapter(tests.exercises);
  return tests;
}

struct Counts {
  int total = 0, passed = 0, wrong = 0, missing = 0;  // exercise tests; unwritten exercises
};

// Per chapter: a bar of its passing tests, then what is missing and what fails.
Counts print_chapters(const std::map<std::string, ChapterProgress>& chapters) {
  Counts counts;
  for (const auto& [name, c] : chapters) {
    counts.total += c.tests;
    counts.passed += c.passed;
    counts.wrong += int(c.wrong.size());
    const std::string& chapter =
        name;  // a structured binding cannot be captured before C++20 in clang 14
    counts.missing += int(std::count_if(c.missing.begin(), c.missing.end(), [&](const auto& u) {
      return "ch" + u.chapter == chapter;
    }));
    constexpr int k_bar = 20;
    const int filled = c.tests ? c.passed * k_bar / c.tests : 0;
    std::printf("  %-5s %3d of %3d exercise tests pass  [%s%s]%s\n", name.c_str(), c.passed,
                c.tests, std::string(filled, '#').c_str(), std::string(k_bar - filled, '.').c_str(),
                c.passed == c.tests ? "  done" : "");
    for (const auto& u : c.missing) {
      if ("ch" + u.chapter == name)
        std::printf("        NOT IMPLEMENTED  %-50s read %s\n", u.function.c_str(),
                    u.section.c_str());
      else  // a test of this chapter that uses an earlier chapter's exercise
        std::printf("        waiting for      %-50s (chapter %s's exercise)\n", u.function.c_str(),
                    u.chapter.c_str());
    }
    for (const auto& w : c.wrong) std::printf("        failing          %s\n", w.c_str());
  }
  return counts;
}

// Returns how many fail.
int print_framework_failures(const std::vector<TestResult>& framework) {
  int failed = 0;
  for (const TestResult& t : framework)
    if (!t.passed) {
      ++failed;
      std::printf("  framework test failing (not your exercise; please report it): %s\n",
                  t.name.c_str());
    }
  return failed;
}

void print_totals(const Counts& counts, const std::string& build_dir) {
  std::printf(
      "\n  %d of %d exercise tests pass; %d exercises not implemented; %d tests failing on "
      "results\n",
      counts.passed, counts.total, counts.missing, counts.wrong);
  if (counts.wrong)
    std::printf("  see why: ctest --test-dir %s --output-on-failure -L exercise\n",
                build_dir.c_str());
}

// What to do next: the first chapter that is not done, and its first unfinished exercise.
void print_next(const std::map<std::string, ChapterProgress>& chapters,
                const std::string& build_dir) {
  for (const auto& [name, c] : chapters) {
    if (c.passed == c.tests) continue;
    std::printf("  next: %s", name.c_str());
    const std::string& chapter = name;
    const auto own = std::find_if(c.missing.begin(), c.missing.end(),
                                  [&](const auto& u) { return "ch" + u.chapter == chapter; });
    if (own != c.missing.end())
      std::printf(", write %s (read %s)", own->function.c_str(), own->section.c_str());
    std::printf("; then: ctest --test-dir %s -L %s\n", build_dir.c_str(), name.c_str());
    break;
  }
}

void write_page(const std::string& html_dir, const std::string& build_dir, const Tests& tests) {
  const std::string setup_file = build_dir + "/rt_report.txt";
  const std::string page = rt::progress::write_report(rt::progress::read_report_setup(setup_file),
                                                      tests.chapters, tests.framework, html_dir);
  std::printf("\n  the page: %s\n", page.c_str());
}

// CI: an untouched student edition. Returns the exit code.
int check_student(const Counts& counts, int framework_failed, const Tests& tests) {
  const bool ok = counts.total > 0 && framework_failed == 0 && counts.passed == 0 &&
                  counts.wrong == 0 && !tests.framework.empty();
  std::printf(
      "check-student: %s (%d exercise tests, %d passing, %d failing on results, %d framework "
      "failures)\n",
      ok ? "ok" : "FAILED", counts.total, counts.passed, counts.wrong, framework_failed);
  return ok ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  return rt::run_main("rt_progress", [&] {
    rt::ProgressArgs args;
    rt::CommandLine cli = rt::progress_command_line(args);
    if (!cli.parse(argc, argv)) return 0;
    const std::string build_dir = checked_build_dir(args.build_dir);
    // A page that cannot be written is reported before the tests run, not after.
    if (!args.html.empty()) rt::prepare_output_path(args.html, "index.html");
    const Tests tests = run_tests(build_dir);
    std::printf("intersect: progress in %s\n\n", build_dir.c_str());
    const Counts counts = print_chapters(tests.chapters);
    const int framework_failed = print_framework_failures(tests.framework);
    print_totals(counts, build_dir);
    print_next(tests.chapters, build_dir);
    if (!args.html.empty()) write_page(args.html, build_dir, tests);
    return args.check_student ? check_student(counts, framework_failed, tests) : 0;
  });
}
