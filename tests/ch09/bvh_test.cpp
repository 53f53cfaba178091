// Chapter 09's BVH (bvh.h) and the tracer's search over it (scene_bvh.h): the tree holds every
// primitive once inside boxes that nest, its slab test never refuses a box a ray touches, and
// the picture it gives is the list's, bit for bit, on every scene of the course and on seeded
// random ones.
#include "09_acceleration/bvh.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "06_minimal_tracer/tracer/tracer.h"
#include "07_more_primitives/more_primitives.h"
#include "09_acceleration/box_variants.h"
#include "09_acceleration/obj_mesh.h"
#include "09_acceleration/scene_bvh.h"
#include "support/rt_test.h"

using namespace rt;
using rt::test::num;
using rt::test::str;

namespace {

bool inside(const Box& inner, const Box& outer) {
  return glm::all(glm::greaterThanEqual(inner.lo, outer.lo)) &&
         glm::all(glm::lessThanEqual(inner.hi, outer.hi));
}

std::vector<Box> random_boxes(Random& random, int count, real spread, real size) {
  std::vector<Box> boxes;
  for (int i = 0; i < count; ++i) {
    const vec3 c = random.in_cube(spread);
    const vec3 e(random.uniform(0, size), random.uniform(0, size), random.uniform(0, size));
    boxes.push_back({c - e, c + e});
  }
  return boxes;
}

// Renders with every object in turn and with the BVH; the pictures and the ray counts must
// be the same, bit for bit. Returns "" or what differs.
std::string list_against_bvh(const Scene& scene) {
  RenderOptions options;
  options.effects = effects_needed(scene);
  options.threads = 1;
  options.progress = false;
  const Render list = render(scene, options);
  const BvhSearch bvh(scene, true, 0);  // the tree, however few the primitives
  options.search = &bvh;
  const Render fast = render(scene, options);
  for (std::size_t i = 0; i < list.pixels.size(); ++i)
    if (list.pixels[i] != fast.pixels[i]) {
      const int x = int(i) % list.width, y = int(i) / list.width;
      return "pixel (" + std::to_string(x) + ", " + std::to_string(y) + "): the list gives " +
             str(list.pixels[i]) + ", the BVH " + str(fast.pixels[i]);
    }
  if (ray_statistics(list.counts) != ray_statistics(fast.counts))
    return "ray counts: the list " + ray_statistics(list.counts) + ", the BVH " +
           ray_statistics(fast.counts);
  return "";
}

// A seeded random JSON scene with every kind of object the tracer knows, small and many, some
// touching and overlapping, mirrors and glass among them, at 40 x 30 pixels.
std::string random_scene(Random& random) {
  const auto v = [&](real half) {
    const vec3 p = random.in_cube(half);
    return "[" + num(p.x) + ", " + num(p.y) + ", " + num(p.z) + "]";
  };
  const auto r = [&](real lo, real hi) { return num(random.uniform(lo, hi)); };
  std::string objects = R"({ "plane": { "normal": [0, 1, 0], "distance": -2 }, "material": "m0" })";
  const char* materials[] = {"m0", "m1", "m2", "m3"};
  const auto material = [&] { return std::string(materials[int(random.uniform(0, 4))]); };
  const int count = 4 + int(random.uniform(0, 12));
  for (int i = 0; i < count; ++i) {
    const int kind = int(random.uniform(0, 7));
    std::string o;
    if (kind == 0) o = R"("sphere": { "centre": )" + v(2) + R"(, "radius": )" + r(0.1, 0.8) + " }";
    if (kind == 1)
      o = R"("triangle": { "a": )" + v(2) + R"(, "b": )" + v(2) + R"(, "c": )" + v(2) + " }";
    if (kind == 2)
      o = R"("mesh": { "icosphere": { "subdivisions": )" +
          std::to_string(int(random.uniform(0, 3))) + R"(, "centre": )" + v(2) + R"(, "radius": )" +
          r(0.2, 0.9) + " } }";
    if (kind == 3) {
      const vec3 lo = random.in_cube(2);
      const vec3 hi =
          lo + vec3(random.uniform(0.1, 1), random.uniform(0.1, 1), random.uniform(0.1, 1));
      o = R"("mesh": { "box": { "min": [)" + num(lo.x) + ", " + num(lo.y) + ", " + num(lo.z) +
          R"(], "max": [)" + num(hi.x) + ", " + num(hi.y) + ", " + num(hi.z) + "] } }";
    }
    if (kind == 4)
      o = R"("cylinder": { "base": )" + v(2) + R"(, "top": )" + v(2) + R"(, "radius": )" +
          r(0.05, 0.5) + " }";
    if (kind == 5)
      o = R"("cone": { "apex": )" + v(2) + R"(, "base": )" + v(2) + R"(, "radius": )" +
          r(0.1, 0.6) + " }";
    if (kind == 6)
      o = R"("torus": { "centre": )" + v(2) + R"(, "axis": )" + v(1) +
          R"(, "major_radius": 0.6, "minor_radius": )" + r(0.1, 0.4) + " }";
    objects += ",\n{ " + o + R"(, "material": ")" + material() + R"(" })";
  }
  objects += R"(,
{ "sphere": { "centre": [3, 6, 4], "radius": 0.8 }, "material": "lamp" })";
  return R"({ "camera": { "eye": [0.3, 1.1, 7], "look_at": [0, 0, 0], "up": [0, 1, 0], "fov": 45,
  "width": 40, "height": 30 }, "depth": 4, "ambient": [0.05, 0.05, 0.05],
  "materials": { "m0": { "colour": [0.8, 0.7, 0.6], "kd": 0.8 },
    "m1": { "colour": [0.5, 0.9, 0.6], "kd": 0.3, "ks": 0.6 },
    "m2": { "colour": [1, 1, 1], "kd": 0.05, "ks": 0.1, "kt": 0.8, "ir": 1.5 },
    "m3": { "colour": [0.3, 0.4, 0.9], "kd": 0.6, "ks": 0.2 },
    "lamp": { "colour": [1, 1, 1], "kl": 0.9 } },
  "objects": [)" +
         objects + "] }";
}

}  // namespace

