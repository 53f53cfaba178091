// box_variants.cpp: the naive slab test, compiled apart like the exercise, so that the
// measurement times two calls of the same kind (neither is inlined into the loop).
#include "09_acceleration/box_variants.h"

namespace rt {

std::optional<BoxSpan> intersect_naive(const Ray& ray, const Box& box, const Interval& interval) {
  real t_enter = interval.min, t_exit = interval.max;
  for (int axis = 0; axis < 3; ++axis) {
    const real o = ray.origin[axis], d = ray.direction[axis];
    if (d == 0) {
      if (o < box.lo[axis] || o > box.hi[axis]) return std::nullopt;
      continue;
    }
    const real inverse = 1 / d;
    const real t0 = (box.lo[axis] - o) * inverse, t1 = (box.hi[axis] - o) * inverse;
    t_enter = std::max(t_enter, std::min(t0, t1));
    t_exit = std::min(t_exit, std::max(t0, t1));
  }
  if (!(t_enter <= t_exit)) return std::nullopt;
  return BoxSpan{t_enter, t_exit};
}

std::vector<Ray> rays_at_box_edges(const Box& box, const vec3& eye, real eye_jitter, int count,
                                   std::uint64_t seed) {
  Random rng(seed);
  std::vector<Ray> rays;
  rays.reserve(std::size_t(count));
  for (int i = 0; i < count; ++i) {
    // A point on one of the 12 edges: two coordinates at a face, the third anywhere between.
    const int along = int(rng.uniform(0, 3)) % 3;
    vec3 target;
    for (int axis = 0; axis < 3; ++axis)
      target[axis] = axis == along ? rng.uniform(box.lo[axis], box.hi[axis])
                                   : (rng.uniform() < 0.5 ? box.lo[axis] : box.hi[axis]);
    const vec3 origin = eye + rng.in_cube(eye_jitter);
    rays.push_back({origin, target - origin});
  }
  return rays;
}

}  // namespace rt
