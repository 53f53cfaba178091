// Chapter 03: ray-plane. Regular cases first, then the hard cases. A failing test prints one
// message: how many cases fail, the worst one in full precision, and one hint. The hint comes
// from small models of the typical mistakes (below), evaluated on the same cases: the first
// model that reproduces your answers names the mistake; when none does, the hint says which
// output is wrong and where to read.
#include "plane.h"

#include <cmath>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "plane_cases.h"
#include "rt/basis.h"
#include "rt/exact.h"
#include "rt_test.h"

using namespace rt;
using rt::test::Failures;
using rt::test::num;
using rt::test::str;

namespace {
constexpr real k_eps = std::numeric_limits<real>::epsilon();
const Plane k_floor{{0, 1, 0}, -1};  // y = -1, front side up
const std::string k_page = "docs/03_plane.md#";

// --- The answers expected, and the typical mistakes as models -------------------------------

struct Scene {
  Ray ray;
  Plane plane;
  Interval interval = Interval::in_front();
};

enum class Slip {
  none,                   // the contract
  plain_denominator,      // n.dir as glm::dot
  plain_numerator,        // d - glm::dot(n, o)
  glm_normalize,          // the normal as glm::normalize(n), kept when it is not finite
  glm_normalize_dropped,  // ... and the hit dropped when it is not finite
  glm_normalize_front,    // ... and front_face from it: false for a zero or NaN normal
  unguarded_division,     // no n.dir == 0 test, and the rejection test t < min || t > max
  sign,                   // t = (n.o - d) / (n.dir)
  abs_t,                  // the interval tested with |t|
  interval_ignored,       // only t > 0 tested
  zero_distance_refused,  // d = 0 taken for a degenerate plane
  epsilon_parallel,       // |n.dir| < epsilon taken for parallel
  raw_normal,             // the normal not made unit length
  normal_towards_ray,     // the normal flipped to face the ray
  front_face_inverted,    // front_face = (n.dir > 0)
};

// A model of the exercise with one slip in it. The contract's answer (Slip::none) takes t from
// the double-double reference (plane_variants.h), so it is right to the last bit for these
// scenes; the other slips change one step of it.
HitResult model(Slip slip, const Scene& s) {
  const Ray& ray = s.ray;
  const Plane& plane = s.plane;
  if (slip == Slip::unguarded_division) return intersect_plain(ray, plane, s.interval);
  if (!is_finite(ray.origin) || !is_finite(ray.direction) || !is_finite(plane.normal) ||
      !std::isfinite(plane.distance) || !(largest_coordinate(plane.normal) > 0) ||
      !(largest_coordinate(ray.direction) > 0))
    return std::nullopt;
  if (slip == Slip::zero_distance_refused && plane.distance == 0) return std::nullopt;
  const auto exact = reference_plane_t(ray, plane);
  if (!exact) return std::nullopt;
  const vec3 unit = unit_vector_of(plane.normal);
  const real approach = dot_accurate(unit, ray.direction);  // the sign of n.dir
  // A student's epsilon for "parallel" is some small number; this model misses every ray
  // within 1e-4 (relative) of parallel, so that it reproduces the first grazing ray missed.
  constexpr real k_student_epsilon = 1e-4;
  if (slip == Slip::epsilon_parallel &&
      std::abs(approach) < k_student_epsilon * glm::length(ray.direction))
    return std::nullopt;
  real t = real(*exact);
  if (slip == Slip::plain_denominator)
    t = -dot_minus_adaptive(plane.normal, ray.origin, plane.distance) /
        glm::dot(plane.normal, ray.direction);
  if (slip == Slip::plain_numerator)
    t = (plane.distance - glm::dot(plane.normal, ray.origin)) /
        dot_adaptive(plane.normal, ray.direction);
  if (slip == Slip::sign) t = -t;
  const bool accepted = slip == Slip::abs_t              ? s.interval.contains(std::abs(t))
                        : slip == Slip::interval_ignored ? t > 0
                                                         : s.interval.contains(t);
  if (!accepted || !std::isfinite(t)) return std::nullopt;
  Hit hit{t, ray.origin + t * ray.direction, unit, approach < 0};
  if (slip == Slip::raw_normal) hit.normal = plane.normal;
  if (slip == Slip::normal_towards_ray && approach > 0) hit.normal = -unit;
  if (slip == Slip::front_face_inverted) hit.front_face = approach > 0;
  if (slip == Slip::glm_normalize || slip == Slip::glm_normalize_dropped ||
      slip == Slip::glm_normalize_front) {
    hit.normal = glm::normalize(plane.normal);
    if (slip == Slip::glm_normalize_front) hit.front_face = glm::dot(hit.normal, ray.direction) < 0;
    if (slip == Slip::glm_normalize_dropped && !is_finite(hit.normal)) return std::nullopt;
  }
  return hit;
}

struct Slipped {
  Slip slip;
  std::string hint;
};

// In this order: where two models give the same answer, the first names the mistake.
const std::vector<Slipped>& intersect_mistakes() {
  static const std::vector<Slipped> mistakes = {
      {Slip::plain_denominator,
       "hint: your t is what the plain n.dir (glm::dot) gives: its terms cancel when the ray "
       "grazes the plane; "
       "compute n.dir with rt::dot_adaptive (or rt::dot_accurate); see " +
           k_page + "b-grazing-rays-the-denominator-cancels"},
      {Slip::plain_numerator,
       "hint: your t is what the plain d - n.o gives: it cancels when the origin is near the "
       "plane; compute "
       "n.o - d with rt::dot_minus_adaptive (or rt::dot_minus_accurate), d inside the sum, then "
       "t = -(n.o - d) / (n.dir); see " +
           k_page + "c-an-origin-a-hair-off-a-far-plane-the-numerator-cancels"},
      {Slip::glm_normalize,
       "hint: your normal is what glm::normalize(n) gives: it squares the components, 1e-170 "
       "squared underflows "
       "to 0 (1e170 squared overflows). Use rt::unit_vector_of, which scales first; see " +
           k_page + "d-tiny-and-huge-normals-and-directions-normalize-under--and-overflows"},
      {Slip::glm_normalize_front,
       "hint: your normal (and front_face) is what glm::normalize(n) gives: it squares the "
       "components, 1e-170 "
       "squared underflows to 0 (1e170 squared overflows). Use rt::unit_vector_of, which scales "
       "first; see " +
           k_page + "d-tiny-and-huge-normals-and-directions-normalize-under--and-overflows"},
      {Slip::glm_normalize_dropped,
       "hint: you lose the hits whose normal glm::normalize(n) makes NaN: it squares the "
       "components, 1e-170 "
       "squared underflows to 0. Use rt::unit_vector_of, which scales first; see " +
           k_page + "d-tiny-and-huge-normals-and-directions-normalize-under--and-overflows"},
      {Slip::unguarded_division,
       "hint: your answers are the plain division's, t = (d - n.o) / (n.dir) with the rejection "
       "test "
       "t < min || t > max: it lets NaN and an open end through, and n.dir = 0 (parallel, a miss; "
       "0 / 0 when "
       "the ray lies in the plane) gives inf or NaN. Test n.dir == 0 before dividing, and accept t "
       "only if "
       "interval.contains(t); see " +
           k_page + "a-the-parallel-ray-infinity-and-nan"},
      {Slip::sign,
       "hint: your t has the wrong sign, as (n.o - d) / (n.dir) gives: n.(o + t dir) = d gives "
       "t = (d - n.o) / (n.dir), mind both signs; see " +
           k_page + "inserting-the-ray"},
      {Slip::abs_t,
       "hint: you accept a negative t, a point behind the origin, as if |t| were tested: t < 0 is "
       "on the line, "
       "not on the ray. Test interval.contains(t) with t itself; see " +
           k_page + "parallel-behind-and-the-front-face"},
      {Slip::interval_ignored,
       "hint: your answer ignores the interval's ends, as if only t > 0 were tested: accept t only "
       "if "
       "interval.contains(t) (open ends exclude, closed ends include); see " +
           k_page + "exercise-2-the-hit"},
      {Slip::zero_distance_refused,
       "hint: you miss every plane through the world origin: d = 0 is the plane n.x = 0, a plane "
       "like any "
       "other. Only a zero or non-finite normal, or a non-finite d, is degenerate; see " +
           k_page + "exercise-2-the-hit"},
      {Slip::epsilon_parallel,
       "hint: you miss a grazing ray that does meet the plane, as an epsilon test |n.dir| < eps "
       "does: only "
       "n.dir == 0 is parallel, a small n.dir is a hit far away; see " +
           k_page + "b-grazing-rays-the-denominator-cancels"},
      {Slip::raw_normal,
       "hint: your normal is the plane's n as given: the hit's normal is the plane's normal made "
       "unit length, "
       "n / |n| (rt::unit_vector_of); see " +
           k_page + "lengths-that-are-not-one"},
      {Slip::normal_towards_ray,
       "hint: your normal is flipped to face the ray on the back face: the hit reports the plane's "
       "own unit "
       "normal, whichever side the ray comes from; front_face tells the side; see " +
           k_page + "parallel-behind-and-the-front-face"},
      {Slip::front_face_inverted,
       "hint: your front_face is inverted: front_face = (n.dir < 0), true when the ray travels "
       "against n, "
       "arriving on the side n points to; see " +
           k_page + "parallel-behind-and-the-front-face"},
  };
  return mistakes;
}

// How far an answer is from another, 0 for the same: infinite for a hit against a miss or the
// other front_face, else the largest relative difference of t and the point, and of the normal.
// The point is measured against the size of the scene (its largest coordinate, or the origin's).
real difference(const HitResult& a, const HitResult& b, const Ray& ray) {
  if (a.has_value() != b.has_value()) return k_infinity;
  if (!a) return 0;
  if (a->front_face != b->front_face) return k_infinity;
  const auto apart = [](real x, real y, real size) {
    if (x == y || (std::isnan(x) && std::isnan(y))) return real(0);
    const real r = std::abs(x - y) / size;
    return std::isnan(r) ? k_infinity : r;
  };
  const real t_size = std::max({std::abs(a->t), std::abs(b->t), real(1e-300)});
  const real point_size = std::max({largest_coordinate(a->point), largest_coordinate(b->point),
                                    largest_coordinate(ray.origin), real(1e-300)});
  real worst = apart(a->t, b->t, t_size);
  for (int i = 0; i < 3; ++i)
    worst = std::max(
        {worst, apart(a->point[i], b->point[i], point_size), apart(a->normal[i], b->normal[i], 1)});
  return worst;
}

// A model reproduces an answer when it agrees with it to the check's tolerance, or to 1% of
// the answer's own error (a model computes differently from your code; a mistake differs by far
// more; next to a miss or a NaN, to 1e-9); any two non-finite t count as the same symptom.
bool reproduces(const HitResult& got, const HitResult& modelled, const HitResult& expected,
                const Ray& ray, real tolerance) {
  if (got && modelled && !std::isfinite(got->t) && !std::isfinite(modelled->t)) return true;
  const real error = difference(got, expected, ray);
  constexpr real k_gross =
      1e-9;  // next to a miss or a NaN, models differ from you by rounding only
  return difference(got, modelled, ray) <=
         std::max(tolerance, std::isfinite(error) ? 0.01 * error : k_gross);
}

std::string interval_text(const Interval& i) {
  return std::string(i.min_end == End::closed ? "[" : "(") + num(i.min) + ", " + num(i.max) +
         (i.max_end == End::closed ? "]" : ")");
}

// Short lines (Catch2 wraps at 80 columns, inside a number too): vectors on lines of their own,
// broken after the second component when they are long.
std::string vec_text(const vec3& v, int indent) {
  const std::string one = str(v);
  if (int(one.size()) + indent <= 76) return one;
  return "(" + num(v.x) + ", " + num(v.y) + ",\n" + std::string(indent + 1, ' ') + num(v.z) + ")";
}

std::string answer_text(const HitResult& h) {
  if (!h) return "a miss";
  return "t = " + num(h->t) + ", front_face = " + (h->front_face ? "true" : "false") +
         ", point and normal\n    " + vec_text(h->point, 4) + "\n    " + vec_text(h->normal, 4);
}

std::string scene_text(const Scene& s) {
  return "  ray o + t dir, plane n.x = d, interval " + interval_text(s.interval) + "\n    o   " +
         vec_text(s.ray.origin, 8) + "\n    dir " + vec_text(s.ray.direction, 8) + "\n    n   " +
         vec_text(s.plane.normal, 8) + "\n    d   " + num(s.plane.distance);
}

// When no model reproduces your answer: which output is wrong, and where to read.
std::string property_hint(const Scene& s, const HitResult& expected, const HitResult& got) {
  if (expected && !got)
    return "hint: this ray meets the plane at t = " + num(expected->t) +
           ", inside the interval: a hit. "
           "t = (d - n.o) / (n.dir); a miss is only n.dir = 0, a t outside the interval or "
           "degenerate input; "
           "see " +
           k_page + "exercise-2-the-hit";
  if (!expected && got) {
    const auto line_t = reference_plane_t(s.ray, s.plane);
    return "hint: expected a miss: " +
           (line_t ? "the line meets the plane at t = " + num(real(*line_t)) +
                         ", outside the interval "
                   : std::string("n.dir = 0, the ray is parallel to the plane ")) +
           "(or the input is degenerate); see " + k_page + "parallel-behind-and-the-front-face";
  }
  if (!(std::abs(got->t - expected->t) <= 1e-12 * std::abs(expected->t)))
    return "hint: your t is wrong: n.(o + t dir) = d gives t = (d - n.o) / (n.dir), with the ray's "
           "dir as "
           "given; see " +
           k_page + "inserting-the-ray";
  if (got->front_face != expected->front_face)
    return "hint: front_face = (n.dir < 0); see " + k_page + "parallel-behind-and-the-front-face";
  if (!(glm::length(got->normal - expected->normal) <= 1e-12))
    return "hint: the normal is the plane's n made unit length, n / |n|, pointing to the side n "
           "points to "
           "whichever side the ray comes from; see " +
           k_page + "exercise-2-the-hit";
  return "hint: the point is o + t dir, with your t and the ray's own dir; see " + k_page +
         "lengths-that-are-not-one";
}

// A property over a set of scenes: every answer must be the contract's. One message: how many
// fail, the worst in full, and the mistake that explains all your answers (else the worst one).
class SceneCheck {
 public:
  SceneCheck(std::string property, real tolerance)
      : failures_(std::move(property)),
        tolerance_(tolerance),
        explains_(intersect_mistakes().size(), true) {}

