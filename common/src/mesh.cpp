#include "rt/mesh.h"

#include <map>
#include <string>

#include "rt/error.h"

namespace rt {
namespace {

using Edge = std::pair<std::uint32_t, std::uint32_t>;

Edge undirected(std::uint32_t a, std::uint32_t b) { return a < b ? Edge{a, b} : Edge{b, a}; }

}  // namespace

Mesh icosphere(int subdivisions, const vec3& centre, real radius) {
  if (subdivisions < 0 || subdivisions > k_max_icosphere_subdivisions)
    throw invalid_input("icosphere: " + std::to_string(subdivisions) +
                        " subdivisions; expected 0 to " +
                        std::to_string(k_max_icosphere_subdivisions));
  if (!(radius > 0) || !std::isfinite(radius) || !is_finite(centre))
    throw invalid_input("icosphere: radius " + std::to_string(radius) +
                        "; expected a positive finite radius");

  // The icosahedron: the twelve points (0, +-1, +-g), (+-1, +-g, 0), (+-g, 0, +-1), g the golden
  // ratio.
  const real g = (1 + std::sqrt(real(5))) / 2;
  std::vector<vec3> unit = {{-1, g, 0}, {1, g, 0}, {-1, -g, 0}, {1, -g, 0},
                            {0, -1, g}, {0, 1, g}, {0, -1, -g}, {0, 1, -g},
                            {g, 0, -1}, {g, 0, 1}, {-g, 0, -1}, {-g, 0, 1}};
  for (vec3& v : unit) v = glm::normalize(v);
  std::vector<std::array<std::uint32_t, 3>> faces = {
      {0, 11, 5},  {0, 5, 1},  {0, 1, 7},  {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
      {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
      {3, 8, 9},   {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};

  for (int level = 0; level < subdivisions; ++level) {
    // Each edge's midpoint is made once and shared by the two faces on either side.
    std::map<Edge, std::uint32_t> midpoints;
    const auto midpoint = [&](std::uint32_t a, std::uint32_t b) {
      const auto [it, inserted] =
          midpoints.try_emplace(undirected(a, b), std::uint32_t(unit.size()));
      if (inserted) unit.push_back(glm::normalize(unit[a] + unit[b]));
      return it->second;
    };
    std::vector<std::array<std::uint32_t, 3>> finer;
    finer.reserve(faces.size() * 4);
    for (const auto& [a, b, c] : faces) {
      const std::uint32_t ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
      finer.push_back({a, ab, ca});
      finer.push_back({b, bc, ab});
      finer.push_back({c, ca, bc});
      finer.push_back({ab, bc, ca});
    }
    faces = std::move(finer);
  }

  Mesh mesh;
  mesh.vertices.reserve(unit.size());
  for (const vec3& v : unit) mesh.vertices.push_back(centre + radius * v);
  mesh.triangles = std::move(faces);
  return mesh;
}

Mesh quad(const vec3& corner, const vec3& edge_u, const vec3& edge_v) {
  Mesh mesh;
  mesh.vertices = {corner, corner + edge_u, corner + edge_u + edge_v, corner + edge_v};
  mesh.triangles = {{0, 1, 2}, {0, 2, 3}};
  return mesh;
}

Mesh box(const vec3& lo, const vec3& hi) {
  Mesh mesh;
  for (int i = 0; i < 8; ++i)  // bit 0: x, bit 1: y, bit 2: z
    mesh.vertices.push_back({i & 1 ? hi.x : lo.x, i & 2 ? hi.y : lo.y, i & 4 ? hi.z : lo.z});
  // Each face as four corners counter-clockwise seen from outside, split along a diagonal.
  const std::uint32_t faces[6][4] = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4},
                                     {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};
  for (const auto& f : faces) {
    mesh.triangles.push_back({f[0], f[1], f[2]});
    mesh.triangles.push_back({f[0], f[2], f[3]});
  }
  return mesh;
}

std::vector<std::array<std::uint32_t, 2>> edges(const Mesh& mesh) {
  std::map<Edge, int> seen;
  std::vector<std::array<std::uint32_t, 2>> result;
  for (const auto& t : mesh.triangles)
    for (int i = 0; i < 3; ++i) {
      const Edge e = undirected(t[i], t[(i + 1) % 3]);
      if (seen[e]++ == 0) result.push_back({e.first, e.second});
    }
  return result;
}

bool is_closed(const Mesh& mesh) {
  std::map<Edge, int> directed;  // +1 for a -> b with a < b, -1 for the other direction
  std::map<Edge, int> uses;
  for (const auto& t : mesh.triangles)
    for (int i = 0; i < 3; ++i) {
      const std::uint32_t a = t[i], b = t[(i + 1) % 3];
      directed[undirected(a, b)] += a < b ? 1 : -1;
      ++uses[undirected(a, b)];
    }
  for (const auto& [edge, count] : uses)
    if (count != 2 || directed[edge] != 0) return false;
  return !uses.empty();
}

}  // namespace rt
