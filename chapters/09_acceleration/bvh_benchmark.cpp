// ch09_benchmark [--max-triangles N] [--size N] [--runs N] [--out DIR]: what the BVH buys, over
// bumpy spheres of 10^2 to 10^6 triangles. For each: the BVH's build time, memory, and time per
// primary ray (the nearest hit) and per shadow ray (any hit, towards a light), on one thread
// and on all; every triangle in turn (brute force, on a subset of the rays so that it stays
// within seconds, and checked to give the BVH's hits exactly); and Embree 3's rtcIntersect1 /
// rtcOccluded1 on the same triangles (in float, as Embree stores them) and the same rays, when
// the build found Embree. A benchmark, not a test: it prints what it measured (the median of
// several runs) and the machine, writes 09_bvh_scaling.svg and .csv, and never fails on a time.
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <thread>
#include <vector>

#include "08_accuracy_vs_time/plot.h"
#include "09_acceleration/scene_bvh.h"
#include "rt/cli.h"
#include "rt/file.h"
#include "rt/image.h"
#include "rt/machine.h"
#include "rt/timer.h"

#if RT_HAVE_EMBREE
#include <embree3/rtcore.h>
#endif

namespace rt {
namespace {

// A sphere of radius about 1 whose surface is displaced by a few bumps, tessellated on a grid
// of latitude x longitude into about `target` triangles: a closed mesh of any size, more like
// a scanned model than an icosphere (triangles of many shapes and sizes).
std::vector<Triangle> bumpy_sphere(std::size_t target) {
  const int rings = std::max(3, int(std::sqrt(double(target) / 4)));
  const int segments = 2 * rings;
  const auto point = [&](int i, int j) {
    const real theta = k_pi * real(i) / rings, phi = 2 * k_pi * real(j % segments) / segments;
    const real r = 1 + real(0.08) * std::sin(5 * theta) * std::sin(7 * phi) +
                   real(0.03) * std::sin(23 * theta + 3 * phi);
    return r *
           vec3(std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi));
  };
  std::vector<Triangle> triangles;
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < segments; ++j) {
      const vec3 a = point(i, j), b = point(i + 1, j), c = point(i + 1, j + 1), d = point(i, j + 1);
      if (i > 0) triangles.push_back({a, d, c});          // not at the north pole: a = d there
      if (i + 1 < rings) triangles.push_back({a, c, b});  // nor at the south pole: b = c
    }
  return triangles;
}

struct Rays {
  std::vector<Ray> primary;
  std::vector<Ray> shadow;         // from the primary hits towards the light
  std::vector<real> shadow_reach;  // each shadow ray's interval (0, reach)
};

const vec3 k_light{3, 4, 5};

// size x size rays from a camera in front of the mesh, and the shadow rays of their hits.
Rays make_rays(const SceneSearch& search, int size) {
  Rays rays;
  const vec3 eye{0.4, 0.5, 3.2};
  const vec3 forward = glm::normalize(-eye), right = glm::normalize(glm::cross(forward, {0, 1, 0}));
  const vec3 up = glm::cross(right, forward);
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      const real u = (2 * (x + real(0.5)) / size - 1) * real(0.45),
                 v = (1 - 2 * (y + real(0.5)) / size) * real(0.45);
      const Ray ray{eye, glm::normalize(forward + u * right + v * up)};
      rays.primary.push_back(ray);
      if (const auto hit = search.nearest(ray, Interval::in_front())) {
        const vec3 n =
            glm::dot(hit->hit.normal, ray.direction) < 0 ? hit->hit.normal : -hit->hit.normal;
        const vec3 from = hit->hit.point + real(1e-9) * n;
        rays.shadow.push_back({from, glm::normalize(k_light - from)});
        rays.shadow_reach.push_back(glm::length(k_light - from));
      }
    }
  return rays;
}

