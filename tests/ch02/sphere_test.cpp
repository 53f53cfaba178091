// Chapter 02: ray-sphere. Regular cases first, then the hard cases, each run against the
// textbook formula too, which must really fail it (otherwise the case is not hard).
//
// A failing check prints the case in full precision, what was expected, what came back, and
// the hint of the typical mistake that reproduces the answer (sphere_models.h). Sets of many
// cases report one failure per property: how many cases fail, and the worst one.
#include "02_sphere/sphere.h"

#include <cmath>
#include <initializer_list>
#include <sstream>
#include <vector>

#include "02_sphere/sphere_cases.h"
#include "ch02/sphere_models.h"
#include "support/rt_test.h"

using namespace rt;
using namespace rt::ch02_test;
using rt::test::Failures;
using rt::test::num;
using rt::test::str;

namespace {

// One case, all outputs (or those in `checked`), one message: true when it passes.
bool check_case(const Ray& ray, const Sphere& sphere, const Interval& interval,
                const std::string& otherwise, Checked checked = k_all) {
  const HitResult got = intersect(ray, sphere, interval);
  const std::optional<Failure> failure =
      examine(ray, sphere, interval, got, expected_hit(ray, sphere, interval), otherwise, checked);
  RT_EXPECT(!failure, [&] { return failure->message; });
  return !failure;
}

const char* const k_see_solving = "see docs/02_sphere.md#solving-it";

// Several properties of one set: the first that fails in full, the others in one line each
// (how many cases fail), so that a test stays short to read whatever fails.
void expect_properties(std::initializer_list<const Failures*> properties) {
  bool shown = false;
  for (const Failures* f : properties) {
    if (f->none()) continue;
    const std::string report = f->report();
    RT_EXPECT(false, [&] {
      return shown ? "also: " + report.substr(0, report.find("; the worst")) +
                         " (the worst is shown once the above passes)"
                   : report;
    });
    shown = true;
  }
}

}  // namespace

// --- Regular cases ---------------------------------------------------------------------------
// General values: radii other than 1, centres off the origin, directions of other lengths and
// not along an axis, so that the typical mistakes do not coincide with the right answer (r = 1
// hides an unnormalized normal, |d| = 1 a missing a = d.d) or with each other.

TEST_CASE("a ray aimed at the centre hits the near side at its distance minus the radius",
          "[exercise][ch02]") {
  // |f| = 1.47 and r = 1.3, |d| = 1.1: t = (|f| - r) / |d| = 0.155, entering, n = f / |f|.
  const Sphere sphere{{1.5, -0.75, -2}, 1.3};
  const vec3 f{0.6, -0.9, 1.0};
  check_case({sphere.centre + f, -0.75 * f}, sphere, Interval::in_front(),
             "hint: no typical mistake reproduces your answer. Aimed at the centre from outside, "
             "the hit is the near root t1 = (|f| - r) / |d|, entering (front_face "
             "true), with the outward unit normal n = f / |f| and the point c + r n; " +
                 std::string(k_see_solving));
}

TEST_CASE("a ray that passes beside the sphere misses it", "[exercise][ch02]") {
  const Sphere sphere{{-1.25, 0.5, 0.75}, 0.8};
  Random rng(0x02b5e);
  const vec3 origin{2.5, -1.75, 3.25};
  const std::string why =
      "hint: the line passes the centre farther than r: D' = a (r^2 - |l|^2) < 0 (half-b form; D = "
      "b^2 - 4ac < 0 in "
      "the textbook form), a miss; " +
      std::string(k_see_solving);
  for (const real impact : {1.07, 1.6, 3.0})
    if (!check_case(ray_with_impact(origin, sphere, impact * sphere.radius, rng), sphere,
                    Interval::in_front(), why))
      break;
}

TEST_CASE("a ray tangent to the sphere touches it once", "[exercise][ch02]") {
  // Exact numbers: f = (0, -4, 9.5), d = (0, 3, -4), r = 2.5: b' = f.d = -50, a = 25, c = 100,
  // D' = b'^2 - a c = 0 exactly (and l = (0, 2, 1.5), |l| = r), the double root t = 2.
  const Sphere sphere{{1.25, -0.5, 2}, 2.5};
  check_case({sphere.centre + vec3(0, -4, 9.5), {0, 3, -4}}, sphere, Interval::in_front(),
             "hint: a tangent ray has the double root t = -b' / a (half-b form; -b / 2a in the "
             "textbook form), "
             "D = 0: one hit, entering; " +
                 std::string(k_see_solving));
}

TEST_CASE("a ray tangent at its own origin on the surface touches it there, entering",
          "[exercise][ch02]") {
  // o is on the surface to within rounding (|o - c|^2 - r^2 = 7.1e-17 exactly, and sqrt of the
  // rounded f.f is r), d is perpendicular to f exactly (f.d = 0): b' = 0 and D' = a (r -
  // |l|)(r + |l|) = 0 with l = f, so q = -(b' + sign(b') sqrt(D')) = 0 and the double root is
  // t = q / a = 0. Either answer is right: a miss (in exact arithmetic the line passes just
  // outside), or the double root t = 0 where the ray enters (front_face true), n = f / |f|.
  const Sphere sphere{{0.5, -0.25, 0.75}, 1.3};
  const vec3 origin{0.03562332056473538, 0.9642299204008595, 0.75};
  const vec3 f = origin - sphere.centre;
  const Ray ray{origin, {-f.y, f.x, 0}};
  for (const Interval& interval : {Interval::closed(0, k_infinity), Interval::closed(-1, 1)}) {
    const HitResult got = intersect(ray, sphere, interval);
    const bool right =
        !got || (got->t == 0 && got->front_face &&
                 glm::length(got->normal - glm::normalize(f)) <= k_regular_tolerance);
    RT_EXPECT(right, [&] {
      const bool taken_as_far = got && got->t == 0 && !got->front_face;
      return "wrong answer for " + show(ray, sphere, interval) +
             "\n  expected a miss, or t = 0 entering (front_face true), n = " +
             str(glm::normalize(f)) + "\n  got      " + show(got) + "\n" +
             (taken_as_far
                  ? "hint: your t = 0 is taken as the far root t2 (front_face false): here b' = 0 "
                    "and D' = 0, so q = 0 and the other root c / q is +-infinity or NaN (c = "
                    "f.f - r^2 is a hair from 0); for q = 0 the double root is t1 = t2 = q / a, "
                    "so take t_far = t_near when q = 0 (front_face true); see "
                    "docs/02_sphere.md#b-the-origin-near-the-surface-or-a-huge-ground-sphere-the-"
                    "roots-cancel"
                  : "hint: a double root t = -b' / a = 0 is the near root: the ray enters there, "
                    "front_face true, n = normalize(f + t d) = f / |f|; see "
                    "docs/02_sphere.md#solving-it");
    });
    if (!right) break;
  }
}

