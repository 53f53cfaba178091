#include "06_minimal_tracer/tracer/scene.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "06_minimal_tracer/tracer/scene_reader.h"
#include "rt/error.h"
#include "rt/file.h"
#include "rt/search.h"

namespace rt {

Scene from_contest(const ContestScene& contest) {
  Scene scene;
  scene.ambient = contest.ambient;
  scene.depth = contest.depth;
  scene.contest_size = contest.size;
  scene.contest_aov = contest.aov;
  for (const ContestSphere& s : contest.spheres) {
    scene.materials.push_back({s.colour, s.kd, s.ks, s.kt, s.kl, s.ir});
    scene.objects.push_back({Sphere{s.centre, s.radius}, scene.materials.size() - 1});
  }
  return scene;
}

std::vector<std::size_t> Scene::lights() const {
  std::vector<std::size_t> ids;
  for (std::size_t id = 0; id < objects.size(); ++id)
    if (objects[id].is<Sphere>() && materials[objects[id].material].kl != 0) ids.push_back(id);
  return ids;
}

std::size_t Scene::triangle_count() const {
  std::size_t count = 0;
  for (const SceneObject& o : objects) {
    if (const TriangleMesh* mesh = std::get_if<TriangleMesh>(&o.shape))
      count += mesh->triangles.size();
    count += o.is<Triangle>();
  }
  return count;
}

Sphere bounding_sphere(const std::vector<Triangle>& triangles) {
  vec3 lo(k_infinity), hi(-k_infinity);
  for (const Triangle& t : triangles)
    for (const vec3& p : {t.a, t.b, t.c}) lo = glm::min(lo, p), hi = glm::max(hi, p);
  const vec3 centre = (lo + hi) / 2.0;
  real radius = 0;
  for (const Triangle& t : triangles)
    for (const vec3& p : {t.a, t.b, t.c}) radius = std::max(radius, glm::length(p - centre));
  // Rounding in the sphere test must not cut off a corner: 1e-9 relative is far above it.
  constexpr real k_bound_margin = 1e-9;
  return {centre, radius * (1 + k_bound_margin) + k_bound_margin * glm::length(centre) + 1e-300};
}

namespace {

using json = nlohmann::json;

// Finds a key that appears twice in one object (plain JSON parsers keep the last one
// silently). A SAX pass of its own, after the parse: nlohmann's parse callback would do it in
// one pass, but it rescans the parent container at the end of every object, quadratic in the
// number of objects; this pass is linear.
struct DuplicateKeys : nlohmann::json_sax<json> {
  std::vector<std::set<std::string>> keys;
  std::string duplicate;
  bool key(string_t& k) override {
    if (!keys.empty() && !keys.back().insert(k).second) duplicate = k;
    return duplicate.empty();  // false stops the pass at the first duplicate
  }
  bool start_object(std::size_t) override {
    keys.emplace_back();
    return true;
  }
  bool end_object() override {
    keys.pop_back();
    return true;
  }
  bool null() override { return true; }
  bool boolean(bool) override { return true; }
  bool number_integer(number_integer_t) override { return true; }
  bool number_unsigned(number_unsigned_t) override { return true; }
  bool number_float(number_float_t, const string_t&) override { return true; }
  bool string(string_t&) override { return true; }
  bool binary(binary_t&) override { return true; }
  bool start_array(std::size_t) override { return true; }
  bool end_array() override { return true; }
  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception&) override {
    return false;
  }
};

json parse_strict(const std::string& text, const std::string& name) {
  const auto check_keys = [&](json parsed) {
    DuplicateKeys sax;
    json::sax_parse(text, &sax);
    if (!sax.duplicate.empty())
      throw invalid_input(name + ": the key " + rt::quoted(sax.duplicate) +
                          " appears twice in one object; expected it once");
    return parsed;
  };
  try {
    return check_keys(json::parse(text));
  } catch (const json::parse_error& e) {
    // Turn the byte offset into a line and column.
    const std::size_t at = std::min<std::size_t>(e.byte ? e.byte - 1 : 0, text.size());
    const long line = 1 + long(std::count(text.begin(), text.begin() + long(at), '\n'));
    const std::size_t line_start = text.rfind('\n', at ? at - 1 : 0);
    const long column =
        long(at - (line_start == std::string::npos || at == 0 ? 0 : line_start + 1)) + 1;
    // nlohmann says "[json.exception.parse_error.101] parse error at line 3, column 54: syntax
    // error ...; last read: '...'": keep what follows the position (the quoted text may
    // hold ": " itself, so search from "column").
    const std::string what = e.what();
    const std::size_t column_at = what.find("column ");
    const std::size_t colon = what.find(": ", column_at == std::string::npos ? 0 : column_at);
    throw invalid_input(name + ":" + std::to_string(line) + ":" + std::to_string(column) +
                        ": not valid JSON (" +
                        (colon == std::string::npos ? what : what.substr(colon + 2)) + ")");
  } catch (const json::out_of_range& e) {
    // A number beyond the range of a double (1e99999): nlohmann says which, not where.
    std::string what = e.what();
    const std::size_t bracket = what.find("] ");
    throw invalid_input(name + ": not valid JSON (" +
                        (bracket == std::string::npos ? what : what.substr(bracket + 2)) +
                        "); expected finite numbers");
  }
}

Material read_material(const SceneReader& r) {
  Material m;
  m.colour = r.weights("colour");
  m.kd = r.weight_or_zero("kd");
  m.ks = r.weight_or_zero("ks");
  m.kt = r.weight_or_zero("kt");
  m.kl = r.weight_or_zero("kl");
  m.ir = r.number_or("ir", 1, k_min_index_of_refraction, k_max_index_of_refraction);
  r.no_other_keys("colour, kd, ks, kt, kl or ir");
  return m;
}

CameraSpec read_camera(const SceneReader& camera) {
  CameraSpec spec;
  spec.eye = camera.vector("eye");
  spec.look_at = camera.vector("look_at");
  spec.up = camera.vector("up");
  spec.vertical_fov_degrees = camera.number("fov");
  if (!(spec.vertical_fov_degrees > 0 && spec.vertical_fov_degrees < 180))
    camera.at("fov").fail(number_text(spec.vertical_fov_degrees) +
                          " degrees is out of range; expected degrees in (0, 180)");
  spec.width = camera.whole("width", 1, k_max_image_side);
  spec.height = camera.whole("height", 1, k_max_image_side);
  camera.no_other_keys("eye, look_at, up, fov, width or height");
  try {
    validate(spec);
  } catch (const invalid_input& e) {
    const std::string what = e.what();  // "camera: ..."
    camera.fail(what.substr(what.find(": ") + 2));
  }
  return spec;
}

// The named materials, in the order of the file; returns each name's index.
std::map<std::string, std::size_t> read_materials(const SceneReader& r, Scene& scene) {
  const json& materials = r.raw("materials");
  if (!materials.is_object() || materials.empty())
    r.at("materials").fail("expected an object of named materials");
  std::map<std::string, std::size_t> index_of;  // a lookup per object: not a search of every name
  for (const auto& item : materials.items()) {
    scene.materials.push_back(
        read_material(SceneReader(item.value(), "materials." + item.key(), r.file())));
    index_of.emplace(item.key(), scene.materials.size() - 1);
  }
  return index_of;
}

// How many triangles an object asks for, read from its JSON before anything is made (0 for
// a malformed entry, which the object's own reader then reports), and where it asks.
std::size_t triangles_asked(const json& o, std::string& where) {
  if (!o.is_object()) return 0;
  if (o.contains("triangle")) {
    where = ".triangle";
    return 1;
  }
  if (!o.contains("mesh") || !o.at("mesh").is_object()) return 0;
  const json& m = o.at("mesh");
  if (m.contains("box")) {
    where = ".mesh.box";
    return k_box_triangles;
  }
  if (!m.contains("icosphere") || !m.at("icosphere").is_object() ||
      !m.at("icosphere").contains("subdivisions"))
    return 0;
  const json& n = m.at("icosphere").at("subdivisions");
  if (!n.is_number_integer() || n.get<long long>() < 0 ||
      n.get<long long>() > k_max_icosphere_subdivisions)
    return 0;
  where = ".mesh.icosphere";
  return icosphere_triangles(int(n.get<long long>()));
}

// The triangles the objects ask for, counted before any mesh is made, so that a scene over the
// budget costs nothing to refuse.
std::size_t check_triangle_budget(const json& objects, const std::string& name,
                                  std::size_t max_triangles) {
  std::size_t count = 0;
  for (std::size_t i = 0; i < objects.size(); ++i) {
    std::string where;
    count += triangles_asked(objects[i], where);
    if (count > max_triangles)
      SceneReader(json::object(), "objects[" + std::to_string(i) + "]" + where, name)
          .fail("the scene would have " + std::to_string(count) + " triangles; expected at most " +
                std::to_string(max_triangles));
  }
  return count;
}

Sphere read_sphere(const SceneReader& s) {
  const Sphere sphere{s.vector("centre"), s.number("radius", 0, k_max_coordinate, "a radius > 0")};
  if (!(sphere.radius > 0)) s.at("radius").fail("0 is out of range; expected a radius > 0");
  s.no_other_keys("centre or radius");
  return sphere;
}

Plane read_plane(const SceneReader& p) {
  const vec3 normal = p.direction("normal", "a normal vector");
  if (p.has("point") == p.has("distance")) p.fail("expected one of point or distance");
  const real distance = p.has("point") ? glm::dot(normal, p.vector("point"))
                                       : p.number("distance", -k_max_coordinate, k_max_coordinate);
  p.no_other_keys("normal, point or distance");
  return {normal, distance};
}

Triangle read_triangle(const SceneReader& t) {
  const Triangle triangle{t.vector("a"), t.vector("b"), t.vector("c")};
  if (glm::length(glm::cross(triangle.b - triangle.a, triangle.c - triangle.a)) == 0)
    t.fail("the corners are on one line; expected a triangle with an area");
  t.no_other_keys("a, b or c");
  return triangle;
}

TriangleMesh read_mesh(const SceneReader& m, const MeshSources& sources,
                       std::size_t& triangles_left) {
  for (const auto& [key, source] : sources)
    if (m.has(key.c_str())) {
      TriangleMesh made = source(m, triangles_left);
      triangles_left -= std::min(triangles_left, made.triangles.size());
      return made;
    }
  std::string kinds = "icosphere, box";
  for (const auto& source : sources) kinds += ", " + source.first;
  Mesh mesh;
  if (m.has("icosphere")) {
    const SceneReader s = m.object("icosphere");
    const int subdivisions = s.whole("subdivisions", 0, k_max_icosphere_subdivisions);
    mesh = icosphere(subdivisions, s.vector("centre"),
                     s.number("radius", 1e-300, k_max_coordinate, "a radius > 0"));
    s.no_other_keys("subdivisions, centre or radius");
  } else if (m.has("box")) {
    const SceneReader b = m.object("box");
    const vec3 lo = b.vector("min"), hi = b.vector("max");
    if (!(lo.x < hi.x && lo.y < hi.y && lo.z < hi.z))
      b.fail("expected min < max in every coordinate");
    mesh = box(lo, hi);
    b.no_other_keys("min or max");
  } else {
    m.fail("expected one of " + kinds);
  }
  m.no_other_keys("one of " + kinds);
  std::vector<Triangle> triangles;
  for (std::size_t k = 0; k < mesh.triangles.size(); ++k) {
    const auto [a, b, c] = mesh.corners(k);
    triangles.push_back({a, b, c});
  }
  const Sphere bound = bounding_sphere(triangles);
  return {std::move(triangles), bound, {}};
}

// The kinds of object a scene may hold: the four of this chapter, then `more`.
struct Kinds {
  explicit Kinds(const ObjectKinds& more) : more(more) {
    std::vector<std::string> listed = {"sphere", "plane", "triangle", "mesh"};
    for (const auto& kind : more) listed.push_back(kind.first);
    for (std::size_t k = 0; k + 1 < listed.size(); ++k)
      names += (k ? ", " : "") + listed[k];  // "sphere, plane, ..."
    last = listed.back();
  }
  const ObjectKinds& more;
  std::string names, last;
};

SceneObject read_object(const SceneReader& o, const Kinds& kinds,
                        const std::map<std::string, std::size_t>& index_of,
                        const MeshSources& meshes, std::size_t& triangles_left) {
  int count =
      int(o.has("sphere")) + int(o.has("plane")) + int(o.has("triangle")) + int(o.has("mesh"));
  for (const auto& kind : kinds.more) count += int(o.has(kind.first.c_str()));
  if (count != 1) o.fail("expected exactly one of " + kinds.names + " or " + kinds.last);
  SceneObject object;
  const auto other = std::find_if(kinds.more.begin(), kinds.more.end(),
                                  [&](const auto& kind) { return o.has(kind.first.c_str()); });
  if (other != kinds.more.end())
    object.shape = other->second(o.object(other->first.c_str()));
  else if (o.has("sphere"))
    object.shape = read_sphere(o.object("sphere"));
  else if (o.has("plane"))
    object.shape = read_plane(o.object("plane"));
  else if (o.has("triangle"))
    object.shape = read_triangle(o.object("triangle"));
  else
    object.shape = read_mesh(o.object("mesh"), meshes, triangles_left);
  const std::string material = o.text("material");
  const auto found = index_of.find(material);
  if (found == index_of.end())
    o.at("material").fail(quoted(material) + " is not one of the materials");
  object.material = found->second;
  o.no_other_keys(kinds.names + ", " + kinds.last + " or material");
  return object;
}

}  // namespace

