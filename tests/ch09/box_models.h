#pragma once
// box_models.h: small models of rt::intersect(ray, box, interval) with one typical mistake
// each, and the check that compares an answer with the contract and names the mistake.
//
// A model is the page's slab test (the reference solution's steps) with one slip in it. On a
// failing case the first model that gives the same answer as your code (a miss, or the same
// span) names the mistake; when none does, the hint says which property fails.
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "09_acceleration/box.h"
#include "09_acceleration/box_variants.h"
#include "support/rt_test.h"

namespace rt::ch09_test {

using rt::test::num;
using rt::test::str;

inline const std::string k_page = "docs/09_acceleration.md#";
inline const std::string k_sec_slab = k_page + "the-slab-test-derived";
inline const std::string k_sec_zero = k_page + "direction-components-of-0-and--0";
inline const std::string k_sec_fix = k_page + "the-floating-point-trap-and-the-fix";
inline const std::string k_sec_exercise = k_page + "the-exercise-the-slab-test";

enum class Slip {
  none,
  no_swap,             // entry from lo, exit from hi whatever the sign of d
  nan_propagates,      // no d == 0 case, and max(t_near, t_enter): 0 * inf = NaN decides
  face_plane_outside,  // d == 0: o <= lo || o >= hi taken for outside
  strict_empty,        // t_enter < t_exit: a span of one point is a miss
  not_clipped,         // the span not clipped to the interval
  max_for_exit,        // t_exit = max(t_exit, t_far)
  no_enlargement,      // the naive slab test
  divided_by_inverse,  // (b - o) / inv = (b - o) * d
  other_axis_inverse,  // 1 / d of the next axis
  scaled_enlargement,  // t *= 1 -+ slack: shrinks a negative t_exit
  input_unchecked,     // NaN or infinite input not refused
  // the per-axis t
  faces_swapped,  // near face hi for d > 0, lo for d < 0: entries and exits exchanged
  o_minus_face,   // (o - b) * inv: every t negated
  far_is_near,    // t_far from the near face (or t_exit = min with t_near): exits are entries
  hi_is_lo,       // hi_i read as lo_i: a box of zero thickness on every axis
  // combining the axes
  min_for_enter,         // t_enter = min(t_enter, t_near)
  enter_overwritten,     // t_enter = t_near: the last axis's entry
  exit_overwritten,      // t_exit = t_far: the last axis's exit
  enter_starts_at_zero,  // t_enter = 0 (or a tiny positive value) at the start
  // d == 0
  parallel_never_outside,   // o < lo && o > hi (&& for ||), or no test at all
  parallel_bounds_swapped,  // o < hi || o > lo
  parallel_falls_through,   // no continue: 1 / (+-0) = +-inf goes on into the arithmetic
  flat_box_refused,         // !(lo < hi): a box of zero thickness refused
  // the slack
  slack_inward,        // t_enter up, t_exit down
  slack_absolute,      // slack without |t|
  exit_not_enlarged,   // only t_enter moved
  enter_not_enlarged,  // only t_exit moved
  // the clipping
  enter_clipped_by_min,  // min(t_enter, interval.min)
  exit_clipped_by_max,   // max(t_exit, interval.max)
  empty_before_clip,     // t_enter <= t_exit tested before clipping, the clipped span returned
  // t < 0 refused by the slab test itself, and the empty test before the slack
  exit_behind_refused,   // || t_exit < 0: a box behind the origin missed whatever the interval
  enter_behind_refused,  // || t_enter < 0: an origin inside the box (or a box behind) missed
  empty_before_slack,    // t_enter <= t_exit tested before the ends are moved outward
  // one term of a line: an axis, a face, a variable of the same type
  parallel_lo_only,               // d == 0: only o < lo refused
  parallel_hi_only,               // d == 0: only o > hi refused
  two_axes,                       // the loop over x and y only
  axes_from_one,                  // the loop over y and z only
  near_is_far,                    // t_near from the far face: entries are exits
  origin_other_axis,              // o of the next axis
  lo_hi_read_swapped,             // lo_i = hi_i of the box and hi_i = lo_i: every box inverted
  exit_starts_at_zero,            // t_exit = 0 at the start
  enter_clipped_by_interval_max,  // max(t_enter, interval.max)
  enter_slack_inward,             // t_enter += slack |t_enter|, t_exit moved out rightly
  exit_slack_inward,              // t_exit -= slack |t_exit|, t_enter moved out rightly
  enter_not_clipped,              // t_exit = min(t_exit, interval.max), t_enter left as it is
  exit_not_clipped,               // t_enter = max(t_enter, interval.min), t_exit left as it is
};

// The models enlarge each end by 2 gamma(3) |t|, gamma(3) = 3 (eps / 2) / (1 - 3 (eps / 2)): the
// bound on the three roundings of (lo_i - o_i) * (1 / d_i), as the reference does (box.h).
inline constexpr real k_model_slack = 2 * (3 * k_epsilon / 2) / (1 - 3 * k_epsilon / 2);

// The page's slab test with one slip.
inline std::optional<BoxSpan> model(Slip slip, const Ray& ray, const Box& box,
                                    const Interval& interval) {
  if (slip == Slip::no_enlargement) return intersect_naive(ray, box, interval);
  if (slip != Slip::input_unchecked &&
      (!is_finite(ray.origin) || !is_finite(ray.direction) || !is_finite(box.lo) ||
       !is_finite(box.hi) || std::isnan(interval.min) || std::isnan(interval.max)))
    return std::nullopt;
  real t_enter = slip == Slip::enter_starts_at_zero ? 0 : -k_infinity, t_exit = k_infinity;
  if (slip == Slip::exit_starts_at_zero) t_exit = 0;
  const int first_axis = slip == Slip::axes_from_one ? 1 : 0;
  const int axes = slip == Slip::two_axes ? 2 : 3;
  for (int axis = first_axis; axis < axes; ++axis) {
    const real o = ray.origin[slip == Slip::origin_other_axis ? (axis + 1) % 3 : axis],
               d = ray.direction[axis];
    real lo = box.lo[axis], hi = slip == Slip::hi_is_lo ? box.lo[axis] : box.hi[axis];
    if (slip == Slip::lo_hi_read_swapped) std::swap(lo, hi);
    if (!(lo <= hi) && slip != Slip::input_unchecked) return std::nullopt;
    if (slip == Slip::flat_box_refused && !(lo < hi)) return std::nullopt;
    if (d == 0 && slip != Slip::nan_propagates) {
      const bool outside = slip == Slip::face_plane_outside        ? (o <= lo || o >= hi)
                           : slip == Slip::parallel_never_outside  ? false
                           : slip == Slip::parallel_bounds_swapped ? (o < hi || o > lo)
                           : slip == Slip::parallel_lo_only        ? o < lo
                           : slip == Slip::parallel_hi_only        ? o > hi
                                                                   : (o < lo || o > hi);
      if (outside) return std::nullopt;
      if (slip != Slip::parallel_falls_through) continue;
    }
    const real inverse =
        slip == Slip::other_axis_inverse ? 1 / ray.direction[(axis + 1) % 3] : 1 / d;
    const bool forward = slip == Slip::no_swap || (slip == Slip::faces_swapped ? d < 0 : d > 0);
    const real near_face = slip == Slip::near_is_far ? (forward ? hi : lo) : forward ? lo : hi;
    const real far_face = slip == Slip::far_is_near ? near_face : forward ? hi : lo;
    const auto t_of = [&](real face) {
      return slip == Slip::divided_by_inverse ? (face - o) / inverse
             : slip == Slip::o_minus_face     ? (o - face) * inverse
                                              : (face - o) * inverse;
    };
    const real t_near = t_of(near_face), t_far = t_of(far_face);
    t_enter = slip == Slip::nan_propagates      ? std::max(t_near, t_enter)
              : slip == Slip::min_for_enter     ? std::min(t_enter, t_near)
              : slip == Slip::enter_overwritten ? t_near
                                                : std::max(t_enter, t_near);
    t_exit = slip == Slip::nan_propagates     ? std::min(t_far, t_exit)
             : slip == Slip::max_for_exit     ? std::max(t_exit, t_far)
             : slip == Slip::exit_overwritten ? t_far
                                              : std::min(t_exit, t_far);
  }
  if (slip == Slip::empty_before_slack && !(t_enter <= t_exit)) return std::nullopt;
  if (slip == Slip::scaled_enlargement) {
    t_enter *= 1 - k_model_slack;
    t_exit *= 1 + k_model_slack;
  } else if (slip == Slip::slack_inward) {
    t_enter += k_model_slack * std::abs(t_enter);
    t_exit -= k_model_slack * std::abs(t_exit);
  } else if (slip == Slip::slack_absolute) {
    t_enter -= k_model_slack;
    t_exit += k_model_slack;
  } else if (slip == Slip::enter_slack_inward || slip == Slip::exit_slack_inward) {
    t_enter += (slip == Slip::enter_slack_inward ? 1 : -1) * k_model_slack * std::abs(t_enter);
    t_exit += (slip == Slip::exit_slack_inward ? -1 : 1) * k_model_slack * std::abs(t_exit);
  } else {
    if (slip != Slip::enter_not_enlarged) t_enter -= k_model_slack * std::abs(t_enter);
    if (slip != Slip::exit_not_enlarged) t_exit += k_model_slack * std::abs(t_exit);
  }
  const real enter = slip == Slip::enter_clipped_by_min            ? std::min(t_enter, interval.min)
                     : slip == Slip::enter_clipped_by_interval_max ? std::max(t_enter, interval.max)
                     : slip == Slip::enter_not_clipped             ? t_enter
                                                       : std::max(t_enter, interval.min);
  const real exit = slip == Slip::exit_clipped_by_max ? std::max(t_exit, interval.max)
                    : slip == Slip::exit_not_clipped  ? t_exit
                                                      : std::min(t_exit, interval.max);
  const BoxSpan span = slip == Slip::not_clipped ? BoxSpan{t_enter, t_exit} : BoxSpan{enter, exit};
  const bool empty = slip == Slip::strict_empty        ? !(span.t_enter < span.t_exit)
                     : slip == Slip::empty_before_clip ? !(t_enter <= t_exit)
                                                       : !(span.t_enter <= span.t_exit);
  if (empty) return std::nullopt;
  if (slip == Slip::exit_behind_refused && t_exit < 0) return std::nullopt;
  if (slip == Slip::enter_behind_refused && t_enter < 0) return std::nullopt;
  return span;
}

inline std::string span_text(const std::optional<BoxSpan>& span) {
  return span ? "the span [" + num(span->t_enter) + ", " + num(span->t_exit) + "]" : "a miss";
}

inline std::string interval_text(const Interval& i) {
  return std::string(i.min_end == End::closed ? "[" : "(") + num(i.min) + ", " + num(i.max) +
         (i.max_end == End::closed ? "]" : ")");
}

// Two answers agree: both misses, or both spans with ends equal to a few roundings.
inline bool same_answer(const std::optional<BoxSpan>& a, const std::optional<BoxSpan>& b) {
  if (!a || !b) return !a && !b;
  // A quarter of the reference's slack: about one rounding, so that a span with and one
  // without the enlargement are told apart.
  constexpr real k_same_end_share = k_model_slack / 4;
  // Or both within a few of the smallest normal doubles of 0: a start at 0 or at
  // numeric_limits<real>::min() is the same slip.
  constexpr real k_same_end_near_zero = 4 * std::numeric_limits<real>::min();
  const auto close = [](real x, real y) {
    return x == y || std::abs(x - y) <= k_same_end_share * std::max(std::abs(x), std::abs(y)) ||
           std::abs(x - y) <= k_same_end_near_zero;
  };
  return close(a->t_enter, b->t_enter) && close(a->t_exit, b->t_exit);
}

struct KnownMistake {
  Slip slip;
  std::string hint;
};

inline const std::vector<KnownMistake>& known_mistakes() {
  static const std::vector<KnownMistake> mistakes = {
      {Slip::no_swap,
       "hint: your answer is what entering at lo and leaving at hi gives whatever the sign of "
       "d_i: for d_i < 0 the ray enters the slab at hi_i and leaves at lo_i, so the two t swap; "
       "see " +
           k_sec_slab},
      {Slip::divided_by_inverse,
       "hint: your t is (b - o) * d, not (b - o) / d: you divide by the precomputed inverse "
       "1 / d where you should multiply by it; see " +
           k_sec_slab},
      {Slip::other_axis_inverse,
       "hint: your t uses another axis's 1 / d: t on axis i is (b_i - o_i) * (1 / d_i), each "
       "axis with its own inverse; see " +
           k_sec_slab},
      {Slip::max_for_exit,
       "hint: your t_exit is the largest of the exits: the ray is inside the box only while it "
       "is inside all three slabs, so t_exit = min of the exits (and t_enter = max of the "
       "entries); see " +
           k_sec_slab},
      {Slip::not_clipped,
       "hint: your span is not clipped to the interval: return [max(t_enter, interval.min), "
       "min(t_exit, interval.max)], a miss when that is empty (a box behind the ray too); see " +
           k_sec_exercise},
      {Slip::nan_propagates,
       "hint: you miss a ray that lies in a face's plane (d_i = 0, o_i = lo_i or hi_i). The box "
       "is closed: that ray is inside slab i for every t. Decide d_i == 0 apart (lo_i <= o_i <= "
       "hi_i, ends included): computed as (lo_i - o_i) * (1 / d_i) it is 0 * inf = NaN, and max "
       "or min with a NaN in front returns the NaN; see " +
           k_sec_zero},
      {Slip::face_plane_outside,
       "hint: you miss a ray that lies in a face's plane: the box is closed, so with d_i = 0 "
       "the ray is inside slab i when lo_i <= o_i <= hi_i, ends included; see " +
           k_sec_zero},
      {Slip::strict_empty,
       "hint: you miss a span of a single point (t_enter == t_exit): an edge touched, a box of "
       "zero thickness crossed from an origin in its plane; the span is empty only when "
       "t_enter > t_exit; see " +
           k_sec_exercise},
      {Slip::scaled_enlargement,
       "hint: your enlargement multiplies t by (1 + slack): for a negative t_exit (a box behind "
       "the origin, asked for with an interval below 0) that moves it inward; move each end "
       "outward by slack |t|; see " +
           k_sec_fix},
      {Slip::input_unchecked,
       "hint: NaN or infinite input must be a miss: test the origin, the direction and the box "
       "for finite components (and the interval for NaN) first; max and min with a NaN can "
       "silently drop it; see " +
           k_sec_exercise},
      {Slip::faces_swapped,
       "hint: your near and far faces are swapped: the ray enters slab i through lo_i when "
       "d_i > 0 and through hi_i when d_i < 0 (t_near = ((d_i > 0 ? lo_i : hi_i) - o_i) / d_i); "
       "with them exchanged every entry is an exit and every box is missed; see " +
           k_sec_slab},
      {Slip::o_minus_face,
       "hint: your t's have the wrong sign: t = (b_i - o_i) / d_i, the face minus the origin "
       "(o_i + t d_i = b_i), not (o_i - b_i) / d_i; see " +
           k_sec_slab},
      {Slip::far_is_near,
       "hint: your exits are entries: t_far is computed from the near face again (or t_exit "
       "takes the min with t_near): t_far = ((d_i > 0 ? hi_i : lo_i) - o_i) / d_i, and "
       "t_exit = min(t_exit, t_far); see " +
           k_sec_slab},
      {Slip::hi_is_lo,
       "hint: your answers are those of a box with hi = lo (every slab of zero thickness): "
       "hi_i is read from box.lo (a copy-paste?); see " +
           k_sec_slab},
      {Slip::min_for_enter,
       "hint: your t_enter is the smallest of the entries: the ray is in the box only once it "
       "is in all three slabs, so t_enter = max of the entries (and t_exit = min of the "
       "exits); see " +
           k_sec_slab},
      {Slip::enter_overwritten,
       "hint: your t_enter is the last axis's entry: each axis overwrites it (t_enter = t_near); "
       "keep the largest, t_enter = max(t_enter, t_near); see " +
           k_sec_slab},
      {Slip::exit_overwritten,
       "hint: your t_exit is the last axis's exit: each axis overwrites it (t_exit = t_far); "
       "keep the smallest, t_exit = min(t_exit, t_far); see " +
           k_sec_slab},
      {Slip::enter_starts_at_zero,
       "hint: your t_enter starts at 0 (or another value >= 0, such as "
       "numeric_limits<real>::min(), the smallest positive double), not at -inf: from inside "
       "the box, or with an interval below 0, t_enter is negative; start with t_enter = -inf "
       "and let the clipping to interval.min do the rest; see " +
           k_sec_exercise},
      {Slip::parallel_never_outside,
       "hint: a ray parallel to a slab (d_i = 0) outside it (o_i < lo_i or o_i > hi_i) is a "
       "miss, and you do not refuse it (the test needs || between the two, not &&, or there "
       "is no test at all); see " +
           k_sec_zero},
      {Slip::parallel_lo_only,
       "hint: with d_i = 0 you refuse only o_i < lo_i: a ray parallel to the slab above it "
       "(o_i > hi_i) is a miss too, outside is o_i < lo_i || o_i > hi_i; see " +
           k_sec_zero},
      {Slip::parallel_hi_only,
       "hint: with d_i = 0 you refuse only o_i > hi_i: a ray parallel to the slab below it "
       "(o_i < lo_i) is a miss too, outside is o_i < lo_i || o_i > hi_i; see " +
           k_sec_zero},
      {Slip::two_axes,
       "hint: your answers are those of a slab test over x and y only (axis < 2): the box is "
       "three slabs, loop over axis = 0, 1, 2; see " +
           k_sec_slab},
      {Slip::axes_from_one,
       "hint: your answers are those of a slab test over y and z only (axis from 1): the box "
       "is three slabs, loop over axis = 0, 1, 2; see " +
           k_sec_slab},
      {Slip::near_is_far,
       "hint: your entries are exits: t_near is computed from the far face, the one t_far "
       "uses. The ray enters slab i through lo_i for d_i > 0 and hi_i for d_i < 0, t_near = "
       "((d_i > 0 ? lo_i : hi_i) - o_i) / d_i; see " +
           k_sec_slab},
      {Slip::origin_other_axis,
       "hint: your t uses another axis's o: t on axis i is (b_i - o_i) * (1 / d_i), o, d and "
       "the faces of the same axis; see " +
           k_sec_slab},
      {Slip::lo_hi_read_swapped,
       "hint: you read lo_i from box.hi and hi_i from box.lo: every box is then inverted "
       "(lo_i > hi_i) and refused; see " +
           k_sec_slab},
      {Slip::exit_starts_at_zero,
       "hint: your t_exit starts at 0, so min(t_exit, t_far) is never above 0 and a box in "
       "front is missed: start from t_enter = -inf, t_exit = +inf; see " +
           k_sec_slab},
      {Slip::enter_slack_inward,
       "hint: your t_enter moves inward, up by slack |t_enter| (t_enter += ...): the slack "
       "moves each end outward, t_enter down (t_enter -= slack |t_enter|) and t_exit up; see " +
           k_sec_fix},
      {Slip::exit_slack_inward,
       "hint: your t_exit moves inward, down by slack |t_exit| (t_exit -= ...): the slack "
       "moves each end outward, t_exit up (t_exit += slack |t_exit|) and t_enter down; see " +
           k_sec_fix},
      {Slip::enter_clipped_by_interval_max,
       "hint: your t_enter is clipped with max(t_enter, interval.max): the span starts at "
       "max(t_enter, interval.min), the interval's lower end; see " +
           k_sec_exercise},
      {Slip::parallel_bounds_swapped,
       "hint: with d_i = 0 you refuse rays inside the slab: outside is o_i < lo_i || o_i > "
       "hi_i, lo and hi in their places; see " +
           k_sec_zero},
      {Slip::parallel_falls_through,
       "hint: with d_i = 0 you decide the slab and then go on into the arithmetic with 1 / d_i "
       "= +-inf (d_i > 0 is false for +0, so the near face is hi_i and t_near = +inf): after "
       "the d_i == 0 test, continue with the next axis; see " +
           k_sec_zero},
      {Slip::flat_box_refused,
       "hint: you refuse a box of zero thickness (lo_i == hi_i, a flat triangle's box): only "
       "lo_i > hi_i holds no point, test !(lo_i <= hi_i); see " +
           k_sec_exercise},
      {Slip::slack_inward,
       "hint: your slack moves the ends inward (t_enter up, t_exit down): the span must grow, "
       "t_enter -= slack |t_enter| and t_exit += slack |t_exit|; see " +
           k_sec_fix},
      {Slip::slack_absolute,
       "hint: your slack is absolute (t_enter - slack, t_exit + slack): the rounding error of t "
       "is relative, move each end by slack |t|; see " +
           k_sec_fix},
      {Slip::exit_not_enlarged,
       "hint: only your t_enter is moved outward: t_exit must move up too, by slack |t_exit|; "
       "see " +
           k_sec_fix},
      {Slip::enter_not_enlarged,
       "hint: only your t_exit is moved outward: t_enter must move down too, by slack "
       "|t_enter|; see " +
           k_sec_fix},
      {Slip::enter_clipped_by_min,
       "hint: your t_enter is clipped with min(t_enter, interval.min): the span starts at "
       "max(t_enter, interval.min), the later of the two; see " +
           k_sec_exercise},
      {Slip::exit_clipped_by_max,
       "hint: your t_exit is clipped with max(t_exit, interval.max): the span ends at "
       "min(t_exit, interval.max), the earlier of the two; see " +
           k_sec_exercise},
      {Slip::enter_not_clipped,
       "hint: your t_enter is not clipped to interval.min (t_exit is clipped to interval.max): "
       "the span is [max(t_enter, interval.min), min(t_exit, interval.max)], so a box wholly "
       "before interval.min is a miss; see " +
           k_sec_exercise},
      {Slip::exit_not_clipped,
       "hint: your t_exit is not clipped to interval.max (t_enter is clipped to interval.min): "
       "the span is [max(t_enter, interval.min), min(t_exit, interval.max)], so a box wholly "
       "beyond interval.max is a miss; see " +
           k_sec_exercise},
      {Slip::empty_before_clip,
       "hint: you test t_enter <= t_exit before clipping and return the clipped span "
       "unchecked: test the clipped ends, max(t_enter, interval.min) <= min(t_exit, "
       "interval.max); see " +
           k_sec_exercise},
      {Slip::exit_behind_refused,
       "hint: you miss a box behind the origin (t_exit < 0) even where the interval asks for "
       "t <= 0, as a test t_exit < 0 in the slab test does: only the interval decides which t "
       "count (Interval::in_front() starts at 0 itself); see " +
           k_sec_exercise},
      {Slip::enter_behind_refused,
       "hint: you miss every span with t_enter < 0 (an origin inside the box, a box behind it), "
       "as a test t_enter < 0 in the slab test does: only the interval decides which t count, "
       "and t_enter = max(t_enter, interval.min) clips the rest; see " +
           k_sec_exercise},
      {Slip::empty_before_slack,
       "hint: you test t_enter <= t_exit before moving the ends outward: a ray that grazes an "
       "edge has ends that cross by a rounding error, and it is then missed. Move t_enter down "
       "and t_exit up by 2 gamma(3) |t| first, then clip and compare; see " +
           k_sec_fix},
      {Slip::no_enlargement,
       "hint: your answers are the naive slab test's: rounded t_enter and t_exit compared as "
       "they come miss a ray that grazes an edge; move t_enter down and t_exit up by 2 gamma(3) "
       "|t| first; see " +
           k_sec_fix},
  };
  return mistakes;
}

// When no model reproduces a span: which end is wrong and what it equals among the per-axis
// t's (entries, exits, their negatives), the interval's ends and 0, in the page's symbols.
// A miss where the ray touches the box: the per-axis spans and where they overlap. Empty when
// both ends are right, or when the reference itself misses.
inline std::string locate(const Ray& ray, const Box& box, const Interval& interval,
                          const std::optional<BoxSpan>& got) {
  const std::optional<BoxSpan> right = model(Slip::none, ray, box, interval);
  if (!right || (got && (std::isnan(got->t_enter) || std::isnan(got->t_exit)))) return "";
  const auto near = [](real x, real y) {
    return x == y || std::abs(x - y) <= 4 * k_model_slack * std::max(std::abs(x), std::abs(y));
  };
  const bool enter_ok = got && near(got->t_enter, right->t_enter),
             exit_ok = got && near(got->t_exit, right->t_exit);
  if (enter_ok && exit_ok) return "";
  struct Named {
    std::string name;
    real t;
  };
  std::vector<Named> candidates;
  std::string table;
  const char* axes = "xyz";
  for (int axis = 0; axis < 3; ++axis) {
    const real o = ray.origin[axis], d = ray.direction[axis];
    if (d == 0) continue;
    const std::string i(1, axes[axis]);
    const real t_near = ((d > 0 ? box.lo[axis] : box.hi[axis]) - o) / d;
    const real t_far = ((d > 0 ? box.hi[axis] : box.lo[axis]) - o) / d;
    table +=
        std::string(table.empty() ? "" : ", ") + i + " [" + num(t_near) + ", " + num(t_far) + "]";
    candidates.push_back({"the entry of axis " + i, t_near});
    candidates.push_back({"the exit of axis " + i, t_far});
    candidates.push_back({"minus the entry of axis " + i, -t_near});
    candidates.push_back({"minus the exit of axis " + i, -t_far});
  }
  candidates.push_back({"interval.min", interval.min});
  candidates.push_back({"interval.max", interval.max});
  candidates.push_back({"0", 0});
  const auto which = [&](real t) {
    for (const Named& c : candidates)
      if (near(t, c.t)) return ": it is " + c.name;
    return std::string(": none of the per-axis t's");
  };
  if (!got)
    return "hint: you return a miss, but the three slabs overlap from t = " + num(right->t_enter) +
           " to " + num(right->t_exit) + " within the interval. Per axis [entry, exit]: " + table +
           "; t_enter = max(entries, interval.min), t_exit = min(exits, interval.max), a miss "
           "only when t_enter > t_exit; see " +
           k_sec_slab;
  std::string said = "hint: ";
  if (!enter_ok)
    said += "your t_enter (" + num(got->t_enter) + ") is wrong" + which(got->t_enter) +
            " (the right one is " + num(right->t_enter) + ")";
  if (!exit_ok)
    said += std::string(enter_ok ? "" : "; ") + "your t_exit (" + num(got->t_exit) + ") is wrong" +
            which(got->t_exit) + " (the right one is " + num(right->t_exit) + ")";
  said += enter_ok ? "; your t_enter is right" : exit_ok ? "; your t_exit is right" : "";
  return said + ". Per axis [entry, exit]: " + table +
         "; t_enter = max(entries, interval.min), t_exit = min(exits, interval.max); see " +
         k_sec_slab;
}

// The hint for a wrong answer on one case: the first model that reproduces it (on this case
// and on `probes`, so that a model that answers "a miss" is named only when it misses where
// your code does), else `otherwise`.
struct Case {
  Ray ray;
  Box box;
  Interval interval = Interval::in_front();
};

inline std::string diagnose_case(const Case& c, const std::optional<BoxSpan>& got,
                                 const std::vector<Case>& probes, const std::string& otherwise) {
  for (const KnownMistake& m : known_mistakes()) {
    if (!same_answer(model(m.slip, c.ray, c.box, c.interval), got)) continue;
    bool all = true;
    for (const Case& p : probes)
      all = all && same_answer(model(m.slip, p.ray, p.box, p.interval),
                               intersect(p.ray, p.box, p.interval));
    if (all) return m.hint;
  }
  const std::string located = locate(c.ray, c.box, c.interval, got);
  return located.empty() ? otherwise : located;
}

}  // namespace rt::ch09_test
