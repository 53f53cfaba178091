// Chapter 03: ray-plane. Regular cases first, then the hard cases, each also run with the
// plain division, which must really fail it.
#include <cmath>
#include <sstream>
#include <vector>

#include "plane.h"
#include "plane_cases.h"
#include "rt_test.h"

using namespace rt;
using rt::test::Failures;
using rt::test::num;
using rt::test::str;

namespace {
constexpr real k_eps = std::numeric_limits<real>::epsilon();
const auto k_solution = [](const Ray& r, const Plane& p, const Interval& i) { return intersect(r, p, i); };
const Plane k_floor{{0, 1, 0}, -1};  // y = -1, front side up
}  // namespace

// --- Exercise 1 ------------------------------------------------------------------------------

TEST_CASE("a plane through a point contains that point and keeps its normal", "[exercise][ch03]") {
  const vec3 point{3, -2, 7}, normal{0.2, 1.5, -0.4};
  const Plane plane = plane_through(point, normal);
  INFO("hint: n . (x - p) = 0 is n . x = n . p, so d = n . p");
  CHECK(plane.normal == normal);
  CHECK(std::abs(glm::dot(plane.normal, point) - plane.distance) < 1e-14);
  // With a unit normal, |d| is the distance of the plane from the origin.
  const Plane unit = plane_through({0, 5, 0}, {0, -1, 0});
  CHECK(unit.distance == -5);
}

// --- Exercise 2: regular cases -----------------------------------------------------------------

TEST_CASE("a ray straight down hits the floor below its origin", "[exercise][ch03]") {
  const HitResult hit = intersect({{2, 3, -1}, {0, -1, 0}}, k_floor, Interval::in_front());
  INFO("hint: n . (o + t dir) = d gives t = (d - n . o) / (n . dir); mind both signs");
  REQUIRE(hit.has_value());
  CHECK(hit->t == 4);
  CHECK(hit->point == vec3(2, -1, -1));
  CHECK(hit->normal == vec3(0, 1, 0));
  CHECK(hit->front_face);
}

TEST_CASE("a plane behind the ray is missed", "[exercise][ch03]") {
  INFO("hint: a negative t is a point behind the origin: no hit (check interval.contains(t))");
  CHECK_FALSE(intersect({{0, 3, 0}, {0, 1, 0}}, k_floor, Interval::in_front()));
  CHECK_FALSE(intersect({{0, -3, 0}, {0.3, -1, 0.2}}, k_floor, Interval::in_front()));
}

TEST_CASE("a ray from below hits the plane's back face, and the normal still points to the front", "[exercise][ch03]") {
  const HitResult hit = intersect({{0, -5, 0}, {0, 2, 0}}, k_floor, Interval::in_front());
  REQUIRE(hit.has_value());
  CHECK(hit->t == 2);
  INFO("hint: the normal is the plane's own unit normal; front_face = (n . dir < 0)");
  CHECK(hit->normal == vec3(0, 1, 0));
  CHECK_FALSE(hit->front_face);
}

TEST_CASE("a ray parallel to the plane misses it, whatever the interval", "[exercise][ch03]") {
  INFO("hint: n . dir = 0 means parallel: no hit (and 0 / 0 when the ray lies in the plane)");
  const Plane above{{0, 0, 1}, 1};  // z = 1
  for (const Interval& interval : {Interval::in_front(), Interval::closed(0, k_infinity),
                                   Interval::closed(-k_infinity, k_infinity)}) {
    CHECK_FALSE(intersect({{0, 0, 0}, {1, 0, 0}}, above, interval));
    CHECK_FALSE(intersect({{0, 0, 0}, {1, 0, -0.0}}, above, interval));  // a direction component of -0
    CHECK_FALSE(intersect({{0, 0, 0}, {-0.0, 1, -0.0}}, Plane{{0, 0, -1}, -1}, interval));
    CHECK_FALSE(intersect({{0, 0, 1}, {1, 1, 0}}, above, interval));  // in the plane: 0 / 0
    CHECK_FALSE(intersect({{0, 0, 1}, {1, 1, -0.0}}, above, interval));
  }
}

