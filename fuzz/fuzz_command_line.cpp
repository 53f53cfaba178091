// Fuzzes rt::CommandLine (common/include/rt/cli.h) with the option sets the executables
// declare: the chapters' picture options, minimal_tracer, tracer and ch06_benchmark
// (chapters/06_minimal_tracer/command_lines.h), rt_image_diff and rt_progress
// (tools/tool_command_lines.h). The input is an argv: one argument per line; the first line names
// the executable (an unknown name picks one by its bytes), the program name argv[0] is added.
// parse must either succeed with every value in its declared range, print the help, or throw
// rt::usage_error with one line; nothing else.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

#include "06_minimal_tracer/command_lines.h"  // chapter 06's
#include "fuzz/fuzz_support.h"
#include "rt/camera.h"
#include "rt/error.h"
#include "tools/tool_command_lines.h"  // the tools'

namespace {

using rt::fuzz::require;

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t end = std::min(text.find('\n', start), text.size());
    out.push_back(text.substr(start, end - start));
    start = end + 1;
  }
  return out;
}

// Parses args with cli; true when the values were set (no error, no --help).
bool parses(rt::CommandLine& cli, const std::vector<std::string>& args) {
  std::vector<const char*> argv;
  for (const std::string& a : args) argv.push_back(a.c_str());
  std::ostringstream help;
  try {
    const bool parsed = cli.parse(int(argv.size()), argv.data(), help);
    require(parsed || help.str().rfind("usage: ", 0) == 0,
            "parse returned false without printing the help");
    return parsed;
  } catch (const rt::usage_error& e) {
    const std::string message = e.what();
    require(!message.empty() && message.find('\n') == std::string::npos,
            "not one line: " + message);
    return false;
  }
}

bool in(int value, int lo, int hi) { return value >= lo && value <= hi; }

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::vector<std::string> args = lines(std::string(reinterpret_cast<const char*>(data), size));
  const std::string which = args[0];
  const char* const names[] = {"chapter",        "minimal_tracer", "tracer",
                               "ch06_benchmark", "rt_image_diff",  "rt_progress"};
  std::size_t pick = sizeof names / sizeof names[0];
  for (std::size_t i = 0; i < sizeof names / sizeof names[0]; ++i)
    if (which == names[i]) pick = i;
  if (pick == sizeof names / sizeof names[0]) {
    std::size_t hash = 0;
    for (const char c : which) hash = hash * 31 + static_cast<unsigned char>(c);
    pick = hash % (sizeof names / sizeof names[0]);
  }
  args[0] = names[pick];  // argv[0]

  switch (pick) {
    case 0: {  // ch01_rays .. ch05: CommandLine::picture_options
      std::string out = "images";
      int width = 320, height = 240;
      rt::CommandLine cli("chapter", "fuzz");
      cli.picture_options(out, width, height);
      if (parses(cli, args)) {
        require(!out.empty(), "empty --out");
        require(in(width, 1, rt::k_max_image_side) && in(height, 1, rt::k_max_image_side),
                "size out of range");
        require(static_cast<long long>(width) * height <= rt::k_max_image_pixels,
                "over the pixel budget");
      }
      break;
    }
    case 1: {
      rt::MinimalTracerArgs a;
      rt::CommandLine cli = rt::minimal_tracer_command_line(a);
      if (parses(cli, args)) {
        require(a.scene == "-" || (!a.scene.empty() && a.scene[0] != '-'),
                "a bad scene argument: " + a.scene);
        require(a.size == 0 || in(a.size, 1, rt::k_max_square_side), "--size out of range");
        require(a.png.rfind("--", 0) != 0, "--png took an option as its value");
      }
      break;
    }
    case 2: {
      rt::TracerArgs a;
      rt::CommandLine cli = rt::tracer_command_line(a);
      if (parses(cli, args)) {
        require(a.scene == "-" || (!a.scene.empty() && a.scene[0] != '-'),
                "a bad scene argument: " + a.scene);
        require(a.effects == "auto" || a.effects == "all", "--effects not a choice: " + a.effects);
        require(a.shading == "colour" || a.shading == "diffuse" || a.shading == "specular" ||
                    a.shading == "full",
                "--shading not a choice: " + a.shading);
        require(a.threads == 0 || in(a.threads, 1, 1024), "--threads out of range");
        require(a.size == 0 || in(a.size, 1, rt::k_max_square_side), "--size out of range");
        require(a.diff.empty() || a.compare, "--diff without --compare");
      }
      break;
    }
    case 3: {
      rt::BenchmarkArgs a;
      rt::CommandLine cli = rt::benchmark_command_line(a);
      if (parses(cli, args))
        require(in(a.size, 1, rt::k_max_square_side) && in(a.runs, 1, 100), "out of range");
      break;
    }
    case 4: {
      rt::ImageDiffArgs a;
      rt::CommandLine cli = rt::image_diff_command_line(a);
      if (parses(cli, args)) {
        require(!a.a.empty() && !a.b.empty(), "a missing picture argument");
        require(a.max_rmse >= 0 && a.max_rmse <= 1, "--max-rmse out of range");
      }
      break;
    }
    default: {
      rt::ProgressArgs a;
      rt::CommandLine cli = rt::progress_command_line(a);
      if (parses(cli, args)) require(!a.build_dir.empty(), "empty --build-dir");
      break;
    }
  }
  return 0;
}
