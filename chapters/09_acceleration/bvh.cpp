#include "bvh.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

#include "rt/timer.h"

namespace rt {

BvhRay::BvhRay(const Ray& ray) : origin(ray.origin) {
  for (int i = 0; i < 3; ++i) {
    parallel[i] = ray.direction[i] == 0;
    inverse[i] = 1 / ray.direction[i];
  }
}

namespace {

// Each end of a slab span is (b - o) * (1 / d): three roundings, each at most eps / 2 relative,
// so it is within gamma(3) |t| of the exact value; gamma(3) = 3 (eps / 2) / (1 - 3 (eps / 2))
// (Higham; pbrt's gamma). Moving both ends outward by twice that covers both of their errors.
constexpr real k_half_eps = k_epsilon / 2;
constexpr real k_span_slack = 2 * (3 * k_half_eps) / (1 - 3 * k_half_eps);

}  // namespace

bool may_enter(const BvhRay& ray, const Box& box, real t_min, real t_max) {
  real t_enter = t_min, t_exit = t_max;
  for (int i = 0; i < 3; ++i) {
    const real o = ray.origin[i];
    if (ray.parallel[i]) {
      if (o < box.lo[i] || o > box.hi[i]) return false;
      continue;
    }
    real t_near = (box.lo[i] - o) * ray.inverse[i];
    real t_far = (box.hi[i] - o) * ray.inverse[i];
    if (t_near > t_far) std::swap(t_near, t_far);
    t_near -= k_span_slack * std::abs(t_near);
    t_far += k_span_slack * std::abs(t_far);
    // Written so that a NaN (an infinite box or origin) keeps the box: never skip on NaN.
    if (!(t_near <= t_enter)) t_enter = t_near;
    if (!(t_far >= t_exit)) t_exit = t_far;
  }
  return !(t_enter > t_exit);
}

namespace {

struct Primitive {
  Box box;
  vec3 centroid;
};

struct Bin {
  Box box = empty_box();
  std::size_t count = 0;
};

class Builder {
 public:
  Builder(const std::vector<Box>& boxes, std::vector<BvhNode>& nodes,
          std::vector<std::uint32_t>& order, BvhStats& stats)
      : nodes_(nodes), order_(order), stats_(stats) {
    primitives_.reserve(boxes.size());
    for (const Box& b : boxes) primitives_.push_back({b, centre(b)});
    order_.resize(boxes.size());
    for (std::size_t i = 0; i < boxes.size(); ++i) order_[i] = std::uint32_t(i);
    nodes_.reserve(2 * boxes.size());
  }

  // Builds the subtree of order_[first, first + count) at nodes_.back() + 1; returns the
  // heuristic's cost of that subtree times its box's area (summed up by the caller).
  real build(std::size_t first, std::size_t count, int depth) {
    const std::size_t at = nodes_.size();
    nodes_.push_back({});
    Box box = empty_box(), centroids = empty_box();
    for (std::size_t i = first; i < first + count; ++i) {
      box = united(box, primitives_[order_[i]].box);
      centroids = united(centroids, primitives_[order_[i]].centroid);
    }
    nodes_[at].box = box;
    stats_.depth = std::max(stats_.depth, depth);
    const real area = half_area(box);
    const real leaf_cost = k_bvh_cost_primitive * real(count);

    const std::optional<Split> split =
        count > std::size_t(k_bvh_max_leaf) && depth < k_bvh_max_depth
            ? best_split(first, count, centroids)
            : std::nullopt;
    // A split is taken when the heuristic says it is cheaper than testing every primitive
    // here, and always for a leaf larger than the largest allowed (while depth allows).
    const bool must_split = count > std::size_t(4 * k_bvh_max_leaf) && depth < k_bvh_max_depth;
    if (!split || (k_bvh_cost_node * area + split->cost >= leaf_cost * area && !must_split))
      return make_leaf(at, first, count, area);

    std::uint32_t* begin = order_.data() + first;
    std::uint32_t* middle = std::partition(begin, begin + count, [&](std::uint32_t id) {
      return bin_of(primitives_[id].centroid, split->axis, centroids) < split->bin;
    });
    std::size_t left_count = std::size_t(middle - begin);
    if (left_count == 0 || left_count == count) {  // all centroids in one bin: halve the list
      left_count = count / 2;
      std::nth_element(
          begin, begin + left_count, begin + count, [&](std::uint32_t a, std::uint32_t b) {
            return primitives_[a].centroid[split->axis] < primitives_[b].centroid[split->axis];
          });
    }
    nodes_[at].axis = std::uint32_t(split->axis);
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

  static int bin_of(const vec3& centroid, int axis, const Box& centroids) {
    const real extent = centroids.hi[axis] - centroids.lo[axis];
    if (!(extent > 0)) return 0;
    const int bin = int(real(k_bvh_bins) * (centroid[axis] - centroids.lo[axis]) / extent);
    return std::clamp(bin, 0, k_bvh_bins - 1);
  }

  // The split between two bins with the smallest sum over both sides of area x count.
  std::optional<Split> best_split(std::size_t first, std::size_t count,
                                  const Box& centroids) const {
    std::optional<Split> best;
    for (int axis = 0; axis < 3; ++axis) {
      if (!(centroids.hi[axis] > centroids.lo[axis])) continue;
      std::array<Bin, k_bvh_bins> bins;
      for (std::size_t i = first; i < first + count; ++i) {
        const Primitive& p = primitives_[order_[i]];
        Bin& b = bins[std::size_t(bin_of(p.centroid, axis, centroids))];
        b.box = united(b.box, p.box);
        ++b.count;
      }
      // Sweep from the right: the cost of bins [k, end) for every k.
      std::array<real, k_bvh_bins> right_cost{};
      Box right = empty_box();
      std::size_t right_count = 0;
      for (int k = k_bvh_bins - 1; k > 0; --k) {
        right = united(right, bins[std::size_t(k)].box);
        right_count += bins[std::size_t(k)].count;
        right_cost[std::size_t(k)] = half_area(right) * real(right_count);
      }
      Box left = empty_box();
      std::size_t left_count = 0;
      for (int k = 1; k < k_bvh_bins; ++k) {
        left = united(left, bins[std::size_t(k - 1)].box);
        left_count += bins[std::size_t(k - 1)].count;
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
  std::vector<std::uint32_t>& order_;
  BvhStats& stats_;
};

}  // namespace

Bvh::Bvh(const std::vector<Box>& boxes) {
  Timer timer;
  stats_.primitives = boxes.size();
  if (!boxes.empty()) {
    Builder builder(boxes, nodes_, order_, stats_);
    const real cost = builder.build(0, boxes.size(), 1);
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