TEST_CASE("a ray that starts inside the sphere hits the far side from within", "[exercise][ch02]") {
  const Sphere sphere{{0.75, -1.5, 2.25}, 2.2};
  const std::string why =
      "hint: no typical mistake reproduces your answer. From inside, c = f.f - r^2 < 0 and the "
      "roots have opposite signs, t1 < 0 < t2: the hit is t2, where the ray leaves, with "
      "front_face false and the normal outward; " +
      std::string(k_see_solving);
  // Moving towards the centre's side (b' = f.d < 0), then away from it (b' > 0).
  if (check_case({sphere.centre + vec3(0.4, 0.7, -0.3), {1.17, -0.455, 0.78}}, sphere,
                 Interval::in_front(), why))
    check_case({sphere.centre + vec3(0.4, 0.7, -0.3), {0.9, 1.1, -0.35}}, sphere,
               Interval::in_front(), why);
}

TEST_CASE("a sphere behind the ray is missed", "[exercise][ch02]") {
  const Sphere sphere{{0.5, 1.25, -0.75}, 1.4};
  const std::string why =
      "hint: no typical mistake reproduces your answer. Both roots are negative here, the "
      "sphere is behind the origin, and in_front() = (0, infinity) contains neither: a miss; " +
      std::string(k_see_solving);
  const vec3 f{1.9, -1.3, 2.6};
  // Leaving along the line through (near) the centre, and obliquely; both lines meet the sphere.
  if (check_case({sphere.centre + f, 0.8 * f + vec3(0.1, 0.05, -0.02)}, sphere,
                 Interval::in_front(), why))
    check_case({sphere.centre + f, vec3(0.45, -0.6, 1.3)}, sphere, Interval::in_front(), why);
}

TEST_CASE("the interval's ends decide: open ends exclude, closed ends include, a far end cuts off",
          "[exercise][ch02]") {
  // f = -5 d with d = (3, 0, -4), |d| = 5, r = 10: the roots are exactly 3 and 7 (l = 0).
  const Sphere sphere{{1.25, -0.5, 2}, 10};
  const Ray ray{sphere.centre + vec3(-15, 0, 20), {3, 0, -4}};
  const std::string why =
      "hint: with the roots t1 = 3 and t2 = 7, the answer is t1 if interval.contains(t1), else t2 "
      "if "
      "interval.contains(t2), else a miss; see docs/02_sphere.md#the-exercise";
  bool ok = true;
  for (const Interval& interval :
       {Interval::closed(0, 3), Interval::open(0, 3), Interval::open(0, 2.5), Interval::open(3, 10),
        Interval::closed_open(7, 8), Interval::open(7, 8), Interval::open(3.5, 6.5),
        Interval::open_closed(-1, 3)})
    if (!(ok = check_case(ray, sphere, interval, why))) break;
  // The line reversed: the roots are -7 and -3, and an interval below 0 holds them (the
  // sphere is behind the origin, yet the interval asks for it).
  const Ray reversed{ray.origin, -ray.direction};
  const std::string why_reversed =
      "hint: the ray reversed has the roots t1 = -7 and t2 = -3: the answer is t1 if "
      "interval.contains(t1), else t2 if interval.contains(t2), else a miss, also below 0; see "
      "docs/02_sphere.md#the-exercise";
  if (ok)
    for (const Interval& interval : {Interval::closed(-10, 0), Interval::open(-7, -2)})
      if (!check_case(reversed, sphere, interval, why_reversed)) break;
}

TEST_CASE("the direction need not be unit length: t scales, the hit point does not",
          "[exercise][ch02]") {
  const Sphere sphere{{0.5, -0.25, -4}, 1.5};
  const vec3 unit = glm::normalize(vec3(0.1, -0.05, -1));
  const std::string why =
      "hint: no typical mistake reproduces your answer. With d scaled by s, t scales by 1 / s "
      "and the point o + t d stays the same (a = d.d and b' = f.d scale with d); see "
      "docs/02_sphere.md#inserting-the-ray";
  for (real scale : {0.37, 3.0, 1e-3, 1e5})
    if (!check_case({{0.25, 0.125, 0.5}, scale * unit}, sphere, Interval::in_front(), why)) break;
}

TEST_CASE("the normal is the outward unit vector at the hit point", "[exercise][ch02]") {
  const Sphere sphere{{3, -2, 1}, 2.5};
  Random rng(0x02a11);
  Failures failures("the normal of a hit from outside");
  for (int i = 0; i < 500; ++i) {
    const Ray ray =
        ray_with_impact(sphere.centre + 10.0 * rng.unit_vector(), sphere, rng.uniform(0, 2.4), rng);
    const HitResult got = intersect(ray, sphere, Interval::in_front());
    const std::optional<Failure> f = examine(ray, sphere, Interval::in_front(), got,
                                             expected_hit(ray, sphere, Interval::in_front()),
                                             "hint: the normal is n = (p - c) / r = normalize(f + "
                                             "t d): unit length and pointing outward; see "
                                             "docs/02_sphere.md#the-normal-and-front_face",
                                             Checked{true, false, false, true, false});
    failures.record(!f, f ? f->badness : 0, [&] { return f->message; });
  }
  RT_EXPECT(failures.none(), [&] { return failures.report(); });
}

// --- Hard cases ------------------------------------------------------------------------------
// Each set comes from sphere_cases.h, with its reference answer in double-double; each test
// also runs the textbook formula, which must really fail the case (otherwise it is not hard).

