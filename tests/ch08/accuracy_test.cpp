// Chapter 08: the exercise (the error-bound offset) and the claims the page makes, each on a
// smaller seeded set. Properties, never times.
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "02_sphere/sphere.h"
#include "03_plane/plane.h"
#include "05_triangle_barycentric/moller_trumbore.h"
#include "05_triangle_barycentric/triangle_barycentric.h"
#include "08_accuracy_vs_time/spawn.h"
#include "08_accuracy_vs_time/study.h"
#include "08_accuracy_vs_time/whole_render.h"
#include "ch08/spawn_models.h"
#include "rt/basis.h"
#include "rt/random.h"
#include "support/rt_test.h"

using namespace rt;
using namespace rt::study;

namespace {

const Variant& find(const std::vector<Variant>& all, const std::string& name,
                    const std::string& precision) {
  for (const Variant& v : all)
    if (v.name == name && v.precision == precision) return v;
  throw std::logic_error("no variant " + name + " in " + precision);
}

}  // namespace

// --- The exercise ------------------------------------------------------------------------------
// Each check compares the origins with what the typical mistakes would have given on the same
// inputs (tests/ch08/spawn_models.h, the page's pitfalls), and names the one that reproduces
// them; the inputs of a test include cases on both sides (d . n > 0 and < 0), so that mistakes
// that agree on one side are told apart on the other.

namespace {

using rt::ch08_test::SpawnCase;

// Checks offset_ray_origin on `cases`: badness(case, origin) is 0 when right; one message for
// all cases, the worst one in full, with the hint of the mistake its origins show. True when
// all pass.
template <class T, class Badness, class Says>
bool check_spawns(const std::string& property, const std::vector<SpawnCase<T>>& cases,
                  Badness badness, Says says) {
  std::vector<V3<T>> got;
  for (const SpawnCase<T>& s : cases) got.push_back(offset_ray_origin(s.p, s.error, s.n, s.d));
  rt::test::Failures failures(property);
  std::size_t worst = 0;
  double worst_badness = -1;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const double b = badness(cases[i], got[i]);
    if (b != 0 && (std::isnan(b) || b > worst_badness)) {
      worst = i;
      worst_badness = std::isnan(b) ? std::numeric_limits<double>::infinity() : b;
    }
    failures.record(b == 0, std::isnan(b) ? std::numeric_limits<double>::infinity() : b, [&] {
      return rt::ch08_test::describe(cases[i], got[i]) + says(cases[i], got[i]);
    });
  }
  RT_EXPECT(failures.none(), [&] {
    std::vector<SpawnCase<T>> ordered{cases[worst]};
    std::vector<V3<T>> answers{got[worst]};
    for (std::size_t i = 0; i < cases.size(); ++i)
      if (i != worst) ordered.push_back(cases[i]), answers.push_back(got[i]);
    return failures.report() + "\n" + rt::ch08_test::diagnosis(ordered, answers, property);
  });
  return failures.none();
}

// How far o moved from p along n, counted towards the side d points to (negative: the other
// side), and the box's reach dot(|n|, error).
template <class T>
double towards_d(const SpawnCase<T>& s, const V3<T>& o) {
  const double along = glm::dot(glm::dvec3(o) - glm::dvec3(s.p), glm::dvec3(s.n));
  return glm::dot(s.d, s.n) > T(0) ? along : -along;
}
template <class T>
double reach_of(const SpawnCase<T>& s) {
  return double(glm::dot(glm::abs(s.n), s.error));
}

// Beyond the box, on the side d points to (the side of -n when d . n <= 0), and not farther
// than twice its reach: 0 when so, else how far off, relative to the reach.
template <class T>
double side_badness(const SpawnCase<T>& s, const V3<T>& o) {
  const double moved = towards_d(s, o), reach = reach_of(s);
  if (std::isnan(moved)) return moved;
  return moved >= reach && moved <= 2 * reach ? 0 : 1 + std::abs(moved - reach) / reach;
}
template <class T>
std::string side_says(const SpawnCase<T>& s, const V3<T>& o) {
  return "  expected to move " + rt::test::num(reach_of(s)) + " to " +
         rt::test::num(2 * reach_of(s)) + " along " + (glm::dot(s.d, s.n) > T(0) ? "+n" : "-n") +
         "\n  moved    " +
         rt::test::num(glm::dot(glm::dvec3(o) - glm::dvec3(s.p), glm::dvec3(s.n))) + " along +n";
}

