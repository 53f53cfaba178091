// Chapter 04: closed triangle meshes (icospheres) hit the implicit way, coloured by their
// facet normals; then the leak rates of the textbook implicit method and the watertight one.
#include <cstdio>
#include <vector>

#include "01_rays/render.h"
#include "02_sphere/sphere.h"
#include "04_triangle_implicit/triangle_cases.h"
#include "04_triangle_implicit/triangle_implicit.h"
#include "rt/cli.h"
#include "rt/mesh.h"
#include "rt/search.h"
#include "rt/timer.h"

namespace {

// Chapter 04's watertight test as a callable, so that the meshes and the leak count call it
// the same way as the textbook one.
constexpr auto implicit = [](const rt::Ray& r, const rt::Triangle& t, const rt::Interval& i) {
  return rt::implicit::intersect(r, t, i);
};

// A mesh and a bounding sphere that skips rays that miss it.
struct Body {
  rt::Mesh mesh;
  rt::Sphere bound;
};

// Two icospheres, 80 and 320 triangles.
std::vector<Body> icosphere_bodies() {
  return {{rt::icosphere(1, {-1.1, 0, 0}, 1), {{-1.1, 0, 0}, 1.0001}},
          {rt::icosphere(2, {1.1, 0, 0}, 1), {{1.1, 0, 0}, 1.0001}}};
}

struct Picture {
  rt::Image image;
  long tests = 0;  // ray-triangle tests made
};

// The bodies coloured by their facet normals.
Picture render_bodies(const std::vector<Body>& bodies, int width, int height) {
  Picture out;
  const rt::CameraFrame camera =
      rt::camera_frame({{0, 1.5, 5.5}, {0, 0, 0}, {0, 1, 0}, 40, width, height});
  out.image = rt::render(camera, [&](const rt::Ray& ray) {
    const std::optional<rt::NearestHit> nearest = rt::nearest(
        bodies.size(), rt::Interval::in_front(), [&](std::size_t id, const rt::Interval& interval) {
          const Body& body = bodies[id];
          if (!rt::intersect(ray, body.bound, rt::Interval::in_front())) return rt::HitResult();
          out.tests += long(body.mesh.triangles.size());
          return rt::intersect_mesh(ray, body.mesh, interval, implicit);
        });
    return nearest ? rt::colour(0.5 * (nearest->hit.normal + 1.0)) : rt::colour(0.08f);
  });
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  return rt::run_main("ch04_triangle_implicit", [&] {
    std::string out_dir = rt::k_default_image_dir;
    int width = 320, height = 240;
    rt::CommandLine cli(
        "ch04_triangle_implicit",
        "Chapter 04: ray-triangle, the implicit way: closed meshes and their seams.");
    cli.picture_options(out_dir, width, height);
    if (!cli.parse(argc, argv)) return 0;
    const std::string path = rt::prepare_output_path(out_dir, "04_icospheres.png");

    const std::vector<Body> bodies = icosphere_bodies();
    rt::Timer timer;
    const Picture picture = render_bodies(bodies, width, height);
    const double render_ms = timer.milliseconds();
    rt::write_png(path, picture.image, rt::PngEncoding::linear);

    rt::print_leak_table("textbook", rt::intersect_implicit_textbook, "watertight", implicit, 14);
    std::printf(
        "ch04_triangle_implicit: %zu + %zu triangles, %d x %d rays, %ld ray-triangle tests -> %s "
        "in %.0f ms\n",
        bodies[0].mesh.triangles.size(), bodies[1].mesh.triangles.size(), width, height,
        picture.tests, path.c_str(), render_ms);
    return 0;
  });
}
