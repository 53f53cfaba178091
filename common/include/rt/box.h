#pragma once
// box.h: an axis-aligned box, the bounding volume of chapter 09 (its slab test is chapter 09's
// exercise, chapters/09_acceleration/box.h; what a BVH builds with is here).
#include <algorithm>

#include "rt/real.h"

namespace rt {

// Closed: the faces, edges and corners belong to the box. lo <= hi on every axis; lo == hi on
// an axis is a box of zero thickness (the box of a flat triangle), still a box.
struct Box {
  vec3 lo{0, 0, 0};
  vec3 hi{0, 0, 0};
};

// The box that holds nothing (lo = +inf, hi = -inf): the start of a union.
inline Box empty_box() { return {vec3(k_infinity), vec3(-k_infinity)}; }

// The smallest box holding both.
inline Box united(const Box& a, const Box& b) {
  return {glm::min(a.lo, b.lo), glm::max(a.hi, b.hi)};
}
inline Box united(const Box& a, const vec3& p) { return {glm::min(a.lo, p), glm::max(a.hi, p)}; }

inline vec3 centre(const Box& b) { return (b.lo + b.hi) * real(0.5); }

// Half the surface area (enough for the surface area heuristic, which compares ratios); 0 for
// the empty box.
inline real half_area(const Box& b) {
  const vec3 e = glm::max(b.hi - b.lo, vec3(0));
  return e.x * e.y + e.y * e.z + e.z * e.x;
}

// The box grown by `margin` on every side.
inline Box padded(const Box& b, real margin) { return {b.lo - vec3(margin), b.hi + vec3(margin)}; }

}  // namespace rt
