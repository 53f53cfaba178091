// Chapter 02: a few spheres, "colour only" and as normals; then a small sphere far away, where
// the textbook formula frays the silhouette and the careful one does not.
#include <cstdio>
#include <vector>

#include "01_rays/render.h"
#include "02_sphere/sphere.h"
#include "02_sphere/sphere_cases.h"
#include "rt/cli.h"
#include "rt/machine.h"
#include "rt/search.h"
#include "rt/timer.h"

namespace {

struct ColouredSphere {
  rt::Sphere sphere;
  rt::colour colour;
};

const std::vector<ColouredSphere> k_scene = {
    {{{0, 0, 0}, 1.0}, {0.9f, 0.2f, 0.2f}},
    {{{-2.2, -0.4, -1.0}, 0.6}, {0.2f, 0.7f, 0.3f}},
    {{{1.9, -0.6, 0.8}, 0.4}, {0.2f, 0.4f, 0.9f}},
    {{{0.3, -101.0, 0}, 100.0}, {0.8f, 0.8f, 0.6f}},  // a big sphere as the ground
};
const rt::colour k_background{0.55f, 0.7f, 0.9f};

// The nearest hit over all spheres (rt::nearest, search.h: each sphere is asked only for a hit
// nearer than the nearest so far) and that sphere's colour.
template <class Intersect>
std::optional<std::pair<rt::Hit, rt::colour>> nearest(const rt::Ray& ray, Intersect&& intersect) {
  const std::optional<rt::NearestHit> found = rt::nearest(
      k_scene.size(), rt::Interval::in_front(), [&](std::size_t id, const rt::Interval& interval) {
        return intersect(ray, k_scene[id].sphere, interval);
      });
  if (!found) return std::nullopt;
  return std::pair{found->hit, k_scene[found->id].colour};
}

// The hard cases of sphere_cases.h (the tests' sets), textbook against the solution.
template <class Intersect>
void print_hard_cases(Intersect&& solution) {
  std::printf(
      "  precision: the hard cases (same seeded sets as the tests; reference in double-double)\n");
  std::printf("    %-52s %12s %12s\n", "case", "textbook", "stable");
  const auto decisions = [&](const char* name, const std::vector<rt::SphereCase>& cases) {
    std::printf("    %-52s %7d/%-4zu %7d/%-4zu\n", name,
                rt::wrong_decisions(cases, rt::intersect_textbook), cases.size(),
                rt::wrong_decisions(cases, solution), cases.size());
  };
  const auto errors = [&](const char* name, const std::vector<rt::SphereCase>& cases) {
    std::printf("    %-52s %12.2g %12.2g\n", name,
                rt::worst_relative_error(cases, false, rt::intersect_textbook),
                rt::worst_relative_error(cases, false, solution));
  };
  decisions("far sphere r 1e-3 at 1e6: wrong hit/miss",
            rt::far_sphere_cases(1e6, 1e-3, 2000, 0x02f4a));
  decisions("far sphere r 1 at 1e8: wrong hit/miss", rt::far_sphere_cases(1e8, 1.0, 2000, 0x02f4a));
  decisions("grazing, 1e4 to 1e5 radii away: wrong hit/miss", rt::grazing_cases(4000, 0x026a2));
  errors("origin 1e-9 r off the surface: rel. error of t",
         rt::near_surface_cases(1.0, 1e-9, 300, 0x02ba1));
  errors("origin on the surface: rel. error of the tiny t",
         rt::near_surface_cases(10, 0, 1000, 0x02ba2));
  errors("ground r 6.4e6, eye 0.5 to 2 above: rel. error of t",
         rt::ground_cases(6.4e6, 500, 0x02a7d));
  errors("ground r 1e9, eye 0.5 to 2 above: rel. error of t", rt::ground_cases(1e9, 500, 0x02a7d));
}

// The solution as a callable that the templates below can take (rt::intersect is overloaded).
const auto k_solution = [](const rt::Ray& r, const rt::Sphere& s, const rt::Interval& i) {
  return rt::intersect(r, s, i);
};

// A sphere of radius 1 at a distance of 1e8, filling two thirds of a very narrow view, by the
// textbook formula and by the solution: pixels coloured by right and wrong decisions.
struct FarSphere {
  rt::Image textbook, stable;
  int wrong_textbook = 0, wrong_stable = 0;
  static constexpr int k_size = 128;
};

FarSphere render_far_sphere() {
  const rt::Sphere far{{0, 0, -1e8}, 1.0};
  const rt::CameraFrame camera = rt::camera_frame({{0, 0, 0},
                                                   far.centre,
                                                   {0, 1, 0},
                                                   2 * std::atan(1.5e-8) * 180 / rt::k_pi,
                                                   FarSphere::k_size,
                                                   FarSphere::k_size});
  const auto picture = [&](auto&& intersect_far, int& wrong) {
    return rt::render(camera, [&](const rt::Ray& ray) {
      const bool truth = rt::reference_sphere_roots(ray, far).real_roots;
      const bool hit = intersect_far(ray, far, rt::Interval::in_front()).has_value();
      wrong += hit != truth;
      return hit == truth ? (hit ? rt::colour(0.9f, 0.2f, 0.2f) : rt::colour(0.1f))
                          : (hit ? rt::colour(1, 1, 0) : rt::colour(0.2f, 0.4f, 1.0f));
    });
  };
  FarSphere out;
  out.textbook = picture(rt::intersect_textbook, out.wrong_textbook);
  out.stable = picture(k_solution, out.wrong_stable);
  return out;
}

// What the care costs: both variants on the same rays (every other primary ray of the picture),
// median of 7 runs, ns per ray-sphere test: {textbook, stable, tests per run}.
struct Cost {
  double textbook_ns, stable_ns;
  std::size_t tests;
};

Cost measure_cost(const rt::CameraFrame& camera, int width, int height) {
  std::vector<rt::Ray> rays;
  for (int y = 0; y < height; y += 2)
    for (int x = 0; x < width; x += 2) rays.push_back(rt::primary_ray(camera, x, y));
  const auto cost_ns = [&](auto&& intersect_one) {
    return rt::median_ns_per_test(7, rays, k_scene.size(), [&](const rt::Ray& ray) {
      double t = 0;
      for (const ColouredSphere& s : k_scene)
        if (auto hit = intersect_one(ray, s.sphere, rt::Interval::in_front())) t += hit->t;
      return t;
    });
  };
  return {cost_ns(rt::intersect_textbook), cost_ns(k_solution), rays.size() * k_scene.size()};
}

}  // namespace