// Runs work(i) for i in 0 .. count - 1 on `threads` threads, in chunks taken in turn.
template <class Work>
void parallel_for(std::size_t count, int threads, Work&& work) {
  std::atomic<std::size_t> next{0};
  constexpr std::size_t k_chunk = 256;
  const auto run = [&] {
    for (std::size_t begin = next.fetch_add(k_chunk); begin < count;
         begin = next.fetch_add(k_chunk))
      for (std::size_t i = begin; i < std::min(count, begin + k_chunk); ++i) work(i);
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(run);
  run();
  for (std::thread& t : pool) t.join();
}

struct Row {
  std::size_t triangles = 0;
  double build_ms = 0, bytes_per_triangle = 0;
  double primary_ns = 0, shadow_ns = 0, primary_all_ns = 0;  // the BVH
  double brute_ns = -1;                                      // -1: not measured
  bool brute_same = true;
  double embree_build_ms = -1, embree_primary_ns = -1, embree_shadow_ns = -1,
         embree_primary_all_ns = -1;
};

#if RT_HAVE_EMBREE
struct Embree {
  RTCDevice device = rtcNewDevice(nullptr);
  RTCScene scene = nullptr;
  explicit Embree(const std::vector<Triangle>& triangles) {
    scene = rtcNewScene(device);
    RTCGeometry mesh = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(mesh, RTC_BUFFER_TYPE_VERTEX, 0,
                                                          RTC_FORMAT_FLOAT3, 3 * sizeof(float),
                                                          3 * triangles.size()));
    auto* index = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
        mesh, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), triangles.size()));
    for (std::size_t i = 0; i < triangles.size(); ++i) {
      const vec3 corners[3] = {triangles[i].a, triangles[i].b, triangles[i].c};
      for (int k = 0; k < 3; ++k) {
        for (int c = 0; c < 3; ++c)
          v[9 * i + 3 * std::size_t(k) + std::size_t(c)] = float(corners[k][c]);
        index[3 * i + std::size_t(k)] = unsigned(3 * i + std::size_t(k));
      }
    }
    rtcCommitGeometry(mesh);
    rtcAttachGeometry(scene, mesh);
    rtcReleaseGeometry(mesh);
    rtcCommitScene(scene);
  }
  ~Embree() {
    rtcReleaseScene(scene);
    rtcReleaseDevice(device);
  }
  Embree(const Embree&) = delete;
  Embree& operator=(const Embree&) = delete;

  bool nearest(const Ray& ray) const {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    RTCRayHit rh{};
    rh.ray.org_x = float(ray.origin.x), rh.ray.org_y = float(ray.origin.y),
    rh.ray.org_z = float(ray.origin.z);
    rh.ray.dir_x = float(ray.direction.x), rh.ray.dir_y = float(ray.direction.y),
    rh.ray.dir_z = float(ray.direction.z);
    rh.ray.tnear = 0, rh.ray.tfar = std::numeric_limits<float>::infinity(), rh.ray.mask = ~0u;
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(scene, &context, &rh);
    return rh.hit.geomID != RTC_INVALID_GEOMETRY_ID;
  }
  bool occluded(const Ray& ray, real reach) const {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    RTCRay r{};
    r.org_x = float(ray.origin.x), r.org_y = float(ray.origin.y), r.org_z = float(ray.origin.z);
    r.dir_x = float(ray.direction.x), r.dir_y = float(ray.direction.y),
    r.dir_z = float(ray.direction.z);
    r.tnear = 0, r.tfar = float(reach), r.mask = ~0u;
    rtcOccluded1(scene, &context, &r);
    return r.tfar < 0;  // Embree sets tfar to -inf for an occluded ray
  }
};
#endif

// Nanoseconds per ray of work(i) over `count` rays, median of `runs`.
template <class Work>
double ns_per_ray(int runs, std::size_t count, int threads, Work&& work) {
  return 1e9 * median_seconds(runs, [&] { parallel_for(count, threads, work); }) / double(count);
}

