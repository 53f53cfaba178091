#include "09_acceleration/obj_mesh.h"

#include <tiny_obj_loader.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <string_view>

#include "rt/basis.h"
#include "rt/error.h"
#include "rt/file.h"

namespace rt {
namespace {

// --- The strict check, line by line -------------------------------------------------------
// tinyobjloader reads leniently (a "v 0 0 x" is a vertex at the origin, an index beyond the
// vertices a warning): every line is checked here first, so that a bad file is refused with
// its line, never read as a different mesh.

std::vector<std::string_view> words(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    const std::size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r') ++i;
    if (i > start) out.push_back(line.substr(start, i - start));
  }
  return out;
}

class ObjChecker {
 public:
  ObjChecker(const std::string& text, const std::string& name) : name_(name) {
    // The counts of the whole file first: an index may refer to a vertex defined later.
    for_each_line(text, [&](const std::vector<std::string_view>& w) {
      if (w[0] == "v") ++vertices_;
      if (w[0] == "vn") ++normals_;
      if (w[0] == "vt") ++texture_;
    });
    std::size_t v = 0, vn = 0, vt = 0;
    for_each_line(text, [&](const std::vector<std::string_view>& w) {
      const std::string_view s = w[0];
      if (s == "v") {
        vertex_list_.push_back(
            numbers(w, 3, 7, "a vertex v x y z (an optional w or colour after it)", true));
        ++v;
      } else if (s == "vn") {
        normal_list_.push_back(numbers(w, 3, 3, "a normal vn x y z", false));
        if (largest_coordinate(normal_list_.back()) == 0)
          fail("the normal has length 0; expected a direction");
        ++vn;
      } else if (s == "vt") {
        numbers(w, 1, 3, "texture coordinates vt u [v [w]]", false);
        ++vt;
      } else if (s == "f") {
        if (w.size() < 4)
          fail("a face with " + std::to_string(w.size() - 1) + " corners; expected at least 3");
        for (std::size_t i = 1; i < w.size(); ++i) check_corner(w[i], v, vt, vn);
      } else if (s != "o" && s != "g" && s != "s" && s != "usemtl" && s != "mtllib" && s != "l" &&
                 s != "p") {
        fail("unknown statement '" + std::string(s) +
             "'; expected v, vn, vt, f, o, g, s, usemtl, mtllib, l or p (or a # comment)");
      }
    });
  }

  std::size_t vertices() const { return vertices_; }
  std::size_t normals() const { return normals_; }
  // Vertex or normal i as its line writes it, correctly rounded (tinyobjloader's own reading
  // of a number can be an ulp off, so the mesh takes only its faces from it).
  const vec3& vertex(std::size_t i) const { return vertex_list_[i]; }
  const vec3& normal(std::size_t i) const { return normal_list_[i]; }

 private:
  template <class Each>
  void for_each_line(const std::string& text, Each&& each) {
    line_ = 0;
    std::size_t start = 0;
    while (start <= text.size()) {
      std::size_t end = text.find('\n', start);
      if (end == std::string::npos) end = text.size();
      ++line_;
      std::string_view line(text.data() + start, end - start);
      if (!line.empty() && line.back() == '\r') line.remove_suffix(1);  // a CRLF file
      for (const char c : line)
        if ((static_cast<unsigned char>(c) < 0x20 && c != '\t') || c == 0x7f)
          fail("a control character (byte " + std::to_string(static_cast<unsigned char>(c)) +
               ") in the line; expected text");
      if (!line.empty() && line.back() == '\\')
        fail("a line that ends in \\ (a continuation); expected each statement on one line");
      line = line.substr(0, line.find('#'));
      const std::vector<std::string_view> w = words(line);
      if (!w.empty()) each(w);
      start = end + 1;
    }
  }

  [[noreturn]] void fail(const std::string& what) const {
    throw invalid_input(name_ + ":" + std::to_string(line_) + ": " + what);
  }

  real number(std::string_view word) const {
    // from_chars takes no '+', which OBJ writers sometimes put before a number.
    if (word.size() > 1 && word[0] == '+' && word[1] != '-') word.remove_prefix(1);
    real x = 0;
    const auto [end, error] = std::from_chars(word.data(), word.data() + word.size(), x);
    if (error != std::errc() || end != word.data() + word.size()) {
      if (error == std::errc::result_out_of_range)
        fail("'" + std::string(word) + "' is out of range; expected numbers within +-" +
             number_text(k_max_coordinate));
      fail("'" + std::string(word) + "' is not a number; expected a number such as 0.25 or -1e3");
    }
    return x;
  }

