// Chapter 06: the shading laws, exercises 1 to 4 (docs/06_minimal_tracer.md).
//
// Every check that fails says what was asked, what came back, and one hint. The hint comes
// from the chapter's typical mistakes, each a small model of an exercise (shading_models.h):
// the test runs the models on the same cases as your code, and the first one that gives your
// answers on all of them names your mistake; when none does, the hint says which property
// fails and which section to read. The values are general on purpose: normals in no
// particular direction, rays at oblique angles, indices of refraction other than 1.5, colours
// and coefficients that differ in every channel, so that no two mistakes give the same answers
// by coincidence.
#include "06_minimal_tracer/shading.h"

#include <cmath>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "ch06/shading_models.h"
#include "support/rt_test.h"

using namespace rt;
using rt::ch06_test::explain;
using rt::ch06_test::same;
using rt::ch06_test::show;
using rt::ch06_test::Slip;
using rt::test::Failures;
using rt::test::num;
using rt::test::str;

namespace {

// A fallback "hint: ..." led by what the answer is made of (empty when nothing is known).
std::string led_by(const std::string& shape, const std::string& otherwise) {
  const std::string tag = "hint: ";
  if (shape.empty() || otherwise.rfind(tag, 0) != 0) return otherwise;
  return tag + shape + otherwise.substr(tag.size());
}

// --- Tolerances ----------------------------------------------------------------------------
// Every value here is of unit size, and a right answer differs from the test's own formula by
// a few ulps (about 1e-16) whatever its order of operations; 1e-13 leaves room for that, and
// every typical mistake differs by 1e-3 or more.
constexpr real k_value_tolerance = 1e-13;
// Near the critical angle cos(theta2) = sqrt(1 - eta^2 (1 - c^2)) is the root of a difference
// of numbers near 1: a rounding of 1e-16 there moves t by up to 1e-16 / (2 cos(theta2)), about
// 1e-13 at 1e-6 rad from the critical angle. 1e-11 leaves room for that.
constexpr real k_refract_tolerance = 1e-11;
// The contest's TOL: a hit nearer than this along the shadow ray does not count.
constexpr real k_contest_tol = 1e-7;
// A random u = n x r shorter than this is redrawn: r was nearly along n, and normalize(u)
// would carry the rounding of the cross product, amplified.
constexpr real k_min_cross_length = 0.1;

// A unit vector perpendicular to the unit n, in no particular direction.
vec3 along_surface(const vec3& n, Random& rng) {
  vec3 u;
  do u = glm::cross(n, rng.unit_vector());
  while (glm::length(u) < k_min_cross_length);
  return glm::normalize(u);
}

// The unit direction at angle theta to -n, along the surface towards u: it faces against n.
vec3 incident(const vec3& n, const vec3& u, real theta) {
  return -std::cos(theta) * n + std::sin(theta) * u;
}

real sine_to(const vec3& v, const vec3& n) {  // sin of the angle between v and the line of n
  return glm::length(glm::cross(v, n)) / (glm::length(v) * glm::length(n));
}

vec3 expected_reflection(const vec3& d, const vec3& n) { return d - (2 * glm::dot(d, n)) * n; }

std::optional<vec3> expected_refraction(const vec3& d, const vec3& n, real eta) {
  const real c = -glm::dot(d, n);
  const real root_squared = 1 - eta * eta * (1 - c * c);
  if (!(root_squared > 0)) return std::nullopt;
  return eta * d + (eta * c - std::sqrt(root_squared)) * n;
}

std::string refract_call(const vec3& d, const vec3& n, real eta) {
  return "  refract(d, n, eta) with d = " + str(d) + ", n = " + str(n) + ", eta = " + num(eta) +
         "\n  (c = -d.n = " + num(-glm::dot(d, n)) +
         ", eta sin(theta1) = " + num(eta * sine_to(d, n)) + ")\n";
}

}  // namespace

// --- Exercise 1: reflection ------------------------------------------------------------------