namespace {

// The reference answer of a set's case as a hit (only t and hit or miss are compared).
HitResult reference_hit(const SphereCase& c, bool far_root) {
  const bool hit = c.hit && (far_root || c.t_near > 0 || c.t_far > 0);
  if (!hit) return std::nullopt;
  return Hit{far_root ? c.t_far : (c.t_near > 0 ? c.t_near : c.t_far), {}, {}, true};
}

std::string show_case(const SphereCase& c, const Interval& interval, const HitResult& expected,
                      const HitResult& got) {
  return "  " + show(c.ray, c.sphere, interval) + "\n  expected " +
         (expected ? "t = " + num(expected->t) : "a miss") + "\n  got      " +
         (got ? "t = " + num(got->t) : "a miss") + "\n";
}

// Hit or miss over a set, in_front(): one failure, the first wrong case. True when none.
bool check_decisions(const std::vector<SphereCase>& cases, const std::string& property,
                     const std::string& otherwise) {
  Failures failures(property);
  for (const SphereCase& c : cases) {
    const HitResult got = intersect(c.ray, c.sphere, Interval::in_front());
    const HitResult expected = reference_hit(c, false);
    failures.record(got.has_value() == expected.has_value(), 1, [&] {
      return show_case(c, Interval::in_front(), expected, got) +
             diagnose_hard(c.ray, c.sphere, Interval::in_front(), got, expected,
                           Output::hit_or_miss, otherwise);
    });
  }
  RT_EXPECT(failures.none(), [&] { return failures.report(); });
  return failures.none();
}

// The relative error of t over a set (the near root over all t, or the far root alone), as
// worst_relative_error measures it: one failure, the worst case.
Failures check_t(const std::vector<SphereCase>& cases, bool far_root, real tolerance,
                 const std::string& property, const std::string& otherwise) {
  Failures failures(property + " (tolerance " + num(tolerance) + ")");
  for (const SphereCase& c : cases) {
    const Interval interval = far_root
                                  ? Interval::open(c.t_near + (c.t_far - c.t_near) / 2, k_infinity)
                                  : Interval::closed(-k_infinity, k_infinity);
    const HitResult got = intersect(c.ray, c.sphere, interval);
    const HitResult want =
        Hit{far_root ? c.t_far : c.t_near, {}, {}, true};  // the sets' rays all meet the sphere
    const real error = got ? std::abs(got->t - want->t) / std::abs(want->t) : k_infinity;
    failures.record(error <= tolerance, std::isnan(error) ? k_infinity : error, [&] {
      return show_case(c, interval, want, got) + "  relative error " + num(error) + "\n" +
             diagnose_hard(c.ray, c.sphere, interval, got, want,
                           got ? Output::t : Output::hit_or_miss, otherwise);
    });
  }
  return failures;
}

// The sets must be hard: the textbook formula really fails them (a check of the sets, not of
// your code).
void expect_textbook_fails(bool fails, const std::string& what) {
  RT_EXPECT(fails, [&] {
    return "the set is not hard any more: the textbook formula passes it (" + what + ")";
  });
}

}  // namespace

TEST_CASE("a small sphere far away: hit or miss is decided right over the whole silhouette",
          "[exercise][ch02]") {
  for (auto [distance, radius] : {std::pair{1e6, 1e-3}, {1e8, 1.0}, {1e4, 1e-5}}) {
    const auto cases = far_sphere_cases(distance, radius, 2000, 0x02f4a);
    const int textbook = wrong_decisions(cases, intersect_textbook);
    expect_textbook_fails(textbook > 20,
                          "wrong decisions " + std::to_string(textbook) + " of 2000");
    const std::string set = "sphere of radius " + num(radius) + " at distance " + num(distance);
    const bool ok =
        check_decisions(cases,
                        "hit or miss, " + set + " (the textbook formula gets " +
                            std::to_string(textbook) + " wrong)",
                        "hint: near the silhouette hit or miss depends on D' = a (r - |l|)(r + "
                        "|l|) (half-b form) with "
                        "l = f - (f.d / d.d) d; see "
                        "docs/02_sphere.md#a-a-small-sphere-far-away-the-discriminant-cancels");
    if (!ok) break;  // one set's message is enough
  }
}

namespace {
// At the silhouette (impact parameter 1, in radii) t itself is ill-conditioned: the far set
// keeps only rays with an impact below this, 1% of a radius inside it.
constexpr real k_max_far_impact = 0.99;
// The textbook formula must fail each hard set by at least this much (its measured errors are
// 1e-7 to 1e+2, docs/02_sphere.md#precision), so that the set is known to be hard: errors in
// radii far away, relative errors of t near the surface, on it, and on a huge ground sphere.
constexpr real k_textbook_far_error = 1e-2;
constexpr real k_textbook_near_error = 1e-6;
constexpr real k_textbook_surface_error = 1e-2;
constexpr real k_textbook_ground_error = 1e-9;
}  // namespace

TEST_CASE("a small sphere far away: t is accurate relative to the radius", "[exercise][ch02]") {
  std::vector<SphereCase> cases;
  for (const SphereCase& c : far_sphere_cases(1e6, 1e-3, 4000, 0x02f4b))
    if (c.impact < k_max_far_impact) cases.push_back(c);
  // t is about 1e6: one ulp of it is 1.2e-10, that is 1.2e-7 of the radius; the textbook
  // formula's error is some 1e-2 of it.
  constexpr real k_t_tolerance = 1e-5;
  real worst_textbook = 0;
  Failures failures("|t - exact| |d| / r, sphere of radius 1e-3 at 1e6 (tolerance " +
                    num(k_t_tolerance) + ")");
  for (const SphereCase& c : cases) {
    const real length = glm::length(c.ray.direction);
    const auto error = [&](const HitResult& h) {
      return h ? std::abs(h->t - c.t_near) * length / c.sphere.radius : k_infinity;
    };
    worst_textbook =
        std::max(worst_textbook, error(intersect_textbook(c.ray, c.sphere, Interval::in_front())));
    const HitResult got = intersect(c.ray, c.sphere, Interval::in_front());
    const real e = error(got);
    failures.record(e <= k_t_tolerance, std::isnan(e) ? k_infinity : e, [&] {
      const HitResult want = Hit{c.t_near, {}, {}, true};
      return show_case(c, Interval::in_front(), want, got) + "  error " + num(e) + " radii\n" +
             diagnose_hard(c.ray, c.sphere, Interval::in_front(), got, want,
                           got ? Output::t : Output::hit_or_miss,
                           "hint: the error in the discriminant moves t by its square root: use D' "
                           "= a (r - |l|)(r + |l|) "
                           "(Hearn and Baker); see "
                           "docs/02_sphere.md#a-a-small-sphere-far-away-the-discriminant-cancels");
    });
  }
  expect_textbook_fails(worst_textbook > k_textbook_far_error,
                        "its error " + num(worst_textbook) + " radii");
  RT_EXPECT(failures.none(), [&] { return failures.report(); });
}

