// Chapter 07, reference solution: the finite cylinder from chapter 02's sphere (the side)
// and chapter 03's plane (the caps).
#include "07_more_primitives/cylinder.h"

#include <cmath>

#include "02_sphere/sphere.h"
#include "03_plane/plane.h"
#include "rt/basis.h"

namespace rt {
namespace {

// Within these sizes (|f_across|, |d_across|, r and |d|) the projected problem is solved as it
// is: r^2 and the rim allowance stay normal doubles, and sums of coordinates far below chapter
// 02's k_max_coordinate.
constexpr real k_ordinary_min = 0x1p-120;
constexpr real k_ordinary_max = 0x1p120;

}  // namespace

HitResult intersect(const Ray& ray, const Cylinder& cylinder, const Interval& interval) {
  const real r = cylinder.radius;
  if (!(r > 0) || !std::isfinite(r) || !is_finite(cylinder.base) || !is_finite(cylinder.top) ||
      !is_finite(ray.origin) || !is_finite(ray.direction))
    return std::nullopt;
  const vec3 axis = cylinder.top - cylinder.base;
  // The unit axis from the axis scaled by a power of two (unit_vector_of: |axis|^2 underflows
  // for a cylinder 1e-160 tall), and the height along it, never squared.
  const vec3 u = unit_vector_of(axis);
  if (!is_finite(u)) return std::nullopt;  // base == top
  const real height = glm::dot(axis, u);
  if (!(height > 0) || !std::isfinite(height)) return std::nullopt;

  // Split origin and direction into the part along the axis and the part across it.
  const vec3 f = ray.origin - cylinder.base;
  const real f_along = glm::dot(f, u), d_along = glm::dot(ray.direction, u);
  const vec3 f_across = f - f_along * u, d_across = ray.direction - d_along * u;
  // How far along the axis the point at t lies, and the magnitudes that went into it.
  const auto along = [&](real t) { return f_along + t * d_along; };
  const auto along_reach = [&](real t) {
    return std::abs(f_along) + std::abs(t * d_along) + height;
  };

  std::optional<Hit> best;
  Interval window = interval;
  const auto keep = [&](const Hit& hit) {
    best = hit;
    window = window.up_to(hit.t);
  };

  // The side: seen along the axis, the cylinder is a circle and the ray a 2D ray; chapter
  // 02's sphere test on the projected ray solves |f_across + t d_across| = r with the same
  // t. A ray along the axis has d_across = 0: that test calls it a miss, as it should. The
  // circle is centred at 0, not at the base: base + f_across would round f_across to the
  // spacing of the base's coordinates (1.5e-8 at 1e8, more than a thin tube's radius).
  //
  // Chapter 02 takes any size, but only sums of coordinates below k_max_coordinate: a projected
  // ray or circle beyond ordinary sizes is scaled down by one power of two, which is exact and
  // keeps t as it is (|f + t d| = r is |f' + t d'| = r' for f' = f 2^-m, d' = d 2^-m, r' = r 2^-m).
  const real largest = std::max({largest_coordinate(f_across), largest_coordinate(d_across), r});
  const int m = largest < k_ordinary_max ? 0 : std::ilogb(largest);
  const Ray across =
      m == 0 ? Ray{f_across, d_across}
             : Ray{scale_by_power_of_two(f_across, -m), scale_by_power_of_two(d_across, -m)};
  const Sphere circle{vec3(0), m == 0 ? r : std::ldexp(r, -m)};
  const auto side_hit = [&](const Hit& h) {
    const real s = along(h.t);
    // Across the axis once more: what the projections above left along it (eps times the
    // ray's distance from the axis) is, over a radius 1e9 times smaller, a tilted normal.
    const vec3 normal = unit_vector_of(h.normal - glm::dot(h.normal, u) * u);
    const vec3 point = cylinder.base + r * normal + s * u;
    return Hit{h.t, point, normal, h.front_face};
  };
  const auto on_side = [&](const Hit& h) {
    return within_ends(along(h.t), 0, height, along_reach(h.t));
  };
  if (const HitResult near = intersect(across, circle, window)) {
    if (on_side(*near)) {
      keep(side_hit(*near));
    } else if (const HitResult far =
                   intersect(across, circle, {near->t, window.max, End::open, window.max_end})) {
      // The near wall is beyond an end: through that end (open, or its cap) the far wall.
      if (on_side(*far)) keep(side_hit(*far));
    }
  }

  // The caps: chapter 03's planes through base and top, each a disc of radius r.
  // r^2 and the rim allowance as written are normal doubles for ordinary sizes only.
  const bool ordinary =
      m == 0 && r > k_ordinary_min && largest_coordinate(ray.direction) > k_ordinary_min;
  if (cylinder.capped) {
    for (const auto& [centre, outward] :
         {std::pair{cylinder.base, -u}, std::pair{cylinder.top, u}}) {
      const HitResult h = intersect(ray, plane_through(centre, outward), window);
      if (!h) continue;
      const vec3 from_axis = f_across + h->t * d_across;
      if (ordinary) {
        const real reach = glm::length(f_across) + std::abs(h->t) * glm::length(d_across);
        if (within_disc(from_axis, r * r, r, reach)) keep(*h);
      } else {
        // r^2 underflows below r = 1e-154 (and overflows above 1e154): compare in units of
        // 2^ilogb(r), exactly, where r is about 1.
        const int e = std::ilogb(r);
        const vec3 from = scale_by_power_of_two(from_axis, -e);
        const real rs = std::ldexp(r, -e);
        const real reach = glm::length(scale_by_power_of_two(f_across, -e)) +
                           glm::length(scale_by_power_of_two(h->t * d_across, -e));
        if (within_disc(from, rs * rs, rs, reach)) keep(*h);
      }
    }
  }
  return best;
}

}  // namespace rt
