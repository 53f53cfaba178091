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

#include "rt/exact.h"
#include "rt_test.h"
#include "sphere.h"
#include "sphere_cases.h"

namespace rt::ch02_test {

using rt::test::num;
using rt::test::str;

constexpr real k_eps = std::numeric_limits<real>::epsilon();

// --- The typical mistakes --------------------------------------------------------------------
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
};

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
  const vec3 f = slip == Slip::f_reversed ? sphere.center - ray.origin : ray.origin - sphere.center;
  const real r = sphere.radius;
  if (!(r > 0) || !(glm::dot(d, d) > 0)) return std::nullopt;
  const real a = slip == Slip::a_is_one ? 1 : glm::dot(d, d);
  real b = glm::dot(f, d);  // the half-b form's b'
  if (slip == Slip::b_halved) b /= 2;
  if (slip == Slip::b_doubled) b *= 2;
  real c = glm::dot(f, f) - r * r;
  if (basis.exact_c && !(std::abs(c) > glm::dot(f, f) / 16) && slip != Slip::f_reversed)
    c = power_of_point(ray.origin, sphere.center, r);
  real discriminant;
  if (basis.hearn_baker) {
    const real l = glm::length(f - (b / a) * d);
    discriminant = a * ((r - l) * (r + l));
  } else {
    discriminant = b * b - a * c;
  }
  if (slip == Slip::strict_discriminant ? !(discriminant > 0) : !(discriminant >= 0))
    return std::nullopt;
  real t1, t2;
  if (basis.press || slip == Slip::press_without_half) {
    real q = -(b + std::copysign(std::sqrt(discriminant), b));
    if (slip == Slip::press_without_half) q *= 2;  // -(2b' + sign sqrt(4 D')) = 2 q
    t1 = q / a;
    t2 = q != 0 ? c / q : t1;
    if (t1 > t2) std::swap(t1, t2);
  } else {
    t1 = (-b - std::sqrt(discriminant)) / a;
    t2 = (-b + std::sqrt(discriminant)) / a;
  }
  if (slip == Slip::far_root_first) std::swap(t1, t2);
  const auto accept = [&](real t, bool near) {
    if (slip == Slip::interval_ignored) return t > 0;
    if (slip == Slip::negative_t && near) return t <= interval.max;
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
  Hit hit{t, sphere.center + r * n, n, entering};
  if (slip == Slip::normal_unnormalized) hit.normal = g;
  if (slip == Slip::normal_inward) hit.normal = -n;
  if (slip == Slip::front_face_flipped) hit.front_face = !entering;
  if (slip == Slip::normal_unprojected) {
    hit.point = ray.origin + t * ray.direction;
    hit.normal = (hit.point - sphere.center) / r;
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
       "hint: your answer is what f = c - o gives: f is the vector from the centre to the ray's "
       "origin, "
       "f = o - c, and reversing it flips the sign of b (the roots become -t2 and -t1); see "
       "docs/02_sphere.md#inserting-the-ray"},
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
       "hint: a tangent ray has a discriminant of exactly 0 (D = 0, D' = 0 in the half-b form): "
       "one double "
       "root, a hit; test D >= 0, not D > 0; see docs/02_sphere.md#solving-it"},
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
enum class Output { hit_or_miss, t, point, normal, front_face };

inline const char* output_name(Output o) {
  switch (o) {
    case Output::hit_or_miss:
      return "hit or miss";
    case Output::t:
      return "t";
    case Output::point:
      return "point";
    case Output::normal:
      return "normal";
    case Output::front_face:
      return "front_face";
  }
  return "";
}

inline std::string show(const HitResult& h) {
  if (!h) return "a miss";
  return "t = " + num(h->t) + ", p = " + str(h->point) + ", n = " + str(h->normal) +
         (h->front_face ? ", front_face" : ", not front_face");
}