Row measure(std::size_t target, int size, int runs, int hardware, bool brute) {
  Scene scene;
  scene.materials.push_back({});
  std::vector<Triangle> triangles = bumpy_sphere(target);
  const Sphere bound = bounding_sphere(triangles);
  scene.objects.push_back({TriangleMesh{triangles, bound, {}}, 0});
  Row row;
  row.triangles = triangles.size();

  std::vector<double> builds;
  for (int r = 0; r < runs; ++r) builds.push_back(BvhSearch(scene).bvh().stats().build_seconds);
  std::sort(builds.begin(), builds.end());
  row.build_ms = 1e3 * builds[builds.size() / 2];
  const BvhSearch bvh(scene, true, 0);  // the tree, however few the primitives
  row.bytes_per_triangle = double(bvh.bvh().stats().bytes) / double(row.triangles);
  const Rays rays = make_rays(bvh, size);
  std::atomic<std::size_t> sink{0};  // so that no search is optimized away
  const auto primary = [&](std::size_t i) {
    sink += bvh.nearest(rays.primary[i], Interval::in_front()).has_value();
  };
  const auto shadow = [&](std::size_t i) {
    sink +=
        bvh.first_blocker(rays.shadow[i], Interval::open(0, rays.shadow_reach[i]), std::size_t(-1))
            .has_value();
  };
  row.primary_ns = ns_per_ray(runs, rays.primary.size(), 1, primary);
  row.shadow_ns = ns_per_ray(runs, rays.shadow.size(), 1, shadow);
  row.primary_all_ns = ns_per_ray(runs, rays.primary.size(), hardware, primary);

  if (brute) {
    // Every triangle in turn, on about a second's worth of rays spread over the picture.
    const ListSearch list(scene);
    const std::size_t stride = std::max<std::size_t>(
        1, std::size_t(double(rays.primary.size()) * double(row.triangles) / 3e7));
    std::vector<Ray> some;
    for (std::size_t i = 0; i < rays.primary.size(); i += stride) some.push_back(rays.primary[i]);
    row.brute_ns = ns_per_ray(1, some.size(), 1, [&](std::size_t i) {
      sink += list.nearest(some[i], Interval::in_front()).has_value();
    });
    for (const Ray& ray : some) {
      const auto a = list.nearest(ray, Interval::in_front()),
                 b = bvh.nearest(ray, Interval::in_front());
      row.brute_same = row.brute_same && a.has_value() == b.has_value() &&
                       (!a || (a->hit.t == b->hit.t && a->hit.point == b->hit.point &&
                               a->hit.normal == b->hit.normal));
    }
  }
#if RT_HAVE_EMBREE
  Timer timer;
  { const Embree probe(triangles); }
  row.embree_build_ms = timer.milliseconds();
  const Embree embree(triangles);
  const auto e_primary = [&](std::size_t i) { sink += embree.nearest(rays.primary[i]); };
  row.embree_primary_ns = ns_per_ray(runs, rays.primary.size(), 1, e_primary);
  row.embree_shadow_ns = ns_per_ray(runs, rays.shadow.size(), 1, [&](std::size_t i) {
    sink += embree.occluded(rays.shadow[i], rays.shadow_reach[i]);
  });
  row.embree_primary_all_ns = ns_per_ray(runs, rays.primary.size(), hardware, e_primary);
#endif
  return row;
}

std::string optional_number(double x, const char* format) {
  if (x < 0) return "-";
  char text[32];
  std::snprintf(text, sizeof text, format, x);
  return text;
}

// The table's header: the command, the machine, and the columns.
void print_header(int max_triangles, int brute_max, int size, int runs) {
  std::printf(
      "ch09_benchmark --max-triangles %d --brute-max %d --size %d --runs %d: median of %d runs; "
      "on %s\n",
      max_triangles, brute_max, size, runs, runs, machine_description().c_str());
#if !RT_HAVE_EMBREE
  std::printf(
      "  (Embree not found when configuring: install libembree-dev and reconfigure for its "
      "column)\n");
#endif
  std::printf("  %9s | %9s %7s %9s %9s %9s | %10s %5s | %9s %9s %9s %9s\n", "triangles", "build ms",
              "B/tri", "ns/prim", "ns/shadow", "ns/prim*", "brute ns", "same", "emb build",
              "emb prim", "emb shad", "emb prim*");
}

void print_row(const Row& r) {
  std::printf("  %9zu | %9.2f %7.1f %9.1f %9.1f %9.1f | %10s %5s | %9s %9s %9s %9s\n", r.triangles,
              r.build_ms, r.bytes_per_triangle, r.primary_ns, r.shadow_ns, r.primary_all_ns,
              optional_number(r.brute_ns, "%.0f").c_str(),
              r.brute_ns < 0 ? "-"
              : r.brute_same ? "yes"
                             : "NO",
              optional_number(r.embree_build_ms, "%.2f").c_str(),
              optional_number(r.embree_primary_ns, "%.1f").c_str(),
              optional_number(r.embree_shadow_ns, "%.1f").c_str(),
              optional_number(r.embree_primary_all_ns, "%.1f").c_str());
  std::fflush(stdout);
}

