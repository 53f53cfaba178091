#pragma once
// Chapter 03's typical mistakes as small models of rt::intersect, and the check that uses
// them. A model is the page's computation with one slip in it; a wrong answer names the
// mistake of the first model that
//  - gives the same wrong value of the first wrong output (hit or miss, t, point, normal,
//    front_face) on the worst failing case, and
//  - gives what your code gives (hit or miss, t and that output) on every case of the test
//    and on a few fixed general scenes (the probes): a miss matches many mistakes, the
//    probes' hits from both sides and intervals with closed and open ends tell them apart.
// When none does, rt::test::looks_like says how your value relates to the right one (a sign,
// a factor, float precision, a power of two), else the hint says which output is wrong.
#include <algorithm>
#include <cmath>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "03_plane/plane.h"
#include "03_plane/plane_variants.h"
#include "rt/basis.h"
#include "rt/exact.h"
#include "support/hit_outputs.h"
#include "support/rt_test.h"

namespace rt::ch03_test {

using rt::test::num;
using rt::test::Output;
using rt::test::output_name;
using rt::test::show;
using rt::test::str;

inline const std::string k_page = "docs/03_plane.md#";
inline const std::string k_sec_insert = k_page + "inserting-the-ray";
inline const std::string k_sec_side = k_page + "parallel-behind-and-the-front-face";
inline const std::string k_sec_lengths = k_page + "lengths-that-are-not-one";
inline const std::string k_sec_hit = k_page + "exercise-2-the-hit";
inline const std::string k_sec_scale =
    k_page + "d-tiny-and-huge-normals-and-directions-normalize-under--and-overflows";
inline const std::string k_sec_grazing = k_page + "b-grazing-rays-the-denominator-cancels";
inline const std::string k_sec_near =
    k_page + "c-an-origin-a-hair-off-a-far-plane-the-numerator-cancels";
inline const std::string k_sec_parallel = k_page + "a-the-parallel-ray-infinity-and-nan";

struct Scene {
  Ray ray;
  Plane plane;
  Interval interval = Interval::in_front();
};

enum class Slip {
  none,  // the contract, as the reference solution computes it
  // The steps of t = (d - n.o) / (n.dir).
  unguarded_division,             // no n.dir == 0 test, and the rejection test t < min || t > max
  sign,                           // t = (n.o - d) / (n.dir)
  plus_d_convention,              // t = -(n.o + d) / (n.dir), the convention n.x + d = 0
  distance_forgotten,             // t = -n.o / (n.dir)
  denominator_with_origin,        // n.o where n.dir belongs
  o_and_dir_swapped,              // t = (d - n.dir) / (n.o)
  numerator_with_direction,       // t = (d - n.dir) / (n.dir)
  quotient_inverted,              // t = (n.dir) / (d - n.o)
  plain_denominator,              // n.dir as glm::dot
  plain_numerator,                // d - glm::dot(n, o)
  rounded_numerator,              // dot_accurate(n, o) - d: n.o rounded before d is subtracted
  adaptive_numerator,             // dot_adaptive(n, o) - d: d outside the compensated sum
  t_in_float,                     // t rounded to float
  epsilon_parallel,               // |n.dir| below some epsilon taken for parallel
  epsilon_parallel_unit,          // the same with n.dir / (|n| |dir|)
  origin_in_plane_refused,        // n.o - d == 0 taken for "no hit" (t = 0 refused)
  zero_distance_refused,          // d = 0 taken for a degenerate plane
  direction_normalized,           // t in lengths of dir / |dir|
  normal_normalized_alone,        // n / |n| with d as given: another plane
  dir_normalized_in_denominator,  // n.(dir / |dir|) divided by: t and t' |dir| times too large
  back_faces_culled,              // n.dir >= 0 taken for a miss: one-sided
  // The scaling of section (d).
  normal_scaling_skipped,       // n and d used as given, whatever their size
  tiny_normal_not_scaled,       // only a huge n is scaled (the test largest > 1e-100 left out)
  huge_normal_not_scaled,       // only a tiny n is scaled (the test largest < 1e100 left out)
  numerator_unscaled_normal,    // n.o - d with the n as given and the scaled d
  denominator_unscaled_normal,  // n.dir with the n as given
  denominator_unscaled_dir,     // n.dir with the dir as given, t = t' 2^-k still
  direction_scaled_wrong_way,   // dir' = dir 2^+k, t = t' 2^+k: consistent, but under/overflows
  normal_scaled_wrong_way,      // n 2^+e instead of 2^-e
  normal_not_scaled,            // n as given, d scaled by 2^-e: another plane
  direction_only_wrong_way,     // dir' = dir 2^+k, t = t' 2^-k: the direction's exponent's sign
  distance_not_scaled,          // n scaled, d as given
  distance_scaled_wrong_way,    // n 2^-e, d 2^+e
  direction_not_scaled,         // n.dir in plain double for a tiny or huge dir
  t_unscaled_wrong_way,         // t = t' 2^+k
  t_not_unscaled,               // t = t'
  interval_on_scaled_t,         // interval.contains(t') instead of t
  // The interval.
  abs_t,             // the interval tested with |t|
  interval_ignored,  // only t > 0 tested
  t_at_least_zero,   // only t >= 0 tested
  open_ends,         // t > min && t < max, whatever the ends
  closed_ends,       // t >= min && t <= max, whatever the ends
  max_ignored,       // only the lower end tested
  min_end_for_both,  // the upper end open or closed as min_end says
  max_end_for_both,  // the lower end open or closed as max_end says
  infinite_t_accepted,
  // The point.
  point_origin_forgotten,   // t dir
  point_minus,              // o - t dir
  point_t_with_scaled_dir,  // o + t dir': t and dir' at different scales
  point_scaled_t_with_dir,  // o + t' dir
  point_along_normal,       // o + t n
  point_along_unit_dir,     // o + t dir / |dir|
  // The normal.
  raw_normal,             // n as given
  scaled_normal,          // n 2^e, scaled but not unit
  glm_normalize,          // glm::normalize(n), kept when not finite
  glm_normalize_dropped,  // ... and the hit dropped when it is not finite
  glm_normalize_front,    // ... and front_face from it: false for a zero or NaN normal
  normal_towards_ray,     // flipped to face the ray
  normal_reversed,        // -n / |n|
  normal_from_direction,  // dir / |dir|
  normal_over_n_dot_n,    // n / (n.n) = n / |n|^2
  // front_face.
  front_face_inverted,     // n.dir > 0
  front_face_origin_side,  // n.o > d: the origin on the front side
  front_face_always_true,
  front_face_t_positive,  // t > 0
  front_face_plain_dot,   // glm::dot(n, dir) < 0, on n and dir as given: underflows to 0
};

// What a model needs beyond the scene: a student's epsilon for "parallel", estimated from the
// answers (the largest |n.dir| among the rays you missed that do meet the plane).
struct Fitted {
  real epsilon = 0, epsilon_unit = 0;
};

// Normals and directions with components in this range are used as they are (as the page's
// section (d) and the reference solution say).
constexpr real k_min_unscaled = 1e-100;
constexpr real k_max_unscaled = 1e100;
// The floor of a relative comparison's size, so that 0 compares with 0 and nothing divides by 0.
constexpr real k_size_floor = 1e-300;
// A model reproduces your output to this share of your output's error: a model rounds
// differently from your code by far less, a different mistake differs by about all of it.
constexpr real k_model_error_share = 0.01;
// A ratio is an exact power of two when its mantissa is 1 to rounding (a few ulps) with room.
constexpr real k_power_of_two_tolerance = 1e-12;
// |n| or |dir| counts as 1 within a few ulps of normalize (2.2e-16 each), with room.
constexpr real k_not_unit_length = 1e-12;
// Unit vectors a, b are along each other when |a x b| is below this: a few ulps, with room.
constexpr real k_along_tolerance = 1e-12;
// Origins up to this size are regular: o.o (up to 3e300) still stays below the largest double.
constexpr real k_max_regular_origin = 1e150;
// The share of a failing set that must lie outside a kind, all right, before a hint says the
// wrong cases are "one of that kind": below it the right cases are too few to tell the kind
// from the set itself.
constexpr real k_kind_contrast = 0.1;

// The answer of the contract: t from the double-double reference (plane_variants.h), so it is
// right to the last bit for the tests' scenes.
inline HitResult expected_answer(const Scene& s) {
  const Ray& ray = s.ray;
  const Plane& plane = s.plane;
  if (!is_finite(ray.origin) || !is_finite(ray.direction) || !is_finite(plane.normal) ||
      !std::isfinite(plane.distance) || !(largest_coordinate(plane.normal) > 0) ||
      !(largest_coordinate(ray.direction) > 0))
    return std::nullopt;
  const auto exact = reference_plane_t(ray, plane);
  if (!exact) return std::nullopt;
  const real t = real(*exact);
  if (!s.interval.contains(t) || !std::isfinite(t)) return std::nullopt;
  const vec3 unit = unit_vector_of(plane.normal);
  Hit hit{t, ray.origin + t * ray.direction, unit, dot_accurate(unit, ray.direction) < 0};
  if (!is_finite(hit.point)) return std::nullopt;
  return hit;
}

// The page's computation (the reference solution's steps) with one slip in it.
inline HitResult model(Slip slip, const Scene& s, const Fitted& fitted = {}) {
  if (slip == Slip::none) return expected_answer(s);
  const Ray& ray = s.ray;
  const Plane& plane = s.plane;
  const Interval& interval = s.interval;
  if (slip == Slip::unguarded_division) return intersect_plain(ray, plane, interval);
  if (!is_finite(ray.origin) || !is_finite(ray.direction) || !is_finite(plane.normal) ||
      !std::isfinite(plane.distance))
    return std::nullopt;
  if (slip == Slip::zero_distance_refused && plane.distance == 0) return std::nullopt;
  const real largest = largest_coordinate(plane.normal);
  if (!(largest > 0)) return std::nullopt;
  const bool in_range = slip == Slip::normal_scaling_skipped   ? true
                        : slip == Slip::tiny_normal_not_scaled ? largest < k_max_unscaled
                        : slip == Slip::huge_normal_not_scaled
                            ? largest > k_min_unscaled
                            : largest > k_min_unscaled && largest < k_max_unscaled;
  const int e = in_range                                ? 0
                : slip == Slip::normal_scaled_wrong_way ? std::ilogb(largest)
                                                        : -std::ilogb(largest);
  vec3 n = slip == Slip::normal_not_scaled ? plane.normal : scale_by_power_of_two(plane.normal, e);
  real d = slip == Slip::distance_not_scaled         ? plane.distance
           : slip == Slip::distance_scaled_wrong_way ? std::ldexp(plane.distance, -e)
                                                     : std::ldexp(plane.distance, e);
  if (slip == Slip::normal_normalized_alone) n = unit_vector_of(plane.normal), d = plane.distance;
  const real steep = largest_coordinate(ray.direction);
  if (!(steep > 0)) return std::nullopt;
  const bool direction_in_range =
      slip == Slip::direction_not_scaled || (steep > k_min_unscaled && steep < k_max_unscaled);
  const int k = direction_in_range                         ? 0
                : slip == Slip::direction_scaled_wrong_way ? -std::ilogb(steep)
                                                           : std::ilogb(steep);
  const vec3 dir =
      scale_by_power_of_two(ray.direction, slip == Slip::direction_only_wrong_way ? k : -k);

  const bool swapped = slip == Slip::denominator_with_origin || slip == Slip::o_and_dir_swapped;
  const real approach =
      slip == Slip::plain_denominator               ? glm::dot(n, dir)
      : swapped                                     ? dot_adaptive(n, ray.origin)
      : slip == Slip::dir_normalized_in_denominator ? dot_adaptive(n, glm::normalize(dir))
      : slip == Slip::denominator_unscaled_normal   ? dot_adaptive(plane.normal, dir)
      : slip == Slip::denominator_unscaled_dir      ? dot_adaptive(n, ray.direction)
                                                    : dot_adaptive(n, dir);
  if (slip == Slip::epsilon_parallel &&
      std::abs(glm::dot(plane.normal, ray.direction)) <= fitted.epsilon)
    return std::nullopt;
  if (slip == Slip::epsilon_parallel_unit &&
      std::abs(dot_accurate(unit_vector_of(plane.normal), unit_vector_of(ray.direction))) <=
          fitted.epsilon_unit)
    return std::nullopt;
  if (approach == 0 || (slip == Slip::back_faces_culled && approach >= 0)) return std::nullopt;
  real offset = dot_minus_adaptive(n, ray.origin, d);  // n.o - d
  if (slip == Slip::plain_numerator) offset = glm::dot(n, ray.origin) - d;
  if (slip == Slip::rounded_numerator) offset = dot_accurate(n, ray.origin) - d;
  if (slip == Slip::adaptive_numerator) offset = dot_adaptive(n, ray.origin) - d;
  if (slip == Slip::sign) offset = -offset;
  if (slip == Slip::plus_d_convention) offset = dot_minus_adaptive(n, ray.origin, -d);
  if (slip == Slip::distance_forgotten) offset = dot_adaptive(n, ray.origin);
  if (slip == Slip::o_and_dir_swapped || slip == Slip::numerator_with_direction)
    offset = dot_minus_adaptive(n, dir, d);
  if (slip == Slip::numerator_unscaled_normal)
    offset = dot_minus_adaptive(plane.normal, ray.origin, d);
  if (slip == Slip::quotient_inverted && offset == 0) return std::nullopt;
  if (slip == Slip::origin_in_plane_refused && offset == 0) return std::nullopt;
  real t_solved = slip == Slip::quotient_inverted ? -approach / offset : -offset / approach;
  if (slip == Slip::t_in_float) t_solved = real(float(t_solved));
  real t = slip == Slip::t_unscaled_wrong_way ? std::ldexp(t_solved, k)
           : slip == Slip::t_not_unscaled     ? t_solved
                                              : std::ldexp(t_solved, -k);
  if (slip == Slip::direction_normalized) t *= std::ldexp(glm::length(dir), k);
  const real tested = slip == Slip::interval_on_scaled_t ? t_solved : t;
  bool accepted = interval.contains(tested);
  if (slip == Slip::abs_t) accepted = interval.contains(std::abs(t));
  if (slip == Slip::interval_ignored) accepted = t > 0;
  if (slip == Slip::t_at_least_zero) accepted = t >= 0;
  if (slip == Slip::open_ends) accepted = t > interval.min && t < interval.max;
  if (slip == Slip::closed_ends) accepted = t >= interval.min && t <= interval.max;
  if (slip == Slip::max_ignored)
    accepted = interval.min_end == End::closed ? t >= interval.min : t > interval.min;
  if (slip == Slip::min_end_for_both || slip == Slip::max_end_for_both) {
    const End end = slip == Slip::min_end_for_both ? interval.min_end : interval.max_end;
    accepted = (end == End::closed ? t >= interval.min : t > interval.min) &&
               (end == End::closed ? t <= interval.max : t < interval.max);
  }
  if (!accepted || (!std::isfinite(t) && slip != Slip::infinite_t_accepted)) return std::nullopt;

  const vec3 unit = unit_vector_of(n);
  Hit hit{t, ray.origin + t_solved * dir, unit, approach < 0};
  if (slip == Slip::point_origin_forgotten) hit.point = t_solved * dir;
  if (slip == Slip::point_minus) hit.point = ray.origin - t_solved * dir;
  if (slip == Slip::point_t_with_scaled_dir) hit.point = ray.origin + t * dir;
  if (slip == Slip::point_scaled_t_with_dir) hit.point = ray.origin + t_solved * ray.direction;
  if (slip == Slip::point_along_normal) hit.point = ray.origin + t * plane.normal;
  if (slip == Slip::point_along_unit_dir)
    hit.point = ray.origin + t * unit_vector_of(ray.direction);
  if (slip == Slip::normal_over_n_dot_n)
    hit.normal = plane.normal / glm::dot(plane.normal, plane.normal);
  if (slip == Slip::front_face_t_positive) hit.front_face = t > 0;
  if (slip == Slip::front_face_plain_dot)
    hit.front_face = glm::dot(plane.normal, ray.direction) < 0;
  if (slip == Slip::raw_normal) hit.normal = plane.normal;
  if (slip == Slip::scaled_normal) hit.normal = n;
  if (slip == Slip::normal_towards_ray && approach > 0) hit.normal = -unit;
  if (slip == Slip::normal_reversed) hit.normal = -unit;
  if (slip == Slip::normal_from_direction) hit.normal = unit_vector_of(ray.direction);
  if (slip == Slip::front_face_inverted) hit.front_face = approach > 0;
  if (slip == Slip::front_face_origin_side) hit.front_face = offset > 0;
  if (slip == Slip::front_face_always_true) hit.front_face = true;
  const bool glm_normal = slip == Slip::glm_normalize || slip == Slip::glm_normalize_dropped ||
                          slip == Slip::glm_normalize_front;
  if (glm_normal) {
    hit.normal = glm::normalize(plane.normal);
    if (slip == Slip::glm_normalize_front) hit.front_face = glm::dot(hit.normal, ray.direction) < 0;
    if (slip == Slip::glm_normalize_dropped && !is_finite(hit.normal)) return std::nullopt;
  }
  if (!is_finite(hit.point) || (!glm_normal && !is_finite(hit.normal))) return std::nullopt;
  return hit;
}

struct Slipped {
  Slip slip;
  std::string hint;
};

// In this order: where two models give the same answers, the first names the mistake.
inline const std::vector<Slipped>& intersect_mistakes() {
  static const std::vector<Slipped> mistakes = {
      {Slip::plain_denominator,
       "hint: your t is what the plain n.dir (glm::dot) gives: its terms cancel when the ray "
       "grazes the plane; compute n.dir with rt::dot_adaptive (or rt::dot_accurate); see " +
           k_sec_grazing},
      {Slip::plain_numerator,
       "hint: your t is what the plain d - n.o gives: it cancels when the origin is near the "
       "plane; compute n.o - d with rt::dot_minus_adaptive (or rt::dot_minus_accurate), d "
       "inside the sum, then t = -(n.o - d) / (n.dir); see " +
           k_sec_near},
      {Slip::rounded_numerator,
       "hint: your t is what dot_accurate(n, o) - d gives: n.o is rounded to a double before d "
       "is subtracted, and that rounding is as large as what is left; put d inside the sum: "
       "rt::dot_minus_adaptive(n, o, d); see " +
           k_sec_near},
      {Slip::adaptive_numerator,
       "hint: your t is what dot_adaptive(n, o) - d gives: d is subtracted after the dot "
       "product, outside the compensated sum, so n.o - d cancels when the origin is near the "
       "plane (n.o itself does not cancel, and dot_adaptive rounds it plainly); put d inside "
       "the sum: rt::dot_minus_adaptive(n, o, d); see " +
           k_sec_near},
      {Slip::glm_normalize,
       "hint: your normal is what glm::normalize(n) gives: it squares the components, 1e-170 "
       "squared underflows to 0 (1e170 squared overflows). Use rt::unit_vector_of, which "
       "scales first; see " +
           k_sec_scale},
      {Slip::glm_normalize_front,
       "hint: your normal (and front_face) is what glm::normalize(n) gives: it squares the "
       "components, 1e-170 squared underflows to 0 (1e170 squared overflows). Use "
       "rt::unit_vector_of, which scales first; see " +
           k_sec_scale},
      {Slip::glm_normalize_dropped,
       "hint: you lose the hits whose normal glm::normalize(n) makes NaN: it squares the "
       "components, 1e-170 squared underflows to 0. Use rt::unit_vector_of, which scales "
       "first; see " +
           k_sec_scale},
      {Slip::unguarded_division,
       "hint: your answers are the plain division's, t = (d - n.o) / (n.dir) with the "
       "rejection test t < min || t > max: it lets NaN and an open end through, and n.dir = 0 "
       "(parallel, a miss; 0 / 0 when the ray lies in the plane) gives inf or NaN. Test "
       "n.dir == 0 before dividing, and accept t only if interval.contains(t); see " +
           k_sec_parallel},
      {Slip::sign,
       "hint: your t has the wrong sign, as (n.o - d) / (n.dir) gives: n.(o + t dir) = d gives "
       "t = (d - n.o) / (n.dir); see " +
           k_sec_insert},
      {Slip::plus_d_convention,
       "hint: your t is -(n.o + d) / (n.dir), the formula of the other convention n.x + d = 0; "
       "this course's plane is n.x = d (the floor y = -1 is n = (0, 1, 0), d = -1), so "
       "t = (d - n.o) / (n.dir); see " +
           k_sec_insert},
      {Slip::distance_forgotten,
       "hint: your t is -n.o / (n.dir), as if d were 0: the plane is n.x = d, so "
       "t = (d - n.o) / (n.dir); see " +
           k_sec_insert},
      {Slip::denominator_with_origin,
       "hint: your t divides by n.o where n.dir belongs: n.(o + t dir) = d gives "
       "t = (d - n.o) / (n.dir); see " +
           k_sec_insert},
      {Slip::o_and_dir_swapped,
       "hint: your t is (d - n.dir) / (n.o), o and dir swapped: n.(o + t dir) = d gives "
       "t = (d - n.o) / (n.dir); see " +
           k_sec_insert},
      {Slip::numerator_with_direction,
       "hint: your t is (d - n.dir) / (n.dir): the numerator has n.dir where n.o belongs; "
       "n.(o + t dir) = d gives t = (d - n.o) / (n.dir); see " +
           k_sec_insert},
      {Slip::quotient_inverted,
       "hint: your t is (n.dir) / (d - n.o), the quotient upside down: n.(o + t dir) = d "
       "gives t = (d - n.o) / (n.dir); see " +
           k_sec_insert},
      {Slip::back_faces_culled,
       "hint: you miss every ray that arrives from behind the plane (n.dir > 0), as a "
       "one-sided test (n.dir >= 0 taken for a miss, back faces culled) does: a plane is hit "
       "from both sides, only n.dir == 0 is a miss, and front_face = (n.dir < 0) tells the "
       "side; see " +
           k_sec_side},
      {Slip::normal_normalized_alone,
       "hint: your t is that of the plane (n / |n|).x = d: you made n unit length but kept d; "
       "(n, d) and (s n, s d) are the same plane, so scale d too (or use n as given for t); "
       "see " +
           k_sec_lengths},
      {Slip::dir_normalized_in_denominator,
       "hint: your t is |dir| times the right one, as n.(dir / |dir|) in the denominator "
       "gives (your point o + t dir goes as far): t counts lengths of dir as given, "
       "t = (d - n.o) / (n.dir); see " +
           k_sec_lengths},
      {Slip::direction_normalized,
       "hint: your t is |dir| times the right one: it counts lengths of dir / |dir|, a "
       "distance. t counts lengths of the ray's dir as given (point = o + t dir); see " +
           k_sec_lengths},
      {Slip::t_in_float,
       "hint: your t is the right one rounded to float (about 7 digits): compute t in "
       "rt::real (double) throughout; see " +
           k_sec_insert},
      {Slip::normal_scaled_wrong_way,
       "hint: your answers are those of a normal scaled the wrong way, n 2^+e with "
       "e = ilogb(largest |n_i|): a tiny n becomes tinier (0), a huge one infinite. Scale by "
       "2^-e (std::ldexp(x, -std::ilogb(largest))), n and d alike; see " +
           k_sec_scale},
      {Slip::tiny_normal_not_scaled,
       "hint: your answers are those of a tiny normal used unscaled: for largest |n_i| below "
       "1e-100 the products n.o and n.dir underflow. n and d are scaled by 2^-e when largest "
       "|n_i| is below 1e-100 or above 1e100 (in range only if above 1e-100 && below 1e100); "
       "see " +
           k_sec_scale},
      {Slip::huge_normal_not_scaled,
       "hint: your answers are those of a huge normal used unscaled: for largest |n_i| above "
       "1e100 the products n.o and n.dir overflow. n and d are scaled by 2^-e when largest "
       "|n_i| is below 1e-100 or above 1e100 (in range only if above 1e-100 && below 1e100); "
       "see " +
           k_sec_scale},
      {Slip::normal_scaling_skipped,
       "hint: your answers are those of n and d used as given, never scaled: a tiny normal's "
       "products underflow, a huge one's overflow (an in-range test that is always true, "
       "|| for &&, does that). Scale n and d by 2^-e outside 1e-100 to 1e100; see " +
           k_sec_scale},
      {Slip::numerator_unscaled_normal,
       "hint: your t is what n.o - d gives with the n as given and the scaled d: with n' = n "
       "2^-e and d' = d 2^-e use n' in the numerator too, t = -(n'.o - d') / (n'.dir); see " +
           k_sec_scale},
      {Slip::denominator_unscaled_normal,
       "hint: your t is what n.dir with the n as given gives, under the scaled n'.o - d': "
       "with n' = n 2^-e and d' = d 2^-e use n' in both, t = -(n'.o - d') / (n'.dir); see " +
           k_sec_scale},
      {Slip::denominator_unscaled_dir,
       "hint: your t is what n.dir with the dir as given gives, then t = t' 2^-k as if it "
       "were n.dir': with dir' = dir 2^-k divide by n.dir', then t = t' 2^-k; see " +
           k_sec_scale},
      {Slip::direction_scaled_wrong_way,
       "hint: your answers are those of a direction scaled the wrong way, dir' = dir 2^+k "
       "(k = ilogb(largest |dir_i|)): a tiny dir becomes tinier (0), a huge one infinite. "
       "dir' = dir 2^-k, then t = t' 2^-k; see " +
           k_sec_scale},
      {Slip::distance_not_scaled,
       "hint: your answers are those of n scaled by 2^-e with d left as given: (s n, d) is "
       "another plane; scale d by the same power of two, (s n, s d); see " +
           k_sec_scale},
      {Slip::distance_scaled_wrong_way,
       "hint: your answers are those of n scaled by 2^-e and d by 2^+e, the opposite power: "
       "(s n, d / s) is another plane; scale d by the same power of two as n, (s n, s d); "
       "see " +
           k_sec_scale},
      {Slip::normal_not_scaled,
       "hint: your answers are those of d scaled by 2^-e with n left as given: (n, s d) is "
       "another plane; scale n by the same power of two, n' = n 2^-e, d' = d 2^-e, and use n' "
       "and d' throughout; see " +
           k_sec_scale},
      {Slip::direction_only_wrong_way,
       "hint: your answers are those of dir' = dir 2^+k, the direction scaled with the wrong "
       "sign of k (k = ilogb(largest |dir_i|)) while t = t' 2^-k is undone rightly: a tiny dir "
       "becomes tinier (0), a huge one infinite. dir' = dir 2^-k (std::ldexp(x, -k)), then "
       "t = t' 2^-k; see " +
           k_sec_scale},
      {Slip::direction_not_scaled,
       "hint: your answers are those of n.dir in plain double for a tiny or huge dir: n.dir "
       "underflows to 0 (or overflows); scale the direction by a power of two too, dir' = dir "
       "2^-k, then t = t' 2^-k; see " +
           k_sec_scale},
      {Slip::t_unscaled_wrong_way,
       "hint: your t is t' 2^+k: with dir' = dir 2^-k the ray o + t' dir' is o + t dir for "
       "t = t' 2^-k (std::ldexp(t', -k)), the opposite exponent; see " +
           k_sec_scale},
      {Slip::t_not_unscaled,
       "hint: your t is t', the parameter of the scaled direction dir' = dir 2^-k: the "
       "contract's t counts lengths of dir, t = t' 2^-k; see " +
           k_sec_scale},
      {Slip::interval_on_scaled_t,
       "hint: your interval test is applied to t', the parameter of the scaled direction "
       "dir' = dir 2^-k: the interval is in lengths of dir, test interval.contains(t) with "
       "t = t' 2^-k; see " +
           k_sec_scale},
      {Slip::abs_t,
       "hint: you accept a negative t, a point behind the origin, as if |t| were tested: t < 0 "
       "is on the line, not on the ray. Test interval.contains(t) with t itself; see " +
           k_sec_side},
      {Slip::open_ends,
       "hint: you treat both ends of the interval as open (t > min && t < max): a closed end "
       "includes t = min or t = max. Use interval.contains(t), which reads min_end and "
       "max_end; see " +
           k_sec_hit},
      {Slip::closed_ends,
       "hint: you treat both ends of the interval as closed (t >= min && t <= max): an open "
       "end excludes t = min or t = max. Use interval.contains(t), which reads min_end and "
       "max_end; see " +
           k_sec_hit},
      {Slip::max_ignored,
       "hint: you test only the interval's lower end: a t beyond interval.max counts too. Use "
       "interval.contains(t); see " +
           k_sec_hit},
      {Slip::min_end_for_both,
       "hint: you read min_end for both ends: the upper end is open or closed as "
       "interval.max_end says. Use interval.contains(t); see " +
           k_sec_hit},
      {Slip::max_end_for_both,
       "hint: you read max_end for both ends: the lower end is open or closed as "
       "interval.min_end says. Use interval.contains(t); see " +
           k_sec_hit},
      {Slip::interval_ignored,
       "hint: your answer ignores the interval's ends, as if only t > 0 were tested: accept t "
       "only if interval.contains(t) (open ends exclude, closed ends include); see " +
           k_sec_hit},
      {Slip::t_at_least_zero,
       "hint: your answer ignores the interval's ends, as if only t >= 0 were tested: accept "
       "t only if interval.contains(t) (open ends exclude, closed ends include); see " +
           k_sec_hit},
      {Slip::origin_in_plane_refused,
       "hint: you miss the hit at t = 0 of an origin that lies in the plane (n.o - d = 0): "
       "only n.dir = 0 has no single hit; t = 0 counts when the interval includes 0; see " +
           k_sec_side},
      {Slip::zero_distance_refused,
       "hint: you miss every plane through the world origin: d = 0 is the plane n.x = 0, a "
       "plane like any other. Only a zero or non-finite normal, or a non-finite d, is "
       "degenerate; see " +
           k_sec_hit},
      {Slip::epsilon_parallel,
       "hint: you miss a grazing ray that does meet the plane, as an epsilon test |n.dir| < eps "
       "does: only n.dir == 0 is parallel, a small n.dir is a hit far away; see " +
           k_sec_grazing},
      {Slip::epsilon_parallel_unit,
       "hint: you miss a grazing ray that does meet the plane, as an epsilon test on the "
       "cosine |n.dir| / (|n| |dir|) < eps does: only n.dir == 0 is parallel, a small n.dir is "
       "a hit far away; see " +
           k_sec_grazing},
      {Slip::infinite_t_accepted,
       "hint: your t is not finite: a hit beyond the largest double is a miss by the contract; "
       "test std::isfinite(t) (after t = t' 2^-k); see " +
           k_sec_scale},
      {Slip::point_origin_forgotten,
       "hint: your point is t dir: the origin is not added; the point is o + t dir; see " +
           k_sec_lengths},
      {Slip::point_minus,
       "hint: your point is o - t dir: the ray is r(t) = o + t dir, so the point is o + t dir; "
       "see " +
           k_sec_insert},
      {Slip::point_t_with_scaled_dir,
       "hint: your point is o + t dir' (t with the scaled dir' = dir 2^-k): it mixes the "
       "scales; the point is o + t' dir' = o + t dir; see " +
           k_sec_scale},
      {Slip::point_scaled_t_with_dir,
       "hint: your point is o + t' dir (t' of the scaled dir' = dir 2^-k with dir): it mixes "
       "the scales; the point is o + t' dir' = o + t dir; see " +
           k_sec_scale},
      {Slip::point_along_normal,
       "hint: your point is o + t n, along the plane's normal: the point is on the ray, "
       "o + t dir; see " +
           k_sec_insert},
      {Slip::point_along_unit_dir,
       "hint: your point is o + t dir / |dir|: t counts lengths of dir as given, the point "
       "is o + t dir; see " +
           k_sec_lengths},
      {Slip::normal_over_n_dot_n,
       "hint: your normal is n / (n.n) = n / |n|^2: the unit normal is n / |n| "
       "(rt::unit_vector_of); see " +
           k_sec_lengths},
      {Slip::raw_normal,
       "hint: your normal is the plane's n as given: the hit's normal is the plane's normal "
       "made unit length, n / |n| (rt::unit_vector_of); see " +
           k_sec_lengths},
      {Slip::scaled_normal,
       "hint: your normal is n 2^-e, scaled but not unit length: the hit's normal is n / |n| "
       "(rt::unit_vector_of); see " +
           k_sec_scale},
      {Slip::normal_towards_ray,
       "hint: your normal is flipped to face the ray on the back face: the hit reports the "
       "plane's own unit normal, whichever side the ray comes from; front_face tells the side; "
       "see " +
           k_sec_side},
      {Slip::normal_reversed,
       "hint: your normal is -n / |n|: the hit reports the plane's own unit normal n / |n|, "
       "pointing to the side n points to; see " +
           k_sec_side},
      {Slip::normal_from_direction,
       "hint: your normal is the ray's direction made unit length, dir / |dir|: the hit's "
       "normal is the plane's, n / |n|; see " +
           k_sec_hit},
      {Slip::front_face_inverted,
       "hint: your front_face is inverted: front_face = (n.dir < 0), true when the ray travels "
       "against n, arriving on the side n points to; see " +
           k_sec_side},
      {Slip::front_face_origin_side,
       "hint: your front_face says on which side the origin is (n.o > d); for a hit behind the "
       "origin (t < 0) that is not the side the ray arrives from. front_face = (n.dir < 0); "
       "see " +
           k_sec_side},
      {Slip::front_face_t_positive,
       "hint: your front_face is t > 0, the hit in front of the origin: front_face says from "
       "which side the ray arrives, front_face = (n.dir < 0); see " +
           k_sec_side},
      {Slip::front_face_plain_dot,
       "hint: your front_face is what the plain glm::dot(n, dir) < 0 on n and dir as given "
       "says: for a tiny n and dir the product underflows to 0 (false). Take the sign of the "
       "scaled n'.dir' you divide by; see " +
           k_sec_scale},
      {Slip::front_face_always_true,
       "hint: your front_face is always true: front_face = (n.dir < 0), false when the ray "
       "arrives from behind the plane (n.dir > 0); see " +
           k_sec_side},
  };
  return mistakes;
}

// How far output `o` of a is from b's, 0 for the same; infinite for a hit against a miss.
// t relative to its size; the point relative to the size of the scene (its largest coordinate,
// or the origin's); the normal absolute. Non-finite values equal only the same non-finite.
inline real apart(const HitResult& a, const HitResult& b, const Ray& ray, Output o) {
  if (a.has_value() != b.has_value()) return k_infinity;
  if (!a || o == Output::hit_or_miss) return 0;
  const auto one = [](real x, real y, real size) {
    if (x == y || (std::isnan(x) && std::isnan(y))) return real(0);
    const real r = std::abs(x - y) / size;
    return std::isnan(r) ? k_infinity : r;
  };
  switch (o) {
    case Output::t:
      return one(a->t, b->t, std::max({std::abs(a->t), std::abs(b->t), k_size_floor}));
    case Output::point: {
      const real size = std::max({largest_coordinate(a->point), largest_coordinate(b->point),
                                  largest_coordinate(ray.origin), k_size_floor});
      real worst = 0;
      for (int i = 0; i < 3; ++i) worst = std::max(worst, one(a->point[i], b->point[i], size));
      return worst;
    }
    case Output::normal: {
      real worst = 0;
      for (int i = 0; i < 3; ++i) worst = std::max(worst, one(a->normal[i], b->normal[i], 1));
      return worst;
    }
    default:
      return a->front_face == b->front_face ? 0 : k_infinity;
  }
}

inline real difference(const HitResult& a, const HitResult& b, const Ray& ray) {
  real worst = 0;
  for (Output o :
       {Output::hit_or_miss, Output::t, Output::point, Output::normal, Output::front_face})
    worst = std::max(worst, apart(a, b, ray, o));
  return worst;
}

// Does `modelled` give your value of output o? To the check's tolerance, or to 1% of your
// value's error (a model computes differently from your code; a mistake differs by far more;
// next to a miss or a NaN, to 1e-9); any two non-finite t count as the same symptom.
inline bool reproduces(const HitResult& got, const HitResult& modelled, const HitResult& expected,
                       const Ray& ray, real tolerance, Output o) {
  if (got.has_value() != modelled.has_value()) return false;
  if (!got) return true;
  if (o == Output::t && !std::isfinite(got->t) && !std::isfinite(modelled->t)) return true;
  const real error = apart(got, expected, ray, o);
  constexpr real k_gross = 1e-9;  // next to a miss or a NaN, models differ by rounding only
  return apart(got, modelled, ray, o) <=
         std::max(tolerance, std::isfinite(error) ? k_model_error_share * error : k_gross);
}

inline std::string interval_text(const Interval& i) {
  return std::string(i.min_end == End::closed ? "[" : "(") + num(i.min) + ", " + num(i.max) +
         (i.max_end == End::closed ? "]" : ")");
}

// Short lines (Catch2 wraps at 80 columns, inside a number too): vectors on lines of their own,
// broken after the second component when they are long.
inline std::string vec_text(const vec3& v, int indent) {
  const std::string one = str(v);
  if (int(one.size()) + indent <= 76) return one;
  return "(" + num(v.x) + ", " + num(v.y) + ",\n" + std::string(indent + 1, ' ') + num(v.z) + ")";
}

inline std::string answer_text(const HitResult& h) {
  if (!h) return "a miss";
  return "t = " + num(h->t) + ", front_face = " + (h->front_face ? "true" : "false") +
         ", point and normal\n    " + vec_text(h->point, 4) + "\n    " + vec_text(h->normal, 4);
}

// Your answer, its point or normal shown as "as expected" where it is the expected one to the
// tolerance (the message stays short; the right numbers are on the line above).
inline std::string answer_text(const HitResult& h, const HitResult& expected, const Ray& ray,
                               real tolerance) {
  if (!h || !expected) return answer_text(h);
  const bool point_right = apart(h, expected, ray, Output::point) <= tolerance;
  const bool normal_right = apart(h, expected, ray, Output::normal) <= tolerance;
  std::string text = "t = " + num(h->t) + ", front_face = " + (h->front_face ? "true" : "false");
  if (point_right && normal_right) return text + ", point and normal as expected";
  if (point_right) return text + ", point as expected, normal\n    " + vec_text(h->normal, 4);
  if (normal_right) return text + ", normal as expected, point\n    " + vec_text(h->point, 4);
  return text + ", point and normal\n    " + vec_text(h->point, 4) + "\n    " +
         vec_text(h->normal, 4);
}

inline std::string scene_text(const Scene& s) {
  return "  ray o + t dir, plane n.x = d, interval " + interval_text(s.interval) + "\n    o   " +
         vec_text(s.ray.origin, 8) + "\n    dir " + vec_text(s.ray.direction, 8) + "\n    n   " +
         vec_text(s.plane.normal, 8) + "\n    d   " + num(s.plane.distance);
}

// A few fixed general scenes, regular ones (so that a mistake is named while the hard cases
// are still to do): hits from the front and from behind, misses behind, a hit behind the
// origin in (-inf, inf), t = 4 exactly at closed and open ends, d = 0, an origin in the
// plane, a parallel ray, a direction and normals that are not unit length.
inline const std::vector<Scene>& probes() {
  const Plane tilted{{0.4, 1.2, -0.3}, -0.7}, other{{0.3, 1.1, -0.2}, 0.8};
  const Plane exact{{1, 2, 2}, -3};                   // t = 4 for the ray below
  const Ray oblique{{1, 1, 1}, {-0.5, -0.5, -0.25}};  // n.o = 5, n.dir = -2
  static const std::vector<Scene> all = {
      {{{1, 2, 3}, {-0.3, -0.8, -0.2}}, tilted},
      {{{0.5, -3, 2}, {0.2, 1.5, -0.3}}, other},
      {{{1, 2, 3}, {0.3, 0.8, 0.2}}, tilted},
      {{{1, 2, 3}, {0.3, 0.8, 0.2}}, tilted, Interval::closed(-k_infinity, k_infinity)},
      {{{0.5, -3, 2}, {-0.2, -1.5, 0.3}}, other, Interval::closed(-k_infinity, k_infinity)},
      {oblique, exact, Interval::closed(0, 4)},
      {oblique, exact, Interval::open(0, 4)},
      {oblique, exact, Interval::closed(4, 10)},
      {oblique, exact, Interval::open(4, 10)},
      {oblique, exact, Interval::open(0, 3.5)},
      {{{1, 2, 3}, {-0.3, -0.8, -0.2}}, Plane{{0.4, 1.2, -0.3}, 0}},
      {{{1, 2, 1}, {0.3, 0.5, -0.2}}, Plane{{0.5, 1, -1.5}, 1}, Interval::closed(0, 1)},
      {{{1, -1, 0.5}, {2, 0.5, 1}}, Plane{{0.5, 1, -1.5}, 3}},
      {{{1, 2, 3}, {-2.25, -6, -1.5}}, Plane{{2, 6, -1.5}, -3.5}},
  };
  return all;
}

// A wrong t (or point) off by an exact power of two: a scaling step done the wrong way.
inline std::string power_of_two_hint(real got, real expected, const std::string& what) {
  if (!(got != 0 && expected != 0 && std::isfinite(got) && std::isfinite(expected))) return "";
  const real ratio = got / expected;
  if (!(ratio > 0)) return "";
  const int e = std::ilogb(ratio);
  if (std::abs(e) < 3 || std::abs(std::ldexp(ratio, -e) - 1) > k_power_of_two_tolerance) return "";
  return "your " + what + " is exactly 2^" + std::to_string(e) +
         " times the right one: a power of two of the scaling (dir' = dir 2^-k, t = t' 2^-k; "
         "n and d by 2^-e) applied the wrong way or not undone";
}

// A case as a check saw it: the scene, your answer, the contract's.
struct SeenCase {
  Scene scene;
  HitResult got, expected;
};

// The sign of n.dir, exactly (n and dir scaled to about 1 first, so that nothing underflows).
inline int approach_sign(const Scene& s) {
  const real n_size = largest_coordinate(s.plane.normal);
  const real dir_size = largest_coordinate(s.ray.direction);
  if (!(n_size > 0) || !(dir_size > 0) || !std::isfinite(n_size) || !std::isfinite(dir_size))
    return 0;
  const real a = dot_accurate(scale_by_power_of_two(s.plane.normal, -std::ilogb(n_size)),
                              scale_by_power_of_two(s.ray.direction, -std::ilogb(dir_size)));
  return a > 0 ? 1 : a < 0 ? -1 : 0;
}

// A kind of case a slip may single out: a failing set that is exactly the cases of one kind
// says where the slip is ("you miss exactly the rays from behind"), without guessing which.
struct CaseKind {
  std::string name;  // after "the hits ...": "from behind the plane (n.dir > 0)"
  std::string look;  // what to look at, true whatever the slip
  std::string section;
  std::function<bool(const SeenCase&)> has;
};

inline const std::vector<CaseKind>& case_kinds() {
  const auto size_of = [](const vec3& v) { return largest_coordinate(v); };
  const auto tiny = [=](const vec3& v) { return size_of(v) <= k_min_unscaled; };
  const auto huge = [=](const vec3& v) { return size_of(v) >= k_max_unscaled; };
  const auto expected_t = [](const SeenCase& c, auto&& has) {
    return c.expected && has(c.expected->t, c.scene.interval);
  };
  static const std::vector<CaseKind> kinds = {
      {"from behind the plane (n.dir > 0)",
       "a plane is hit from both sides; only n.dir == 0 is a miss, front_face tells the side",
       k_sec_side, [](const SeenCase& c) { return approach_sign(c.scene) > 0; }},
      {"from the front (n.dir < 0)",
       "front_face = (n.dir < 0), and the test for a miss: only n.dir == 0 is one, a plane is hit "
       "from both sides",
       k_sec_side, [](const SeenCase& c) { return approach_sign(c.scene) < 0; }},
      {"on a tiny normal (largest |n_i| below 1e-100)",
       "the step that scales n and d (and every use of the scaled n')", k_sec_scale,
       [=](const SeenCase& c) { return tiny(c.scene.plane.normal); }},
      {"on a huge normal (largest |n_i| above 1e100)",
       "the step that scales n and d (and every use of the scaled n')", k_sec_scale,
       [=](const SeenCase& c) { return huge(c.scene.plane.normal); }},
      {"on a normal to scale (largest |n_i| below 1e-100 or above 1e100)",
       "the step that scales n and d (and every use of the scaled n')", k_sec_scale,
       [=](const SeenCase& c) { return tiny(c.scene.plane.normal) || huge(c.scene.plane.normal); }},
      {"with a tiny direction (largest |dir_i| below 1e-100)",
       "the step that scales dir (dir' = dir 2^-k) and t back (t = t' 2^-k)", k_sec_scale,
       [=](const SeenCase& c) { return tiny(c.scene.ray.direction); }},
      {"with a huge direction (largest |dir_i| above 1e100)",
       "the step that scales dir (dir' = dir 2^-k) and t back (t = t' 2^-k)", k_sec_scale,
       [=](const SeenCase& c) { return huge(c.scene.ray.direction); }},
      {"with a direction to scale (largest |dir_i| below 1e-100 or above 1e100)",
       "the step that scales dir (dir' = dir 2^-k) and t back (t = t' 2^-k)", k_sec_scale,
       [=](const SeenCase& c) {
         return tiny(c.scene.ray.direction) || huge(c.scene.ray.direction);
       }},
      {"where n.dir in plain double underflows (|n| |dir| below 1e-290)",
       "n.dir on the scaled n' and dir'", k_sec_scale,
       [=](const SeenCase& c) {
         const real a = size_of(c.scene.plane.normal), b = size_of(c.scene.ray.direction);
         return a > 0 && b > 0 && std::ilogb(a) + std::ilogb(b) < -963;
       }},
      {"at t < 0 (behind the origin)", "t < 0 counts where the interval includes it", k_sec_side,
       [=](const SeenCase& c) {
         return expected_t(c, [](real t, const Interval&) { return t < 0; });
       }},
      {"at t = 0 (the origin in the plane)", "t = 0 counts where the interval includes 0",
       k_sec_side,
       [=](const SeenCase& c) {
         return expected_t(c, [](real t, const Interval&) { return t == 0; });
       }},
      {"at t <= 0 (behind the origin, or at it)",
       "t <= 0 counts where the interval includes it: only the interval decides", k_sec_side,
       [=](const SeenCase& c) {
         return expected_t(c, [](real t, const Interval&) { return t <= 0; });
       }},
      {"at a closed end of the interval", "a closed end includes its t (interval.contains)",
       k_sec_hit,
       [=](const SeenCase& c) {
         return expected_t(c, [](real t, const Interval& i) {
           return (t == i.min && i.min_end == End::closed) ||
                  (t == i.max && i.max_end == End::closed);
         });
       }},
      {"in a bounded interval (max < inf)", "the upper end, as interval.max_end says", k_sec_hit,
       [](const SeenCase& c) { return c.scene.interval.max < k_infinity; }},
      {"on a plane through the world origin (d = 0)", "d = 0 is a plane like any other", k_sec_hit,
       [](const SeenCase& c) { return c.scene.plane.distance == 0; }},
      {"on a normal that is not unit length (|n| != 1)", "every place |n| enters (n / |n|)",
       k_sec_lengths,
       [](const SeenCase& c) {
         return std::abs(glm::length(c.scene.plane.normal) - 1) > k_not_unit_length;
       }},
      {"with a direction that is not unit length (|dir| != 1)",
       "every place |dir| enters: t counts lengths of dir as given", k_sec_lengths,
       [](const SeenCase& c) {
         return std::abs(glm::length(c.scene.ray.direction) - 1) > k_not_unit_length;
       }},
  };
  return kinds;
}

// Which cases output o is wrong in, among those where it can be: "you miss exactly the hits
// from behind the plane (n.dir > 0), 9 of 21 hits; every other hit is right". Empty when the
// wrong ones are not exactly one kind (or every case of their population is wrong).
struct Characterised {
  std::string text, section;
  bool exact = false;  // exactly the cases of that kind, not only among them
};
inline Characterised characterise(const std::vector<SeenCase>& all, Output o, bool expected_hit,
                                  real tolerance) {
  std::vector<const SeenCase*> population;
  std::vector<bool> wrong;
  for (const SeenCase& c : all) {
    if (o == Output::hit_or_miss) {
      if (c.expected.has_value() != expected_hit) continue;
      population.push_back(&c);
      wrong.push_back(c.got.has_value() != c.expected.has_value());
    } else {
      if (!c.got || !c.expected) continue;
      population.push_back(&c);
      wrong.push_back(!(apart(c.got, c.expected, c.scene.ray, o) <= tolerance));
    }
  }
  const auto count = [](const std::vector<bool>& v) {
    return int(std::count(v.begin(), v.end(), true));
  };
  const int failing = count(wrong);
  if (failing == 0 || failing == int(population.size())) return {};
  for (const CaseKind& kind : case_kinds()) {
    bool exact = true;
    for (std::size_t i = 0; i < population.size() && exact; ++i)
      exact = kind.has(*population[i]) == wrong[i];
    if (!exact) continue;
    const std::string of =
        " (" + std::to_string(failing) + " of " + std::to_string(population.size());
    std::string text;
    if (o == Output::hit_or_miss && expected_hit)
      text = "you miss exactly the hits " + kind.name + of + " hits); every other hit is right";
    else if (o == Output::hit_or_miss)
      text = "you return a hit exactly for the misses " + kind.name + of +
             " misses); every other miss is right";
    else
      text = "your " + std::string(output_name(o)) + " is wrong exactly for the hits " + kind.name +
             of + " hits), right for every other";
    return {text + ". Look at " + kind.look, kind.section, true};
  }
  // Not exactly one kind: the smallest kind that holds every wrong case, if it is not all.
  const CaseKind* smallest = nullptr;
  int smallest_size = int(population.size());
  for (const CaseKind& kind : case_kinds()) {
    if (kind.name.find("not unit length") != std::string::npos) continue;  // most cases are
    int size = 0;
    bool holds = true;
    for (std::size_t i = 0; i < population.size() && holds; ++i) {
      const bool has = kind.has(*population[i]);
      size += has;
      holds = has || !wrong[i];
    }
    if (holds && size < smallest_size) smallest = &kind, smallest_size = size;
  }
  // Most of that kind must be wrong: a few wrong cases are in many kinds by chance. And enough
  // cases must lie outside it, all right, to show that the kind matters: in a set that is
  // nearly all of one kind (all from the front, say) "every other is right" says nothing.
  if (!smallest || 2 * failing < smallest_size) return {};
  if (real(int(population.size()) - smallest_size) < k_kind_contrast * real(population.size()))
    return {};
  const std::string of =
      " (" + std::to_string(failing) + " of the " + std::to_string(smallest_size) + " such fail";
  std::string text;
  if (o == Output::hit_or_miss && expected_hit)
    text = "every hit you miss is one " + smallest->name + of + "; every other hit is right)";
  else if (o == Output::hit_or_miss)
    text = "every miss you call a hit is one " + smallest->name + of + ")";
  else
    text = "every hit with a wrong " + std::string(output_name(o)) + " is one " + smallest->name +
           of + "; every other is right)";
  return {text + ". Look at " + smallest->look, smallest->section};
}

// Where your point is: on the ray at another s (o + s dir), along the normal, on the plane but
// off the ray, or on neither.
inline std::string point_relation(const Scene& s, const Hit& got, const Hit& expected) {
  const vec3& o = s.ray.origin;
  const vec3& dir = s.ray.direction;
  const vec3 off = got.point - o;
  const real size = std::max({largest_coordinate(got.point), largest_coordinate(o), k_size_floor});
  constexpr real k_on = 1e-9;  // on a line or the plane, to far more than the check's tolerance
  const auto along = [&](const vec3& v, real& k) {
    if (!(glm::dot(v, v) > 0) || !is_finite(v)) return false;
    k = glm::dot(off, v) / glm::dot(v, v);
    return is_finite(off - k * v) && largest_coordinate(off - k * v) <= k_on * size;
  };
  real k = 0;
  if (along(dir, k)) {
    const std::string relation = rt::test::looks_like(
        k, got.t, "s", {{"|dir|", glm::length(dir)}, {"|n|", glm::length(s.plane.normal)}});
    return "your point is o + s dir with s = " + num(k) + ", not s = t = " + num(got.t) +
           (relation.empty() ? "" : " (" + relation + ")");
  }
  if (along(s.plane.normal, k))
    return "your point is o + s n, along the normal n (s = " + num(k) +
           "): the point is on the ray, o + t dir";
  const real n_size = largest_coordinate(s.plane.normal);
  const vec3 unit = unit_vector_of(s.plane.normal);
  const real off_plane =
      n_size > 0 ? dot_accurate(unit, got.point) - dot_accurate(unit, expected.point) : k_infinity;
  if (std::abs(off_plane) <= k_on * size)
    return "your point lies on the plane, but not on the ray o + s dir for any s: the point "
           "is o + t dir";
  return "your point lies neither on the ray o + s dir nor on the plane: the point is o + t dir";
}

// When no model gives your answers: which cases are wrong, how your value relates to the
// right one, else which output is wrong, with the numbers, and where to read.
inline std::string property_hint(const Scene& s, const HitResult& expected, const HitResult& got,
                                 Output o, const std::vector<SeenCase>& all, real tolerance) {
  const Interval& i = s.interval;
  const auto at_end = [&](real t, bool lower) {
    return std::string(lower ? "lower" : "upper") + " end " + num(lower ? i.min : i.max) + ", " +
           ((lower ? i.min_end : i.max_end) == End::closed ? "closed: it includes t = "
                                                           : "open: it excludes t = ") +
           num(t);
  };
  const Characterised kind = characterise(all, o, expected.has_value(), tolerance);
  if (o == Output::hit_or_miss && !kind.text.empty())
    return "hint: " + kind.text + "; see " + kind.section;
  if (o == Output::hit_or_miss && expected) {
    std::string why = "this ray meets the plane at t = " + num(expected->t) +
                      ", inside the interval " + interval_text(i) + ": a hit; you return a miss";
    if (expected->t == i.min || expected->t == i.max)
      why += ". t is the interval's " + at_end(expected->t, expected->t == i.min);
    else if (expected->t == 0)
      why += ". t = 0: the origin lies in the plane";
    return "hint: " + why +
           ". A miss is only n.dir = 0, a t outside the interval or "
           "degenerate input; see " +
           k_sec_hit;
  }
  if (o == Output::hit_or_miss) {
    std::string why = "expected a miss, you return a hit at t = " + num(got->t);
    const real approach = glm::dot(s.plane.normal, s.ray.direction);
    if (approach == 0)
      why += ": n.dir = 0, the ray is parallel to the plane: test n.dir == 0 before dividing";
    else if (!std::isfinite(got->t))
      why += ": a t that is not finite is a miss";
    else if (got->t == i.min || got->t == i.max)
      why += ", the interval's " + at_end(got->t, got->t == i.min);
    else if (got->t < i.min)
      why += ", below the interval's lower end " + num(i.min) +
             (got->t < 0 ? " (t < 0 is behind the origin, on the line, not on the ray)" : "");
    else if (got->t > i.max)
      why += ", beyond the interval's upper end " + num(i.max);
    else
      why += ", inside " + interval_text(i) +
             ", but the line meets the plane elsewhere (or the "
             "input is degenerate)";
    return "hint: " + why + "; a hit counts only if interval.contains(t); see " + k_sec_side;
  }
  const std::vector<rt::test::Quantity> lengths = {{"|dir|", glm::length(s.ray.direction)},
                                                   {"|n|", glm::length(s.plane.normal)}};
  // How your value relates to the right one (a factor, float, a sign), when it does.
  std::string relation;
  if (o == Output::t) {
    relation = power_of_two_hint(got->t, expected->t, "t");
    if (relation.empty()) relation = rt::test::looks_like(got->t, expected->t, "t", lengths);
  }
  if (o == Output::normal)
    relation = rt::test::looks_like(got->normal, expected->normal, "normal", lengths);
  // "only your point is wrong (t, normal and front_face are right)", or the kind of case: one
  // that holds only some of the wrong cases only where nothing better is known.
  const bool use_kind = !kind.text.empty() && (kind.exact || relation.empty());
  // which_wrong is empty when every output is within the tolerance but the check is tighter:
  // then the hint starts with the relation, never with an empty clause.
  const std::string wrong =
      use_kind ? kind.text : rt::test::which_wrong(*got, *expected, tolerance);
  const std::string which = wrong.empty() ? "" : wrong + "; ";
  const std::string section = use_kind ? kind.section : "";
  if (o == Output::t) {
    if (relation.empty())
      relation = "your t = " + num(got->t) +
                 " does not solve n.(o + t dir) = d; the right t = " + num(expected->t);
    return "hint: " + which + relation + "; see " + (section.empty() ? k_sec_insert : section);
  }
  if (o == Output::point) {
    // Where dir is along n, o + s dir and o + s n are the same line: explain another case.
    const auto along_normal = [](const Scene& c) {
      const vec3 a = unit_vector_of(c.ray.direction), b = unit_vector_of(c.plane.normal);
      return largest_coordinate(glm::cross(a, b)) <= k_along_tolerance;
    };
    const SeenCase* shown = nullptr;
    if (along_normal(s))
      for (const SeenCase& c : all)
        if (c.got && c.expected && !along_normal(c.scene) &&
            !(apart(c.got, c.expected, c.scene.ray, Output::point) <= tolerance)) {
          shown = &c;
          break;
        }
    relation = shown ? "where dir is not along n (o " + str(shown->scene.ray.origin) + ", dir " +
                           str(shown->scene.ray.direction) + "), " +
                           point_relation(shown->scene, *shown->got, *shown->expected)
                     : point_relation(s, *got, *expected);
    return "hint: " + which + relation + "; see " + (section.empty() ? k_sec_lengths : section);
  }
  if (o == Output::normal) {
    if (relation.empty())
      relation = "your normal is not the plane's unit normal n / |n| = " + str(expected->normal);
    return "hint: " + which + relation + "; see " + (section.empty() ? k_sec_hit : section);
  }
  return "hint: " + which + "your front_face is " + (got->front_face ? "true" : "false") +
         " where n.dir " + (approach_sign(s) < 0 ? "< 0" : "> 0") +
         ": front_face = (n.dir < 0); see " + (section.empty() ? k_sec_side : section);
}

// Where no model explains your answers: the page's formula with one of its parts replaced,
// fitted to every regular case (normal and direction in range, n.dir != 0): your hits and
// misses, your t, your front_face. Only what reproduces all of them is named.
struct Regular {
  const SeenCase* c;
  real A, B, d, oo, od, dd, nn, n_len, dir_len, t;  // n.o, n.dir, d, o.o, o.dir, ...
};
inline std::vector<Regular> regular_cases(const std::vector<SeenCase>& all) {
  std::vector<Regular> out;
  for (const SeenCase& c : all) {
    const Ray& r = c.scene.ray;
    const Plane& p = c.scene.plane;
    const real a = largest_coordinate(p.normal), b = largest_coordinate(r.direction);
    if (!is_finite(r.origin) || !std::isfinite(p.distance) ||
        !(a > k_min_unscaled && a < k_max_unscaled) ||
        !(b > k_min_unscaled && b < k_max_unscaled) ||
        largest_coordinate(r.origin) > k_max_regular_origin)
      continue;
    const auto exact = reference_plane_t(r, p);
    if (!exact) continue;
    out.push_back({&c, dot_accurate(p.normal, r.origin), dot_accurate(p.normal, r.direction),
                   p.distance, dot_accurate(r.origin, r.origin),
                   dot_accurate(r.origin, r.direction), dot_accurate(r.direction, r.direction),
                   dot_accurate(p.normal, p.normal), glm::length(p.normal),
                   glm::length(r.direction), real(*exact)});
  }
  return out;
}

inline bool same_t(real got, real fitted) {
  constexpr real k_fit = 1e-9;  // the fitted formula and your code round differently
  return got == fitted ||
         std::abs(got - fitted) <= k_fit * std::max(std::abs(fitted), k_size_floor);
}

// Your hits, misses and t are those of t = formula (with the interval test as it should be),
// or your hits and misses those of another interval test on the right t.
inline std::string fit_t_hint(const std::vector<SeenCase>& all) {
  const std::vector<Regular> cases = regular_cases(all);
  struct Formula {
    std::string text;
    std::function<real(const Regular&)> t;
  };
  std::vector<Formula> formulas;
  const std::vector<std::pair<std::string, std::function<real(const Regular&)>>> tops = {
      {"d - n.o", [](const Regular& r) { return r.d - r.A; }},
      {"d + n.o", [](const Regular& r) { return r.d + r.A; }},
      {"n.o - d", [](const Regular& r) { return r.A - r.d; }},
      {"-(n.o + d)", [](const Regular& r) { return -(r.A + r.d); }},
      {"d", [](const Regular& r) { return r.d; }},
      {"-n.o", [](const Regular& r) { return -r.A; }},
      {"n.o", [](const Regular& r) { return r.A; }},
      {"d - n.dir", [](const Regular& r) { return r.d - r.B; }},
      {"d - o.o", [](const Regular& r) { return r.d - r.oo; }},
      {"d - o.dir", [](const Regular& r) { return r.d - r.od; }},
      {"d |n| - n.o", [](const Regular& r) { return r.d * r.n_len - r.A; }},
      {"d / |n| - n.o", [](const Regular& r) { return r.d / r.n_len - r.A; }}};
  const std::vector<std::pair<std::string, std::function<real(const Regular&)>>> bottoms = {
      {"n.dir", [](const Regular& r) { return r.B; }},
      {"n.o", [](const Regular& r) { return r.A; }},
      {"dir.dir", [](const Regular& r) { return r.dd; }},
      {"n.n", [](const Regular& r) { return r.nn; }},
      {"o.dir", [](const Regular& r) { return r.od; }},
      {"|n.dir|", [](const Regular& r) { return std::abs(r.B); }},
      {"|n| |dir|", [](const Regular& r) { return r.n_len * r.dir_len; }},
      {"n.dir / |dir|", [](const Regular& r) { return r.B / r.dir_len; }},
      {"n.dir / |n|", [](const Regular& r) { return r.B / r.n_len; }},
      {"n.dir |dir|", [](const Regular& r) { return r.B * r.dir_len; }},
      {"n.dir |n|", [](const Regular& r) { return r.B * r.n_len; }}};
  for (const auto& [top_text, top] : tops)
    for (const auto& [bottom_text, bottom] : bottoms) {
      if (top_text == "d - n.o" && bottom_text == "n.dir") continue;  // the right one
      const auto f = top, g = bottom;
      formulas.push_back({"(" + top_text + ") / (" + bottom_text + ")",
                          [f, g](const Regular& r) { return f(r) / g(r); }});
    }
  formulas.push_back({"(n.dir) / (d - n.o)", [](const Regular& r) { return r.B / (r.d - r.A); }});
  formulas.push_back(
      {"|(d - n.o) / (n.dir)|", [](const Regular& r) { return std::abs((r.d - r.A) / r.B); }});
  const auto fits = [&](const std::function<real(const Regular&)>& t,
                        const std::function<bool(const Interval&, real)>& accepts) {
    bool some_wrong = false;
    for (const Regular& r : cases) {
      const real tf = t(r);
      const bool hit = std::isfinite(tf) && accepts(r.c->scene.interval, tf);
      if (hit != r.c->got.has_value()) return false;
      if (hit && !same_t(r.c->got->t, tf)) return false;
      some_wrong = some_wrong || r.c->got.has_value() != r.c->expected.has_value() ||
                   (hit && r.c->expected && !same_t(r.c->expected->t, tf));
    }
    return some_wrong;
  };
  const auto contains = [](const Interval& i, real t) { return i.contains(t); };
  for (const Formula& f : formulas)
    if (fits(f.t, contains))
      return "hint: your hits, misses and t are what t = " + f.text +
             " gives: n.(o + t dir) = d gives t = (d - n.o) / (n.dir); see " + k_sec_insert;
  const std::vector<std::pair<std::string, std::function<bool(const Interval&, real)>>> tests = {
      {"interval.contains(-t)", [](const Interval& i, real t) { return i.contains(-t); }},
      {"t > min && t <= max, whatever the ends",
       [](const Interval& i, real t) { return t > i.min && t <= i.max; }},
      {"t >= min && t < max, whatever the ends",
       [](const Interval& i, real t) { return t >= i.min && t < i.max; }},
      {"only the upper end (t <= max or t < max)",
       [](const Interval& i, real t) { return i.max_end == End::closed ? t <= i.max : t < i.max; }},
      {"t != 0 and t > min", [](const Interval& i, real t) { return t != 0 && t > i.min; }}};
  for (const auto& [text, accepts] : tests)
    if (fits([](const Regular& r) { return r.t; }, accepts))
      return "hint: your t is right, but your hits and misses are what the interval test " + text +
             " gives: accept t only if interval.contains(t) (open ends exclude, closed ends "
             "include); see " +
             k_sec_hit;
  return "";
}

inline std::string fit_front_face_hint(const std::vector<SeenCase>& all) {
  const std::vector<Regular> cases = regular_cases(all);
  const std::vector<std::pair<std::string, std::function<bool(const Regular&)>>> rules = {
      {"n.o - d < 0, the origin behind the plane", [](const Regular& r) { return r.A < r.d; }},
      {"n.o - d > 0, the origin in front of the plane", [](const Regular& r) { return r.A > r.d; }},
      {"t < 0", [](const Regular& r) { return r.t < 0; }},
      {"t > 0", [](const Regular& r) { return r.t > 0; }},
      {"d < 0", [](const Regular& r) { return r.d < 0; }},
      {"d > 0", [](const Regular& r) { return r.d > 0; }},
      {"n.o < 0", [](const Regular& r) { return r.A < 0; }},
      {"n.o > 0", [](const Regular& r) { return r.A > 0; }},
      {"o.dir < 0", [](const Regular& r) { return r.od < 0; }},
      {"n.dir > 0", [](const Regular& r) { return r.B > 0; }}};
  for (const auto& [text, rule] : rules) {
    bool some_wrong = false, all_same = true;
    for (const Regular& r : cases) {
      if (!r.c->got || !r.c->expected) continue;
      if (rule(r) != r.c->got->front_face) all_same = false;
      some_wrong = some_wrong || r.c->got->front_face != r.c->expected->front_face;
    }
    if (all_same && some_wrong)
      return "hint: your front_face is what " + text +
             " gives: front_face says from which side the ray arrives, (n.dir < 0); see " +
             k_sec_side;
  }
  return "";
}

// The first output of got that differs from expected beyond the tolerance.
inline std::optional<Output> first_wrong(const HitResult& got, const HitResult& expected,
                                         const Ray& ray, real tolerance) {
  for (Output o :
       {Output::hit_or_miss, Output::t, Output::point, Output::normal, Output::front_face})
    if (!(apart(got, expected, ray, o) <= tolerance)) return o;
  return std::nullopt;
}

// A property over a set of scenes: every answer must be the contract's. One message: how many
// fail, the worst in full, and the mistake that explains your answers.
class SceneCheck {
 public:
  SceneCheck(std::string property, real tolerance)
      : failures_(std::move(property)), tolerance_(tolerance) {}

