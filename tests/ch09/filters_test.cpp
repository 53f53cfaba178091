// The course tracer's filters (chapter 06's tracer/filters.h for spheres, a mesh's bounding
// sphere) only skip work they prove cannot change the picture: every picture is the same,
// bit for bit, with and without them (tracer --no-filters), with every effect or only those
// the scene needs, through the list and through the BVH, on every example scene, every
// contest scene and a few hundred seeded random contest scenes of the hard kinds.
#include "06_minimal_tracer/tracer/filters.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "06_minimal_tracer/minimal_tracer.h"  // k_contest_tolerance
#include "06_minimal_tracer/tracer/tracer.h"
#include "07_more_primitives/more_primitives.h"
#include "09_acceleration/obj_mesh.h"
#include "09_acceleration/scene_bvh.h"
#include "support/rt_test.h"

using namespace rt;
using rt::test::num;
using rt::test::str;

namespace {

Render render_with(const Scene& scene, const Effects& effects, const SceneSearch& search) {
  RenderOptions options;
  options.effects = effects;
  options.threads = 1;
  options.progress = false;
  options.search = &search;
  return render(scene, options);
}

// The scene through the list and the BVH (its tree, however small the scene), with the
// effects it needs and with all, each with and without filters: "" when all four pairs give
// the same picture bit for bit, else the first difference.
std::string filters_change(const Scene& scene) {
  const ListSearch list(scene, true), list_unfiltered(scene, false);
  const BvhSearch bvh(scene, true, 0), bvh_unfiltered(scene, false, 0);
  const std::pair<const SceneSearch*, const SceneSearch*> pairs[] = {{&list, &list_unfiltered},
                                                                     {&bvh, &bvh_unfiltered}};
  for (const Effects& effects : {effects_needed(scene), Effects::all()})
    for (const auto& [filtered, unfiltered] : pairs) {
      const Render with = render_with(scene, effects, *filtered);
      const Render without = render_with(scene, effects, *unfiltered);
      for (std::size_t i = 0; i < with.pixels.size(); ++i)
        if (with.pixels[i] != without.pixels[i])
          return unfiltered->statistics() + (effects == Effects::all() ? ", every effect" : "") +
                 ": pixel (" + std::to_string(int(i) % with.width) + ", " +
                 std::to_string(int(i) / with.width) + ") is " + str(without.pixels[i]) +
                 " without filters, " + str(with.pixels[i]) + " with";
    }
  return "";
}

// A seeded random contest header of the kinds where a filter could go wrong: the eye on or
// inside a sphere, spheres nested, touching or overlapping, glass and lamps, deep trees,
// sizes from 1e-3 to 1e4 (the contest's hits start 1e-7 along a ray, whatever the scale).
std::string random_contest_header(Random& rng, int k) {
  const real scale = std::pow(10.0, real(k % 8) - 3);
  std::ostringstream s;
  s.precision(17);
  const int count = 1 + int(rng.uniform(0, 7));
  s << "#define DEPTH " << 1 + k % 6 << "\n#define SIZE 12\n#define AOV " << rng.uniform(10, 150)
    << "\n#define NSPHERE " << count << "\nAMBIENT = {" << rng.uniform(0, 0.3) << ", "
    << rng.uniform(0, 0.3) << ", " << rng.uniform(0, 0.3) << "};\nSPHERE = {\n";
  vec3 c(0, 6, 0);
  real radius = 1;
  for (int i = 0; i < count; ++i) {
    const real pick = rng.uniform(0, 1);
    if (pick < 0.15) {  // the eye inside
      c = rng.in_cube(1), radius = rng.uniform(1, 3);
    } else if (pick < 0.3) {  // the eye on the surface, to the last bit or nearly
      radius = rng.uniform(0.5, 3);
      c = radius * rng.unit_vector();
    } else if (pick < 0.45 && i > 0) {  // nested in (or around) the previous one
      radius *= rng.uniform(0, 1) < 0.5 ? 0.5 : 1.5;
    } else if (pick < 0.6 && i > 0) {  // touching the previous one
      const real r = rng.uniform(0.2, 2);
      c.x += radius + r, radius = r;
    } else {
      c = vec3(rng.uniform(-4, 4), rng.uniform(-2, 14), rng.uniform(-4, 4)),
      radius = rng.uniform(0.2, 3);
    }
    const auto some = [&rng] { return rng.uniform(0, 1) < 0.5 ? 0 : rng.uniform(0, 1.2); };
    const vec3 at = scale * c;
    s << at.x << ", " << at.y << ", " << at.z << ", " << rng.uniform(0, 1) << ", "
      << rng.uniform(0, 1) << ", " << rng.uniform(0, 1) << ", " << scale * radius << ", " << some()
      << ", " << some() << ", " << some() << ", " << some() << ", " << rng.uniform(0.6, 2.5)
      << ",\n";
  }
  s << "};\n";
  return s.str();
}

}  // namespace

