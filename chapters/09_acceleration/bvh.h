#pragma once
// bvh.h: a bounding volume hierarchy over a list of primitives known only by their boxes
// (docs/09_acceleration.md, "The BVH"). Not an exercise: it only decides which primitives a
// ray need not be tested against; the primitives' own intersections (chapters 02 to 07) decide
// every hit, so the nearest hit it finds is the one a search of the whole list finds, bit for
// bit, ties included (rt/search.h: the smaller id wins).
//
//  - Build: top down, each node split where the surface area heuristic over binned centroids
//    says (k_bvh_bins bins per axis), into leaves of at most k_bvh_max_leaf primitives (fewer
//    when the heuristic says a leaf is cheaper than a split).
//  - Nodes stored flat in depth-first order: a node's first child is the next node, and an
//    inner node keeps the index of its second child.
//  - Traversal: front to back (the child on the side the ray comes from first, by the sign of
//    its direction along the split axis), with an explicit stack; a node is skipped only when
//    the rounding-safe slab test says the ray misses its box within the interval left.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "rt/box.h"
#include "rt/interval.h"
#include "rt/ray.h"
#include "rt/search.h"

namespace rt {

inline constexpr int k_bvh_bins = 16;       // per axis: 16 to 32 give nearly the best trees
inline constexpr int k_bvh_max_leaf = 4;    // primitives; small leaves, few wasted tests
inline constexpr int k_bvh_max_depth = 64;  // the traversal stack; deeper nodes become leaves
// The heuristic's costs, relative: a node visit (one slab test) and a primitive's
// intersection. A triangle test costs about as much as two slab tests.
inline constexpr real k_bvh_cost_node = 1;
inline constexpr real k_bvh_cost_primitive = 2;

struct BvhNode {
  Box box;
  std::uint32_t index = 0;  // a leaf: its first entry in primitive order; inner: second child
  std::uint32_t count = 0;  // a leaf: how many primitives; 0 for an inner node
  std::uint32_t axis = 0;   // inner: the axis it was split on
};

struct BvhStats {
  std::size_t primitives = 0, nodes = 0, leaves = 0;
  int depth = 0;          // of the deepest leaf (the root is 1)
  real sah_cost = 0;      // the heuristic's expected cost of a ray, relative to the root's box
  std::size_t bytes = 0;  // nodes and the primitive order
  double build_seconds = 0;
};

// The ray with its inverse direction, computed once per ray for every node it visits.
struct BvhRay {
  explicit BvhRay(const Ray& ray) : origin(ray.origin) {
    for (int i = 0; i < 3; ++i) {
      parallel[i] = ray.direction[i] == 0;
      negative[i] = ray.direction[i] < 0;
      inverse[i] = 1 / ray.direction[i];
    }
  }
  vec3 origin, inverse;
  bool parallel[3];  // the direction's component is +0 or -0
  bool negative[3];  // it is below 0: the ray enters the slab at hi and leaves at lo
};

// Each end of a slab span is (b - o) * (1 / d): three roundings, each at most eps / 2 relative,
// so it is within gamma(3) |t| of the exact value; gamma(3) = 3 (eps / 2) / (1 - 3 (eps / 2))
// (Higham; pbrt's gamma). Moving both ends outward by twice that covers both of their errors.
inline constexpr real k_bvh_span_slack = 2 * (3 * (k_epsilon / 2)) / (1 - 3 * (k_epsilon / 2));

// True when the ray may be inside the box for some t in [t_min, t_max] (both ends closed):
// the slab test of chapter 09, with each end moved outward by the bound on its rounding error
// (k_bvh_span_slack |t|), so it never refuses a box the ray touches. A component of +0 or -0
// is decided by the origin alone (inside the slab, ends included, or not), never by 0 * inf.
// Inline: a traversal runs it at every node.
inline bool may_enter(const BvhRay& ray, const Box& box, real t_min, real t_max) {
  real t_enter = t_min, t_exit = t_max;
  for (int i = 0; i < 3; ++i) {
    const real o = ray.origin[i];
    if (ray.parallel[i]) {
      if (o < box.lo[i] || o > box.hi[i]) return false;
      continue;
    }
    const real near = ray.negative[i] ? box.hi[i] : box.lo[i];
    const real far = ray.negative[i] ? box.lo[i] : box.hi[i];
    real t_near = (near - o) * ray.inverse[i], t_far = (far - o) * ray.inverse[i];
    t_near -= k_bvh_span_slack * std::abs(t_near);
    t_far += k_bvh_span_slack * std::abs(t_far);
    // Written so that a NaN (an infinite inverse of a subnormal component times 0) never
    // skips the box: a comparison with NaN is false.
    if (!(t_near <= t_enter)) t_enter = t_near;
    if (!(t_far >= t_exit)) t_exit = t_far;
  }
  return !(t_enter > t_exit);
}

class Bvh {
 public:
  // Over primitives 0 .. boxes.size() - 1. A box must hold every point where its primitive's
  // intersection can report a hit (padded for that routine's rounding, by the caller).
  explicit Bvh(const std::vector<Box>& boxes);