TEST_CASE("the plain division reports a parallel ray as a hit at infinity or NaN", "[ch03]") {
  // The reason for the guard: (d - n.o) / 0 is +-infinity, 0 / 0 is NaN, and a test written
  // as a rejection (t < min || t > max) lets both through.
  const Plane above{{0, 0, 1}, 1};
  const HitResult at_infinity = intersect_plain({{0, 0, 0}, {1, 0, -0.0}}, above, Interval::closed(0, k_infinity));
  REQUIRE(at_infinity.has_value());
  CHECK(std::isinf(at_infinity->t));
  const HitResult nan = intersect_plain({{0, 0, 1}, {1, 1, 0}}, above, Interval::closed(0, k_infinity));
  REQUIRE(nan.has_value());
  CHECK(std::isnan(nan->t));
}

TEST_CASE("a ray whose origin lies in the plane hits it at t = 0 only if the interval includes 0", "[exercise][ch03]") {
  const Ray ray{{1, -1, 1}, {0.3, 0.5, -0.2}};
  CHECK_FALSE(intersect(ray, k_floor, Interval::in_front()));
  const HitResult hit = intersect(ray, k_floor, Interval::closed(0, 1));
  REQUIRE(hit.has_value());
  CHECK(hit->t == 0);
}

TEST_CASE("the interval's ends decide whether a hit counts", "[exercise][ch03]") {
  const Ray ray{{0, 3, 0}, {0, -1, 0}};  // hits y = -1 at exactly t = 4
  INFO("hint: accept t only if interval.contains(t): open ends exclude, closed ends include");
  CHECK(intersect(ray, k_floor, Interval::closed(0, 4)));
  CHECK_FALSE(intersect(ray, k_floor, Interval::open(0, 4)));
  CHECK_FALSE(intersect(ray, k_floor, Interval::open(0, 3.5)));
  CHECK_FALSE(intersect(ray, k_floor, Interval::open(4, 10)));
  CHECK(intersect(ray, k_floor, Interval::closed(4, 10)));
}

TEST_CASE("the direction and the normal need not be unit length", "[exercise][ch03]") {
  const Plane scaled{{0, 1e-3, 0}, -1e-3};  // y = -1 again
  for (real length : {1e-3, 0.37, 1e4}) {
    const HitResult hit = intersect({{0.5, 3, 0}, {0.1 * length, -length, 0}}, scaled, Interval::in_front());
    INFO("direction length " << length);
    REQUIRE(hit.has_value());
    CHECK(std::abs(hit->t * length - 4) < 1e-14 * 4);
    CHECK(glm::length(hit->point - vec3(0.9, -1, 0)) < 1e-14);
    INFO("hint: the hit's normal is the plane's normal made unit length");
    CHECK(std::abs(glm::length(hit->normal) - 1) < 4 * k_eps);
  }
}

// --- Hard cases ------------------------------------------------------------------------------

TEST_CASE("a grazing ray hits a plane far away at the right distance", "[exercise][ch03]") {
  const auto cases = grazing_plane_cases(2000, 0x03a1);
  const real plain = worst_relative_error(cases, intersect_plain);
  const real solution = worst_relative_error(cases, k_solution);
  INFO("largest relative error of t: plain " << plain << ", yours " << solution);
  CHECK(plain > 1e-8);
  INFO("hint: n . dir is a sum of terms that cancel when the ray grazes the plane; compute it "
       "with rt::dot_adaptive (or rt::dot_accurate)");
  CHECK(solution < 1e-13);
}

TEST_CASE("a ray starting a hair off a far plane hits it at the right tiny distance", "[exercise][ch03]") {
  const auto cases = near_plane_origin_cases(2000, 0x03a2);
  const real plain = worst_relative_error(cases, intersect_plain);
  const real solution = worst_relative_error(cases, k_solution);
  INFO("largest relative error of t: plain " << plain << ", yours " << solution);
  CHECK(plain > 1e-3);
  INFO("hint: n . o - d cancels when the origin is near the plane; compute it with "
       "rt::dot_minus_adaptive (or rt::dot_minus_accurate)");
  CHECK(solution < 1e-13);
}