namespace {

struct ReflectCase {
  vec3 d, n, got;
};

// One property over `cases`: got = d - 2 (d.n) n, diagnosed by the models of reflect.
void check_reflections(const std::vector<ReflectCase>& cases, const std::string& property,
                       const std::string& otherwise) {
  const auto reproduces = [&](Slip s) {
    for (const ReflectCase& c : cases)
      if (!same(ch06_test::model_reflect(c.d, c.n, s), c.got)) return false;
    return true;
  };
  Failures failures(property);
  for (const ReflectCase& c : cases) {
    const vec3 r = expected_reflection(c.d, c.n);
    // Relative to |d|: d need not be unit length.
    const real error = test::relative_distance(c.got / glm::length(c.d), r / glm::length(c.d));
    failures.record(error <= k_value_tolerance, error, [&] {
      return "  reflect(d, n) with d = " + str(c.d) + " (|d| = " + num(glm::length(c.d)) +
             "), n = " + str(c.n) + "\n  expected r = " + str(r) +
             " (r.n = -d.n = " + num(glm::dot(r, c.n)) + ")\n  got      r = " + str(c.got) +
             " (r.n = " + num(glm::dot(c.got, c.n)) + ", |r| = " + num(glm::length(c.got)) + ")\n" +
             explain(ch06_test::k_reflect_slips, reproduces,
                     led_by(ch06_test::reflect_shape(c.d, c.n, c.got), otherwise));
    });
  }
  RT_EXPECT(failures.none(), [&] { return failures.report(); });
}

}  // namespace

TEST_CASE(
    "reflection: r = d - 2 (d.n) n, the angle in equals the angle out, in the plane of the ray "
    "and the normal",
    "[exercise][ch06]") {
  Random rng(0x06e1);
  std::vector<ReflectCase> cases;
  for (int i = 0; i < 400; ++i) {
    const vec3 n = rng.unit_vector();
    const vec3 d = incident(n, along_surface(n, rng), rng.uniform(0, 1.55));
    // One case in eight with n along d (d.n > 0): a sign slip and an abs taken of d.n agree
    // where d.n < 0, and differ there.
    const vec3 facing = i % 8 == 7 ? -n : n;
    cases.push_back({d, facing, reflect(d, facing)});
  }
  check_reflections(
      cases,
      "r = d - 2 (d.n) n for a unit d and a unit normal n, d arriving against n (d.n < 0) or, "
      "one case in eight, along it",
      "hint: a mirror keeps d's part along the surface, d - (d.n) n, and turns its part along n "
      "round: r = d - 2 (d.n) n, so that r.n = -d.n; see "
      "docs/06_minimal_tracer.md#exercise-1-reflection");
}

TEST_CASE("reflection keeps the length of d: |r| = |d| for a direction of any length",
          "[exercise][ch06]") {
  Random rng(0x06e2);
  std::vector<ReflectCase> cases;
  for (int i = 0; i < 200; ++i) {
    const vec3 n = rng.unit_vector();
    const real length = i % 2 == 0 ? rng.uniform(0.2, 0.8) : rng.uniform(1.3, 5);
    const vec3 d = length * incident(n, along_surface(n, rng), rng.uniform(0, 1.55));
    cases.push_back({d, n, reflect(d, n)});
  }
  check_reflections(cases, "r = d - 2 (d.n) n, |r| = |d|, for |d| from 0.2 to 5",
                    "hint: r = d - 2 (d.n) n keeps the length, |r| = |d|: d need not be unit "
                    "length, and r must not be normalized; see "
                    "docs/06_minimal_tracer.md#exercise-1-reflection");
}

TEST_CASE("reflection works whichever way the normal faces: n and -n give the same r",
          "[exercise][ch06]") {
  Random rng(0x06e3);
  std::vector<ReflectCase> cases;
  for (int i = 0; i < 200; ++i) {
    const vec3 n = rng.unit_vector();
    const vec3 d = -incident(n, along_surface(n, rng), rng.uniform(0, 1.55));  // d.n > 0
    cases.push_back({d, n, reflect(d, n)});
    cases.push_back({d, -n, reflect(d, -n)});
  }
  check_reflections(cases, "r = d - 2 (d.n) n with n along d (d.n > 0) and with -n",
                    "hint: r = d - 2 (d.n) n is the same for n and -n, (d.(-n))(-n) = (d.n) n: "
                    "no case for the side n faces; see "
                    "docs/06_minimal_tracer.md#exercise-1-reflection");
}

