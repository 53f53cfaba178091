// Chapter 09: boxes rendered with the slab test alone (the bounding volumes a BVH tests), then
// the naive slab test against the rounding-safe one: grazing rays it misses, and what each
// costs per test; then models from OBJ files rendered through the BVH and without it.
#include <algorithm>
#include <cstdio>
#include <vector>

#include "01_rays/render.h"
#include "06_minimal_tracer/tracer/tracer.h"
#include "07_more_primitives/more_primitives.h"
#include "08_accuracy_vs_time/study.h"
#include "09_acceleration/box.h"
#include "09_acceleration/box_variants.h"
#include "09_acceleration/bvh.h"
#include "09_acceleration/obj_mesh.h"
#include "09_acceleration/scene_bvh.h"
#include "rt/cli.h"
#include "rt/machine.h"
#include "rt/timer.h"

namespace {

// A cube, a long flat slab and the box of a flat triangle (zero thickness in y).
const std::vector<std::pair<rt::Box, rt::colour>> k_boxes = {
    {{{-1.6, -1, -0.8}, {-0.4, 0.2, 0.4}}, {0.9f, 0.35f, 0.2f}},
    {{{-0.2, -1, -1.5}, {2.2, -0.6, 0.3}}, {0.25f, 0.6f, 0.9f}},
    {{{-1.2, 0.6, -1.4}, {1.4, 0.6, -0.2}}, {0.3f, 0.8f, 0.35f}},
};

struct Misses {
  int touching = 0, naive_missed = 0, safe_missed = 0, safe_extra = 0;
};

// How many of the rays that touch the box (by the double-double reference) each test misses,
// and how many the rounding-safe one reports that pass beside it (its price: the slack).
Misses count_misses(const rt::Box& box, const std::vector<rt::Ray>& rays) {
  Misses m;
  const rt::Interval all = rt::Interval::in_front();
  for (const rt::Ray& ray : rays) {
    const bool touches = rt::reference_box_span(ray, box, all).has_value();
    const bool naive = rt::intersect_naive(ray, box, all).has_value();
    const bool safe = rt::intersect(ray, box, all).has_value();
    m.touching += touches;
    m.naive_missed += touches && !naive;
    m.safe_missed += touches && !safe;
    m.safe_extra += !touches && safe;
  }
  return m;
}

// Step 1: the boxes, each pixel the nearest box by t_enter shaded by its distance (the flat box
// is hit like the others). Returns the milliseconds it took.
double render_boxes(const std::string& path, int width, int height) {
  rt::Timer timer;
  const rt::CameraFrame camera =
      rt::camera_frame({{2.5, 2.2, 4.5}, {0, -0.3, -0.5}, {0, 1, 0}, 40, width, height});
  const rt::Image image = rt::render(camera, [](const rt::Ray& ray) {
    rt::real nearest = rt::k_infinity;
    rt::colour colour{0.1f, 0.1f, 0.12f};
    for (const auto& [box, box_colour] : k_boxes)
      if (const auto span = rt::intersect(ray, box, rt::Interval::in_front());
          span && span->t_enter < nearest) {
        nearest = span->t_enter;
        colour = box_colour * float(6 / (6 + span->t_enter));
      }
    return colour;
  });
  const double ms = timer.milliseconds();
  rt::write_png(path, image);
  return ms;
}

constexpr int k_rays = 200000;

// Step 2: grazing rays at boxes near and far, missed by the naive test and the safe one.
void measure_grazing_misses() {
  std::printf("  grazing rays: %d rays from near the eye aimed at points on a box's edges\n",
              k_rays);
  std::printf("    %-10s %10s %14s %14s %16s\n", "offset", "touching", "naive misses",
              "safe misses", "safe, not touching");
  for (const rt::real offset : {1.0, 1e4, 1e8}) {
    // A box about 1 in size at `offset` from the eye (at the world origin): t ~ offset.
    const rt::vec3 centre = offset * rt::vec3(0.6, -0.48, 0.64);
    const rt::Box box{centre - rt::vec3(0.5, 0.35, 0.45), centre + rt::vec3(0.5, 0.35, 0.45)};
    const Misses m = count_misses(box, rt::rays_at_box_edges(box, {0, 0, 0}, 0.01, k_rays, 0x09e0));
    std::printf("    %-10g %10d %14d %14d %16d\n", offset, m.touching, m.naive_missed,
                m.safe_missed, m.safe_extra);
  }
}

// Step 3: what each test costs. Rays from around (3, 2.5, 4) at a box near the origin, about
// half of them hitting it, timed in turns, one pass of each per round, so that a slow moment
// of a shared machine falls on both; the median round of each is kept.
void measure_cost() {
  const rt::Box box{{-0.5, -0.35, -0.45}, {0.5, 0.35, 0.45}};
  const std::vector<rt::Ray> rays = rt::rays_at_box_edges(box, {3, 2.5, 4}, 1.5, k_rays, 0x09e1);
  constexpr int k_rounds = 9;
  std::vector<double> naive_times, safe_times;
  volatile double checksum = 0;
  const auto pass = [&](auto&& test) {
    rt::Timer timer;
    double sum = 0;
    for (const rt::Ray& ray : rays)
      if (const auto span = test(ray, box, rt::Interval::in_front())) sum += span->t_enter;
    checksum = checksum + sum;
    return timer.seconds() * 1e9 / double(rays.size());
  };
  const auto safe = [](const rt::Ray& r, const rt::Box& b, const rt::Interval& i) {
    return rt::intersect(r, b, i);
  };
  for (int round = 0; round < k_rounds; ++round) {
    naive_times.push_back(pass(rt::intersect_naive));
    safe_times.push_back(pass(safe));
  }
  const auto median = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
  };
  const double naive_ns = median(naive_times), safe_ns = median(safe_times);
  std::printf(
      "  cost: %.2f ns per ray-box test naive, %.2f ns rounding-safe (ratio %.2f; median "
      "of %d rounds, in turns, over %zu tests; on %s)\n",
      naive_ns, safe_ns, safe_ns / naive_ns, k_rounds, rays.size(),
      rt::machine_description().c_str());
}