// Two surface points with general normals (mixed signs, not along an axis) and error boxes
// that are not cubes, and directions d on either side of them.
const glm::dvec3 k_p1(1.25, -2.5, 3.75),
    k_e1(3e-10, 1e-10, 2e-10), k_n1 = glm::normalize(glm::dvec3(-0.6, 0.48, 0.64));
const glm::dvec3 k_p2(-0.75, 0.3125, 0.625),
    k_e2(2e-12, 5e-12, 1e-12), k_n2 = glm::normalize(glm::dvec3(0.36, -0.48, 0.8));
const glm::dvec3 k_out1 = glm::normalize(glm::dvec3(-0.2, 0.9, 0.4));   // d . n1 > 0
const glm::dvec3 k_in1 = glm::normalize(glm::dvec3(0.3, -0.2, -0.9));   // d . n1 < 0
const glm::dvec3 k_out2 = glm::normalize(glm::dvec3(0.7, 0.1, 0.7));    // d . n2 > 0
const glm::dvec3 k_in2 = glm::normalize(glm::dvec3(-0.1, 0.9, -0.45));  // d . n2 < 0

std::vector<SpawnCase<double>> leaving() {
  return {{k_p1, k_e1, k_n1, k_out1}, {k_p2, k_e2, k_n2, k_out2}, {k_p1, k_e1, -k_n1, k_in1}};
}
std::vector<SpawnCase<double>> entering() {
  return {{k_p1, k_e1, k_n1, k_in1},
          {k_p2, k_e2, k_n2, k_in2},
          {k_p1, k_e1, k_n1, k_out1},
          {k_p2, k_e2, k_n2, k_out2}};
}

}  // namespace

TEST_CASE("a ray leaving the surface starts on its side, beyond the error box",
          "[exercise][ch08]") {
  // d . n > 0 for each (the last with n flipped: either side of a surface may be n).
  check_spawns<double>(
      "the origin lies on n's side, beyond the error box's reach dot(|n|, error) along n and "
      "within twice it",
      leaving(), side_badness<double>, side_says<double>);
}

TEST_CASE("a transmitted ray starts below the surface", "[exercise][ch08]") {
  // d . n < 0 for the first two; the last two leave, so that mistakes of one side only are
  // told apart.
  check_spawns<double>(
      "the origin lies on the side d points to (along -n when d . n < 0), beyond the error box",
      entering(), side_badness<double>, side_says<double>);
}

TEST_CASE("a ray along the surface (d . n = 0 exactly) starts below it: d . n > 0 is strict",
          "[exercise][ch08]") {
  // n = (0.6, 0, -0.8), d = (0.8, 0.3, 0.6): d . n = 0.8 * 0.6 - 0.6 * 0.8 = 0 exactly, the
  // same two products. With one case on each side too.
  const glm::dvec3 n(0.6, 0, -0.8), p(2.5, -1.75, 0.375), e(4e-11, 3e-11, 6e-11);
  check_spawns<double>(
      "the origin moves along -n when d . n = 0 (d . n > 0 moves along n, otherwise -n)",
      {{p, e, n, glm::dvec3(0.8, 0.3, 0.6)},
       {p, e, n, glm::dvec3(0.6, 0.2, -0.5)},
       {p, e, n, glm::dvec3(-0.6, 0.2, 0.5)}},
      side_badness<double>, side_says<double>);
}