// --- Exercise 2: refraction ------------------------------------------------------------------

namespace {

struct RefractCase {
  vec3 d, n;
  real eta;
  std::optional<vec3> got;
};

std::function<bool(Slip)> reproduces_refractions(const std::vector<RefractCase>& cases) {
  return [&cases](Slip s) {
    for (const RefractCase& c : cases)
      if (!same(ch06_test::model_refract(c.d, c.n, c.eta, s), c.got)) return false;
    return true;
  };
}

// What a refracted t shows of Snell's law: its sine against eta sin(theta1), its
// distance from the plane of d and n, and the side of the surface it goes to.
std::string snell_of(const std::optional<vec3>& t, const vec3& d, const vec3& n, real eta) {
  if (!t) return "";
  return "  sin(theta2) = " + num(sine_to(*t, n)) +
         " (eta sin(theta1) = " + num(eta * sine_to(d, n)) +
         "), t.(d x n) = " + num(glm::dot(*t, glm::cross(d, n))) +
         ", t.n = " + num(glm::dot(*t, n)) + "\n";
}

}  // namespace

TEST_CASE(
    "refraction obeys Snell's law n1 sin(theta1) = n2 sin(theta2), with a unit t in the plane of d "
    "and n, through the surface",
    "[exercise][ch06]") {
  Random rng(0x06e4);
  std::vector<RefractCase> cases;
  // Into glass, water and a stone from air, no change at all, and out of three media.
  for (const real eta : {1 / 1.7, 1 / 1.33, 1 / 2.4, 1.0, 1.2, 1.45, 1.7}) {
    // Below the critical angle, by a margin: sin(theta1) < 0.98 / eta.
    const real largest = std::asin(std::min(real(1), 0.98 / eta)) * 0.99;
    for (int i = 0; i < 150; ++i) {
      const vec3 n = rng.unit_vector();
      const vec3 d = incident(n, along_surface(n, rng), rng.uniform(0, largest));
      cases.push_back({d, n, eta, refract(d, n, eta)});
    }
  }
  const auto reproduces = reproduces_refractions(cases);
  Failures failures(
      "t = eta d + (eta c - sqrt(1 - eta^2 (1 - c^2))) n, c = -d.n, below the critical angle");
  for (const RefractCase& c : cases) {
    const std::optional<vec3> t = expected_refraction(c.d, c.n, c.eta);
    const real error = c.got ? test::relative_distance(*c.got, *t) : k_infinity;
    failures.record(error <= k_refract_tolerance, error, [&] {
      return refract_call(c.d, c.n, c.eta) + "  expected t = " + show(t) +
             "\n  got      t = " + show(c.got) + "\n" + snell_of(c.got, c.d, c.n, c.eta) +
             explain(ch06_test::k_refract_slips, reproduces,
                     led_by(ch06_test::refract_shape(c.d, c.n, c.eta, c.got),
                            "hint: with c = -d.n, t = eta d + (eta c - sqrt(1 - eta^2 (1 - c^2))) "
                            "n: the part along the surface scales by eta = n1 / n2 (Snell), the "
                            "part along -n is cos(theta2), so |t| = 1; see "
                            "docs/06_minimal_tracer.md#exercise-2-refraction"));
    });
  }
  RT_EXPECT(failures.none(), [&] { return failures.report(); });
}

