// rt_progress: what a student has done and what is left, per chapter.
//
//   cmake --build --preset student --target progress      (or: rt_progress --build-dir DIR)
//
// Runs the build's exercise and framework tests through ctest and reads its JUnit output.
// --check-student is for CI: it fails unless the framework tests pass and every exercise
// test fails only because its exercise is NOT IMPLEMENTED (never a crash or a wrong value).
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>

#include "rt/cli.h"
#include "rt/error.h"
#include "tools/progress_report.h"
#include "tools/tool_command_lines.h"

namespace {

using rt::progress::TestResult;

std::string shell_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::vector<TestResult> run_ctest(const std::string& build_dir, const std::string& label) {
  const std::string junit = build_dir + "/Testing/rt_progress_" + label + ".xml";
  std::remove(junit.c_str());
  const std::string command = shell_quote(RT_CTEST_COMMAND) + " --test-dir " +
                              shell_quote(build_dir) + " -L " + label + " -j 2 --output-junit " +
                              shell_quote(junit) + " > /dev/null 2>&1";
  const int status = std::system(command.c_str());
  (void)status;  // failing tests are the point; a missing report is the error
  std::ifstream in(junit);
  if (!in)
    throw rt::io_error(build_dir +
                       ": ctest wrote no report; is this a configured and built build folder?");
  std::stringstream text;
  text << in.rdbuf();
  return rt::progress::parse_ctest_junit(text.str());
}

}  // namespace

int main(int argc, char** argv) {
  return rt::run_main("rt_progress", [&] {
    rt::ProgressArgs args;
    rt::CommandLine cli = rt::progress_command_line(args);
    if (!cli.parse(argc, argv)) return 0;
    std::string build_dir = args.build_dir;
    const bool check_student = args.check_student;
    // ctest would run nothing and write no report; say what is wrong instead.
    if (!std::filesystem::is_directory(build_dir))
      throw rt::io_error(build_dir +
                         ": is not a folder; expected a configured and built build folder");
    if (!std::filesystem::exists(std::filesystem::path(build_dir) / "CTestTestfile.cmake"))
      throw rt::io_error(
          build_dir + ": has no CTestTestfile.cmake; expected a configured and built build folder");
    build_dir = std::filesystem::absolute(build_dir).lexically_normal().string();

    const std::vector<TestResult> exercises = run_ctest(build_dir, "exercise");
    const std::vector<TestResult> framework = run_ctest(build_dir, "framework");

    struct Chapter {
      int tests = 0, passed = 0;
      std::vector<rt::progress::Unimplemented> missing;
      std::vector<std::string> wrong;  // failing for another reason than NOT IMPLEMENTED
    };
    std::map<std::string, Chapter> chapters;
    for (const TestResult& t : exercises) {
      Chapter& c = chapters[rt::progress::chapter_of(t.name)];
      ++c.tests;
      if (t.passed) {
        ++c.passed;
        continue;
      }
      const auto counts = rt::progress::count_failures(t.output);
      for (const auto& u : rt::progress::find_not_implemented(t.output))
        if (std::find(c.missing.begin(), c.missing.end(), u) == c.missing.end())
          c.missing.push_back(u);
      // A test stops at the first NOT IMPLEMENTED (tests/support/test_support.cpp); a failed
      // check before it, or a failure without one, is a wrong result.
      if (counts.not_implemented == 0 || counts.failed > 0) c.wrong.push_back(t.name);
    }

    std::printf("intersect: progress in %s\n\n", build_dir.c_str());
    int total = 0, passed = 0, wrong = 0, missing = 0;
    for (const auto& [name, c] : chapters) {
      total += c.tests;
      passed += c.passed;
      wrong += int(c.wrong.size());
      const std::string& chapter =
          name;  // a structured binding cannot be captured before C++20 in clang 14
      missing += int(std::count_if(c.missing.begin(), c.missing.end(),
                                   [&](const auto& u) { return "ch" + u.chapter == chapter; }));
      constexpr int k_bar = 20;
      const int filled = c.tests ? c.passed * k_bar / c.tests : 0;
      std::printf("  %-5s %3d of %3d exercise tests pass  [%s%s]%s\n", name.c_str(), c.passed,
                  c.tests, std::string(filled, '#').c_str(),
                  std::string(k_bar - filled, '.').c_str(), c.passed == c.tests ? "  done" : "");
      for (const auto& u : c.missing) {
        if ("ch" + u.chapter == name)
          std::printf("        NOT IMPLEMENTED  %-50s read %s\n", u.function.c_str(),
                      u.section.c_str());
        else  // a test of this chapter that uses an earlier chapter's exercise
          std::printf("        waiting for      %-50s (chapter %s's exercise)\n",
                      u.function.c_str(), u.chapter.c_str());
      }
      for (const auto& w : c.wrong) std::printf("        failing          %s\n", w.c_str());
    }
    int framework_failed = 0;
    for (const TestResult& t : framework)
      if (!t.passed) {
        ++framework_failed;
        std::printf("  framework test failing (not your exercise; please report it): %s\n",
                    t.name.c_str());
      }
    std::printf(
        "\n  %d of %d exercise tests pass; %d exercises not implemented; %d tests failing on "
        "results\n",
        passed, total, missing, wrong);
    if (wrong)
      std::printf("  see why: ctest --test-dir %s --output-on-failure -L exercise\n",
                  build_dir.c_str());
    // What to do next: the first chapter that is not done, and its first unfinished exercise.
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

    if (!check_student) return 0;
    // CI: an untouched student edition.
    bool ok = total > 0 && framework_failed == 0 && passed == 0 && wrong == 0 && !framework.empty();
    std::printf(
        "check-student: %s (%d exercise tests, %d passing, %d failing on results, %d framework "
        "failures)\n",
        ok ? "ok" : "FAILED", total, passed, wrong, framework_failed);
    return ok ? 0 : 1;
  });
}