namespace {
// Relative errors of t the stable formula stays within on the hard sets (it reaches 1.4e-15,
// 7.4e-14 and 1.9e-14 of them, docs/02_sphere.md#precision), with room for a careful
// different order of operations; the textbook formula is off by 1e-7 to 1e+2 there.
constexpr real k_near_t_tolerance = 1e-12;  // origins 1e-6 to 1e-12 radii off the surface
constexpr real k_tiny_t_tolerance = 1e-9;   // on the surface: t is c / q with c exact to a few ulps
constexpr real k_far_t_tolerance = 1e-13;   // the far root q / a does not cancel at all
constexpr real k_ground_t_tolerance = 1e-12;  // a huge ground sphere seen from close by

const char* const k_near_surface_fallback =
    "hint: near the surface c = f.f - r^2 cancels (compute it with rt::power_of_point), and so "
    "does the near root "
    "(-b' - sqrt(D')) / a (half-b form): take q = -(b' + sign(b') sqrt(D')), t = c / q (textbook "
    "form, b = 2 f.d: "
    "q = -(b + sign(b) sqrt(D)) / 2); see docs/02_sphere.md#c-c-itself-cancels-near-the-surface";
}  // namespace

TEST_CASE("a ray that starts a hair off the surface hits it at the right tiny distance",
          "[exercise][ch02]") {
  std::vector<SphereCase> cases;
  for (real scale : {1.0, 1e4})
    for (real hair : {1e-6, 1e-9, 1e-12}) {
      const auto some = near_surface_cases(scale, hair, 300, 0x02ba1);
      cases.insert(cases.end(), some.begin(), some.end());
    }
  const real textbook = worst_relative_error(cases, false, intersect_textbook);
  expect_textbook_fails(textbook > k_textbook_near_error, "its relative error " + num(textbook));
  const Failures near =
      check_t(cases, false, k_near_t_tolerance,
              "relative error of the near t from 1e-6 to 1e-12 radii off the surface",
              k_near_surface_fallback);
  expect_properties({&near});
}

TEST_CASE(
    "a ray that starts on the surface finds the surface at its origin and the far side beyond",
    "[exercise][ch02]") {
  // The rounded origin is a little inside or outside; the reference knows which.
  const auto cases = near_surface_cases(10, 0, 1000, 0x02ba2);
  const real textbook = worst_relative_error(cases, false, intersect_textbook);
  expect_textbook_fails(textbook > k_textbook_surface_error, "its relative error " + num(textbook));
  const Failures near = check_t(cases, false, k_tiny_t_tolerance,
                                "relative error of the tiny near t", k_near_surface_fallback);
  const Failures far = check_t(
      cases, true, k_far_t_tolerance, "relative error of the far t",
      "hint: the far root q / a (half-b form) must not be disturbed by the near one; see "
      "docs/02_sphere.md#b-the-origin-near-the-surface-or-a-huge-ground-sphere-the-roots-cancel");
  expect_properties({&near, &far});
}

TEST_CASE("a huge sphere as the ground, seen from close by, is hit at the right distance",
          "[exercise][ch02]") {
  std::vector<SphereCase> cases;
  for (real radius : {1e6, 6.4e6 /* the Earth, in metres */, 1e9}) {
    const auto some = ground_cases(radius, 500, 0x02a7d);
    cases.insert(cases.end(), some.begin(), some.end());
  }
  const real textbook = worst_relative_error(cases, false, intersect_textbook);
  expect_textbook_fails(textbook > k_textbook_ground_error, "its relative error " + num(textbook));
  const Failures ground = check_t(cases, false, k_ground_t_tolerance,
                                  "relative error of the distance to a ground of radius 1e6 to 1e9",
                                  k_near_surface_fallback);
  expect_properties({&ground});
}

TEST_CASE("an eye at the centre of a huge sky sphere or of a tiny one hits it at the radius",
          "[exercise][ch02]") {
  // f = o - c is 0 or tiny here while r is 1e140 or 1e-140: only a scale taken from the larger
  // of |f| and r keeps r' about 1.
  const std::string see = "; see docs/02_sphere.md#d-the-whole-range-of-double";
  const std::string otherwise =
      "hint: from (near) the centre of a sphere of radius 1e140 or 1e-140 the ray hits it at "
      "t = r / |d|: scale the scene by 2^-m with 2^m the size of the larger of |f| and r" +
      see;
  struct Sky {
    Ray ray;
    Sphere sphere;
  };
  const std::vector<Sky> skies = {
      {{{0, 0, 0}, {1, 0, 0}}, {{0, 0, 0}, 1e140}},
      {{{1e-30, 0, 0}, {0.6, 0, -0.8}}, {{0, 0, 0}, 1e140}},
      {{{2, -3, 5}, {-0.3, 0.4, 1.2}}, {{2, -3, 5}, 1e140}},
      {{{0, 0, 0}, {1e-140, 0, 0}}, {{0, 0, 0}, 1e-140}},
      {{{1e-150, 0, 0}, {0, 2e-140, 0}}, {{0, 0, 0}, 1e-140}},
  };
  const Interval in_front = Interval::in_front();
  // The scale's own slips first (the regular models know nothing of m): one whose model gives
  // the code's answers on every sky here, hits and misses alike.
  std::vector<HitResult> yours;
  for (const Sky& s : skies) yours.push_back(intersect(s.ray, s.sphere, in_front));
  const auto named_slip = [&]() -> std::optional<ScaleSlip> {
    for (const ScaleSlip slip : scale_slips()) {
      bool all = true;
      for (std::size_t i = 0; i < skies.size() && all; ++i)
        all = agrees(scaled_model(skies[i].ray, skies[i].sphere, in_front, slip), yours[i]);
      if (all) return slip;
    }
    return std::nullopt;
  };
  for (std::size_t i = 0; i < skies.size(); ++i) {
    const Sky& s = skies[i];
    const std::optional<Failure> failure = examine(
        s.ray, s.sphere, in_front, yours[i], expected_hit(s.ray, s.sphere, in_front), otherwise);
    if (!failure) continue;
    const std::string& message = failure->message;
    const std::size_t hint_at = message.find("\nhint: ");
    const std::optional<ScaleSlip> slip = named_slip();
    RT_EXPECT(false, [&] {
      return slip && hint_at != std::string::npos
                 ? message.substr(0, hint_at + 1) + scale_slip_hint(*slip) + see
                 : message;
    });
    break;
  }
}

