// Chapter 09's OBJ meshes (obj_mesh.h): what a good file makes, what the JSON's transform does
// to it, how corner normals shade, and the one line a bad file gets.
#include <string>
#include <vector>

#include "06_minimal_tracer/tracer/scene_intersect.h"
#include "07_more_primitives/more_primitives.h"
#include "09_acceleration/obj_mesh.h"
#include "09_acceleration/scene_bvh.h"
#include "rt/error.h"
#include "rt/file.h"
#include "support/rt_test.h"

using namespace rt;
using rt::test::num;
using rt::test::str;

namespace {

// A normalized vector has length 1, and equals another computation of it, to a few ulps
// (2.2e-16 each): 1e-15 is about 4 of them.
constexpr real k_unit_tolerance = 1e-15;
// A corner moved by an exact scale, a rotation by 90 degrees (cos and sin to an ulp) and a
// translation lands within an ulp or two (4.4e-16 each near 3.5) of where it belongs.
constexpr real k_moved_corner_tolerance = 1e-15;
// A transformed normal and its face's own normal, each rounded its own way, agree to this in
// 1 - n.own: a few ulps, with room for the rotation's roundings.
constexpr real k_normal_alignment = 1e-12;
// The normal at a hit is the blend of the corners' normals by the hit's weights to a few ulps,
// with room for the weights' own roundings.
constexpr real k_blend_tolerance = 1e-12;

const std::string k_models = std::string(RT_CH09_SCENE_DIR) + "/models/";
const std::string k_bad = std::string(RT_TEST_SOURCE_DIR) + "/ch09/bad_objs/";

ObjMesh read_model(const std::string& name, std::size_t budget = k_max_scene_triangles) {
  return parse_obj(read_file(k_models + name), name, budget);
}

// A scene of one OBJ mesh with the given "mesh" members besides "obj", in the models folder.
Scene scene_with(const std::string& mesh_members, const std::string& obj = "models/cube.obj") {
  const std::string text = R"({ "camera": { "eye": [0, 0, 6], "look_at": [0, 0, 0], "up": [0, 1, 0],
    "fov": 40, "width": 8, "height": 6 }, "materials": { "m": { "colour": [1, 1, 1], "kd": 1 } },
    "objects": [ { "mesh": { "obj": ")" +
                           obj + "\"" + mesh_members + R"( }, "material": "m" } ] })";
  return parse_json_scene(text, std::string(RT_CH09_SCENE_DIR) + "/test.json", {},
                          k_max_scene_triangles, obj_mesh_sources());
}

}  // namespace

TEST_CASE("a cube of six quads with a normal per face is twelve triangles with those normals",
          "[ch09]") {
  const ObjMesh cube = read_model("cube.obj");
  REQUIRE(cube.triangles.size() == 12);
  REQUIRE(cube.normals.size() == 12);
  for (std::size_t i = 0; i < 12; ++i) {
    const Triangle& t = cube.triangles[i];
    const vec3 own = glm::normalize(glm::cross(t.b - t.a, t.c - t.a));
    for (const vec3& n : cube.normals[i])
      RT_EXPECT(glm::length(n - own) < k_unit_tolerance, [&] {
        return "triangle " + std::to_string(i) + ": the file's normal " + str(n) +
               " is not the face's own " + str(own) + " (wound outward, counter-clockwise)";
      });
  }
}

TEST_CASE("a quad is made two triangles; texture coordinates are read and ignored", "[ch09]") {
  const ObjMesh quad = read_model("quad.obj");
  REQUIRE(quad.triangles.size() == 2);
  CHECK(quad.normals.empty());  // no normals in the file: shaded flat
  real area = 0;
  for (const Triangle& t : quad.triangles)
    area += glm::length(glm::cross(t.b - t.a, t.c - t.a)) / 2;
  CHECK(area == 4);
}

TEST_CASE("negative indices count back from the last vertex so far", "[ch09]") {
  const ObjMesh tetrahedron = read_model("tetrahedron.obj");
  REQUIRE(tetrahedron.triangles.size() == 4);
  // f -3 -1 -2 after four vertices is f 2 4 3.
  CHECK(tetrahedron.triangles[2].a == vec3(1, -1, -1));
  CHECK(tetrahedron.triangles[2].b == vec3(-1, -1, 1));
  CHECK(tetrahedron.triangles[2].c == vec3(-1, 1, -1));
}

TEST_CASE("a mesh is scaled, then rotated, then translated; its normals stay unit and outward",
          "[ch09]") {
  const Scene scene = scene_with(
      R"(, "scale": [2, 1, 1], "rotate": { "axis": [0, 1, 0], "degrees": 90 }, "translate": [0, 3, 0])");
  const TriangleMesh& mesh = std::get<TriangleMesh>(scene.objects[0].shape);
  REQUIRE(mesh.triangles.size() == 12);
  // The corner (0.5, 0.5, 0.5): scaled (1, 0.5, 0.5), rotated 90 degrees about y (x -> -z)
  // (0.5, 0.5, -1), moved up 3.
  bool found = false;
  for (const Triangle& t : mesh.triangles)
    for (const vec3& p : {t.a, t.b, t.c})
      found = found || glm::length(p - vec3(0.5, 3.5, -1)) < k_moved_corner_tolerance;
  CHECK(found);
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
    const Triangle& t = mesh.triangles[i];
    const vec3 own = glm::normalize(glm::cross(t.b - t.a, t.c - t.a));
    for (const vec3& n : mesh.normals[i]) {
      CHECK(std::abs(glm::length(n) - 1) < k_unit_tolerance);
      CHECK(glm::dot(n, own) >
            1 - k_normal_alignment);  // a box's face normals move with their faces
    }
  }
}

TEST_CASE("a smooth mesh's normal at a hit is its corners' normals blended by the weights",
          "[exercise][ch09]") {
  const ObjMesh ring = read_model("ring.obj");
  REQUIRE_FALSE(ring.normals.empty());
  const TriangleMesh mesh{ring.triangles, bounding_sphere(ring.triangles), ring.normals};
  Random random(91);
  test::Failures failures("the normal at a hit inside a triangle of ring.obj");
  for (int k = 0; k < 500; ++k) {
    const std::size_t i = std::size_t(random.uniform(0, real(mesh.triangles.size())));
    const Triangle& t = mesh.triangles[i];
    real u = random.uniform(0.05, 0.9), v = random.uniform(0.05, 0.9);
    if (u + v > 0.95) u = 0.95 - u, v = 0.95 - v;
    const vec3 target = t.a + u * (t.b - t.a) + v * (t.c - t.a);
    const vec3 own = glm::normalize(glm::cross(t.b - t.a, t.c - t.a));
    const Ray ray{target + real(2) * own, -own};
    const HitResult hit = intersect(ray, mesh, i, Interval::in_front());
    if (!hit) {
      failures.record(false, 1,
                      [&] { return "the ray at triangle " + std::to_string(i) + " missed"; });
      continue;
    }
    const vec3 w = hit->barycentric;
    const vec3 expected = glm::normalize(w.x * mesh.normals[i][0] + w.y * mesh.normals[i][1] +
                                         w.z * mesh.normals[i][2]);
    failures.record(glm::length(hit->normal - expected) < k_blend_tolerance, 1, [&] {
      return "triangle " + std::to_string(i) + ", weights " + str(w) + ": normal " +
             str(hit->normal) + ", expected the blend " + str(expected);
    });
  }
  RT_EXPECT(failures.none(), [&] { return failures.report(); });
}

TEST_CASE("a bad OBJ file gets one line naming the file, the line and what was expected",
          "[ch09]") {
  struct Bad {
    const char* file;
    const char* says;  // a regex
  };
  const std::vector<Bad> cases = {
      {"index_zero.obj", ":4: index 0; expected 1 for the first vertex"},
      {"index_beyond.obj", ":4: index 4 is beyond the vertices of the file \\(3\\)"},
      {"negative_index_beyond.obj", ":4: index -4 is beyond the vertices so far \\(3\\)"},
      {"not_a_number.obj", ":1: 'x' is not a number; expected a number"},
      {"nan.obj", ":2: 'nan' is not finite; expected finite numbers"},
      {"overflow.obj", ":2: '1e400' is out of range"},
      {"beyond_max_coordinate.obj", ":2: '1e200' is out of range; expected coordinates within"},
      {"empty.obj", ": no triangle with an area; expected faces"},
      {"two_corners.obj", ":3: a face with 2 corners; expected at least 3"},
      {"unknown_statement.obj", ":4: unknown statement 'vp'; expected v, vn, vt, f"},
      {"zero_normal.obj", ":4: the normal has length 0; expected a direction"},
      {"normal_index_beyond.obj", ":5: index 2 is beyond the normals of the file \\(1\\)"},
      {"two_numbers.obj", ":1: 2 numbers; expected a vertex v x y z"},
      {"no_area.obj", ": no triangle with an area"},
      {"fraction_index.obj", ":4: '3.5' is not an index; expected a whole number"},
  };
  for (const Bad& c : cases) {
    const std::string path = k_bad + c.file;
    std::string message;
    try {
      parse_obj(read_file(path), path, k_max_scene_triangles);
    } catch (const invalid_input& e) {
      message = e.what();
    }
    RT_EXPECT(!message.empty(), [&] { return std::string(c.file) + " was read as a mesh"; });
    if (message.empty()) continue;
    CHECK(message.find('\n') == std::string::npos);
    CHECK_THAT(message, test::starts_with(path));
    CHECK_THAT(message, test::matches_regex(".*" + std::string(c.says) + ".*"));
  }
}

TEST_CASE("a mesh from a file counts against the scene's triangle budget", "[ch09]") {
  CHECK_THROWS_WITH(read_model("ring.obj", 100),
                    test::contains("more than 100 triangles; expected at most that many"));
}

TEST_CASE("a scene's OBJ mesh with a bad path or transform gets one line", "[ch09]") {
  CHECK_THROWS_WITH(scene_with("", "models/missing.obj"),
                    test::contains("cannot open the OBJ file"));
  CHECK_THROWS_WITH(scene_with(R"(, "scale": 0)"), test::contains("expected a scale > 0"));
  CHECK_THROWS_WITH(scene_with(R"(, "rotate": { "axis": [0, 0, 0], "degrees": 5 })"),
                    test::contains("rotate.axis"));
  CHECK_THROWS_WITH(scene_with(R"(, "spin": 3)"),
                    test::contains("unknown key 'spin'; expected obj, scale, rotate or translate"));
  CHECK_THROWS_WITH(scene_with(R"(, "scale": 1e150, "translate": [1e150, 0, 0])"),
                    test::contains("expected coordinates within"));
}

TEST_CASE("a huge or tiny triangle's flat normal is a unit vector (its cross product is scaled)",
          "[exercise][ch09]") {
  // Found by the fuzzer: corners of 3e103 make |(b - a) x (c - a)|^2 overflow.
  for (const char* text : {"v 3e103 1 -1\nv -2 8.8e103 -1\nv -1 -1 1\nf 1 2 3\n",
                           "v 0 0 0\nv 1e-160 0 0\nv 0 1e-160 0\nf 1 2 3\n"}) {
    const ObjMesh mesh = parse_obj(text, "scaled.obj", 10);
    REQUIRE(mesh.triangles.size() == 1);
    const Triangle& t = mesh.triangles[0];
    const HitResult hit = intersect(Ray{(t.a + t.b + t.c) / real(3) + vec3(0, 0, 1), {0, 0, -1}}, t,
                                    Interval::in_front());
    CHECK(mesh.normals.empty());
    if (hit) CHECK(std::abs(glm::length(hit->normal) - 1) < k_unit_tolerance);
  }
  const ObjMesh with_normals = parse_obj(
      "v 3e103 1 -1\nv -2 8.8e103 -1\nv -1 -1 1\nvn 1e300 0 0\nvn 0 1 0\n"
      "f 1//1 2//2 3\nf 1//1 2//2 3//2\n",
      "scaled.obj", 10);
  REQUIRE(with_normals.normals.size() == 2);
  for (const auto& corners : with_normals.normals)
    for (const vec3& n : corners) CHECK(std::abs(glm::length(n) - 1) < k_unit_tolerance);
}

TEST_CASE("a file with CRLF line ends is read; a control character inside a line is refused",
          "[ch09]") {
  CHECK(
      parse_obj("v 0 0 0\r\nv 1 0 0\r\nv 0 1 0\r\nf 1 2 3\r\n", "crlf.obj", 10).triangles.size() ==
      1);
  // Found by the fuzzer: a carriage return inside a line, which tinyobjloader reads as a
  // line end and this reader would not.
  CHECK_THROWS_WITH(
      parse_obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nvn \r\r0 0 1\nf 1//1 2//1 3//1\n", "cr.obj", 10),
      test::contains("cr.obj:4: a control character (byte 13) in the line"));
  CHECK_THROWS_WITH(parse_obj("v 0 0 0 \\\n1\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", "cont.obj", 10),
                    test::contains("cont.obj:1: a line that ends in \\"));
}

TEST_CASE("numbers with a '+' or without a leading digit are read as written", "[ch09]") {
  const ObjMesh mesh = parse_obj("v +0.5 0 0\nv 1 .25 0\nv 0 1 -.5e1\nf 1 2 3\n", "signs.obj", 10);
  REQUIRE(mesh.triangles.size() == 1);
  CHECK(mesh.triangles[0].a == vec3(0.5, 0, 0));
  CHECK(mesh.triangles[0].b == vec3(1, 0.25, 0));
  CHECK(mesh.triangles[0].c == vec3(0, 1, -5));
}