TEST_CASE("the offset is how far the error box reaches along the normal", "[exercise][ch08]") {
  // Mixed signs in n: dot(n, error), |dot(n, error)| and dot(|n|, error) differ, and so do
  // |error| and max(error_i). Offsets far above a step of p, so that the distance shows.
  const glm::dvec3 n = glm::normalize(glm::dvec3(0.8, -0.36, 0.48)), error(1e-6, 2e-6, 5e-6);
  const glm::dvec3 n2 = glm::normalize(glm::dvec3(-0.36, 0.8, -0.48)), error2(4e-5, 1e-5, 3e-5);
  // Each coordinate's rounding and last step add at most an ulp of p (4: 8.9e-16) on top.
  static constexpr double k_step_room = 4e-15;
  // The reach dot(|n|, error) itself rounds to some 1e-16 of it: 1e-9 of it is room, far below
  // a reach doubled or a term left out.
  static constexpr double k_reach_share = 1e-9;
  check_spawns<double>(
      "the origin moves by dot(|n|, error) along n (to d's side), and only along n",
      {{{0.5, -0.25, 4}, error, n, n},
       {{-3.5, 0.75, 0.125}, error2, n2, -n2},
       {{0.5, -0.25, 4}, error, n, glm::normalize(glm::dvec3(0.2, 0.9, -0.3))}},
      [](const SpawnCase<double>& s, const glm::dvec3& o) {
        const double moved = towards_d(s, o), expected = reach_of(s);
        const double along = glm::dot(o - s.p, s.n);
        const double across = glm::length((o - s.p) - along * s.n);
        if (std::isnan(moved) || std::isnan(across)) return std::nan("");
        const bool ok = moved >= expected &&
                        moved <= expected * (1 + k_reach_share) + k_step_room &&
                        across < k_step_room;
        return ok ? 0.0 : 1 + std::abs(moved - expected) / expected + across / expected;
      },
      [](const SpawnCase<double>& s, const glm::dvec3& o) {
        return "  expected to move dot(|n|, error) = " + rt::test::num(reach_of(s)) +
               " towards d's side\n  moved    " + rt::test::num(towards_d(s, o)) + ", and " +
               rt::test::num(glm::length((o - s.p) - glm::dot(o - s.p, s.n) * s.n)) + " across n";
      });
}

namespace {

// Every coordinate exactly one step past p + offset in the direction it moved, and the others
// not moved: the exercise's origin, compared exactly.
template <class T>
double step_badness(const SpawnCase<T>& s, const V3<T>& o) {
  const V3<T> expected = rt::ch08_test::model(s, rt::ch08_test::Slip::none);
  return o == expected ? 0.0 : 1.0;
}
template <class T>
std::string step_says(const SpawnCase<T>& s, const V3<T>&) {
  const T distance = glm::dot(glm::abs(s.n), s.error);
  return "  offset " +
         rt::ch08_test::text(V3<T>((glm::dot(s.d, s.n) > T(0) ? distance : -distance) * s.n)) +
         ": each coordinate the offset moved must be one step past p + offset";
}

}  // namespace

TEST_CASE("rounding cannot undo the offset: the origin moves at least one step",
          "[exercise][ch08]") {
  // An offset of about 1e-30 is far below half a step of these p (1e4: 9.1e-13): p + offset
  // is p again, and only the step moves x, y and z, each in the direction of its offset_i;
  // where n_i = 0 the coordinate stays. The last two, with offsets far above a step, tell a
  // step the wrong way from a move to the wrong side.
  const glm::dvec3 p(1e4, -3, 0.5), n = glm::normalize(glm::dvec3(0.48, -0.6, 0.64)), e(1e-30);
  const glm::dvec3 n0(0.6, 0, -0.8);
  // An offset of exactly half a step of p_x = 1 (2^-53): p + offset is a tie, rounded to even,
  // to p_x itself; the step comes after that rounding, not before it.
  const glm::dvec3 p_tie(1, -3, 0.5), e_tie(std::ldexp(1.0, -53), 0, 0), n_tie(1, 0, 0);
  const bool in_double = check_spawns<double>(
      "each coordinate the offset moved is one std::nextafter step past p + offset",
      {{p, e, n, n},
       {p, e, n, -n},
       {p, e, n0, n0},
       {p, e, n0, -n0},
       {k_p1, k_e1, k_n1, k_out1},
       {k_p1, k_e1, k_n1, k_in1},
       {p_tie, e_tie, n_tie, glm::dvec3(0.6, 0.8, 0)}},
      step_badness<double>, step_says<double>);
  const glm::vec3 pf(1e4f, 2.5f, -0.75f), nf = glm::normalize(glm::vec3(-0.6f, 0.64f, -0.48f)),
                                          ef(1e-20f);
  if (!in_double) return;  // one message per test: float's would say the same again
  check_spawns<float>("in float, each coordinate the offset moved is one step past p + offset",
                      {{pf, ef, nf, nf}, {pf, ef, nf, -nf}}, step_badness<float>, step_says<float>);
}