TEST_CASE(
    "total internal reflection: no refracted ray beyond the critical angle sin(theta_c) = 1 / "
    "eta, a unit t just before it",
    "[exercise][ch06]") {
  Random rng(0x06e5);
  struct Angle {
    real eta, theta;
  };
  std::vector<Angle> angles;  // beyond the critical angle, then before it
  for (const real eta : {1.2, 1.45, 1.7, 2.4}) {
    const real critical = std::asin(1 / eta);
    for (const real theta : {critical + 1e-6, (critical + k_pi / 2) / 2, k_pi / 2 - 1e-3})
      angles.push_back({eta, theta});
  }
  for (const real eta : {1.2, 1.45, 1.7, 2.4}) angles.push_back({eta, std::asin(1 / eta) - 1e-6});
  // Into a denser medium there is no critical angle, even at grazing incidence.
  for (const real eta : {1 / 1.2, 1 / 1.45, 1 / 1.7}) angles.push_back({eta, k_pi / 2 - 1e-4});
  std::vector<RefractCase> all;
  for (int plane = 0; plane < 6; ++plane) {
    const vec3 n = rng.unit_vector(), u = along_surface(n, rng);
    for (const Angle& a : angles) {
      const vec3 d = incident(n, u, a.theta);
      all.push_back({d, n, a.eta, refract(d, n, a.eta)});
    }
  }
  const auto reproduces = reproduces_refractions(all);
  Failures failures(
      "std::nullopt beyond the critical angle (eta sin(theta1) > 1), a unit t just before it "
      "and grazing into a denser medium");
  for (const RefractCase& c : all) {
    const std::optional<vec3> t = expected_refraction(c.d, c.n, c.eta);
    const real c_in = -glm::dot(c.d, c.n);
    real error = 0;
    if (!t) error = c.got ? 1 : 0;
    if (t) error = c.got ? test::relative_distance(*c.got, *t) : k_infinity;
    failures.record(error <= k_refract_tolerance, error, [&] {
      return refract_call(c.d, c.n, c.eta) +
             "  1 - eta^2 (1 - c^2) = " + num(1 - c.eta * c.eta * (1 - c_in * c_in)) +
             "\n  expected " + (t ? "t = " + show(t) : std::string("std::nullopt")) +
             "\n  got      " + (c.got ? "t = " + show(c.got) : std::string("std::nullopt")) + "\n" +
             explain(ch06_test::k_refract_slips, reproduces,
                     led_by(ch06_test::refract_shape(c.d, c.n, c.eta, c.got),
                            "hint: total internal reflection exactly when 1 - eta^2 (1 - c^2) < "
                            "0, eta sin(theta1) > 1: then std::nullopt; a ray 1e-6 rad before "
                            "the critical angle still refracts, and into a denser medium (eta < "
                            "1) every ray does; see "
                            "docs/06_minimal_tracer.md#exercise-2-refraction"));
    });
  }
  RT_EXPECT(failures.none(), [&] { return failures.report(); });
}

// --- Exercise 3: the shadow test -------------------------------------------------------------

namespace {

// A point and a light in no particular place, 1.5 to 9 apart.
struct ShadowCase {
  vec3 point, centre;
  std::size_t light;
};
std::vector<ShadowCase> shadow_cases(Random& rng, int count) {
  std::vector<ShadowCase> cases;
  for (int i = 0; i < count; ++i) {
    const vec3 point = rng.in_cube(4);
    const vec3 centre = point + rng.uniform(1.5, 9) * rng.unit_vector();
    cases.push_back({point, centre, std::size_t(i % 4 + 1)});
  }
  return cases;
}

std::string lit_call(const ShadowCase& c) {
  return "  lit(point, light_centre, light, first_hit) with point = " + str(c.point) +
         ", light_centre = " + str(c.centre) + ", light = " + std::to_string(c.light) + "\n";
}

}  // namespace

