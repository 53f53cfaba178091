#pragma once
// sphere_models.h: small models of rt::intersect(ray, sphere, interval) with one typical
// mistake each, and the diagnosis that compares a wrong answer with them.
//
// A model is the plain computation of docs/02_sphere.md in double, in one of two bases: the
// textbook formula (b = 2 f.d, D = b^2 - 4ac, (-b -+ sqrt(D)) / 2a) or the page's stable
// formula (half-b form b' = f.d, D' = a (r - |l|)(r + |l|), Press et al.'s q, exact c near the
// surface), and one slip on top. A student's code is one of the two with a slip; the models of
// both are tried, and the first one that reproduces the wrong answer names the mistake.
#include <cmath>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "02_sphere/sphere.h"
#include "02_sphere/sphere_cases.h"
#include "rt/exact.h"
#include "support/hit_outputs.h"
#include "support/rt_test.h"

namespace rt::ch02_test {

using rt::test::num;
using rt::test::Output;
using rt::test::output_name;
using rt::test::show;
using rt::test::str;

// --- The typical mistakes --------------------------------------------------------------------
// The probes are well-conditioned: any of the page's orders of operations gives t to some
// 1e-15, and every slip of t or front_face changes some probe by far more than k_probe_agreement.
constexpr real k_probe_agreement = 1e-9;
// How close a regular case must come. t: relative 1e-12 (the formula's rounding is some 1e-15
// for these well-conditioned cases, room for a careful different order of operations); the
// point 1e-12 of |c| + r + |o| (its coordinates' size); the normal 1e-12.
constexpr real k_regular_tolerance = 1e-12;
// The models' own early out (an origin outside the sphere moving away) is taken only clearly
// outside: f.f above r^2 by more than its rounding, so a model never misses where the page's
// code, rounding the other way, goes on to the roots.
constexpr real k_model_outside_margin = 1e-12;
// The floor of a relative comparison, so that 0 compares with 0.
constexpr real k_tiny_size = 1e-300;

enum class Slip {
  none,
  b_halved,             // b' = f.d / 2 (or b = f.d in the textbook form): the factor 2 lost
  b_doubled,            // b' = 2 f.d put into the half-b formulas: the factor 2 twice
  press_without_half,   // textbook form: q = -(b + sign(b) sqrt(D)) without its / 2
  f_reversed,           // f = c - o
  far_root_first,       // the larger root tried first
  negative_t,           // the near root taken when it is below the interval's start
  no_far_root,          // the far root never tried: a ray from inside misses
  strict_discriminant,  // D > 0 instead of D >= 0: a tangent ray misses
  a_is_one,             // a = 1 assumed: the direction taken as unit length
  d_normalized,         // the direction normalized first: t in units of |d| = 1
  normal_unnormalized,  // n = f + t d = p - c, r long
  normal_inward,        // n = c - p
  normal_unprojected,   // n = (p - c) / r with p = o + t d, as rounded
  interval_ignored,     // t > 0 instead of interval.contains(t)
  front_face_flipped,   // front_face true where the ray leaves
  // The interval's ends, each slip on its own: a closed end treated as open (for both roots,
  // or for the near one only), an open end as closed, the far end (max) not tested.
  open_ends,
  near_open_ends,
  closed_ends,
  max_ignored,             // t > min only
  max_ignored_min_end,     // min tested as interval says, max not at all
  front_face_always_true,  // front_face = true for the far root too
  // The stable form's own steps: the early out for spheres behind the origin, the clear-miss
  // test, l and D'.
  early_out_reversed,      // miss when b' < 0 (towards the centre) instead of b' > 0
  early_out_inside,        // the early out without "origin outside": from inside, a miss
  early_out_any_interval,  // the early out also for an interval that starts below 0
  clear_miss_r,            // |l|^2 > r instead of |l|^2 > r^2
  l_sign,                  // l = f + (f.d / d.d) d
  l_without_a,             // l = f - (f.d) d: the / d.d forgotten
  discriminant_without_a,  // D' = (r - |l|)(r + |l|), or b'^2 - c: the factor a lost
  discriminant_times_4,    // D' = 4 a (r - |l|)(r + |l|), or b'^2 - 4ac: the textbook D
  c_r_not_squared,         // c = f.f - r
  roots_unsorted,          // t1 = q / a, t2 = c / q as they come: for b' < 0 q / a is the far one
  vieta_inverted,          // the other root as q / c instead of c / q
  // One step of the root computation slipped (docs/02_sphere.md, "Solving it" and (a), (b)).
  clear_miss_tangent,       // |l|^2 >= r^2 as the clear miss: a tangent ray (|l| = r) misses
  l_ratio_inverted,         // l = f - (d.d / f.d) d
  l_squared_unsquared,      // |l| used as |l|^2: D' = a (r^2 - |l|)
  discriminant_square,      // D' = a (r - |l|)(r - |l|) = a (r - |l|)^2
  discriminant_over_a,      // D' = (r - |l|)(r + |l|) / a
  discriminant_negated,     // D' = a (|l|^2 - r^2), or a c - b'^2
  c_negated,                // c = r^2 - f.f
  q_negated,                // q = b' + sign(b') sqrt(D'): the minus of q lost
  sqrt_forgotten,           // sqrt(D') left out: q = -(b' + sign(b') D')
  denominator_2a,           // / 2a in the half-b form: t = q / 2a (or (-b' -+ sqrt(D')) / 2a)
  far_c_over_a,             // the other root as c / a (Vieta's product) instead of c / q
  far_c_sign,               // the other root as -c / q
  precedence_2a,            // (-b -+ sqrt(D)) / 2 * a: the / 2a written without brackets
  front_face_always_false,  // front_face = false for the near root too
  // One term of a line slipped: a sign, a wrong variable of the same type.
  c_plus_r_squared,  // c = f.f + r^2
  f_plus_centre,     // f = o + c
  b_from_f_f,        // b' = f.f
  a_from_f_d,        // a = f.d
  l_times_a,         // l = f - (f.d d.d) d: the ratio's / written *
  r_squared_is_r,    // r^2 written r wherever it enters (the early out, the clear miss and c)
};

// The slips of steps only the stable form has (the clear-miss test, l, Press's q): in the
// textbook basis their model would be the textbook formula itself.
inline bool stable_only(Slip slip) {
  return slip == Slip::clear_miss_r || slip == Slip::l_times_a || slip == Slip::l_sign ||
         slip == Slip::l_without_a || slip == Slip::roots_unsorted ||
         slip == Slip::vieta_inverted || slip == Slip::clear_miss_tangent ||
         slip == Slip::l_ratio_inverted || slip == Slip::l_squared_unsquared ||
         slip == Slip::discriminant_square || slip == Slip::far_c_over_a ||
         slip == Slip::far_c_sign;
}

// Which fixes of the page the basis has: all of them (stable) or none (textbook), or all but
// one (the hard cases' mistakes).
struct Basis {
  bool hearn_baker = true;  // D' = a (r - |l|)(r + |l|), else b'^2 - a c
  bool press = true;        // q = -(b' + sign(b') sqrt(D')), t = q / a and c / q
  bool exact_c = true;      // c by rt::power_of_point where |c| < f.f / 16
};
inline constexpr Basis k_stable{};
inline constexpr Basis k_textbook{false, false, false};

inline HitResult model(const Ray& ray, const Sphere& sphere, const Interval& interval, Slip slip,
                       Basis basis) {
  vec3 d = slip == Slip::d_normalized ? glm::normalize(ray.direction) : ray.direction;
  const vec3 f = slip == Slip::f_reversed      ? sphere.centre - ray.origin
                 : slip == Slip::f_plus_centre ? ray.origin + sphere.centre
                                               : ray.origin - sphere.centre;
  const real r = sphere.radius;
  if (!(r > 0) || !(glm::dot(d, d) > 0)) return std::nullopt;
  const real a = slip == Slip::a_is_one     ? 1
                 : slip == Slip::a_from_f_d ? glm::dot(f, d)
                                            : glm::dot(d, d);
  real b = slip == Slip::b_from_f_f ? glm::dot(f, f) : glm::dot(f, d);  // the half-b form's b'
  if (slip == Slip::b_halved) b /= 2;
  if (slip == Slip::b_doubled) b *= 2;
  const real f_squared = glm::dot(f, f);
  // r^2 as the slip writes it (r for r_squared_is_r).
  const real r2 = slip == Slip::r_squared_is_r ? r : r * r;
  const bool outside = f_squared > (1 + k_model_outside_margin) * r2;
  // The page's early out (an origin outside moving away from the centre: both roots negative),
  // which the stable form has: a slip of c or q changes the answers only where it is not taken.
  const bool early_out_slip = slip == Slip::early_out_reversed || slip == Slip::early_out_inside ||
                              slip == Slip::early_out_any_interval;
  if (basis.hearn_baker && !early_out_slip && b > 0 && interval.min >= 0 && outside)
    return std::nullopt;
  if (slip == Slip::early_out_reversed && b < 0 && interval.min >= 0 && outside)
    return std::nullopt;
  if (slip == Slip::early_out_inside && b > 0 && interval.min >= 0) return std::nullopt;
  if (slip == Slip::early_out_any_interval && b > 0 && outside) return std::nullopt;
  real c = f_squared - (slip == Slip::c_r_not_squared ? r : r2);
  if (slip == Slip::c_negated) c = -c;
  if (slip == Slip::c_plus_r_squared) c = f_squared + r * r;
  if (basis.exact_c && !(std::abs(c) > f_squared / 16) && slip != Slip::f_reversed &&
      slip != Slip::c_r_not_squared && slip != Slip::r_squared_is_r &&
      slip != Slip::f_plus_centre && slip != Slip::c_plus_r_squared)
    c = power_of_point(ray.origin, sphere.centre, r);
  real discriminant;
  if (basis.hearn_baker) {
    const real projection = slip == Slip::l_without_a        ? b
                            : slip == Slip::l_ratio_inverted ? a / b
                            : slip == Slip::l_times_a        ? b * a
                                                             : b / a;
    const vec3 l_vector = slip == Slip::l_sign ? f + projection * d : f - projection * d;
    const real l_squared =
        slip == Slip::l_squared_unsquared ? glm::length(l_vector) : glm::dot(l_vector, l_vector);
    const real l = std::sqrt(l_squared);
    if (slip == Slip::clear_miss_r && l * l > (1 + k_model_outside_margin) * r) return std::nullopt;
    if (slip == Slip::clear_miss_tangent && l_squared >= r * r) return std::nullopt;
    if (slip != Slip::clear_miss_r && l_squared > (1 + k_model_outside_margin) * r2)
      return std::nullopt;
    discriminant = slip == Slip::discriminant_square ? (r - l) * (r - l) : (r - l) * (r + l);
    if (slip != Slip::discriminant_without_a) discriminant *= a;
    if (slip == Slip::discriminant_times_4) discriminant *= 4;
  } else {
    const real ac_factor =
        slip == Slip::discriminant_without_a ? 1 : (slip == Slip::discriminant_times_4 ? 4 : a);
    discriminant = b * b - (slip == Slip::discriminant_times_4 ? ac_factor * a : ac_factor) * c;
  }
  if (slip == Slip::discriminant_over_a) discriminant /= a * a;
  if (slip == Slip::discriminant_negated) discriminant = -discriminant;
  if (slip == Slip::strict_discriminant ? !(discriminant > 0) : !(discriminant >= 0))
    return std::nullopt;
  const real root = slip == Slip::sqrt_forgotten ? discriminant : std::sqrt(discriminant);
  real t1, t2;
  if (basis.press || slip == Slip::press_without_half) {
    real q = -(b + std::copysign(root, b));
    if (slip == Slip::press_without_half) q *= 2;  // -(2b' + sign sqrt(4 D')) = 2 q
    if (slip == Slip::q_negated) q = -q;
    t1 = slip == Slip::denominator_2a ? q / (2 * a) : q / a;
    t2 = q != 0 ? (slip == Slip::vieta_inverted ? q / c : c / q) : t1;
    if (slip == Slip::far_c_over_a) t2 = c / a;
    if (slip == Slip::far_c_sign) t2 = -t2;
    if (t1 > t2 && slip != Slip::roots_unsorted) std::swap(t1, t2);
  } else {
    const real sign = slip == Slip::q_negated ? -1 : 1;  // b' - sqrt(D'), the signs turned
    const real denominator =
        slip == Slip::denominator_2a ? 2 * a : (slip == Slip::precedence_2a ? 1 / a : a);
    t1 = sign * (-b - root) / denominator;
    t2 = sign * (-b + root) / denominator;
    if (t1 > t2) std::swap(t1, t2);
  }
  if (slip == Slip::far_root_first) std::swap(t1, t2);
  const auto accept = [&](real t, bool near) {
    if (slip == Slip::interval_ignored) return t > 0;
    if (slip == Slip::negative_t && near) return t <= interval.max;
    if (slip == Slip::open_ends || (slip == Slip::near_open_ends && near))
      return t > interval.min && t < interval.max;
    if (slip == Slip::closed_ends) return t >= interval.min && t <= interval.max;
    if (slip == Slip::max_ignored) return t > interval.min;
    if (slip == Slip::max_ignored_min_end)
      return interval.min_end == End::closed ? t >= interval.min : t > interval.min;
    return interval.contains(t);
  };
  real t;
  bool entering = true;
  if (accept(t1, true)) {
    t = t1;
  } else if (slip != Slip::no_far_root && accept(t2, false)) {
    t = t2;
    entering = false;
  } else {
    return std::nullopt;
  }
  const vec3 g = f + t * d;
  const vec3 n = glm::normalize(g);
  Hit hit{t, sphere.centre + r * n, n, entering};
  if (slip == Slip::normal_unnormalized) hit.normal = g;
  if (slip == Slip::normal_inward) hit.normal = -n;
  if (slip == Slip::front_face_flipped) hit.front_face = !entering;
  if (slip == Slip::front_face_always_true) hit.front_face = true;
  if (slip == Slip::front_face_always_false) hit.front_face = false;
  if (slip == Slip::normal_unprojected) {
    hit.point = ray.origin + t * ray.direction;
    hit.normal = (hit.point - sphere.centre) / r;
  }
  if (!std::isfinite(hit.t) || !is_finite(hit.normal)) return std::nullopt;
  return hit;
}

struct Hinted {
  Slip slip;
  std::string hint;
};

// The hints, in the page's notation, each saying which form of the quadratic it means.
inline const std::vector<Hinted>& regular_slips() {
  static const std::vector<Hinted> slips = {
      {Slip::b_halved,
       "hint: your answer is what a lost factor 2 in b gives (b' = f.d / 2 in the half-b form, or "
       "b = f.d in the "
       "textbook form). Half-b form: b' = f.d, D' = b'^2 - a c, t = (-b' -+ sqrt(D')) / a; "
       "textbook form: b = 2 f.d, "
       "D = b^2 - 4ac, t = (-b -+ sqrt(D)) / 2a; see docs/02_sphere.md#solving-it"},
      {Slip::b_doubled,
       "hint: your answer is what b = 2 f.d put into the half-b formulas gives (the factor 2 "
       "twice): with "
       "D' = b'^2 - a c and t = (-b' -+ sqrt(D')) / a, b' = f.d; the textbook form with b = 2 f.d "
       "needs "
       "D = b^2 - 4ac and / 2a; see docs/02_sphere.md#solving-it"},
      {Slip::press_without_half,
       "hint: your t is what Press et al.'s q gives in the textbook form without its / 2: with b = "
       "2 f.d and "
       "D = b^2 - 4ac, q = -(b + sign(b) sqrt(D)) / 2, then t = q / a and c / q (half-b form, b' = "
       "f.d: "
       "q = -(b' + sign(b') sqrt(D')), no / 2); see "
       "docs/02_sphere.md#b-the-origin-near-the-surface-or-a-huge-ground-sphere-the-roots-cancel"},
      {Slip::f_reversed,
       "hint: your roots are the right ones turned round (-t2 and -t1): what f = c - o gives (f is "
       "the vector from the centre to the ray's origin, f = o - c; reversed it flips the sign of "
       "b'), or a q that lost its minus (q = -(b' + sign(b') sqrt(D')); textbook form "
       "(-b -+ sqrt(D)) / 2a with the minus of -b); see docs/02_sphere.md#inserting-the-ray"},
      {Slip::q_negated,
       "hint: your roots are the right ones turned round (-t2 and -t1): what f = c - o gives (f is "
       "the vector from the centre to the ray's origin, f = o - c; reversed it flips the sign of "
       "b'), or a q that lost its minus (q = -(b' + sign(b') sqrt(D')); textbook form "
       "(-b -+ sqrt(D)) / 2a with the minus of -b); see docs/02_sphere.md#inserting-the-ray"},
      {Slip::far_root_first,
       "hint: your t is the far root: take the NEAR root t1 (the smaller) when the interval "
       "contains it, "
       "the far one t2 only when it does not; see docs/02_sphere.md#solving-it"},
      {Slip::negative_t,
       "hint: your t is below the interval's start (behind the origin for in_front()): a negative "
       "t is no hit; "
       "accept a root only if interval.contains(t); see docs/02_sphere.md#solving-it"},
      {Slip::no_far_root,
       "hint: a miss where the near root is behind the origin and the far one ahead: the origin is "
       "inside the "
       "sphere, so take the far root t2 (front_face = false); see docs/02_sphere.md#solving-it"},
      {Slip::strict_discriminant,
       "hint: a tangent ray has a discriminant of exactly 0 (D = 0, D' = 0 in the half-b form) and "
       "|l| = r: one double root, a hit; test D >= 0, not D > 0, and take a clear miss only for "
       "|l|^2 > r^2, not for |l|^2 >= r^2; see docs/02_sphere.md#solving-it"},
      {Slip::clear_miss_tangent,
       "hint: a tangent ray has a discriminant of exactly 0 (D = 0, D' = 0 in the half-b form) and "
       "|l| = r: one double root, a hit; test D >= 0, not D > 0, and take a clear miss only for "
       "|l|^2 > r^2, not for |l|^2 >= r^2; see docs/02_sphere.md#solving-it"},
      {Slip::a_is_one,
       "hint: your t is what a = 1 gives: a = d.d, and the direction need not be unit length; see "
       "docs/02_sphere.md#inserting-the-ray"},
      {Slip::d_normalized,
       "hint: your t is measured along the normalized direction: t counts in units of d as given "
       "(the hit is "
       "o + t d), so do not normalize d; keep a = d.d; see docs/02_sphere.md#inserting-the-ray"},
      {Slip::normal_unnormalized,
       "hint: your normal is f + t d = p - c, r long: the normal must have unit length, n = "
       "normalize(f + t d); "
       "see docs/02_sphere.md#the-normal-and-front_face"},
      {Slip::normal_inward,
       "hint: your normal points inward (c - p): it points outward, (p - c) / r, also where a ray "
       "leaves; "
       "front_face = false says that; see docs/02_sphere.md#the-normal-and-front_face"},
      {Slip::normal_unprojected,
       "hint: your point is p = o + t d and your normal (p - c) / r: right on paper, but p carries "
       "the rounding "
       "error of |o| and |t d| (off the surface, and |n| off 1 by that error / r); use n = "
       "normalize(f + t d) "
       "and the point c + r n; see docs/02_sphere.md#the-normal-and-front_face"},
      {Slip::interval_ignored,
       "hint: your answer ignores the interval: accept a root only if interval.contains(t) (open "
       "ends "
       "exclude, closed ends include), the near root first, then the far one; see "
       "docs/02_sphere.md#the-exercise"},
      {Slip::front_face_flipped,
       "hint: your front_face is the opposite: it is true where the ray enters (the near root, d.n "
       "< 0) and "
       "false where it leaves (the far root); see docs/02_sphere.md#the-normal-and-front_face"},
      {Slip::front_face_always_true,
       "hint: your front_face is true where the ray leaves the sphere (the far root t2, a ray from "
       "inside): front_face is true for the near root t1 (d.n < 0) and false for t2 (d.n > 0), "
       "the normal outward in both; see docs/02_sphere.md#the-normal-and-front_face"},
      {Slip::near_open_ends,
       "hint: your answer treats a closed end of the interval as open (t > min && t < max): "
       "Interval::closed(0, 3) contains t = 3; test each root with interval.contains(t), which "
       "includes a closed end and excludes an open one; see docs/02_sphere.md#the-exercise"},
      {Slip::open_ends,
       "hint: your answer treats a closed end of the interval as open (t > min && t < max): "
       "Interval::closed(0, 3) contains t = 3; test each root with interval.contains(t), which "
       "includes a closed end and excludes an open one; see docs/02_sphere.md#the-exercise"},
      {Slip::closed_ends,
       "hint: your answer treats an open end of the interval as closed (t >= min && t <= max): "
       "Interval::open(0, 3) refuses t = 3, in_front() = (0, infinity) refuses t = 0; test each "
       "root with interval.contains(t); see docs/02_sphere.md#the-exercise"},
      {Slip::max_ignored,
       "hint: your answer ignores the interval's far end: a root beyond interval.max is no hit "
       "(the renderer lowers max to the nearest hit so far); test each root with "
       "interval.contains(t), which checks both ends; see docs/02_sphere.md#the-exercise"},
      {Slip::max_ignored_min_end,
       "hint: your answer ignores the interval's far end: a root beyond interval.max is no hit "
       "(the renderer lowers max to the nearest hit so far); test each root with "
       "interval.contains(t), which checks both ends; see docs/02_sphere.md#the-exercise"},
      {Slip::roots_unsorted,
       "hint: your t is the far root, as the unsorted q / a and c / q give: for b' < 0 (a ray "
       "towards the centre) q / a is the FAR root and c / q the near one; sort them, t1 = the "
       "smaller; see "
       "docs/02_sphere.md#b-the-origin-near-the-surface-or-a-huge-ground-sphere-the-roots-cancel"},
      {Slip::vieta_inverted,
       "hint: your answer is what q / c for the second root gives: the product of the roots is "
       "t1 t2 = c / a (Vieta), so with t = q / a the other root is c / q; see "
       "docs/02_sphere.md#b-the-origin-near-the-surface-or-a-huge-ground-sphere-the-roots-cancel"},
      {Slip::early_out_reversed,
       "hint: your answer is a miss for a ray coming towards the sphere: the early out is for an "
       "origin outside moving AWAY from the centre, b' = f.d > 0 (then both roots are "
       "negative); towards the centre b' < 0; see docs/02_sphere.md#solving-it"},
      {Slip::early_out_inside,
       "hint: your answer is a miss for a ray from inside that moves away from the centre (b' = "
       "f.d > 0): the early out \"b' > 0: both roots negative\" holds only for an origin outside "
       "(c = f.f - r^2 > 0); from inside t1 < 0 < t2; see docs/02_sphere.md#solving-it"},
      {Slip::early_out_any_interval,
       "hint: your answer is a miss for a sphere behind the origin although the interval reaches "
       "below 0: the early out \"b' > 0 and origin outside: both roots negative\" means a miss "
       "only when interval.min >= 0; see docs/02_sphere.md#the-exercise"},
      {Slip::clear_miss_r,
       "hint: your answer is what the clear-miss test |l|^2 > r gives (r not squared): the line "
       "misses when |l|^2 > r^2, squared lengths on both sides (for r > 1 the test with r "
       "refuses hits, for r < 1 it lets misses through); see "
       "docs/02_sphere.md#a-a-small-sphere-far-away-the-discriminant-cancels"},
      {Slip::l_sign,
       "hint: your answer is what l = f + (f.d / d.d) d gives: l = f - (f.d / d.d) d, f minus "
       "its projection onto d (from the centre to the line's closest point, t_c = -f.d / d.d); "
       "see docs/02_sphere.md#a-a-small-sphere-far-away-the-discriminant-cancels"},
      {Slip::l_without_a,
       "hint: your answer is what l = f - (f.d) d gives: the projection onto d divides by d.d, "
       "l = f - (f.d / d.d) d, and d need not be unit length; see "
       "docs/02_sphere.md#a-a-small-sphere-far-away-the-discriminant-cancels"},
      {Slip::discriminant_without_a,
       "hint: your answer is what D' without its factor a gives: half-b form D' = b'^2 - a c = "
       "a (r - |l|)(r + |l|) with a = d.d, not (r - |l|)(r + |l|) (nor b'^2 - c); see "
       "docs/02_sphere.md#a-a-small-sphere-far-away-the-discriminant-cancels"},
      {Slip::discriminant_times_4,
       "hint: your answer is what a discriminant 4 times too large gives: D = b^2 - 4ac = 4 D' "
       "belongs to the textbook form (b = 2 f.d, t = (-b -+ sqrt(D)) / 2a); the half-b form has "
       "D' = b'^2 - a c = a (r - |l|)(r + |l|) and t = (-b' -+ sqrt(D')) / a; see "
       "docs/02_sphere.md#solving-it"},
      {Slip::l_ratio_inverted,
       "hint: your answer is what l = f - (d.d / f.d) d gives (the ratio upside down): l = f - "
       "(f.d / d.d) d, f minus its projection onto d; see "
       "docs/02_sphere.md#a-a-small-sphere-far-away-the-discriminant-cancels"},
      {Slip::l_squared_unsquared,
       "hint: your answer is what |l| in place of |l|^2 gives (l_squared = length(l), not "
       "dot(l, l)): the clear miss is |l|^2 > r^2 and D' = a (r - |l|)(r + |l|) = a (r^2 - "
       "|l|^2); see docs/02_sphere.md#a-a-small-sphere-far-away-the-discriminant-cancels"},
      {Slip::discriminant_square,
       "hint: your answer is what D' = a (r - |l|)(r - |l|) gives: the factors are (r - |l|)(r + "
       "|l|) = r^2 - |l|^2, a minus and a plus; see "
       "docs/02_sphere.md#a-a-small-sphere-far-away-the-discriminant-cancels"},
      {Slip::discriminant_over_a,
       "hint: your answer is what D' divided by a gives: D' = a (r - |l|)(r + |l|), a = d.d "
       "times, not / a (half-b form; textbook D = 4 a (r^2 - |l|^2)); see "
       "docs/02_sphere.md#a-a-small-sphere-far-away-the-discriminant-cancels"},
      {Slip::discriminant_negated,
       "hint: your answer is what the sign of D' reversed gives (a (|l|^2 - r^2), or a c - b'^2): "
       "D' = b'^2 - a c = a (r^2 - |l|^2) >= 0 where the line meets the sphere; see "
       "docs/02_sphere.md#solving-it"},
      {Slip::c_negated,
       "hint: your t is what a sign of c gives: c = r^2 - f.f (reversed), or the other root as -c "
       "/ "
       "q; c = f.f - r^2 (positive for an origin outside) and, as t1 t2 = c / a (Vieta), the other "
       "root is +c / q; see docs/02_sphere.md#inserting-the-ray"},
      {Slip::sqrt_forgotten,
       "hint: your t is what D' without its square root gives: the roots are (-b' -+ sqrt(D')) / a "
       "(half-b form), q = -(b' + sign(b') sqrt(D')); see docs/02_sphere.md#solving-it"},
      {Slip::denominator_2a,
       "hint: your t is what / 2a in the half-b form gives: with b' = f.d and D' = b'^2 - a c the "
       "roots are (-b' -+ sqrt(D')) / a and t1 = q / a; / 2a belongs to the textbook form (b = 2 "
       "f.d, D = b^2 - 4ac); see docs/02_sphere.md#solving-it"},
      {Slip::far_c_over_a,
       "hint: your answer is what c / a for the second root gives: c / a is the PRODUCT t1 t2 "
       "(Vieta), so with t = q / a the other root is c / q; see "
       "docs/02_sphere.md#b-the-origin-near-the-surface-or-a-huge-ground-sphere-the-roots-cancel"},
      {Slip::far_c_sign,
       "hint: your t is what a sign of c gives: c = r^2 - f.f (reversed), or the other root as -c "
       "/ "
       "q; c = f.f - r^2 (positive for an origin outside) and, as t1 t2 = c / a (Vieta), the other "
       "root is +c / q; see docs/02_sphere.md#inserting-the-ray"},
      {Slip::precedence_2a,
       "hint: your t is a^2 times the right one, what (-b -+ sqrt(D)) / 2 * a gives: / 2 * a "
       "multiplies by a; write / (2 * a); see docs/02_sphere.md#solving-it"},
      {Slip::front_face_always_false,
       "hint: your front_face is false where the ray enters (the near root t1, d.n < 0): "
       "front_face is true for t1 and false only for the far root t2 (d.n > 0); see "
       "docs/02_sphere.md#the-normal-and-front_face"},
      {Slip::c_r_not_squared,
       "hint: your t is what c = f.f - r gives (r not squared): c = f.f - r^2; see "
       "docs/02_sphere.md#inserting-the-ray"},
      {Slip::c_plus_r_squared,
       "hint: your t is what c = f.f + r^2 gives, a sign: |f + t d|^2 = r^2 gives c = f.f - "
       "r^2; see docs/02_sphere.md#inserting-the-ray"},
      {Slip::f_plus_centre,
       "hint: your answers are those of f = o + c: f is the vector from the centre to the "
       "origin, f = o - c; see docs/02_sphere.md#inserting-the-ray"},
      {Slip::b_from_f_f,
       "hint: your answers are those of b' = f.f (the half-b form's b' = f.d, f with the "
       "direction d): a t^2 + 2 b' t + c = 0 with a = d.d, b' = f.d, c = f.f - r^2; see "
       "docs/02_sphere.md#inserting-the-ray"},
      {Slip::a_from_f_d,
       "hint: your answers are those of a = f.d (a = d.d, the direction with itself): a t^2 + "
       "2 b' t + c = 0 with a = d.d, b' = f.d, c = f.f - r^2; see "
       "docs/02_sphere.md#inserting-the-ray"},
      {Slip::l_times_a,
       "hint: your answer is what l = f - (f.d * d.d) d gives: the projection's ratio is "
       "f.d / d.d, l = f - (b' / a) d; see "
       "docs/02_sphere.md#a-a-small-sphere-far-away-the-discriminant-cancels"},
      {Slip::r_squared_is_r,
       "hint: your answers are those of r^2 written r (r * r left out) wherever it enters: the "
       "early out f.f > r^2, the clear miss |l|^2 > r^2 and c = f.f - r^2; see "
       "docs/02_sphere.md#inserting-the-ray"},
  };
  return slips;
}

inline const std::string& hint_of(Slip slip) {
  for (const Hinted& h : regular_slips())
    if (h.slip == slip) return h.hint;
  static const std::string none;
  return none;
}

// --- Comparing answers -----------------------------------------------------------------------

inline std::string show(const Ray& ray, const Sphere& sphere, const Interval& interval) {
  std::ostringstream out;
  out << "ray " << str(ray.origin) << " + t " << str(ray.direction) << ", sphere "
      << str(sphere.centre) << " r " << num(sphere.radius) << ", interval "
      << (interval.min_end == End::closed ? "[" : "(") << num(interval.min) << ", "
      << num(interval.max) << (interval.max_end == End::closed ? "]" : ")");
  return out.str();
}

// Does `model_answer` explain `got`, which differs from `expected` in output `o`? Close to got
// by much less than got is from the right answer (or both a miss, or both the same flag):
// within k_explains of that error, or 8 ulps (a model's operations may round differently).
constexpr real k_explains = 1e-3;
// Those 8 ulps: a model's few operations, in another order, round by a few ulps of the output.
constexpr real k_explains_rounding = 8 * k_epsilon;
inline bool reproduces(const HitResult& model_answer, const HitResult& got,
                       const HitResult& expected, Output o) {
  if (model_answer.has_value() != got.has_value()) return false;
  if (!got) return true;
  switch (o) {
    case Output::hit_or_miss:
    case Output::t: {
      const real error = expected ? std::abs(got->t - expected->t) : std::abs(got->t);
      return std::abs(model_answer->t - got->t) <=
             std::max(k_explains * error, k_explains_rounding * std::abs(got->t));
    }
    case Output::point: {
      const real error = expected ? glm::length(got->point - expected->point) : 0;
      return glm::length(model_answer->point - got->point) <=
             std::max(k_explains * error, k_explains_rounding * glm::length(got->point));
    }
    case Output::normal: {
      const real error = expected ? glm::length(got->normal - expected->normal) : 0;
      return glm::length(model_answer->normal - got->normal) <=
             std::max(k_explains * error, k_explains_rounding);
    }
    case Output::front_face:
      return model_answer->front_face == got->front_face;
    default:
      return true;
  }
}

// A few fixed general scenes (those of the regular tests): a model must also give what the
// code under test gives on them before it names the mistake. Two mistakes that agree on the
// failing case (both miss it, say) seldom agree on all of them.
struct Probe {
  Ray ray;
  Sphere sphere;
  Interval interval;
};
inline const std::vector<Probe>& probes() {
  static const std::vector<Probe> all = {
      {{vec3(2.1, -1.65, -1), vec3(-0.45, 0.675, -0.75)},
       {{1.5, -0.75, -2}, 1.3},
       Interval::in_front()},
      {{vec3(1.15, -0.8, 1.95), vec3(1.17, -0.455, 0.78)},
       {{0.75, -1.5, 2.25}, 2.2},
       Interval::in_front()},
      {{vec3(1.25, -4.5, 11.5), vec3(0, 3, -4)}, {{1.25, -0.5, 2}, 2.5}, Interval::in_front()},
      {{vec3(2.4, -0.05, 1.85), vec3(0.45, -0.6, 1.3)},
       {{0.5, 1.25, -0.75}, 1.4},
       Interval::in_front()},
      {{vec3(0.25, 0.125, 0.5), vec3(0.037, -0.0185, -0.37)},
       {{0.5, -0.25, -4}, 1.5},
       Interval::in_front()},
      {{vec3(-13.75, -0.5, 22), vec3(3, 0, -4)}, {{1.25, -0.5, 2}, 10}, Interval::open(3, 10)},
      {{vec3(-13.75, -0.5, 22), vec3(3, 0, -4)}, {{1.25, -0.5, 2}, 10}, Interval::open(0, 2.5)},
      // The roots 3 and 7 at closed ends, and the line reversed (roots -7 and -3) with an
      // interval below 0.
      {{vec3(-13.75, -0.5, 22), vec3(3, 0, -4)}, {{1.25, -0.5, 2}, 10}, Interval::closed(0, 3)},
      {{vec3(-13.75, -0.5, 22), vec3(3, 0, -4)},
       {{1.25, -0.5, 2}, 10},
       Interval::closed_open(7, 8)},
      {{vec3(-13.75, -0.5, 22), vec3(-3, 0, 4)}, {{1.25, -0.5, 2}, 10}, Interval::closed(-10, 0)},
      // A hit whose line passes the centre at |l|^2 = 3.25, between r = 2.5 and r^2 = 6.25.
      {{vec3(2.75, -5.7, 10.6), vec3(0, 3, -4)}, {{1.25, -0.5, 2}, 2.5}, Interval::in_front()},
      // From inside, moving away from the centre (b' = f.d > 0).
      {{vec3(1.15, -0.8, 1.95), vec3(0.9, 1.1, -0.35)},
       {{0.75, -1.5, 2.25}, 2.2},
       Interval::in_front()},
  };
  return all;
}

inline bool agrees(const HitResult& a, const HitResult& b) {
  if (a.has_value() != b.has_value()) return false;
  return !a || (std::abs(a->t - b->t) <= k_probe_agreement * std::abs(b->t) &&
                a->front_face == b->front_face);
}

// When no model reproduces a wrong t, point or normal: how it relates to the right one. For t
// first the roots themselves (the other root, a root negated), then rt::test::looks_like with
// the input's own lengths as the factors it names before a constant (|d|, r, |f|: a = d.d is
// |d|^2), then a sign, float precision, a missing normalize, ...
inline std::optional<std::string> relation(const Ray& ray, const Sphere& sphere,
                                           const HitResult& got, const HitResult& expected,
                                           Output o) {
  if (!got || !expected) return std::nullopt;
  std::string says;
  const char* section = "docs/02_sphere.md#the-normal-and-front_face";
  const std::vector<rt::test::Quantity> lengths = {
      {"|d|", glm::length(ray.direction)},
      {"r", sphere.radius},
      {"|f|", glm::length(ray.origin - sphere.centre)}};
  if (o == Output::t) {
    section = "docs/02_sphere.md#solving-it";
    const SphereCase roots = reference_case(ray, sphere);
    const auto is = [&](real v) {
      return roots.hit &&
             std::abs(got->t - v) <= k_probe_agreement * std::max(std::abs(v), k_tiny_size);
    };
    if (is(-roots.t_near) || is(-roots.t_far))
      says = "your t is a root with its sign reversed (the roots are t1 = " + num(roots.t_near) +
             " and t2 = " + num(roots.t_far) +
             "): a sign in b' = f.d (f = o - c), in q = -(b' + sign(b') sqrt(D')) or in "
             "-b' -+ sqrt(D')";
    else if (is(roots.t_far) && expected->t == roots.t_near)
      says = "your t is the far root t2 = " + num(roots.t_far) +
             "; the near root t1 = " + num(roots.t_near) + " is in the interval and comes first";
    else
      says = rt::test::looks_like(got->t, expected->t, "t", lengths);
  } else if (o == Output::point) {
    says = rt::test::looks_like(got->point, expected->point, "point p", lengths);
  } else if (o == Output::normal) {
    says = rt::test::looks_like(got->normal, expected->normal, "normal n", lengths);
  }
  if (says.empty()) return std::nullopt;
  return "hint: " + says + "; see " + section;
}

// A wrong t that no model explains: the code's own two roots, asked for with intervals that
// hold each (closed(-inf, inf) gives t1, open(t1, inf) then t2), and what they say about the
// intermediate quantities. Their sum is -2 b' / a in every form and their product c / a; in
// Press's form the product is c / a whatever q is. Which of the two is right localises the
// slip: to b' (or a), to D' or q, or to c.
inline std::optional<std::string> roots_say(const Ray& ray, const Sphere& sphere) {
  const SphereCase right = reference_case(ray, sphere);
  if (!right.hit) return std::nullopt;
  const HitResult first = intersect(ray, sphere, Interval::closed(-k_infinity, k_infinity));
  const vec3 f = ray.origin - sphere.centre, d = ray.direction;
  const real a = glm::dot(d, d);
  if (!first) {
    const vec3 l = f - (glm::dot(f, d) / a) * d;
    return "hint: whatever the interval, also closed(-inf, inf), your code finds no root, and the "
           "line meets the sphere (|l| = " +
           num(glm::length(l)) + " <= r = " + num(sphere.radius) +
           "): the slip is in the decision, in l = f - (f.d / d.d) d, the clear miss |l|^2 > r^2 "
           "or D' = a (r - |l|)(r + |l|) >= 0 (b' = f.d, a = d.d), or an early out; see "
           "docs/02_sphere.md#solving-it";
  }
  // A root above and one below the first answer: whichever root the code returns first.
  const HitResult above = intersect(ray, sphere, Interval::open(first->t, k_infinity));
  const HitResult below = intersect(ray, sphere, Interval::open(-k_infinity, first->t));
  const HitResult second = above ? above : below;
  const real t1 = std::min(first->t, second ? second->t : first->t);
  const real t2 = std::max(first->t, second ? second->t : first->t);
  const real close = k_probe_agreement;
  const auto same = [close](real x, real y) {
    return std::abs(x - y) <= close * std::max(std::abs(y), k_tiny_size);
  };
  if (same(t1, right.t_near) && same(t2, right.t_far)) return std::nullopt;
  const real sum = right.t_near + right.t_far, product = right.t_near * right.t_far;
  const bool sum_right = same(t1 + t2, sum), product_right = same(t1 * t2, product);
  std::string says = "your roots are t1 = " + num(t1) + " and t2 = " + num(t2) +
                     " (the right ones " + num(right.t_near) + " and " + num(right.t_far) + "): ";
  if (sum_right && !product_right)
    says += "their sum -2 b' / a = " + num(sum) +
            " is right, their product c / a = " + num(product) + " is not (yours " + num(t1 * t2) +
            "): b' = f.d and a = d.d are right; the slip is in c = f.f - r^2 (" +
            num(glm::dot(f, f) - sphere.radius * sphere.radius) +
            ") or in D' = a (r - |l|)(r + |l|) " +
            "(l = f - (f.d / d.d) d), the roots' spread sqrt(D') / a";
  else if (product_right && !sum_right)
    says += "their product c / a = " + num(product) +
            " is right, their sum -2 b' / a = " + num(sum) + " is not (yours " + num(t1 + t2) +
            "): c and a are right; in Press's form the slip is in q = -(b' + sign(b') sqrt(D')) "
            "(b' = f.d, D' = a (r - |l|)(r + |l|), l = f - (f.d / d.d) d, a sign or the square "
            "root)";
  else if (second && (same(t1, right.t_near) || same(t2, right.t_far)))
    says += std::string("one root is right (") + (same(t1, right.t_near) ? "t1" : "t2") +
            "), the other is not: in Press's form one root is q / a and the other c / q, so c = "
            "f.f - r^2 (" +
            num(glm::dot(f, f) - sphere.radius * sphere.radius) +
            " here) or the step c / q (t1 t2 = c / a) is wrong; in the textbook form one sign of "
            "(-b' -+ sqrt(D')) / a";
  else if (!second)
    says +=
        "whatever the interval, your code returns only the one, and the line meets the "
        "sphere twice";
  else
    says += "both their sum -2 b' / a = " + num(sum) + " (yours " + num(t1 + t2) +
            ") and their product c / a = " + num(product) + " (yours " + num(t1 * t2) +
            ") are wrong: a = d.d = " + num(a) + " and b' = f.d = " + num(glm::dot(f, d)) +
            " are in both, c = f.f - r^2 in the product";
  return "hint: " + says + "; see docs/02_sphere.md#solving-it";
}

// A wrong point or normal next to a right t: the output computed from the code's own t and
// normal with one slip (the radius left out, a sign, the origin for the centre, ...). Each
// names the slip from the numbers, whatever came before it in the code.
inline std::optional<std::string> own_output_slip(const Ray& ray, const Sphere& sphere,
                                                  const Hit& got, Output wrong) {
  Output o = wrong;
  const vec3 f = ray.origin - sphere.centre;
  const vec3 n = got.normal;
  const real r = sphere.radius;
  const auto near = [](const vec3& a, const vec3& b) {
    return glm::length(a - b) <= k_probe_agreement * std::max(glm::length(b), k_tiny_size);
  };
  const std::string see = "; see docs/02_sphere.md#the-normal-and-front_face";
  // A point c + r n that is right for the code's own normal: the normal is what is wrong.
  if (o == Output::point && near(got.point, sphere.centre + r * n)) o = Output::normal;
  if (o == Output::point) {
    if (near(got.point, sphere.centre + n))
      return "hint: your point is c + n: the radius is left out; the point is c + r n (n the "
             "unit normal), r from the centre" +
             see;
    if (near(got.point, sphere.centre - r * n))
      return "hint: your point is c - r n: a sign; the point is c + r n with the outward n" + see;
    if (near(got.point, ray.origin + r * n))
      return "hint: your point is o + r n, from the ray's origin: the point is c + r n, from the "
             "sphere's centre c" +
             see;
    if (near(got.point, sphere.centre + r * glm::normalize(f)))
      return "hint: your point is c + r f / |f|, the surface point towards the ray's origin, not "
             "the hit: n = normalize(f + t d), the point c + r n" +
             see;
    if (near(got.point, ray.origin + got.t * ray.direction))
      return "hint: your point is o + t d, as rounded: off the surface by the rounding of |o| and "
             "|t d|; the point is c + r n with n = normalize(f + t d)" +
             see;
  }
  if (o == Output::normal) {
    const vec3 g = f + got.t * ray.direction;
    const vec3 p = ray.origin + got.t * ray.direction;
    if (near(n, glm::normalize(f - got.t * ray.direction)))
      return "hint: your normal is normalize(f - t d): a sign; it is normalize(f + t d), f + t d = "
             "p - c" +
             see;
    if (near(n, glm::normalize(p)) && !near(p, g))
      return "hint: your normal is normalize(o + t d) = normalize(p): the centre is not "
             "subtracted; n = normalize(f + t d) = (p - c) / r with f = o - c" +
             see;
    if (near(n, glm::normalize(ray.direction)) || near(n, -glm::normalize(ray.direction)))
      return "hint: your normal is along the ray's direction d: the normal is that of the "
             "sphere at the point, n = normalize(f + t d) = (p - c) / r" +
             see;
    if (near(n, glm::normalize(f)) && !near(glm::normalize(f), glm::normalize(g)))
      return "hint: your normal is normalize(f) = (o - c) / |f|, at the ray's origin: take it at "
             "the hit, n = normalize(f + t d)" +
             see;
    if (near(n, g / r) && !near(g / r, glm::normalize(g)))
      return "hint: your normal is (f + t d) / r, the unscaled r over a scaled f + t d (or the "
             "other way round): n = normalize(f + t d)" +
             see;
  }
  return std::nullopt;
}

// "only your point is wrong (t, normal and front_face are right)": when no model and no relation
// says more, which outputs are wrong.
inline std::string which_outputs_wrong(const HitResult& got, const HitResult& expected) {
  if (!got || !expected) return "";
  const std::string which = rt::test::which_wrong(*got, *expected, k_regular_tolerance);
  return which.empty() ? "" : which + "; ";
}

// The hint for a wrong answer in output `o`: the first typical mistake that reproduces it, in
// either basis, and agrees with the code under test on the probes (so that a model that misses
// names a mistake only when it also gives the code's hits and misses there); else how the
// answer relates to the right one; else `otherwise`, which says what property fails. An empty
// `otherwise` asks for a mistake's hint only (empty when none reproduces the answer).
inline std::string diagnose_regular(const Ray& ray, const Sphere& sphere, const Interval& interval,
                                    const HitResult& got, const HitResult& expected, Output o,
                                    const std::string& otherwise) {
  std::vector<HitResult> yours;
  for (const Probe& p : probes()) yours.push_back(intersect(p.ray, p.sphere, p.interval));
  const auto on_probes = [&](Slip slip, Basis basis) {
    for (std::size_t i = 0; i < probes().size(); ++i)
      if (!agrees(model(probes()[i].ray, probes()[i].sphere, probes()[i].interval, slip, basis),
                  yours[i]))
        return false;
    return true;
  };
  // The slips of the normal and front_face change neither hit or miss nor t: they cannot
  // explain a wrong t.
  const auto changes_t = [](Slip slip) {
    return slip != Slip::normal_unnormalized && slip != Slip::normal_inward &&
           slip != Slip::normal_unprojected && slip != Slip::front_face_flipped &&
           slip != Slip::front_face_always_true && slip != Slip::front_face_always_false;
  };
  std::vector<rt::test::Mistake<HitResult>> mistakes;
  for (const Hinted& h : regular_slips())
    for (const Basis basis : {k_stable, k_textbook})
      if ((basis.hearn_baker || !stable_only(h.slip)) &&
          (changes_t(h.slip) || (o != Output::hit_or_miss && o != Output::t)) &&
          on_probes(h.slip, basis))
        mistakes.push_back(
            {"", [=] { return model(ray, sphere, interval, h.slip, basis); }, h.hint});
  const std::string named = rt::test::diagnose<HitResult>(
      [&](const HitResult& m) { return reproduces(m, got, expected, o); }, mistakes, "");
  if (!named.empty() || otherwise.empty()) return named;
  if (got && expected && (o == Output::point || o == Output::normal))
    if (const auto own = own_output_slip(ray, sphere, *got, o)) return *own;
  if (got && !interval.contains(got->t))
    return "hint: your t = " + num(got->t) +
           " lies outside the interval: a root counts only if interval.contains(t), and the "
           "test before taking a root must be about that root (t1, then t2); see "
           "docs/02_sphere.md#the-exercise";
  const std::string which = "hint: " + which_outputs_wrong(got, expected);
  // For t: the code's own roots first when they are not the right pair (then a far root or a
  // factor is a consequence, not the slip), with a factor the t itself shows.
  const std::optional<std::string> roots = o == Output::t || (o == Output::hit_or_miss && expected)
                                               ? roots_say(ray, sphere)
                                               : std::nullopt;
  if (roots) {
    const std::string factor =
        got && expected && o == Output::t
            ? rt::test::looks_like(got->t, expected->t, "t",
                                   {{"|d|", glm::length(ray.direction)}, {"r", sphere.radius}})
            : "";
    return which + (factor.empty() ? "" : factor + "; ") + roots->substr(6);
  }
  if (const auto related = relation(ray, sphere, got, expected, o))
    return which + related->substr(6);
  if (otherwise.rfind("hint: ", 0) != 0) return otherwise;
  return which + otherwise.substr(6);
}

// --- The right answer, and one case examined --------------------------------------------------
// The hit rt::intersect must return: the reference roots (double-double, rounded), the nearer
// one the interval contains; the point c + r n with n = normalize(f + t d).
inline HitResult expected_hit(const Ray& ray, const Sphere& sphere, const Interval& interval) {
  const SphereCase ref = reference_case(ray, sphere);
  if (!ref.hit) return std::nullopt;
  const bool near = interval.contains(ref.t_near);
  if (!near && !interval.contains(ref.t_far)) return std::nullopt;
  const real t = near ? ref.t_near : ref.t_far;
  const vec3 n = glm::normalize(ray.origin - sphere.centre + t * ray.direction);
  return Hit{t, sphere.centre + sphere.radius * n, n, near};
}

struct Failure {
  real badness;
  std::string message;
};

struct Checked {
  bool hit_or_miss = true, t = true, point = true, normal = true, front_face = true;
};
inline constexpr Checked k_all{};

// The first output of `got` that is wrong, with what was asked, expected, returned, and the
// hint; nullopt when all the checked outputs are right.
inline std::optional<Failure> examine(const Ray& ray, const Sphere& sphere,
                                      const Interval& interval, const HitResult& got,
                                      const HitResult& expected, const std::string& otherwise,
                                      Checked checked = k_all) {
  const real size = glm::length(sphere.centre) + sphere.radius + glm::length(ray.origin);
  std::optional<Output> wrong;
  real badness = 0;
  if (got.has_value() != expected.has_value()) {
    wrong = Output::hit_or_miss;
    badness = k_infinity;
  } else if (got) {
    const real t_error = std::abs(got->t - expected->t) / std::abs(expected->t);
    const real point_error = glm::length(got->point - expected->point) / size;
    const real normal_error = glm::length(got->normal - expected->normal);
    if (checked.t && !(t_error <= k_regular_tolerance)) {
      wrong = Output::t;
      badness = std::isnan(t_error) ? k_infinity : t_error;
    } else if (checked.point && !(point_error <= k_regular_tolerance)) {
      wrong = Output::point;
      badness = std::isnan(point_error) ? k_infinity : point_error;
    } else if (checked.normal && !(normal_error <= k_regular_tolerance)) {
      wrong = Output::normal;
      badness = std::isnan(normal_error) ? k_infinity : normal_error;
    } else if (checked.front_face && got->front_face != expected->front_face) {
      wrong = Output::front_face;
      badness = 1;
    }
  }
  if (!wrong) return std::nullopt;
  std::ostringstream out;
  out << "wrong " << output_name(*wrong) << " for " << show(ray, sphere, interval)
      << "\n  expected " << show(expected, *wrong) << "\n  got      " << show(got, *wrong) << "\n"
      << diagnose_regular(ray, sphere, interval, got, expected, *wrong, otherwise);
  return Failure{badness, out.str()};
}

// --- The hard cases: the stable formula with one fix left out ---------------------------------
inline const char* const k_hint_hearn_baker =
    "hint: your answer is what the textbook discriminant gives (D = b^2 - 4ac with b = 2 f.d, or "
    "D' = b'^2 - a c "
    "in the half-b form): its two terms, about a |f|^2 each, cancel. Compute D' = a (r - |l|)(r + "
    "|l|) with "
    "l = f - (f.d / d.d) d (Hearn and Baker); see "
    "docs/02_sphere.md#a-a-small-sphere-far-away-the-discriminant-cancels";
inline const char* const k_hint_press =
    "hint: your t is what the cancelling roots give, (-b' -+ sqrt(D')) / a in the half-b form ((-b "
    "-+ sqrt(D)) / 2a "
    "in the textbook form). Take the root without cancellation (Press et al.): half-b form q = "
    "-(b' + sign(b') "
    "sqrt(D')); textbook form, b = 2 f.d: q = -(b + sign(b) sqrt(D)) / 2; then t = q / a and c / "
    "q; see "
    "docs/02_sphere.md#b-the-origin-near-the-surface-or-a-huge-ground-sphere-the-roots-cancel";
inline const char* const k_hint_plain_c =
    "hint: your t is what the plain c = f.f - r^2 gives: near the surface it cancels, and the near "
    "root c / q is "
    "only as good as c. Compute c with rt::power_of_point(o, centre, r) where |c| < f.f / 16; see "
    "docs/02_sphere.md#c-c-itself-cancels-near-the-surface";
inline const char* const k_hint_textbook =
    "hint: your t is what the textbook formula gives (b = 2 f.d, D = b^2 - 4ac, (-b -+ sqrt(D)) / "
    "2a): it needs "
    "all three fixes of docs/02_sphere.md#where-the-textbook-formula-breaks";

// The hint for a wrong answer (hit or miss, or t) of a hard case: a regular mistake's if one
// reproduces it, else the fix the answer lacks.
inline std::string diagnose_hard(const Ray& ray, const Sphere& sphere, const Interval& interval,
                                 const HitResult& got, const HitResult& expected, Output o,
                                 const std::string& otherwise) {
  // A mistake of the regular cases shows here too, and its hint comes first.
  const std::string regular = diagnose_regular(ray, sphere, interval, got, expected, o, "");
  if (!regular.empty()) return regular;
  const auto with = [&](Basis basis) {
    return [=] { return model(ray, sphere, interval, Slip::none, basis); };
  };
  return rt::test::diagnose<HitResult>(
      [&](const HitResult& m) { return reproduces(m, got, expected, o); },
      {{"the textbook discriminant", with({false, true, true}), k_hint_hearn_baker},
       {"the cancelling roots", with({true, false, true}), k_hint_press},
       {"the plain c", with({true, true, false}), k_hint_plain_c},
       {"the textbook formula", with(k_textbook), k_hint_textbook}},
      otherwise);
}

// --- The whole range of double: the scaling's own slips -------------------------------------
// The page's scaled solve (docs/02_sphere.md, "(d) The whole range of double"): f' = f 2^-m,
// r' = r 2^-m, d' = d 2^-k with 2^m the size of max(|f|, r) and 2^k that of d; the stable
// formula on them, c' near the surface by power_of_point(o, c, r, -m) = c 4^-m; t = t' 2^(m -
// k); the normal normalize(f' + t' d'), the point c + r n. Each slip is one of these steps.
enum class ScaleSlip {
  none,
  t_not_scaled_back,    // t = t'
  t_exponent_reversed,  // t = t' 2^(k - m)
  c_unscaled,           // c' = power_of_point(o, c, r): the world's c, 4^m times c'
  c_exponent_sign,      // c' = power_of_point(o, c, r, +m): 4^(2m) times c'
  r_by_k,               // r' = r 2^-k, the direction's exponent
  d_by_m,               // d' = d 2^-m, the scene's exponent (t = t' 2^(m - k) kept)
  point_scaled_r,       // the point c + r' n with the scaled r'
  r_exponent_sign,      // r' = r 2^+m: the radius scaled the other way from f
  d_exponent_sign,      // d' = d 2^+k (t = t' 2^(m - k) kept)
  m_from_f_only,        // 2^m the size of |f| alone, not of max(|f|, r)
  t_by_m,               // t = t' 2^m, the scene's exponent alone (k left out)
};

// ilogb(0) is FP_ILOGB0, which cannot be negated safely; any m below this floor already makes
// r' = r 2^-m overflow for every radius (r >= 2^-1074), as the code's FP_ILOGB0 would.
inline constexpr int k_model_m_floor = -2200;

inline HitResult scaled_model(const Ray& ray, const Sphere& sphere, const Interval& interval,
                              ScaleSlip slip) {
  const vec3 f = ray.origin - sphere.centre;
  if (!(largest_coordinate(ray.direction) > 0) || !(sphere.radius > 0)) return std::nullopt;
  const int m =
      slip == ScaleSlip::m_from_f_only
          ? (largest_coordinate(f) > 0 ? std::ilogb(largest_coordinate(f)) : k_model_m_floor)
          : std::ilogb(std::max(largest_coordinate(f), sphere.radius));
  const int k = std::ilogb(largest_coordinate(ray.direction));
  const vec3 fs = scale_by_power_of_two(f, -m);
  const vec3 d = scale_by_power_of_two(ray.direction, slip == ScaleSlip::d_by_m            ? -m
                                                      : slip == ScaleSlip::d_exponent_sign ? k
                                                                                           : -k);
  const real r = std::ldexp(sphere.radius, slip == ScaleSlip::r_by_k            ? -k
                                           : slip == ScaleSlip::r_exponent_sign ? m
                                                                                : -m);
  const int t_exponent = slip == ScaleSlip::t_not_scaled_back     ? 0
                         : slip == ScaleSlip::t_exponent_reversed ? k - m
                         : slip == ScaleSlip::t_by_m              ? m
                                                                  : m - k;
  const real a = glm::dot(d, d), b = glm::dot(fs, d), f_squared = glm::dot(fs, fs);
  const vec3 l = fs - (b / a) * d;
  const real l_length = glm::length(l);
  const real discriminant = a * ((r - l_length) * (r + l_length));
  if (!(discriminant >= 0)) return std::nullopt;
  real c = f_squared - r * r;
  if (!(std::abs(c) > f_squared / 16))
    c = power_of_point(
        ray.origin, sphere.centre, sphere.radius,
        slip == ScaleSlip::c_unscaled ? 0 : (slip == ScaleSlip::c_exponent_sign ? m : -m));
  const real q = -(b + std::copysign(std::sqrt(discriminant), b));
  real t1 = q / a, t2 = q != 0 ? c / q : t1;
  if (t1 > t2) std::swap(t1, t2);
  const bool near = interval.contains(std::ldexp(t1, t_exponent));
  if (!near && !interval.contains(std::ldexp(t2, t_exponent))) return std::nullopt;
  const real t = near ? t1 : t2;
  const vec3 n = glm::normalize(fs + t * d);
  Hit hit{std::ldexp(t, t_exponent),
          sphere.centre + (slip == ScaleSlip::point_scaled_r ? r : sphere.radius) * n, n, near};
  if (!std::isfinite(hit.t) || !is_finite(hit.point) || !is_finite(hit.normal)) return std::nullopt;
  return hit;
}

inline const char* scale_slip_hint(ScaleSlip slip) {
  switch (slip) {
    case ScaleSlip::t_not_scaled_back:
      return "hint: your t is the scaled problem's t' as solved, not scaled back: after solving "
             "with f' = f 2^-m, r' = r 2^-m and d' = d 2^-k, t = t' 2^(m - k)";
    case ScaleSlip::t_exponent_reversed:
      return "hint: your t is t' 2^(k - m): the scaled problem's t' is not scaled back right, the "
             "exponent reversed; after solving with f' = f 2^-m, r' = r 2^-m and d' = d 2^-k, t = "
             "t' 2^(m - k)";
    case ScaleSlip::c_unscaled:
      return "hint: your c' near the surface is the world's c = 4^m c' (power_of_point(o, c, r) "
             "without the exponent): the scaled problem needs c' = f'.f' - r'^2 = "
             "power_of_point(o, c, r, -m); near the surface the near root c' / q is off by 4^m";
    case ScaleSlip::c_exponent_sign:
      return "hint: your c' near the surface is power_of_point(o, c, r, +m) = c 4^m, not c' = c "
             "4^-m: the exponent's sign; the scene is scaled by 2^-m, so power_of_point(o, c, r, "
             "-m); near the surface the near root c' / q is off by 4^(2m)";
    case ScaleSlip::r_by_k:
      return "hint: your answer is what r' = r 2^-k gives (the direction's exponent): the radius "
             "belongs to the scene and is scaled with f, r' = r 2^-m, d' = d 2^-k";
    case ScaleSlip::d_by_m:
      return "hint: your answer is what d' = d 2^-m gives (the scene's exponent): d is scaled by "
             "its own size, d' = d 2^-k, and then t = t' 2^(m - k)";
    case ScaleSlip::point_scaled_r:
      return "hint: your point is c + r' n with the scaled radius r' = r 2^-m: the point is in "
             "the world, c + r n (only t is scaled back; n is a unit vector at every scale)";
    case ScaleSlip::r_exponent_sign:
      return "hint: your answer is what r' = r 2^+m gives, the radius scaled with the opposite "
             "exponent from f' = f 2^-m: f' and r' are one scene, scaled by the same 2^-m";
    case ScaleSlip::d_exponent_sign:
      return "hint: your answer is what d' = d 2^+k gives, the direction scaled with the wrong "
             "sign of k (k = ilogb(largest |d_i|)): d' = d 2^-k comes out about 1 long, then "
             "t = t' 2^(m - k)";
    case ScaleSlip::m_from_f_only:
      return "hint: your answer is what a scale 2^m from |f| alone gives: 2^m is the size of the "
             "LARGER of |f| and r, m = ilogb(max(largest |f_i|, r)); from near the centre of a "
             "huge or tiny sphere f is 0 (ilogb(0) is FP_ILOGB0) or far smaller than r, and "
             "r' = r 2^-m overflows or underflows";
    case ScaleSlip::t_by_m:
      return "hint: your t is t' 2^m, 2^k times the right one: the scaled problem's t' is "
             "scaled back by the scene's exponent alone; the direction was scaled too (d' = d "
             "2^-k), so t = t' 2^(m - k)";
    case ScaleSlip::none:
      break;
  }
  return "";
}

inline const std::vector<ScaleSlip>& scale_slips() {
  static const std::vector<ScaleSlip> all = {ScaleSlip::t_not_scaled_back,
                                             ScaleSlip::t_exponent_reversed,
                                             ScaleSlip::c_unscaled,
                                             ScaleSlip::c_exponent_sign,
                                             ScaleSlip::r_by_k,
                                             ScaleSlip::d_by_m,
                                             ScaleSlip::point_scaled_r,
                                             ScaleSlip::r_exponent_sign,
                                             ScaleSlip::d_exponent_sign,
                                             ScaleSlip::m_from_f_only,
                                             ScaleSlip::t_by_m};
  return all;
}

}  // namespace rt::ch02_test