TEST_CASE("the sphere filter never calls a miss what chapter 02's intersection calls a hit",
          "[exercise][ch09]") {
  // Rays that start on the surface (as every secondary ray of a contest scene does), a hair
  // off it, inside, outside and tangent-like, at scales 1e-3 to 1e6, with the contest's t_min
  // and with 0.
  Random rng(0x0f17e25);
  int wrong = 0, skipped = 0, tests = 0;
  std::string first;
  for (int k = 0; k < 200000; ++k) {
    const real scale = std::pow(10.0, real(k % 10) - 3);
    const Sphere sphere{scale * rng.in_cube(10), scale * rng.uniform(0.1, 3)};
    const vec3 n = rng.unit_vector();
    const real off = k % 3 == 0 ? 0 : (k % 3 == 1 ? rng.uniform(-1e-6, 1e-6) : rng.uniform(-2, 2));
    const vec3 origin = sphere.centre + sphere.radius * (1 + off) * n;
    const vec3 direction = k % 5 == 0 ? glm::normalize(glm::cross(n, rng.unit_vector()) + 1e-9 * n)
                                      : rng.unit_vector() * (k % 7 == 0 ? 1e3 : 1.0);
    const Ray ray{origin, direction};
    for (const real t_min : {k_contest_tolerance, 0.0}) {
      ++tests;
      if (!clearly_missed(ray, sphere, t_min)) continue;
      ++skipped;
      const Interval interval =
          t_min > 0 ? Interval::closed_open(t_min, k_infinity) : Interval::in_front();
      const HitResult hit = intersect(ray, sphere, interval);
      if (hit && wrong++ == 0)
        first = "ray " + str(ray.origin) + " + t " + str(ray.direction) + ", sphere " +
                str(sphere.centre) + " r " + num(sphere.radius) + ": hit at t " + num(hit->t) +
                " >= " + num(t_min);
    }
  }
  INFO(skipped << " of " << tests << " tests skipped by the filter");
  RT_EXPECT(wrong == 0,
            [&] { return std::to_string(wrong) + " wrong skips; the first: " + first; });
  CHECK(skipped > tests / 4);  // it does skip: a filter that never says "miss" is no use
}

TEST_CASE("every example scene renders bit for bit the same with and without filters",
          "[exercise][ch09]") {
  std::vector<std::string> files;
  for (const char* dir : {RT_CH06_SCENE_DIR, RT_CH07_SCENE_DIR, RT_CH09_SCENE_DIR})
    for (const auto& entry : std::filesystem::directory_iterator(dir))
      if (entry.path().extension() == ".json") files.push_back(entry.path().string());
  for (const auto& entry :
       std::filesystem::directory_iterator(std::string(RT_CH06_SCENE_DIR) + "/contest"))
    if (entry.path().extension() == ".h") files.push_back(entry.path().string());
  std::sort(files.begin(), files.end());
  for (const std::string& file : files) {
    Scene scene = read_scene(file, more_primitive_kinds(), obj_mesh_sources());
    // Smaller, the same picture's rays: an eighth of the width and height.
    if (scene.contest_size)
      scene.contest_size = 48;
    else
      scene.camera.width = std::max(1, scene.camera.width / 8),
      scene.camera.height = std::max(1, scene.camera.height / 8);
    const std::string differs = filters_change(scene);
    RT_EXPECT(differs.empty(), [&] { return file + ": " + differs; });
  }
}

TEST_CASE("300 seeded random contest scenes render bit for bit the same with and without filters",
          "[exercise][ch09]") {
  Random rng(20261224);
  int differing = 0;
  std::string first;
  for (int k = 0; k < 300; ++k) {
    const std::string text = random_contest_header(rng, k);
    const Scene scene = from_contest(parse_contest_scene(text, "random.h"));
    const std::string differs = filters_change(scene);
    if (!differs.empty() && differing++ == 0)
      first = "scene " + std::to_string(k) + ": " + differs + "\n" + text;
  }
  RT_EXPECT(differing == 0,
            [&] { return std::to_string(differing) + " of 300 differ; the first: " + first; });
}