TEST_CASE(
    "the shadow ray starts at the point and heads for the light's centre with a unit direction",
    "[exercise][ch06]") {
  Random rng(0x06e6);
  const std::vector<ShadowCase> cases = shadow_cases(rng, 24);
  // What lit asks first_hit, for each case: the light answers, so that a correct lit is true.
  const auto asked_by = [](const std::function<bool(const FirstHit&)>& call, std::size_t light) {
    std::optional<Ray> asked;
    const FirstHit recorder = [&](const Ray& r) -> std::optional<std::size_t> {
      if (!asked) asked = r;
      return light;
    };
    call(recorder);
    return asked;
  };
  std::vector<std::optional<Ray>> got;
  for (const ShadowCase& c : cases)
    got.push_back(
        asked_by([&c](const FirstHit& f) { return lit(c.point, c.centre, c.light, f); }, c.light));
  const auto reproduces = [&](Slip s) {
    for (std::size_t i = 0; i < cases.size(); ++i) {
      const ShadowCase& c = cases[i];
      const std::optional<Ray> model = asked_by(
          [&c, s](const FirstHit& f) {
            return ch06_test::model_lit(c.point, c.centre, c.light, f, s);
          },
          c.light);
      if (model.has_value() != got[i].has_value()) return false;
      if (model &&
          !(same(model->origin, got[i]->origin) && same(model->direction, got[i]->direction)))
        return false;
    }
    return true;
  };
  const std::string see = "see docs/06_minimal_tracer.md#exercise-3-the-shadow-test";
  Failures failures(
      "lit asks first_hit about the ray {point, normalize(light_centre - point)}, |d| = 1");
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const ShadowCase& c = cases[i];
    const vec3 expected = glm::normalize(c.centre - c.point);
    const real error = got[i] ? std::max(test::relative_distance(got[i]->origin, c.point),
                                         test::relative_distance(got[i]->direction, expected))
                              : k_infinity;
    failures.record(error <= k_value_tolerance, error, [&] {
      const std::string asked = got[i] ? "the ray " + str(got[i]->origin) + " + t " +
                                             str(got[i]->direction) +
                                             " (|d| = " + num(glm::length(got[i]->direction)) + ")"
                                       : std::string("first_hit never called");
      const bool origin_right =
          got[i] && test::relative_distance(got[i]->origin, c.point) <= k_value_tolerance;
      return lit_call(c) + "  expected the ray " + str(c.point) + " + t " + str(expected) +
             " (|d| = 1)\n  got      " + asked + "\n" +
             explain(ch06_test::k_lit_slips, reproduces,
                     !got[i] ? "hint: lit asks first_hit about the shadow ray and compares the "
                               "answer with `light`; see "
                               "docs/06_minimal_tracer.md#exercise-3-the-shadow-test"
                     : origin_right
                         ? "hint: the shadow ray heads for the light's centre with unit length, "
                           "normalize(light_centre - point); see "
                           "docs/06_minimal_tracer.md#exercise-3-the-shadow-test"
                         : "hint: your shadow ray starts at " +
                               (got[i]->origin == c.centre  ? std::string("light_centre")
                                : got[i]->origin == vec3(0) ? std::string("(0, 0, 0)")
                                                            : str(got[i]->origin)) +
                               ", not at the point" +
                               (test::relative_distance(got[i]->direction, expected) <=
                                        k_value_tolerance
                                    ? " (its direction is right)"
                                    : "") +
                               ": it starts at the point itself, {point, normalize(light_centre "
                               "- point)} (the tracers' tolerance keeps it off the surface); see "
                               "docs/06_minimal_tracer.md#exercise-3-the-shadow-test");
    });
  }
  RT_EXPECT(failures.none(), [&] { return failures.report(); });
}