TEST_CASE("the BVH holds every primitive once, in boxes that nest, nodes in depth-first order",
          "[ch09]") {
  Random random(9001);
  for (int count : {1, 2, 5, 17, 300, 5000}) {
    const std::vector<Box> boxes = random_boxes(random, count, 10, 0.7);
    const Bvh bvh(boxes);
    const std::vector<BvhNode>& nodes = bvh.nodes();
    std::vector<int> seen(boxes.size(), 0);
    int leaves = 0;
    std::string problem;
    // Walk it as the traversal does: a node's first child is the next node.
    std::vector<std::pair<std::uint32_t, Box>> stack{{0, nodes[0].box}};
    while (!stack.empty() && problem.empty()) {
      const auto [index, parent] = stack.back();
      stack.pop_back();
      const BvhNode& n = nodes[index];
      if (!inside(n.box, parent))
        problem = "node " + std::to_string(index) + " is not inside its parent";
      if (n.count > 0) {
        ++leaves;
        // Its primitives' boxes lie inside: found through the traversal itself.
        continue;
      }
      if (n.index <= index + 1 || n.index >= nodes.size())
        problem = "inner node " + std::to_string(index) + " has its second child at " +
                  std::to_string(n.index) + ", not after its first (depth-first order)";
      stack.push_back({index + 1, n.box});
      stack.push_back({n.index, n.box});
    }
    RT_EXPECT(problem.empty(),
              [&] { return "with " + std::to_string(count) + " boxes: " + problem; });
    // Every primitive once: a ray through everything (an interval with nothing cut off, from
    // far outside along a diagonal, is not enough): ask each box by its own centre.
    for (std::size_t i = 0; i < boxes.size(); ++i) {
      const Ray ray{centre(boxes[i]), vec3(0, 0, 0)};
      std::vector<std::size_t> found;
      NearestSoFar<Hit> none;
      bvh.nearest(ray, Interval::closed(0, 0), none, [&](std::size_t slot, const Interval&) {
        found.push_back(bvh.order()[slot]);
        return HitResult{};
      });
      for (std::size_t id : found) ++seen[id];
      RT_EXPECT(std::count(found.begin(), found.end(), i) == 1, [&] {
        return "with " + std::to_string(count) + " boxes, a ray standing at the centre of box " +
               std::to_string(i) + " is not offered that primitive exactly once";
      });
    }
    CHECK(int(bvh.stats().leaves) == leaves);
    CHECK(bvh.stats().primitives == boxes.size());
  }
}