  void check(const Scene& s) {
    const HitResult got = intersect(s.ray, s.plane, s.interval);
    const HitResult expected = model(Slip::none, s);
    for (std::size_t i = 0; i < explains_.size(); ++i)
      if (explains_[i] &&
          !reproduces(got, model(intersect_mistakes()[i].slip, s), expected, s.ray, tolerance_))
        explains_[i] = false;
    const real badness = difference(got, expected, s.ray);
    failures_.record(badness <= tolerance_, badness, [&] {
      worst_ = s;
      worst_got_ = got;
      worst_expected_ = expected;
      return scene_text(s) + "\n  expected " + answer_text(expected) + "\n  got      " +
             answer_text(got) + "\n";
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
    const auto& mistakes = intersect_mistakes();
    const auto shows = [&](const Slipped& m) {
      return reproduces(worst_got_, model(m.slip, worst_), worst_expected_, worst_.ray, tolerance_);
    };
    for (std::size_t i = 0; i < mistakes.size(); ++i) {
      if (!explains_[i]) continue;
      // The whole plain division explains everything the plain code does; where a narrower
      // model (the plain n.dir, glm::normalize, ...) shows the worst case, that one says more.
      if (mistakes[i].slip == Slip::unguarded_division)
        for (const Slipped& m : mistakes)
          if (m.slip != Slip::unguarded_division && shows(m)) return m.hint;
      return mistakes[i].hint;
    }
    for (const Slipped& m : mistakes)
      if (shows(m)) return m.hint;
    return property_hint(worst_, worst_expected_, worst_got_);
  }

  Failures failures_;
  real tolerance_;
  std::vector<bool> explains_;
  Scene worst_;
  HitResult worst_got_, worst_expected_;
};

void expect_all(const SceneCheck& check) {
  RT_EXPECT(check.none(), [&] { return check.report(); });
}

// Regular scenes: t, the point and the normal to a few ulps of the double-double reference.
constexpr real k_regular = 1e-13;

}  // namespace

// --- Exercise 1 ------------------------------------------------------------------------------

TEST_CASE("a plane through a point contains that point and keeps its normal", "[exercise][ch03]") {
  struct Given {
    vec3 point, normal;
  };
  // General normals (not unit, not along an axis) and points off the origin, so that d = n.p,
  // -n.p, n.p / |n| and a normalized n all differ; one unit normal, where only the sign tells.
  const std::vector<Given> cases = {{{3, -2, 7}, {0.2, 1.5, -0.4}},
                                    {{-1.25, 4, 0.5}, {3, -1, 2}},
                                    {{2, 0.5, -3}, {-0.6, 0.8, 0.25}},
                                    {{0, 5, 0}, {0, -1, 0}}};
  Failures failures("the plane through p with normal n is (n, d = n.p)");
  for (const Given& g : cases) {
    const Plane got = plane_through(g.point, g.normal);
    const real d = dot_accurate(g.normal, g.point);
    const real terms = std::abs(g.normal.x * g.point.x) + std::abs(g.normal.y * g.point.y) +
                       std::abs(g.normal.z * g.point.z);
    constexpr real k_tolerance =
        4 * k_eps;  // a plain n.p is off by at most 3 roundings of its terms
    const real badness = got.normal == g.normal ? std::abs(got.distance - d) / terms : k_infinity;
    failures.record(badness <= k_tolerance, badness, [&] {
      const auto same = [&](const Plane& model) {
        return model.normal == got.normal &&
               std::abs(model.distance - got.distance) <= 1e-12 * terms;
      };
      const vec3 unit = glm::normalize(g.normal);
      const std::string hint = rt::test::diagnose<Plane>(
          same,
          {{"a normalized normal",
            [&] {
              return Plane{unit, glm::dot(unit, g.point)};
            },
            "hint: your plane has the normal made unit length: plane_through keeps the normal as "
            "given, (n, d) "
            "and (s n, s d) are the same plane; the hit makes it unit later; see " +
                k_page + "exercise-1-from-a-point-and-a-normal"},
           {"d = -n.p",
            [&] {
              return Plane{g.normal, -d};
            },
            "hint: your d has the wrong sign: n.(x - p) = 0 is n.x = n.p, so d = n.p, not -n.p; "
            "see " +
                k_page + "two-ways-to-write-a-plane"},
           {"d = n.p / |n|",
            [&] {
              return Plane{g.normal, d / glm::length(g.normal)};
            },
            "hint: your d is n.p / |n|, the distance of the plane from the origin: that is |d| "
            "only for a unit "
            "n; with n as given, d = n.p; see " +
                k_page + "two-ways-to-write-a-plane"}},
          "hint: the plane through p with normal n is n.x = n.p: the same normal, unchanged, and d "
          "= n.p; see " +
              k_page + "exercise-1-from-a-point-and-a-normal");
      return "  p " + str(g.point) + "\n  n " + str(g.normal) +
             "\n  expected the same n, d = " + num(d) + "\n  got      d = " + num(got.distance) +
             ", n\n    " + str(got.normal) + "\n" + hint;
    });
  }
  RT_EXPECT(failures.none(), [&] { return failures.report(); });
}

// --- Exercise 2: regular cases -----------------------------------------------------------------

TEST_CASE("a ray straight down hits the floor below its origin", "[exercise][ch03]") {
  SceneCheck check("a ray straight down hits the floor y = -1 at t = its height + 1", k_regular);
  check.check({{2, 3, -1}, {0, -1, 0}}, k_floor);
  check.check({{-0.5, 0.25, 4}, {0, -2, 0}}, k_floor);
  expect_all(check);
}

TEST_CASE("an oblique ray hits a tilted plane away from the origin, whatever the normal's length",
          "[exercise][ch03]") {
  // Not head-on, not axis-aligned, normals not unit, planes on either side of the origin.
  SceneCheck check("the hit of an oblique ray on a tilted plane", k_regular);
  check.check({{1, 2, 3}, {-0.3, -0.8, -0.2}}, Plane{{0.4, 1.2, -0.3}, -0.7});
  check.check({{-2, 0.5, 1}, {0.9, 0.1, -0.4}}, Plane{{2.5, -0.5, 1.5}, 3.25});
  check.check({{0.3, -4, 2}, {0.2, 1.1, 0.35}}, Plane{{-0.1, 0.35, 0.2}, 0.6});
  expect_all(check);
}

TEST_CASE("a plane behind the ray is missed", "[exercise][ch03]") {
  SceneCheck check("a plane behind the ray's origin is a miss", k_regular);
  check.check({{0, 3, 0}, {0, 1, 0}}, k_floor);
  check.check({{0, -3, 0}, {0.3, -1, 0.2}}, k_floor);
  check.check({{1, 2, 3}, {0.3, 0.8, 0.2}}, Plane{{0.4, 1.2, -0.3}, -0.7});
  check.check({{-2, 0.5, 1}, {-0.9, -0.1, 0.4}}, Plane{{2.5, -0.5, 1.5}, 3.25});
  expect_all(check);
}

TEST_CASE("a ray from below hits the plane's back face, and the normal still points to the front",
          "[exercise][ch03]") {
  SceneCheck check("from behind the plane: its own unit normal, front_face false", k_regular);
  check.check({{0, -5, 0}, {0, 2, 0}}, k_floor);
  check.check({{0.5, -3, 2}, {0.2, 1.5, -0.3}}, Plane{{0.3, 1.1, -0.2}, 0.8});
  check.check({{4, 1, -1}, {-1.2, 0.3, 0.5}}, Plane{{-2, 0.5, 1}, -1.5});
  expect_all(check);
}

TEST_CASE("front_face is true exactly when the ray arrives on the side the normal points to",
          "[exercise][ch03]") {
  SceneCheck check("front_face = (n.dir < 0), from both sides of tilted planes", k_regular);
  const Plane tilted{{0.3, 1.1, -0.2}, 0.8}, other{{-2, 0.5, 1}, -1.5};
  check.check({{0.5, 4, 2}, {-0.2, -1.5, 0.3}}, tilted);  // from the front
  check.check({{0.5, -3, 2}, {0.2, 1.5, -0.3}}, tilted);  // from behind
  check.check({{-3, 0, 0.5}, {1.1, -0.2, -0.6}}, other);  // from the front
  check.check({{4, 1, -1}, {-1.2, 0.3, 0.5}}, other);     // from behind
  expect_all(check);
}

TEST_CASE("a ray parallel to the plane misses it, whatever the interval", "[exercise][ch03]") {
  SceneCheck check("a ray with n.dir = 0 (also one lying in the plane) is a miss", k_regular);
  const Plane above{{0, 0, 1}, 1};  // z = 1
  // n.dir = 1 + 0.5 - 1.5 = 0 exactly, and n.o = 3 = d for the origin (2, 2, 0): in the plane.
  const Plane tilted{{0.5, 1, -1.5}, 3};
  for (const Interval& interval : {Interval::in_front(), Interval::closed(0, k_infinity),
                                   Interval::closed(-k_infinity, k_infinity)}) {
    check.check({{0, 0, 0}, {1, 0, 0}}, above, interval);
    check.check({{0, 0, 0}, {1, 0, -0.0}}, above, interval);  // a direction component of -0
    check.check({{0, 0, 0}, {-0.0, 1, -0.0}}, Plane{{0, 0, -1}, -1}, interval);
    check.check({{0, 0, 1}, {1, 1, 0}}, above, interval);  // in the plane: 0 / 0
    check.check({{0, 0, 1}, {1, 1, -0.0}}, above, interval);
    check.check({{1, -1, 0.5}, {2, 0.5, 1}}, tilted, interval);
    check.check({{2, 2, 0}, {2, 0.5, 1}}, tilted, interval);  // in the plane
  }
  expect_all(check);
}

TEST_CASE("the plain division reports a parallel ray as a hit at infinity or NaN", "[ch03]") {
  // The reason for the guard: (d - n.o) / 0 is +-infinity, 0 / 0 is NaN, and a test written
  // as a rejection (t < min || t > max) lets both through.
  const Plane above{{0, 0, 1}, 1};
  const HitResult at_infinity =
      intersect_plain({{0, 0, 0}, {1, 0, -0.0}}, above, Interval::closed(0, k_infinity));
  const HitResult nan =
      intersect_plain({{0, 0, 1}, {1, 1, 0}}, above, Interval::closed(0, k_infinity));
  RT_EXPECT(at_infinity && std::isinf(at_infinity->t), [&] {
    return "intersect_plain should report the parallel ray as a hit at t = inf; got " +
           answer_text(at_infinity);
  });
  RT_EXPECT(nan && std::isnan(nan->t), [&] {
    return "intersect_plain should report the ray in the plane as a hit at t = NaN; got " +
           answer_text(nan);
  });
}

TEST_CASE("a ray whose origin lies in the plane hits it at t = 0 only if the interval includes 0",
          "[exercise][ch03]") {
  SceneCheck check("an origin in the plane: t = 0, a hit only for an interval that includes 0",
                   k_regular);
  // n.o = 0.5 - 1 + 1.5 = 1 = d exactly, n.dir != 0.
  const Plane tilted{{0.5, 1, -1.5}, 1};
  for (const Interval& interval : {Interval::in_front(), Interval::closed(0, 1),
                                   Interval::open_closed(0, 1), Interval::closed(-1, 1)}) {
    check.check({{1, -1, 1}, {0.3, 0.5, -0.2}}, k_floor, interval);
    check.check({{1, 2, 1}, {0.3, 0.5, -0.2}}, tilted, interval);
  }
  expect_all(check);
}

TEST_CASE("a plane through the world origin (d = 0) is hit like any other", "[exercise][ch03]") {
  // d = 0 is the plane n.x = 0, no special case; only a zero normal is degenerate.
  SceneCheck check("planes n.x = 0 are hit from either side", k_regular);
  check.check({{0.5, 3, -1}, {0.1, -1, 0.2}}, Plane{{0, 1, 0}, 0});
  check.check({{1, 2, 3}, {-0.3, -0.8, -0.2}}, Plane{{0.4, 1.2, -0.3}, 0});
  check.check({{-2, -1, 0.5}, {0.9, 0.6, -0.1}}, Plane{{2.5, -0.5, 1.5}, 0});
  check.check({{0, 0, 0}, {0.9, 0.6, -0.1}}, Plane{{2.5, -0.5, 1.5}, 0},
              Interval::closed(0, 1));  // t = 0
  expect_all(check);
}

TEST_CASE("the interval's ends decide whether a hit counts", "[exercise][ch03]") {
  SceneCheck check("a hit counts only if interval.contains(t)", k_regular);
  const Ray down{{0, 3, 0}, {0, -1, 0}};  // hits y = -1 at exactly t = 4
  // n.o = 5, n.dir = -2, d = -3: t = (-3 - 5) / -2 = 4 exactly, on a tilted plane.
  const Ray oblique{{1, 1, 1}, {-0.5, -0.5, -0.25}};
  const Plane tilted{{1, 2, 2}, -3};
  for (const Interval& interval :
       {Interval::closed(0, 4), Interval::open(0, 4), Interval::open(0, 3.5), Interval::open(4, 10),
        Interval::closed(4, 10), Interval::closed_open(0, 4), Interval::open_closed(4.5, 10)}) {
    check.check(down, k_floor, interval);
    check.check(oblique, tilted, interval);
  }
  expect_all(check);
}

TEST_CASE("the direction and the normal need not be unit length", "[exercise][ch03]") {
  SceneCheck check("t counts lengths of dir; the hit's normal is n / |n|", k_regular);
  for (real normal_length : {1e-3, 7.5})
    for (real length : {1e-3, 0.37, 1e4}) {
      check.check({{0.5, 3, 0}, {0.1 * length, -length, 0}},
                  Plane{{0, normal_length, 0}, -normal_length});
      check.check({{1, 2, 3}, vec3(-0.3, -0.8, -0.2) * length},
                  Plane{vec3(0.4, 1.2, -0.3) * normal_length, -0.7 * normal_length});
    }
  expect_all(check);
}

// --- Hard cases ------------------------------------------------------------------------------

// The hard sets: t, the point and the normal to 1e-13 relative (the guarded solution is within
// a few ulps; the plain division is off by 1e-8 and more, see the page's Precision section).
constexpr real k_hard = 1e-13;

TEST_CASE("a grazing ray hits a plane far away at the right distance", "[exercise][ch03]") {
  const auto cases = grazing_plane_cases(2000, 0x03a1);
  const real plain = worst_relative_error(cases, intersect_plain);
  constexpr real k_plain_fails = 1e-8;  // the set is hard only if the plain division fails it
  RT_EXPECT(plain > k_plain_fails, [&] {
    return "the grazing set is not hard: the plain division's worst relative error of t is " +
           num(plain) + ", expected above " + num(k_plain_fails);
  });
  SceneCheck check("a grazing ray's t to 1e-13 relative (n.dir / |n| |dir| from 1e-12 to 1e-6)",
                   k_hard);
  for (const PlaneCase& c : cases)
    check.check(c.ray, c.plane, Interval::closed(-k_infinity, k_infinity));
  expect_all(check);
}

TEST_CASE("a ray starting a hair off a far plane hits it at the right tiny distance",
          "[exercise][ch03]") {
  const auto cases = near_plane_origin_cases(2000, 0x03a2);
  const real plain = worst_relative_error(cases, intersect_plain);
  constexpr real k_plain_fails = 1e-3;  // the set is hard only if the plain division fails it
  RT_EXPECT(plain > k_plain_fails, [&] {
    return "the near-origin set is not hard: the plain division's worst relative error of t is " +
           num(plain) + ", expected above " + num(k_plain_fails);
  });
  SceneCheck check("a tiny t to 1e-13 relative (origins 1e-15 to 1e-9 of their size off the plane)",
                   k_hard);
  for (const PlaneCase& c : cases)
    check.check(c.ray, c.plane, Interval::closed(-k_infinity, k_infinity));
  expect_all(check);
}

TEST_CASE("tiny and huge plane normals still give the right hit and a unit normal",
          "[exercise][ch03]") {
  const auto cases = extreme_normal_cases(2000, 0x03a3);
  int plain_bad_normals = 0;
  SceneCheck check("normals 1e-300 to 1e-150 and 1e150 to 1e300 long: the hit, and n / |n|",
                   k_hard);
  for (const PlaneCase& c : cases) {
    const HitResult plain = intersect_plain(c.ray, c.plane, Interval::in_front());
    plain_bad_normals += !plain || !(std::abs(glm::length(plain->normal) - 1) < 1e-12);
    check.check(c.ray, c.plane);
  }
  // By hand: the plane y = 2 with normals of length 1e-170 and 1e-310 (a subnormal number),
  // and a tilted one of length 1e-200 and 1e250, not through the origin.
  for (real length : {1e-170, 1e-310})
    check.check({{0, 0, 0}, {0, 1, 0}}, Plane{{0, length, 0}, 2 * length});
  for (real length : {1e-200, 1e250})
    check.check({{1, 2, 3}, {-0.3, -0.8, -0.2}},
                Plane{vec3(0.4, 1.2, -0.3) * length, -0.7 * length});
  constexpr int k_plain_fails = 500;  // the set is hard only if glm::normalize fails it often
  RT_EXPECT(plain_bad_normals > k_plain_fails, [&] {
    return "the extreme-normal set is not hard: only " + std::to_string(plain_bad_normals) +
           " of 2000 plain normals are not unit length, expected more than 500";
  });
  expect_all(check);
}

TEST_CASE("NaN, infinity and degenerate planes give a miss, never a NaN hit", "[exercise][ch03]") {
  const real nan = std::nan(""), inf = k_infinity;
  const Ray down{{0, 3, 0}, {0, -1, 0}};
  const std::vector<std::pair<Ray, Plane>> bad = {
      {{{nan, 3, 0}, {0, -1, 0}}, k_floor},
      {{{0, 3, 0}, {0, -1, nan}}, k_floor},
      {{{0, inf, 0}, {0, -1, 0}}, k_floor},
      {{{0, 3, 0}, {0, -inf, 0}}, k_floor},
      {{{0, 3, 0}, {0, 0, 0}}, k_floor},
      {down, {{0, 0, 0}, -1}},
      {down, {{0, nan, 0}, -1}},
      {down, {{0, 1, 0}, nan}},
      {down, {{0, inf, 0}, -1}},
      {down, {{0, 1, 0}, -inf}},
      {{{0, 3, 0}, {1e-300, -1e-300, 0}}, Plane{{0, 1e300, 0}, -1e300}},
      // t = 2^30 / 2^-1000 = 2^1030, beyond the largest double: a miss.
      {{{0, 0, 0}, {0, 0x1p-1000, 0}}, Plane{{0, 1, 0}, 0x1p30}},
      {{{1, 2, 3}, vec3(-0.3, -0.8, -0.2) * 0x1p-1040}, Plane{{0.4, 1.2, -0.3}, -0.7}},
  };
  Failures failures(
      "degenerate input, or a t beyond the largest double, is a miss, never a non-finite hit");
  for (const auto& [ray, plane] : bad)
    for (const Interval& interval : {Interval::in_front(), Interval::closed(-inf, inf)}) {
      const HitResult hit = intersect(ray, plane, interval);
      const bool ok =
          !hit || (std::isfinite(hit->t) && is_finite(hit->point) && is_finite(hit->normal));
      failures.record(ok, 1, [&, ray = ray, plane = plane] {
        const bool degenerate = !is_finite(ray.origin) || !is_finite(ray.direction) ||
                                !is_finite(plane.normal) || !std::isfinite(plane.distance) ||
                                !(largest_coordinate(plane.normal) > 0) ||
                                !(largest_coordinate(ray.direction) > 0);
        std::string hint;
        if (degenerate)
          hint =
              "hint: this input is degenerate (a NaN or infinite component, a zero normal or "
              "direction): test "
              "for finite input, a non-zero normal and direction first, and return a miss; see " +
              k_page + "exercise-2-the-hit";
        else if (!std::isfinite(hit->t))
          hint = "hint: your t = " + num(hit->t) +
                 ": this ray is not parallel, but its hit lies beyond the largest "
                 "double, which the contract makes a miss; test std::isfinite(t) after t = t' "
                 "2^-k; see " +
                 k_page + "d-tiny-and-huge-normals-and-directions-normalize-under--and-overflows";
        else
          hint =
              "hint: a finite t with a non-finite point or normal: test that the hit's point and "
              "normal are "
              "finite; see " +
              k_page + "exercise-2-the-hit";
        return scene_text(Scene{ray, plane, interval}) +
               "\n  expected a miss, or a finite hit\n  got      " + answer_text(hit) + "\n" + hint;
      });
    }
  RT_EXPECT(failures.none(), [&] { return failures.report(); });
}

TEST_CASE("random rays at every scale: hits lie on the plane, the normal is unit, t is right",
          "[exercise][ch03]") {
  Random rng(0x03d0e);
  SceneCheck check("20000 random rays and planes, 1e-3 to 1e6 in size: the hit of the contract",
                   k_hard);
  int hits = 0;
  for (int i = 0; i < 20000; ++i) {
    const real scale = std::pow(10.0, rng.uniform(-3, 6));
    const vec3 unit_normal = rng.unit_vector();
    const vec3 on_plane = rng.in_cube(10 * scale);
    const vec3 normal = unit_normal * std::pow(10.0, rng.uniform(-3, 3));
    const Plane through{normal, glm::dot(normal, on_plane)};
    const Ray ray{rng.in_cube(20 * scale), rng.unit_vector() * std::pow(10.0, rng.uniform(-3, 3))};
    const auto exact = reference_plane_t(ray, through);
    hits += exact && real(*exact) > 0;
    check.check(ray, through);
  }
  constexpr int k_enough_hits = 5000;  // about half the random rays go towards their plane
  RT_EXPECT(hits > k_enough_hits,
            [&] { return "only " + std::to_string(hits) + " of 20000 random rays hit"; });
  expect_all(check);
}

TEST_CASE(
    "a direction 1e-300 short or 1e100 long hits a tiny or huge plane where the unit-sized one "
    "does",
    "[exercise][ch03]") {
  // Unit-sized planes and rays (general directions, some from behind, some missing), scaled
  // exactly: the scene by 2^m, the normal by 2^j, the direction by 2^k. The same ray then
  // hits the same plane at t 2^(m - k), with the same unit normal and side.
  Random rng(0x03e10);
  struct UnitCase {
    Ray ray;
    Plane plane;
    real t;  // reference, double-double rounded; 0 for a miss
  };
  std::vector<UnitCase> unit_cases;
  while (unit_cases.size() < 60) {
    const vec3 normal = rng.unit_vector() * rng.uniform(0.4, 2.5);
    const Plane plane{normal, glm::dot(normal, rng.in_cube(3))};
    const Ray ray{rng.in_cube(6), rng.unit_vector() * rng.uniform(0.3, 3)};
    if (std::abs(glm::dot(glm::normalize(normal), glm::normalize(ray.direction))) < 0.05)
      continue;  // not grazing
    const auto exact = reference_plane_t(ray, plane);
    unit_cases.push_back({ray, plane, exact && real(*exact) > 0 ? real(*exact) : 0});
  }
  Failures failures("the same ray and plane at another scale give the same hit, scaled");
  for (const int m : {-400, -100, 0, 100, 400})
    for (const int j : {-1000, -330, 0, 330, 1000})
      for (const int k : {-1000, -830, -330, 0, 330}) {
        // t = t' 2^(m - k) and the distance d 2^(m + j) must stay normal doubles.
        if (std::abs(m - k) > 1000 || std::abs(m + j) > 1000) continue;
        for (const UnitCase& unit : unit_cases) {
          const Plane plane{scale_by_power_of_two(unit.plane.normal, j),
                            std::ldexp(unit.plane.distance, m + j)};
          const Ray ray{scale_by_power_of_two(unit.ray.origin, m),
                        scale_by_power_of_two(unit.ray.direction, k)};
          const bool expected = unit.t > 0;
          const real t_expected = std::ldexp(unit.t, m - k);
          const vec3 unit_normal = glm::normalize(unit.plane.normal);
          const bool front_expected = glm::dot(unit.ray.direction, unit_normal) < 0;
          // The point: o + t dir at unit size, scaled by 2^m, to the size of the scene.
          const vec3 unit_point = unit.ray.origin + unit.t * unit.ray.direction;
          const vec3 point_expected = scale_by_power_of_two(unit_point, m);
          const real point_size =
              std::ldexp(largest_coordinate(unit.ray.origin) + largest_coordinate(unit_point), m);
          const HitResult hit = intersect(ray, plane, Interval::in_front());
          real badness = 0;
          if (hit.has_value() != expected) {
            badness = k_infinity;
          } else if (hit) {
            badness = std::max({std::abs(hit->t - t_expected) / t_expected,
                                glm::length(hit->normal - unit_normal),
                                largest_coordinate(hit->point - point_expected) / point_size});
            if (std::isnan(badness) || hit->front_face != front_expected) badness = k_infinity;
          }
          constexpr real k_tolerance =
              1e-12;  // t, the point and the normal, as at unit size, with room
          failures.record(badness <= k_tolerance, badness, [&] {
            std::ostringstream out;
            out << "  the scene scaled by 2^" << m << ", the normal by 2^" << j
                << ", the direction by 2^" << k << ":\n"
                << scene_text(Scene{ray, plane, Interval::in_front()}) << "\n  expected "
                << (expected ? "t = " + num(t_expected) +
                                   ", front_face = " + (front_expected ? "true" : "false") +
                                   ", point and normal\n    " + vec_text(point_expected, 4) +
                                   "\n    " + vec_text(unit_normal, 4)
                             : std::string("a miss"))
                << "\n  got      " << answer_text(hit) << "\n";
            // The point off along the ray by a power of two: t and dir taken at different scales.
            const real along = hit ? largest_coordinate(hit->point - ray.origin) /
                                         largest_coordinate(point_expected - ray.origin)
                                   : 0;
            const int e =
                std::isfinite(along) && along > 0 ? int(std::lround(std::log2(along))) : 0;
            const bool t_right = hit && std::abs(hit->t - t_expected) <= k_tolerance * t_expected;
            const real plain_approach = glm::dot(plane.normal, ray.direction);
            if (t_right && e != 0 && std::abs(std::ldexp(along, -e) - 1) < 1e-6)
              out << "hint: your t is right but your point is off along the ray by 2^" << e
                  << ": it mixes the scales, as o + t dir' or o + t' dir does. With dir' = dir "
                     "2^-k the point is "
                     "o + t' dir', the same as o + t dir; see "
                     "docs/"
                     "03_plane.md#d-tiny-and-huge-normals-and-directions-normalize-under--and-"
                     "overflows";
            else if (expected && (!hit || !std::isfinite(hit->t)) && plain_approach == 0)
              out << "hint: n.dir = " << num(plain_approach)
                  << " underflows in plain double (|n| |dir| is about 2^" << j + k
                  << "): scale the direction by a power of two too, dir' = dir 2^-k, then t = t' "
                     "2^-k; see "
                     "docs/"
                     "03_plane.md#d-tiny-and-huge-normals-and-directions-normalize-under--and-"
                     "overflows";
            else if (hit && !(glm::length(hit->normal - unit_normal) <= k_tolerance))
              out << "hint: your normal is not n / |n| at this scale, as glm::normalize(n) gives "
                     "for |n| about 2^"
                  << j
                  << " (the squares under- or overflow): use rt::unit_vector_of, which scales "
                     "first; see "
                     "docs/"
                     "03_plane.md#d-tiny-and-huge-normals-and-directions-normalize-under--and-"
                     "overflows";
            else
              out << "hint: at unit size this case passes, so your "
                  << (hit && expected ? "t or point" : "hit or miss")
                  << " depends on the scale: scale n and d, and dir, by powers of two (exact), "
                     "then t = t' 2^-k; see "
                     "docs/"
                     "03_plane.md#d-tiny-and-huge-normals-and-directions-normalize-under--and-"
                     "overflows";
            return out.str();
          });
        }
      }
  RT_EXPECT(failures.none(), [&] { return failures.report(); });
}
