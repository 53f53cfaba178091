#include "07_more_primitives/quadric.h"

#include <cmath>

#include "03_plane/plane.h"
#include "07_more_primitives/rim.h"
#include "rt/basis.h"

namespace rt {
namespace {

// a b - c d with one rounding error instead of a cancellation (Kahan's algorithm, as in pbrt's
// DifferenceOfProducts): the error of c d is recovered exactly by a fused multiply-add.
real difference_of_products(real a, real b, real c, real d) {
  const real cd = c * d;
  const real error = std::fma(-c, d, cd);
  return std::fma(a, b, -cd) + error;
}

// The exponent of a positive finite x (x in [2^e, 2^(e+1))), 0 for anything else.
int exponent_of(real x) { return x > 0 && std::isfinite(x) ? std::ilogb(x) : 0; }

// |v| without overflow or underflow: v is scaled by a power of two to about 1 first. That is
// exact, so wherever glm::length(v) neither overflows nor underflows it gives the same bits.
real length_of(const vec3& v) {
  const real largest = largest_coordinate(v);
  if (largest > 0x1p-500 && largest < 0x1p500) return glm::length(v);  // squares are normal doubles
  const int e = exponent_of(largest);
  return std::ldexp(glm::length(scale_by_power_of_two(v, -e)), e);
}

// Lengths (|f|, |d|, the heights) within [2^-120, 2^120], so squares within [2^-240, 2^240]:
// A, B, C and the discriminant, products of up to four lengths, stay far inside double's
// range (2^-1022 to 2^1024). Outside it the problem is solved scaled by powers of two.
constexpr real k_unscaled_max_square = 0x1p240;
constexpr real k_unscaled_min_square = 0x1p-240;
constexpr real k_unscaled_max_length = 0x1p120;

// The whole line: a cap's plane in the scaled problem, whose t' is checked in world units.
constexpr Interval k_whole_line = Interval::open(-k_infinity, k_infinity);

// The problem as solved. Unscaled: the ray and the quadric as given. Scaled: the ray's origin
// relative to the quadric's origin, lengths times 2^-size and the direction times 2^-steep
// (then t = t' 2^t_exponent, t_exponent = size - steep), with b' = b 2^-size and
// c' = c 4^-size, so that rho'^2 = a z'^2 + b' z' + c' is the same surface.
struct Problem {
  Ray ray;
  vec3 origin;
  real b = 0, c = 0, z_min = 0, z_max = 0;
  int size = 0, t_exponent = 0;
};

// The solve. `scaled` is a template parameter so that the common unscaled case pays nothing
// for converting t and points (as chapter 02's sphere does).
template <bool scaled>
HitResult solve(const Quadric& q, const vec3& u, const Interval& interval, const Problem& p) {
  const auto to_world = [&p](real t_solved) {
    return scaled ? std::ldexp(t_solved, p.t_exponent) : t_solved;
  };

  // Solved for t = shift + s from the point of the line nearest the quadric's origin, so that A,
  // B and C below are of the quadric's size: from the ray's own origin, an eye 1e8 away makes
  // them of size 1e16, and their rounding moves the hit by 0.2 (a cone of size 1).
  const vec3& d = p.ray.direction;
  const real t0 = closest_approach(p.ray, p.origin);
  const real shift =
      std::isfinite(t0) ? t0 : 0;  // d . d overflowed: solve from the origin as given
  const vec3 f = p.ray.origin + shift * d - p.origin;
  const real f_along = glm::dot(f, u), d_along = glm::dot(d, u);
  const vec3 f_across = f - f_along * u, d_across = d - d_along * u;
  const real magnitude = std::abs(f_along) + std::max(std::abs(p.z_min), std::abs(p.z_max));
  const auto radius_squared = [&](real z) { return q.a * z * z + p.b * z + p.c; };

  std::optional<Hit> best;
  Interval window = interval;
  const auto try_side = [&](real s) {
    const real t = to_world(shift + s);
    if (!window.contains(t) || !std::isfinite(t)) return;
    const real z = f_along + s * d_along;
    if (!within_ends(z, p.z_min, p.z_max, magnitude + std::abs(s * d_along)))
      return;  // beyond an end (or the other nappe)
    const vec3 w_across = f_across + s * d_across;
    // The gradient of |w_across|^2 - (a z^2 + b z + c), halved.
    vec3 normal = glm::normalize(w_across - (q.a * z + p.b / 2) * u);
    if (!std::isfinite(normal.x)) normal = -u;  // no gradient (a cone's apex)
    const vec3 point = scaled ? q.origin + scale_by_power_of_two(z * u + w_across, p.size)
                              : q.origin + z * u + w_across;
    if (scaled && !is_finite(point)) return;
    best = Hit{t, point, normal, glm::dot(d, normal) < 0};
    window = window.up_to(t);
  };

  // A s^2 + 2 B s + C = 0: |f_across + s d_across|^2 = a z^2 + b z + c with z = f_along + s
  // d_along.
  const real A = glm::dot(d_across, d_across) - q.a * d_along * d_along;
  const real B = glm::dot(f_across, d_across) - q.a * f_along * d_along - p.b * d_along / 2;
  const real C = glm::dot(f_across, f_across) - radius_squared(f_along);
  if (A == 0) {
    if (B != 0)
      try_side(-C / (2 * B));  // parallel to a line of a cone, or to a paraboloid's axis: one root
  } else {
    const real discriminant = difference_of_products(B, B, A, C);
    if (discriminant >= 0) {
      // The two roots without cancellation, nearest first, as for the sphere.
      const real root = -(B + std::copysign(std::sqrt(discriminant), B));
      real t1 = root / A, t2 = root != 0 ? C / root : t1;
      if (t1 > t2) std::swap(t1, t2);
      try_side(t1);
      if (!best) try_side(t2);
    }
  }

  // The caps: chapter 03's planes at the two ends, each a disc where its radius is not 0.
  // Scaled, the plane is met in the scaled problem and its t' checked against the window in
  // world units.
  if (q.capped)
    for (const auto& [z, outward] : {std::pair{p.z_min, -u}, std::pair{p.z_max, u}}) {
      const real r_squared = radius_squared(z);
      if (!(r_squared > 0)) continue;
      const HitResult h = intersect(p.ray, plane_through(p.origin + z * u, outward),
                                    scaled ? k_whole_line : window);
      if (!h) continue;
      if (scaled && (!window.contains(to_world(h->t)) || !std::isfinite(to_world(h->t)))) continue;
      const real s = h->t - shift;
      const vec3 from_axis = f_across + s * d_across;
      const real r = std::sqrt(r_squared);
      if (within_disc(from_axis, r_squared, r,
                      glm::length(f_across) + std::abs(s) * glm::length(d_across))) {
        if (scaled) {
          const vec3 point = q.origin + scale_by_power_of_two(h->point, p.size);
          if (!is_finite(point)) continue;
          best = Hit{to_world(h->t), point, h->normal, h->front_face};
        } else {
          best = *h;
        }
        window = window.up_to(best->t);
      }
    }
  return best;
}

}  // namespace

Quadric paraboloid(const vec3& vertex, const vec3& top_centre, real top_radius, bool capped) {
  const vec3 axis = top_centre - vertex;
  const real height = length_of(axis);
  // r^2 / h formed with r and h scaled by the same power of two: r^2 neither overflows (beyond
  // r = 1.3e154) nor underflows, and where it would not have, the bits are those of r * r / h.
  const int e = exponent_of(height);
  const real r = std::ldexp(top_radius, -e), h = std::ldexp(height, -e);
  return {vertex, axis, 0, std::ldexp(r * r / h, e), 0, 0, height, capped};
}

Quadric hyperboloid(const vec3& centre, const vec3& end, real waist_radius, real end_radius,
                    bool capped) {
  const vec3 axis = end - centre;
  const real half = length_of(axis);
  // a = (e^2 - w^2) / half^2 is a ratio: formed from lengths scaled to about 1, exactly.
  const int e = exponent_of(half);
  const real w = std::ldexp(waist_radius, -e), er = std::ldexp(end_radius, -e),
             h = std::ldexp(half, -e);
  return {centre, axis,  (er * er - w * w) / (h * h), 0, waist_radius * waist_radius, -half,
          half,   capped};
}

Quadric quadric_of(const Cone& cone) {
  const real height = length_of(cone.base - cone.apex);
  const real k = cone.radius / height;
  return {cone.apex, cone.base - cone.apex, k * k, 0, 0, 0, height, cone.capped};
}

HitResult intersect(const Ray& ray, const Quadric& q, const Interval& interval) {
  if (!is_finite(q.origin) || !is_finite(q.axis) || !std::isfinite(q.a) || !std::isfinite(q.b) ||
      !std::isfinite(q.c) || !std::isfinite(q.z_min) || !std::isfinite(q.z_max) ||
      !(q.z_min <= q.z_max) || !is_finite(ray.origin) || !is_finite(ray.direction) ||
      !(largest_coordinate(ray.direction) > 0))  // not d . d > 0, which underflows for 1e-170
    return std::nullopt;
  const vec3 u =
      unit_vector_of(q.axis);  // the same bits as axis / |axis| where |axis|^2 is a normal double
  if (!is_finite(u)) return std::nullopt;

  const vec3 f = ray.origin - q.origin;
  const real d_squared = glm::dot(ray.direction, ray.direction), f_squared = glm::dot(f, f);
  const real size = std::max(std::abs(q.z_min), std::abs(q.z_max));
  if (d_squared > k_unscaled_min_square && d_squared < k_unscaled_max_square &&
      f_squared < k_unscaled_max_square && size * size > k_unscaled_min_square &&
      size * size < k_unscaled_max_square && std::abs(q.b) < k_unscaled_max_length &&
      std::abs(q.c) < k_unscaled_max_square)
    return solve<false>(q, u, interval, {ray, q.origin, q.b, q.c, q.z_min, q.z_max});

  // A direction 1e100 long and a cone 1e100 large make B^2 = 1e400, beyond double; 1e-100 and
  // 1e-100 make 1e-400, which is 0. Powers of two scale exactly (chapter 02, "(d) The whole
  // range of double"): lengths by 2^-m, with 2^m the size of the larger of |f| and the heights,
  // the direction by 2^-k, and t = t' 2^(m - k).
  const int m = exponent_of(std::max(largest_coordinate(f), size)),
            k = std::ilogb(largest_coordinate(ray.direction));
  const Problem scaled{{scale_by_power_of_two(f, -m), scale_by_power_of_two(ray.direction, -k)},
                       vec3(0),
                       std::ldexp(q.b, -m),
                       std::ldexp(q.c, -2 * m),
                       std::ldexp(q.z_min, -m),
                       std::ldexp(q.z_max, -m),
                       m,
                       m - k};
  return solve<true>(q, u, interval, scaled);
}

}  // namespace rt