TEST_CASE("tiny and huge plane normals still give the right hit and a unit normal", "[exercise][ch03]") {
  const auto cases = extreme_normal_cases(2000, 0x03a3);
  CHECK(worst_relative_error(cases, k_solution) < 1e-13);
  int plain_bad_normals = 0;
  for (const PlaneCase& c : cases) {
    const HitResult plain = intersect_plain(c.ray, c.plane, Interval::in_front());
    plain_bad_normals += !plain || !(std::abs(glm::length(plain->normal) - 1) < 1e-12);
    const HitResult hit = intersect(c.ray, c.plane, Interval::in_front());
    INFO("normal " << str(c.plane.normal));
    INFO("hint: glm::normalize squares the components; 1e-170 squared underflows to 0. Use "
         "rt::unit_vector_of, which scales first");
    REQUIRE(hit.has_value());
    CHECK(std::abs(glm::length(hit->normal) - 1) < 4 * k_eps);
  }
  CHECK(plain_bad_normals > 500);
  // By hand: the plane y = 2 with normals of length 1e-170 and 1e-310 (a subnormal number).
  for (real length : {1e-170, 1e-310}) {
    const HitResult hit = intersect({{0, 0, 0}, {0, 1, 0}}, Plane{{0, length, 0}, 2 * length}, Interval::in_front());
    INFO("normal length " << length);
    REQUIRE(hit.has_value());
    CHECK(std::abs(hit->t - 2) < 1e-15);
    CHECK(hit->normal == vec3(0, 1, 0));
  }
}

TEST_CASE("NaN, infinity and degenerate planes give a miss, never a NaN hit", "[exercise][ch03]") {
  const real nan = std::nan(""), inf = k_infinity;
  const Ray down{{0, 3, 0}, {0, -1, 0}};
  const std::vector<std::pair<Ray, Plane>> bad = {
      {{{nan, 3, 0}, {0, -1, 0}}, k_floor}, {{{0, 3, 0}, {0, -1, nan}}, k_floor},
      {{{0, inf, 0}, {0, -1, 0}}, k_floor}, {{{0, 3, 0}, {0, -inf, 0}}, k_floor},
      {{{0, 3, 0}, {0, 0, 0}}, k_floor},    {down, {{0, 0, 0}, -1}},
      {down, {{0, nan, 0}, -1}},            {down, {{0, 1, 0}, nan}},
      {down, {{0, inf, 0}, -1}},            {down, {{0, 1, 0}, -inf}},
      {{{0, 3, 0}, {1e-300, -1e-300, 0}}, Plane{{0, 1e300, 0}, -1e300}},
  };
  INFO("hint: check for finite input, a non-zero normal, n . dir != 0, and a finite t");
  for (const auto& [ray, plane] : bad)
    for (const Interval& interval : {Interval::in_front(), Interval::closed(-inf, inf)}) {
      INFO("ray " << str(ray.origin) << " + t " << str(ray.direction) << ", plane " << str(plane.normal) << " . x = "
                  << plane.distance);
      const HitResult hit = intersect(ray, plane, interval);
      CHECK((!hit || (std::isfinite(hit->t) && is_finite(hit->point) && is_finite(hit->normal))));
    }
}

