#pragma once
// progress_report.h: reading ctest's JUnit output into what a student needs to know, per
// chapter; rt_progress prints it (tools/progress.cpp), rt_progress --html makes a page of it
// (tools/progress_html.cpp).
#include <map>
#include <string>
#include <vector>

namespace rt::progress {

struct TestResult {
  std::string name;  // "ch01: the centre pixel ..."
  bool passed = false;
  std::string output;  // what the test printed
};

// The <testcase> elements of `ctest --output-junit` (CMake >= 3.21), XML entities decoded.
std::vector<TestResult> parse_ctest_junit(const std::string& xml);

struct Unimplemented {
  std::string chapter;   // "01"
  std::string function;  // "rt::camera_frame(spec)"
  std::string section;   // "docs/01_rays.md#exercise-2-the-cameras-frame"
  bool operator==(const Unimplemented&) const = default;
};

// Every distinct "NOT IMPLEMENTED: chapter NN, FUNCTION -- the exercise is explained in
// SECTION" in a test's output. The tests print each one whole on a line that starts with
// "[rt-progress] " (tests/support/test_support.cpp); Catch2's own report may wrap it.
std::vector<Unimplemented> find_not_implemented(const std::string& output);

// How many assertions a Catch2 test output reports as failed, and how many of those failed
// because an exercise is not implemented yet (one "[rt-progress]" line each).
struct FailureCount {
  int failed = 0;
  int not_implemented = 0;
};
FailureCount count_failures(const std::string& output);

// "ch01" from "ch01: name"; empty when the name has no chapter label.
std::string chapter_of(const std::string& test_name);

// The first "hint: ..." a failing test printed, its wrapped lines joined into one (Catch2
// indents and wraps long messages); empty when it printed none.
std::string first_hint(const std::string& output);

// Runs `ctest --test-dir build_dir -L label` (ctest_command: the ctest program) and reads its
// JUnit report. Throws rt::io_error when ctest wrote none (not a configured, built folder).
std::vector<TestResult> run_ctest(const std::string& ctest_command, const std::string& build_dir,
                                  const std::string& label);

// One chapter's exercise tests, as the student reads them.
struct ChapterProgress {
  int tests = 0, passed = 0;
  std::vector<Unimplemented> missing;  // this chapter's own and earlier chapters' (waiting for)
  std::vector<std::string> wrong;      // tests failing for another reason than NOT IMPLEMENTED
  std::vector<std::string> hints;      // hints[i]: the first hint wrong[i] printed, or empty
  // This chapter's own unfinished exercises (missing minus the ones it waits for).
  std::vector<Unimplemented> own_missing(const std::string& chapter) const;
};

// Exercise test results by chapter ("ch01", ...), in the chapters' order.
std::map<std::string, ChapterProgress> by_chapter(const std::vector<TestResult>& exercises);

// "done", "failing", "not implemented", "waiting" (only on earlier chapters' exercises),
// "no tests": the one word the page and its browser test agree on.
std::string status_of(const std::string& chapter, const ChapterProgress& progress);

}  // namespace rt::progress
