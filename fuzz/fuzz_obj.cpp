// Fuzzes the OBJ reader (chapters/09_acceleration/obj_mesh.h): any bytes either make a mesh of
// finite triangles with an area, within the budget, with unit corner normals where it has
// normals, which renders to a finite picture the same with the BVH as with the list; or
// rt::invalid_input with one line "fuzz.obj:LINE: ..." (or "fuzz.obj: ...").
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include "09_acceleration/obj_mesh.h"
#include "09_acceleration/scene_bvh.h"
#include "fuzz/fuzz_support.h"
#include "rt/error.h"

namespace {
// Few triangles: the fuzzer's time goes to the reader, not to building meshes.
constexpr std::size_t k_fuzz_max_triangles = 2000;
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using rt::fuzz::require;
  const std::string text(reinterpret_cast<const char*>(data), size);
  const std::optional<rt::ObjMesh> parsed = rt::fuzz::parsed_or_refused(
      "fuzz.obj", [&] { return rt::parse_obj(text, "fuzz.obj", k_fuzz_max_triangles); });
  if (!parsed) return 0;
  const rt::ObjMesh& obj = *parsed;
  require(!obj.triangles.empty() && obj.triangles.size() <= k_fuzz_max_triangles,
          "a mesh with no triangle or over the budget");
  require(obj.normals.empty() || obj.normals.size() == obj.triangles.size(),
          "normals for some triangles only");
  for (const rt::Triangle& t : obj.triangles) {
    require(rt::is_finite(t.a) && rt::is_finite(t.b) && rt::is_finite(t.c), "a corner not finite");
    require(glm::length(glm::cross(t.b - t.a, t.c - t.a)) > 0, "a triangle without an area");
  }
  for (const auto& corners : obj.normals)
    for (const rt::vec3& n : corners)
      require(std::abs(glm::length(n) - 1) < 1e-12, "a corner normal not of unit length");
  // In a scene: a finite picture, the BVH's the same as the list's.
  rt::Scene scene;
  scene.materials.push_back({});
  scene.camera.width = 3, scene.camera.height = 2;
  scene.camera.eye = {0, 0, 10};
  scene.objects.push_back(
      {rt::TriangleMesh{obj.triangles, rt::bounding_sphere(obj.triangles), obj.normals}, 0});
  rt::fuzz::require_renders(scene);
  const rt::BvhSearch bvh(scene, true, 0);  // the tree, however few the primitives
  const rt::ListSearch list(scene);
  const rt::Ray ray{{0.1, 0.2, 10}, glm::normalize(rt::vec3(0.01, -0.02, -1))};
  const auto a = list.nearest(ray, rt::Interval::in_front()),
             b = bvh.nearest(ray, rt::Interval::in_front());
  require(a.has_value() == b.has_value() && (!a || (a->hit.t == b->hit.t && a->id == b->id)),
          "the BVH and the list disagree on a ray");
  return 0;
}
