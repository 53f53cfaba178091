#pragma once
// mesh.h: indexed triangle meshes, and the procedural ones the course renders and tests.
//
// A mesh is a list of vertices and a list of triangles, each three indices into it. Two
// triangles that share an edge share its two vertices (the same numbers, not copies), which
// is what makes a closed mesh closed for a watertight intersection test. Every mesh made
// here is wound counter-clockwise seen from outside: (b - a) x (c - a) points outward.
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "rt/real.h"

namespace rt {

struct Mesh {
  std::vector<vec3> vertices;
  std::vector<std::array<std::uint32_t, 3>> triangles;

  // The three corners of triangle i.
  std::array<vec3, 3> corners(std::size_t i) const {
    const auto& t = triangles[i];
    return {vertices[t[0]], vertices[t[1]], vertices[t[2]]};
  }
};

// A closed sphere of triangles: an icosahedron whose faces are split into four, `subdivisions`
// times (0 to k_max_icosphere_subdivisions: icosphere_triangles(n) = 20 * 4^n triangles), every
// vertex pushed out to the sphere. Throws rt::invalid_input for a subdivision count outside
// that range or a radius that is not positive.
inline constexpr int k_max_icosphere_subdivisions = 7;  // 327,680 triangles, 23 MiB of corners
constexpr std::size_t icosphere_triangles(int subdivisions) {
  return std::size_t(20) << (2 * subdivisions);
}
Mesh icosphere(int subdivisions, const vec3& centre = {0, 0, 0}, real radius = 1);

// A parallelogram corner, corner + edge_u, corner + edge_u + edge_v, corner + edge_v as two
// triangles sharing the diagonal; its front faces the side edge_u x edge_v points to.
Mesh quad(const vec3& corner, const vec3& edge_u, const vec3& edge_v);

// The closed box between the corners lo and hi: 8 vertices, k_box_triangles = 12 triangles,
// two per face, wound outward. Neighbouring triangles on one face are coplanar: a seam with no
// angle.
inline constexpr std::size_t k_box_triangles = 12;
Mesh box(const vec3& lo, const vec3& hi);

// Every edge of the mesh once, as a pair of vertex indices (lower index first).
std::vector<std::array<std::uint32_t, 2>> edges(const Mesh& mesh);

// True when every edge belongs to exactly two triangles, which use it in opposite directions
// (a closed, consistently wound surface).
bool is_closed(const Mesh& mesh);

}  // namespace rt
