#pragma once
// cli.h: the command line of every executable, and the guard around its main().
//
// An executable declares its options, then parses:
//   rt::CommandLine cli("ch01_rays", "Renders primary ray directions as colours.");
//   cli.option("--out", out_dir, "DIR", "folder for the images");
//   if (!cli.parse(argc, argv)) return 0;  // --help was printed
// parse throws rt::usage_error with one line naming the option and what it expects for an
// unknown option, a missing or empty value, a value out of range or not among the choices,
// an option given twice, a missing or extra positional argument, and a broken check().
// Nothing else is thrown, whatever argv holds (fuzz/fuzz_command_line.cpp checks that).
#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

namespace rt {

class CommandLine {
 public:
  CommandLine(std::string program, std::string summary);

  // A text value. It must not be empty, and it must not start with "--": "--png --stats"
  // is a forgotten file name, not a file called "--stats".
  void option(const std::string& name, std::string& value, const std::string& metavar,
              const std::string& help);
  // A text value that must be one of `choices`.
  void option(const std::string& name, std::string& value, const std::string& metavar,
              const std::string& help, std::vector<std::string> choices);
  // A whole number in min..max (decimal digits, an optional '-'; nothing else).
  void option(const std::string& name, int& value, const std::string& metavar,
              const std::string& help, int min, int max);
  // A finite decimal number in [min, max] (no "nan", "inf" or hexadecimal).
  void option(const std::string& name, double& value, const std::string& metavar,
              const std::string& help, double min, double max);
  void flag(const std::string& name, bool& value, const std::string& help);
  // What every chapter's executable takes: --out DIR, --width N, --height N (the values
  // passed in are the defaults the help text shows). A size over the pixel budget of
  // rt/camera.h is refused by parse, before anything is allocated or created.
  void picture_options(std::string& out_dir, int& width, int& height);
  // An argument that is not an option (a scene file), wherever it stands. Called more than
  // once, the arguments are taken in that order. parse throws when one is missing.
  void positional(std::string& value, const std::string& metavar);
  // A rule about several values together, run after every argument is read; it throws
  // rt::usage_error (or rt::invalid_input, which parse turns into a usage_error).
  void check(std::function<void()> rule);

  // Returns false after writing the help text to help_out for --help or -h; throws
  // rt::usage_error. Call it once: the values it sets stay set.
  bool parse(int argc, const char* const* argv, std::ostream& help_out);
  bool parse(int argc, const char* const* argv);  // help to standard output
  std::string help() const;

 private:
  struct Option {
    std::string name, metavar, help;
    std::function<void(const std::string&)> set;  // empty for flags
    bool* flag = nullptr;
  };
  struct Positional {
    std::string* value;
    std::string metavar;
  };
  void add(Option option);

  std::string program_, summary_;
  std::vector<Option> options_;
  std::vector<Positional> positionals_;
  std::vector<std::function<void()>> checks_;
};

// Runs body and turns every error into one line on stderr and an exit code:
// 0 success, 1 bad input or usage or a file error, 3 an exercise not implemented yet.
int run_main(const char* program, const std::function<int()>& body);

inline constexpr int k_exit_error = 1;
inline constexpr int k_exit_not_implemented = 3;

// Where the chapters' programs write their pictures unless told otherwise (--out): the build
// tree's images/ folder (RT_DEFAULT_IMAGE_DIR, set by common/CMakeLists.txt), never the
// folder they happen to be run from.
#ifndef RT_DEFAULT_IMAGE_DIR
#define RT_DEFAULT_IMAGE_DIR "images"
#endif
inline const std::string k_default_image_dir = RT_DEFAULT_IMAGE_DIR;

}  // namespace rt
