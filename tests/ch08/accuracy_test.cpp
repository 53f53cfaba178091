// Chapter 08: the exercise (the error-bound offset) and the claims the page makes, each on a
// smaller seeded set. Properties, never times.
#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include "moller_trumbore.h"
#include "plane.h"
#include "rt_test.h"
#include "spawn.h"
#include "sphere.h"
#include "study.h"
#include "triangle_barycentric.h"
#include "whole_render.h"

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
// Each check compares the origin with what the typical mistakes would have given on the same
// input (the models below, the page's pitfalls), and names the one that reproduces it.

namespace {

constexpr const char* k_offset_section =
    "docs/08_accuracy_vs_time.md#exercise-the-error-bound-offset";

// The offset origin as the exercise defines it, with one thing changed by `mistake`.
enum class OffsetMistake {
  none,
  always_along_n,
  side_reversed,
  signed_dot,
  error_length,
  absolute_epsilon,
  no_step,
  step_wrong_way,
  step_every_coordinate
};

template <class T>
V3<T> offset_model(const V3<T>& p, const V3<T>& error, const V3<T>& n, const V3<T>& d,
                   OffsetMistake mistake) {
  using M = OffsetMistake;
  T distance = glm::dot(glm::abs(n), error);
  if (mistake == M::signed_dot) distance = glm::dot(n, error);
  if (mistake == M::error_length) distance = glm::length(error);
  if (mistake == M::absolute_epsilon) distance = T(k_fixed_offset);
  const bool along_n =
      mistake == M::always_along_n || ((glm::dot(d, n) > T(0)) != (mistake == M::side_reversed));
  const V3<T> offset = (along_n ? distance : -distance) * n;
  V3<T> origin = p + offset;
  if (mistake == M::no_step) return origin;
  const T up = std::numeric_limits<T>::infinity();
  for (int i = 0; i < 3; ++i) {
    const T towards = mistake == M::step_wrong_way ? -up : up;
    if (offset[i] > T(0) || (mistake == M::step_every_coordinate && offset[i] == T(0)))
      origin[i] = std::nextafter(origin[i], towards);
    else if (offset[i] < T(0))
      origin[i] = std::nextafter(origin[i], -towards);
  }
  return origin;
}

// What went wrong with `got` for this input: the hint of the first mistake that reproduces it
// exactly, or the property that fails.
template <class T>
std::string offset_diagnosis(const V3<T>& p, const V3<T>& error, const V3<T>& n, const V3<T>& d,
                             const V3<T>& got, const std::string& property) {
  using M = OffsetMistake;
  const std::pair<M, std::string> mistakes[] = {
      {M::always_along_n,
       "hint: your origin moved along +n although d . n < 0: move to the side d points to "
       "(along n when d . n > 0, along -n otherwise)"},
      {M::side_reversed,
       "hint: your origin moved to the side d points away from: the offset goes along n when "
       "d . n > 0 and along -n otherwise"},
      {M::signed_dot,
       "hint: your distance is dot(n, error); the error box reaches dot(|n|, error) along n (take "
       "|n_i|: a negative component of n reaches the box's other corner)"},
      {M::error_length,
       "hint: your distance is |error|, the length of the error vector: safe but farther than "
       "needed; the box reaches dot(|n|, error) along n"},
      {M::absolute_epsilon,
       "hint: your offset is a fixed length (1e-4), not the error box's reach dot(|n|, error) "
       "along n"},
      {M::no_step,
       "hint: p + offset rounded back towards p and you stopped there: step each moved coordinate "
       "one "
       "representable number further with std::nextafter, in the direction it moved"},
      {M::step_wrong_way,
       "hint: std::nextafter stepped towards the surface: step each coordinate towards +inf when "
       "its "
       "offset is positive, towards -inf when negative"},
      {M::step_every_coordinate,
       "hint: you stepped coordinates the offset did not move (offset_i = 0): step only "
       "those that moved"},
  };
  // Where two mistakes give the same origin on this input (an offset that rounds away leaves
  // only the direction of the last step), the hint names both.
  std::string hint;
  for (const auto& [mistake, text] : mistakes)
    if (offset_model(p, error, n, d, mistake) == got)
      hint += hint.empty() ? text : "\n  or: " + text.substr(6);
  return hint.empty() ? "hint: " + property + "; see " + k_offset_section : hint;
}

template <class T>
std::string offset_case(const V3<T>& p, const V3<T>& error, const V3<T>& n, const V3<T>& d,
                        const V3<T>& got) {
  const auto s = [](const V3<T>& v) { return rt::test::str(glm::dvec3(v)); };
  return "  p " + s(p) + ", error " + s(error) + ", n " + s(n) + ", d " + s(d) + "\n  expected " +
         s(offset_model(p, error, n, d, OffsetMistake::none)) + "\n  got      " + s(got) + "\n";
}

}  // namespace

