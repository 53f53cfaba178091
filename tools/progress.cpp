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

#include "rt/cli.h"
#include "rt/error.h"
#include "rt/image.h"  // prepare_output_path
#include "tools/progress_html.h"
#include "tools/progress_report.h"
#include "tools/tool_command_lines.h"

using rt::progress::TestResult;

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
    // A page that cannot be written is reported before the tests run, not after.
    if (!args.html.empty()) rt::prepare_output_path(args.html, "index.html");

    const std::vector<TestResult> exercises =
        rt::progress::run_ctest(RT_CTEST_COMMAND, build_dir, "exercise");
    const std::vector<TestResult> framework =
        rt::progress::run_ctest(RT_CTEST_COMMAND, build_dir, "framework");
    const std::map<std::string, rt::progress::ChapterProgress> chapters =
        rt::progress::by_chapter(exercises);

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

    if (!args.html.empty()) {
      const std::string setup_file = build_dir + "/rt_report.txt";
      const std::string page = rt::progress::write_report(
          rt::progress::read_report_setup(setup_file), chapters, framework, args.html);
      std::printf("\n  the page: %s\n", page.c_str());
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