TEST_CASE("the BVH's slab test never refuses a box that a ray touches, at any scale", "[ch09]") {
  Random random(424242);
  test::Failures failures("a ray that touches the box (double-double reference) may enter it");
  for (real scale : {1e-6, 1.0, 1e4, 1e8}) {
    for (int k = 0; k < 400; ++k) {
      const vec3 c = random.in_cube(scale);
      const vec3 e = scale * vec3(random.uniform(0, 1), random.uniform(0, 1), random.uniform(0, 1));
      const Box box{c - e, c + e};
      for (const Ray& ray : rays_at_box_edges(box, c + 5 * scale * random.unit_vector(),
                                              scale * 1e-3, 4, std::uint64_t(k))) {
        const bool touches = reference_box_span(ray, box, Interval::in_front()).has_value();
        const bool may = may_enter(BvhRay(ray), box, 0, k_infinity);
        failures.record(!touches || may, 1, [&] {
          return "ray " + str(ray.origin) + " + t " + str(ray.direction) + ", box " + str(box.lo) +
                 " .. " + str(box.hi) + ": the reference says it touches, may_enter says no";
        });
      }
    }
  }
  // Direction components of +0 and -0, the origin in a face's plane.
  const Box unit{vec3(0), vec3(1)};
  for (real zero : {0.0, -0.0}) {
    const Ray in_face{vec3(0, 0.5, -1), vec3(zero, zero, 1)};
    failures.record(may_enter(BvhRay(in_face), unit, 0, k_infinity), 1,
                    [&] { return "a ray in the face x = 0 (d_x = " + num(zero) + ") is refused"; });
    const Ray beside{vec3(-1e-300, 0.5, -1), vec3(zero, 0, 1)};
    failures.record(!may_enter(BvhRay(beside), unit, 0, k_infinity), 1,
                    [&] { return "a ray parallel to x = 0 just outside is taken in"; });
  }
  RT_EXPECT(failures.none(), [&] { return failures.report(); });
}

TEST_CASE("with the BVH the course's scenes render bit for bit as with the list",
          "[exercise][ch09]") {
  std::vector<std::string> files = {std::string(RT_CH06_SCENE_DIR) + "/contest/test1.h"};
  for (const char* dir : {RT_CH06_SCENE_DIR, RT_CH07_SCENE_DIR, RT_CH09_SCENE_DIR})
    for (const auto& entry : std::filesystem::directory_iterator(dir))
      if (entry.path().extension() == ".json") files.push_back(entry.path().string());
  std::sort(files.begin(), files.end());
  for (const std::string& file : files) {
    Scene scene = read_scene(file, more_primitive_kinds(), obj_mesh_sources());
    // Smaller, the same picture's rays: a quarter of the width and height.
    if (scene.contest_size)
      scene.contest_size = 64;
    else
      scene.camera.width /= 4, scene.camera.height /= 4;
    const std::string differs = list_against_bvh(scene);
    RT_EXPECT(differs.empty(), [&] { return file + ": " + differs; });
  }
}