TEST_CASE(
    "lit is true exactly when the light is what the shadow ray hits first; another object first, "
    "or nothing, is a shadow",
    "[exercise][ch06]") {
  Random rng(0x06e7);
  const std::vector<ShadowCase> places = shadow_cases(rng, 4);
  struct Case {
    ShadowCase place;
    std::optional<std::size_t> answer;  // what first_hit says
  };
  std::vector<Case> cases;
  for (const ShadowCase& p : places)
    for (const std::optional<std::size_t> answer :
         {std::optional<std::size_t>(p.light), std::optional<std::size_t>(0),
          std::optional<std::size_t>(p.light + 2), std::optional<std::size_t>()})
      cases.push_back({p, answer});
  const auto run = [](const Case& c, Slip s) {
    const FirstHit answers = [&c](const Ray&) { return c.answer; };
    return s == Slip::none
               ? lit(c.place.point, c.place.centre, c.place.light, answers)
               : ch06_test::model_lit(c.place.point, c.place.centre, c.place.light, answers, s);
  };
  std::vector<bool> got;
  for (const Case& c : cases) {
    try {
      got.push_back(run(c, Slip::none));
    } catch (const std::bad_optional_access&) {  // every other exception passes through
      RT_EXPECT(false, [&] {
        return lit_call(c.place) + "  first_hit answers " + show(c.answer) +
               "\n  got      std::bad_optional_access thrown\n"
               "hint: your lit reads the value of first_hit's answer when it is std::nullopt "
               "(the ray hit nothing): *hit or hit.value() only after testing hit, lit = hit && "
               "*hit == light; see docs/06_minimal_tracer.md#exercise-3-the-shadow-test";
      });
      return;
    }
  }
  const auto reproduces = [&](Slip s) {
    for (std::size_t i = 0; i < cases.size(); ++i)
      if (run(cases[i], s) != got[i]) return false;
    return true;
  };
  Failures failures("lit == (first_hit answers the index `light`)");
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const Case& c = cases[i];
    const bool expected = c.answer && *c.answer == c.place.light;
    failures.record(got[i] == expected, 1, [&] {
      return lit_call(c.place) + "  first_hit answers " + show(c.answer) + "\n  expected " +
             (expected ? "true" : "false") + "\n  got      " + (got[i] ? "true" : "false") + "\n" +
             explain(ch06_test::k_lit_slips, reproduces,
                     "hint: lit is true exactly when first_hit answers the index `light`; another "
                     "object or nothing is a shadow; see "
                     "docs/06_minimal_tracer.md#exercise-3-the-shadow-test");
    });
  }
  RT_EXPECT(failures.none(), [&] { return failures.report(); });
}

namespace {

struct Ball {
  vec3 centre;
  real radius;
};

// The contest's search over spheres (docs/06_minimal_tracer.md, "The sphere test"): it assumes
// a unit direction, takes the near root if it is at least TOL, else the far one.
std::optional<std::size_t> contest_first_hit(const std::vector<Ball>& balls, const Ray& ray) {
  std::optional<std::size_t> nearest;
  real t_nearest = 1e30;
  for (std::size_t i = 0; i < balls.size(); ++i) {
    const vec3 f = balls[i].centre - ray.origin;
    const real b = glm::dot(ray.direction, f);
    const real discriminant = b * b - glm::dot(f, f) + balls[i].radius * balls[i].radius;
    if (!(discriminant > 0)) continue;
    real t = b - std::sqrt(discriminant);
    if (t < k_contest_tol) t = b + std::sqrt(discriminant);
    if (t >= k_contest_tol && t < t_nearest) {
      t_nearest = t;
      nearest = i;
    }
  }
  return nearest;
}

}  // namespace

