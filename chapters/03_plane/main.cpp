// Chapter 03: spheres standing on a plane, the plane checkered in its own coordinates, and
// the depth of every pixel; then the plain division against the guarded one.
#include <cmath>
#include <cstdio>
#include <vector>

#include "01_rays/render.h"
#include "02_sphere/sphere.h"
#include "03_plane/plane.h"
#include "03_plane/plane_cases.h"
#include "rt/basis.h"
#include "rt/cli.h"
#include "rt/machine.h"
#include "rt/search.h"
#include "rt/timer.h"

namespace {

const rt::Plane k_ground{{0, 1, 0}, -1};  // y = -1
const std::vector<std::pair<rt::Sphere, rt::colour>> k_spheres = {
    {{{0, 0, 0}, 1.0}, {0.9f, 0.2f, 0.2f}},
    {{{-2.2, -0.4, -1.0}, 0.6}, {0.2f, 0.7f, 0.3f}},
    {{{1.9, -0.6, 0.8}, 0.4}, {0.2f, 0.4f, 0.9f}},
};
const rt::colour k_background{0.55f, 0.7f, 0.9f};

struct SceneHit {
  rt::Hit hit;
  rt::colour colour;
};

// The nearest hit (rt::nearest, search.h) among the spheres, then the ground plane: ids
// 0 .. n - 1 are the spheres, n the plane.
std::optional<SceneHit> nearest(const rt::Ray& ray) {
  const std::optional<rt::NearestHit> found =
      rt::nearest(k_spheres.size() + 1, rt::Interval::in_front(),
                  [&](std::size_t id, const rt::Interval& interval) {
                    return id < k_spheres.size() ? rt::intersect(ray, k_spheres[id].first, interval)
                                                 : rt::intersect(ray, k_ground, interval);
                  });
  if (!found) return std::nullopt;
  if (found->id < k_spheres.size()) return SceneHit{found->hit, k_spheres[found->id].second};
  // A checkerboard in the plane's own coordinates: unit squares along its tangents.
  const rt::Hit& hit = found->hit;
  const rt::Basis frame = rt::orthonormal_basis(hit.normal);
  const long u = long(std::floor(glm::dot(hit.point, frame.tangent)));
  const long v = long(std::floor(glm::dot(hit.point, frame.bitangent)));
  return SceneHit{hit, (u + v) % 2 == 0 ? rt::colour(0.85f) : rt::colour(0.25f)};
}

// Chapter 03's own plane test as a callable, so that the measurements below call it the same
// way as the plain division.
constexpr auto guarded = [](const rt::Ray& r, const rt::Plane& p, const rt::Interval& i) {
  return rt::intersect(r, p, i);
};

rt::CameraFrame scene_camera(int width, int height) {
  return rt::camera_frame({{0, 1.2, 6}, {0, -0.2, 0}, {0, 1, 0}, 40, width, height});
}

struct Pictures {
  rt::Image colour, depth;
};

// The scene in colour, and its depth: the distance t (the directions are unit length),
// 1 / (1 + t / 4) so that near is bright, far fades to black and a miss (infinitely far) is
// black.
Pictures render_pictures(const rt::CameraFrame& camera) {
  Pictures out;
  out.colour = rt::render(camera, [](const rt::Ray& ray) {
    const auto hit = nearest(ray);
    return hit ? hit->colour : k_background;
  });
  out.depth = rt::render(camera, [](const rt::Ray& ray) {
    const auto hit = nearest(ray);
    return rt::colour(hit ? float(1 / (1 + hit->hit.t / 4)) : 0.0f);
  });
  return out;
}

// The hard cases: the plain division against the guarded one.
void print_precision() {
  std::printf(
      "  precision: the hard cases (same seeded sets as the tests; reference in "
      "double-double)\n");
  std::printf("    %-56s %10s %10s\n", "largest relative error of t", "plain", "guarded");
  const auto row = [&](const char* name, const std::vector<rt::PlaneCase>& cases) {
    std::printf("    %-56s %10.2g %10.2g\n", name,
                rt::worst_relative_error(cases, rt::intersect_plain),
                rt::worst_relative_error(cases, guarded));
  };
  row("grazing: n.dir from 1e-12 to 1e-6 (hits 1e6 to 1e12 away)",
      rt::grazing_plane_cases(2000, 0x03a1));
  row("origin a hair (1e-15 to 1e-9 of its size) off a far plane",
      rt::near_plane_origin_cases(2000, 0x03a2));
  row("normals 1e-300 to 1e-150 and 1e150 to 1e300 long", rt::extreme_normal_cases(2000, 0x03a3));
  const rt::Ray parallel{{0, 0, 0}, {1, 0, -0.0}};
  const rt::Plane plane_z{{0, 0, 1}, 1};  // z = 1; the ray runs along z = 0
  const auto parallel_hit =
      rt::intersect_plain(parallel, plane_z, rt::Interval::closed(0, rt::k_infinity));
  std::printf(
      "    parallel ray, interval [0, inf]: plain reports %s, guarded %s\n",
      parallel_hit ? ("a hit at t = " + std::to_string(parallel_hit->t)).c_str() : "a miss",
      guarded(parallel, plane_z, rt::Interval::closed(0, rt::k_infinity)) ? "a hit" : "a miss");
}

// Time: every other pixel's primary ray against the ground, by each method.
void print_cost(const rt::CameraFrame& camera, int width, int height) {
  std::vector<rt::Ray> rays;
  for (int y = 0; y < height; y += 2)
    for (int x = 0; x < width; x += 2) rays.push_back(rt::primary_ray(camera, x, y));
  const auto cost_ns = [&](auto&& intersect_one) {
    return rt::median_ns_per_test(7, rays, 1, [&](const rt::Ray& ray) {
      const auto hit = intersect_one(ray, k_ground, rt::Interval::in_front());
      return hit ? hit->t : 0.0;
    });
  };
  const double plain_ns = cost_ns(rt::intersect_plain), guarded_ns = cost_ns(guarded);
  std::printf(
      "  cost: %.1f ns per ray-plane test plain, %.1f ns guarded (ratio %.2f; median of 7 runs "
      "over %zu "
      "tests; on %s)\n",
      plain_ns, guarded_ns, guarded_ns / plain_ns, rays.size(), rt::machine_description().c_str());
}

}  // namespace

int main(int argc, char** argv) {
  return rt::run_main("ch03_plane", [&] {
    std::string out_dir = rt::k_default_image_dir;
    int width = 400, height = 300;
    rt::CommandLine cli(
        "ch03_plane",
        "Chapter 03: ray-plane intersection; spheres on a checkered plane, and depth.");
    cli.picture_options(out_dir, width, height);
    if (!cli.parse(argc, argv)) return 0;
    const std::string colour_path = rt::prepare_output_path(out_dir, "03_spheres_on_plane.png");
    const std::string depth_path = rt::prepare_output_path(out_dir, "03_depth.png");

    rt::Timer timer;
    const rt::CameraFrame camera = scene_camera(width, height);
    const Pictures pictures = render_pictures(camera);
    const double render_ms = timer.milliseconds();
    rt::write_png(colour_path, pictures.colour);
    rt::write_png(depth_path, pictures.depth, rt::PngEncoding::linear);

    print_precision();
    print_cost(camera, width, height);
    std::printf("ch03_plane: %zu spheres on a plane, %d x %d rays -> %s, %s in %.0f ms\n",
                k_spheres.size(), width, height, colour_path.c_str(), depth_path.c_str(),
                render_ms);
    return 0;
  });
}
