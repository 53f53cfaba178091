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

#include "triangle_implicit.h"

namespace rt {

inline constexpr real k_moller_trumbore_epsilon = 1e-6;  // the paper's: an absolute size

inline HitResult intersect_moller_trumbore(const Ray& ray, const Triangle& triangle,
                                           const Interval& interval) {
  const vec3 edge1 = triangle.b - triangle.a, edge2 = triangle.c - triangle.a;
  const vec3 p = glm::cross(ray.direction, edge2);
  const real det = glm::dot(edge1, p);
  if (det > -k_moller_trumbore_epsilon && det < k_moller_trumbore_epsilon) return std::nullopt;
  const real inverse = 1 / det;
  const vec3 s = ray.origin - triangle.a;
  const real u = glm::dot(s, p) * inverse;
  if (u < 0 || u > 1) return std::nullopt;
  const vec3 q = glm::cross(s, edge1);
  const real v = glm::dot(ray.direction, q) * inverse;
  if (v < 0 || u + v > 1) return std::nullopt;
  const real t = glm::dot(edge2, q) * inverse;
  if (!interval.contains(t)) return std::nullopt;
  const vec3 n = glm::normalize(glm::cross(edge1, edge2));
  return Hit{t, ray.origin + t * ray.direction, n, glm::dot(n, ray.direction) < 0,
             vec3(1 - u - v, u, v)};
}

}  // namespace rt
