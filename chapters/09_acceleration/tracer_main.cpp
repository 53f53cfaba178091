// The course tracer, `tracer --help`: chapter 06's command line (tracer/tracer_cli.cpp) with
// chapter 07's cylinders, cones and tori among the kinds of object a JSON scene may hold, and
// meshes from OBJ files, and this chapter's BVH as the way rays find their hits (--accel bvh,
// the default).
#include <memory>

#include "06_minimal_tracer/tracer/tracer_cli.h"
#include "07_more_primitives/more_primitives.h"
#include "09_acceleration/obj_mesh.h"
#include "09_acceleration/scene_bvh.h"

int main(int argc, char** argv) {
  const rt::SceneSearches searches{{"bvh", [](const rt::Scene& scene, bool filters) {
                                      return rt::bvh_or_list(scene, filters);
                                    }}};
  return rt::tracer_main(argc, argv, rt::more_primitive_kinds(), rt::obj_mesh_sources(), searches);
}
