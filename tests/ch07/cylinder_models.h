#pragma once
// cylinder_models.h: small models of rt::intersect(ray, cylinder, interval) with one typical
// mistake each, and the diagnosis that compares a wrong answer with them.
//
// A model is the page's computation in plain double (docs/07_more_primitives.md): the split
// along and across the axis u, the side as chapter 02's quadratic about 0 (half-b form,
// Hearn and Baker's discriminant, Press et al.'s roots), the axial test 0 <= s(t) <= h with the
// rim allowance, the far root when the near one is beyond an end, the caps as chapter 03's
// planes searched up to the nearest hit so far. It calls neither chapter 02 nor chapter 03, so
// it also runs while those exercises are unfinished. Slip::none is the right answer the
// regular tests compare with; each other slip is one typical mistake on top of it.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "07_more_primitives/cylinder.h"
#include "rt/basis.h"
#include "support/hit_outputs.h"
#include "support/rt_test.h"

namespace rt::ch07_test {

using rt::test::num;
using rt::test::Output;
using rt::test::output_name;
using rt::test::show;
using rt::test::str;

constexpr real k_eps = std::numeric_limits<real>::epsilon();

// --- The typical mistakes --------------------------------------------------------------------
enum class Slip {
  none,
  caps_forgotten,               // capped treated as an open tube
  caps_only_when_side_misses,   // the caps searched only when the side has no hit
  caps_not_narrowed,            // each cap searched over the whole interval: the last hit wins
  infinite_side,                // no axial test: the infinite cylinder
  no_far_root,                  // the near root beyond an end, and the far root never tried
  far_root_first,               // the side's larger root tried first
  axial_sign_reversed,          // s(t) = -f_along + t d_along
  axis_assumed_z,               // u = (0, 0, 1)
  side_radius_squared,          // the side at r^2 from the axis: Sphere{0, r * r}
  cap_radius_not_squared,       // |from_axis|^2 <= r
  direction_normalized,         // d normalized first: t in units of |d| = 1
  side_normal_with_axial_part,  // normalize(p - base)
  side_normal_inward,           // towards the axis
  cap_normals_inward,           // +u at the base, -u at the top
  base_cap_normal_up,           // +u at the base, as at the top
  front_face_always_true,       // front_face = true on the side also where the ray leaves
  open_tube_capped,             // the caps tested also for capped = false
  cap_disc_unbounded,           // a cap's plane hit kept without the radial test
  cap_distance_from_base,       // the cap's radial test |p - base|^2 <= r^2 at both ends
  top_cap_only,                 // the base's cap forgotten
  base_cap_only,                // the top's cap forgotten
  top_cap_normal_down,          // -u at the top, as at the base
  f_not_projected,              // Ray{f, d_across}: the origin not projected across the axis
  d_not_projected,              // Ray{f_across, d}: the direction not projected
  far_root_unchecked,           // the far root kept without the axial test
  side_normal_unnormalized,     // n = f_across + t d_across, r long
  axis_not_normalized,          // u = top - base
  height_squared,               // h = |top - base|^2
  axis_reversed,                // axis = base - top: s measured from base away from top
  axis_not_normalized_h_dot,    // u = top - base, h = axis.u = |top - base|^2
  f_from_top,                   // f = o - top
  f_reversed,                   // f = base - o
  f_along_from_origin,          // f_along = o.u, not (o - base).u
  f_across_uses_d_along,        // f_across = f - d_along u
  d_across_uses_f_along,        // d_across = d - f_along u
  along_t_sign,                 // s(t) = f_along - t d_along
  height_unit,                  // the axial test s <= 1
  side_point_s_times_axis,      // p = base + r n + s (top - base)
  side_point_radius_forgotten,  // p = base + n + s u
  side_point_minus_rn,          // p = base - r n + s u: the point on the other side of the axis
  side_point_from_top,          // p = top + r n + s u
  side_point_s_without_t,       // p = base + r n + f_along u
  side_front_face_reversed,     // front_face = !(d.n < 0) on the side
  cap_test_uses_d,              // the cap's radial test with f_across + t d
  cap_test_f_not_projected,     // the cap's radial test with f + t d_across
  // Precision: right on paper, wrong in double for some inputs only.
  circle_about_base,            // Ray{base + f_across, d_across}, Sphere{base, r}
  no_rim_allowance,             // s in [0, h] and |across|^2 <= r^2 exactly
  side_normal_not_reprojected,  // the 2D normal as it comes, with what rounding left along u
};

inline HitResult model(const Ray& ray, const Cylinder& c, const Interval& interval, Slip slip) {
  const real r = c.radius;
  if (!(r > 0) || !std::isfinite(r) || !is_finite(c.base) || !is_finite(c.top) ||
      !is_finite(ray.origin) || !is_finite(ray.direction))
    return std::nullopt;
  const vec3 d = slip == Slip::direction_normalized ? glm::normalize(ray.direction) : ray.direction;
  if (!is_finite(d) || !(glm::dot(d, d) > 0)) return std::nullopt;
  const vec3 axis = c.top - c.base;
  vec3 u;
  real height;
  if (slip == Slip::axis_assumed_z) {
    u = vec3(0, 0, 1);
    height = axis.z;
  } else if (slip == Slip::axis_not_normalized) {
    u = axis;
    height = glm::length(axis);
  } else if (slip == Slip::axis_not_normalized_h_dot) {
    u = axis;
    height = glm::dot(axis, axis);
  } else if (slip == Slip::height_squared) {
    height = glm::dot(axis, axis);
    u = axis / glm::length(axis);
  } else {
    height = glm::length(axis);
    u = axis / height;
  }
  if (!(height > 0) || !std::isfinite(height) || !is_finite(u)) return std::nullopt;
  if (slip == Slip::axis_reversed) u = -u;

  const vec3 f = slip == Slip::f_from_top   ? ray.origin - c.top
                 : slip == Slip::f_reversed ? c.base - ray.origin
                                            : ray.origin - c.base;
  const real f_along = glm::dot(slip == Slip::f_along_from_origin ? ray.origin : f, u),
             d_along = glm::dot(d, u);
  const vec3 f_across = f - (slip == Slip::f_across_uses_d_along ? d_along : f_along) * u,
             d_across = d - (slip == Slip::d_across_uses_f_along ? f_along : d_along) * u;
  const real s0 = slip == Slip::axial_sign_reversed ? -f_along : f_along;
  const auto along = [&](real t) {
    return slip == Slip::along_t_sign ? s0 - t * d_along : s0 + t * d_along;
  };
  const real top_end = slip == Slip::height_unit ? 1 : height;
  const bool rim = slip != Slip::no_rim_allowance;
  const auto on_side = [&](real t) {
    if (slip == Slip::infinite_side) return true;
    const real s = along(t);
    const real slack =
        rim ? k_rim_ulps * k_eps * (std::abs(f_along) + std::abs(t * d_along) + height) : 0;
    return s >= -slack && s <= top_end + slack;
  };

  HitResult best;
  Interval window = interval;
  const auto keep = [&](const Hit& hit) {
    best = hit;
    window = window.up_to(hit.t);
  };

  // The side: the 2D ray g + t e (e = d_across) against the circle of radius R about 0.
  const vec3 g = slip == Slip::circle_about_base ? (c.base + f_across) - c.base
                 : slip == Slip::f_not_projected ? f
                                                 : f_across;
  const vec3 e = slip == Slip::d_not_projected ? d : d_across;
  const real big_r = slip == Slip::side_radius_squared ? r * r : r;
  const real a = glm::dot(e, e);
  if (a > 0) {
    const real b = glm::dot(g, e);
    const real l = glm::length(g - (b / a) * e);
    const real discriminant = a * ((big_r - l) * (big_r + l));
    if (discriminant >= 0) {
      const real q = -(b + std::copysign(std::sqrt(discriminant), b));
      real t1 = q / a, t2 = q != 0 ? (glm::dot(g, g) - big_r * big_r) / q : t1;
      if (t1 > t2) std::swap(t1, t2);
      const auto side_hit = [&](real t, bool entering) {
        const vec3 n2 = glm::normalize(g + t * e);
        const vec3 n = slip == Slip::side_normal_not_reprojected
                           ? n2
                           : glm::normalize(n2 - glm::dot(n2, u) * u);
        const vec3 point = slip == Slip::side_point_s_times_axis
                               ? c.base + r * n + along(t) * (c.top - c.base)
                           : slip == Slip::side_point_radius_forgotten ? c.base + n + along(t) * u
                           : slip == Slip::side_point_minus_rn    ? c.base - r * n + along(t) * u
                           : slip == Slip::side_point_from_top    ? c.top + r * n + along(t) * u
                           : slip == Slip::side_point_s_without_t ? c.base + r * n + s0 * u
                                                                  : c.base + r * n + along(t) * u;
        Hit hit{t, point, n, slip == Slip::side_front_face_reversed ? !entering : entering};
        if (slip == Slip::side_normal_with_axial_part) hit.normal = glm::normalize(point - c.base);
        if (slip == Slip::side_normal_inward) hit.normal = -n;
        if (slip == Slip::side_normal_unnormalized) hit.normal = g + t * e;
        if (slip == Slip::front_face_always_true) hit.front_face = true;
        return hit;
      };
      // Chapter 02's answer: the first root the interval contains (the near one first, the far
      // one first for that slip); then, if it fails the axial test, a root beyond it.
      const real first = slip == Slip::far_root_first ? t2 : t1;
      const real second = slip == Slip::far_root_first ? t1 : t2;
      std::optional<real> near;
      if (window.contains(first))
        near = first;
      else if (window.contains(second))
        near = second;
      if (near) {
        if (on_side(*near)) {
          keep(side_hit(*near, *near == t1));
        } else if (slip != Slip::no_far_root && *near == t1 && t2 > t1 && window.contains(t2)) {
          if (on_side(t2) || slip == Slip::far_root_unchecked) keep(side_hit(t2, false));
        }
      }
    }
  }

  // The caps: planes through base and top, each a disc of radius r.
  const bool caps = (c.capped || slip == Slip::open_tube_capped) && slip != Slip::caps_forgotten &&
                    !(slip == Slip::caps_only_when_side_misses && best);
  if (caps) {
    vec3 base_normal = -u, top_normal = u;
    if (slip == Slip::cap_normals_inward) base_normal = u, top_normal = -u;
    if (slip == Slip::base_cap_normal_up) base_normal = u;
    if (slip == Slip::top_cap_normal_down) top_normal = -u;
    for (const auto& [centre, normal] :
         {std::pair{c.base, base_normal}, std::pair{c.top, top_normal}}) {
      if (slip == Slip::top_cap_only && centre == c.base) continue;
      if (slip == Slip::base_cap_only && centre == c.top) continue;
      const real denominator = glm::dot(normal, d);
      if (denominator == 0) continue;
      const real t = glm::dot(centre - ray.origin, normal) / denominator;
      const Interval& search = slip == Slip::caps_not_narrowed ? interval : window;
      if (!search.contains(t)) continue;
      const vec3 from_axis = slip == Slip::cap_distance_from_base     ? ray.origin + t * d - c.base
                             : slip == Slip::cap_test_uses_d          ? f_across + t * d
                             : slip == Slip::cap_test_f_not_projected ? f + t * d_across
                                                                      : f_across + t * d_across;
      const real limit = slip == Slip::cap_radius_not_squared ? r : r * r;
      const real slack = rim ? k_rim_ulps * k_eps * r *
                                   (glm::length(f_across) + std::abs(t) * glm::length(d_across) + r)
                             : 0;
      if (glm::dot(from_axis, from_axis) <= limit + slack || slip == Slip::cap_disc_unbounded)
        keep(Hit{t, ray.origin + t * d, glm::normalize(normal), denominator < 0});
    }
  }
  if (best && (!std::isfinite(best->t) || !is_finite(best->normal))) return std::nullopt;
  return best;
}

// The right answer of a regular case.
inline HitResult expected_hit(const Ray& ray, const Cylinder& c, const Interval& interval) {
  return model(ray, c, interval, Slip::none);
}

// --- The hints, in the page's notation ------------------------------------------------------
struct Hinted {
  Slip slip;
  std::string hint;
};

#define RT_CH07_PAGE "docs/07_more_primitives.md"
inline const std::vector<Hinted>& slips() {
  static const std::vector<Hinted> all = {
      {Slip::caps_forgotten,
       "hint: your answer is what the open tube gives: with capped = true the two discs at the "
       "ends are part of the cylinder: intersect their planes too (plane_through(base, -u), "
       "plane_through(top, u)) and keep a hit within r of the axis; see " RT_CH07_PAGE
       "#the-caps-are-chapter-03s-planes"},
      {Slip::caps_only_when_side_misses,
       "hint: you returned the far wall behind the cap: your caps are tested only when the side "
       "misses. With capped = true test both caps also when the side is hit, and keep the "
       "nearest hit (search each cap up to it, interval.up_to(t)); see " RT_CH07_PAGE
       "#the-caps-are-chapter-03s-planes"},
      {Slip::caps_not_narrowed,
       "hint: your t is a cap's hit behind a nearer one: each hit you find replaces the last. "
       "Search each cap only up to the nearest hit so far (window = interval.up_to(t)), so that "
       "the nearest of side and caps is kept; see " RT_CH07_PAGE
       "#the-caps-are-chapter-03s-planes"},
      {Slip::infinite_side,
       "hint: your answer is what the infinite cylinder gives: a root of the side's quadratic "
       "counts only where 0 <= s(t) = f_along + t d_along <= h, between the two ends; "
       "see " RT_CH07_PAGE "#the-axial-test-and-the-far-root"},
      {Slip::no_far_root,
       "hint: a miss where the side's near root is beyond an end: through that end (open, or "
       "its cap's plane) the ray may still meet the far wall, so try the far root (an interval "
       "open at t_near) and apply the axial test to it; see " RT_CH07_PAGE
       "#the-axial-test-and-the-far-root"},
      {Slip::far_root_first,
       "hint: your t is the side's far root: take the NEAR root t1 when it passes the axial "
       "test, the far one t2 only when it does not; see " RT_CH07_PAGE
       "#the-axial-test-and-the-far-root"},
      {Slip::axial_sign_reversed,
       "hint: your answer is what s(t) = -f_along + t d_along gives: the height along the axis "
       "is s(t) = f_along + t d_along with f = o - base and f_along = f.u (from base towards "
       "top); the reversed sign moves the ends and the point; see " RT_CH07_PAGE
       "#along-the-axis-and-across-it"},
      {Slip::axis_assumed_z,
       "hint: your answer is what the axis u = (0, 0, 1) gives: the axis is top - base, any "
       "direction: do not assume it is z (u = (top - base) / h); see " RT_CH07_PAGE
       "#exercise-the-finite-cylinder"},
      {Slip::side_radius_squared,
       "hint: your side lies at r^2 from the axis, not at r: the side is |f_across + t "
       "d_across| = r, chapter 02's Sphere{0, r}, whose c = f_across.f_across - r^2 squares r "
       "once (r = 1 hides it); see " RT_CH07_PAGE
       "#the-side-is-chapter-02s-sphere-seen-along-the-axis"},
      {Slip::cap_radius_not_squared,
       "hint: your cap accepts |from_axis|^2 <= r: compare the squared distance with r^2 (or the "
       "distance with r); r = 1 hides it; see " RT_CH07_PAGE "#the-caps-are-chapter-03s-planes"},
      {Slip::direction_normalized,
       "hint: your t is measured along the normalized direction: t counts lengths of d as given "
       "(the hit is o + t d), so do not normalize d; see " RT_CH07_PAGE
       "#along-the-axis-and-across-it"},
      {Slip::side_normal_with_axial_part,
       "hint: your side normal is normalize(p - base), which leans along the axis: on the side "
       "the normal is perpendicular to the axis, n = normalize(f_across + t d_across) (p - base "
       "without its part along u); see " RT_CH07_PAGE
       "#the-side-is-chapter-02s-sphere-seen-along-the-axis"},
      {Slip::side_normal_inward,
       "hint: your side normal points towards the axis: it points away from it, outward, also "
       "where the ray leaves (front_face = false says that); see " RT_CH07_PAGE "#the-contract"},
      {Slip::cap_normals_inward,
       "hint: a cap's normal points out of the cylinder: -u at the base, +u at the top (u = (top "
       "- base) / h); yours point inward; see " RT_CH07_PAGE "#the-caps-are-chapter-03s-planes"},
      {Slip::base_cap_normal_up,
       "hint: your base cap's normal is +u, the top's: outward at the base is -u, "
       "plane_through(base, -u); see " RT_CH07_PAGE "#the-caps-are-chapter-03s-planes"},
      {Slip::front_face_always_true,
       "hint: your front_face is true where the ray leaves: it is true only where the ray "
       "arrives from outside (d.n < 0); from inside, or at the far wall of an open tube, it is "
       "false and the normal still points outward; see " RT_CH07_PAGE "#the-contract"},
      {Slip::open_tube_capped,
       "hint: your open tube has caps: with capped = false the ends are open, and only the side "
       "can be hit (through an end, from inside); see " RT_CH07_PAGE
       "#exercise-the-finite-cylinder"},
      {Slip::cap_disc_unbounded,
       "hint: your cap is the whole plane: a hit on a cap's plane counts only within r of the "
       "axis, |f_across + t d_across|^2 <= r^2; see " RT_CH07_PAGE
       "#the-caps-are-chapter-03s-planes"},
      {Slip::cap_distance_from_base,
       "hint: your caps measure the distance from base, |p - base|: measure it from the axis, "
       "|f_across + t d_across| (at the top cap |p - top|), else the top cap is lost when h > r; "
       "see " RT_CH07_PAGE "#the-caps-are-chapter-03s-planes"},
      {Slip::top_cap_only,
       "hint: your base has no cap: with capped = true both ends are discs, the plane through "
       "base with normal -u and the one through top with +u; see " RT_CH07_PAGE
       "#the-caps-are-chapter-03s-planes"},
      {Slip::base_cap_only,
       "hint: your top has no cap: with capped = true both ends are discs, the plane through "
       "base with normal -u and the one through top with +u; see " RT_CH07_PAGE
       "#the-caps-are-chapter-03s-planes"},
      {Slip::top_cap_normal_down,
       "hint: your top cap's normal is -u, the base's: outward at the top is +u, "
       "plane_through(top, u); see " RT_CH07_PAGE "#the-caps-are-chapter-03s-planes"},
      {Slip::f_not_projected,
       "hint: your answer is what Ray{f, d_across} gives: the 2D ray's origin is f_across = f - "
       "(f.u) u, f projected across the axis like d; see " RT_CH07_PAGE
       "#the-side-is-chapter-02s-sphere-seen-along-the-axis"},
      {Slip::d_not_projected,
       "hint: your answer is what Ray{f_across, d} gives: the 2D ray's direction is d_across = d - "
       "(d.u) u, d projected across the axis like f; see " RT_CH07_PAGE
       "#the-side-is-chapter-02s-sphere-seen-along-the-axis"},
      {Slip::far_root_unchecked,
       "hint: your t is a far root beyond an end: apply the axial test 0 <= s(t) <= h to the "
       "far root too, not only to the near one; see " RT_CH07_PAGE
       "#the-axial-test-and-the-far-root"},
      {Slip::side_normal_unnormalized,
       "hint: your side normal is f_across + t d_across, r long: the normal must have unit "
       "length, n = normalize(f_across + t d_across) (r = 1 hides it); see " RT_CH07_PAGE
       "#the-side-is-chapter-02s-sphere-seen-along-the-axis"},
      {Slip::axis_not_normalized,
       "hint: your answer is what u = top - base gives: the split along and across the axis "
       "needs a unit u = (top - base) / h (h = 1 hides it); see " RT_CH07_PAGE
       "#along-the-axis-and-across-it"},
      {Slip::height_squared,
       "hint: your answer is what h = |top - base|^2 gives: the axial test is 0 <= s(t) <= h "
       "with the height h = |top - base| itself; see " RT_CH07_PAGE
       "#the-axial-test-and-the-far-root"},
      {Slip::axis_reversed,
       "hint: your answer is what the axis u = (base - top) / h gives: u points from base to "
       "top, u = (top - base) / h, so that s(t) = f_along + t d_along runs from 0 at base to h "
       "at top (with u reversed the side is searched at -h <= s <= 0, behind base); "
       "see " RT_CH07_PAGE "#along-the-axis-and-across-it"},
      {Slip::axis_not_normalized_h_dot,
       "hint: your answer is what u = top - base (not divided by h) gives: the split along and "
       "across the axis needs a unit u = (top - base) / h; then h = (top - base).u; "
       "see " RT_CH07_PAGE "#along-the-axis-and-across-it"},
      {Slip::f_from_top,
       "hint: your answer is what f = o - top gives: the split is about base, f = o - base, so "
       "that s(t) is the height above base and the side is 0 <= s(t) <= h; see " RT_CH07_PAGE
       "#along-the-axis-and-across-it"},
      {Slip::f_reversed,
       "hint: your answer is what f = base - o gives: f = o - base, from base to the ray's "
       "origin (r(t) - base = f + t d); see " RT_CH07_PAGE "#along-the-axis-and-across-it"},
      {Slip::f_along_from_origin,
       "hint: your answer is what f_along = o.u gives: f_along = f.u with f = o - base, the "
       "height of the origin above base (and f_across = f - f_along u); see " RT_CH07_PAGE
       "#along-the-axis-and-across-it"},
      {Slip::f_across_uses_d_along,
       "hint: your answer is what f_across = f - d_along u gives: f_across = f - f_along u, f "
       "without its own part along u (f_across.u = 0); see " RT_CH07_PAGE
       "#along-the-axis-and-across-it"},
      {Slip::d_across_uses_f_along,
       "hint: your answer is what d_across = d - f_along u gives: d_across = d - d_along u, d "
       "without its own part along u (d_across.u = 0); see " RT_CH07_PAGE
       "#along-the-axis-and-across-it"},
      {Slip::along_t_sign,
       "hint: your answer is what s(t) = f_along - t d_along gives: the height at t is s(t) = "
       "f_along + t d_along (r(t) - base = (f_along + t d_along) u + ...); see " RT_CH07_PAGE
       "#along-the-axis-and-across-it"},
      {Slip::height_unit,
       "hint: your side ends at s = 1: the axial test is 0 <= s(t) <= h with the height h = "
       "|top - base| (here not 1); see " RT_CH07_PAGE "#the-axial-test-and-the-far-root"},
      {Slip::side_point_s_times_axis,
       "hint: only your point is wrong, and it is what base + r n + s(t) (top - base) gives: "
       "s(t) is a length along the unit u, so the point is base + r n + s(t) u; see " RT_CH07_PAGE
       "#the-side-is-chapter-02s-sphere-seen-along-the-axis"},
      {Slip::side_point_radius_forgotten,
       "hint: only your point is wrong, and it is what base + n + s(t) u gives: the unit n "
       "needs the radius, base + r n + s(t) u; see " RT_CH07_PAGE
       "#the-side-is-chapter-02s-sphere-seen-along-the-axis"},
      {Slip::side_point_minus_rn,
       "hint: only your point is wrong, and it is what base - r n + s(t) u gives: the point on "
       "the other side of the axis; n points outward, towards the hit, so p = base + r n + s(t) "
       "u; see " RT_CH07_PAGE "#the-side-is-chapter-02s-sphere-seen-along-the-axis"},
      {Slip::side_point_from_top,
       "hint: only your point is wrong, and it is what top + r n + s(t) u gives: s(t) is the "
       "height above base, so the point is base + r n + s(t) u; see " RT_CH07_PAGE
       "#the-side-is-chapter-02s-sphere-seen-along-the-axis"},
      {Slip::side_point_s_without_t,
       "hint: only your point is wrong, and it is what base + r n + f_along u gives: the height "
       "at the hit is s(t) = f_along + t d_along, not the origin's f_along; see " RT_CH07_PAGE
       "#the-side-is-chapter-02s-sphere-seen-along-the-axis"},
      {Slip::side_front_face_reversed,
       "hint: your front_face on the side is reversed: it is true where the ray arrives from "
       "outside, d.n < 0 (chapter 02's front_face as it comes), false where it leaves; "
       "see " RT_CH07_PAGE "#the-contract"},
      {Slip::cap_test_uses_d,
       "hint: your answer is what the cap test |f_across + t d|^2 <= r^2 gives: the point's "
       "offset from the axis is f_across + t d_across, with d projected like f; see " RT_CH07_PAGE
       "#the-caps-are-chapter-03s-planes"},
      {Slip::cap_test_f_not_projected,
       "hint: your answer is what the cap test |f + t d_across|^2 <= r^2 gives: the point's "
       "offset from the axis is f_across + t d_across, with f projected like d; see " RT_CH07_PAGE
       "#the-caps-are-chapter-03s-planes"},
      {Slip::circle_about_base,
       "hint: your answer is what the circle solved about the base gives: solve the circle about "
       "0 with origin f_across, Ray{f_across, d_across} and Sphere{0, r}: base + f_across rounds "
       "f_across to the spacing of the base's coordinates (1.5e-8 at 1e8), more than a thin "
       "tube's radius; see " RT_CH07_PAGE "#the-side-is-chapter-02s-sphere-seen-along-the-axis"},
      {Slip::no_rim_allowance,
       "hint: your answer is what exact end tests give: at the rim the side's axial test and the "
       "cap's radial test both round, and a ray can slip between them; allow k_rim_ulps in both "
       "(slack = 8 eps (|f_along| + |t d_along| + h) and 8 eps r (|f_across| + |t| |d_across| + "
       "r)); see " RT_CH07_PAGE "#the-rim-k_rim_ulps"},
      {Slip::side_normal_not_reprojected,
       "hint: your side normal is chapter 02's as it comes: take what rounding left along the "
       "axis out of it, n - (n.u) u, then normalize; see " RT_CH07_PAGE
       "#the-side-is-chapter-02s-sphere-seen-along-the-axis"},
  };
  return all;
}

inline const std::string& hint_of(Slip slip) {
  for (const Hinted& h : slips())
    if (h.slip == slip) return h.hint;
  static const std::string none;
  return none;
}

// --- Showing a case --------------------------------------------------------------------------

inline std::string show(const Cylinder& c) {
  return std::string(c.capped ? "capped" : "open") + " cylinder " + str(c.base) + " to " +
         str(c.top) + " r " + num(c.radius);
}

inline std::string show(const Ray& ray, const Cylinder& c, const Interval& interval) {
  return "ray " + str(ray.origin) + " + t " + str(ray.direction) + ", " + show(c) + ", interval " +
         show(interval);
}

// --- Diagnosis -------------------------------------------------------------------------------
// Does `model_answer` explain `got`, which differs from `expected` in output `o`? Close to got
// by much less than got is from the right answer (or both a miss), within k_explains of that
// error or 8 ulps (the model's operations may round differently from the code's).
constexpr real k_explains = 1e-3;
// Those 8 ulps: a model's few operations, in another order, round by a few ulps of the output.
constexpr real k_explains_rounding = 8 * k_eps;
inline bool same_t(const HitResult& m, const HitResult& got, const HitResult& expected) {
  const real error = expected ? std::abs(got->t - expected->t) : std::abs(got->t);
  return std::abs(m->t - got->t) <=
         std::max(k_explains * error, k_explains_rounding * std::abs(got->t));
}
inline bool reproduces(const HitResult& m, const HitResult& got, const HitResult& expected,
                       Output o) {
  if (m.has_value() != got.has_value()) return false;
  if (!got) return true;
  if (!same_t(m, got, expected)) return false;
  switch (o) {
    case Output::hit_or_miss:
    case Output::t:
      return true;
    case Output::point: {
      const real error = expected ? glm::length(got->point - expected->point) : 0;
      return glm::length(m->point - got->point) <=
             std::max(k_explains * error, k_explains_rounding * glm::length(got->point));
    }
    case Output::normal: {
      const real error = expected ? glm::length(got->normal - expected->normal) : 0;
      return glm::length(m->normal - got->normal) <=
             std::max(k_explains * error, k_explains_rounding);
    }
    case Output::front_face:
      return m->front_face == got->front_face;
  }
  return true;
}

// Fixed general scenes (tilted axes, radii 0.6 to 2.5, directions not unit, not head-on): a
// model must also give what the code under test gives on all of them before it names the
// mistake. Two mistakes that agree on a failing case (both return the far wall behind a cap,
// say) seldom agree on all of these.
struct Probe {
  Ray ray;
  Cylinder cylinder;
  Interval interval;
};

// A tilted cylinder (not along an axis, not at the origin) and unit vectors across it.
struct Tilted {
  Cylinder cylinder;
  vec3 u, across,
      across2;  // the unit axis, and two unit vectors perpendicular to it and each other
  real height;
};
inline Tilted tilted(real radius, bool capped = true) {
  const Cylinder c{{0.2, -0.1, 0.05}, {0.5, 0.3, 2.25}, radius, capped};
  const vec3 axis = c.top - c.base;
  const vec3 u = glm::normalize(axis);
  const vec3 across = glm::normalize(glm::cross(u, vec3(1, 0, 0)));
  return {c, u, across, glm::cross(u, across), glm::length(axis)};
}

inline const std::vector<Probe>& probes() {
  static const std::vector<Probe> all = [] {
    std::vector<Probe> p;
    const Interval front = Interval::in_front();
    const Tilted t = tilted(0.8), open = tilted(0.8, false);
    const Cylinder& c = t.cylinder;
    const vec3 mid = c.base + 0.45 * t.height * t.u;
    // The side from outside, obliquely.
    {
      const vec3 o = mid + 3.1 * t.across + 0.7 * t.across2 + 0.2 * t.u;
      p.push_back({{o, 0.7 * (mid + 0.1 * t.u - o)}, c, front});
    }
    // The side from an origin near the base's height, almost across the axis: f is nearly
    // f_across (an unprojected f is nearly right), f_along is small but not 0.
    {
      const vec3 o = c.base + 0.1 * t.height * t.u + 2.9 * t.across + 0.4 * t.across2;
      p.push_back({{o, -1.2 * t.across + 0.01 * t.u}, c, front});
    }
    // Along the axis onto the top cap and onto the base cap, off the axis.
    p.push_back({{c.top + 0.5 * c.radius * t.across + 1.3 * t.u, -1.7 * t.u}, c, front});
    p.push_back({{c.base - 0.3 * c.radius * t.across2 - 0.9 * t.u, 0.6 * t.u}, c, front});
    // In through the top cap, out through the side.
    {
      const vec3 on_cap = c.top + 0.5 * c.radius * t.across;
      const vec3 d = c.base + 0.7 * t.height * t.u - c.radius * t.across - on_cap;
      p.push_back({{on_cap - 0.6 * d, d}, c, front});
    }
    // From inside to the side, and to the top cap.
    p.push_back({{mid + 0.3 * c.radius * t.across, 1.3 * t.across2 + 0.2 * t.u}, c, front});
    p.push_back({{c.base + 0.8 * t.height * t.u, 0.9 * t.u + 0.1 * t.across}, c, front});
    // Into the open tube through its top end: the far wall from inside.
    {
      const vec3 far_wall = open.cylinder.base + 0.6 * open.height * open.u + 0.8 * open.across;
      const vec3 o = open.cylinder.top - 1.6 * open.across + 0.9 * open.u;
      p.push_back({{o, 1.25 * (far_wall - o)}, open.cylinder, front});
    }
    // Slanted in through the top cap and out through the base cap, never near the side: a cap
    // test at the wrong point misses both, caps searched only when the side misses do not.
    {
      const vec3 on_top = c.top + 0.4 * c.radius * t.across;
      const vec3 d = c.base - 0.4 * c.radius * t.across - on_top;
      p.push_back({{on_top - 0.5 * d, d}, c, front});
    }
    // Along the axis of the open tube: nothing.
    p.push_back({{open.cylinder.top + 0.3 * open.across + 0.5 * open.u, -0.8 * open.u},
                 open.cylinder,
                 front});
    // Across the infinite cylinder above the top, rising a little (not parallel to the caps'
    // planes, where t = (d - n.o) / (n.d) would be rounding over rounding): a miss.
    p.push_back({{c.top + 0.4 * t.u + 3.0 * t.across, -1.1 * t.across + 0.02 * t.u}, c, front});
    // Along the axis just inside and just outside the rim of caps of radius 2.5 and 0.6.
    for (const real radius : {2.5, 0.6}) {
      const Tilted w = tilted(radius);
      for (const real at : {0.97, 1.03})
        p.push_back(
            {{w.cylinder.top + at * radius * w.across + 1.3 * w.u, -1.7 * w.u}, w.cylinder, front});
    }
    // In through the base cap, out through the side: the base's cap forgotten gives the far
    // wall, caps searched over the whole interval do not.
    {
      const vec3 on_cap = c.base - 0.4 * c.radius * t.across2;
      const vec3 d = c.base + 0.6 * t.height * t.u + c.radius * t.across2 - on_cap;
      p.push_back({{on_cap - 0.7 * d, d}, c, front});
    }
    // From inside, near the base, down onto the base cap: f_along is small there, so a cap
    // test that forgets to project f still keeps it, while the caps forgotten miss.
    p.push_back(
        {{c.base + 0.1 * t.height * t.u + 0.2 * c.radius * t.across, -0.8 * t.u + 0.05 * t.across2},
         c,
         front});
    // Along the axis onto the top cap of a cylinder wider than tall (r 2.5, h 2.24), near the
    // axis: |p - base| < r there, so a cap test measured from base keeps the top cap.
    {
      const Tilted w = tilted(2.5);
      p.push_back(
          {{w.cylinder.top + 0.3 * 2.5 * w.across + 1.3 * w.u, -1.7 * w.u}, w.cylinder, front});
    }
    // Across the infinite cylinder far above the top (s about 3 h, beyond h^2 too): a miss.
    p.push_back({{c.top + 4.5 * t.u + 3.0 * t.across, -1.1 * t.across + 0.02 * t.u}, c, front});
    // A cylinder along x, and the far side only (an interval that starts past the near one).
    p.push_back({{{2, 0.3, 5}, {0.1, 0, -2}}, {{0, 0, 0}, {4, 0, 0}, 1.1, true}, front});
    p.push_back({{mid + 3.1 * t.across, -1.5 * t.across}, c, Interval::open(2.5, 10)});
    return p;
  }();
  return all;
}

// The probes are well-conditioned: any careful order of operations gives t and n to some
// 1e-15, and every slip above except the precision ones changes some probe by far more.
constexpr real k_probe_agreement = 1e-9;
inline bool agrees(const HitResult& a, const HitResult& b) {
  if (a.has_value() != b.has_value()) return false;
  return !a || (std::abs(a->t - b->t) <= k_probe_agreement * std::abs(b->t) &&
                glm::length(a->normal - b->normal) <= k_probe_agreement &&
                a->front_face == b->front_face);
}

// The hint for a wrong answer in output `o`: the first typical mistake that reproduces it on
// this case and agrees with the code under test on the probes; else `otherwise`.
inline std::string diagnose(const Ray& ray, const Cylinder& c, const Interval& interval,
                            const HitResult& got, const HitResult& expected, Output o,
                            const std::string& otherwise) {
  std::vector<HitResult> yours;
  for (const Probe& p : probes()) yours.push_back(intersect(p.ray, p.cylinder, p.interval));
  std::vector<rt::test::Mistake<HitResult>> mistakes;
  for (const Hinted& h : slips()) {
    bool on_probes = true;
    for (std::size_t i = 0; i < probes().size() && on_probes; ++i)
      on_probes = agrees(model(probes()[i].ray, probes()[i].cylinder, probes()[i].interval, h.slip),
                         yours[i]);
    if (on_probes)
      mistakes.push_back(
          {"", [&ray, &c, &interval, slip = h.slip] { return model(ray, c, interval, slip); },
           h.hint});
  }
  return rt::test::diagnose<HitResult>(
      [&](const HitResult& m) { return reproduces(m, got, expected, o); }, mistakes, otherwise);
}

// The fallback hint with what localise() found first: "hint: <facts>. <the rule>".
template <typename Facts>
std::string localised(const std::string& otherwise, const Facts& facts) {
  const std::string found = facts();
  const std::string prefix = "hint: ";
  if (found.empty() || otherwise.rfind(prefix, 0) != 0) return otherwise;
  return prefix + found + ". " + otherwise.substr(prefix.size());
}

// --- One case examined -----------------------------------------------------------------------
// How close a regular case must come: t relative 1e-12 (these cases are well-conditioned, the
// page's formulas round to some 1e-15, room for another careful order of operations); the
// point 1e-12 of the sizes involved (|base| + |top - base| + r + |o|); the normal 1e-12.
constexpr real k_regular_tolerance = 1e-12;

// --- Where a wrong answer goes wrong, when no model explains it -------------------------------
// Facts about the answer, in the page's notation, so that the first hint localises the slip:
// which outputs are wrong and which right; where the ray is at the returned t (its distance
// from the axis |f_across + t d_across| and its height s(t)); which parts of the point are
// wrong (along the axis, across it); and which simple side hits on the same cylinder (across
// the axis at several heights, oblique up and down, the cylinder moved to base = 0) the code
// gets right. They state what the numbers show, never a fix they do not prove.

// Six significant digits: the facts a localisation states are read, not pasted back.
inline std::string about(real x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", x);
  return text;
}

// The cylinder's own frame, in plain double.
struct Frame {
  vec3 u;
  real h;
  vec3 a1, a2;  // unit vectors across the axis
};
inline Frame frame_of(const Cylinder& c) {
  const vec3 axis = c.top - c.base;
  const real h = glm::length(axis);
  const vec3 u = axis / h;
  const Basis b = orthonormal_basis(u);
  return {u, h, b.tangent, b.bitangent};
}

// Height along the axis and distance from it of a point.
struct Place {
  real s, rho;
};
inline Place place_of(const vec3& p, const Cylinder& c, const Frame& w) {
  const vec3 q = p - c.base;
  const real s = glm::dot(q, w.u);
  return {s, glm::length(q - s * w.u)};
}

// A point is on a part of the cylinder (a cap's plane, the side) to this, relative to the
// sizes around it: far below what a slip moves it, far above rounding (some 1e-16 of them).
constexpr real k_place_tolerance = 1e-9;

// What the right hit is: "the side", "the base cap", "the top cap".
inline std::string kind_of(const Hit& hit, const Cylinder& c, const Frame& w) {
  const Place at = place_of(hit.point, c, w);
  const real near = k_place_tolerance * (w.h + c.radius);
  if (std::abs(at.s) <= near && at.rho <= c.radius + near) return "the base cap";
  if (std::abs(at.s - w.h) <= near && at.rho <= c.radius + near) return "the top cap";
  return "the side";
}

inline bool all_right(const HitResult& got, const HitResult& expected, real tolerance) {
  if (got.has_value() != expected.has_value()) return false;
  return !got || rt::test::wrong_outputs(*got, *expected, tolerance).empty();
}

// The simple side hits of cylinder c, and what the code under test answers on them.
inline std::string side_battery(const Cylinder& c, const Frame& w, real tolerance) {
  const Interval front = Interval::in_front();
  const real r = c.radius;
  const auto across_at = [&](const Cylinder& cyl, real k) {
    const vec3 o = cyl.base + k * w.h * w.u + 2.7 * r * w.a1 + 0.35 * r * w.a2;
    return Ray{o, -1.7 * r * w.a1};
  };
  const auto right = [&](const Ray& ray, const Cylinder& cyl) {
    return all_right(intersect(ray, cyl, front), model(ray, cyl, front, Slip::none), tolerance);
  };
  const real heights[] = {0.2, 0.4, 0.6, 0.8};
  bool level[4];
  int level_right = 0;
  for (int i = 0; i < 4; ++i) level_right += level[i] = right(across_at(c, heights[i]), c);
  const auto oblique = [&](real from, real to) {
    const vec3 o = c.base + from * w.h * w.u + 2.7 * r * w.a1 + 0.35 * r * w.a2;
    return Ray{o, 0.9 * (c.base + to * w.h * w.u - o)};
  };
  const bool up = right(oblique(0.25, 0.45), c), down = right(oblique(0.75, 0.55), c);
  if (level_right == 4 && up && down) return "";
  if (level_right == 4) {
    // Right again for the same cylinder 1 long (top - base = u)? Then top - base stood for u.
    const Cylinder unit_long{c.base, c.base + w.u, c.radius, c.capped};
    const vec3 o = c.base + 0.25 * w.u + 2.7 * r * w.a1 + 0.35 * r * w.a2;
    const bool unit_right = right(Ray{o, 0.9 * (c.base + 0.45 * w.u - o)}, unit_long);
    return std::string("rays across the axis (d.u = 0) hit the side right, ") +
           (up     ? "falling"
            : down ? "rising"
                   : "rising and falling") +
           " ones (d.u != 0) wrong: a term with d.u (d_along, d_across = d - d_along u, s(t) = "
           "f_along + t d_along)" +
           (unit_right ? ", and they are right for the same cylinder made 1 long (top = base + "
                         "u): top - base taken for the unit u"
                       : "");
  }
  if (level_right > 0) {
    std::string ok, bad;
    for (int i = 0; i < 4; ++i) {
      std::string& list = level[i] ? ok : bad;
      list += (list.empty() ? "" : ", ") + about(heights[i] * w.h);
    }
    return "rays across the axis (d.u = 0) hit the side right at s = " + ok +
           ", wrong at s = " + bad + " (h = " + about(w.h) + "): the side's extent, 0 <= s(t) <= h";
  }
  // Wrong at every height: is it right for the same cylinder and ray moved to base = 0?
  const Cylinder at_zero{vec3(0), c.top - c.base, c.radius, c.capped};
  const Ray ray = across_at(c, 0.5);
  if (right(Ray{ray.origin - c.base, ray.direction}, at_zero))
    return "even a ray across the axis (d.u = 0) at s = h / 2 is wrong, but right with the "
           "cylinder and ray moved to base = 0: a term with base (f = o - base, the point base "
           "+ r n + s(t) u)";
  // Or right for the same cylinder 1 long, where top - base is the unit u and h = 1?
  const Cylinder unit_long{c.base, c.base + w.u, c.radius, c.capped};
  const vec3 o1 = c.base + 0.5 * w.u + 2.7 * r * w.a1 + 0.35 * r * w.a2;
  if (right(Ray{o1, -1.7 * r * w.a1}, unit_long))
    return "even a ray across the axis (d.u = 0) at s = h / 2 is wrong (h = " + about(w.h) +
           "), but right for the same cylinder made 1 long (top = base + u): a length along "
           "the axis taken with top - base instead of the unit u (f.u, d.u, s(t) u), or h "
           "where 1 belongs, or 1 where h belongs";
  // Or the right roots negated, on the whole line: the 2D ray pointing the wrong way.
  const Interval line = Interval::open(-k_infinity, k_infinity);
  const HitResult yours = intersect(ray, c, line), t1 = model(ray, c, line, Slip::none);
  const HitResult t2 = t1 ? model(ray, c, Interval::open(t1->t, k_infinity), Slip::none) : t1;
  if (yours && t2 && std::abs(yours->t + t2->t) <= k_probe_agreement * t2->t)
    return "even a ray across the axis (d.u = 0) at s = h / 2 is wrong, and on the whole line "
           "(-inf, inf) your t is -t2 = " +
           about(yours->t) +
           ", the far root negated: your 2D ray runs the wrong way (a sign in "
           "f_across = f - f_along u or d_across = d - d_along u)";
  return "even a ray across the axis (d.u = 0) at s = h / 2 is wrong, also with base = 0: the "
         "2D ray (f_across, d_across), the circle's r, the axis u or the axial test";
}

inline std::string cap_battery(const Cylinder& c, const Frame& w, real tolerance) {
  if (!c.capped) return "";
  const Interval front = Interval::in_front();
  const real r = c.radius;
  const auto right = [&](const Ray& ray) {
    return all_right(intersect(ray, c, front), model(ray, c, front, Slip::none), tolerance);
  };
  const auto slanted = [&](const vec3& o, const vec3& aim) { return Ray{o, 0.8 * (aim - o)}; };
  const bool top_along = right({c.top + 0.45 * r * w.a1 + 1.3 * w.u, -1.7 * w.u});
  const bool base_along = right({c.base - 0.35 * r * w.a2 - 0.9 * w.u, 0.6 * w.u});
  const bool top_slanted =
      right(slanted(c.top + 1.1 * w.u + 0.9 * r * w.a2, c.top + 0.3 * r * w.a1));
  const bool base_slanted =
      right(slanted(c.base - 1.2 * w.u - 0.8 * r * w.a1, c.base + 0.25 * r * w.a2));
  if (top_along && base_along && top_slanted && base_slanted) return "";
  if (top_along && top_slanted) return "only the base cap's hits are wrong (the top cap's right)";
  if (base_along && base_slanted) return "only the top cap's hits are wrong (the base cap's right)";
  if (top_along && base_along)
    return "cap hits along the axis are right, slanted ones (d_across != 0) wrong";
  if (top_slanted && base_slanted)
    return "slanted cap hits are right, those along the axis (d_across = 0) wrong";
  return "every simple cap hit is wrong (along the axis and slanted, top and base)";
}

inline std::string localise(const Ray& ray, const Cylinder& c, const Interval& interval,
                            const HitResult& got, const HitResult& expected, real tolerance) {
  (void)interval;
  const vec3 axis = c.top - c.base;
  if (!(glm::length(axis) > 0) || !(c.radius > 0) || !is_finite(axis)) return "";
  const Frame w = frame_of(c);
  const real r = c.radius;
  const real size = glm::length(c.base) + w.h + r + glm::length(ray.origin);
  // Where the ray is at t, and on which part of the cylinder (to 1e-9 of the sizes: far
  // below what a slip moves it, far above rounding).
  const auto where = [&](real t) {
    const Place at = place_of(ray.origin + t * ray.direction, c, w);
    const real near = k_place_tolerance * size;
    std::string text = "|f_across + t d_across| = " + about(at.rho) + ", s(t) = " + about(at.s);
    if (std::abs(at.rho - r) <= near)
      text += at.s < -near ? ": on the infinite side below base (s < 0), a root that fails the "
                             "axial test 0 <= s(t) <= h"
              : at.s > w.h + near ? ": on the infinite side beyond top (s > h), a root that "
                                    "fails the axial test 0 <= s(t) <= h"
                                  : ": on the side";
    else if (std::abs(at.s) <= near)
      text += at.rho <= r ? ": on the base cap" : ": on the base's plane outside the disc";
    else if (std::abs(at.s - w.h) <= near)
      text += at.rho <= r ? ": on the top cap" : ": on the top's plane outside the disc";
    else
      text += ": on no part of the cylinder";
    return text;
  };
  const std::string sizes = "r = " + about(r) + ", h = " + about(w.h);
  std::vector<std::string> facts;
  const auto joined = [&] {
    std::string text;
    for (const std::string& f : facts) text += (text.empty() ? "" : "; ") + f;
    return text;
  };
  if (got && expected && rt::test::relative_distance(got->t, expected->t) <= tolerance) {
    facts.push_back(rt::test::which_wrong(*got, *expected, tolerance) + " on " +
                    kind_of(*expected, c, w));
    if (!(rt::test::relative_distance(got->point, expected->point) <= tolerance)) {
      const Place g = place_of(got->point, c, w), e = place_of(expected->point, c, w);
      const bool along_ok = std::abs(g.s - e.s) <= tolerance * size;
      const bool across_ok = std::abs(g.rho - e.rho) <= tolerance * size;
      const std::string height = "height along the axis " + about(g.s) + " (s(t) = " + about(e.s) +
                                 rt::test::looks_like(g.s, e.s, "; yours", {{"h", w.h}}) + ")";
      const std::string distance =
          "distance from the axis " + about(g.rho) + " (the hit's: " + about(e.rho) + ")";
      if (along_ok && across_ok)
        facts.push_back(
            "your point has the right height and distance from the axis but lies "
            "elsewhere around it");
      else if (along_ok)
        facts.push_back("your point has the right height but the " + distance);
      else if (across_ok)
        facts.push_back("your point has the right distance from the axis but the " + height +
                        (std::abs(std::abs(g.s - e.s) - w.h) <= tolerance * size
                             ? ", h away: measured from the other end"
                             : ""));
      else
        facts.push_back("your point has the " + height + " and the " + distance);
    } else if (!(glm::length(got->normal - expected->normal) <= tolerance)) {
      const real n_len = glm::length(got->normal), n_u = glm::dot(got->normal, w.u);
      if (!(std::abs(n_len - 1) <= tolerance))
        facts.push_back("your n is " + about(n_len) + " long, not 1 (" + sizes + ")");
      if (kind_of(*expected, c, w) == "the side" && !(std::abs(n_u) <= tolerance))
        facts.push_back("your n leans along the axis: n.u = " + about(n_u) + ", not 0");
      if (glm::length(got->normal + expected->normal) <= tolerance)
        facts.push_back(std::string("your n is the right one reversed") +
                        (expected->front_face ? ""
                                              : ": where the ray leaves (front_face false) n "
                                                "still points outward"));
    } else if (got->front_face != expected->front_face) {
      facts.push_back("d.n = " + about(glm::dot(ray.direction, expected->normal)) +
                      " with the outward n, so front_face is " +
                      (expected->front_face ? "true" : "false"));
    }
    return joined();
  }
  if (got && expected)
    facts.push_back("your t = " + num(got->t) + " puts the ray at " + where(got->t) +
                    "; the right hit is " + kind_of(*expected, c, w) + " (" + sizes + ")");
  else if (got)
    facts.push_back("a hit where the ray misses: your t = " + num(got->t) + " puts it at " +
                    where(got->t) + " (" + sizes + ")");
  else if (expected)
    facts.push_back("a miss where the ray hits " + kind_of(*expected, c, w) + " (" + sizes + ")");
  const std::string side = side_battery(c, w, tolerance), caps = cap_battery(c, w, tolerance);
  const bool cap_case = (expected && kind_of(*expected, c, w) != "the side") ||
                        (got && kind_of(*got, c, w) != "the side");
  if (side.empty() && caps.empty())
    facts.push_back(std::string("simple rays at this cylinder's side") +
                    (c.capped ? " and caps" : "") + " are right");
  if (!side.empty()) facts.push_back(side);
  if (!caps.empty() && (side.empty() || cap_case)) facts.push_back(caps);
  return joined();
}

struct Failure {
  real badness;
  std::string message;
};

struct Checked {
  bool t = true, point = true, normal = true, front_face = true;
};
inline constexpr Checked k_all{};

// The first output of `got` that is wrong, with what was asked, expected, returned, and the
// hint; nullopt when all the checked outputs are right.
inline std::optional<Failure> examine(const Ray& ray, const Cylinder& c, const Interval& interval,
                                      const HitResult& got, const HitResult& expected,
                                      const std::string& otherwise, Checked checked = k_all) {
  const real size =
      glm::length(c.base) + glm::length(c.top - c.base) + c.radius + glm::length(ray.origin);
  std::optional<Output> wrong;
  real badness = 0;
  if (got.has_value() != expected.has_value()) {
    wrong = Output::hit_or_miss;
    badness = k_infinity;
  } else if (got) {
    const real t_error = std::abs(got->t - expected->t) / std::abs(expected->t);
    const real point_error = glm::length(got->point - expected->point) / size;
    const real normal_error = glm::length(got->normal - expected->normal);
    const auto worst = [](real e) { return std::isnan(e) ? k_infinity : e; };
    if (checked.t && !(t_error <= k_regular_tolerance)) {
      wrong = Output::t;
      badness = worst(t_error);
    } else if (checked.point && !(point_error <= k_regular_tolerance)) {
      wrong = Output::point;
      badness = worst(point_error);
    } else if (checked.normal && !(normal_error <= k_regular_tolerance)) {
      wrong = Output::normal;
      badness = worst(normal_error);
    } else if (checked.front_face && got->front_face != expected->front_face) {
      wrong = Output::front_face;
      badness = 1;
    }
  }
  if (!wrong) return std::nullopt;
  std::ostringstream out;
  out << "wrong " << output_name(*wrong) << " for " << show(ray, c, interval) << "\n  expected "
      << show(expected, *wrong) << "\n  got      " << show(got, *wrong) << "\n"
      << diagnose(ray, c, interval, got, expected, *wrong, localised(otherwise, [&] {
                    return localise(ray, c, interval, got, expected, k_regular_tolerance);
                  }));
  return Failure{badness, out.str()};
}

}  // namespace rt::ch07_test
