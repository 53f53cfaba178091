// Chapter 05, reference solution: barycentric coordinates, and Cramer's rule with its
// determinants expanded around the ray's origin, which makes the test watertight.
#include "05_triangle_barycentric/triangle_barycentric.h"

#include <algorithm>
#include <cmath>

#include "rt/basis.h"
#include "rt/exact.h"

namespace rt {
namespace {

// Lengths (largest |components|) within [2^-100, 2^100] are used as they are: products of up
// to four of them (n.n, the triple products and the exact fallback's error terms, which are
// 2^-106 times smaller) stay far inside double's range (2^-1022 to 2^1024). Outside it the
// vectors are scaled by powers of two first, which is exact: no sign and no ratio changes.
constexpr real k_unscaled_min_length = 0x1p-100;
constexpr real k_unscaled_max_length = 0x1p100;

bool unscaled(real length) {
  return length > k_unscaled_min_length && length < k_unscaled_max_length;
}

// v 2^-e with 2^e the size of v's largest component (v itself when it is 0 or not finite),
// and e: a vector of size about 1 for the products, and the power of two to scale back with.
struct Scaled {
  vec3 v;
  int exponent = 0;
};
Scaled scaled_to_unit(const vec3& v) {
  const real size = largest_coordinate(v);
  if (!(size > 0) || !std::isfinite(size)) return {v, 0};
  const int e = std::ilogb(size);
  return {scale_by_power_of_two(v, -e), e};
}

// True when |d|, the corners' distances from o (a = A - o, ...) and the edges all lie within
// [2^-100, 2^100].
bool in_range(const vec3& d, const vec3& a, const vec3& b, const vec3& c, real edge_size) {
  const real corner_size =
      std::max({largest_coordinate(a), largest_coordinate(b), largest_coordinate(c)});
  return unscaled(largest_coordinate(d)) && unscaled(corner_size) && unscaled(edge_size);
}
real edge_size(const Triangle& t) {
  return std::max(largest_coordinate(t.b - t.a), largest_coordinate(t.c - t.a));
}

// A triple product that is finite and at least 2^-500 in size has its sign right whatever the
// scale, for a direction below k_max_coordinate (2^498) as the contract has it: what underflows
// in it (below 2^-1074 in each of its few dozen terms, times |d|) is below 2^-570, and what
// overflows makes it infinite or NaN, and then also the sum of the three, which is checked.
constexpr real k_sure_triple_product = 0x1p-500;
bool sure(real w_a, real w_b, real w_c, real sum) {
  return std::abs(w_a) >= k_sure_triple_product && std::abs(w_b) >= k_sure_triple_product &&
         std::abs(w_c) >= k_sure_triple_product && std::isfinite(sum);
}

// How the problem is solved: fast (as given, checked against the range only where the w's say
// it may be out of it), checked (as given, known to be in range) or scaled.
enum class Mode { fast, checked, scaled };

// For Mode::scaled: the edges scaled by 2^-j, and t = t' 2^t_exponent.
struct Scaling {
  vec3 edge_b, edge_c;
  int t_exponent = 0;
};

HitResult solve_checked(const Ray& ray, const Triangle& triangle, const Interval& interval);

// Cramer's rule for d and a = A - o, b = B - o, c = C - o (scaled or not, as mode says).
template <Mode mode>
HitResult solve(const Ray& ray, const Triangle& triangle, const Interval& interval, const vec3& d,
                const vec3& a, const vec3& b, const vec3& c, const Scaling& scaling) {
  // o + t d = alpha A + beta B + gamma C with alpha + beta + gamma = 1. Cramer's rule gives
  // each unknown as a ratio of 3x3 determinants; expanded around the ray's origin, with
  // a = A - o, b = B - o, c = C - o, they are the triple products
  //   w_a = d . (b x c),  w_b = d . (c x a),  w_c = d . (a x b)    (alpha : beta : gamma)
  // and their sum, the system's determinant, d . ((B - A) x (C - A)).
  // Two triangles that share the edge BC compute its w from the same numbers b and c (the
  // corners minus the same origin), once as d . (b x c) and once as d . (c x b): exact
  // negatives, so the one that sees w < 0 has a neighbour that sees w > 0 and no ray slips
  // between them. At a vertex, where all its edges' w are close to 0, their signs must also
  // be right: rt::triple_product_adaptive guarantees both.
  const real w_a = triple_product_adaptive(d, b, c);
  const real w_b = triple_product_adaptive(d, c, a);
  const real w_c = triple_product_adaptive(d, a, b);
  const real determinant = w_a + w_b + w_c;
  // Most rays are decided by the w's alone, so the fast path checks them after the fact;
  // only where one is not sure is the problem checked against the range (and maybe scaled).
  if (mode == Mode::fast && !sure(w_a, w_b, w_c, determinant))
    return solve_checked(ray, triangle, interval);
  const bool some_negative = w_a < 0 || w_b < 0 || w_c < 0;
  const bool some_positive = w_a > 0 || w_b > 0 || w_c > 0;
  if (some_negative && some_positive) return std::nullopt;  // outside one of the edges
  if (!(determinant != 0) || !std::isfinite(determinant))
    return std::nullopt;  // parallel, degenerate or NaN

  // t from the same system: Cramer's t is n . (A - o) / n . d with n = (B - A) x (C - A),
  // computed from the short edge vectors, so it stays accurate far from the origin. It is
  // about |edge|^2 |A - o|, where the w's may be right and t not: the fast path checks first.
  if (mode == Mode::fast && !in_range(d, a, b, c, edge_size(triangle)))
    return solve_checked(ray, triangle, interval);
  const vec3 n = mode == Mode::scaled
                     ? glm::cross(scaling.edge_b, scaling.edge_c)
                     : glm::cross(triangle.b - triangle.a, triangle.c - triangle.a);
  const real approach = dot_adaptive(n, d);
  if (!(approach != 0)) return std::nullopt;
  const real t_solved = dot_adaptive(n, a) / approach;
  const real t = mode == Mode::scaled ? std::ldexp(t_solved, scaling.t_exponent) : t_solved;
  if (!interval.contains(t) || !std::isfinite(t)) return std::nullopt;

  Hit hit{t, ray.origin + t * ray.direction, unit_vector_of(n), approach < 0,
          vec3(w_a, w_b, w_c) / determinant};
  if (!is_finite(hit.point) || !is_finite(hit.normal) || !is_finite(hit.barycentric))
    return std::nullopt;
  return hit;
}

// The whole range of double: w is about |d| |b| |c|, 0 for a direction of 1e-200 and a
// triangle 1e-60 away, infinite for one 1e120 away, and n . (A - o) about |edge|^2 |A - o|.
// Out of range the problem is solved scaled: d' = d 2^-k and a' = a 2^-m (the same m for b
// and c), so that every w is w' 2^(k + 2m) exactly: the same signs, the same weights, and the
// same exact antisymmetry (the order triple_product_adaptive puts b and c in does not
// change), so the neighbours of a seam still agree. The edges are scaled by their own 2^-j
// (n by 2^-2j, which cancels in t), and t = t' 2^(m - k).
HitResult solve_checked(const Ray& ray, const Triangle& triangle, const Interval& interval) {
  const vec3& d = ray.direction;
  const vec3 a = triangle.a - ray.origin, b = triangle.b - ray.origin, c = triangle.c - ray.origin;
  const real edges = edge_size(triangle);
  if (in_range(d, a, b, c, edges))
    return solve<Mode::checked>(ray, triangle, interval, d, a, b, c, {});
  const real d_size = largest_coordinate(d);
  const real corner_size =
      std::max({largest_coordinate(a), largest_coordinate(b), largest_coordinate(c)});
  if (!(d_size > 0) || !(corner_size > 0) || !(edges > 0) ||
      !std::isfinite(d_size + corner_size + edges))
    return std::nullopt;  // a zero direction, a degenerate triangle, NaN or infinity
  const int k = std::ilogb(d_size), m = std::ilogb(corner_size), j = std::ilogb(edges);
  const Scaling scaling{scale_by_power_of_two(triangle.b - triangle.a, -j),
                        scale_by_power_of_two(triangle.c - triangle.a, -j), m - k};
  return solve<Mode::scaled>(ray, triangle, interval, scale_by_power_of_two(d, -k),
                             scale_by_power_of_two(a, -m), scale_by_power_of_two(b, -m),
                             scale_by_power_of_two(c, -m), scaling);
}

}  // namespace

std::optional<vec3> barycentric(const vec3& point, const Triangle& triangle) {
  const vec3 edge_b = triangle.b - triangle.a, edge_c = triangle.c - triangle.a;
  const real size = std::max(largest_coordinate(edge_b), largest_coordinate(edge_c));
  if (unscaled(size)) {
    const vec3 n = glm::cross(edge_b, edge_c);
    const real area = glm::dot(n, n);  // n . n = |n|^2: twice the area, times |n|
    if (!(area > 0) || !std::isfinite(area)) return std::nullopt;
    // Twice the signed area of (p, b, c), times |n|: n . ((b - p) x (c - p)). Dividing by
    // n . n makes each a ratio of areas; the sign says on which side of the edge p lies.
    const auto signed_area = [&](const vec3& u, const vec3& v, const vec3& w) {
      return glm::dot(n, glm::cross(v - u, w - u));
    };
    const real alpha = signed_area(point, triangle.b, triangle.c) / area;
    const real beta = signed_area(triangle.a, point, triangle.c) / area;
    const real gamma = signed_area(triangle.a, triangle.b, point) / area;
    return vec3(alpha, beta, gamma);
  }

  // n.n is about |edge|^4: 1e308 for edges of 1e77, 0 for edges of 1e-81. The same ratios,
  // with every vector scaled by its own power of two: n' = n 2^-2e from the edges scaled by
  // 2^-e, and each signed area n.((v - u) x (w - u)) from v - u and w - u scaled by their
  // own 2^-f and 2^-g; then weight = [n'.(...)' / n'.n'] 2^(f + g - 2e), exactly.
  if (!(size > 0) || !std::isfinite(size)) return std::nullopt;  // degenerate, or NaN
  const int e = std::ilogb(size);
  const vec3 n = glm::cross(scale_by_power_of_two(edge_b, -e), scale_by_power_of_two(edge_c, -e));
  const real area = glm::dot(n, n);
  if (!(area > 0) || !std::isfinite(area) || !is_finite(point)) return std::nullopt;
  const auto weight = [&](const vec3& u, const vec3& v, const vec3& w) {
    const Scaled x = scaled_to_unit(v - u), y = scaled_to_unit(w - u);
    return std::ldexp(glm::dot(n, glm::cross(x.v, y.v)) / area, x.exponent + y.exponent - 2 * e);
  };
  return vec3(weight(point, triangle.b, triangle.c), weight(triangle.a, point, triangle.c),
              weight(triangle.a, triangle.b, point));
}

HitResult intersect(const Ray& ray, const Triangle& triangle, const Interval& interval) {
  const vec3 a = triangle.a - ray.origin, b = triangle.b - ray.origin, c = triangle.c - ray.origin;
  return solve<Mode::fast>(ray, triangle, interval, ray.direction, a, b, c, {});
}

}  // namespace rt