namespace {

// One spawn of the kind measure_self_intersection makes, at a fixed point: the sphere of radius
// `scale` at scale (1, 2, -3), the point where n = (0.48, 0.6, 0.64) (exactly unit) meets it,
// put back on the surface's error box, and d outward (grazing: 5e-3 rad above the tangent
// plane, else 0.7 rad). Its inputs, printed in full, can be pasted back.
template <class T>
SpawnCase<T> sphere_spawn(double scale, bool grazing) {
  const V3<T> centre(scale * glm::dvec3(1, 2, -3));
  const T radius = T(scale);
  const glm::dvec3 n(0.48, 0.6, 0.64);
  const V3<T> p = centre + radius * V3<T>(n);
  const Basis b = orthonormal_basis(n);
  const double angle = grazing ? 5e-3 : 0.7;
  const glm::dvec3 d = std::cos(angle) * b.tangent + std::sin(angle) * n;
  return {p, reprojected_point_error(centre, radius), V3<T>(n), V3<T>(d)};
}

// That spawn with your origin, and the hint of the mistake it shows.
template <class T>
std::string sphere_spawn_says(double scale, bool grazing, const std::string& property) {
  const SpawnCase<T> s = sphere_spawn<T>(scale, grazing);
  const V3<T> got = offset_ray_origin(s.p, s.error, s.n, s.d);
  return "  one spawn from that sphere, in full:\n" + rt::ch08_test::describe(s, got) +
         rt::ch08_test::diagnosis<T>({s}, {got}, property);
}

}  // namespace

TEST_CASE("spawned rays never hit the sphere they leave, at any scale, in float and double",
          "[exercise][ch08]") {
  // One property over 16 sets of 400 rays (4 scales, hemisphere or grazing, float or double):
  // one message, the set with the most self-hits, and one of its spawns diagnosed.
  const std::string property =
      "a ray leaving a sphere outward, from offset_ray_origin, never hits that sphere again";
  rt::test::Failures failures(property + " (sets of 400 rays)");
  double worst_scale = 1;
  bool worst_grazing = false, worst_in_float = false;
  for (double scale : {1.0, 1e2, 1e4, 1e5})
    for (bool grazing : {false, true})
      for (bool in_float : {true, false}) {
        const SelfIntersection r = in_float ? measure_self_intersection<float>(
                                                  scale, Spawn::error_bound, grazing, 400, 0x08a1)
                                            : measure_self_intersection<double>(
                                                  scale, Spawn::error_bound, grazing, 400, 0x08a1);
        failures.record(r.self_hits == 0, r.self_hits, [&] {
          worst_scale = scale, worst_grazing = grazing, worst_in_float = in_float;
          return "  scale " + rt::test::num(scale) + (grazing ? ", grazing" : ", hemisphere") +
                 (in_float ? ", float: " : ", double: ") + std::to_string(r.self_hits) + " of " +
                 std::to_string(r.rays) + " rays hit the sphere they leave\n";
        });
      }
  RT_EXPECT(failures.none(), [&] {
    return failures.report() +
           (worst_in_float ? sphere_spawn_says<float>(worst_scale, worst_grazing, property)
                           : sphere_spawn_says<double>(worst_scale, worst_grazing, property));
  });
}

