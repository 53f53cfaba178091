// Chapter 07: cylinders, cones and tori. Renders each one's normals, the torus by the careful
// method and by the closed form from far away, and a scene with every primitive in the course
// tracer; prints how far the closed-form quartic is off on the hard cases, and what each costs.
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "01_rays/render.h"
#include "06_minimal_tracer/tracer/tracer.h"
#include "07_more_primitives/more_primitives.h"
#include "07_more_primitives/primitive_cases.h"
#include "rt/cli.h"
#include "rt/search.h"
#include "rt/timer.h"

namespace {

// The normal as a colour; a back face (seen from inside an open tube) darker.
rt::colour normal_colour(const rt::HitResult& hit) {
  if (!hit) return rt::colour(0.08f);
  const rt::colour c = rt::colour(0.5 * (hit->normal + rt::vec3(1)));
  return hit->front_face ? c : 0.45f * c;
}

// The exercise: a capped cylinder, an open tube (its inside darker), and a cone, by normals.
rt::Image render_exercise_shapes(int width, int height) {
  const rt::Cylinder capped{{-1.9, -0.9, 0}, {-1.3, 0.9, -0.4}, 0.55, true};
  const rt::Cylinder tube{{-0.3, -0.8, 0.6}, {0.5, 0.8, -0.6}, 0.5, false};
  const rt::Cone cone{{1.8, 1.0, 0}, {1.8, -0.9, 0.3}, 0.7, true};
  const rt::CameraFrame camera =
      rt::camera_frame({{0, 0.6, 5}, {0, 0, 0}, {0, 1, 0}, 45, width, height});
  return rt::render(camera, [&](const rt::Ray& ray) {
    const std::optional<rt::NearestHit> found =
        rt::nearest(3, rt::Interval::in_front(), [&](std::size_t id, const rt::Interval& interval) {
          return id == 0   ? rt::intersect(ray, capped, interval)
                 : id == 1 ? rt::intersect(ray, tube, interval)
                           : rt::intersect(ray, cone, interval);
        });
    return normal_colour(found ? rt::HitResult(found->hit) : std::nullopt);
  });
}

// A torus edge-on from 1e4 away, with a narrow field of view so that it fills the picture:
// the careful method and the closed form on the same rays, and the pixels where the closed
// form disagrees (a miss where the careful one hits, or a hit where it misses).
struct FarTorus {
  rt::Image careful, closed_form;
  int closed_missing = 0, closed_invented = 0;
};

FarTorus render_far_torus(int width, int height) {
  const rt::Torus ring{{0, 0, 0}, {0, 0.3, 1}, 1, 0.25};
  const rt::real distance = 1e4;
  const rt::CameraFrame camera = rt::camera_frame({{0, -distance, 0.2},
                                                   {0, 0, 0},
                                                   {0, 0, 1},
                                                   2 * std::atan(0.9 / distance) * (180 / rt::k_pi),
                                                   width,
                                                   height});
  FarTorus out;
  const auto picture = [&](rt::TorusIntersect method) {
    return rt::render(camera, [&](const rt::Ray& ray) {
      const rt::HitResult careful = rt::intersect(ray, ring, rt::Interval::in_front());
      const rt::HitResult hit = method(ray, ring, rt::Interval::in_front());
      out.closed_missing += careful && !hit;
      out.closed_invented += !careful && hit;
      return normal_colour(hit);
    });
  };
  out.careful = picture(rt::intersect);
  out.closed_form = picture(rt::intersect_closed_form);
  return out;
}

// Every primitive in the course tracer.
rt::Render render_all_primitives() {
  const rt::Scene scene = rt::read_scene(std::string(RT_CH07_SCENE_DIR) + "/more_primitives.json",
                                         rt::more_primitive_kinds());
  rt::RenderOptions options;
  options.effects = rt::effects_needed(scene);
  options.progress = false;
  return rt::render(scene, options);
}

constexpr std::uint64_t k_seed = 0x07;

// The precision table of the page: rays aimed at torus surface points, both methods.
void print_torus_precision(const FarTorus& far, int width, int height) {
  constexpr int k_rays = 2000;
  std::printf(
      "  precision: rays aimed at torus surface points (%d per case): wrong = missed or hit beyond "
      "the aim "
      "point;\n  distance = |distance of the hit point to the surface| / r\n",
      k_rays);
  std::printf("    %-42s | %-34s | %s\n", "case", "careful (bracketing + polish)",
              "closed form (Ferrari)");
  std::printf("    %-42s | %6s %13s %13s | %6s %13s %13s\n", "", "wrong", "median", "max", "wrong",
              "median", "max");
  for (const rt::TorusCase& c : rt::torus_cases()) {
    const rt::TorusScore a = rt::score(c, rt::intersect, k_rays, k_seed),
                         b = rt::score(c, rt::intersect_closed_form, k_rays, k_seed);
    std::printf("    %-42s | %5.1f%% %13.2e %13.2e | %5.1f%% %13.2e %13.2e\n", c.name.c_str(),
                100.0 * a.wrong / a.rays, a.median_distance, a.max_distance,
                100.0 * b.wrong / b.rays, b.median_distance, b.max_distance);
  }
  std::printf(
      "  precision: torus edge-on from 1e4 (%d x %d pixels): the closed form misses %d of the "
      "careful "
      "method's hits and reports %d hits where it finds none\n",
      width, height, far.closed_missing, far.closed_invented);
}

// Time: the same aimed rays, each method.
void print_torus_cost() {
  const rt::TorusCase regular = rt::torus_cases()[0];
  const std::vector<rt::AimedRay> rays =
      rt::rays_at_torus(regular.torus, regular.eye, 4096, k_seed);
  const auto cost = [&](rt::TorusIntersect method) {
    return rt::median_ns_per_test(5, rays, 1, [&](const rt::AimedRay& a) {
      const rt::HitResult h = method(a.ray, regular.torus, rt::Interval::in_front());
      return h ? h->t : 0.0;
    });
  };
  const double careful_ns = cost(rt::intersect), closed_ns = cost(rt::intersect_closed_form);
  std::printf(
      "  time: torus test, median of 5 runs over %zu rays: careful %.0f ns, closed form %.0f ns "
      "(careful "
      "costs %.2fx)\n",
      rays.size(), careful_ns, closed_ns, careful_ns / closed_ns);
}

}  // namespace