  // Primitives are asked for by their slot, their place in the order the leaves keep them
  // (order()[slot] is the primitive's id): a caller that keeps its primitives' data in that
  // order reads it in order too.

  // Offers to `search` the hit of every primitive whose box the ray may enter, nearest boxes
  // first, each asked (hit_of(slot, interval)) only up to the nearest hit so far, and offered
  // with its id, so that a tie goes to the smaller id.
  template <class HitOf>
  void nearest(const Ray& ray, const Interval& interval, NearestSoFar<Hit>& search,
               HitOf&& hit_of) const;

  // The id of the first primitive found (not necessarily the smallest id) with
  // is_hit(slot, interval); std::nullopt when none. A shadow ray stops there.
  template <class IsHit>
  std::optional<std::size_t> first_blocker(const Ray& ray, const Interval& interval,
                                           IsHit&& is_hit) const;

  const BvhStats& stats() const { return stats_; }
  const std::vector<BvhNode>& nodes() const { return nodes_; }
  const std::vector<std::uint32_t>& order() const { return order_; }

 private:
  template <class Leaf>
  void traverse(const Ray& ray, const Interval& interval, Leaf&& leaf) const;

  std::vector<BvhNode> nodes_;
  std::vector<std::uint32_t> order_;  // primitive ids, leaf by leaf
  BvhStats stats_;
};

// "bvh: 1280 primitives, 611 nodes (306 leaves), depth 11, SAH cost 14.2, 48.9 bytes per
// primitive, built in 0.4 ms"
std::string describe(const BvhStats& stats);

// --- Traversal ----------------------------------------------------------------------------
// leaf(first, count, interval) tests the primitives of one leaf and returns the interval left
// to search (narrowed by a nearer hit), or an empty one to stop.
template <class Leaf>
void Bvh::traverse(const Ray& ray, const Interval& interval, Leaf&& leaf) const {
  if (nodes_.empty()) return;
  const BvhRay r(ray);
  Interval left = interval;
  std::uint32_t stack[k_bvh_max_depth + 1];
  int top = 0;
  std::uint32_t node = 0;
  while (true) {
    const BvhNode& n = nodes_[node];
    if (may_enter(r, n.box, left.min, left.max)) {
      if (n.count > 0) {
        left = leaf(n.index, n.count, left);
        if (left.is_empty()) return;
      } else {
        // Front to back: along the split axis, the ray meets the lower child first when it
        // goes up, the upper one first when it goes down.
        const bool down = ray.direction[int(n.axis)] < 0;
        const std::uint32_t first = down ? n.index : node + 1;
        const std::uint32_t second = down ? node + 1 : n.index;
        stack[top++] = second;
        node = first;
        continue;
      }
    }
    if (top == 0) return;
    node = stack[--top];
  }
}

template <class HitOf>
void Bvh::nearest(const Ray& ray, const Interval& interval, NearestSoFar<Hit>& search,
                  HitOf&& hit_of) const {
  traverse(ray, search.narrowed(interval),
           [&](std::uint32_t first, std::uint32_t count, const Interval&) {
             for (std::uint32_t slot = first; slot < first + count; ++slot)
               search.offer(hit_of(std::size_t(slot), search.narrowed(interval)), order_[slot]);
             return search.narrowed(interval);
           });
}

template <class IsHit>
std::optional<std::size_t> Bvh::first_blocker(const Ray& ray, const Interval& interval,
                                              IsHit&& is_hit) const {
  std::optional<std::size_t> found;
  traverse(ray, interval, [&](std::uint32_t first, std::uint32_t count, const Interval& left) {
    for (std::uint32_t slot = first; slot < first + count; ++slot)
      if (is_hit(std::size_t(slot), interval)) {
        found = order_[slot];
        return Interval::open(0, 0);  // empty: stop
      }
    return left;
  });
  return found;
}

}  // namespace rt
