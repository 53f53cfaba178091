#pragma once
// progress_html.h: the progress page (rt_progress --html DIR, target `report`): per chapter the
// exercise tests as rt_progress reports them, and every picture the chapter renders, the
// student's beside the reference's (docs/images) and their difference, in one self-contained
// folder: DIR/index.html, the pictures beside it, no scripts, nothing from the network.
#include <map>
#include <string>
#include <vector>

#include "tools/progress_report.h"

namespace rt::progress {

// What the build tells the page (build/<preset>/rt_report.txt, written by CMakeLists.txt):
// where the sources are, how it was built, and each chapter's executable.
struct ReportChapter {
  std::string number;             // "02"
  std::string folder;             // "02_sphere": chapters/02_sphere, docs/02_sphere.md
  std::string executable;         // its path in the build
  std::vector<std::string> args;  // what the tour passes too (chapter 08: --quick)
};
struct ReportSetup {
  std::string source_dir, build_dir, build;  // build: "student (RelWithDebInfo, ...)"
  std::string compiler;                      // "GNU 12.2.0"
  std::vector<ReportChapter> chapters;       // in the course's order
};

// Reads the file; throws rt::io_error when it is missing and rt::invalid_input (file:line,
// what was expected) for a line it does not understand.
ReportSetup read_report_setup(const std::string& path);

// Runs every chapter into out_dir/yours/NN, copies the reference pictures into
// out_dir/reference, writes the differences into out_dir/difference and the page into
// out_dir/index.html, whose path it returns. framework: the framework tests, whose failures
// the page lists first (they are not the student's).
std::string write_report(const ReportSetup& setup,
                         const std::map<std::string, ChapterProgress>& chapters,
                         const std::vector<TestResult>& framework, const std::string& out_dir);

}  // namespace rt::progress
