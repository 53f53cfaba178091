// rt_image_diff A.png B.png [--max-rmse X] [--diff OUT.png]: how far apart two pictures are.
// Exit 0 when the RMSE is within the limit, 1 when not (or on an error).
#include <cstdio>
#include <string>

#include "rt/cli.h"
#include "rt/error.h"
#include "rt/file.h"
#include "rt/image.h"
#include "tools/tool_command_lines.h"

int main(int argc, char** argv) {
  return rt::run_main("rt_image_diff", [&] {
    rt::ImageDiffArgs args;
    rt::CommandLine cli = rt::image_diff_command_line(args);
    if (!cli.parse(argc, argv)) return 0;
    // Before reading anything: a difference picture that cannot be written is reported first.
    rt::require_distinct_files({{args.a, "picture A"}, {args.b, "picture B"}},
                               {{args.diff, "--diff"}});
    if (!args.diff.empty()) args.diff = rt::prepare_output_path(args.diff);
    const rt::Image a = rt::read_png(args.a), b = rt::read_png(args.b);
    if (a.width() != b.width() || a.height() != b.height())
      throw rt::invalid_input(args.a + " is " + std::to_string(a.width()) + " x " +
                              std::to_string(a.height()) + " and " + args.b + " is " +
                              std::to_string(b.width()) + " x " + std::to_string(b.height()) +
                              "; expected pictures of the same size");
    const rt::ImageDifference d = rt::compare(a, b);
    if (!args.diff.empty()) rt::write_png(args.diff, rt::difference_image(a, b, 10));
    const bool ok = d.rmse <= args.max_rmse;
    std::printf(
        "%s %s vs %s: max |diff| %.4f, RMSE %.6f (limit %g), PSNR %.1f dB, %zu of %zu values "
        "differ\n",
        ok ? "same" : "DIFFERENT", args.a.c_str(), args.b.c_str(), d.max_abs, d.rmse, args.max_rmse,
        d.psnr, d.differing_values, d.total_values);
    return ok ? 0 : rt::k_exit_error;
  });
}
