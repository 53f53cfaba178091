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

namespace {

// What the command line asks for, with --png and --diff made paths to write (their folders
// created) once the scene is read.
struct Job {
  rt::TracerArgs args;
  std::string png, diff;
};

// Set up: the scene, read only after the outputs are known not to replace it, and the
// options that depend on its kind checked.
rt::Scene read_scene_for(Job& job, const rt::ObjectKinds& more, const rt::MeshSources& meshes) {
  const rt::TracerArgs& args = job.args;
  // Before anything is read or written: --png scene.h would replace the scene with a picture.
  rt::require_distinct_files(
      {{args.scene, "the scene file"}},
      {{job.png, "--png"},
       {args.compare ? (job.diff.empty() ? rt::k_default_image_dir + "/difference.png" : job.diff)
                     : "",
        "--diff"}});
  rt::Scene scene = rt::read_scene(args.scene, more, meshes);
  if (args.size) {
    if (!scene.contest_size)
      throw rt::usage_error(
          "--size works for contest scenes; a JSON scene sets camera.width and height");
    scene.contest_size = args.size;
  }
  if (!job.png.empty()) job.png = rt::prepare_output_path(job.png);
  if (args.compare) {
    if (!scene.contest_size)
      throw rt::usage_error(
          "--compare needs a contest scene (.h): the minimal tracer reads only those");
    job.diff = job.diff.empty() ? rt::prepare_output_path(rt::k_default_image_dir, "difference.png")
                                : rt::prepare_output_path(job.diff);
  }
  return scene;
}

// --accel: every object in turn ("list"), or a search the linking chapter offers.
std::unique_ptr<rt::SceneSearch> make_search(const rt::TracerArgs& args, const rt::Scene& scene,
                                             const rt::SceneSearches& searches) {
  const bool filters = !args.no_filters;
  if (args.accel == "list") return std::make_unique<rt::ListSearch>(scene, filters);
  const auto maker = searches.find(args.accel);
  if (maker == searches.end())
    throw rt::usage_error("--accel " + args.accel + ": not in this build; expected --accel list");
  return maker->second(scene, filters);
}

// Render: --effects, --threads and --shading as options of rt::render.
rt::RenderOptions render_options(const rt::TracerArgs& args, const rt::Scene& scene,
                                 const rt::SceneSearch& search) {
  rt::RenderOptions options;
  options.search = &search;
  options.effects = args.effects == "all" ? rt::Effects::all() : rt::effects_needed(scene);
  options.threads = args.threads;
  if (args.shading == "colour") options.shading = rt::Shading::colour_only;
  if (args.shading == "diffuse") options.effects.reflection = options.effects.refraction = false;
  if (args.shading == "specular") options.effects.refraction = false;
  return options;
}

// --compare: the minimal tracer on the same contest scene, how far the two pictures differ,
// and the difference picture.
void compare_with_minimal(const Job& job, const rt::Scene& scene, const rt::Render& result) {
  rt::ContestScene contest = rt::read_contest_scene(job.args.scene);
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
  rt::write_png(job.diff, rt::difference_image(ia, ib, 10), rt::PngEncoding::linear);
  const int threads = job.args.threads;
  std::printf(
      "compare %s (%d x %d): largest difference %.0f, %zu of %zu values differ, PSNR %.1f dB; "
      "minimal tracer "
      "%.3f s (1 thread), course tracer %.3f s (%d threads): %.2fx; difference x10 -> %s\n",
      job.args.scene.c_str(), a.width, a.height, largest, differing, a.values.size(), d.psnr,
      minimal_seconds, result.seconds, threads ? threads : int(std::thread::hardware_concurrency()),
      minimal_seconds / result.seconds, job.diff.c_str());
}

}  // namespace

int rt::tracer_main(int argc, char** argv, const ObjectKinds& more, const MeshSources& meshes,
                    const SceneSearches& searches) {
  return rt::run_main("tracer", [&] {
    Job job;
    rt::CommandLine cli = rt::tracer_command_line(job.args);
    if (!cli.parse(argc, argv)) return 0;
    const rt::TracerArgs& args = job.args;
    job.png = args.png;
    job.diff = args.diff;

    const rt::Scene scene = read_scene_for(job, more, meshes);
    const std::unique_ptr<rt::SceneSearch> search = make_search(args, scene, searches);
    const rt::Render result = rt::render(scene, render_options(args, scene, *search));

    // Write: the contest's ASCII picture, the PNG, the statistics, the comparison.
    if (args.ap) {
      const std::string text = rt::to_ascii_picture(rt::to_contest_picture(result));
      std::fwrite(text.data(), 1, text.size(), stdout);
    }
    if (!job.png.empty()) rt::write_png(job.png, rt::to_image(result), rt::PngEncoding::linear);
    if (args.stats)
      std::fprintf(args.ap ? stderr : stdout, "%s\n%s\n", rt::ray_statistics(result.counts).c_str(),
                   search->statistics().c_str());
    if (args.compare) compare_with_minimal(job, scene, result);
    if (!args.ap && !args.stats && !args.compare && job.png.empty())
      std::printf(
          "rendered %s (%d x %d) in %.3f s; nothing written: add --png FILE, --ap or --stats\n",
          args.scene.c_str(), result.width, result.height, result.seconds);
    return 0;
  });
}
