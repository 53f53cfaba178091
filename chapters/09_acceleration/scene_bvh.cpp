#include "09_acceleration/scene_bvh.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "06_minimal_tracer/tracer/scene_intersect.h"

namespace rt {
namespace {

Box box_of(const Triangle& t) { return united(united(Box{t.a, t.a}, t.b), t.c); }

// The box of a scene object, unpadded, or std::nullopt for an unbounded one.
std::optional<Box> bounds_of(const SceneObject& object) {
  if (const Sphere* s = std::get_if<Sphere>(&object.shape))
    return Box{s->centre - vec3(s->radius), s->centre + vec3(s->radius)};
  if (const Triangle* t = std::get_if<Triangle>(&object.shape)) return box_of(*t);
  if (const ShapeHandle* shape = std::get_if<ShapeHandle>(&object.shape)) return (*shape)->bounds();
  return std::nullopt;  // a plane (a mesh is taken triangle by triangle)
}

real largest_magnitude(const Box& b) {
  return std::max(largest_coordinate(b.lo), largest_coordinate(b.hi));
}

}  // namespace

BvhSearch::BvhSearch(const Scene& scene, bool filters, std::size_t min_primitives)
    : scene_(scene), filters_(filters), list_(scene, filters), as_list_(false), bvh_([&] {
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
      }()) {
  as_list_ = primitives_.size() < min_primitives;
  // The bounded primitives' data in slot order.
  slots_.reserve(bvh_.order().size());
  for (std::uint32_t id : bvh_.order()) {
    const std::uint32_t p = bounded_ids_[id];
    const TriangleMesh* mesh =
        std::get_if<TriangleMesh>(&scene.objects[primitives_[p].object].shape);
    slots_.push_back({p, mesh, mesh ? mesh->triangles[primitives_[p].triangle] : Triangle{}});
  }
}

HitResult BvhSearch::hit_of(std::size_t primitive, const Ray& ray, const Interval& interval) const {
  return intersect(ray, scene_.objects[primitives_[primitive].object], interval, filters_);
}

bool BvhSearch::is_hit(std::size_t primitive, const Ray& ray, const Interval& interval) const {
  return rt::is_hit(ray, scene_.objects[primitives_[primitive].object], interval, filters_);
}

// A mesh triangle is tested from its copy in the slot (the same numbers as the mesh's own),
// and its normal taken from the mesh's corner normals only for a hit.
HitResult BvhSearch::slot_hit(const Slot& slot, const Ray& ray, const Interval& interval) const {
  if (slot.mesh)
    return with_corner_normals(intersect(ray, slot.triangle, interval), *slot.mesh,
                               primitives_[slot.primitive].triangle);
  return hit_of(slot.primitive, ray, interval);
}

std::optional<NearestHit> BvhSearch::nearest(const Ray& ray, const Interval& interval) const {
  if (as_list_) return list_.nearest(ray, interval);
  // The unbounded objects first, then the BVH up to their nearest hit. Both offer their hits
  // under the primitive's number, in the order of the file, so a tie goes to the smaller
  // object id (and, within a mesh, to the smaller triangle index) as in the list.
  NearestSoFar<Hit> search;
  for (std::uint32_t p : unbounded_) search.offer(hit_of(p, ray, search.narrowed(interval)), p);
  NearestSoFar<Hit> bounded;
  bvh_.nearest(ray, search.narrowed(interval), bounded,
               [&](std::size_t slot, const Interval& within) {
                 return slot_hit(slots_[slot], ray, within);
               });
  if (bounded.best()) search.offer(bounded.best()->hit, bounded_ids_[bounded.best()->id]);
  if (!search.best()) return std::nullopt;
  return NearestHit{search.best()->hit, primitives_[search.best()->id].object};
}

std::optional<std::size_t> BvhSearch::first_blocker(const Ray& ray, const Interval& interval,
                                                    std::size_t skip) const {
  if (as_list_) return list_.first_blocker(ray, interval, skip);
  for (std::uint32_t p : unbounded_)
    if (primitives_[p].object != skip && is_hit(p, ray, interval)) return primitives_[p].object;
  const std::optional<std::size_t> found =
      bvh_.first_blocker(ray, interval, [&](std::size_t i, const Interval& within) {
        const Slot& slot = slots_[i];
        if (primitives_[slot.primitive].object == skip) return false;
        return slot.mesh ? intersect(ray, slot.triangle, within).has_value()
                         : is_hit(slot.primitive, ray, within);
      });
  if (!found) return std::nullopt;
  return primitives_[bounded_ids_[*found]].object;
}

std::unique_ptr<SceneSearch> bvh_or_list(const Scene& scene, bool filters) {
  std::size_t primitives = 0;
  for (const SceneObject& object : scene.objects) {
    const TriangleMesh* mesh = std::get_if<TriangleMesh>(&object.shape);
    primitives += mesh ? mesh->triangles.size() : 1;
  }
  if (primitives < k_bvh_min_primitives) return std::make_unique<ListSearch>(scene, filters);
  return std::make_unique<BvhSearch>(scene, filters);
}

std::string BvhSearch::statistics() const {
  if (as_list_)
    return list_.statistics() + " (a BVH pays only from " + std::to_string(k_bvh_min_primitives) +
           " primitives)";
  return describe(bvh_.stats()) + "; " + std::to_string(unbounded_.size()) +
         " unbounded objects (planes) tested by every ray" + (filters_ ? "" : ", no filters");
}

}  // namespace rt
