// Chapter 06: the course tracer's scene is one list of objects in the order of the file, and
// one search over it (rt::nearest, search.h) decides what a ray sees.
#include <string>
#include <utility>
#include <vector>

#include "06_minimal_tracer/tracer/tracer.h"
#include "ch06/shading_models.h"
#include "support/rt_test.h"

using namespace rt;

namespace {

// A JSON scene of one pixel, the eye at (0, 1, 0) looking straight down, shaded by colour only
// (the tests are about which object is found, not about light).
std::string looking_down(const std::string& objects) {
  return R"({ "camera": { "eye": [0, 1, 0], "look_at": [0, -5, 0], "up": [0, 0, -1], "fov": 1, "width": 1, "height": 1 },
  "materials": { "red": { "colour": [1, 0, 0], "kd": 1 }, "green": { "colour": [0, 1, 0], "kd": 1 },
                 "blue": { "colour": [0, 0, 1], "kd": 1 } },
  "objects": [ )" +
         objects + " ] }";
}

radiance seen(const std::string& objects) {
  const Scene scene = parse_json_scene(looking_down(objects), "scene.json");
  RenderOptions options;
  options.effects = effects_needed(scene);
  options.shading = Shading::colour_only;
  options.threads = 1;
  options.progress = false;
  return render(scene, options).pixels.at(0);
}

std::string name_of(const radiance& c) {
  if (c == radiance(1, 0, 0)) return "red";
  if (c == radiance(0, 1, 0)) return "green";
  if (c == radiance(0, 0, 1)) return "blue";
  return "something else (" + test::num(c.x) + ", " + test::num(c.y) + ", " + test::num(c.z) + ")";
}

const std::string k_red_sphere =
    R"({ "sphere": { "centre": [0, -3, 0], "radius": 1 }, "material": "red" })";
const std::string k_green_sphere =
    R"({ "sphere": { "centre": [0, -3, 0], "radius": 1 }, "material": "green" })";

}  // namespace

TEST_CASE("an object's id is its index in the file, whatever its kind", "[ch06]") {
  const Scene scene = parse_json_scene(
      looking_down(
          R"({ "mesh": { "box": { "min": [-1, -9, -1], "max": [1, -8, 1] } }, "material": "blue" },
                      { "plane": { "normal": [0, 1, 0], "distance": -20 }, "material": "green" },
                      { "sphere": { "centre": [0, -3, 0], "radius": 1 }, "material": "red" },
                      { "triangle": { "a": [-1, -5, -1], "b": [1, -5, -1], "c": [0, -5, 1] }, "material": "blue" })"),
      "order.json");
  REQUIRE(scene.objects.size() == 4);
  CHECK(scene.objects[0].is<TriangleMesh>());
  CHECK(scene.objects[1].is<Plane>());
  CHECK(scene.objects[2].is<Sphere>());
  CHECK(scene.objects[3].is<Triangle>());
  CHECK(scene.triangle_count() == 13);
}

TEST_CASE("two objects hit at the same t: the picture shows the one listed first",
          "[exercise][ch06]") {
  // Two equal spheres in one place: every ray hits both at the same t.
  const std::string red_first = name_of(seen(k_red_sphere + ", " + k_green_sphere));
  const std::string green_first = name_of(seen(k_green_sphere + ", " + k_red_sphere));
  RT_EXPECT(red_first == "red" && green_first == "green", [&] {
    return "red listed first showed " + red_first + ", green listed first showed " + green_first +
           "; expected the first listed: ties in t go to the smaller id (search.h)";
  });
}

TEST_CASE(
    "a mesh nearer than a sphere is found even when the eye is inside the mesh's bounding sphere",
    "[exercise][ch06]") {
  // A wide flat floor (top at y = 0) over a red sphere sunk below it (top at y = -0.1): the
  // floor's bounding sphere holds the eye, and its far side lies beyond the sphere's hit. A
  // search that asked the bound only up to the nearest hit so far skipped the floor.
  for (const bool sphere_first : {true, false}) {
    const std::string floor =
        R"({ "mesh": { "box": { "min": [-50, -1, -50], "max": [50, 0, 50] } }, "material": "blue" })";
    const std::string sunk =
        R"({ "sphere": { "centre": [0, -2, 0], "radius": 1.9 }, "material": "red" })";
    const std::string shown =
        name_of(seen(sphere_first ? sunk + ", " + floor : floor + ", " + sunk));
    RT_EXPECT(shown == "blue", [&] {
      return std::string("the floor (blue, t = 1) lies before the sphere (red, t = 1.1), listed ") +
             (sphere_first ? "after" : "before") + " it: the picture showed " + shown;
    });
  }
}

TEST_CASE("a shadow ray is blocked by any kind of object between the point and the light",
          "[exercise][ch06]") {
  // A floor lit from above by a lamp; a triangle, a mesh or a plane between them shadows it.
  const std::string lamp =
      R"({ "sphere": { "centre": [0, 10, 0], "radius": 0.5 }, "material": "lamp" })";
  const std::string floor =
      R"({ "plane": { "normal": [0, 1, 0], "distance": -3 }, "material": "matte" })";
  const auto lit = [&](const std::string& between) {
    const std::string text =
        R"({ "camera": { "eye": [0, 1, 0], "look_at": [0, -5, 0], "up": [0, 0, -1], "fov": 1, "width": 1, "height": 1 },
      "materials": { "lamp": { "colour": [1, 1, 1], "kl": 1 }, "matte": { "colour": [1, 1, 1], "kd": 1 } },
      "objects": [ )" +
        lamp + ", " + floor + (between.empty() ? "" : ", " + between) + " ] }";
    const Scene scene = parse_json_scene(text, "shadow.json");
    RenderOptions options;
    options.effects = effects_needed(scene);
    options.threads = 1;
    options.progress = false;
    return render(scene, options).pixels.at(0).x > 0;
  };
  REQUIRE(lit(""));
  // Above the eye (y = 1), so only the shadow rays meet them.
  const std::vector<std::pair<std::string, std::string>> blockers = {
      {"a triangle",
       R"({ "triangle": { "a": [-5, 5, -5], "b": [5, 5, -5], "c": [0, 5, 5] }, "material": "matte" })"},
      {"a mesh",
       R"({ "mesh": { "box": { "min": [-5, 5, -5], "max": [5, 6, 5] } }, "material": "matte" })"},
      {"a sphere", R"({ "sphere": { "centre": [0, 6, 0], "radius": 2 }, "material": "matte" })"}};
  std::string unshadowed;  // the blockers that did not shadow the floor
  for (const auto& blocker : blockers)
    if (lit(blocker.second)) unshadowed += (unshadowed.empty() ? "" : ", ") + blocker.first;
  RT_EXPECT(unshadowed.empty(), [&] {
    return unshadowed + " between the floor and the lamp did not shadow the floor\n" +
           ch06_test::which_exercise(
               "hint: your lit() answers as the page says here, so the scene's first_hit misses "
               "the blocker (tracer/scene_search.cpp); see "
               "docs/06_minimal_tracer.md#exercise-3-the-shadow-test");
  });
}