TEST_CASE("random rays at every scale: hits lie on the plane, the normal is unit, t is right", "[exercise][ch03]") {
  Random rng(0x03d0e);
  int hits = 0;
  for (int i = 0; i < 20000; ++i) {
    const real scale = std::pow(10.0, rng.uniform(-3, 6));
    const vec3 unit_normal = rng.unit_vector();
    const vec3 on_plane = rng.in_cube(10 * scale);
    const Plane plane{unit_normal * std::pow(10.0, rng.uniform(-3, 3)), 0};
    const Plane through{plane.normal, glm::dot(plane.normal, on_plane)};
    const Ray ray{rng.in_cube(20 * scale), rng.unit_vector() * std::pow(10.0, rng.uniform(-3, 3))};
    const auto exact = reference_plane_t(ray, through);
    const HitResult hit = intersect(ray, through, Interval::in_front());
    INFO("case " << i);
    if (!exact || !(real(*exact) > 0)) {
      CHECK_FALSE(hit.has_value());
      continue;
    }
    REQUIRE(hit.has_value());
    ++hits;
    CHECK(std::abs(hit->t - real(*exact)) <= 1e-13 * real(*exact));
    const real magnitude = glm::length(hit->point) + glm::length(ray.origin) + std::abs(through.distance) / glm::length(through.normal);
    CHECK(std::abs(glm::dot(unit_normal, hit->point) - through.distance / glm::length(through.normal)) <= 16 * k_eps * magnitude);
    CHECK(std::abs(glm::length(hit->normal) - 1) <= 4 * k_eps);
    CHECK(glm::dot(hit->normal, unit_normal) > 0);
    CHECK(hit->front_face == (glm::dot(ray.direction, unit_normal) < 0));
  }
  CHECK(hits > 5000);
}

TEST_CASE("a direction 1e-300 short or 1e100 long hits a tiny or huge plane where the unit-sized one does", "[exercise][ch03]") {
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
    if (std::abs(glm::dot(glm::normalize(normal), glm::normalize(ray.direction))) < 0.05) continue;  // not grazing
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
          const Plane plane{scale_by_power_of_two(unit.plane.normal, j), std::ldexp(unit.plane.distance, m + j)};
          const Ray ray{scale_by_power_of_two(unit.ray.origin, m), scale_by_power_of_two(unit.ray.direction, k)};
          const bool expected = unit.t > 0;
          const real t_expected = std::ldexp(unit.t, m - k);
          const vec3 unit_normal = glm::normalize(unit.plane.normal);
          const HitResult hit = intersect(ray, plane, Interval::in_front());
          real badness = 0;
          if (hit.has_value() != expected) {
            badness = k_infinity;
          } else if (hit) {
            badness = std::max(std::abs(hit->t - t_expected) / t_expected, glm::length(hit->normal - unit_normal));
            if (std::isnan(badness) || hit->front_face != (glm::dot(unit.ray.direction, unit_normal) < 0)) badness = k_infinity;
          }
          constexpr real k_tolerance = 1e-12;  // t and the normal, as at unit size, with room
          failures.record(badness <= k_tolerance, badness, [&] {
            std::ostringstream out;
            out << "  scene scaled by 2^" << m << ", normal by 2^" << j << ", direction by 2^" << k << ": ray "
                << str(ray.origin) << " + t " << str(ray.direction) << ", plane " << str(plane.normal) << " . x = "
                << num(plane.distance) << "\n  expected " << (expected ? "a hit at t = " + num(t_expected) : std::string("a miss"))
                << "\n  got      " << (hit ? "a hit at t = " + num(hit->t) + ", n = " + str(hit->normal) : std::string("a miss"))
                << "\n";
            const real plain_approach = glm::dot(plane.normal, ray.direction);
            if (expected && !hit && plain_approach == 0)
              out << "hint: n . dir = " << num(plain_approach) << " underflows in plain double (|n| |dir| is about 2^"
                  << j + k << "): scale the direction by a power of two too, dir' = dir 2^-k, then t = t' 2^-k; see "
                     "docs/03_plane.md#d-tiny-and-huge-normals-and-directions-normalize-under--and-overflows";
            else
              out << "hint: at unit size this case passes; something in your computation depends on the scale. See "
                     "docs/03_plane.md#d-tiny-and-huge-normals-and-directions-normalize-under--and-overflows";
            return out.str();
          });
        }
      }
  INFO(failures.report());
  CHECK(failures.none());
}