TEST_CASE("with the error-bound offset the float picture at scale 1e4 is the long double one",
          "[exercise][ch08]") {
  RenderSetup setup{1e4, Spawn::error_bound, 120, 75};
  const Image reference = render_scene<long double>(setup);
  const RenderScore bound = score_render(render_scene<float>(setup), reference, 0);
  setup.spawn = Spawn::fixed_t_min;
  const RenderScore fixed = score_render(render_scene<float>(setup), reference, 0);
  INFO("error bound: " << bound.visibly_different
                       << " pixels differ; fixed t_min: " << fixed.visibly_different);
  // The picture follows from your offset_ray_origin: one of its spawns at this scale, diagnosed.
  RT_EXPECT(bound.visibly_different == 0, [&] {
    return "the float picture with your offset_ray_origin differs from the long double one in " +
           std::to_string(bound.visibly_different) +
           " pixels: it comes from the exercise, offset_ray_origin (its own tests above say "
           "more)\n" +
           sphere_spawn_says<float>(
               1e4, true, "the origin lies beyond the error box, on the side d points to");
  });
  CHECK(fixed.visibly_different > 100);  // the acne: the case is really hard
}

// --- The page's claims ---------------------------------------------------------------------------
// Those that run the chapters' own solutions (chapters 02 to 05) are exercise tests: in the
// student build they wait for your code of those chapters.

TEST_CASE("a fixed t_min re-intersects at scale 1e4 in float, and not at scale 1", "[ch08]") {
  const SelfIntersection large =
      measure_self_intersection<float>(1e4, Spawn::fixed_t_min, false, 400, 0x08a2);
  const SelfIntersection small =
      measure_self_intersection<float>(1, Spawn::fixed_t_min, false, 400, 0x08a2);
  CHECK(large.self_hits > 40);
  CHECK(small.self_hits == 0);
}

TEST_CASE(
    "the stable sphere makes no wrong hit/miss decision on the far silhouette; the textbook one "
    "does",
    "[exercise][ch08]") {
  const std::vector<Variant> all = all_variants();
  const auto far = sphere_silhouette_cases(1e7, 1500, 0x08a3);
  const Accuracy stable = measure_sphere(find(all, "stable (chapter 02 solution)", "double"), far);
  const Accuracy textbook = measure_sphere(find(all, "textbook", "double"), far);
  CHECK(stable.wrong_decisions == 0);
  CHECK(textbook.wrong_decisions > 10);
}

TEST_CASE("the watertight test leaks nothing; Moller-Trumbore leaks at vertices", "[ch08]") {
  const std::vector<Variant> all = all_variants();
  for (const char* precision : {"float", "double"})
    for (double offset : {1.0, 1e4}) {
      INFO(precision << ", offset " << offset);
      CHECK(
          measure_leaks(find(all, "watertight (Woop et al.)", precision), offset, 0x08a4).leaked ==
          0);
    }
  CHECK(measure_leaks(find(all, "Moller-Trumbore (chapter 05)", "double"), 1.0, 0x08a4).leaked > 0);
}

TEST_CASE("in double the study's templates answer as the chapters' solutions do",
          "[exercise][ch08]") {
  // The same formula in the same precision: t agrees to a few roundings, 4 ulps of t.
  constexpr double k_same_t_tolerance = 4 * std::numeric_limits<double>::epsilon();
  const auto spheres = sphere_regular_cases(1000, 0x08a5);
  for (const SphereCase& c : spheres) {
    const Ray ray{c.in.origin, c.in.direction};
    const HitResult chapter =
        intersect(ray, Sphere{c.in.centre, c.in.radius}, Interval::in_front());
    const Answer mine = sphere_stable<double>(c.in, 0.0);
    REQUIRE(mine.hit == chapter.has_value());
    if (mine.hit) CHECK(std::abs(mine.t - chapter->t) <= k_same_t_tolerance * chapter->t);
  }
  const auto planes = plane_cases(1000, 0x08a6);
  for (const PlaneCase& c : planes) {
    const HitResult chapter = intersect(Ray{c.in.origin, c.in.direction},
                                        Plane{c.in.normal, c.in.distance}, Interval::in_front());
    const Answer mine = plane_guarded<double>(c.in, 0.0);
    REQUIRE(mine.hit == chapter.has_value());
    if (mine.hit) CHECK(std::abs(mine.t - chapter->t) <= k_same_t_tolerance * std::abs(chapter->t));
  }
  const auto triangles = triangle_cases(1000, 0x08a7, false);
  for (const TriangleCase& c : triangles) {
    const Ray ray{c.in.origin, c.in.direction};
    const Triangle t{c.in.a, c.in.b, c.in.c};
    const HitResult cramer = intersect(ray, t, Interval::in_front());
    CHECK(triangle_cramer<double>(c.in, 0.0).hit == cramer.has_value());
    CHECK(triangle_implicit<double>(c.in, 0.0).hit ==
          implicit::intersect(ray, t, Interval::in_front()).has_value());
    CHECK(triangle_moller_trumbore<double>(c.in, 0.0).hit ==
          intersect_moller_trumbore(ray, t, Interval::in_front()).has_value());
    CHECK(triangle_watertight<double>(c.in, 0.0).hit == cramer.has_value());
  }
}