TEST_CASE("with the BVH 200 seeded random scenes render bit for bit as with the list",
          "[exercise][ch09]") {
  Random random(20261218);
  int differing = 0;
  std::string first;
  for (int k = 0; k < 200; ++k) {
    const std::string text = random_scene(random);
    const Scene scene =
        parse_json_scene(text, "random scene " + std::to_string(k), more_primitive_kinds());
    const std::string differs = list_against_bvh(scene);
    if (!differs.empty() && differing++ == 0)
      first = "random scene " + std::to_string(k) + ": " + differs + "\n" + text;
  }
  RT_EXPECT(differing == 0,
            [&] { return std::to_string(differing) + " of 200 differ; the first: " + first; });
}

TEST_CASE("a tie between two objects goes to the smaller id, with the BVH as with the list",
          "[exercise][ch09]") {
  // Two triangles sharing an edge, the ray through the edge; the same sphere twice.
  const std::string text = R"({ "camera": { "eye": [0, 0, 5], "look_at": [0, 0, 0], "up": [0, 1, 0],
    "fov": 30, "width": 31, "height": 31 }, "materials": {
    "a": { "colour": [1, 0, 0], "kd": 1 }, "b": { "colour": [0, 1, 0], "kd": 1 },
    "lamp": { "colour": [1, 1, 1], "kl": 1 } },
    "objects": [
      { "sphere": { "centre": [0.5, 0.5, 0], "radius": 0.3 }, "material": "b" },
      { "sphere": { "centre": [0.5, 0.5, 0], "radius": 0.3 }, "material": "a" },
      { "triangle": { "a": [-1, -1, 0], "b": [0, -1, 0], "c": [0, 0, 0] }, "material": "a" },
      { "triangle": { "a": [-1, -1, 0], "b": [0, 0, 0], "c": [-1, 0, 0] }, "material": "b" },
      { "sphere": { "centre": [0, 4, 6], "radius": 0.5 }, "material": "lamp" } ] })";
  const Scene scene = parse_json_scene(text, "ties", more_primitive_kinds());
  const BvhSearch bvh(scene, true, 0);  // the tree, however few the primitives
  const ListSearch list(scene);
  const Ray to_sphere{vec3(0.5, 0.5, 5), vec3(0, 0, -1)};
  const Ray to_edge{vec3(-0.5, -0.5, 5), vec3(0, 0, -1)};
  for (const Ray& ray : {to_sphere, to_edge}) {
    const auto a = list.nearest(ray, Interval::in_front());
    const auto b = bvh.nearest(ray, Interval::in_front());
    REQUIRE(a);
    REQUIRE(b);
    CHECK(a->id == b->id);
    CHECK(a->hit.t == b->hit.t);
  }
  CHECK(bvh.nearest(to_sphere, Interval::in_front())->id == 0);
  CHECK(bvh.nearest(to_edge, Interval::in_front())->id == 2);
  CHECK_THAT(list_against_bvh(scene), test::matches_regex("^$"));
}

TEST_CASE("a shadow ray through the BVH is blocked exactly when the list finds a blocker",
          "[exercise][ch09]") {
  Random random(77);
  for (int k = 0; k < 20; ++k) {
    const Scene scene = parse_json_scene(random_scene(random), "random", more_primitive_kinds());
    const BvhSearch bvh(scene, true, 0);  // the tree, however few the primitives
    const ListSearch list(scene);
    int disagree = 0;
    for (int i = 0; i < 300; ++i) {
      const Ray ray{random.in_cube(2.5), random.unit_vector()};
      const Interval before{0, random.uniform(0.5, 6), End::open, End::open};
      const std::size_t skip = scene.objects.size() - 1;  // the lamp
      disagree += list.first_blocker(ray, before, skip).has_value() !=
                  bvh.first_blocker(ray, before, skip).has_value();
    }
    RT_EXPECT(disagree == 0, [&] {
      return "scene " + std::to_string(k) + ": " + std::to_string(disagree) +
             " of 300 shadow rays blocked by one search and not the other";
    });
  }
}