// Only t and the output `o` in question, so that a message stays short.
inline std::string show(const HitResult& h, Output o) {
  if (!h) return "a miss";
  std::string text = "t = " + num(h->t);
  if (o == Output::point) text += ", p = " + str(h->point);
  if (o == Output::normal)
    text += ", n = " + str(h->normal) + " (|n| = " + num(glm::length(h->normal)) + ")";
  if (o == Output::front_face) text += h->front_face ? ", front_face true" : ", front_face false";
  return text;
}

inline std::string show(const Ray& ray, const Sphere& sphere, const Interval& interval) {
  std::ostringstream out;
  out << "ray " << str(ray.origin) << " + t " << str(ray.direction) << ", sphere "
      << str(sphere.center) << " r " << num(sphere.radius) << ", interval "
      << (interval.min_end == End::closed ? "[" : "(") << num(interval.min) << ", "
      << num(interval.max) << (interval.max_end == End::closed ? "]" : ")");
  return out.str();
}

// Does `model_answer` explain `got`, which differs from `expected` in output `o`? Close to got
// by much less than got is from the right answer (or both a miss, or both the same flag):
// within k_explains of that error, or 8 ulps (a model's operations may round differently).
constexpr real k_explains = 1e-3;
inline bool reproduces(const HitResult& model_answer, const HitResult& got,
                       const HitResult& expected, Output o) {
  if (model_answer.has_value() != got.has_value()) return false;
  if (!got) return true;
  switch (o) {
    case Output::hit_or_miss:
    case Output::t: {
      const real error = expected ? std::abs(got->t - expected->t) : std::abs(got->t);
      return std::abs(model_answer->t - got->t) <=
             std::max(k_explains * error, 8 * k_eps * std::abs(got->t));
    }
    case Output::point: {
      const real error = expected ? glm::length(got->point - expected->point) : 0;
      return glm::length(model_answer->point - got->point) <=
             std::max(k_explains * error, 8 * k_eps * glm::length(got->point));
    }
    case Output::normal: {
      const real error = expected ? glm::length(got->normal - expected->normal) : 0;
      return glm::length(model_answer->normal - got->normal) <=
             std::max(k_explains * error, 8 * k_eps);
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
  };
  return all;
}

// The probes are well-conditioned: any of the page's orders of operations gives t to some
// 1e-15, and every slip of t or front_face changes some probe by far more than k_probe_agreement.
constexpr real k_probe_agreement = 1e-9;
inline bool agrees(const HitResult& a, const HitResult& b) {
  if (a.has_value() != b.has_value()) return false;
  return !a || (std::abs(a->t - b->t) <= k_probe_agreement * std::abs(b->t) &&
                a->front_face == b->front_face);
}

// The hint for a wrong answer in output `o`: the first typical mistake that reproduces it, in
// either basis, and agrees with the code under test on the probes; else `otherwise`.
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
           slip != Slip::normal_unprojected && slip != Slip::front_face_flipped;
  };
  std::vector<rt::test::Mistake<HitResult>> mistakes;
  for (const Hinted& h : regular_slips())
    for (const Basis basis : {k_stable, k_textbook})
      if ((changes_t(h.slip) || (o != Output::hit_or_miss && o != Output::t)) &&
          on_probes(h.slip, basis))
        mistakes.push_back(
            {"", [=] { return model(ray, sphere, interval, h.slip, basis); }, h.hint});
  return rt::test::diagnose<HitResult>(
      [&](const HitResult& m) { return reproduces(m, got, expected, o); }, mistakes, otherwise);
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
  const vec3 n = glm::normalize(ray.origin - sphere.center + t * ray.direction);
  return Hit{t, sphere.center + sphere.radius * n, n, near};
}

// How close a regular case must come. t: relative 1e-12 (the formula's rounding is some 1e-15
// for these well-conditioned cases, room for a careful different order of operations); the
// point 1e-12 of |c| + r + |o| (its coordinates' size); the normal 1e-12.
constexpr real k_regular_tolerance = 1e-12;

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
  const real size = glm::length(sphere.center) + sphere.radius + glm::length(ray.origin);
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
    "only as good as c. Compute c with rt::power_of_point(o, center, r) where |c| < f.f / 16; see "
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

}  // namespace rt::ch02_test