  // `expected`: the contract's answer where the test knows it better than the reference
  // (scenes scaled by powers of two); by default expected_answer(s).
  void check(const Scene& s, std::optional<HitResult> known = std::nullopt) {
    const HitResult got = intersect(s.ray, s.plane, s.interval);
    const HitResult expected = known ? *known : expected_answer(s);
    seen_.push_back({s, got, expected});
    const real badness = difference(got, expected, s.ray);
    failures_.record(badness <= tolerance_, badness, [&] {
      worst_ = seen_.size() - 1;
      return scene_text(s) + "\n  expected " + answer_text(expected) + "\n  got      " +
             answer_text(got, expected, s.ray, tolerance_) + "\n";
    });
  }
  void check(const Ray& ray, const Plane& plane, const Interval& interval = Interval::in_front()) {
    check(Scene{ray, plane, interval});
  }

  bool none() const { return failures_.none(); }
  std::string report() const {
    if (failures_.none()) return failures_.report();
    return failures_.report() + hint();
  }

 private:
  std::string hint() const {
    const SeenCase& worst = seen_[worst_];
    const Output wrong =
        first_wrong(worst.got, worst.expected, worst.scene.ray, tolerance_).value_or(Output::t);
    std::vector<SeenCase> all = seen_;
    for (const Scene& p : probes())
      all.push_back({p, intersect(p.ray, p.plane, p.interval), expected_answer(p)});
    // A student's epsilon: the largest |n.dir| among the rays missed that meet the plane.
    Fitted fitted;
    for (const SeenCase& c : all)
      if (c.expected && !c.got) {
        fitted.epsilon = std::max(fitted.epsilon,
                                  std::abs(glm::dot(c.scene.plane.normal, c.scene.ray.direction)));
        fitted.epsilon_unit = std::max(
            fitted.epsilon_unit, std::abs(dot_accurate(unit_vector_of(c.scene.plane.normal),
                                                       unit_vector_of(c.scene.ray.direction))));
      }
    const auto explains = [&](const Slipped& m) {
      // It makes the worst case wrong the way yours is ...
      const HitResult mine = model(m.slip, worst.scene, fitted);
      if (apart(mine, worst.expected, worst.scene.ray, wrong) <= tolerance_) return false;
      // ... and gives your answers everywhere: hit or miss, t, the point, and that output.
      for (const SeenCase& c : all) {
        const HitResult answer = model(m.slip, c.scene, fitted);
        for (Output o : {Output::hit_or_miss, Output::t, Output::point, wrong})
          if (!reproduces(c.got, answer, c.expected, c.scene.ray, tolerance_, o)) return false;
      }
      return true;
    };
    for (const Slipped& m : intersect_mistakes())
      if (explains(m)) return m.hint;
    const std::string fitted_hint = wrong == Output::hit_or_miss || wrong == Output::t
                                        ? fit_t_hint(all)
                                    : wrong == Output::front_face ? fit_front_face_hint(all)
                                                                  : "";
    if (!fitted_hint.empty()) return fitted_hint;
    return property_hint(worst.scene, worst.expected, worst.got, wrong, all, tolerance_);
  }

  rt::test::Failures failures_;
  real tolerance_;
  std::vector<SeenCase> seen_;
  std::size_t worst_ = 0;
};

inline void expect_all(const SceneCheck& check) {
  RT_EXPECT(check.none(), [&] { return check.report(); });
}

}  // namespace rt::ch03_test
