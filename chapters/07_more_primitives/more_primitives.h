#pragma once
// Chapter 07's primitives in the course tracer: as rt::Shape for a Scene, and as kinds of
// object in JSON scene files (docs/07_more_primitives.md#in-the-course-tracer):
// clang-format off
//   { "cylinder": { "base": [x,y,z], "top": [x,y,z], "radius": r, "capped": true }, "material": "m" }
//   { "cone": { "apex": [x,y,z], "base": [x,y,z], "radius": r, "capped": true }, "material": "m" }
//   { "torus": { "centre": [x,y,z], "axis": [x,y,z], "major_radius": R, "minor_radius": r }, "material": "m" }
//   { "paraboloid": { "vertex": [x,y,z], "top": [x,y,z], "radius": r, "capped": true }, "material": "m" }
//   { "hyperboloid": { "centre": [x,y,z], "end": [x,y,z], "waist_radius": w, "end_radius": e,
//                      "capped": true }, "material": "m" }
// clang-format on
#include <memory>

#include "06_minimal_tracer/tracer/scene.h"
#include "07_more_primitives/cone.h"
#include "07_more_primitives/cylinder.h"
#include "07_more_primitives/quadric.h"
#include "07_more_primitives/torus.h"

namespace rt {

std::shared_ptr<const Shape> make_shape(const Cylinder& cylinder);
std::shared_ptr<const Shape> make_shape(const Cone& cone);
std::shared_ptr<const Shape> make_shape(const Torus& torus);
std::shared_ptr<const Shape> make_shape(const Quadric& quadric);

// "cylinder", "cone", "torus", "paraboloid" and "hyperboloid" for read_scene() and
// parse_json_scene().
const ObjectKinds& more_primitive_kinds();

}  // namespace rt
