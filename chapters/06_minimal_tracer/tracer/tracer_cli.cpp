// tracer SCENE [options]: the course's Whitted-style tracer (see --help). The executable is
// linked by chapter 09, the last chapter it needs, which passes in its kinds and searches.
#include "06_minimal_tracer/tracer/tracer_cli.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <thread>

#include "06_minimal_tracer/command_lines.h"
#include "06_minimal_tracer/tracer/tracer.h"
#include "rt/cli.h"
#include "rt/error.h"
#include "rt/file.h"
#include "rt/image.h"
#include "rt/timer.h"

int rt::tracer_main(int argc, char** argv, const ObjectKinds& more, const MeshSources& meshes,
                    const SceneSearches& searches) {
  return rt::run_main("tracer", [&] {
    rt::TracerArgs args;
    rt::CommandLine cli = rt::tracer_command_line(args);
    if (!cli.parse(argc, argv)) return 0;
    const std::string &scene_path = args.scene, &effects = args.effects, &shading = args.shading;
    std::string png = args.png, diff = args.diff;
    const int threads = args.threads, size = args.size;
    const bool ap = args.ap, compare = args.compare, stats = args.stats;

    // Before anything is read or written: --png scene.h would replace the scene with a picture.
    rt::require_distinct_files(
        {{scene_path, "the scene file"}},
        {{png, "--png"},
         {compare ? (diff.empty() ? rt::k_default_image_dir + "/difference.png" : diff) : "",
          "--diff"}});
    rt::Scene scene = rt::read_scene(scene_path, more, meshes);
    if (size) {
      if (!scene.contest_size)
        throw rt::usage_error(
            "--size works for contest scenes; a JSON scene sets camera.width and height");
      scene.contest_size = size;
    }
    if (!png.empty()) png = rt::prepare_output_path(png);
    if (compare) {
      if (!scene.contest_size)
        throw rt::usage_error(
            "--compare needs a contest scene (.h): the minimal tracer reads only those");
      diff = diff.empty() ? rt::prepare_output_path(rt::k_default_image_dir, "difference.png")
                          : rt::prepare_output_path(diff);
    }

    std::unique_ptr<rt::SceneSearch> search;
    if (args.accel == "list") {
      search = std::make_unique<rt::ListSearch>(scene);
    } else {
      const auto maker = searches.find(args.accel);
      if (maker == searches.end())
        throw rt::usage_error("--accel " + args.accel +
                              ": not in this build; expected --accel list");
      search = maker->second(scene);
    }

    rt::RenderOptions options;
    options.search = search.get();
    options.effects = effects == "all" ? rt::Effects::all() : rt::effects_needed(scene);
    options.threads = threads;
    if (shading == "colour") options.shading = rt::Shading::colour_only;
    if (shading == "diffuse") options.effects.reflection = options.effects.refraction = false;
    if (shading == "specular") options.effects.refraction = false;
    const rt::Render result = rt::render(scene, options);

    if (ap) {
      const std::string text = rt::to_ascii_picture(rt::to_contest_picture(result));
      std::fwrite(text.data(), 1, text.size(), stdout);
    }
    if (!png.empty()) rt::write_png(png, rt::to_image(result), rt::PngEncoding::linear);
    if (stats)
      std::fprintf(ap ? stderr : stdout, "%s\n%s\n", rt::ray_statistics(result.counts).c_str(),
                   search->statistics().c_str());

    if (compare) {
      rt::ContestScene contest = rt::read_contest_scene(scene_path);
      contest.size = scene.contest_size;
      rt::RayCounts minimal_counts;
      rt::Timer timer;
      const rt::ContestPicture minimal = rt::render_minimal(contest, minimal_counts);
      const double minimal_seconds = timer.seconds();
      const rt::ContestPicture course = rt::to_contest_picture(result);
      const rt::AsciiPicture a = rt::parse_ascii_picture(rt::to_ascii_picture(minimal), "minimal");
      const rt::AsciiPicture b = rt::parse_ascii_picture(rt::to_ascii_picture(course), "course");
      const auto [largest, differing] = rt::difference(a, b);
      // PSNR and the difference picture are of what a screen shows: values clamped to 0..255.
      const auto shown = [](double v) { return float(std::clamp(v, 0.0, 255.0) / 255.0); };
      rt::Image ia(a.width, a.height), ib(b.width, b.height);
      for (std::size_t i = 0; i < ia.pixels().size(); ++i)
        for (int c = 0; c < 3; ++c) {
          ia.pixels()[i][c] = shown(a.values[3 * i + std::size_t(c)]);
          ib.pixels()[i][c] = shown(b.values[3 * i + std::size_t(c)]);
        }
      const rt::ImageDifference d = rt::compare(ia, ib);
      rt::write_png(diff, rt::difference_image(ia, ib, 10), rt::PngEncoding::linear);
      std::printf(
          "compare %s (%d x %d): largest difference %.0f, %zu of %zu values differ, PSNR %.1f dB; "
          "minimal tracer "
          "%.3f s (1 thread), course tracer %.3f s (%d threads): %.2fx; difference x10 -> %s\n",
          scene_path.c_str(), a.width, a.height, largest, differing, a.values.size(), d.psnr,
          minimal_seconds, result.seconds,
          threads ? threads : int(std::thread::hardware_concurrency()),
          minimal_seconds / result.seconds, diff.c_str());
    }
    if (!ap && !stats && !compare && png.empty())
      std::printf(
          "rendered %s (%d x %d) in %.3f s; nothing written: add --png FILE, --ap or --stats\n",
          scene_path.c_str(), result.width, result.height, result.seconds);
    return 0;
  });
}