TEST_CASE("grazing rays from far away: hit or miss is decided right a hair inside and outside",
          "[exercise][ch02]") {
  const auto cases = grazing_cases(4000, 0x026a2);
  const int textbook = wrong_decisions(cases, intersect_textbook);
  expect_textbook_fails(textbook > 50, "wrong decisions " + std::to_string(textbook) + " of 4000");
  check_decisions(cases,
                  "hit or miss of grazing rays (the textbook formula gets " +
                      std::to_string(textbook) + " wrong)",
                  "hint: at the silhouette D' is the difference of two large numbers; compute it "
                  "as a (r - |l|)(r + |l|) "
                  "(Hearn and Baker); see "
                  "docs/02_sphere.md#a-a-small-sphere-far-away-the-discriminant-cancels");
}

TEST_CASE("NaN, infinity and degenerate spheres give a miss, never a NaN hit", "[exercise][ch02]") {
  const real nan = std::nan(""), inf = k_infinity;
  const Sphere sphere{{0.5, -0.25, 0.75}, 1.5};
  const Ray good{{1, 0.5, 5}, {-0.1, -0.15, -1}};
  // Each case with the check that refuses it, so that the hint names the one left out.
  const char* const finite = "every coordinate finite (is_finite: NaN fails every comparison)";
  const char* const radius =
      "!(radius > 0), which refuses 0, a negative radius and NaN alike (radius == 0 or radius < 0 "
      "alone lets the others through)";
  const char* const range =
      "the absolute coordinates of o, c, d and r adding up to less than k_max_coordinate";
  struct Bad {
    const char* what;
    Ray ray;
    Sphere sphere;
    const char* check;
  };
  const std::vector<Bad> bad = {
      {"a NaN in the origin", {{nan, 0.5, 5}, good.direction}, sphere, finite},
      {"a NaN in the direction", {good.origin, {-0.1, nan, -1}}, sphere, finite},
      {"an infinite origin", {{1, 0.5, inf}, good.direction}, sphere, finite},
      {"an infinite direction", {good.origin, {-0.1, -0.15, -inf}}, sphere, finite},
      {"a zero direction", {good.origin, {0, 0, 0}}, sphere, "d.d > 0"},
      {"a radius of 0", good, {sphere.centre, 0}, radius},
      {"a negative radius", good, {sphere.centre, -1.5}, radius},
      {"a NaN radius", good, {sphere.centre, nan}, radius},
      {"an infinite radius", good, {sphere.centre, inf}, "a finite radius (std::isfinite)"},
      {"a NaN in the centre", good, {{nan, -0.25, 0.75}, 1.5}, finite},
      {"an infinite centre", good, {{0.5, -0.25, -inf}, 1.5}, finite},
      {"a direction beyond k_max_coordinate", {good.origin, {-0.1, -0.15, -1e200}}, sphere, range},
      {"an origin beyond k_max_coordinate", {{1, 0.5, 1e300}, {-0.1, -0.15, -1}}, sphere, range},
      {"a radius beyond k_max_coordinate", good, {sphere.centre, 1e151}, range},
  };
  Failures failures("degenerate input is a miss");
  for (const Bad& b : bad)
    for (const Interval& interval :
         {Interval::in_front(), Interval::closed(-inf, inf), Interval::closed(0, inf)}) {
      const HitResult hit = intersect(b.ray, b.sphere, interval);
      failures.record(!hit, 1, [&] {
        return std::string("  ") + b.what + ": " + show(b.ray, b.sphere, interval) +
               "\n  expected a miss\n  got      " + show(hit) + "\nhint: you return a hit for " +
               b.what + "; the check that refuses it: " + b.check +
               "; check the input first (radius > 0 and finite, finite coordinates whose "
               "absolute values add up to less than k_max_coordinate, d.d > 0), and that t is "
               "finite; see docs/02_sphere.md#the-exercise";
      });
    }
  RT_EXPECT(failures.none(), [&] { return failures.report(); });
}

namespace {
// The random test's tolerances. Everything is computed from coordinates of size
// |centre| + r + |origin|: the point lies on the surface within 64 of their ulps; the normal is
// normalized, so its length is 1 within a few ulps (4 eps); t is right within 1e-6 radii
// (the tangent-like rays near the silhouette), or those 64 ulps.
constexpr real k_surface_ulps = 64;
constexpr real k_normal_length_tolerance = 4 * k_epsilon;
constexpr real k_t_radii = 1e-6;
// Rays whose impact parameter is within this of 1 (radius) graze the silhouette: hit or miss
// there is decided by rounding, so the random test skips them.
constexpr real k_silhouette_margin = 1e-9;
// A normal (p - c) / r left unnormalized equals the page's, from the answer's own t, to a few
// roundings of p - c and of the division: 8 ulps.
constexpr real k_unprojected_tolerance = 8 * k_epsilon;
}  // namespace