int main(int argc, char** argv) {
  return rt::run_main("ch07_more_primitives", [&] {
    std::string out_dir = rt::k_default_image_dir;
    int width = 320, height = 240;
    rt::CommandLine cli("ch07_more_primitives", "Chapter 07: cylinders, cones and tori.");
    cli.picture_options(out_dir, width, height);
    if (!cli.parse(argc, argv)) return 0;
    const std::string cylinder_png = rt::prepare_output_path(out_dir, "07_cylinder_cone.png");
    const std::string robust_png = rt::prepare_output_path(out_dir, "07_torus_far_robust.png");
    const std::string closed_png = rt::prepare_output_path(out_dir, "07_torus_far_closed_form.png");
    const std::string scene_png = rt::prepare_output_path(out_dir, "07_all_primitives.png");
    rt::Timer timer;

    rt::write_png(cylinder_png, render_exercise_shapes(width, height));
    const FarTorus far = render_far_torus(width, height);
    rt::write_png(robust_png, far.careful);
    rt::write_png(closed_png, far.closed_form);
    const rt::Render all = render_all_primitives();
    rt::write_png(scene_png, rt::to_image(all), rt::PngEncoding::linear);
    print_torus_precision(far, width, height);
    print_torus_cost();
    std::printf("ch07_more_primitives: wrote %s, %s, %s, %s (%s) in %.0f ms\n",
                cylinder_png.c_str(), robust_png.c_str(), closed_png.c_str(), scene_png.c_str(),
                rt::ray_statistics(all.counts).c_str(), timer.milliseconds());
    return 0;
  });
}