// Step 3, continued: may_enter (bvh.h), the slab test a traversal runs at every node, against
// chapter 08's scalar bound (study.h): its FLOPs at the rate this core adds and multiplies.
// Counted on the hit path, per axis: 2 subtractions (near - o, far - o), 2 multiplications by
// 1 / d, 2 for the slack (k_bvh_span_slack |t|; |t| is a sign bit, not counted), 1 subtraction
// and 1 addition to widen: 8, so 24 (comparisons and selects are not counted).
constexpr int k_may_enter_flops = 24;
// As chapter 08 times its variants: a set in the L2 cache (2048 x 56 bytes), many passes per run,
// this thread's CPU time, the median run.
constexpr std::size_t k_bound_rays = 2048;
constexpr int k_bound_passes = 64, k_bound_runs = 9;

void measure_may_enter_bound() {
  const rt::Box box{{-0.5, -0.35, -0.45}, {0.5, 0.35, 0.45}};
  // Rays that enter the box, their reciprocals computed once per ray, as a traversal does.
  std::vector<rt::BvhRay> rays;
  for (const rt::Ray& ray : rt::rays_at_box_edges(box, {3, 2.5, 4}, 1.5, 4 * k_bound_rays, 0x09e2))
    if (rays.size() < k_bound_rays && rt::may_enter(rt::BvhRay(ray), box, 0, rt::k_infinity))
      rays.emplace_back(ray);
  std::vector<double> ns;
  volatile int checksum = 0;
  for (int run = 0; run < k_bound_runs; ++run) {
    rt::study::CpuTimer timer;
    int entered = 0;
    for (int pass = 0; pass < k_bound_passes; ++pass) {
      // Each pass reads the rays and the box again: the compiler cannot fold the passes.
      asm volatile("" : : "g"(rays.data()) : "memory");
      for (const rt::BvhRay& ray : rays) entered += rt::may_enter(ray, box, 0, rt::k_infinity);
    }
    ns.push_back(timer.seconds() * 1e9 / (double(rays.size()) * k_bound_passes));
    checksum = checksum + entered;
  }
  std::sort(ns.begin(), ns.end());
  const double measured_ns = ns[ns.size() / 2];
  rt::study::Variant slab;
  slab.precision = "double";
  slab.flops = k_may_enter_flops;
  const rt::study::MachineRates machine = rt::study::measure_machine(k_bound_runs);
  const double bound_ns = rt::study::scalar_bound_ns(slab, machine);
  std::printf(
      "  may_enter (bvh.h, the BVH traversal's test): %.2f ns per test over %zu rays that "
      "enter (thread CPU time, median of %d runs of %d passes); scalar bound %d FLOPs x %.3f "
      "ns = %.2f ns (chapter 08); measured / bound %.2f\n",
      measured_ns, rays.size(), k_bound_runs, k_bound_passes, k_may_enter_flops, machine.flop_ns,
      bound_ns, measured_ns / bound_ns);
}

// Step 4: models from OBJ files (scenes/models.json) rendered by the course tracer through the
// BVH, and through every object in turn: the same picture, bit for bit, in less time.
void render_models(const std::string& path) {
  const rt::Scene scene = rt::read_scene(std::string(RT_CH09_SCENE_DIR) + "/models.json",
                                         rt::more_primitive_kinds(), rt::obj_mesh_sources());
  rt::RenderOptions options;
  options.effects = rt::effects_needed(scene);
  options.progress = false;
  const rt::Render list = rt::render(scene, options);
  const rt::BvhSearch bvh(scene);
  options.search = &bvh;
  const rt::Render fast = rt::render(scene, options);
  rt::write_png(path, rt::to_image(fast), rt::PngEncoding::linear);
  std::printf(
      "  models.json (%zu triangles from OBJ files): every object in turn %.3f s, the BVH %.3f s "
      "(%.1fx; %s); the same picture: %s\n",
      scene.triangle_count(), list.seconds, fast.seconds, list.seconds / fast.seconds,
      rt::describe(bvh.bvh().stats()).c_str(), list.pixels == fast.pixels ? "yes" : "NO");
}

}  // namespace

int main(int argc, char** argv) {
  return rt::run_main("ch09_acceleration", [&] {
    std::string out_dir = rt::k_default_image_dir;
    int width = 320, height = 240;
    rt::CommandLine cli("ch09_acceleration",
                        "Chapter 09: the ray-box slab test; boxes, grazing rays measured; models "
                        "from OBJ files through the BVH.");
    cli.picture_options(out_dir, width, height);
    if (!cli.parse(argc, argv)) return 0;
    const std::string boxes = rt::prepare_output_path(out_dir, "09_boxes.png");
    const std::string models = rt::prepare_output_path(out_dir, "09_models.png");
    const double render_ms = render_boxes(boxes, width, height);
    measure_grazing_misses();
    measure_cost();
    measure_may_enter_bound();
    render_models(models);
    std::printf(
        "ch09_acceleration: %zu boxes by the slab test, %d x %d rays -> %s in %.0f ms; "
        "the models -> %s\n",
        k_boxes.size(), width, height, boxes.c_str(), render_ms, models.c_str());
    return 0;
  });
}