TEST_CASE("a ray leaving the surface starts on its side, beyond the error box",
          "[exercise][ch08]") {
  // A general normal (mixed signs, not along an axis) and an error box that is not a cube.
  const glm::dvec3 p(1.25, -2.5, 3.75), error(3e-10, 1e-10, 2e-10),
      n = glm::normalize(glm::dvec3(-0.6, 0.48, 0.64));
  const glm::dvec3 d =
      glm::normalize(glm::dvec3(-0.2, 0.9, 0.4));  // d . n > 0: leaving on n's side
  const glm::dvec3 o = offset_ray_origin(p, error, n, d);
  const double reach = glm::dot(glm::abs(n), error);
  RT_EXPECT(glm::dot(o - p, n) >= reach && glm::dot(o - p, n) <= 2 * reach, [&] {
    return "the origin must lie on n's side, just beyond the error box's reach dot(|n|, error) = " +
           rt::test::num(reach) + " (moved " + rt::test::num(glm::dot(o - p, n)) + " along n)\n" +
           offset_case(p, error, n, d, o) +
           offset_diagnosis(p, error, n, d, o,
                            "the origin must move along n by dot(|n|, error), then one step on");
  });
}

TEST_CASE("a transmitted ray starts below the surface", "[exercise][ch08]") {
  const glm::dvec3 p(1.25, -2.5, 3.75), error(3e-10, 1e-10, 2e-10),
      n = glm::normalize(glm::dvec3(-0.6, 0.48, 0.64));
  const glm::dvec3 d = glm::normalize(glm::dvec3(0.3, -0.2, -0.9));  // d . n < 0: into the surface
  const glm::dvec3 o = offset_ray_origin(p, error, n, d);
  const double reach = glm::dot(glm::abs(n), error);
  RT_EXPECT(glm::dot(o - p, n) <= -reach, [&] {
    return "a ray with d . n < 0 must start on the far side, at least dot(|n|, error) = " +
           rt::test::num(reach) + " below p (moved " + rt::test::num(glm::dot(o - p, n)) +
           " along n)\n" + offset_case(p, error, n, d, o) +
           offset_diagnosis(p, error, n, d, o, "move along -n when d . n < 0");
  });
}

TEST_CASE("the offset is how far the error box reaches along the normal", "[exercise][ch08]") {
  // Mixed signs in n: dot(n, error) and dot(|n|, error) differ, and so does |error|.
  const glm::dvec3 n = glm::normalize(glm::dvec3(0.8, -0.36, 0.48)), error(1e-6, 2e-6, 5e-6),
                   p(0.5, -0.25, 4);
  const glm::dvec3 o = offset_ray_origin(p, error, n, n);
  const double moved = glm::dot(o - p, n), expected = glm::dot(glm::abs(n), error);
  // The last step of each coordinate adds at most an ulp of p (4: 8.9e-16) on top.
  constexpr double k_step_room = 1e-15;
  RT_EXPECT(moved >= expected && moved <= expected * (1 + 1e-9) + k_step_room &&
                glm::length((o - p) - moved * n) < k_step_room,
            [&] {
              return "the origin must move by dot(|n|, error) = " + rt::test::num(expected) +
                     " along n, and only along n (moved " + rt::test::num(moved) + ")\n" +
                     offset_case(p, error, n, n, o) +
                     offset_diagnosis(
                         p, error, n, n, o,
                         "the distance is dot(|n|, error): each coordinate's error times |n_i|");
            });
}

