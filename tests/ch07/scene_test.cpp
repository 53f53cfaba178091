// Chapter 07: the new primitives in the course tracer. These render with your cylinder and
// with your intersections of chapters 02-06, so they are exercise tests.
#include <cmath>
#include <string>

#include "06_minimal_tracer/tracer/tracer.h"
#include "07_more_primitives/more_primitives.h"
#include "support/pictures.h"
#include "support/rt_test.h"

using namespace rt;

namespace {

Scene example() {
  Scene scene =
      read_scene(std::string(RT_CH07_SCENE_DIR) + "/more_primitives.json", more_primitive_kinds());
  scene.camera.width = 96;  // small: the property, not the picture, is tested
  scene.camera.height = 60;
  return scene;
}

}  // namespace

TEST_CASE(
    "the scene with every primitive renders the same with only the effects it needs as with all",
    "[exercise][ch07]") {
  const Scene scene = example();
  REQUIRE(scene.count<ShapeHandle>() ==
          6);  // two cylinders, a cone, a torus, a paraboloid, a hyperboloid
  RenderOptions automatic, all;
  automatic.effects = effects_needed(scene);
  all.effects = Effects::all();
  automatic.progress = all.progress = false;
  const Render a = render(scene, automatic), b = render(scene, all);
  const std::string differ = test::picture_difference(a.pixels, b.pixels, a.width);
  RT_EXPECT(differ.empty(),
            [&] { return "the picture with effects_needed against Effects::all(): " + differ; });
  CHECK(a.counts.total() < b.counts.total());
  for (const radiance& p : a.pixels)
    REQUIRE((std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)));
}

TEST_CASE(
    "the new primitives cast shadows and show in mirrors, and the picture is the same on any "
    "number of threads",
    "[exercise][ch07]") {
  const Scene scene = example();
  RenderOptions options;
  options.effects = effects_needed(scene);
  options.progress = false;
  options.threads = 1;
  const Render one = render(scene, options);
  options.threads = 3;
  const Render three = render(scene, options);
  const std::string differ = test::picture_difference(three.pixels, one.pixels, one.width);
  RT_EXPECT(differ.empty(), [&] { return "the picture on 3 threads against 1: " + differ; });
  // Without the torus, cone and cylinders the picture changes: they are really traced.
  Scene bare = scene;
  std::erase_if(bare.objects, [](const SceneObject& o) { return o.is<ShapeHandle>(); });
  const Render without = render(bare, options);
  RT_EXPECT(!test::picture_difference(without.pixels, one.pixels, one.width).empty(), [] {
    return std::string(
        "the picture without the cylinders, cone, torus and quadrics is the same "
        "as with them: they are not traced");
  });
  CHECK(one.counts.shadow > 0);
  CHECK(one.counts.reflection > 0);
}
