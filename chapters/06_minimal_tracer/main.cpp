// Chapter 06: the contest's scene by the minimal tracer and by the course tracer, the lecture's
// shading preview, and the example scenes with the rays each effect costs.
#include <cstdio>

#include "06_minimal_tracer/minimal_tracer.h"
#include "06_minimal_tracer/tracer/tracer.h"
#include "rt/cli.h"
#include "rt/file.h"
#include "rt/image.h"

namespace {

double largest_difference(const rt::AsciiPicture& a, const rt::AsciiPicture& b) {
  return rt::difference(a, b).largest;
}

const std::string k_scenes = RT_CH06_SCENE_DIR;

rt::RenderOptions quiet_options(const rt::Scene& scene) {
  rt::RenderOptions options;
  options.progress = false;
  options.effects = rt::effects_needed(scene);
  return options;
}

// The lecture's preview, one picture a step: colour only, + diffuse, + specular.
struct PreviewStep {
  const char* file;
  rt::Shading shading;
  bool reflection;
};
constexpr PreviewStep k_preview_steps[] = {
    {"06_preview_colour.png", rt::Shading::colour_only, false},
    {"06_preview_diffuse.png", rt::Shading::full, false},
    {"06_preview_specular.png", rt::Shading::full, true}};

// The contest scene: the minimal tracer against the 1987 pictures, the course tracer against
// it; then the course tracer's picture at 256 x 256.
void compare_on_test1(const std::string& test1_png) {
  rt::ContestScene contest = rt::read_contest_scene(k_scenes + "/contest/test1.h");
  rt::RayCounts counts;
  const std::string reference_text = rt::read_file(k_scenes + "/contest/test1.double.ap");
  const std::string minimal_text = rt::to_ascii_picture(rt::render_minimal(contest, counts));
  const rt::AsciiPicture minimal = rt::parse_ascii_picture(minimal_text, "minimal");
  const rt::AsciiPicture reference_double =
      rt::parse_ascii_picture(reference_text, "test1.double.ap");
  const rt::AsciiPicture reference_1987 =
      rt::parse_ascii_picture(rt::read_file(k_scenes + "/contest/test1.ap"), "test1.ap");
  const rt::Scene test1 = rt::from_contest(contest);
  const rt::RenderOptions options = quiet_options(test1);
  const rt::AsciiPicture course = rt::parse_ascii_picture(
      rt::to_ascii_picture(rt::to_contest_picture(rt::render(test1, options))), "course");
  std::printf(
      "  test1 (32 x 32): minimal tracer %s test1.double.ap (largest difference %.0f), within %.0f "
      "of the 1987 "
      "test1.ap (the contest allowed 10); course tracer: largest difference to the minimal tracer "
      "%.0f\n",
      minimal_text == reference_text ? "reproduces" : "DIFFERS FROM",
      largest_difference(minimal, reference_double), largest_difference(minimal, reference_1987),
      largest_difference(minimal, course));
  contest.size = 256;
  rt::write_png(test1_png, rt::to_image(rt::render(rt::from_contest(contest), options)),
                rt::PngEncoding::linear);
}

void render_preview(const std::string& out_dir) {
  const rt::Scene preview = rt::read_scene(k_scenes + "/preview.json");
  for (const PreviewStep& step : k_preview_steps) {
    rt::RenderOptions o = quiet_options(preview);
    o.effects.reflection = step.reflection;
    o.effects.refraction = false;
    o.shading = step.shading;
    rt::write_png(rt::prepare_output_path(out_dir, step.file), rt::to_image(rt::render(preview, o)),
                  rt::PngEncoding::linear);
  }
}

// Effects only where the scene calls for them: the rays, and the same picture bit for bit.
// Returns the seconds the showcase took, whose picture it writes.
double compare_effects(const std::string& showcase_png) {
  std::printf("  effects: %-22s %-28s %-58s %s\n", "scene", "needs", "rays (auto)",
              "same as --effects all");
  double showcase_seconds = 0;
  for (const char* name : {"contest/test1.h", "showcase.json", "matte.json",
                           "mirrors_no_lights.json", "preview.json"}) {
    const rt::Scene scene = rt::read_scene(k_scenes + "/" + name);
    rt::RenderOptions automatic = quiet_options(scene), all = automatic;
    all.effects = rt::Effects::all();
    const rt::Render a = rt::render(scene, automatic), b = rt::render(scene, all);
    const rt::Effects& e = automatic.effects;
    std::printf("  effects: %-22s shadows %-3s refl. %-3s refr. %-3s %-58s %s (all: %llu rays)\n",
                name, e.shadows ? "yes" : "no", e.reflection ? "yes" : "no",
                e.refraction ? "yes" : "no", rt::ray_statistics(a.counts).c_str(),
                a.pixels == b.pixels ? "identical" : "DIFFERENT",
                (unsigned long long)b.counts.total());
    if (std::string(name) == "showcase.json") {
      rt::write_png(showcase_png, rt::to_image(a), rt::PngEncoding::linear);
      showcase_seconds = a.seconds;
    }
  }
  return showcase_seconds;
}

}  // namespace

int main(int argc, char** argv) {
  return rt::run_main("ch06_minimal_tracer", [&] {
    std::string out_dir = rt::k_default_image_dir;
    rt::CommandLine cli(
        "ch06_minimal_tracer",
        "Chapter 06: the minimal tracer, the course tracer, and effects only where needed.");
    cli.option("--out", out_dir, "DIR", "folder for the images (default: " + out_dir + ")");
    if (!cli.parse(argc, argv)) return 0;
    const std::string test1_png = rt::prepare_output_path(out_dir, "06_test1.png");
    const std::string showcase_png = rt::prepare_output_path(out_dir, "06_showcase.png");
    for (const PreviewStep& step : k_preview_steps)
      rt::prepare_output_path(out_dir, step.file);  // all before any work

    compare_on_test1(test1_png);
    render_preview(out_dir);
    const double showcase_seconds = compare_effects(showcase_png);
    std::printf(
        "ch06_minimal_tracer: test1 by both tracers, the preview and 4 example scenes -> %s, %s, "
        "... "
        "(showcase %d x %d in %.2f s)\n",
        test1_png.c_str(), showcase_png.c_str(), 400, 300, showcase_seconds);
    return 0;
  });
}