  // The line's numbers after its statement, checked (least to most of them, finite, the first
  // three within +-k_max_coordinate for coordinates); returns the first three (0 for absent).
  vec3 numbers(const std::vector<std::string_view>& w, std::size_t least, std::size_t most,
               const std::string& expected, bool coordinates) const {
    if (w.size() - 1 < least || w.size() - 1 > most)
      fail(std::to_string(w.size() - 1) + " numbers; expected " + expected);
    vec3 first{0, 0, 0};
    for (std::size_t i = 1; i < w.size(); ++i) {
      const real x = number(w[i]);
      if (i <= 3) first[int(i - 1)] = x;
      if (!std::isfinite(x))
        fail("'" + std::string(w[i]) + "' is not finite; expected finite numbers");
      if (coordinates && i <= 3 && !(std::abs(x) <= k_max_coordinate))
        fail("'" + std::string(w[i]) + "' is out of range; expected coordinates within +-" +
             number_text(k_max_coordinate));
    }
    return first;
  }

  // One index of a corner: 1-based, or negative (from the last one so far); never 0. `what`
  // and `what_plural` name the kind ("vertex", "vertices").
  void check_index(std::string_view word, std::size_t so_far, std::size_t total, const char* what,
                   const char* what_plural) const {
    long long i = 0;
    const auto [end, error] = std::from_chars(word.data(), word.data() + word.size(), i);
    if (error != std::errc() || end != word.data() + word.size())
      fail("'" + std::string(word) + "' is not an index; expected a whole number (1 is the first " +
           what + ")");
    if (i == 0)
      fail("index 0; expected 1 for the first " + std::string(what) +
           " (OBJ counts from 1), or -1 for the last");
    const bool in_range = i > 0 ? std::size_t(i) <= total : std::size_t(-i) <= so_far;
    if (!in_range)
      fail("index " + std::to_string(i) + " is beyond the " + what_plural +
           (i > 0 ? " of the file (" + std::to_string(total) + ")"
                  : " so far (" + std::to_string(so_far) + ")") +
           "; expected an index of one that exists");
  }

  // v, v/t, v//n or v/t/n.
  void check_corner(std::string_view corner, std::size_t v, std::size_t vt, std::size_t vn) const {
    const std::size_t a = corner.find('/');
    check_index(corner.substr(0, a), v, vertices_, "vertex", "vertices");
    if (a == std::string_view::npos) return;
    const std::size_t b = corner.find('/', a + 1);
    const std::string_view t = corner.substr(a + 1, b == std::string_view::npos ? b : b - a - 1);
    if (!t.empty()) check_index(t, vt, texture_, "texture coordinate", "texture coordinates");
    if (b == std::string_view::npos) return;
    check_index(corner.substr(b + 1), vn, normals_, "normal", "normals");
  }

  const std::string& name_;
  std::size_t line_ = 0;
  std::size_t vertices_ = 0, normals_ = 0, texture_ = 0;  // in the whole file
  std::vector<vec3> vertex_list_, normal_list_;
};

// The unit normal of a triangle, from its edges scaled by a power of two first (exact), so
// that neither a huge triangle's cross product overflows nor a tiny one's underflows; NaN for
// a triangle without an area.
vec3 own_normal(const Triangle& t) {
  const vec3 edge_b = t.b - t.a, edge_c = t.c - t.a;
  const real size = std::max(largest_coordinate(edge_b), largest_coordinate(edge_c));
  if (!(size > 0) || !std::isfinite(size)) return vec3(std::nan(""));
  const int e = std::ilogb(size);
  return unit_vector_of(
      glm::cross(scale_by_power_of_two(edge_b, -e), scale_by_power_of_two(edge_c, -e)));
}

}  // namespace

ObjMesh parse_obj(const std::string& text, const std::string& name, std::size_t max_triangles) {
  const ObjChecker checked(text, name);
  tinyobj::ObjReader reader;
  tinyobj::ObjReaderConfig config;
  config.triangulate = true;
  config.vertex_color = false;
  if (!reader.ParseFromString(text, "", config))
    throw invalid_input(name + ": " + reader.Error().substr(0, reader.Error().find('\n')) +
                        "; expected a Wavefront OBJ file");
  const tinyobj::attrib_t& attrib = reader.GetAttrib();
  // The check and tinyobjloader must have read the same file: the same vertices and normals.
  if (attrib.vertices.size() != 3 * checked.vertices() ||
      attrib.normals.size() != 3 * checked.normals())
    throw invalid_input(name + ": read as " + std::to_string(attrib.vertices.size() / 3) +
                        " vertices and " + std::to_string(attrib.normals.size() / 3) +
                        " normals where its lines have " + std::to_string(checked.vertices()) +
                        " and " + std::to_string(checked.normals()) +
                        "; expected a plain OBJ file (one statement per line)");
  ObjMesh mesh;
  bool any_normals = false;
  for (const tinyobj::shape_t& shape : reader.GetShapes()) {
    const std::vector<tinyobj::index_t>& corners = shape.mesh.indices;
    for (const tinyobj::index_t& corner : corners)
      if (corner.vertex_index < 0 || std::size_t(corner.vertex_index) >= checked.vertices() ||
          corner.normal_index >= int(checked.normals()))
        throw invalid_input(name +
                            ": a face refers to a vertex or normal the file does not have; "
                            "expected a plain OBJ file (one statement per line)");
    for (std::size_t f = 0; f + 2 < corners.size(); f += 3) {
      const Triangle t{checked.vertex(std::size_t(corners[f].vertex_index)),
                       checked.vertex(std::size_t(corners[f + 1].vertex_index)),
                       checked.vertex(std::size_t(corners[f + 2].vertex_index))};
      // A triangle without an area can never be hit: left out (models have some).
      const vec3 own = own_normal(t);
      if (!is_finite(own)) continue;
      if (mesh.triangles.size() == max_triangles)
        throw invalid_input(name + ": more than " + std::to_string(max_triangles) +
                            " triangles; expected at most that many in the scene");
      mesh.triangles.push_back(t);
      std::array<vec3, 3> n;
      bool has_normals = true;
      for (std::size_t k = 0; k < 3; ++k) {
        has_normals = has_normals && corners[f + k].normal_index >= 0;
        if (has_normals)
          n[k] = unit_vector_of(checked.normal(std::size_t(corners[f + k].normal_index)));
      }
      any_normals = any_normals || has_normals;
      if (!has_normals) n = {own, own, own};
      mesh.normals.push_back(n);
    }
  }
  if (mesh.triangles.empty())
    throw invalid_input(
        name + ": no triangle with an area; expected faces (f lines) of three or more vertices");
  if (!any_normals) mesh.normals.clear();
  return mesh;
}