TEST_CASE("every variant agrees with the __float128 reference on ordinary rays",
          "[exercise][ch08]") {
  const auto spheres = sphere_regular_cases(500, 0x08a8);
  const auto planes = plane_cases(500, 0x08a9);
  const auto triangles = triangle_cases(500, 0x08aa, false);
  // On ordinary rays every variant's t is within a few roundings of the reference: its median
  // error is 4 ulps at most.
  constexpr int k_max_median_ulps = 4;
  for (const Variant& v : all_variants()) {
    const Accuracy a = v.primitive == Primitive::sphere  ? measure_sphere(v, spheres)
                       : v.primitive == Primitive::plane ? measure_plane(v, planes)
                                                         : measure_triangle(v, triangles);
    INFO(v.name << " in " << v.precision);
    CHECK(a.wrong_decisions == 0);
    CHECK(a.median_ulps <= k_max_median_ulps);
  }
}

// --- The filtered sphere ------------------------------------------------------------------------
namespace {

// Where the plain path answers, its t and sphere_stable's are each within their bounds of the
// exact discriminant's root, so they agree within 4 k_root_tolerance epsilons (variants.h).
template <class T>
constexpr double k_filtered_agreement =
    4.0 * filter::k_root_tolerance* double(std::numeric_limits<T>::epsilon());

// `count` seeded spheres near the origin (radius 0.5 to 1.5), each with a ray in any direction
// from an origin `distance(i, random)` radii from its centre.
template <class Distance>
std::vector<SphereInput<double>> sphere_inputs(int count, std::uint64_t seed, Distance&& distance) {
  Random random(seed);
  std::vector<SphereInput<double>> inputs;
  for (int i = 0; i < count; ++i) {
    const vec3 centre = random.in_cube(2);
    const double radius = random.uniform(0.5, 1.5);
    const double from_centre = distance(i, random);  // drawn before the origin's direction
    const vec3 origin = centre + radius * from_centre * random.unit_vector();
    inputs.push_back({origin, random.unit_vector(), centre, radius});
  }
  return inputs;
}

// Origins within 1e-9 to 1e-3 radii of the surface, inside and out, rays anywhere: c cancels
// (chapter 02's hard case), and the careful path must take them.
std::vector<SphereInput<double>> near_surface_inputs(int count, std::uint64_t seed) {
  return sphere_inputs(count, seed, [](int i, Random& random) {
    return 1 + std::pow(10.0, random.uniform(-9, -3)) * (i % 2 ? 1 : -1);
  });
}

// Origins inside (0 to 0.9 radii from the centre) and outside (1.1 to 4 radii), rays in any
// direction: the inside path, and outside rays moving away, which the regular set (rays aimed
// at the sphere) does not have.
std::vector<SphereInput<double>> any_direction_inputs(int count, std::uint64_t seed) {
  return sphere_inputs(count, seed, [](int i, Random& random) {
    return i % 2 ? random.uniform(0, 0.9) : random.uniform(1.1, 4);
  });
}

// Compares sphere_filtered with sphere_stable on the inputs, in T, with t_min (0, or a fraction
// of the reference's t so that the ray starts between the roots or past them); counts the
// plain path.
template <class T>
struct Agreement {
  rt::test::Failures same_decision{"the same hit or miss as sphere_stable"};
  rt::test::Failures same_t{"t within " + rt::test::num(k_filtered_agreement<T>) +
                            " of sphere_stable's where the plain path answers"};
  rt::test::Failures identical{"bit for bit sphere_stable's answer where the careful path runs"};
  int cases = 0, plain = 0;

