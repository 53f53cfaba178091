// Chapter 04, reference solution: the implicit ray-triangle intersection, made watertight
// by an inside test that accepts what the rounding of the hit point may have pushed out.
#include "04_triangle_implicit/triangle_implicit.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "rt/basis.h"

namespace rt {
namespace {

// The 2D cross product (b - a) x (p - a): positive when p lies to the left of a -> b.
real edge_function(const vec2& a, const vec2& b, const vec2& p) {
  return (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
}

// Edges (and directions) with components within [2^-400, 2^400] are used as they are: their
// products (the cross product, the edge functions, |dir|^2) stay within 2^-800 to 2^801, far
// inside double's range (2^-1022 to 2^1024), with room for thin triangles. Outside it the
// triangle is scaled by a power of two first, which is exact and changes no sign and no ratio.
constexpr real k_unscaled_min_edge = 0x1p-400;
constexpr real k_unscaled_max_edge = 0x1p400;
constexpr real k_unscaled_min_product = k_unscaled_min_edge * k_unscaled_min_edge;
constexpr real k_unscaled_max_product = k_unscaled_max_edge * k_unscaled_max_edge;

bool unscaled_edge(real edge) { return edge >= k_unscaled_min_edge && edge <= k_unscaled_max_edge; }
bool unscaled_product(real product) {
  return product >= k_unscaled_min_product && product <= k_unscaled_max_product;
}

// The size of a 2D triangle's edges: the largest |component| of b - a and c - a.
real edge_size(const vec2& a, const vec2& b, const vec2& c) {
  return std::max(
      {std::abs(b.x - a.x), std::abs(b.y - a.y), std::abs(c.x - a.x), std::abs(c.y - a.y)});
}

}  // namespace

Plane supporting_plane(const Triangle& triangle) {
  const vec3 u = triangle.b - triangle.a, v = triangle.c - triangle.a;
  vec3 area_normal = glm::cross(u, v);
  // Edges of 1e-160 have a cross product of 1e-320, below the normal doubles (it keeps a
  // few digits, or none); edges of 1e160 one of 1e320, beyond the largest. The direction of
  // the cross product is all the plane needs: where it is not clearly within the range, it
  // is computed again from both edges scaled by the same power of two (exact).
  const real size = largest_coordinate(area_normal);
  if (!unscaled_product(size)) {
    const real edges = std::max(largest_coordinate(u), largest_coordinate(v));
    if (edges > 0 && std::isfinite(edges)) {
      const int exponent = -std::ilogb(edges);
      area_normal =
          glm::cross(scale_by_power_of_two(u, exponent), scale_by_power_of_two(v, exponent));
    }
  }
  if (area_normal == vec3(0)) return {vec3(0), 0};  // degenerate: no plane
  const vec3 n = unit_vector_of(area_normal);
  return {n, glm::dot(n, triangle.a)};
}

int dominant_axis(const vec3& normal) {
  const vec3 m = glm::abs(normal);
  if (m.x >= m.y && m.x >= m.z) return 0;
  return m.y >= m.z ? 1 : 2;
}

vec2 drop_axis(const vec3& point, int axis) {
  return {point[(axis + 1) % 3], point[(axis + 2) % 3]};
}

bool inside_triangle_2d(const vec2& p, const vec2& a, const vec2& b, const vec2& c, real margin) {
  const real area = edge_function(a, b, c);  // twice the signed area: its sign is the winding
  if (!(area != 0)) return false;            // degenerate (or NaN)
  const real orientation = area > 0 ? 1 : -1;
  // Each edge function is the distance from the edge's line times the edge's length; the
  // margin is a distance, so it is scaled by the edge's length.
  const auto within = [&](const vec2& from, const vec2& to) {
    return orientation * edge_function(from, to, p) >= -margin * glm::length(to - from);
  };
  return within(a, b) && within(b, c) && within(c, a);
}

namespace implicit {

HitResult intersect(const Ray& ray, const Triangle& triangle, const Interval& interval) {
  const Plane plane = supporting_plane(triangle);
  HitResult hit = rt::intersect(ray, plane, interval);  // chapter 03; misses a zero normal
  if (!hit) return std::nullopt;

  const int axis = dominant_axis(plane.normal);
  vec2 p = drop_axis(hit->point, axis);
  vec2 a = drop_axis(triangle.a, axis), b = drop_axis(triangle.b, axis),
       c = drop_axis(triangle.c, axis);

  // |dir| of 1e-200 or 1e200 has a length of 0 or infinity: there, take the cosine of the
  // direction scaled by a power of two to about 1 long (the same cosine, to the last bit).
  const real dir_squared = glm::dot(ray.direction, ray.direction);
  real cosine = std::abs(glm::dot(plane.normal, ray.direction)) / std::sqrt(dir_squared);
  if (!unscaled_product(dir_squared)) {
    const real steep =
        largest_coordinate(ray.direction);  // > 0: chapter 03 misses a zero direction
    const vec3 dir = scale_by_power_of_two(ray.direction, steep > 0 ? -std::ilogb(steep) : 0);
    cosine = std::abs(glm::dot(plane.normal, dir)) / glm::length(dir);
  }
  const real magnitude = std::max({largest_coordinate(triangle.a), largest_coordinate(triangle.b),
                                   largest_coordinate(triangle.c)}) +
                         largest_coordinate(hit->point);
  real margin = k_seam_margin_ulps * k_epsilon * magnitude * (1 + 1 / cosine);

  // The edge functions are products of two coordinate differences, about |edge|^2: for a
  // triangle with edges of 1e-160 they underflow, and it looks degenerate. Scaling the 2D
  // points and the margin (a distance) by 2^-e, with 2^e the size of the edges, is exact: every
  // edge function is scaled by 2^-2e, and neither the signs nor the weights (ratios) change.
  // (Dropping the dominant axis keeps at least half of the largest edge component.)
  const real size = edge_size(a, b, c);  // > 0: the triangle has a plane
  if (!unscaled_edge(size) && size > 0) {
    const int e = std::ilogb(size);
    const auto scaled = [e](const vec2& q) {
      return vec2(std::ldexp(q.x, -e), std::ldexp(q.y, -e));
    };
    p = scaled(p), a = scaled(a), b = scaled(b), c = scaled(c);
    margin = std::ldexp(margin, -e);
  }
  if (!inside_triangle_2d(p, a, b, c, margin)) return std::nullopt;

  // Barycentric weights: each corner's weight is the area of the triangle the point makes
  // with the opposite edge, over the whole area (areas in the projection keep their ratios).
  const real area = edge_function(a, b, c);
  hit->barycentric = {edge_function(b, c, p) / area, edge_function(c, a, p) / area,
                      edge_function(a, b, p) / area};
  return hit;
}

}  // namespace implicit
}  // namespace rt
