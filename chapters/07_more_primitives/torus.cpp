#include "07_more_primitives/torus.h"

#include <cmath>

#include "rt/basis.h"

namespace rt {
namespace {

// The torus's frame: origin at the centre, z along the axis.
struct Frame {
  vec3 centre;
  Basis basis;
  vec3 to_local(const vec3& v) const {
    return {glm::dot(v, basis.tangent), glm::dot(v, basis.bitangent), glm::dot(v, basis.normal)};
  }
  vec3 to_world(const vec3& v) const {
    return v.x * basis.tangent + v.y * basis.bitangent + v.z * basis.normal;
  }
};

bool valid(const Ray& ray, const Torus& torus) {
  const real R = torus.major_radius, r = torus.minor_radius;
  return R > 0 && r >= k_min_tube_ratio * R && r < R && std::isfinite(R) &&
         is_finite(torus.centre) && is_finite(torus.axis) && largest_coordinate(torus.axis) > 0 &&
         is_finite(ray.origin) && is_finite(ray.direction) &&
         largest_coordinate(ray.direction) > 0;  // not |v|^2 > 0, which underflows for 1e-170
}

Frame frame_of(const Torus& torus) {
  return {torus.centre, orthonormal_basis(unit_vector_of(torus.axis))};
}

// (|p|^2 + R^2 - r^2)^2 - 4 R^2 (x^2 + y^2) for p = o + s d, as a quartic in s.
Quartic torus_quartic(const vec3& o, const vec3& d, real R, real r) {
  const real dd = glm::dot(d, d), od = glm::dot(o, d), oo = glm::dot(o, o);
  const real e = oo + R * R - r * r;
  const real dxy = d.x * d.x + d.y * d.y, oxy_d = o.x * d.x + o.y * d.y,
             oxy = o.x * o.x + o.y * o.y;
  // (dd s^2 + 2 od s + e)^2 - 4 R^2 (dxy s^2 + 2 oxy_d s + oxy)
  return {e * e - 4 * R * R * oxy, 4 * od * e - 8 * R * R * oxy_d,
          4 * od * od + 2 * dd * e - 4 * R * R * dxy, 4 * dd * od, dd * dd};
}

// The signed distance from a local point to the tube: |(rho - R, z)| - r with rho the distance
// from the axis. No squaring, so no digits lost near the surface.
real local_distance(const vec3& p, real R, real r) {
  return std::hypot(std::hypot(p.x, p.y) - R, p.z) - r;
}

vec3 local_normal(const vec3& p, real R) {
  const real rho = std::hypot(p.x, p.y);
  // From the nearest point of the tube's centre circle to p.
  const vec3 from_circle{p.x - R * p.x / rho, p.y - R * p.y / rho, p.z};
  return unit_vector_of(from_circle);
}

// The hit from the local point and R as solved, in units of 2^size: the normal is formed there
// (at world scale R p.x underflows for R below 1e-154 and tilts it), the point scaled back.
HitResult make_hit(const Frame& frame, const Ray& ray, real t, const vec3& local_point, real R,
                   int size) {
  const vec3 normal = frame.to_world(local_normal(local_point, R));
  const vec3 point = frame.centre + frame.to_world(scale_by_power_of_two(local_point, size));
  if (!std::isfinite(t) || !is_finite(point) || !is_finite(normal)) return std::nullopt;
  return Hit{t, point, normal, glm::dot(ray.direction, normal) < 0};
}

}  // namespace

real distance_to_surface(const vec3& point, const Torus& torus) {
  const Frame frame = frame_of(torus);
  return local_distance(frame.to_local(point - frame.centre), torus.major_radius,
                        torus.minor_radius);
}

HitResult intersect(const Ray& ray, const Torus& torus, const Interval& interval) {
  if (!valid(ray, torus)) return std::nullopt;
  const Frame frame = frame_of(torus);
  // Lengths in units of 2^size (R is then in [1, 2)) and the direction scaled by 2^-steep: both
  // exact, as powers of two, and the quartic's coefficients are then near 1 at any scale
  // (unscaled, R^4 overflows beyond R = 1e77 and is subnormal below 1e-77).
  const int size = std::ilogb(torus.major_radius),
            steep = std::ilogb(largest_coordinate(ray.direction));
  const real R = std::ldexp(torus.major_radius, -size), r = std::ldexp(torus.minor_radius, -size);
  const vec3 o_local = scale_by_power_of_two(frame.to_local(ray.origin - frame.centre), -size);
  const vec3 d_local = frame.to_local(scale_by_power_of_two(ray.direction, -steep));

  // A unit direction and the origin moved to the point of the line nearest the centre: t =
  // 2^(size - steep) (s0 + s) / length, and every coefficient below is of the size R^4, not |o|^4.
  const real length = glm::length(d_local);
  const vec3 d = d_local / length;
  const real s0 = -glm::dot(o_local, d);
  const vec3 o = o_local + s0 * d;
  // The bounding sphere of radius R + r: a line farther from the centre misses; a nearer one
  // meets the torus, if at all, within the chord |s| <= w.
  const real bound = R + r, closest_squared = glm::dot(o, o);
  // Rounding in o and in the squares is far below this relative margin.
  constexpr real k_bound_margin = 1e-9;
  if (closest_squared > bound * bound * (1 + k_bound_margin)) return std::nullopt;
  const real w =
      std::sqrt(std::max(bound * bound - closest_squared, real(0))) + k_bound_margin * bound;

  const PolynomialRoots roots = polynomial_roots_in(torus_quartic(o, d, R, r), -w, w);
  for (int i = 0; i < roots.count; ++i) {
    real s = roots.roots[std::size_t(i)];
    // Polish on the unsquared distance to the tube: squaring twice made the quartic flat
    // where the tube is thin, the distance is not. A Newton step is kept only if it brings
    // the point closer to the surface (near a graze the slope n . d is 0 and it is not).
    constexpr int k_polish_steps = 3;
    for (int step = 0; step < k_polish_steps; ++step) {
      const real f = local_distance(o + s * d, R, r);
      if (f == 0) break;
      // The gradient of the signed distance is the unit normal: its slope along d is n . d.
      const real slope = glm::dot(local_normal(o + s * d, R), d);
      const real next = s - f / slope;
      if (!std::isfinite(next) || !(std::abs(local_distance(o + next * d, R, r)) < std::abs(f)))
        break;
      s = next;
    }
    const real t = std::ldexp((s0 + s) / length, size - steep);
    if (interval.contains(t)) return make_hit(frame, ray, t, o + s * d, R, size);
  }
  return std::nullopt;
}

HitResult intersect_closed_form(const Ray& ray, const Torus& torus, const Interval& interval) {
  if (!valid(ray, torus)) return std::nullopt;
  const real R = torus.major_radius, r = torus.minor_radius;
  const Frame frame = frame_of(torus);
  const vec3 o = frame.to_local(ray.origin - frame.centre), d = frame.to_local(ray.direction);
  const PolynomialRoots roots = quartic_roots_ferrari(torus_quartic(o, d, R, r));
  for (int i = 0; i < roots.count; ++i) {
    const real t = roots.roots[std::size_t(i)];
    if (interval.contains(t)) return make_hit(frame, ray, t, o + t * d, R, 0);
  }
  return std::nullopt;
}

}  // namespace rt
