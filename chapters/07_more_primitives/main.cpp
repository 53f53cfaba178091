// Chapter 07: cylinders, cones and tori. Renders each one's normals, the torus by the careful
// method and by the closed form from far away, and a scene with every primitive in the course
// tracer; prints how far the closed-form quartic is off on the hard cases, and what each costs.
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "more_primitives.h"
#include "primitive_cases.h"
#include "render.h"
#include "rt/cli.h"
#include "rt/timer.h"
#include "tracer.h"

namespace {

// The normal as a colour; a back face (seen from inside an open tube) darker.
rt::color normal_colour(const rt::HitResult& hit) {
  if (!hit) return rt::color(0.08f);
  const rt::color c = rt::color(0.5 * (hit->normal + rt::vec3(1)));
  return hit->front_face ? c : 0.45f * c;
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

    // The exercise: a capped cylinder, an open tube (its inside darker), and a cone.
    const rt::Cylinder capped{{-1.9, -0.9, 0}, {-1.3, 0.9, -0.4}, 0.55, true};
    const rt::Cylinder tube{{-0.3, -0.8, 0.6}, {0.5, 0.8, -0.6}, 0.5, false};
    const rt::Cone cone{{1.8, 1.0, 0}, {1.8, -0.9, 0.3}, 0.7, true};
    const rt::CameraFrame camera =
        rt::camera_frame({{0, 0.6, 5}, {0, 0, 0}, {0, 1, 0}, 45, width, height});
    const rt::Image shapes = rt::render(camera, [&](const rt::Ray& ray) {
      rt::Interval window = rt::Interval::in_front();
      rt::HitResult best;
      for (const rt::HitResult& h :
           {rt::intersect(ray, capped, window), rt::intersect(ray, tube, window),
            rt::intersect(ray, cone, window)})
        if (h && (!best || h->t < best->t)) best = h;
      return normal_colour(best);
    });
    rt::write_png(cylinder_png, shapes);

    // A torus edge-on from 1e4 away, with a narrow field of view so that it fills the
    // picture: the careful method, and the closed form on the same rays.
    const rt::Torus ring{{0, 0, 0}, {0, 0.3, 1}, 1, 0.25};
    const rt::real distance = 1e4;
    const rt::CameraFrame far_camera =
        rt::camera_frame({{0, -distance, 0.2},
                          {0, 0, 0},
                          {0, 0, 1},
                          2 * std::atan(0.9 / distance) * (180 / rt::k_pi),
                          width,
                          height});
    // Pixels where the closed form disagrees with the careful method: a miss where the
    // careful one hits, or a hit where it misses.
    int closed_missing = 0, closed_invented = 0;
    const auto torus_picture = [&](rt::TorusIntersect method) {
      return rt::render(far_camera, [&](const rt::Ray& ray) {
        const rt::HitResult careful = rt::intersect(ray, ring, rt::Interval::in_front());
        const rt::HitResult hit = method(ray, ring, rt::Interval::in_front());
        closed_missing += careful && !hit;
        closed_invented += !careful && hit;
        return normal_colour(hit);
      });
    };
    rt::write_png(robust_png, torus_picture(rt::intersect));
    rt::write_png(closed_png, torus_picture(rt::intersect_closed_form));

    // Every primitive in the course tracer.
    const rt::Scene scene = rt::read_scene(std::string(RT_CH07_SCENE_DIR) + "/more_primitives.json",
                                           rt::more_primitive_kinds());
    rt::RenderOptions options;
    options.effects = rt::effects_needed(scene);
    options.progress = false;
    const rt::Render render = rt::render(scene, options);
    rt::write_png(scene_png, rt::to_image(render), rt::PngEncoding::linear);

    // The precision table of the page.
    constexpr int k_rays = 2000;
    constexpr std::uint64_t k_seed = 0x07;
    std::printf(
        "  precision: rays aimed at torus surface points (%d per case): wrong = missed or hit "
        "beyond the aim point;\n"
        "  distance = |distance of the hit point to the surface| / r\n",
        k_rays);
    std::printf("    %-42s | %-34s | %s\n", "case", "careful (bracketing + polish)",
                "closed form (Ferrari)");
    std::printf("    %-42s | %6s %13s %13s | %6s %13s %13s\n", "", "wrong", "median", "max",
                "wrong", "median", "max");
    for (const rt::TorusCase& c : rt::torus_cases()) {
      const rt::TorusScore a = rt::score(c, rt::intersect, k_rays, k_seed),
                           b = rt::score(c, rt::intersect_closed_form, k_rays, k_seed);
      std::printf("    %-42s | %5.1f%% %13.2e %13.2e | %5.1f%% %13.2e %13.2e\n", c.name.c_str(),
                  100.0 * a.wrong / a.rays, a.median_distance, a.max_distance,
                  100.0 * b.wrong / b.rays, b.median_distance, b.max_distance);
    }
    std::printf(
        "  precision: torus edge-on from 1e4 (%d x %d pixels): the closed form misses %d of the "
        "careful method's hits "
        "and reports %d hits where it finds none\n",
        width, height, closed_missing, closed_invented);

    // Time: the same aimed rays, each method.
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
        "(careful costs %.2fx)\n",
        rays.size(), careful_ns, closed_ns, careful_ns / closed_ns);
    std::printf("ch07_more_primitives: wrote %s, %s, %s, %s (%s) in %.0f ms\n",
                cylinder_png.c_str(), robust_png.c_str(), closed_png.c_str(), scene_png.c_str(),
                rt::ray_statistics(render.counts).c_str(), timer.milliseconds());
    return 0;
  });
}
