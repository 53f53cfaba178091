#pragma once
// command_lines.h: the options of chapter 06's executables (minimal_tracer, tracer,
// ch06_benchmark), declared once here so that the fuzzer (fuzz/fuzz_command_line.cpp) parses
// exactly the command lines the executables do. Each function fills the CommandLine with
// options bound to the fields of `args`, which must outlive it; the fields' initial values
// are the defaults.
#include <string>

#include "rt/cli.h"

namespace rt {

struct MinimalTracerArgs {
  std::string scene;  // SCENE.h, required
  std::string png;    // empty: no PNG
  int size = 0;       // 0: the scene's SIZE; else 1..k_max_square_side
  bool ap = false;    // print the ASCII picture also when a PNG is written
};
CommandLine minimal_tracer_command_line(MinimalTracerArgs& args);

struct TracerArgs {
  std::string scene;             // SCENE.h or SCENE.json, required
  std::string png;               // empty: no PNG
  std::string effects = "auto";  // auto or all
  std::string shading = "full";  // colour, diffuse, specular or full
  std::string diff;              // with --compare; empty: difference.png in rt::k_default_image_dir
  std::string accel = "bvh";     // list or bvh (chapter 09)
  int threads = 0;               // 0: all; else 1..1024
  int size = 0;                  // 0: the scene's SIZE; else 1..k_max_square_side
  bool ap = false, compare = false, stats = false;
  bool no_filters = false;  // ask the chapters' routines about every candidate object
};
CommandLine tracer_command_line(TracerArgs& args);

struct BenchmarkArgs {
  int size = 1024;  // 1..k_max_square_side
  int runs = 3;     // 1..100
};
CommandLine benchmark_command_line(BenchmarkArgs& args);

}  // namespace rt
