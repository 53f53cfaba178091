#include "09_acceleration/bvh.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

#include "rt/timer.h"

namespace rt {

namespace {

// A primitive while the tree is built: its box, the box's centre (what the bins sort by) and
// its id. The builder moves these around, not indices into them, so that every pass over a
// node's primitives reads memory in order.
struct Primitive {
  Box box;
  vec3 centroid;
  std::uint32_t id;
};

struct Bin {
  Box box = empty_box();
  std::size_t count = 0;
};

class Builder {
 public:
  Builder(const std::vector<Box>& boxes, std::vector<BvhNode>& nodes, BvhStats& stats)
      : nodes_(nodes), stats_(stats) {
    primitives_.reserve(boxes.size());
    for (std::size_t i = 0; i < boxes.size(); ++i)
      primitives_.push_back({boxes[i], centre(boxes[i]), std::uint32_t(i)});
    nodes_.reserve(2 * boxes.size() / std::size_t(k_bvh_max_leaf) + 1);
  }

  // The primitive ids in the order the leaves hold them.
  std::vector<std::uint32_t> order() const {
    std::vector<std::uint32_t> ids;
    ids.reserve(primitives_.size());
    for (const Primitive& p : primitives_) ids.push_back(p.id);
    return ids;
  }

  // Builds the subtree of primitives_[first, first + count) at nodes_.size(); returns the
  // heuristic's cost of that subtree times its box's area (summed up by the caller).
  real build(std::size_t first, std::size_t count, int depth) {
    const std::size_t at = nodes_.size();
    nodes_.push_back({});
    Box box = empty_box(), centroids = empty_box();
    for (std::size_t i = first; i < first + count; ++i) {
      box = united(box, primitives_[i].box);
      centroids = united(centroids, primitives_[i].centroid);
    }
    nodes_[at].box = box;
    stats_.depth = std::max(stats_.depth, depth);
    const real area = half_area(box);
    const real leaf_cost = k_bvh_cost_primitive * real(count);

    const bool may_split = count > std::size_t(k_bvh_max_leaf) && depth < k_bvh_max_depth;
    const std::optional<Split> split =
        may_split ? best_split(first, count, centroids) : std::nullopt;
    // A split is taken when the heuristic says it is cheaper than testing every primitive
    // here, and always for a leaf larger than four times the largest allowed (while depth
    // allows): a leaf of thousands of primitives with one centroid is still split in halves.
    const bool must_split = count > 4 * std::size_t(k_bvh_max_leaf) && depth < k_bvh_max_depth;
    const bool split_pays = split && k_bvh_cost_node * area + split->cost < leaf_cost * area;
    if (!(split_pays || (must_split && may_split))) return make_leaf(at, first, count, area);

    Primitive* begin = primitives_.data() + first;
    std::size_t left_count = 0;
    int axis = 0;
    if (split) {
      axis = split->axis;
      Primitive* middle = std::partition(begin, begin + count, [&](const Primitive& p) {
        return bin_of(p.centroid, axis, centroids) < split->bin;
      });
      left_count = std::size_t(middle - begin);
    }
    if (left_count == 0 || left_count == count) {
      // Every centroid in one bin (or all at one point): halve the list along the longest
      // axis of the boxes.
      const vec3 extent = box.hi - box.lo;
      axis = extent.x >= extent.y && extent.x >= extent.z ? 0 : extent.y >= extent.z ? 1 : 2;
      left_count = count / 2;
      std::nth_element(begin, begin + left_count, begin + count,
                       [&](const Primitive& a, const Primitive& b) {
                         return a.centroid[axis] < b.centroid[axis];
                       });
    }
    nodes_[at].axis = std::uint32_t(axis);
    const real left = build(first, left_count, depth + 1);
    nodes_[at].index = std::uint32_t(nodes_.size());
    const real right = build(first + left_count, count - left_count, depth + 1);
    return k_bvh_cost_node * area + left + right;
  }

 private:
  struct Split {
    int axis = 0, bin = 0;
    real cost = k_infinity;  // of testing both children's primitives, times the parent's area
  };

