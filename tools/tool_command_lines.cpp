#include "tools/tool_command_lines.h"

namespace rt {

CommandLine image_diff_command_line(ImageDiffArgs& args) {
  CommandLine cli("rt_image_diff",
                  "Compares two pictures; exit 0 when their RMSE is within --max-rmse, 1 when not "
                  "or on an error.");
  cli.positional(args.a, "A.png");
  cli.positional(args.b, "B.png");
  cli.option("--max-rmse", args.max_rmse, "X", "largest RMSE (0..1) that still passes (default 0)",
             0.0, 1.0);
  cli.option("--diff", args.diff, "FILE", "also write |A - B| x 10 as a PNG");
  return cli;
}

CommandLine progress_command_line(ProgressArgs& args) {
  CommandLine cli("rt_progress",
                  "Per chapter: how many exercise tests pass, what is not implemented yet.");
  cli.option("--build-dir", args.build_dir, "DIR", "the build folder (default: .)");
  cli.flag("--check-student", args.check_student,
           "fail unless every exercise test fails as NOT IMPLEMENTED (for an untouched student "
           "edition)");
  cli.option("--html", args.html, "DIR",
             "also run every chapter's program and write DIR/index.html: the tests and each "
             "picture beside the reference (the target `report`)");
  return cli;
}

}  // namespace rt
