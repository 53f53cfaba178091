#pragma once
// scene.h: what the course tracer renders (not an exercise).
//
// Spheres, planes and triangle meshes, each with a material of the contest's coefficients, a
// camera (the contest's, or chapter 01's pinhole camera), an ambient colour and a ray tree
// depth. Lights are the spheres whose material has kl > 0, as in the contest. A scene comes
// from a contest header (read_scene on a .h file) or from the course's JSON format
// (docs/06_minimal_tracer.md, "Scene files").
#include <array>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "02_sphere/sphere.h"
#include "03_plane/plane.h"
#include "05_triangle_barycentric/triangle_barycentric.h"
#include "06_minimal_tracer/contest_scene.h"
#include "06_minimal_tracer/shading.h"
#include "rt/box.h"
#include "rt/camera.h"
#include "rt/mesh.h"

namespace rt {

struct Material {
  radiance colour{1, 1, 1};
  real kd = 1, ks = 0, kt = 0, kl = 0;
  real ir = 1;  // index of refraction inside the object; the world outside is air (1)
};

// A shape the tracer knows only by its intersection: what later chapters add (chapter 07's
// cylinders, cones and tori) without this chapter knowing them.
class Shape {
 public:
  virtual ~Shape() = default;
  // The same contract as every rt::intersect(ray, shape, interval).
  virtual HitResult intersect(const Ray& ray, const Interval& interval) const = 0;
  // A box that holds the whole shape, or std::nullopt for an unbounded one (a BVH keeps it in
  // a list of its own). A search pads it for the intersection's rounding.
  virtual std::optional<Box> bounds() const { return std::nullopt; }
};

// A mesh's triangles, in the order they were made, and a sphere they all lie inside: a ray
// that misses the sphere skips the mesh.
struct TriangleMesh {
  std::vector<Triangle> triangles;
  Sphere bound;
  // Each triangle's normals at its corners a, b, c (a model from a file): the hit's normal is
  // theirs, blended by the hit's barycentric weights (chapter 05). Empty: each triangle flat.
  std::vector<std::array<vec3, 3>> normals;
};

using ShapeHandle = std::shared_ptr<const Shape>;

// One object of a scene: a shape and the index of its material. An object's id is its index
// in Scene::objects, which is the order of the scene file.
struct SceneObject {
  std::variant<Sphere, Plane, Triangle, TriangleMesh, ShapeHandle> shape;
  std::size_t material = 0;

  template <class Kind>
  bool is() const {
    return std::holds_alternative<Kind>(shape);
  }
};

// An object's intersection and whether it has any hit: scene_intersect.h.

struct Scene {
  std::vector<Material> materials;
  std::vector<SceneObject> objects;  // in the order of the file: an object's id is its index
  radiance ambient{0, 0, 0};
  int depth = 3;
  // Either the contest's camera (contest_size > 0) or a pinhole camera.
  int contest_size = 0;
  real contest_aov = 0;
  CameraSpec camera;

  int width() const { return contest_size ? contest_size : camera.width; }
  int height() const { return contest_size ? contest_size : camera.height; }

  // The lights, as in the contest: the ids of the spheres whose material has kl > 0.
  std::vector<std::size_t> lights() const;
  // How many triangles the meshes and triangle objects hold in all.
  std::size_t triangle_count() const;
  // How many objects are of one kind (Sphere, Plane, Triangle, TriangleMesh or ShapeHandle).
  template <class Kind>
  std::size_t count() const {
    std::size_t n = 0;
    for (const SceneObject& o : objects) n += o.is<Kind>();
    return n;
  }
};

// The most triangles a scene may have, over all its meshes: 2^20 triangles are 72 MiB of
// corners. One icosphere of 7 subdivisions has 327680; a few dozen would exhaust memory.
inline constexpr std::size_t k_max_scene_triangles = std::size_t(1) << 20;

// The contest scene as a course scene: its spheres, materials, camera and depth.
Scene from_contest(const ContestScene& contest);

// More kinds of object for JSON scenes: the key that names the kind ("torus") and how to read
// its object (scene_reader.h), which must throw through the reader on any bad value.
class SceneReader;
using ObjectKind = std::function<std::shared_ptr<const Shape>(const SceneReader& object)>;
using ObjectKinds = std::map<std::string, ObjectKind>;

// More sources of meshes for JSON scenes, beside icosphere and box: the key inside "mesh"
// ("obj", chapter 09) and how to read it, with at most max_triangles triangles (throwing
// through the reader on any bad value, or beyond that).
using MeshSource = std::function<TriangleMesh(const SceneReader& mesh, std::size_t max_triangles)>;
using MeshSources = std::map<std::string, MeshSource>;

// A scene file: a contest header (name ending in .h) or a JSON scene with sphere, plane,
// triangle and mesh objects and the kinds in `more`. Throws rt::invalid_input with one line
// "FILE: where: what is wrong; what was expected", rt::io_error when unreadable. A JSON scene
// is refused when it has more than max_triangles triangles (counted before any mesh is made;
// the fuzzer passes a smaller budget, to spend its time on the parser).
// Meshes may also come from the sources in `meshes`.
Scene read_scene(const std::string& path, const ObjectKinds& more = {},
                 const MeshSources& meshes = {});
Scene parse_json_scene(const std::string& text, const std::string& name,
                       const ObjectKinds& more = {},
                       std::size_t max_triangles = k_max_scene_triangles,
                       const MeshSources& meshes = {});

// A bounding sphere of a list of triangles (centre of the corners' box, radius to the
// farthest corner, a little larger so that rounding cannot cut a corner off).
Sphere bounding_sphere(const std::vector<Triangle>& triangles);

}  // namespace rt