int main(int argc, char** argv) {
  return rt::run_main("ch02_sphere", [&] {
    std::string out_dir = rt::k_default_image_dir;
    int width = 400, height = 300;
    rt::CommandLine cli(
        "ch02_sphere",
        "Chapter 02: ray-sphere intersection, and where the textbook formula breaks.");
    cli.picture_options(out_dir, width, height);
    if (!cli.parse(argc, argv)) return 0;
    const std::string colour_path = rt::prepare_output_path(out_dir, "02_spheres_colour.png");
    const std::string normals_path = rt::prepare_output_path(out_dir, "02_spheres_normals.png");
    const std::string far_textbook_path =
        rt::prepare_output_path(out_dir, "02_far_sphere_textbook.png");
    const std::string far_stable_path =
        rt::prepare_output_path(out_dir, "02_far_sphere_stable.png");

    rt::Timer timer;
    const rt::CameraFrame camera =
        rt::camera_frame({{0, 1.2, 6}, {0, -0.2, 0}, {0, 1, 0}, 40, width, height});
    const rt::Image colour = rt::render(camera, [&](const rt::Ray& ray) {
      const auto hit = nearest(ray, k_solution);
      return hit ? hit->second : k_background;
    });
    const rt::Image normals = rt::render(camera, [&](const rt::Ray& ray) {
      const auto hit = nearest(ray, k_solution);
      return hit ? rt::colour(0.5 * (hit->first.normal + 1.0)) : rt::colour(0);
    });
    const FarSphere far = render_far_sphere();
    const double render_ms = timer.milliseconds();
    const Cost cost = measure_cost(camera, width, height);

    rt::write_png(colour_path, colour);
    rt::write_png(normals_path, normals, rt::PngEncoding::linear);
    rt::write_png(far_textbook_path, far.textbook);
    rt::write_png(far_stable_path, far.stable);
    std::printf(
        "  precision: sphere r = 1 at distance 1e8, %d x %d rays across its silhouette: textbook "
        "wrong on %d, "
        "stable wrong on %d (against a double-double reference)\n",
        FarSphere::k_size, FarSphere::k_size, far.wrong_textbook, far.wrong_stable);
    print_hard_cases(k_solution);
    std::printf(
        "  cost: %.1f ns per ray-sphere test textbook, %.1f ns stable (ratio %.2f; median of 7 "
        "runs over %zu "
        "tests; on %s)\n",
        cost.textbook_ns, cost.stable_ns, cost.stable_ns / cost.textbook_ns, cost.tests,
        rt::machine_description().c_str());
    std::printf("ch02_sphere: %zu spheres, %d x %d rays, colour and normals -> %s, %s in %.0f ms\n",
                k_scene.size(), width, height, colour_path.c_str(), normals_path.c_str(),
                render_ms);
    return 0;
  });
}
