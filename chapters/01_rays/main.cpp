// Chapter 01: every pixel's primary ray, shown as a colour (x, y, z of the direction mapped
// from [-1, 1] to [0, 1]), and a few rays printed as numbers.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "01_rays/rays.h"
#include "01_rays/render.h"
#include "rt/cli.h"
#include "rt/image.h"
#include "rt/timer.h"

int main(int argc, char** argv) {
  return rt::run_main("ch01_rays", [&] {
    std::string out_dir = rt::k_default_image_dir;
    rt::CameraSpec spec;  // at the origin, looking down -z, y up, 60 degrees
    spec.width = 320;
    spec.height = 240;
    rt::CommandLine cli("ch01_rays", "Chapter 01: primary rays of a pinhole camera, as colours.");
    cli.picture_options(out_dir, spec.width, spec.height);
    if (!cli.parse(argc, argv)) return 0;
    const std::string path = rt::prepare_output_path(out_dir, "01_ray_directions.png");

    rt::Timer timer;
    const rt::CameraFrame camera = rt::camera_frame(spec);
    const rt::Image image = rt::render(
        camera, [](const rt::Ray& ray) { return rt::colour(0.5 * (ray.direction + 1.0)); });
    const double ms = timer.milliseconds();

    // Precision: how far from unit length the normalized directions are, and why angles
    // between nearly parallel rays are measured with atan2, not acos.
    double worst_length_error = 0;
    for (int y = 0; y < spec.height; ++y)
      for (int x = 0; x < spec.width; ++x)
        worst_length_error = std::max(
            worst_length_error, std::abs(glm::length(rt::primary_ray(camera, x, y).direction) - 1));
    const rt::vec3 a{0, 0, -1}, b = glm::normalize(rt::vec3(1e-9, 0, -1));  // 1e-9 rad apart
    std::printf("  precision: max | |direction| - 1 | = %.2g (%.1f ulp of 1.0)\n",
                worst_length_error, worst_length_error / rt::k_epsilon);
    std::printf(
        "  precision: two rays 1e-9 rad apart: acos(a.b) = %.3g rad, atan2(|a x b|, a.b) = %.3g "
        "rad\n",
        std::acos(glm::dot(a, b)), std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b)));
    rt::write_png(path, image, rt::PngEncoding::linear);

    const struct {
      const char* name;
      int x, y;
    } samples[] = {{"top-left", 0, 0},
                   {"centre", spec.width / 2, spec.height / 2},
                   {"bottom-right", spec.width - 1, spec.height - 1}};
    for (const auto& s : samples) {
      const rt::Ray r = rt::primary_ray(camera, s.x, s.y);
      const rt::vec3 p = rt::point_at(r, 1.0);
      std::printf(
          "  %-12s pixel (%3d, %3d): direction (%+.4f, %+.4f, %+.4f), r(1) = (%+.4f, %+.4f, "
          "%+.4f)\n",
          s.name, s.x, s.y, r.direction.x, r.direction.y, r.direction.z, p.x, p.y, p.z);
    }
    std::printf("ch01_rays: %d primary rays (%d x %d, %g deg vertical fov) -> %s in %.1f ms\n",
                spec.width * spec.height, spec.width, spec.height, spec.vertical_fov_degrees,
                path.c_str(), ms);
    return 0;
  });
}
