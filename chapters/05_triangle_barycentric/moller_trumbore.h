#pragma once
// moller_trumbore.h: the textbook explicit method, for comparison (not an exercise).
//
// Moller and Trumbore, "Fast, minimum storage ray-triangle intersection" (JGT 1997):
// Cramer's rule with the determinants expanded around the corner A, and an absolute
// epsilon on the determinant, as in the paper (EPSILON 0.000001). It is fast and usually
// right; it leaks at shared edges and vertices (each triangle expands around its own A), and
// the absolute epsilon makes it miss small triangles altogether.
// Its range, honestly, as the paper has it (left so on purpose, for comparison):
//  - det = e1 . (d x e2) is about |d| |edge|^2: every ray with |d| |edge|^2 below 1e-6 misses,
//    a unit triangle along a direction 1e-6 long as much as a triangle of 1e-3 along a unit one;
//  - the normal is glm::normalize of e1 x e2, whose squared length |edge|^4 is infinite for
//    edges of about 1e77 and more: the normal comes out (0, 0, 0) (and NaN for edges below
//    1e-81, which the epsilon has already missed);
//  - no check for NaN or for a t beyond the largest double.
// Chapter 05's intersect (triangle_barycentric.h) has none of these limits.
#include <cmath>

#include "04_triangle_implicit/triangle_implicit.h"

namespace rt {

inline constexpr real k_moller_trumbore_epsilon = 1e-6;  // the paper's: an absolute size

// What the method finds before the interval's test: t and the barycentric weights u, v of the
// corners B and C, or found = false.
template <class T>
struct MollerTrumbore {
  bool found = false;
  T t{}, u{}, v{};
};

// The method on the scalar T, written once: chapter 08 runs it in float and double.
template <class T>
MollerTrumbore<T> moller_trumbore(const glm::vec<3, T>& origin, const glm::vec<3, T>& direction,
                                  const glm::vec<3, T>& a, const glm::vec<3, T>& b,
                                  const glm::vec<3, T>& c) {
  using V = glm::vec<3, T>;
  const V edge1 = b - a, edge2 = c - a;
  const V p = glm::cross(direction, edge2);
  const T det = glm::dot(edge1, p);
  const T epsilon = T(k_moller_trumbore_epsilon);
  if (det > -epsilon && det < epsilon) return {};
  const T inverse = T(1) / det;
  const V s = origin - a;
  const T u = glm::dot(s, p) * inverse;
  if (u < T(0) || u > T(1)) return {};
  const V q = glm::cross(s, edge1);
  const T v = glm::dot(direction, q) * inverse;
  if (v < T(0) || u + v > T(1)) return {};
  return {true, glm::dot(edge2, q) * inverse, u, v};
}

inline HitResult intersect_moller_trumbore(const Ray& ray, const Triangle& triangle,
                                           const Interval& interval) {
  const MollerTrumbore<real> found =
      moller_trumbore(ray.origin, ray.direction, triangle.a, triangle.b, triangle.c);
  if (!found.found || !interval.contains(found.t)) return std::nullopt;
  const vec3 n = glm::normalize(glm::cross(triangle.b - triangle.a, triangle.c - triangle.a));
  return Hit{found.t, ray.origin + found.t * ray.direction, n, glm::dot(n, ray.direction) < 0,
             vec3(1 - found.u - found.v, found.u, found.v)};
}

}  // namespace rt
