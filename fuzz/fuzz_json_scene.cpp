// Fuzzes the JSON scene parser (chapters/06_minimal_tracer/tracer/scene.h, with chapter 07's
// kinds): any bytes either make a scene the tracer can render (a valid camera, materials that
// exist, shapes with finite numbers, no more triangles than its budget) that renders to a finite
// picture, or rt::invalid_input with one line "fuzz.json...". nlohmann's own exceptions must never
// get out.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include "06_minimal_tracer/tracer/scene.h"
#include "07_more_primitives/more_primitives.h"  // chapter 07: cylinder, cone and torus objects
#include "fuzz/fuzz_support.h"
#include "rt/camera.h"
#include "rt/error.h"

namespace {

// Three icospheres of 7 subdivisions fit the real budget and take 2 s under ASan, most of it
// making triangles, not parsing; 20 * 4^4 triangles still reach every branch of the reader.
constexpr std::size_t k_fuzz_max_triangles = 5120;

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using rt::fuzz::require;
  const std::string text(reinterpret_cast<const char*>(data), size);
  const std::optional<rt::Scene> parsed = rt::fuzz::parsed_or_refused("fuzz.json", [&] {
    return rt::parse_json_scene(text, "fuzz.json", rt::more_primitive_kinds(),
                                k_fuzz_max_triangles);
  });
  if (!parsed) return 0;
  const rt::Scene& scene = *parsed;
  try {
    rt::validate(scene.camera);
  } catch (const rt::invalid_input& e) {
    rt::fuzz::fail(std::string("a scene was accepted with a bad camera: ") + e.what());
  }
  require(scene.depth >= 0 && scene.depth <= rt::k_max_contest_depth, "depth out of range");
  require(rt::is_finite(scene.ambient), "ambient not finite");
  require(!scene.materials.empty(), "no materials");
  for (const rt::Material& m : scene.materials)
    require(rt::is_finite(m.colour) && std::isfinite(m.ir) && m.ir > 0,
            "a material with a bad number");
  for (const rt::SceneObject& o : scene.objects) {
    require(o.material < scene.materials.size(), "an object with a material that does not exist");
    if (const auto* s = std::get_if<rt::Sphere>(&o.shape))
      require(rt::is_finite(s->centre) && std::isfinite(s->radius) && s->radius > 0,
              "a bad sphere");
    if (const auto* p = std::get_if<rt::Plane>(&o.shape))
      require(rt::is_finite(p->normal) && glm::length(p->normal) > 0 && std::isfinite(p->distance),
              "a bad plane");
    if (const auto* shape = std::get_if<rt::ShapeHandle>(&o.shape))
      require(*shape != nullptr, "a shape with no reader's result");
  }
  require(scene.triangle_count() <= k_fuzz_max_triangles, "more triangles than the budget");
  rt::fuzz::require_renders(scene);
  return 0;
}