Scene parse_json_scene(const std::string& text, const std::string& name, const ObjectKinds& more,
                       std::size_t max_triangles, const MeshSources& meshes) {
  const json root = parse_strict(text, name);
  const SceneReader r(root, "scene", name);
  Scene scene;
  scene.camera = read_camera(r.object("camera"));
  scene.depth = r.has("depth") ? r.whole("depth", 0, k_max_contest_depth) : 3;
  scene.ambient = r.has("ambient") ? r.weights("ambient") : radiance(0);
  const std::map<std::string, std::size_t> index_of = read_materials(r, scene);
  const json& objects = r.raw("objects");
  if (!objects.is_array()) r.at("objects").fail("expected an array of objects");
  // What meshes from other sources (a file) may still hold: counted as they are read.
  std::size_t triangles_left = max_triangles - check_triangle_budget(objects, name, max_triangles);
  const Kinds kinds(more);
  for (std::size_t i = 0; i < objects.size(); ++i)
    scene.objects.push_back(
        read_object(SceneReader(objects[i], "objects[" + std::to_string(i) + "]", name), kinds,
                    index_of, meshes, triangles_left));
  r.no_other_keys("camera, depth, ambient, materials or objects");
  return scene;
}

Scene read_scene(const std::string& path, const ObjectKinds& more, const MeshSources& meshes) {
  if (path.size() >= 2 && path.compare(path.size() - 2, 2, ".h") == 0)
    return from_contest(read_contest_scene(path));
  const std::string text = read_file(path, "scene file");
  try {
    return parse_json_scene(text, path, more, k_max_scene_triangles, meshes);
  } catch (const invalid_input& e) {
    // A contest header under another name (scene.H, scene.txt) fails as JSON at its first
    // character, which helps no one: say how the two formats are told apart.
    const std::size_t first = text.find_first_not_of(" \t\r\n");
    const bool looks_like_header =
        first != std::string::npos && (text[first] == '#' || text.compare(first, 2, "/*") == 0);
    if (looks_like_header && std::string(e.what()).find("not valid JSON") != std::string::npos)
      throw invalid_input(std::string(e.what()) +
                          "; this looks like a contest header: name it *.h");
    throw;
  }
}

}  // namespace rt
