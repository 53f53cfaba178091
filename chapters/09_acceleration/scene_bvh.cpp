#include "scene_bvh.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "scene_intersect.h"

namespace rt {
namespace {

Box box_of(const Triangle& t) { return united(united(Box{t.a, t.a}, t.b), t.c); }

// The box of a scene object, unpadded, or std::nullopt for an unbounded one.
std::optional<Box> bounds_of(const SceneObject& object) {
  if (const Sphere* s = std::get_if<Sphere>(&object.shape))
    return Box{s->center - vec3(s->radius), s->center + vec3(s->radius)};
  if (const Triangle* t = std::get_if<Triangle>(&object.shape)) return box_of(*t);
  if (const ShapeHandle* shape = std::get_if<ShapeHandle>(&object.shape)) return (*shape)->bounds();
  return std::nullopt;  // a plane (a mesh is taken triangle by triangle)
}

real largest_magnitude(const Box& b) {
  return std::max(largest_coordinate(b.lo), largest_coordinate(b.hi));
}

}  // namespace

BvhSearch::BvhSearch(const Scene& scene)
    : scene_(scene), bvh_([&] {
        // The primitives in the order of the file, and the boxes of the bounded ones.
        std::vector<Box> boxes;
        for (std::size_t id = 0; id < scene.objects.size(); ++id) {
          const SceneObject& object = scene.objects[id];
          if (const TriangleMesh* mesh = std::get_if<TriangleMesh>(&object.shape)) {
            for (std::size_t i = 0; i < mesh->triangles.size(); ++i) {
              bounded_ids_.push_back(std::uint32_t(primitives_.size()));
              primitives_.push_back({std::uint32_t(id), std::uint32_t(i)});
              boxes.push_back(box_of(mesh->triangles[i]));
            }
            continue;
          }
          const std::optional<Box> box = bounds_of(object);
          (box ? bounded_ids_ : unbounded_).push_back(std::uint32_t(primitives_.size()));
          primitives_.push_back({std::uint32_t(id), 0});
          if (box) boxes.push_back(*box);
        }
        // Every box grown by the margin for the intersections' rounding (scene_bvh.h).
        real size = scene.contest_size ? 0 : largest_coordinate(scene.camera.eye);
        for (const Box& b : boxes) size = std::max(size, largest_magnitude(b));
        const real margin = k_box_margin_relative * size;
        for (Box& b : boxes) b = padded(b, margin);
        return Bvh(boxes);
      }()) {}

HitResult BvhSearch::hit_of(std::size_t primitive, const Ray& ray, const Interval& interval) const {
  const Primitive& p = primitives_[primitive];
  const SceneObject& object = scene_.objects[p.object];
  if (const TriangleMesh* mesh = std::get_if<TriangleMesh>(&object.shape))
    return intersect(ray, *mesh, p.triangle, interval);
  return intersect(ray, object, interval);
}

bool BvhSearch::is_hit(std::size_t primitive, const Ray& ray, const Interval& interval) const {
  const Primitive& p = primitives_[primitive];
  const SceneObject& object = scene_.objects[p.object];
  if (const TriangleMesh* mesh = std::get_if<TriangleMesh>(&object.shape))
    return intersect(ray, mesh->triangles[p.triangle], interval).has_value();
  return rt::is_hit(ray, object, interval);
}

std::optional<NearestHit> BvhSearch::nearest(const Ray& ray, const Interval& interval) const {
  // The unbounded objects first, then the BVH up to their nearest hit; each search keeps the
  // smaller id on a tie, and so does their union below (ids are the primitives' numbers,
  // in the order of the file).
  NearestSoFar<Hit> planes;
  for (std::uint32_t p : unbounded_) planes.offer(hit_of(p, ray, planes.narrowed(interval)), p);
  NearestSoFar<Hit> bounded;
  bvh_.nearest(ray, planes.narrowed(interval), bounded, [&](std::size_t i, const Interval& within) {
    return hit_of(bounded_ids_[i], ray, within);
  });
  if (bounded.best()) planes.offer(bounded.best()->hit, bounded_ids_[bounded.best()->id]);
  if (!planes.best()) return std::nullopt;
  return NearestHit{planes.best()->hit, primitives_[planes.best()->id].object};
}

std::optional<std::size_t> BvhSearch::first_blocker(const Ray& ray, const Interval& interval,
                                                    std::size_t skip) const {
  for (std::uint32_t p : unbounded_)
    if (primitives_[p].object != skip && is_hit(p, ray, interval)) return primitives_[p].object;
  const std::optional<std::size_t> found =
      bvh_.first_blocker(ray, interval, [&](std::size_t i, const Interval& within) {
        const std::uint32_t p = bounded_ids_[i];
        return primitives_[p].object != skip && is_hit(p, ray, within);
      });
  if (!found) return std::nullopt;
  return primitives_[bounded_ids_[*found]].object;
}

std::string BvhSearch::statistics() const {
  return describe(bvh_.stats()) + "; " + std::to_string(unbounded_.size()) +
         " unbounded objects (planes) tested by every ray";
}

}  // namespace rt
