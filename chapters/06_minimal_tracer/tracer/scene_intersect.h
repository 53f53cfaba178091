#pragma once
// scene_intersect.h: a scene object's intersection, inline for the tracer's inner loop (a call
// into another file per object and ray cost the course tracer a fifth of its render time).
#include "06_minimal_tracer/tracer/filters.h"
#include "06_minimal_tracer/tracer/scene.h"
#include "rt/search.h"

namespace rt {
namespace scene_detail {

// A ray can meet a mesh's triangles only where it is inside the bounding sphere. Asked from
// the interval's start to infinity, the sphere answers for a ray that starts inside it too
// (with its far side), so a triangle nearer than the interval's end is never skipped.
inline bool may_hit(const Ray& ray, const TriangleMesh& mesh, const Interval& interval) {
  return intersect(ray, mesh.bound, Interval{interval.min, k_infinity, interval.min_end, End::open})
      .has_value();
}

// The cheap conservative sphere test (filters.h) needs the interval to start at 0 or later.
inline bool clearly_misses(const Ray& ray, const Sphere& sphere, const Interval& interval) {
  return interval.min >= 0 && clearly_missed(ray, sphere, interval.min);
}

}  // namespace scene_detail

// A hit on triangle i of the mesh, with the normal a mesh with corner normals gives it: theirs,
// blended by the hit's barycentric weights (chapter 05's weights' first use), turned to the
// side of the triangle's own normal so that front_face and the side a secondary ray leaves
// to stay the triangle's.
inline HitResult with_corner_normals(HitResult hit, const TriangleMesh& mesh, std::size_t i) {
  if (hit && !mesh.normals.empty()) {
    const std::array<vec3, 3>& n = mesh.normals[i];
    const vec3& w = hit->barycentric;
    const vec3 blended = w.x * n[0] + w.y * n[1] + w.z * n[2];
    // A blend of normals pointing apart can be 0: the triangle's own normal stays.
    if (glm::length(blended) > 0) {
      const vec3 shading = glm::normalize(blended);
      hit->normal = glm::dot(shading, hit->normal) < 0 ? -shading : shading;
    }
  }
  return hit;
}

// Triangle i of the mesh: chapter 05's intersection, with the mesh's corner normals.
inline HitResult intersect(const Ray& ray, const TriangleMesh& mesh, std::size_t i,
                           const Interval& interval) {
  return with_corner_normals(intersect(ray, mesh.triangles[i], interval), mesh, i);
}

// The object's intersection, with the contract of rt::intersect (the nearest hit in the
// interval, or std::nullopt): chapter 02's sphere, 03's plane, 05's triangle (a mesh: its
// nearest triangle, ties to the first), or the shape's own. With `filters` it first asks,
// for a sphere or a mesh, a filter (filters.h) that may only skip rays it proves cannot hit;
// without, the picture is the same, bit for bit (the tests compare them).
inline HitResult intersect(const Ray& ray, const SceneObject& object, const Interval& interval,
                           bool filters) {
  struct Visit {
    const Ray& ray;
    const Interval& interval;
    bool filters;
    HitResult operator()(const Sphere& s) const {
      return filters && scene_detail::clearly_misses(ray, s, interval)
                 ? std::nullopt
                 : intersect(ray, s, interval);
    }
    HitResult operator()(const Plane& p) const { return intersect(ray, p, interval); }
    HitResult operator()(const Triangle& t) const { return intersect(ray, t, interval); }
    HitResult operator()(const TriangleMesh& mesh) const {
      if (filters && !scene_detail::may_hit(ray, mesh, interval)) return std::nullopt;
      const std::optional<NearestHit> found = nearest(
          mesh.triangles.size(), interval,
          [&](std::size_t i, const Interval& within) { return intersect(ray, mesh, i, within); });
      return found ? HitResult(found->hit) : std::nullopt;
    }
    HitResult operator()(const ShapeHandle& shape) const { return shape->intersect(ray, interval); }
  };
  return std::visit(Visit{ray, interval, filters}, object.shape);
}

// True when the object has any hit in the interval (a mesh stops at its first triangle hit).
inline bool is_hit(const Ray& ray, const SceneObject& object, const Interval& interval,
                   bool filters) {
  if (const TriangleMesh* mesh = std::get_if<TriangleMesh>(&object.shape)) {
    if (filters && !scene_detail::may_hit(ray, *mesh, interval)) return false;
    return first_blocker(mesh->triangles.size(), interval,
                         [&](std::size_t i, const Interval& within) {
                           return intersect(ray, mesh->triangles[i], within).has_value();
                         })
        .has_value();
  }
  return intersect(ray, object, interval, filters).has_value();
}

}  // namespace rt
