// minimal_tracer SCENE.h [--png FILE [--ap]] [--size N]: renders a contest scene header and
// prints the picture to standard output in the contest's ASCII format, or writes it as a PNG
// (and prints it too with --ap).
#include <cstdio>
#include <string>

#include "06_minimal_tracer/command_lines.h"
#include "06_minimal_tracer/minimal_tracer.h"
#include "rt/camera.h"
#include "rt/cli.h"
#include "rt/error.h"
#include "rt/file.h"
#include "rt/image.h"

int main(int argc, char** argv) {
  return rt::run_main("minimal_tracer", [&] {
    rt::MinimalTracerArgs args;
    rt::CommandLine cli = rt::minimal_tracer_command_line(args);
    if (!cli.parse(argc, argv)) return 0;
    const std::string& scene_path = args.scene;
    const int size = args.size;
    std::string png = args.png;
    rt::require_distinct_files({{scene_path, "the scene file"}}, {{png, "the PNG"}});
    rt::ContestScene scene = rt::read_contest_scene(scene_path);
    if (size) scene.size = size;
    if (!png.empty()) png = rt::prepare_output_path(png);
    rt::RayCounts counts;
    const rt::ContestPicture picture = rt::render_minimal(scene, counts);
    if (png.empty() || args.ap) {
      const std::string text = rt::to_ascii_picture(picture);
      std::fwrite(text.data(), 1, text.size(), stdout);
    }
    if (!png.empty()) {
      rt::Image image(picture.size, picture.size);
      for (std::size_t i = 0; i < picture.values.size(); ++i)
        image.pixels()[i] = rt::to_colour(picture.values[i] / 255.0);
      rt::write_png(png, image, rt::PngEncoding::linear);
    }
    return 0;
  });
}