namespace {

// Scale, then rotate about an axis through the origin, then translate: the JSON's transform.
struct Transform {
  vec3 scale{1, 1, 1};
  vec3 axis{0, 0, 1};
  real degrees = 0;
  vec3 translate{0, 0, 0};

  vec3 rotated(const vec3& p) const {  // Rodrigues' formula about the unit axis
    const real a = radians(degrees), c = std::cos(a), s = std::sin(a);
    return c * p + s * glm::cross(axis, p) + (1 - c) * glm::dot(axis, p) * axis;
  }
  vec3 point(const vec3& p) const { return rotated(p * scale) + translate; }
  // Normals transform by the inverse transpose: 1 / scale, then the same rotation. Only the
  // direction matters, so 1 / scale is taken relative to its smallest (factors <= 1: no
  // overflow for any scale); `fallback` (the triangle's own) where that underflows to 0.
  vec3 normal(const vec3& n, const vec3& fallback) const {
    const real smallest = std::min({scale.x, scale.y, scale.z});
    const vec3 turned = unit_vector_of(rotated(n * (smallest / scale)));
    return is_finite(turned) ? turned : fallback;
  }
};

Transform read_transform(const SceneReader& m) {
  Transform t;
  if (m.has("scale")) {
    const SceneReader::json& s = m.raw("scale");
    t.scale = s.is_array() ? m.vector("scale") : vec3(m.number("scale"));
    for (int i = 0; i < 3; ++i)
      if (!(t.scale[i] > 0))
        m.at("scale").fail(number_text(t.scale[i]) +
                           " is out of range; expected a scale > 0 (one number, or [x, y, z])");
  }
  if (m.has("rotate")) {
    const SceneReader r = m.object("rotate");
    t.axis = glm::normalize(r.direction("axis", "an axis direction"));
    t.degrees = r.number("degrees", -360, 360);
    r.no_other_keys("axis or degrees");
  }
  if (m.has("translate")) t.translate = m.vector("translate");
  return t;
}

}  // namespace

TriangleMesh read_obj_mesh(const SceneReader& m, std::size_t max_triangles) {
  const std::string relative = m.text("obj");
  const std::filesystem::path folder = std::filesystem::path(m.file()).parent_path();
  const std::string path = (folder / relative).string();
  const Transform transform = read_transform(m);
  m.no_other_keys("obj, scale, rotate or translate");
  const ObjMesh obj = parse_obj(read_file(path, "OBJ file", k_max_obj_bytes), path, max_triangles);
  TriangleMesh mesh;
  for (std::size_t i = 0; i < obj.triangles.size(); ++i) {
    const Triangle& t = obj.triangles[i];
    const Triangle moved{transform.point(t.a), transform.point(t.b), transform.point(t.c)};
    for (const vec3& p : {moved.a, moved.b, moved.c})
      if (!(largest_coordinate(p) <= k_max_coordinate))
        m.fail(path + ": triangle " + std::to_string(i + 1) + " is moved to " +
               number_text(largest_coordinate(p)) +
               " from the origin; expected coordinates within +-" + number_text(k_max_coordinate));
    const vec3 own = own_normal(moved);
    if (!is_finite(own)) continue;  // no area left after a tiny scale: never hit
    mesh.triangles.push_back(moved);
    if (!obj.normals.empty()) {
      mesh.normals.push_back({transform.normal(obj.normals[i][0], own),
                              transform.normal(obj.normals[i][1], own),
                              transform.normal(obj.normals[i][2], own)});
    }
  }
  if (mesh.triangles.empty())
    m.fail(path + ": no triangle keeps an area at this scale; expected a larger scale");
  mesh.bound = bounding_sphere(mesh.triangles);
  return mesh;
}

const MeshSources& obj_mesh_sources() {
  static const MeshSources sources{{"obj", read_obj_mesh}};
  return sources;
}

}  // namespace rt
