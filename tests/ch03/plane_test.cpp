// Chapter 03: ray-plane. Regular cases first, then the hard cases. A failing test prints one
// message: how many cases fail, the worst one in full precision, and one hint. The hint comes
// from small models of the typical mistakes (plane_models.h), evaluated on the same cases: the
// first model that reproduces your answers names the mistake; when none does, the hint says which
// output is wrong and where to read.
#include "03_plane/plane.h"

#include <cmath>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "03_plane/plane_cases.h"
#include "ch03/plane_models.h"
#include "rt/basis.h"
#include "rt/exact.h"
#include "support/rt_test.h"

using namespace rt;
using rt::test::Failures;
using rt::test::num;
using rt::test::str;
using namespace rt::ch03_test;

namespace {
const Plane k_floor{{0, 1, 0}, -1};  // y = -1, front side up

// Regular scenes: t, the point and the normal to a few ulps of the double-double reference.
constexpr real k_regular = 1e-13;
// A model of d = n.p reproduces your d when they agree relative to |n.x p.x| + ...: rounding
// of those terms is some 1e-16; every slip changes d by 1e-3 of them or more.
constexpr real k_model_agreement = 1e-12;
// A slipped term of n.p explains nothing if it gives the right d anyway: it must differ from
// d by more than this (relative to the terms), far above rounding, far below any slip.
constexpr real k_slip_differs = 1e-9;
// glm::normalize of a regular vector has length 1 to a few ulps (2.2e-16 each), with room.
constexpr real k_unit_length_tolerance = 1e-12;
// Random unit-size rays keep |cos| of their angle with the plane's normal above this: grazing
// rays have an ill-conditioned t, which scaling would then move by more than the tolerance.
constexpr real k_min_not_grazing_cosine = 0.05;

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
        4 * k_epsilon;  // a plain n.p is off by at most 3 roundings of its terms
    const real badness = got.normal == g.normal ? std::abs(got.distance - d) / terms : k_infinity;
    failures.record(badness <= k_tolerance, badness, [&] {
      const auto same = [&](const Plane& model) {
        return model.normal == got.normal &&
               std::abs(model.distance - got.distance) <= k_model_agreement * terms;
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
           {"the plane turned around",
            [&] {
              return Plane{-g.normal, -d};
            },
            "hint: your plane is (-n, -n.p): the same points, but turned around, its front on "
            "the other side; plane_through keeps the normal as given, d = n.p; see " +
                k_page + "two-ways-to-write-a-plane"},
           {"d = p.p",
            [&] {
              return Plane{g.normal, dot_accurate(g.point, g.point)};
            },
            "hint: your d is p.p, the point with itself: d = n.p, the normal with the point; see " +
                k_page + "two-ways-to-write-a-plane"},
           {"d = n.n",
            [&] {
              return Plane{g.normal, dot_accurate(g.normal, g.normal)};
            },
            "hint: your d is n.n, the normal with itself: d = n.p, the normal with the point; "
            "see " +
                k_page + "two-ways-to-write-a-plane"},
           {"d = n.p / |n|",
            [&] {
              return Plane{g.normal, d / glm::length(g.normal)};
            },
            "hint: your d is n.p / |n|, the distance of the plane from the origin: that is |d| "
            "only for a unit "
            "n; with n as given, d = n.p; see " +
                k_page + "two-ways-to-write-a-plane"},
           {"the point as the normal",
            [&] {
              return Plane{g.point, d};
            },
            "hint: your plane's normal is the point p: plane_through(point, normal) takes p "
            "first; the plane keeps n as given, with d = n.p; see " +
                k_page + "exercise-1-from-a-point-and-a-normal"},
           {"a unit normal with the d of n",
            [&] {
              return Plane{unit, d};
            },
            "hint: your normal is n / |n| but your d is n.p for n as given: (n / |n|, n.p) is "
            "another plane; keep n as given, d = n.p; see " +
                k_page + "exercise-1-from-a-point-and-a-normal"},
           {"d = n.p / (n.n)",
            [&] {
              return Plane{g.normal, d / glm::dot(g.normal, g.normal)};
            },
            "hint: your d is n.p / (n.n) = n.p / |n|^2: d = n.p, not divided; see " + k_page +
                "two-ways-to-write-a-plane"},
           {"d = |p|",
            [&] {
              return Plane{g.normal, glm::length(g.point)};
            },
            "hint: your d is |p|, the point's distance from the origin: d = n.p, the normal "
            "with the point; see " +
                k_page + "two-ways-to-write-a-plane"}},
          "");
      // A slip in one term of n.x p.x + n.y p.y + n.z p.z: the wrong component of p, or the
      // term left out.
      std::string term_slip;
      if (hint.empty() && got.normal == g.normal) {
        const char* axis = "xyz";
        for (int i = 0; i < 3 && term_slip.empty(); ++i)
          for (int j = -1; j < 3 && term_slip.empty(); ++j) {
            if (j == i) continue;
            real slipped = 0;
            for (int m = 0; m < 3; ++m)
              slipped += m != i ? g.normal[m] * g.point[m] : j < 0 ? 0 : g.normal[m] * g.point[j];
            if (std::abs(slipped - d) <= k_slip_differs * terms ||
                std::abs(slipped - got.distance) > k_model_agreement * terms)
              continue;
            const std::string term = std::string("n.") + axis[i] + " p." + axis[i];
            term_slip = j < 0 ? "hint: your d leaves out the term " + term +
                                    ": d = n.p = n.x p.x + n.y p.y + n.z p.z; see "
                              : "hint: your d has n." + std::string(1, axis[i]) + " p." + axis[j] +
                                    " where " + term +
                                    " belongs: d = n.p = n.x p.x + n.y p.y + n.z p.z; see ";
            term_slip += k_page + "exercise-1-from-a-point-and-a-normal";
          }
      }
      const std::vector<rt::test::Quantity> lengths = {{"|n|", glm::length(g.normal)},
                                                       {"|p|", glm::length(g.point)}};
      std::string relation = got.normal == g.normal
                                 ? ""
                                 : rt::test::looks_like(got.normal, g.normal, "normal", lengths);
      if (relation.empty()) relation = rt::test::looks_like(got.distance, d, "d", lengths);
      const std::string why =
          !hint.empty()        ? hint
          : !term_slip.empty() ? term_slip
          : !relation.empty()
              ? "hint: " + relation + "; d = n.p with n as given; see " + k_page +
                    "exercise-1-from-a-point-and-a-normal"
              : "hint: the plane through p with normal n is n.x = n.p: the same normal, "
                "unchanged, and d = n.p; see " +
                    k_page + "exercise-1-from-a-point-and-a-normal";
      return "  p " + str(g.point) + "\n  n " + str(g.normal) +
             "\n  expected the same n, d = " + num(d) + "\n  got      d = " + num(got.distance) +
             ", n\n    " + str(got.normal) + "\n" + why;
    });
  }
  RT_EXPECT(failures.none(), [&] { return failures.report(); });
}

