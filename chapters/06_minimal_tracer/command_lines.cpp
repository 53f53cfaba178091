#include "06_minimal_tracer/command_lines.h"

#include "rt/camera.h"
#include "rt/error.h"

namespace rt {

CommandLine minimal_tracer_command_line(MinimalTracerArgs& args) {
  CommandLine cli("minimal_tracer",
                  "Renders a scene header of Heckbert's 1987 minimal ray tracer contest and prints "
                  "the picture\n"
                  "in the contest's ASCII format (\"xsize ysize\", then \"r g b\" per pixel).");
  cli.positional(args.scene, "SCENE.h");
  cli.option("--png", args.png, "FILE", "write the picture as a PNG instead of printing it");
  cli.flag("--ap", args.ap, "with --png: print the ASCII picture too");
  cli.option("--size", args.size, "N", "render N x N pixels instead of the scene's SIZE", 1,
             k_max_square_side);
  return cli;
}

CommandLine tracer_command_line(TracerArgs& args) {
  CommandLine cli(
      "tracer",
      "The course's Whitted-style ray tracer. SCENE is a contest header (.h) or a JSON scene.");
  cli.positional(args.scene, "SCENE");
  cli.option("--png", args.png, "FILE", "write the picture as a PNG");
  cli.flag("--ap", args.ap, "print the picture in the contest's ASCII format");
  cli.flag("--stats", args.stats, "print the ray counts and what the search cost to build");
  cli.option("--accel", args.accel, "list|bvh",
             "how rays find their hits: bvh (default, chapter 09) or every object in turn; the "
             "picture is the same",
             {"list", "bvh"});
  cli.flag("--no-filters", args.no_filters,
           "skip no object by a filter: every candidate goes to the chapters' routines; the "
           "picture is the same");
  cli.option("--effects", args.effects, "auto|all",
             "auto: only what the scene calls for (default); all: every effect, every ray",
             {"auto", "all"});
  cli.option("--shading", args.shading, "MODE",
             "colour (surface colour only), diffuse, specular or full (default)",
             {"colour", "diffuse", "specular", "full"});
  cli.option("--threads", args.threads, "N", "threads to render with (default: all)", 1, 1024);
  cli.option("--size", args.size, "N", "render a contest scene at N x N instead of its SIZE", 1,
             k_max_square_side);
  cli.flag("--compare", args.compare,
           "render a contest scene with the minimal tracer too and compare");
  cli.option("--diff", args.diff, "FILE",
             "with --compare: where to write the difference picture (default " +
                 rt::k_default_image_dir + "/difference.png)");
  cli.check([&args] {
    if (!args.diff.empty() && !args.compare)
      throw usage_error("--diff: only with --compare; expected --compare --diff FILE");
  });
  return cli;
}

CommandLine benchmark_command_line(BenchmarkArgs& args) {
  CommandLine cli("ch06_benchmark",
                  "Times test1 with the minimal tracer and the course tracer (the render alone, "
                  "and the whole\nrun of the programs beside it), and the showcase at 1920 x "
                  "1080, depth 5.");
  cli.option("--size", args.size, "N", "picture size (default 1024)", 1, k_max_square_side);
  cli.option("--runs", args.runs, "N", "runs per measurement, the median is reported (default 3)",
             1, 100);
  return cli;
}

}  // namespace rt