  void check(const SphereInput<double>& in, double t_min) {
    const SphereInput<T> s{as<T>(in.origin), as<T>(in.direction), as<T>(in.centre), T(in.radius)};
    FilterPath path = FilterPath::careful;
    const Answer got = sphere_filtered<T>(s, T(t_min), &path);
    const Answer careful = sphere_stable<T>(s, T(t_min));
    ++cases;
    const auto describe = [&] {
      return "origin " + rt::test::str(in.origin) + ", direction " + rt::test::str(in.direction) +
             ", centre " + rt::test::str(in.centre) + ", radius " + rt::test::num(in.radius) +
             ", t_min " + rt::test::num(t_min) + ": filtered " +
             (got.hit ? "t = " + rt::test::num(got.t) : std::string("miss")) + " (" +
             (path == FilterPath::plain ? "plain" : "careful") + " path), stable " +
             (careful.hit ? "t = " + rt::test::num(careful.t) : std::string("miss"));
    };
    same_decision.record(got.hit == careful.hit, 1, describe);
    if (path == FilterPath::careful) {
      identical.record(got.hit == careful.hit && (!got.hit || got.t == careful.t), 1, describe);
      return;
    }
    ++plain;
    if (got.hit && careful.hit) {
      const double relative = std::abs(got.t - careful.t) / std::abs(careful.t);
      same_t.record(relative <= k_filtered_agreement<T>, relative, describe);
    }
  }
  void require() const {
    RT_EXPECT(same_decision.none(), [&] { return same_decision.report(); });
    RT_EXPECT(same_t.none(), [&] { return same_t.report(); });
    RT_EXPECT(identical.none(), [&] { return identical.report(); });
  }
};

template <class T>
void check_filtered_sets() {
  Agreement<T> regular, hard;
  for (const SphereCase& c : sphere_regular_cases(3000, 0x08b1)) {
    regular.check(c.in, 0);
    if (!c.hit) continue;
    regular.check(c.in, 0.5 * c.t);  // before the near root
    regular.check(c.in, 1.5 * c.t);  // often between the roots, else past both
  }
  for (const SphereInput<double>& in : any_direction_inputs(2000, 0x08b5)) {
    regular.check(in, 0);
    regular.check(in, 0.25);  // a t_min inside the sphere's span or before it
  }
  for (const auto& set :
       {sphere_silhouette_cases(1e3, 1500, 0x08b2), sphere_silhouette_cases(1e7, 1500, 0x08b3)})
    for (const SphereCase& c : set) hard.check(c.in, 0);
  for (const SphereInput<double>& in : near_surface_inputs(1500, 0x08b4)) hard.check(in, 0);
  INFO("regular: " << regular.plain << " of " << regular.cases
                   << " on the plain path; hard: " << hard.plain << " of " << hard.cases);
  regular.require();
  hard.require();
  // The filter earns its keep: ordinary rays take the plain path (all but those near the
  // silhouette, about 1%; 90% leaves room for the t_min rays that start near a root).
  constexpr double k_plain_share = 0.9;
  CHECK(regular.plain >= k_plain_share * regular.cases);
}

}  // namespace

TEST_CASE(
    "the filtered sphere answers as the stable one: the same hit or miss, t within its "
    "tolerance, bit for bit where the careful path runs",
    "[ch08]") {
  SECTION("double") { check_filtered_sets<double>(); }
  SECTION("float") { check_filtered_sets<float>(); }
}