TEST_CASE("rounding cannot undo the offset: the origin moves at least one step",
          "[exercise][ch08]") {
  // An offset of 1e-30 is far below half an ulp of 1e4 (9.1e-13): p + offset is p again.
  const glm::dvec3 p(1e4, -3, 0.5), n = glm::normalize(glm::dvec3(1, 0, 1e-20)), error(1e-30);
  const glm::dvec3 o = offset_ray_origin(p, error, n, n);
  RT_EXPECT(o.x > p.x && o.y == p.y, [&] {
    return "x must move one step up (the offset is positive in x), y not at all\n" +
           offset_case(p, error, n, n, o) +
           offset_diagnosis(p, error, n, n, o,
                            "each coordinate the offset moved steps on with std::nextafter");
  });
  const glm::vec3 pf(1e4f, 2.5f, 0), nf(-1, 0, 0), ef(1e-20f);
  const glm::vec3 of = offset_ray_origin(pf, ef, nf, nf);
  RT_EXPECT(of.x < pf.x && of.y == pf.y, [&] {
    return "in float, x must move one step down (the offset is negative in x)\n" +
           offset_case(pf, ef, nf, nf, of) +
           offset_diagnosis(pf, ef, nf, nf, of,
                            "each coordinate the offset moved steps on with std::nextafter");
  });
}

TEST_CASE("spawned rays never hit the sphere they leave, at any scale, in float and double",
          "[exercise][ch08]") {
  for (double scale : {1.0, 1e2, 1e4, 1e5})
    for (bool grazing : {false, true}) {
      const SelfIntersection f =
          measure_self_intersection<float>(scale, Spawn::error_bound, grazing, 400, 0x08a1);
      const SelfIntersection d =
          measure_self_intersection<double>(scale, Spawn::error_bound, grazing, 400, 0x08a1);
      INFO("scale " << scale << (grazing ? ", grazing" : ", hemisphere"));
      CHECK(f.self_hits == 0);
      CHECK(d.self_hits == 0);
    }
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
  CHECK(bound.visibly_different == 0);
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
  const auto spheres = sphere_regular_cases(1000, 0x08a5);
  for (const SphereCase& c : spheres) {
    const Ray ray{c.in.origin, c.in.direction};
    const HitResult chapter =
        intersect(ray, Sphere{c.in.center, c.in.radius}, Interval::in_front());
    const Answer mine = sphere_stable<double>(c.in, 0.0);
    REQUIRE(mine.hit == chapter.has_value());
    if (mine.hit)
      CHECK(std::abs(mine.t - chapter->t) <=
            4 * std::numeric_limits<double>::epsilon() * chapter->t);
  }
  const auto planes = plane_cases(1000, 0x08a6);
  for (const PlaneCase& c : planes) {
    const HitResult chapter = intersect(Ray{c.in.origin, c.in.direction},
                                        Plane{c.in.normal, c.in.distance}, Interval::in_front());
    const Answer mine = plane_guarded<double>(c.in, 0.0);
    REQUIRE(mine.hit == chapter.has_value());
    if (mine.hit)
      CHECK(std::abs(mine.t - chapter->t) <=
            4 * std::numeric_limits<double>::epsilon() * std::abs(chapter->t));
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
  for (const Variant& v : all_variants()) {
    const Accuracy a = v.primitive == Primitive::sphere  ? measure_sphere(v, spheres)
                       : v.primitive == Primitive::plane ? measure_plane(v, planes)
                                                         : measure_triangle(v, triangles);
    INFO(v.name << " in " << v.precision);
    CHECK(a.wrong_decisions == 0);
    CHECK(a.median_ulps <= 4);
  }
}
