#pragma once
// spawn_models.h: small models of rt::study::offset_ray_origin with one typical mistake each,
// and the diagnosis that names what a wrong origin did.
//
// The diagnosis tries, in order: the models (exact origins, float or double as the test's);
// then what the origin shows by itself, in the page's symbols: the side it moved to, the line
// it moved along, how far it moved against the box's reach dot(|n|, error), and for each
// coordinate whether it took its one step past the rounding; then the property that fails.
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "08_accuracy_vs_time/spawn.h"
#include "support/rt_test.h"

namespace rt::ch08_test {

using rt::study::V3;

constexpr const char* k_offset_section =
    "docs/08_accuracy_vs_time.md#exercise-the-error-bound-offset";

// --- The typical mistakes --------------------------------------------------------------------
enum class Slip {
  none,
  // the side
  always_along_n,        // distance * n, whatever d
  side_reversed,         // d . n < 0 ? distance : -distance
  side_inclusive,        // d . n >= 0 moves along n: a ray along the surface starts above it
  origin_minus_offset,   // p - offset: the side's sign applied twice
  always_along_minus_n,  // -distance * n, whatever d
  inward_not_moved,      // no offset (origin p) when d . n <= 0
  grazing_is_p,          // origin p when d . n = 0 (an early return, or glm::sign(0) = 0)
  side_by_p,             // the side from p . n, not d . n
  origin_is_offset,      // origin = offset: p left out
  // the line
  along_d,      // offset * d
  along_abs_n,  // offset * |n|
  // the distance
  signed_dot,           // dot(n, error)
  abs_of_dot,           // |dot(n, error)|
  error_length,         // |error|
  largest_error,        // max(error_i)
  error_sum,            // error_x + error_y + error_z: |n| left out
  reach_of_d,           // dot(|d|, error): d for n
  half_reach,           // dot(|n|, error) / 2
  n_squared,            // dot(n * n, error): n_i^2 for |n_i|
  euclid_reach,         // |(|n_i| error_i)|: the length of the products, not their sum
  times_p,              // dot(|n|, error) |p|: the error taken as relative
  plus_epsilon,         // dot(|n|, error) + machine epsilon
  double_reach,         // 2 dot(|n|, error)
  reach_times_epsilon,  // dot(|n|, error) epsilon: error taken as relative, or eps once too often
  reach_of_p,           // dot(|n|, |p|): p where error belongs
  error_squared,        // dot(|n|, error * error)
  distance_in_float,
  absolute_epsilon,  // a fixed 1e-4
  // the step
  no_step,
  step_wrong_way,         // nextafter towards the surface
  step_by_normal_sign,    // the sign of n_i, not of offset_i
  step_every_coordinate,  // also where offset_i = 0
  step_from_p,            // nextafter(p_i, ...): the offset lost
  step_by_d_sign,         // the sign of d_i
  step_in_float,          // nextafter of float(origin_i)
  step_relative_epsilon,  // origin_i +- |origin_i| epsilon
  negative_not_stepped,   // only the coordinates with offset_i > 0 stepped
  step_before_add,        // p stepped, then the offset added
  step_by_epsilon,        // origin_i +- machine epsilon, an absolute length
};

template <class T>
struct SpawnCase {
  V3<T> p, error, n, d;
};

template <class T>
T model_distance(const SpawnCase<T>& s, Slip slip) {
  const T reach = glm::dot(glm::abs(s.n), s.error);
  switch (slip) {
    case Slip::signed_dot:
      return glm::dot(s.n, s.error);
    case Slip::abs_of_dot:
      return std::abs(glm::dot(s.n, s.error));
    case Slip::error_length:
      return glm::length(s.error);
    case Slip::largest_error:
      return std::max(s.error.x, std::max(s.error.y, s.error.z));
    case Slip::error_sum:
      return s.error.x + s.error.y + s.error.z;
    case Slip::reach_of_d:
      return glm::dot(glm::abs(s.d), s.error);
    case Slip::half_reach:
      return reach / T(2);
    case Slip::n_squared:
      return glm::dot(s.n * s.n, s.error);
    case Slip::euclid_reach:
      return glm::length(glm::abs(s.n) * s.error);
    case Slip::times_p:
      return reach * glm::length(s.p);
    case Slip::plus_epsilon:
      return reach + std::numeric_limits<T>::epsilon();
    case Slip::double_reach:
      return reach * T(2);
    case Slip::reach_times_epsilon:
      return reach * std::numeric_limits<T>::epsilon();
    case Slip::reach_of_p:
      return glm::dot(glm::abs(s.n), glm::abs(s.p));
    case Slip::error_squared:
      return glm::dot(glm::abs(s.n), s.error * s.error);
    case Slip::distance_in_float:
      return T(float(reach));
    case Slip::absolute_epsilon:
      return T(study::k_fixed_offset);
    default:
      return reach;
  }
}

// The origin the exercise defines (Slip::none), or the one a mistake gives.
template <class T>
V3<T> model(const SpawnCase<T>& s, Slip slip) {
  const T distance = model_distance(s, slip);
  const T dn = glm::dot(s.d, s.n);
  if ((slip == Slip::inward_not_moved && dn <= T(0)) || (slip == Slip::grazing_is_p && dn == T(0)))
    return s.p;
  const bool along_n = slip == Slip::always_along_n         ? true
                       : slip == Slip::always_along_minus_n ? false
                       : slip == Slip::side_reversed        ? dn < T(0)
                       : slip == Slip::side_inclusive       ? dn >= T(0)
                       : slip == Slip::side_by_p            ? glm::dot(s.p, s.n) > T(0)
                                                            : dn > T(0);
  const V3<T> offset =
      (along_n ? distance : -distance) * (slip == Slip::along_d       ? s.d
                                          : slip == Slip::along_abs_n ? glm::abs(s.n)
                                                                      : s.n);
  V3<T> origin = slip == Slip::origin_minus_offset ? s.p - offset
                 : slip == Slip::origin_is_offset  ? offset
                 : slip == Slip::step_before_add   ? s.p
                                                   : s.p + offset;
  if (slip == Slip::no_step) return origin;
  const T inf = std::numeric_limits<T>::infinity();
  const T up = slip == Slip::step_wrong_way ? -inf : inf;
  const auto step = [&](T from, T towards) {
    if (slip == Slip::step_in_float) return T(std::nextafter(float(from), float(towards)));
    if (slip == Slip::step_by_epsilon)
      return towards > 0 ? from + std::numeric_limits<T>::epsilon()
                         : from - std::numeric_limits<T>::epsilon();
    if (slip == Slip::step_relative_epsilon)
      return towards > 0 ? from + std::abs(from) * std::numeric_limits<T>::epsilon()
                         : from - std::abs(from) * std::numeric_limits<T>::epsilon();
    return std::nextafter(from, towards);
  };
  for (int i = 0; i < 3; ++i) {
    const T moved = slip == Slip::step_by_normal_sign ? s.n[i]
                    : slip == Slip::step_by_d_sign    ? s.d[i]
                                                      : offset[i];
    const T from = slip == Slip::step_from_p ? s.p[i] : origin[i];
    if (moved > T(0) || (slip == Slip::step_every_coordinate && moved == T(0)))
      origin[i] = step(from, up);
    else if (moved < T(0) && slip != Slip::negative_not_stepped)
      origin[i] = step(from, -up);
  }
  return slip == Slip::step_before_add ? origin + offset : origin;
}

inline std::string hint_of(Slip slip) {
  const std::string see = std::string("; see ") + k_offset_section;
  switch (slip) {
    case Slip::none:
      return "";
    case Slip::always_along_n:
      return "hint: your origin moved along +n although d . n < 0: move to the side d points to "
             "(along n when d . n > 0, along -n otherwise)" +
             see;
    case Slip::side_reversed:
      return "hint: your origin moved to the side d points away from: the offset goes along n "
             "when d . n > 0 and along -n otherwise" +
             see;
    case Slip::side_inclusive:
      return "hint: for d . n = 0 exactly your origin moved along +n: the test is d . n > 0 "
             "(strict), a ray along the surface moves along -n" +
             see;
    case Slip::origin_minus_offset:
      return "hint: your origin is p - offset: the offset +-dot(|n|, error) n already points to "
             "d's side, so the origin is p + offset" +
             see;
    case Slip::always_along_minus_n:
      return "hint: your origin moved along -n for every d, also where d . n > 0: move to the "
             "side d points to (along n when d . n > 0, along -n otherwise)" +
             see;
    case Slip::inward_not_moved:
      return "hint: where d . n <= 0 (a ray into the surface, or along it) your origin is p "
             "itself, not moved: such a ray starts below the surface, offset -dot(|n|, error) n "
             "and its step; only the side changes with d" +
             see;
    case Slip::grazing_is_p:
      return "hint: for d . n = 0 exactly your origin is p itself, neither moved nor stepped (an "
             "early return there, or glm::sign(d . n) = 0 as the side's factor): a ray along the "
             "surface moves along -n like one into it" +
             see;
    case Slip::side_by_p:
      return "hint: your side follows p . n (where p is), not d . n: the origin moves along n when "
             "d . n > 0 (the ray leaves along n's side), along -n otherwise" +
             see;
    case Slip::origin_is_offset:
      return "hint: your origin is the offset alone, p left out: origin = p + offset" + see;
    case Slip::along_d:
      return "hint: your origin moved along d, the ray's direction: the offset goes along the "
             "normal, +-dot(|n|, error) n" +
             see;
    case Slip::along_abs_n:
      return "hint: your origin moved along |n| (each n_i made positive): the |.| belongs in the "
             "distance dot(|n|, error) only, the offset goes along n itself" +
             see;
    case Slip::step_from_p:
      return "hint: you stepped p_i, not p_i + offset_i: std::nextafter(p[i], ...) throws the "
             "offset away; step the coordinates of p + offset" +
             see;
    case Slip::signed_dot:
      return "hint: your distance is dot(n, error); the error box reaches dot(|n|, error) along n "
             "(take |n_i|: a negative component of n reaches the box's other corner)" +
             see;
    case Slip::abs_of_dot:
      return "hint: your distance is |dot(n, error)|, the |.| outside the dot: the box reaches "
             "dot(|n|, error) = sum |n_i| error_i along n, the |.| on each n_i" +
             see;
    case Slip::error_length:
      return "hint: your distance is |error|, the length of the error vector: safe but farther "
             "than needed; the box reaches dot(|n|, error) along n" +
             see;
    case Slip::largest_error:
      return "hint: your distance is the largest error component max(error_i), not the box's "
             "reach along n: dot(|n|, error) = sum |n_i| error_i" +
             see;
    case Slip::error_sum:
      return "hint: your distance is error_x + error_y + error_z, the |n_i| left out: the box "
             "reaches dot(|n|, error) = sum |n_i| error_i along n" +
             see;
    case Slip::reach_of_d:
      return "hint: your distance is dot(|d|, error), with the ray's direction d: the box's "
             "reach is along the normal, dot(|n|, error)" +
             see;
    case Slip::n_squared:
      return "hint: your distance is dot(n * n, error) = sum n_i^2 error_i, n_i squared: the box "
             "reaches dot(|n|, error) = sum |n_i| error_i along n, |n_i| not squared" +
             see;
    case Slip::euclid_reach:
      return "hint: your distance is the length of the vector (|n_i| error_i), not the sum of its "
             "components: the box reaches dot(|n|, error) = sum |n_i| error_i along n" +
             see;
    case Slip::times_p:
      return "hint: your distance is dot(|n|, error) times |p|: error is already absolute (a "
             "length in p's units, each error_i bounds |p_i - exact p_i|), not relative to |p|; "
             "move dot(|n|, error)" +
             see;
    case Slip::plus_epsilon:
      return "hint: your distance is dot(|n|, error) + epsilon (machine epsilon, 2.2e-16 in "
             "double, an absolute length here): the step with std::nextafter already covers the "
             "rounding; move exactly dot(|n|, error)" +
             see;
    case Slip::half_reach:
      return "hint: your distance is dot(|n|, error) / 2, half the box's reach: move the whole "
             "dot(|n|, error) along n" +
             see;
    case Slip::double_reach:
      return "hint: your distance is 2 dot(|n|, error), twice the box's reach: move "
             "dot(|n|, error) along n" +
             see;
    case Slip::reach_times_epsilon:
      return "hint: your distance is dot(|n|, error) times epsilon (machine epsilon, 2.2e-16 in "
             "double), far below one step of p: error is already the absolute bound on each "
             "coordinate's rounding, so move the whole dot(|n|, error) along n" +
             see;
    case Slip::reach_of_p:
      return "hint: your distance is dot(|n|, |p|), the point's own reach along n: the box to "
             "step past is that of the rounding error, dot(|n|, error)" +
             see;
    case Slip::error_squared:
      return "hint: your distance is dot(|n|, error * error), each error_i squared: error is "
             "already a length (the bound on |p_i - exact p_i|), the box reaches dot(|n|, error) "
             "along n" +
             see;
    case Slip::distance_in_float:
      return "hint: your distance is dot(|n|, error) rounded to float: compute it in T, the "
             "precision of p" +
             see;
    case Slip::absolute_epsilon:
      return "hint: your offset is a fixed length (1e-4), not the error box's reach "
             "dot(|n|, error) along n" +
             see;
    case Slip::no_step:
      return "hint: p + offset rounded back towards p and you stopped there: step each moved "
             "coordinate one representable number further with std::nextafter, in the direction "
             "it moved" +
             see;
    case Slip::step_wrong_way:
      return "hint: std::nextafter stepped towards the surface: step each coordinate towards "
             "+inf when its offset is positive, towards -inf when negative" +
             see;
    case Slip::step_by_normal_sign:
      return "hint: you stepped by the sign of n_i, not of offset_i: where the origin moves "
             "along -n (d . n <= 0) that steps back towards the surface" +
             see;
    case Slip::step_by_d_sign:
      return "hint: you stepped by the sign of d_i, the ray's direction, not of offset_i: step "
             "each coordinate the way the offset moved it (towards +inf where offset_i > 0, -inf "
             "where < 0)" +
             see;
    case Slip::step_in_float:
      return "hint: your step is a float's (std::nextafter of a float, about 1e-7 relative): step "
             "in T, std::nextafter(origin[i], +-std::numeric_limits<T>::infinity())" +
             see;
    case Slip::step_relative_epsilon:
      return "hint: you stepped by |origin_i| epsilon, which is one or two representable steps "
             "depending on where origin_i lies in its binade: step exactly one with "
             "std::nextafter" +
             see;
    case Slip::negative_not_stepped:
      return "hint: only your coordinates with offset_i > 0 are stepped: those with offset_i < 0 "
             "need their step too, towards -inf" +
             see;
    case Slip::step_by_epsilon:
      return "hint: you stepped by +-epsilon (machine epsilon, 2.2e-16 in double), an absolute "
             "length: below half a step of a coordinate (|x| > 1) it changes nothing, above 2 it "
             "is less than a step; step one representable number with std::nextafter" +
             see;
    case Slip::step_before_add:
      return "hint: you stepped p, then added the offset: the sum p + offset is rounded after your "
             "step and can land elsewhere (here a tie, rounded to even); add first, then step "
             "each coordinate of p + offset" +
             see;
    case Slip::step_every_coordinate:
      return "hint: you stepped coordinates the offset did not move (offset_i = 0): step only "
             "those that moved" +
             see;
  }
  return "";
}

inline const std::vector<Slip>& all_slips() {
  static const std::vector<Slip> slips = {Slip::always_along_n,
                                          Slip::side_reversed,
                                          Slip::side_inclusive,
                                          Slip::origin_minus_offset,
                                          Slip::always_along_minus_n,
                                          Slip::inward_not_moved,
                                          Slip::grazing_is_p,
                                          Slip::side_by_p,
                                          Slip::origin_is_offset,
                                          Slip::along_d,
                                          Slip::along_abs_n,
                                          Slip::signed_dot,
                                          Slip::abs_of_dot,
                                          Slip::error_length,
                                          Slip::largest_error,
                                          Slip::error_sum,
                                          Slip::reach_of_d,
                                          Slip::half_reach,
                                          Slip::n_squared,
                                          Slip::euclid_reach,
                                          Slip::times_p,
                                          Slip::plus_epsilon,
                                          Slip::double_reach,
                                          Slip::reach_times_epsilon,
                                          Slip::reach_of_p,
                                          Slip::error_squared,
                                          Slip::distance_in_float,
                                          Slip::absolute_epsilon,
                                          Slip::no_step,
                                          Slip::step_wrong_way,
                                          Slip::step_by_normal_sign,
                                          Slip::step_every_coordinate,
                                          Slip::step_from_p,
                                          Slip::step_by_d_sign,
                                          Slip::step_in_float,
                                          Slip::step_relative_epsilon,
                                          Slip::negative_not_stepped,
                                          Slip::step_before_add,
                                          Slip::step_by_epsilon};
  return slips;
}

template <class T>
std::string text(const V3<T>& v) {
  return rt::test::str(glm::dvec3(v));
}
template <class T>
std::string text(T x) {
  return rt::test::num(double(x));
}

// How many representable steps b is from a, towards +inf (negative: towards -inf); 99 when
// more than 3.
template <class T>
int steps_from(T a, T b) {
  const T inf = std::numeric_limits<T>::infinity();
  T x = a;
  for (int k = 0; k <= 3; ++k, x = std::nextafter(x, inf))
    if (x == b) return k;
  x = a;
  for (int k = 0; k <= 3; ++k, x = std::nextafter(x, -inf))
    if (x == b) return -k;
  return 99;
}

// A log2 of the move over the reach within this of a whole number is a power of two: the step
// past the rounding adds a few steps of p to the move, up to some 0.5% of a move just above the
// room; another factor (3, 1.5, pi) is 0.4 or more from a whole log2.
constexpr double k_whole_power = 1e-2;
// The room for the last step and the rounding: 4 steps of p's coordinates, a few more than
// the one or two a right origin takes.
constexpr double k_room_steps = 4;
// An origin that moved across n by more than this share of its move along n left the normal's
// line: far more than rounding moves it sideways.
constexpr double k_across_share = 1e-3;

// What the origin shows by itself when no model reproduces it; empty when nothing does.
template <class T>
std::string shape_of(const SpawnCase<T>& s, const V3<T>& got) {
  const std::string see = std::string("; see ") + k_offset_section;
  const glm::dvec3 p(s.p), n(s.n), moved = glm::dvec3(got) - p;
  if (glm::any(glm::isnan(moved)))
    return "hint: your origin has a NaN coordinate: a 0/0 or inf - inf" + see;
  const double reach = double(glm::dot(glm::abs(s.n), s.error));
  const double dn = double(glm::dot(s.d, s.n));
  const double along = glm::dot(moved, n);
  // One step of each coordinate of p: what the last step and the rounding may add.
  double step = 0;
  for (int i = 0; i < 3; ++i)
    step += double(std::nextafter(std::abs(s.p[i]), std::numeric_limits<T>::infinity()) -
                   std::abs(s.p[i]));
  const double room = k_room_steps * step;
  const char* axis = "xyz";
  {
    const T dist = glm::dot(glm::abs(s.n), s.error);
    const V3<T> base = s.p + (glm::dot(s.d, s.n) > T(0) ? dist : -dist) * s.n;
    for (int i = 0; i < 3; ++i) {
      // One step of a float from p_i + offset_i, where T is wider: the step taken in float.
      if constexpr (sizeof(T) > sizeof(float)) {
        const float f = float(base[i]);
        const T inf = std::numeric_limits<T>::infinity();
        for (const T towards : {inf, -inf})
          if (got[i] != base[i] && got[i] == T(std::nextafter(f, float(towards))))
            return "hint: your " + std::string(1, axis[i]) + " (" + text(got[i]) +
                   ") is one float step from p_" + std::string(1, axis[i]) + " + offset_" +
                   std::string(1, axis[i]) +
                   ": the step is taken in float, some 1e-7 relative; step in T, "
                   "std::nextafter(origin[i], +-std::numeric_limits<T>::infinity())" +
                   see;
      }
    }
  }
  if (reach > room) {
    const double across = glm::length(moved - along * n);
    if (across > room && across > k_across_share * std::abs(along))
      return "hint: your origin moved off the normal's line: got - p = " + text(moved) + " has " +
             text(across) + " across n; the offset is +-dot(|n|, error) n, along n only" + see;
    const bool wants_n = dn > 0;
    if (std::abs(along) > room && (along > 0) != wants_n)
      return std::string("hint: your origin moved along ") + (along > 0 ? "+n" : "-n") +
             " for d . n = " + text(dn) + ": along n when d . n > 0, along -n otherwise" + see;
    if (std::abs(std::abs(along) - reach) > room) {
      std::string relation =
          rt::test::looks_like(std::abs(along), reach, "distance", {{"|p|", glm::length(p)}});
      // A power of two apart (to the rounding of p + offset): a factor 2^k on the distance.
      const double power = std::log2(std::abs(along) / reach);
      if (relation.empty() && std::isfinite(power) && std::abs(power) >= 2 &&
          std::abs(power - std::round(power)) < k_whole_power)
        relation = "your distance is 2^" + std::to_string(int(std::round(power))) +
                   " times dot(|n|, error): a factor that does not belong in it";
      return "hint: your origin moved " + text(std::abs(along)) +
             " along n, the box's reach dot(|n|, error) = sum |n_i| error_i is " + text(reach) +
             (relation.empty() ? "" : ": " + relation) + see;
    }
  }
  // The distance is right (or below a step): look at each coordinate's step.
  const T dist = glm::dot(glm::abs(s.n), s.error);
  const V3<T> offset = (glm::dot(s.d, s.n) > T(0) ? dist : -dist) * s.n;
  const V3<T> base = s.p + offset;
  for (int i = 0; i < 3; ++i) {
    const int k = steps_from(base[i], got[i]);
    const int want = offset[i] > T(0) ? 1 : offset[i] < T(0) ? -1 : 0;
    if (k == want || k == 99) continue;
    const std::string c(1, axis[i]);
    const std::string where = "your " + c + " (" + text(got[i]) + ") is p_" + c + " + offset_" + c +
                              " (offset_" + c + " = " + text(offset[i]) + ") ";
    if (want == 0)
      return "hint: " + where + "moved by a step although offset_" + c +
             " = 0: step only the coordinates the offset moved" + see;
    if (k == 0)
      return "hint: " + where +
             "not stepped on: step every coordinate the offset moved (x, y "
             "and z) one representable number further with std::nextafter" +
             see;
    if (k == -want)
      return "hint: " + where +
             "stepped back towards the surface: step towards +inf where "
             "offset_" +
             c + " > 0, towards -inf where it is < 0" + see;
    return "hint: " + where + "stepped " + std::to_string(std::abs(k)) +
           " times: one step, in the direction it moved" + see;
  }
  return "";
}

// Fixed cases on every side that a model must also reproduce before it names a mistake, so
// that mistakes that agree on one test's cases (all leaving, say) are told apart: leaving and
// entering at a general point, along the surface (d . n = 0 exactly), and an offset of exactly
// half a step of p_x (a tie, which p + offset rounds to even).
template <class T>
std::vector<SpawnCase<T>> probe_cases() {
  const glm::dvec3 p(1.25, -2.5, 3.75), e(3e-10, 1e-10, 2e-10),
      n = glm::normalize(glm::dvec3(-0.6, 0.48, 0.64));
  const glm::dvec3 n0(0.6, 0, -0.8), p0(2.5, -1.75, 0.375), e0(4e-11, 3e-11, 6e-11);
  const double half_step_of_1 = std::ldexp(1.0, -53);
  const std::vector<SpawnCase<double>> cases = {
      {p, e, n, glm::normalize(glm::dvec3(-0.2, 0.9, 0.4))},
      {p, e, n, glm::normalize(glm::dvec3(0.3, -0.2, -0.9))},
      {-p, e, -n, glm::normalize(glm::dvec3(0.2, -0.9, -0.4))},
      {p0, e0, n0, glm::dvec3(0.8, 0.3, 0.6)},
      // p_x = 0 and an error far above p's steps: an origin that moved a step only (a distance
      // times epsilon, say) is not p stepped there, and dot(|n|, error) epsilon is some steps.
      {{0, 3e-3, -2e-3},
       {4e-2, 3e-2, 5e-2},
       glm::normalize(glm::dvec3(0.48, -0.6, 0.64)),
       glm::dvec3(0.3, -0.5, 0.8)},
      {{1, -3, 0.5}, {half_step_of_1, 0, 0}, {1, 0, 0}, {0.6, 0.8, 0}}};
  std::vector<SpawnCase<T>> out;
  for (const SpawnCase<double>& c : cases)
    out.push_back({V3<T>(c.p), V3<T>(c.error), V3<T>(c.n), V3<T>(c.d)});
  return out;
}

// The hint for a wrong origin got[0] of input cases[0]: the first model that gives every
// origin of the test (its other cases tell mistakes apart that agree on the first) and of the
// probes, then what got[0] shows, then the property.
template <class T>
std::string diagnosis(const std::vector<SpawnCase<T>>& cases, const std::vector<V3<T>>& got,
                      const std::string& property) {
  const std::vector<SpawnCase<T>> probes = probe_cases<T>();
  std::vector<V3<T>> probed;
  for (const SpawnCase<T>& s : probes)
    probed.push_back(rt::study::offset_ray_origin(s.p, s.error, s.n, s.d));
  for (const Slip slip : all_slips()) {
    bool all = true;
    for (std::size_t i = 0; i < cases.size() && all; ++i) all = model(cases[i], slip) == got[i];
    for (std::size_t i = 0; i < probes.size() && all; ++i)
      all = model(probes[i], slip) == probed[i];
    if (all) return hint_of(slip);
  }
  const std::string shape = shape_of(cases[0], got[0]);
  return shape.empty() ? "hint: " + property + "; see " + k_offset_section : shape;
}

template <class T>
std::string describe(const SpawnCase<T>& s, const V3<T>& got) {
  return "  p " + text(s.p) + ", error " + text(s.error) + "\n  n " + text(s.n) + ", d " +
         text(s.d) + " (d . n = " + text(glm::dot(s.d, s.n)) + ")\n  expected " +
         text(model(s, Slip::none)) + "\n  got      " + text(got) + "\n";
}

}  // namespace rt::ch08_test
