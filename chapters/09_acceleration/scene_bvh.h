#pragma once
// scene_bvh.h: the course tracer's BVH search (tracer --accel bvh, the default). Every bounded
// primitive of the scene (a sphere, a triangle, each triangle of a mesh, chapter 07's shapes)
// is one primitive of the BVH, known by its padded box; planes, unbounded, are tested by every
// ray as before. The primitives are numbered in the order of the file (a mesh's triangles in
// their order inside it), so "the smaller id wins a tie" picks the same object, and the same
// triangle of a mesh, as the list does: the picture is the list's, bit for bit.
#include <cstdint>
#include <memory>
#include <vector>

#include "06_minimal_tracer/tracer/scene_search.h"
#include "09_acceleration/bvh.h"

namespace rt {

// How far a primitive's box is grown beyond the shape, relative to the size of the scene
// (its largest coordinate, the camera's included). An intersection decides "hit" with a
// rounding error of a few ulps of the numbers it computes with, which are at most that size
// (a ray starts at the eye or on a surface): 1024 ulps leaves a wide margin, and it is far
// below anything that changes which nodes a ray visits.
inline constexpr real k_box_margin_relative = 1024 * k_epsilon;

// Up to this many primitives a scene is searched as a list (ListSearch, the same picture):
// the sphere filter (filters.h) rejects a sphere in about two dozen instructions, fewer than
// the careful box tests of a BVH's nodes. Measured with valgrind --tool=callgrind on seeded
// random contest scenes at 128 x 128 (tracer S.h --size 128 --threads 1 --accel list|bvh):
// the list takes 0.68x the BVH's instructions at 4 spheres, 0.74x at 12, 0.86x at 16 and
// 1.11x at 32.
inline constexpr std::size_t k_bvh_min_primitives = 17;

class BvhSearch final : public SceneSearch {
 public:
  // With filters = false every candidate object goes to the chapters' routines. A scene of
  // fewer than min_primitives primitives is searched as a list (0: always the tree).
  explicit BvhSearch(const Scene& scene, bool filters = true,
                     std::size_t min_primitives = k_bvh_min_primitives);
  std::optional<NearestHit> nearest(const Ray& ray, const Interval& interval) const override;
  std::optional<std::size_t> first_blocker(const Ray& ray, const Interval& interval,
                                           std::size_t skip) const override;
  std::string statistics() const override;
  const Bvh& bvh() const { return bvh_; }

 private:
  struct Primitive {
    std::uint32_t object;    // its id in the scene
    std::uint32_t triangle;  // for a mesh, which of its triangles; else 0
  };
  // What a ray needs of a BVH primitive, kept in the BVH's slot order so that a leaf's
  // primitives lie side by side: its number (primitives_), and for a mesh triangle a copy of
  // its corners and its mesh (nullptr for any other object).
  struct Slot {
    std::uint32_t primitive;
    const TriangleMesh* mesh;
    Triangle triangle;
  };
  HitResult hit_of(std::size_t primitive, const Ray& ray, const Interval& interval) const;
  bool is_hit(std::size_t primitive, const Ray& ray, const Interval& interval) const;
  HitResult slot_hit(const Slot& slot, const Ray& ray, const Interval& interval) const;

  const Scene& scene_;
  bool filters_;
  ListSearch list_;  // the search of a scene of fewer than min_primitives primitives
  bool as_list_;
  std::vector<Primitive> primitives_;       // in the order of the file
  std::vector<std::uint32_t> unbounded_;    // the primitives outside the BVH (planes)
  std::vector<std::uint32_t> bounded_ids_;  // BVH primitive i is primitives_[bounded_ids_[i]]
  Bvh bvh_;
  std::vector<Slot> slots_;  // BVH slot i
};

// What tracer --accel bvh searches with: the BVH, or for a scene of fewer than
// k_bvh_min_primitives primitives the list itself (no BVH built, no call through it).
std::unique_ptr<SceneSearch> bvh_or_list(const Scene& scene, bool filters);

}  // namespace rt