TEST_CASE("random rays at every scale: hits lie on the surface, normals face out, t is the nearest",
          "[exercise][ch02]") {
  Random rng(0x02d0e);
  int hits = 0;
  Failures decided("hit or miss"), on_surface("the point on the surface (64 ulps)"),
      unit("|n| = 1 within 4 eps"), outward("the normal points outward"),
      nearest("t is the nearest root in front"), face("front_face");
  for (int i = 0; i < 20000; ++i) {
    const real scale = std::pow(10.0, rng.uniform(-3, 6));
    const Sphere sphere{
        scale * vec3(rng.uniform(-10, 10), rng.uniform(-10, 10), rng.uniform(-10, 10)),
        scale * rng.uniform(0.1, 3)};
    const vec3 origin =
        scale * vec3(rng.uniform(-20, 20), rng.uniform(-20, 20), rng.uniform(-20, 20));
    const Ray ray = ray_with_impact(origin, sphere, sphere.radius * rng.uniform(0, 1.3), rng);
    const Ray scaled{ray.origin, ray.direction * std::pow(10.0, rng.uniform(-3, 3))};
    const SphereCase exact = reference_case(scaled, sphere);
    if (std::abs(exact.impact - 1) < k_silhouette_margin) continue;
    const Interval in_front = Interval::in_front();
    const HitResult got = intersect(scaled, sphere, in_front);
    const HitResult expected = expected_hit(scaled, sphere, in_front);
    const auto describe = [&](const std::string& what, Output o, const std::string& otherwise) {
      return [&, what, o, otherwise] {
        return "  case " + std::to_string(i) + ": " + show(scaled, sphere, in_front) +
               "\n  expected " + show(expected, o) + "\n  got      " + show(got, o) +
               (what.empty() ? "" : "\n  " + what) + "\n" +
               diagnose_regular(scaled, sphere, in_front, got, expected, o, otherwise);
      };
    };
    decided.record(got.has_value() == expected.has_value(), 1,
                   describe("", Output::hit_or_miss,
                            "hint: hit or miss is decided by D' >= 0 and the interval; see "
                            "docs/02_sphere.md#solving-it"));
    if (!got || !expected) continue;
    ++hits;
    const real magnitude = glm::length(sphere.centre) + sphere.radius + glm::length(scaled.origin);
    const real off_surface =
        std::abs(glm::length(got->point - sphere.centre) - sphere.radius) / (k_epsilon * magnitude);
    on_surface.record(
        off_surface <= k_surface_ulps, off_surface,
        describe("|p - c| - r is " + num(off_surface) + " ulps of |c| + r + |o|", Output::point,
                 "hint: the point must lie on the sphere: c + r n with n = normalize(f + t d); see "
                 "docs/02_sphere.md#the-normal-and-front_face"));
    const real length_error = std::abs(glm::length(got->normal) - 1);
    unit.record(length_error <= k_normal_length_tolerance, length_error, [&] {
      // Diagnosed from the answer's own t: the normal (p - c) / r from p = o + t d, as rounded.
      const vec3 p = scaled.origin + got->t * scaled.direction;
      const bool unprojected =
          glm::length(got->normal - (p - sphere.centre) / sphere.radius) <= k_unprojected_tolerance;
      std::string hint =
          unprojected
              ? hint_of(Slip::normal_unprojected)
              : diagnose_regular(scaled, sphere, in_front, got, expected, Output::normal,
                                 "hint: the normal must have unit length: normalize(f + t d); see "
                                 "docs/02_sphere.md#the-normal-and-front_face");
      return "  case " + std::to_string(i) + ": " + show(scaled, sphere, in_front) + "\n  got " +
             show(got, Output::normal) + "\n" + hint;
    });
    outward.record(glm::dot(got->normal, got->point - sphere.centre) > 0, 1,
                   describe("n.(p - c) <= 0", Output::normal,
                            "hint: the normal points outward, (p - c) / r; see "
                            "docs/02_sphere.md#the-normal-and-front_face"));
    const real t_error = std::abs(got->t - expected->t) * glm::length(scaled.direction);
    const real t_allowed = k_t_radii * sphere.radius + k_surface_ulps * k_epsilon * magnitude;
    nearest.record(
        t_error <= t_allowed, t_error / t_allowed,
        describe("|t - exact| |d| = " + num(t_error) + ", allowed " + num(t_allowed), Output::t,
                 "hint: t is the near root if it is in front, else the far root; see "
                 "docs/02_sphere.md#solving-it"));
    face.record(got->front_face == expected->front_face, 1,
                describe("", Output::front_face,
                         "hint: front_face is true for the near root (entering), false for the far "
                         "root (leaving); see "
                         "docs/02_sphere.md#the-normal-and-front_face"));
  }
  expect_properties({&decided, &nearest, &on_surface, &unit, &outward, &face});
  RT_EXPECT(hits > 5000, [&] {
    return "only " + std::to_string(hits) + " of the random rays hit: the set is broken";
  });
}

// --- The whole range of double ---------------------------------------------------------------
// The contract allows any direction length and any size below k_max_coordinate. The same
// scenes as at unit size, scaled by powers of two (exactly), must give the same answers
// scaled: t by 2^(m - k) for the scene scaled by 2^m and the direction by 2^k.

namespace {

// The stable formula of the page in plain double, without scaling: the model of the mistake
// this test looks for (a r^2 = |d|^2 r^2 leaves double's range).
HitResult unscaled_model(const Ray& ray, const Sphere& sphere) {
  const vec3 f = ray.origin - sphere.centre, d = ray.direction;
  const real a = glm::dot(d, d), b = glm::dot(f, d), r = sphere.radius;
  const vec3 l = f - (b / a) * d;
  const real l_length = glm::length(l);
  const real discriminant = a * ((r - l_length) * (r + l_length));
  if (!(a > 0) || !(discriminant >= 0)) return std::nullopt;
  const real q = -(b + std::copysign(std::sqrt(discriminant), b));
  real t1 = q / a, t2 = q != 0 ? (glm::dot(f, f) - r * r) / q : t1;
  if (t1 > t2) std::swap(t1, t2);
  const real t = t1 > 0 ? t1 : t2;
  if (!(t > 0) || !std::isfinite(t)) return std::nullopt;
  return Hit{t, ray.origin + t * d, vec3(0), t1 > 0};
}

// Unit-sized scenes of every kind the chapter has: outside and hitting, outside and missing,
// inside, and a hair (1e-9 r) off the surface, where c cancels. Radii and directions of
// general length, no axis-aligned rays.
std::vector<SphereCase> unit_sized_cases(Random& rng) {
  std::vector<SphereCase> cases;
  for (int i = 0; i < 60; ++i) {
    const Sphere sphere{rng.in_cube(3), rng.uniform(0.3, 2)};
    const vec3 outside = sphere.centre + sphere.radius * rng.uniform(1.5, 6) * rng.unit_vector();
    const real impact = i % 3 == 2 ? rng.uniform(1.05, 1.5) : rng.uniform(0, 0.95);
    Ray ray = ray_with_impact(outside, sphere, impact * sphere.radius, rng);
    ray.direction *= rng.uniform(0.3, 3) / glm::length(ray.direction);
    cases.push_back(reference_case(ray, sphere));
    const vec3 inside = sphere.centre + sphere.radius * rng.uniform(0, 0.9) * rng.unit_vector();
    cases.push_back(reference_case({inside, rng.uniform(0.3, 3) * rng.unit_vector()}, sphere));
  }
  const auto near_surface = near_surface_cases(1, 1e-9, 40, 0x02ba3);
  cases.insert(cases.end(), near_surface.begin(), near_surface.end());
  return cases;
}

// Two answers are the same: both a miss, or t within k_probe_agreement relative and the point
// within it of the scene's size (a model's operations may round differently).
bool same_answer(const HitResult& a, const HitResult& b, real size) {
  if (a.has_value() != b.has_value()) return false;
  return !a || (std::abs(a->t - b->t) <= k_probe_agreement * std::abs(b->t) &&
                glm::length(a->point - b->point) <= k_probe_agreement * size);
}

// The code under test and a scaling slip's model agree on some of the unit scenes scaled far
// beyond unit size (where any code must scale): hits from outside and inside, misses, and
// origins a hair off the surface.
bool agrees_on_controls(ScaleSlip slip, const std::vector<SphereCase>& unit_cases) {
  const std::pair<int, int> scales[] = {{-332, 100}, {478, -100}, {100, 332}};
  for (const auto& [m, k] : scales)
    for (std::size_t i = 0; i < unit_cases.size(); i += 7) {
      const SphereCase& unit = unit_cases[i];
      const Sphere sphere{scale_by_power_of_two(unit.sphere.centre, m),
                          std::ldexp(unit.sphere.radius, m)};
      const Ray ray{scale_by_power_of_two(unit.ray.origin, m),
                    scale_by_power_of_two(unit.ray.direction, k)};
      const real size = glm::length(sphere.centre) + sphere.radius + glm::length(ray.origin);
      if (!same_answer(scaled_model(ray, sphere, Interval::in_front(), slip),
                       intersect(ray, sphere, Interval::in_front()), size))
        return false;
    }
  return true;
}

// t relative to the reference, and the normal: what double gives at unit size, with room.
constexpr real k_range_t_tolerance = 1e-12;
// A ratio of two t that is an exact power of two has a whole log2, to its rounding.
constexpr real k_whole_power = 1e-9;
// The badness of a wrong hit or miss: above every error of t, below a t 2^N times too large.
constexpr real k_wrong_decision = 1e300;
constexpr real k_range_normal_tolerance = 1e-12;

}  // namespace