  // The bin of a centroid along one axis, computed as best_split computes it.
  static int bin_of(const vec3& centroid, int axis, const Box& centroids) {
    const real extent = centroids.hi[axis] - centroids.lo[axis];
    const real scale = extent > 0 ? real(k_bvh_bins) / extent : 0;
    return std::clamp(int((centroid[axis] - centroids.lo[axis]) * scale), 0, k_bvh_bins - 1);
  }

  // The split between two bins, on any axis, with the smallest sum over both sides of area x
  // count. One pass over the primitives fills the bins of all three axes.
  std::optional<Split> best_split(std::size_t first, std::size_t count,
                                  const Box& centroids) const {
    std::array<std::array<Bin, k_bvh_bins>, 3> bins;
    for (std::size_t i = first; i < first + count; ++i) {
      const Primitive& p = primitives_[i];
      for (int axis = 0; axis < 3; ++axis) {
        const int b = bin_of(p.centroid, axis, centroids);
        Bin& bin = bins[std::size_t(axis)][std::size_t(b)];
        bin.box = united(bin.box, p.box);
        ++bin.count;
      }
    }
    std::optional<Split> best;
    for (int axis = 0; axis < 3; ++axis) {
      if (!(centroids.hi[axis] > centroids.lo[axis])) continue;
      const std::array<Bin, k_bvh_bins>& row = bins[std::size_t(axis)];
      // Sweep from the right: the cost of bins [k, end) for every k.
      std::array<real, k_bvh_bins> right_cost{};
      Box right = empty_box();
      std::size_t right_count = 0;
      for (int k = k_bvh_bins - 1; k > 0; --k) {
        right = united(right, row[std::size_t(k)].box);
        right_count += row[std::size_t(k)].count;
        right_cost[std::size_t(k)] = half_area(right) * real(right_count);
      }
      Box left = empty_box();
      std::size_t left_count = 0;
      for (int k = 1; k < k_bvh_bins; ++k) {
        left = united(left, row[std::size_t(k - 1)].box);
        left_count += row[std::size_t(k - 1)].count;
        if (left_count == 0 || left_count == count) continue;
        const real cost = k_bvh_cost_primitive *
                          (half_area(left) * real(left_count) + right_cost[std::size_t(k)]);
        if (!best || cost < best->cost) best = Split{axis, k, cost};
      }
    }
    return best;
  }

  real make_leaf(std::size_t at, std::size_t first, std::size_t count, real area) {
    nodes_[at].index = std::uint32_t(first);
    nodes_[at].count = std::uint32_t(count);
    ++stats_.leaves;
    return k_bvh_cost_primitive * real(count) * area;
  }

  std::vector<Primitive> primitives_;
  std::vector<BvhNode>& nodes_;
  BvhStats& stats_;
};

}  // namespace

Bvh::Bvh(const std::vector<Box>& boxes) {
  Timer timer;
  stats_.primitives = boxes.size();
  if (!boxes.empty()) {
    Builder builder(boxes, nodes_, stats_);
    const real cost = builder.build(0, boxes.size(), 1);
    order_ = builder.order();
    const real root_area = half_area(nodes_[0].box);
    stats_.sah_cost = root_area > 0 ? cost / root_area : 0;
  }
  nodes_.shrink_to_fit();
  stats_.nodes = nodes_.size();
  stats_.bytes = nodes_.size() * sizeof(BvhNode) + order_.size() * sizeof(std::uint32_t);
  stats_.build_seconds = timer.seconds();
}

std::string describe(const BvhStats& s) {
  char text[256];
  std::snprintf(text, sizeof text,
                "bvh: %zu primitives, %zu nodes (%zu leaves), depth %d, SAH cost %.1f, %.1f bytes "
                "per primitive, built in %.1f ms",
                s.primitives, s.nodes, s.leaves, s.depth, double(s.sah_cost),
                s.primitives ? double(s.bytes) / double(s.primitives) : 0.0, s.build_seconds * 1e3);
  return text;
}

}  // namespace rt