// What the rows say: growth per ray, the gain over every triangle in turn, Embree's lead.
void print_summary(const std::vector<Row>& rows, int hardware) {
  std::printf(
      "  ns/prim: nearest hit per primary ray, one thread; ns/shadow: any hit per shadow ray, "
      "one thread; *: all %d threads (time per ray over the whole batch)\n",
      hardware);
  const Row &first = rows.front(), &last = rows.back();
  std::printf("  BVH from %zu to %zu triangles: time per primary ray x%.2f\n", first.triangles,
              last.triangles, last.primary_ns / first.primary_ns);
  for (const Row& r : rows)
    if (r.brute_ns > 0)
      std::printf("  at %zu triangles the BVH is %.0fx faster than every triangle in turn\n",
                  r.triangles, r.brute_ns / r.primary_ns);
  if (last.embree_primary_ns > 0)
    std::printf(
        "  at %zu triangles, one thread: the BVH takes %.2fx Embree's time per primary ray, "
        "%.2fx per "
        "shadow ray\n",
        last.triangles, last.primary_ns / last.embree_primary_ns,
        last.shadow_ns / last.embree_shadow_ns);
}

// docs/images/09_bvh_scaling.svg (the plot) and .csv (every number) in `out`.
void write_plot_and_table(const std::vector<Row>& rows, const std::string& out) {
  std::vector<study::PlotSeries> series(3);
  series[0].label = "BVH (this chapter)";
  series[1].label = "every triangle in turn";
  series[2].label = "Embree 3, rtcIntersect1";
  std::string csv =
      "triangles,build_ms,bytes_per_triangle,bvh_primary_ns,bvh_shadow_ns,bvh_primary_all_ns,"
      "brute_ns,embree_build_ms,embree_primary_ns,embree_shadow_ns,embree_primary_all_ns\n";
  for (const Row& r : rows) {
    const double n = double(r.triangles);
    series[0].points.push_back({n, r.primary_ns});
    if (r.brute_ns > 0) series[1].points.push_back({n, r.brute_ns});
    if (r.embree_primary_ns > 0) series[2].points.push_back({n, r.embree_primary_ns});
    char line[512];
    std::snprintf(line, sizeof line, "%zu,%.3f,%.1f,%.1f,%.1f,%.1f,%.1f,%.3f,%.1f,%.1f,%.1f\n",
                  r.triangles, r.build_ms, r.bytes_per_triangle, r.primary_ns, r.shadow_ns,
                  r.primary_all_ns, r.brute_ns, r.embree_build_ms, r.embree_primary_ns,
                  r.embree_shadow_ns, r.embree_primary_all_ns);
    csv += line;
  }
  if (series[2].points.empty()) series.pop_back();
  const std::string svg_path = prepare_output_path(out, "09_bvh_scaling.svg");
  write_file(svg_path, study::log_log_lines(
                           "Time per primary ray, one thread (" + machine_description() + ")",
                           "triangles", "ns per ray", series));
  const std::string csv_path = prepare_output_path(out, "09_bvh_scaling.csv");
  write_file(csv_path, csv);
  std::printf("  wrote %s and %s\n", svg_path.c_str(), csv_path.c_str());
}

}  // namespace
}  // namespace rt

int main(int argc, char** argv) {
  return rt::run_main("ch09_benchmark", [&] {
    int max_triangles = 1000000, size = 256, runs = 3, brute_max = 100000;
    std::string out = rt::k_default_image_dir;
    rt::CommandLine cli("ch09_benchmark",
                        "Times the BVH against every triangle in turn and against Embree, over "
                        "meshes of 10^2 up to --max-triangles triangles.");
    cli.option("--max-triangles", max_triangles, "N", "the largest mesh (default 1000000)", 100,
               4000000);
    cli.option("--brute-max", brute_max, "N",
               "the largest mesh tested triangle by triangle too (default 100000)", 0, 4000000);
    cli.option("--size", size, "N", "N x N primary rays (default 256)", 8, 2048);
    cli.option("--runs", runs, "N", "runs per measurement, the median is reported (default 3)", 1,
               100);
    cli.option("--out", out, "DIR", "where 09_bvh_scaling.svg and .csv go (default " + out + ")");
    if (!cli.parse(argc, argv)) return 0;
    const int hardware = int(std::max(1u, std::thread::hardware_concurrency()));

    rt::print_header(max_triangles, brute_max, size, runs);
    std::vector<rt::Row> rows;
    for (double n = 100; n <= max_triangles * 1.0001; n *= 10) {
      rows.push_back(rt::measure(std::size_t(n), size, runs, hardware, n <= brute_max * 1.0001));
      rt::print_row(rows.back());
    }
    rt::print_summary(rows, hardware);
    rt::write_plot_and_table(rows, out);
    return 0;
  });
}