TEST_CASE(
    "a sphere 1e144 large or 1e-144 small, along a direction up to 1e141 long or 1e-301 short, is "
    "hit as at unit size",
    "[exercise][ch02]") {
  Random rng(0x02e10);
  const std::vector<SphereCase> unit_cases = unit_sized_cases(rng);
  // 2^478 = 7.8e143 and 2^-478: coordinates of up to 10 stay below k_max_coordinate = 1e150.
  const int scene_exponents[] = {-478, -332, -100, 0, 100, 332, 478};
  const int direction_exponents[] = {-1000, -332, -100, 0, 100, 332, 468};
  Failures failures("the same scene at another scale gives the same hit, scaled");
  for (const int m : scene_exponents)
    for (const int k : direction_exponents) {
      if (std::abs(m - k) > 1000) continue;  // t itself would leave double's range
      for (const SphereCase& unit : unit_cases) {
        const Sphere sphere{scale_by_power_of_two(unit.sphere.centre, m),
                            std::ldexp(unit.sphere.radius, m)};
        const Ray ray{scale_by_power_of_two(unit.ray.origin, m),
                      scale_by_power_of_two(unit.ray.direction, k)};
        const bool expected = unit.hit && (unit.t_near > 0 || unit.t_far > 0);
        const real t_unit = unit.t_near > 0 ? unit.t_near : unit.t_far;
        const real t_expected = std::ldexp(t_unit, m - k);
        const vec3 normal_expected =
            expected ? (unit.ray.origin + t_unit * unit.ray.direction - unit.sphere.centre) /
                           unit.sphere.radius
                     : vec3(0);
        const HitResult hit = intersect(ray, sphere, Interval::in_front());
        const real size = glm::length(sphere.centre) + sphere.radius + glm::length(ray.origin);
        const vec3 point_expected = sphere.centre + sphere.radius * normal_expected;
        // The case shown is the one that says most: a t off by an exact power of two (the
        // scaling's mistakes) before a wrong hit or miss, before the largest error.
        real badness = 0;
        if (hit.has_value() != expected) {
          badness = k_wrong_decision;
        } else if (hit) {
          const real t_error = std::abs(hit->t - t_expected) / t_expected;
          const real normal_error = glm::length(hit->normal - normal_expected);
          const real point_error = glm::length(hit->point - point_expected) / size;
          const real power = std::log2(hit->t / t_expected);
          badness =
              std::isnan(t_error + normal_error + point_error)
                  ? k_wrong_decision
                  : std::min(std::max({t_error, normal_error, point_error}), k_wrong_decision / 2);
          if (hit->front_face != (unit.t_near > 0)) badness = k_wrong_decision;
          if (std::isfinite(power) && std::abs(power) >= 1 &&
              std::abs(power - std::round(power)) < k_whole_power)
            badness = k_infinity;
        }
        const bool ok = badness <= k_range_t_tolerance && badness <= k_range_normal_tolerance;
        failures.record(ok, badness, [&] {
          std::ostringstream out;
          out << "  scene scaled by 2^" << m << ", direction by 2^" << k << ": ray "
              << str(ray.origin) << " + t " << str(ray.direction) << ", sphere "
              << str(sphere.centre) << " r " << num(sphere.radius) << "\n";
          out << "  expected "
              << (expected ? "a hit at t = " + num(t_expected) : std::string("a miss"));
          if (expected)
            out << (unit.t_near > 0 ? " (entering)" : " (leaving)")
                << ", n = " << str(normal_expected);
          if (expected) out << ", p = " << str(point_expected);
          out << "\n  got      "
              << (hit ? "a hit at t = " + num(hit->t) + ", n = " + str(hit->normal) +
                            ", p = " + str(hit->point)
                      : std::string("a miss"))
              << "\n";
          // A slip of the scaling itself: its model gives the code's answer here and on
          // the control scenes (so that a model that misses names a mistake only when it also
          // gives the code's hits there).
          for (const ScaleSlip slip : scale_slips())
            if (same_answer(scaled_model(ray, sphere, Interval::in_front(), slip), hit, size) &&
                agrees_on_controls(slip, unit_cases)) {
              out << scale_slip_hint(slip) << "; see docs/02_sphere.md#d-the-whole-range-of-double";
              return out.str();
            }
          // A right t with a wrong normal or point: the scaling of t is right, the output is not.
          if (hit && expected &&
              std::abs(hit->t - t_expected) <= k_range_t_tolerance * t_expected &&
              hit->front_face == (unit.t_near > 0)) {
            out << (glm::length(hit->normal - normal_expected) > k_range_normal_tolerance
                        ? "hint: only your normal is wrong here (t and front_face are right): n = "
                          "normalize(f' + t' d') takes the scaled f', d' and t' together (or f + t "
                          "d "
                          "all in the world); one scaled and one world quantity in it tilt it"
                        : "hint: only your point is wrong here (t, n and front_face are right): "
                          "the "
                          "point is in the world, c + r n with the world's c and r")
                << "; see docs/02_sphere.md#d-the-whole-range-of-double";
            return out.str();
          }
          const HitResult model = unscaled_model(ray, sphere);
          const bool same_as_model =
              model.has_value() == hit.has_value() &&
              (!hit || std::abs(model->t - hit->t) <= k_probe_agreement * std::abs(hit->t));
          const real power = hit && expected ? std::log2(hit->t / t_expected) : 0;
          if (std::isfinite(power) && std::abs(power) >= 1 &&
              std::abs(power - std::round(power)) < k_whole_power)
            out << "hint: your t is 2^" << std::round(power)
                << " times the right one: the scaled problem's t' is not scaled back right (t' "
                   "as it is, or 2^(k - m) for 2^(m - k)), or, near the surface, c' = c 4^-m is "
                   "at another scale (power_of_point(o, c, r, -m)). After solving with f' = f "
                   "2^-m, r' = r 2^-m and d' = d 2^-k, t = t' 2^(m - k); "
                   "see docs/02_sphere.md#d-the-whole-range-of-double";
          else if (same_as_model)
            out << "hint: your answer is what the page's formula gives unscaled: a (r - |l|)(r + "
                   "|l|) is about "
                   "|d|^2 r^2 = 2^"
                << 2 * (m + k)
                << ", beyond double's range (2^-1074 to 2^1024). Solve with f, r and d "
                   "scaled by powers of two (std::ilogb, std::ldexp: exact), then t = t' 2^(m - "
                   "k); see "
                   "docs/02_sphere.md#d-the-whole-range-of-double";
          else
            out << "hint: at unit size this case passes; something in your computation depends on "
                   "the scale. "
                   "See docs/02_sphere.md#d-the-whole-range-of-double";
          return out.str();
        });
      }
    }
  RT_EXPECT(failures.none(), [&] { return failures.report(); });
}