TEST_CASE(
    "a point is in shadow only when an object lies between it and the light, not beyond the light, "
    "behind the point or beside the ray",
    "[exercise][ch06]") {
  Random rng(0x06e8);
  enum Where { between, beyond, behind, beside, count };
  const char* const where_name[] = {"between the point and the light", "beyond the light",
                                    "behind the point", "beside the shadow ray"};
  struct Case {
    vec3 point;
    std::vector<Ball> balls;  // the light and one other object
    std::size_t light;
    Where where;
  };
  std::vector<Case> cases;
  for (int i = 0; i < 40; ++i) {
    const vec3 point = rng.in_cube(4);
    const real distance = rng.uniform(3, 9);
    const vec3 axis = rng.unit_vector(), side = along_surface(axis, rng);
    const Ball light{point + distance * axis, rng.uniform(0.4, 1)};
    const Where where = Where(i % count);
    Ball other{};
    if (where == between)
      other = {point + rng.uniform(0.3, 0.6) * distance * axis + 0.2 * side, 0.5};
    if (where == beyond) other = {light.centre + rng.uniform(2.5, 4) * axis, rng.uniform(0.5, 1.5)};
    if (where == behind) other = {point - rng.uniform(1, 2) * axis, 0.6};
    if (where == beside)
      other = {point + rng.uniform(0.3, 0.6) * distance * axis + 1.1 * side, 0.8};
    const bool light_first = i % 2 == 0;
    cases.push_back(
        {point, light_first ? std::vector<Ball>{light, other} : std::vector<Ball>{other, light},
         light_first ? std::size_t(0) : std::size_t(1), where});
  }
  const auto run = [](const Case& c, Slip s) {
    const FirstHit first_hit = [&c](const Ray& r) { return contest_first_hit(c.balls, r); };
    const vec3& centre = c.balls[c.light].centre;
    return s == Slip::none ? lit(c.point, centre, c.light, first_hit)
                           : ch06_test::model_lit(c.point, centre, c.light, first_hit, s);
  };
  std::vector<bool> got;
  for (const Case& c : cases) got.push_back(run(c, Slip::none));
  const auto reproduces = [&](Slip s) {
    for (std::size_t i = 0; i < cases.size(); ++i)
      if (run(cases[i], s) != got[i]) return false;
    return true;
  };
  Failures failures(
      "lit is false only for an object between the point and the light (the contest's sphere "
      "test as first_hit)");
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const Case& c = cases[i];
    const bool expected = c.where != between;
    const Ball& light = c.balls[c.light];
    const Ball& other = c.balls[1 - c.light];
    failures.record(got[i] == expected, 1, [&] {
      return "  point " + str(c.point) + ", light " + std::to_string(c.light) + " at " +
             str(light.centre) + " r " + num(light.radius) + ",\n  object " +
             std::to_string(1 - c.light) + " at " + str(other.centre) + " r " + num(other.radius) +
             ", " + where_name[c.where] + "\n  expected lit = " + (expected ? "true" : "false") +
             "\n  got      lit = " + (got[i] ? "true" : "false") + "\n" +
             explain(ch06_test::k_lit_slips, reproduces,
                     "hint: the ray {point, normalize(light_centre - point)} meets an object in "
                     "between before the light; one beyond the light or behind the point is never "
                     "its first hit; see docs/06_minimal_tracer.md#exercise-3-the-shadow-test");
    });
  }
  RT_EXPECT(failures.none(), [&] { return failures.report(); });
}

// --- Exercise 4: the shading formula ---------------------------------------------------------

namespace {

radiance expected_shade(const Surface& s, const radiance& incoming, const radiance& cs,
                        const radiance& ct) {
  return s.kl * s.colour + s.kd * (incoming * s.colour) + s.ks * cs + s.kt * ct;
}

struct ShadeCase {
  Surface surface;
  radiance incoming, cs, ct, got;
};

std::string shade_call(const ShadeCase& c) {
  return "  shade(surface, incoming, reflected, transmitted) with " + show(c.surface) +
         ",\n  incoming = " + str(c.incoming) + ", CS = " + str(c.cs) + ", CT = " + str(c.ct) +
         "\n";
}

// What your C is made of, fitted over all the cases (empty when too few or not a sum of terms).
std::string shade_shape(const std::vector<ShadeCase>& cases) {
  std::vector<ch06_test::ShadeInputs> in;
  std::vector<radiance> got;
  for (const ShadeCase& c : cases) {
    in.push_back({c.surface, c.incoming, c.cs, c.ct});
    got.push_back(c.got);
  }
  return ch06_test::shade_terms(in, got);
}

std::function<bool(Slip)> reproduces_shading(const std::vector<ShadeCase>& cases) {
  return [&cases](Slip s) {
    for (const ShadeCase& c : cases)
      if (!same(ch06_test::model_shade(c.surface, c.incoming, c.cs, c.ct, s), c.got)) return false;
    return true;
  };
}

ShadeCase shade_case(const Surface& surface, const radiance& incoming, const radiance& cs,
                     const radiance& ct) {
  return {surface, incoming, cs, ct, shade(surface, incoming, cs, ct)};
}

}  // namespace

