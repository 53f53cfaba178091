#pragma once
// obj_mesh.h: real meshes from Wavefront OBJ files, for JSON scenes (docs/09_acceleration.md,
// "Real meshes: OBJ files"). Not an exercise.
//
//   { "mesh": { "obj": "models/cube.obj", "scale": 2, "rotate": { "axis": [0, 1, 0],
//     "degrees": 30 }, "translate": [0, 1, 0] }, "material": "clay" }
//
// The path is relative to the scene file. Each vertex is scaled (one number, or one per axis),
// then rotated about an axis through the origin, then translated. Polygons are triangulated
// (tinyobjloader reads the file); a file with a normal for every corner of a face is shaded
// with those normals, interpolated by chapter 05's barycentric weights, others flat.
//
// The file is checked line by line first, as strictly as a scene: every error is
// rt::invalid_input with one line "FILE:LINE: what is wrong; expected ...". A statement other
// than v, vn, vt, f, o, g, s, usemtl, mtllib, l or p; a vertex without three finite numbers or
// beyond +-k_max_coordinate; a normal of length 0; a face with fewer than three corners, an
// index of 0, or one beyond the vertices (or normals, texture coordinates) the file has; a file
// with no triangle that has an area; more triangles than the scene may have.
#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "06_minimal_tracer/tracer/scene.h"
#include "06_minimal_tracer/tracer/scene_reader.h"

namespace rt {

// The largest OBJ file read: a model of the scene's 2^20 triangles with normals and texture
// coordinates is some 100 MB of text; a file five times that is refused before it is read.
inline constexpr std::size_t k_max_obj_bytes = std::size_t(512) << 20;

// An OBJ file's triangles, and each corner's normal where the file gives all three (else the
// triangle's own, flat).
struct ObjMesh {
  std::vector<Triangle> triangles;
  std::vector<std::array<vec3, 3>> normals;  // empty when the file has no normals at all
};

// The OBJ text of a file called `name` (for messages). Throws rt::invalid_input as above, and
// when it has more than max_triangles triangles.
ObjMesh parse_obj(const std::string& text, const std::string& name, std::size_t max_triangles);

// "mesh": { "obj": ... } of a JSON scene (obj_mesh.h's first lines), relative to the scene's
// folder; for parse_json_scene's mesh sources.
TriangleMesh read_obj_mesh(const SceneReader& mesh, std::size_t max_triangles);

// The mesh sources this chapter adds to JSON scenes: "obj".
const MeshSources& obj_mesh_sources();

}  // namespace rt