TEST_CASE("a hit farther than the largest double is a miss, and a short direction still hits",
          "[exercise][ch02]") {
  const Sphere sphere{{0.25, -0.5, -4}, 1.5};
  const Ray towards{{0, 0, 0}, glm::normalize(vec3(0.06, -0.12, -1))};
  if (!check_case(towards, sphere, Interval::in_front(),
                  "hint: at unit size this ray hits the sphere; the regular cases above show what "
                  "is wrong; " +
                      std::string(k_see_solving)))
    return;
  const HitResult unit = intersect(towards, sphere, Interval::in_front());
  // |d| = 1e-200: t = 2.5e200 is a double, and the hit is the same point.
  const Ray short_ray{towards.origin, 1e-200 * towards.direction};
  const HitResult short_direction = intersect(short_ray, sphere, Interval::in_front());
  const bool short_ok = short_direction && std::abs(short_direction->t * 1e-200 - unit->t) <=
                                               k_range_t_tolerance * unit->t;
  RT_EXPECT(short_ok, [&] {
    const real power = short_direction ? std::log2(short_direction->t / (unit->t / 1e-200)) : 0;
    const std::string hint =
        !short_direction
            ? "hint: a miss: d.d = 1e-400 underflows to 0 in the page's formula; scale d by a "
              "power of two"
        : std::isfinite(power) && std::abs(power) >= 1 &&
                std::abs(power - std::round(power)) < k_whole_power
            ? "hint: your t is 2^" + num(std::round(power)) +
                  " times the right one: the scaled problem's t' is not scaled back right; "
                  "t = t' 2^(m - k) for d' = d 2^-k and f' = f 2^-m"
            : "hint: no typical mistake reproduces your t: t scales as 1 / |d|, so it is the "
              "unit direction's t divided by 1e-200";
    return "a direction 1e-200 long: " + show(short_ray, sphere, Interval::in_front()) +
           "\n  expected t = " + num(unit->t / 1e-200) + " (about)\n  got      " +
           show(short_direction) + "\n" + hint +
           "; see docs/02_sphere.md#d-the-whole-range-of-double";
  });
  if (!short_ok) return;  // the 1e-320 case below says the same again
  // The same short direction with an interval that ends before the hit, and one just beyond:
  // the interval is about the world's t, whatever the scaling inside.
  if (short_ok) {
    const real t_world = short_direction->t;
    for (const Interval& interval :
         {Interval::open(0, t_world / 2), Interval::closed(t_world / 2, 2 * t_world)}) {
      const HitResult got = intersect(short_ray, sphere, interval);
      const bool want_hit = interval.contains(t_world);
      const bool right = got.has_value() == want_hit && (!got || got->t == t_world);
      RT_EXPECT(right, [&] {
        return "a direction 1e-200 long: " + show(short_ray, sphere, interval) + "\n  expected " +
               (want_hit ? "t = " + num(t_world) : std::string("a miss")) + "\n  got      " +
               show(got) + "\nhint: with in_front() this ray hits at t = " + num(t_world) +
               ", so the interval decides: it holds the world's t. Solved scaled (d' = d 2^-k), "
               "test t = t' 2^(m - k) with interval.contains, not t'; see "
               "docs/02_sphere.md#d-the-whole-range-of-double";
      });
      if (!right) break;
    }
  }
  // |d| = 1e-320 (a subnormal): t would be 4e320, beyond the largest double (1.8e308).
  const Ray beyond_ray{towards.origin, 1e-320 * towards.direction};
  // With in_front() = (0, infinity) the interval refuses t = infinity; closed(0, infinity) does
  // not, and only the finiteness test of t says "miss".
  for (const Interval& interval : {Interval::in_front(), Interval::closed(0, k_infinity)}) {
    const HitResult beyond = intersect(beyond_ray, sphere, interval);
    RT_EXPECT(!beyond, [&] {
      return "a direction 1e-320 long: " + show(beyond_ray, sphere, interval) +
             "\n  expected a miss (t would be about 4e320)\n  got      " + show(beyond) +
             "\nhint: " +
             (std::isinf(beyond->t) ? "your t is infinite: the world's t = t' 2^(m - k) "
                                      "overflows, and a t that is not a finite double is a miss "
                                      "(test std::isfinite(t) before returning a hit, "
                                      "contract in sphere.h)"
                                    : "a t that is not a finite double is a miss (contract in "
                                      "sphere.h)") +
             "; see docs/02_sphere.md#d-the-whole-range-of-double";
    });
    if (beyond) break;
  }
}
