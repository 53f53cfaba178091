#pragma once
// tool_command_lines.h: the options of the tools rt_image_diff and rt_progress, declared once here
// so that the fuzzer (fuzz/fuzz_command_line.cpp) parses exactly what the tools do. Each
// function binds the options to the fields of `args`, which must outlive the CommandLine;
// the fields' initial values are the defaults.
#include <string>

#include "rt/cli.h"

namespace rt {

struct ImageDiffArgs {
  std::string a, b;     // the two PNG files, required
  double max_rmse = 0;  // 0..1
  std::string diff;     // empty: no difference picture
};
CommandLine image_diff_command_line(ImageDiffArgs& args);

struct ProgressArgs {
  std::string build_dir = ".";
  bool check_student = false;
  std::string html;  // empty: no page
};
CommandLine progress_command_line(ProgressArgs& args);

}  // namespace rt
