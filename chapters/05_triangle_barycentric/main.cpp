// Chapter 05: a triangle whose colour is the barycentric blend of red, green and blue at its
// corners; then Cramer's rule against the implicit method and Moller-Trumbore: leaks, small
// triangles, and time.
#include <cstdio>
#include <vector>

#include "01_rays/render.h"
#include "04_triangle_implicit/triangle_cases.h"
#include "05_triangle_barycentric/moller_trumbore.h"
#include "05_triangle_barycentric/triangle_barycentric.h"
#include "rt/cli.h"
#include "rt/machine.h"
#include "rt/mesh.h"
#include "rt/timer.h"

namespace {

// Cramer's rule (this chapter) and the implicit method (chapter 04) as callables, so that the
// measurements below call each the same way as Moller-Trumbore.
constexpr auto cramer = [](const rt::Ray& r, const rt::Triangle& t, const rt::Interval& i) {
  return rt::intersect(r, t, i);
};
constexpr auto implicit = [](const rt::Ray& r, const rt::Triangle& t, const rt::Interval& i) {
  return rt::implicit::intersect(r, t, i);
};

// The chapter's picture: one triangle, coloured by its barycentric weights (alpha red, beta
// green, gamma blue).
rt::Image render_barycentric_triangle(int width, int height) {
  const rt::Triangle triangle{{-1.6, -1.1, 0}, {1.6, -1.1, 0}, {0, 1.5, 0}};
  const rt::CameraFrame camera =
      rt::camera_frame({{0, 0, 4}, {0, 0, 0}, {0, 1, 0}, 50, width, height});
  return rt::render(camera, [&](const rt::Ray& ray) {
    const rt::HitResult hit = rt::intersect(ray, triangle, rt::Interval::in_front());
    return hit ? rt::colour(hit->barycentric) : rt::colour(0.08f);
  });
}

// Small triangles: a ray straight through the centroid of triangles of shrinking size.
void print_small_triangles() {
  std::printf("  precision: a ray through the centroid of a triangle with edges of length s\n");
  for (double s : {1e-2, 1e-3, 1e-4, 1e-6}) {
    const rt::Triangle small{{0, 0, 0}, {s, 0, 0}, {0, s, 0}};
    const rt::Ray ray{{s / 3, s / 3, 1}, {0, 0, -1}};
    std::printf(
        "    s = %-6g  Moller-Trumbore: %-5s  Cramer (ours): %s\n", s,
        rt::intersect_moller_trumbore(ray, small, rt::Interval::in_front()) ? "hit" : "MISS",
        rt::intersect(ray, small, rt::Interval::in_front()) ? "hit" : "MISS");
  }
}

// Time: the same rays against a mesh, by each method.
void print_cost() {
  const rt::Mesh mesh = rt::icosphere(2, {0, 0, 0}, 1);
  std::vector<rt::Ray> rays;
  rt::Random random(0x05c0);
  for (int i = 0; i < 400; ++i)
    rays.push_back(
        {random.in_cube(0.5) + rt::vec3(0, 0, 3), rt::vec3(0, 0, -1) + random.in_cube(0.3)});
  const auto cost_ns = [&](auto&& intersect_one) {
    return rt::median_ns_per_test(7, rays, mesh.triangles.size(), [&](const rt::Ray& ray) {
      const auto hit = rt::intersect_mesh(ray, mesh, rt::Interval::in_front(), intersect_one);
      return hit ? hit->t : 0.0;
    });
  };
  const double mt_ns = cost_ns(rt::intersect_moller_trumbore), cramer_ns = cost_ns(cramer),
               implicit_ns = cost_ns(implicit);
  std::printf(
      "  cost: ns per ray-triangle test: Moller-Trumbore %.1f, Cramer (ours) %.1f, implicit "
      "(chapter 04) %.1f; "
      "implicit / Cramer %.2f (median of 7 runs over %zu tests; on %s)\n",
      mt_ns, cramer_ns, implicit_ns, implicit_ns / cramer_ns, rays.size() * mesh.triangles.size(),
      rt::machine_description().c_str());
}

}  // namespace

int main(int argc, char** argv) {
  return rt::run_main("ch05_triangle_barycentric", [&] {
    std::string out_dir = rt::k_default_image_dir;
    int width = 320, height = 240;
    rt::CommandLine cli("ch05_triangle_barycentric",
                        "Chapter 05: barycentric coordinates and Cramer's rule.");
    cli.picture_options(out_dir, width, height);
    if (!cli.parse(argc, argv)) return 0;
    const std::string path = rt::prepare_output_path(out_dir, "05_barycentric_triangle.png");

    rt::Timer timer;
    const rt::Image image = render_barycentric_triangle(width, height);
    const double render_ms = timer.milliseconds();
    rt::write_png(path, image);

    rt::print_leak_table("Moller-Trumbore", rt::intersect_moller_trumbore, "Cramer (ours)", cramer,
                         16);
    print_small_triangles();
    print_cost();
    std::printf(
        "ch05_triangle_barycentric: one triangle, %d x %d rays, colours blended by barycentric "
        "weights -> %s in %.0f ms\n",
        width, height, path.c_str(), render_ms);
    return 0;
  });
}