TEST_CASE(
    "the contest's shading formula: C = kd S incoming + ks CS + kt CT + kl S, products of "
    "colours per channel",
    "[exercise][ch06]") {
  Random rng(0x06e9);
  const auto colour = [&](real lo, real hi) {
    return radiance(rng.uniform(lo, hi), rng.uniform(lo, hi), rng.uniform(lo, hi));
  };
  std::vector<ShadeCase> cases;
  for (int i = 0; i < 200; ++i) {
    const Surface surface{colour(0.05, 1), rng.uniform(0.05, 0.95), rng.uniform(0.05, 0.95),
                          rng.uniform(0.05, 0.95), rng.uniform(0.1, 2)};
    cases.push_back(shade_case(surface, colour(0, 2), colour(0, 1.5), colour(0, 1.5)));
  }
  const auto reproduces = reproduces_shading(cases);
  const std::string made_of = shade_shape(cases);
  Failures failures("C = kd S incoming + ks CS + kt CT + kl S");
  for (const ShadeCase& c : cases) {
    const radiance expected = expected_shade(c.surface, c.incoming, c.cs, c.ct);
    const real error = test::relative_distance(c.got, expected);
    failures.record(error <= k_value_tolerance, error, [&] {
      return shade_call(c) + "  expected C = " + str(expected) + "\n  got      C = " + str(c.got) +
             "\n" +
             explain(ch06_test::k_shade_slips, reproduces,
                     led_by(made_of,
                            "hint: C = kd S incoming + ks CS + kt CT + kl S, S = surface.colour, "
                            "each product of two colours per channel (glm's * of two vectors); "
                            "see docs/06_minimal_tracer.md#exercise-4-the-shading-formula"));
    });
  }
  RT_EXPECT(failures.none(), [&] { return failures.report(); });
}

TEST_CASE(
    "a surface with one coefficient shows one term: kd S incoming, ks CS, kt CT or kl S alone; "
    "none is black",
    "[exercise][ch06]") {
  const radiance s{0.9, 0.45, 0.3}, incoming{0.7, 1.3, 0.25}, cs{0.15, 0.6, 1.1},
      ct{1.2, 0.35, 0.8};
  struct Term {
    const char* name;
    Surface surface;
    const char* formula;
  };
  const Term terms[] = {
      {"diffuse", {s, 0.65, 0, 0, 0}, "kd S incoming"},
      {"mirror", {s, 0, 0.35, 0, 0}, "ks CS"},
      {"glass", {s, 0, 0, 0.85, 0}, "kt CT"},
      {"luminous", {s, 0, 0, 0, 1.3}, "kl S"},
      {"dark", {s, 0, 0, 0, 0}, "(0, 0, 0), no coefficient"},
  };
  std::vector<ShadeCase> cases;
  for (const Term& term : terms) cases.push_back(shade_case(term.surface, incoming, cs, ct));
  const auto reproduces = reproduces_shading(cases);
  Failures failures("a surface with one coefficient shows that term alone");
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const ShadeCase& c = cases[i];
    const Term& term = terms[i];
    const radiance expected = expected_shade(c.surface, c.incoming, c.cs, c.ct);
    const real error = test::relative_distance(c.got, expected);
    failures.record(error <= k_value_tolerance, error, [&] {
      return std::string("  a ") + term.name + " surface: C = " + term.formula + "\n" +
             shade_call(c) + "  expected C = " + str(expected) + "\n  got      C = " + str(c.got) +
             "\n" +
             explain(ch06_test::k_shade_slips, reproduces,
                     std::string("hint: for this surface C = ") + term.formula +
                         " (every term has its own coefficient, products of colours per "
                         "channel); see docs/06_minimal_tracer.md#exercise-4-the-shading-formula");
    });
  }
  RT_EXPECT(failures.none(), [&] { return failures.report(); });
}