// --- Exercise 2: regular cases -----------------------------------------------------------------

TEST_CASE("a ray straight down hits the floor below its origin", "[exercise][ch03]") {
  SceneCheck check("a ray straight down hits the floor y = -1 at t = its height + 1", k_regular);
  check.check({{2, 3, -1}, {0, -1, 0}}, k_floor);
  check.check({{-0.5, 0.25, 4}, {0, -1.7, 0}}, k_floor);  // |dir| = 1.7, not 2 or 1/2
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
  // Hits behind the origin (t < 0, asked for in (-inf, inf)): the side the ray arrives from
  // is not the side its origin is on.
  const Interval everywhere = Interval::closed(-k_infinity, k_infinity);
  check.check({{0.5, 4, 2}, {0.2, 1.5, -0.3}}, tilted, everywhere);  // from behind
  check.check({{4, 1, -1}, {1.2, -0.3, -0.5}}, other, everywhere);   // from the front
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
    plain_bad_normals +=
        !plain || !(std::abs(glm::length(plain->normal) - 1) < k_unit_length_tolerance);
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
      // A grazing ray with a long direction: t = 1e300 is finite, the point o + t dir
      // (1e310 along x) is not: a miss.
      {{{0, 0, 1}, {1e10, 0, -1e-300}}, Plane{{0, 0, 1}, 0}},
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
        else if (!is_finite(hit->point))
          hint = "hint: your t = " + num(hit->t) +
                 " is finite, but your point o + t dir = " + str(hit->point) +
                 " is not (t times a long direction overflows): a hit whose point lies beyond "
                 "the largest double is a miss by the contract; test is_finite(point) (and the "
                 "normal) before returning a hit; see " +
                 k_page + "exercise-2-the-hit";
        else
          hint =
              "hint: a finite t and point with a non-finite normal: test that the hit's normal "
              "is finite before returning it; see " +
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
  // hits the same plane at t 2^(m - k), with the same unit normal and side. Hits are also
  // asked for in bounded intervals around t, with closed and open ends, which t decides.
  // k = +-400 scales the direction where n.dir' neither under- nor overflows even when dir'
  // is scaled the wrong way (2^+k): that tells a wrong-way scaling from a dir used unscaled.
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
    if (std::abs(glm::dot(glm::normalize(normal), glm::normalize(ray.direction))) <
        k_min_not_grazing_cosine)
      continue;  // not grazing
    const auto exact = reference_plane_t(ray, plane);
    unit_cases.push_back({ray, plane, exact && real(*exact) > 0 ? real(*exact) : 0});
  }
  // t, the point and the normal, as at unit size, with room.
  constexpr real k_tolerance = 1e-12;
  SceneCheck check("the same hit at another scale, scaled", k_tolerance);
  for (const int m : {-400, -100, 0, 100, 400})
    for (const int j : {-1000, -330, 0, 330, 1000})
      for (const int k : {-1000, -830, -400, -330, 0, 330, 400}) {
        // t = t' 2^(m - k) and the distance d 2^(m + j) must stay normal doubles.
        if (std::abs(m - k) > 1000 || std::abs(m + j) > 1000) continue;
        for (const UnitCase& unit : unit_cases) {
          const Plane plane{scale_by_power_of_two(unit.plane.normal, j),
                            std::ldexp(unit.plane.distance, m + j)};
          const Ray ray{scale_by_power_of_two(unit.ray.origin, m),
                        scale_by_power_of_two(unit.ray.direction, k)};
          const real t = std::ldexp(unit.t, m - k);
          const vec3 unit_normal = glm::normalize(unit.plane.normal);
          // The point: o + t dir at unit size, scaled by 2^m, to the size of the scene.
          const vec3 point =
              scale_by_power_of_two(unit.ray.origin + unit.t * unit.ray.direction, m);
          const Hit hit{t, point, unit_normal, glm::dot(unit.ray.direction, unit_normal) < 0};
          const auto expect_in = [&](const Interval& interval) {
            check.check(Scene{ray, plane, interval},
                        unit.t > 0 && interval.contains(t) ? HitResult(hit) : std::nullopt);
          };
          expect_in(Interval::in_front());
          // Bounded intervals only where the direction is scaled (or clearly is not).
          if (unit.t > 0 && k != -330 && k != 330)
            for (const Interval& interval :
                 {Interval::open_closed(0.5 * t, 2 * t), Interval::open(0, 0.5 * t),
                  Interval::closed(2 * t, k_infinity)})
              expect_in(interval);
        }
      }
  expect_all(check);
}
