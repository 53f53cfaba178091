// Chapter 07: the finite cylinder, the lecture's exercise. Regular cases first, then the hard
// ones: along the axis, tangent to the side, exactly at a rim, degenerate input.
#include "cylinder.h"

#include <cmath>
#include <limits>
#include <string>
#include <tuple>

#include "every_scale.h"
#include "plane.h"
#include "rt/basis.h"
#include "rt_test.h"
#include "sphere.h"

using namespace rt;

namespace {

constexpr real k_eps = std::numeric_limits<real>::epsilon();

// Upright: base at the origin, top at z = 2, radius 1.
const Cylinder k_upright{{0, 0, 0}, {0, 0, 2}, 1, true};
const Cylinder k_open_tube{{0, 0, 0}, {0, 0, 2}, 1, false};

bool near(const vec3& a, const vec3& b, real tolerance) { return glm::length(a - b) <= tolerance; }

// How far p lies from the cylinder's surface: the side where p is between the ends, a cap
// where p is within the radius.
real distance_to_cylinder(const vec3& p, const Cylinder& c) {
  const vec3 axis = c.top - c.base;
  const real height = glm::length(axis);
  const vec3 u = axis / height;
  const real s = glm::dot(p - c.base, u);
  const real rho = glm::length(p - c.base - s * u);
  real best = k_infinity;
  if (s >= 0 && s <= height) best = std::abs(rho - c.radius);
  if (c.capped && rho <= c.radius) best = std::min({best, std::abs(s), std::abs(s - height)});
  return best;
}

}  // namespace

TEST_CASE("a ray across a capped cylinder hits the side at the radius", "[exercise][ch07]") {
  const HitResult hit = intersect({{5, 0, 1}, {-1, 0, 0}}, k_upright, Interval::in_front());
  REQUIRE(hit.has_value());
  INFO("t = " << hit->t << ", expected 4 (the side at x = 1)");
  CHECK(std::abs(hit->t - 4) < 1e-14);
  CHECK(near(hit->point, {1, 0, 1}, 1e-14));
  CHECK(near(hit->normal, {1, 0, 0}, 1e-14));
  CHECK(hit->front_face);
}

TEST_CASE("a ray that passes beside or above the cylinder misses it", "[exercise][ch07]") {
  CHECK_FALSE(intersect({{5, 1.5, 1}, {-1, 0, 0}}, k_upright, Interval::in_front()));
  CHECK_FALSE(intersect({{5, 0, 2.5}, {-1, 0, 0}}, k_upright, Interval::in_front()));
  CHECK_FALSE(intersect({{5, 0, 1}, {1, 0, 0}}, k_upright, Interval::in_front()));  // behind
}

TEST_CASE("a ray along the axis hits the cap, not the side", "[exercise][ch07]") {
  for (const auto& each : {std::tuple{Ray{{0, 0, 5}, {0, 0, -1}}, 3.0, vec3(0, 0, 1)},
                           std::tuple{Ray{{0.3, -0.2, -4}, {0, 0, 2}}, 2.0, vec3(0, 0, -1)}}) {
    const Ray& ray = std::get<0>(each);
    const real t_expected = std::get<1>(each);
    const vec3& normal_expected = std::get<2>(each);
    const HitResult hit = intersect(ray, k_upright, Interval::in_front());
    const std::string asked =
        "ray " + test::str(ray.origin) + " + t " + test::str(ray.direction) +
        " along the axis of the capped cylinder from (0, 0, 0) to (0, 0, 2), r 1\n";
    RT_EXPECT(hit.has_value(), [&] {
      return asked + "  expected the cap at t = " + test::num(t_expected) +
             ", got a miss\n"
             "hint: with capped = true the two discs at the ends are part of the cylinder: "
             "intersect their planes too";
    });
    if (!hit) continue;
    RT_EXPECT(std::abs(hit->t - t_expected) < 1e-14, [&] {
      return asked + "  expected t = " + test::num(t_expected) + ", got " + test::num(hit->t) +
             "\nhint: along the axis only a cap can be hit: the side's quadratic has a = "
             "|d_across|^2 = 0";
    });
    RT_EXPECT(near(hit->normal, normal_expected, 1e-14) && hit->front_face, [&] {
      return asked + "  expected the cap's outward normal " + test::str(normal_expected) +
             ", entering; got " + test::str(hit->normal) +
             (hit->front_face ? ", entering" : ", leaving") +
             "\nhint: a cap's normal points out of the cylinder: +u at the top, -u at the base (u "
             "= (top - base) / |top - base|)";
    });
  }
}

// A tilted cylinder of radius 0.8 (not 1, not along an axis) and the unit vectors across it.
namespace {
struct TiltedCylinder {
  Cylinder cylinder;
  vec3 u, across;  // the unit axis, and a unit vector perpendicular to it
  real height;
};
TiltedCylinder tilted(real radius) {
  const Cylinder c{{0.2, -0.1, 0.05}, {0.5, 0.3, 2.25}, radius, true};
  const vec3 axis = c.top - c.base;
  const vec3 u = glm::normalize(axis);
  return {c, u, glm::normalize(glm::cross(u, vec3(1, 0, 0))), glm::length(axis)};
}
}  // namespace

TEST_CASE(
    "a capped cylinder entered through its cap is hit at the cap, not at the far wall behind it",
    "[exercise][ch07]") {
  // The ray enters the top cap at half the radius (t = 0.6) and leaves through the side,
  // opposite, at 0.7 of the height (t = 1.6). Its near root on the side lies above the top.
  const TiltedCylinder tc = tilted(0.8);
  const vec3 on_cap = tc.cylinder.top + 0.5 * tc.cylinder.radius * tc.across;
  const vec3 on_side = tc.cylinder.base + 0.7 * tc.height * tc.u - tc.cylinder.radius * tc.across;
  const vec3 d = on_side - on_cap;
  const Ray ray{on_cap - 0.6 * d, d};
  const HitResult hit = intersect(ray, tc.cylinder, Interval::in_front());
  const std::string asked = "ray " + test::str(ray.origin) + " + t " + test::str(ray.direction) +
                            ", cylinder " + test::str(tc.cylinder.base) + " to " +
                            test::str(tc.cylinder.top) + " r 0.8, capped\n";
  RT_EXPECT(hit.has_value() && std::abs(hit->t - 0.6) < 1e-12, [&] {
    std::string out = asked + "  expected the top cap at t = 0.6, got " +
                      (hit ? "t = " + test::num(hit->t) : "a miss") + "\n";
    if (hit && std::abs(hit->t - 1.6) < 1e-9)
      return out +
             "hint: you returned the far wall behind the cap: with capped = true test both caps "
             "also when the side "
             "is hit, and keep the nearest hit (narrow the interval to it)";
    if (!hit)
      return out +
             "hint: the side's near root is above the top, so try the far root, and intersect the "
             "caps' planes";
    return out +
           "hint: the nearest of the side's roots and the two caps' hits counts; see "
           "docs/07_more_primitives.md#exercise-the-finite-cylinder";
  });
  if (hit && std::abs(hit->t - 0.6) < 1e-12)
    RT_EXPECT(
        near(hit->normal, tc.u, 1e-12) && hit->front_face && near(hit->point, on_cap, 1e-12), [&] {
          return asked + "  expected the point " + test::str(on_cap) +
                 ", the outward normal +u = " + test::str(tc.u) + ", entering; got " +
                 test::str(hit->point) + ", " + test::str(hit->normal) +
                 (hit->front_face ? ", entering" : ", leaving") +
                 "\nhint: a cap's normal points out of the cylinder: +u at the top, -u at the base";
        });
}

TEST_CASE(
    "a cap is a disc of the cylinder's radius: rays along the axis just inside its rim hit it, "
    "just outside miss",
    "[exercise][ch07]") {
  // Radii 2.5 and 0.6, not 1: a disc test that compares |from_axis|^2 with r instead of r^2
  // is then too small or too large.
  for (const real radius : {2.5, 0.6}) {
    const TiltedCylinder tc = tilted(radius);
    for (const real at : {0.97, 1.03}) {
      const vec3 on_cap_plane = tc.cylinder.top + at * radius * tc.across;
      const Ray ray{on_cap_plane + 1.3 * tc.u,
                    -1.7 * tc.u};  // down along the axis, from above the top
      const HitResult hit = intersect(ray, tc.cylinder, Interval::in_front());
      const bool expected = at < 1;
      const std::string asked = "ray " + test::str(ray.origin) + " + t " +
                                test::str(ray.direction) + " along the axis at " + test::num(at) +
                                " r from it, cylinder r " + test::num(radius) + "\n";
      RT_EXPECT(hit.has_value() == expected, [&] {
        std::string out = asked + "  expected " +
                          (expected ? "the top cap at t = " + test::num(1.3 / 1.7) : "a miss") +
                          ", got " + (hit ? "a hit at t = " + test::num(hit->t) : "a miss") + "\n";
        const real rho_squared = at * at * radius * radius;
        if (hit.has_value() == (rho_squared <= radius))
          return out +
                 "hint: your cap accepts |from_axis|^2 <= r: compare the squared distance with r^2 "
                 "(or the "
                 "distance with r)";
        return out +
               "hint: a cap is the disc of radius r about the axis in the end's plane; see "
               "docs/07_more_primitives.md#exercise-the-finite-cylinder";
      });
      if (hit && expected)
        RT_EXPECT(near(hit->normal, tc.u, 1e-12) && hit->front_face, [&] {
          return asked + "  expected the outward normal +u = " + test::str(tc.u) +
                 ", entering; got " + test::str(hit->normal) +
                 (hit->front_face ? ", entering" : ", leaving") +
                 "\nhint: a cap's normal points out of the cylinder: +u at the top, -u at the base";
        });
    }
  }
}

TEST_CASE("an open tube seen along its axis is not hit, and nothing is NaN", "[exercise][ch07]") {
  INFO(
      "hint: along the axis d_across = 0, so the side's quadratic has a = 0: that is no side hit, "
      "not a division by 0");
  CHECK_FALSE(intersect({{0, 0, 5}, {0, 0, -1}}, k_open_tube, Interval::in_front()));
  CHECK_FALSE(intersect({{0.5, 0, 5}, {0, 0, -1}}, k_open_tube, Interval::in_front()));
}

TEST_CASE("looking into an open tube from above, the ray hits the far wall inside",
          "[exercise][ch07]") {
  // From (-2, 0, 3) toward (1, 0, 1): the near wall x = -1 is met at z = 2.33, above the
  // top; through the open end the ray reaches the far wall x = 1 at z = 1, from inside.
  const Ray ray{{-2, 0, 3}, {3, 0, -2}};
  const HitResult hit = intersect(ray, k_open_tube, Interval::in_front());
  RT_EXPECT(hit.has_value() && std::abs(hit->t - 1) < 1e-14, [&] {
    return std::string(
               "ray (-2, 0, 3) + t (3, 0, -2) into the open tube from (0, 0, 0) to (0, 0, 2), r 1\n"
               "  expected the far wall at t = 1, got ") +
           (hit ? "t = " + test::num(hit->t) : "a miss") +
           "\nhint: when the near root is beyond an end, try the far root: the ray may enter "
           "through the open end";
  });
  if (!hit) return;
  RT_EXPECT(
      near(hit->point, {1, 0, 1}, 1e-14) && near(hit->normal, {1, 0, 0}, 1e-14) && !hit->front_face,
      [&] {
        return "the far wall at (1, 0, 1), seen from inside: expected the normal (1, 0, 0), "
               "leaving; got the point " +
               test::str(hit->point) + ", normal " + test::str(hit->normal) +
               (hit->front_face ? ", entering" : ", leaving") +
               "\nhint: the side's normal points away from the axis also when the ray leaves; "
               "front_face says it leaves";
      });
}

TEST_CASE("a cylinder along x is hit where its own axis says", "[exercise][ch07]") {
  INFO("hint: the axis is top - base, any direction: do not assume it is z");
  const Cylinder along_x{{0, 0, 0}, {4, 0, 0}, 1, true};
  const HitResult side = intersect({{2, 0, 5}, {0, 0, -1}}, along_x, Interval::in_front());
  REQUIRE(side.has_value());
  CHECK(std::abs(side->t - 4) < 1e-14);
  CHECK(near(side->normal, {0, 0, 1}, 1e-14));
  const HitResult cap = intersect({{7, 0.2, 0.1}, {-1, 0, 0}}, along_x, Interval::in_front());
  REQUIRE(cap.has_value());
  CHECK(std::abs(cap->t - 3) < 1e-14);
  CHECK(near(cap->normal, {1, 0, 0}, 1e-14));
  // A tilted one, off the origin: the hit is on its surface.
  const Cylinder tilted{{1, -2, 3}, {2, 0, 5}, 0.5, true};
  const HitResult h =
      intersect({{10, 10, 10}, vec3(1.5, -1, 4) - vec3(10, 10, 10)}, tilted, Interval::in_front());
  REQUIRE(h.has_value());
  CHECK(distance_to_cylinder(h->point, tilted) < 1e-14);
}

TEST_CASE("the normal on the side is perpendicular to the axis", "[exercise][ch07]") {
  const Cylinder tilted{{0, 0, 0}, {1, 1, 2}, 0.7, true};
  Random random(0x07c1);
  int hits = 0;
  for (int i = 0; i < 200; ++i) {
    const vec3 origin = 6.0 * random.unit_vector() + vec3(0.5, 0.5, 1);
    const vec3 aim = vec3(0.5, 0.5, 1) + random.in_cube(0.5);
    const HitResult h = intersect({origin, aim - origin}, tilted, Interval::in_front());
    if (!h) continue;
    ++hits;
    const vec3 u = glm::normalize(tilted.top - tilted.base);
    const real s = glm::dot(h->point - tilted.base, u);
    const bool on_cap =
        std::abs(s) < 1e-12 || std::abs(s - glm::length(tilted.top - tilted.base)) < 1e-12;
    CHECK(std::abs(glm::length(h->normal) - 1) < 1e-14);
    if (!on_cap) {
      INFO(
          "hint: on the side the normal is perpendicular to the axis: (point - base) minus its "
          "part along the axis");
      CHECK(std::abs(glm::dot(h->normal, u)) < 1e-12);
      CHECK(glm::dot(h->normal, h->point - tilted.base - s * u) > 0);  // outward
    }
  }
  CHECK(hits > 50);
}

TEST_CASE("a ray that starts inside the cylinder hits the wall from within", "[exercise][ch07]") {
  const HitResult hit = intersect({{0, 0, 1}, {0, 1, 0}}, k_upright, Interval::in_front());
  REQUIRE(hit.has_value());
  CHECK(std::abs(hit->t - 1) < 1e-14);
  CHECK(near(hit->normal, {0, 1, 0}, 1e-14));
  CHECK_FALSE(hit->front_face);
  const HitResult cap = intersect({{0, 0, 1}, {0, 0, 1}}, k_upright, Interval::in_front());
  REQUIRE(cap.has_value());
  CHECK(std::abs(cap->t - 1) < 1e-14);
  CHECK_FALSE(cap->front_face);
}

TEST_CASE("a ray tangent to the side touches it", "[exercise][ch07]") {
  const HitResult hit = intersect({{1, -5, 1}, {0, 1, 0}}, k_upright, Interval::in_front());
  REQUIRE(hit.has_value());
  CHECK(std::abs(hit->t - 5) < 1e-7);
  CHECK(near(hit->normal, {1, 0, 0}, 1e-7));
}

TEST_CASE("the interval's ends decide which hit counts", "[exercise][ch07]") {
  const Ray ray{{5, 0, 1}, {-1, 0, 0}};  // side at t = 4, far side at t = 6
  CHECK_FALSE(intersect(ray, k_upright, Interval::open(0, 4)));
  const HitResult closed = intersect(ray, k_upright, Interval::closed(0, 4));
  REQUIRE(closed.has_value());
  CHECK(closed->t == 4);
  const HitResult after = intersect(ray, k_upright, Interval::open(4, k_infinity));
  REQUIRE(after.has_value());
  CHECK(std::abs(after->t - 6) < 1e-14);
  CHECK_FALSE(after->front_face);
}

TEST_CASE("rays aimed at a cap's rim never slip through", "[exercise][ch07]") {
  INFO(
      "hint: at the rim the side's axial test and the cap's radial test both round; allow "
      "k_rim_ulps in both");
  Random random(0x07a1);
  for (const Cylinder& c :
       {k_upright, Cylinder{{1e3, -2e3, 5e2}, {1e3 + 3, -2e3 + 1, 5e2 + 7}, 0.3, true},
        Cylinder{{0, 0, 0}, {1e-3, 2e-3, 1e-3}, 1e-4, true}}) {
    const vec3 axis = c.top - c.base;
    const Basis b = orthonormal_basis(glm::normalize(axis));
    int slipped = 0, rays = 0;
    for (int i = 0; i < 4000; ++i) {
      const real angle = random.uniform(0, 2 * k_pi);
      // Away from the origin the aim point itself is rounded (by about epsilon |base|), and a
      // point rounded outward is rightly missed: there it is moved inward by that much.
      const real inset = 4 * k_eps * glm::length(c.base);
      const vec3 end =
          i % 2 ? c.top - inset * glm::normalize(axis) : c.base + inset * glm::normalize(axis);
      const vec3 rim =
          end + (c.radius - inset) * (std::cos(angle) * b.tangent + std::sin(angle) * b.bitangent);
      const real scale = glm::length(axis) + c.radius;
      const vec3 origin = rim + 5 * scale * random.unit_vector();
      const HitResult h = intersect({origin, rim - origin}, c, Interval::in_front());
      ++rays;
      slipped += !h || h->t > 1 + 1e-9;  // it must hit at the rim (t = 1) or before
    }
    INFO(rays << " rays at the rims of a cylinder of radius " << c.radius << " at "
              << rt::test::str(c.base));
    CHECK(slipped == 0);
  }
}

TEST_CASE("degenerate cylinders and rays are a miss, never a NaN", "[exercise][ch07]") {
  const real nan = std::numeric_limits<real>::quiet_NaN();
  const Ray ray{{5, 0, 1}, {-1, 0, 0}};
  for (const Cylinder& c :
       {Cylinder{{0, 0, 0}, {0, 0, 2}, 0, true}, Cylinder{{0, 0, 0}, {0, 0, 2}, -1, true},
        Cylinder{{0, 0, 0}, {0, 0, 2}, nan, true}, Cylinder{{0, 0, 0}, {0, 0, 0}, 1, true},
        Cylinder{{0, 0, 0}, {0, 0, k_infinity}, 1, true},
        Cylinder{{nan, 0, 0}, {0, 0, 2}, 1, true}})
    CHECK_FALSE(intersect(ray, c, Interval::in_front()));
  CHECK_FALSE(intersect({{5, 0, 1}, {0, 0, 0}}, k_upright, Interval::in_front()));
  CHECK_FALSE(intersect({{nan, 0, 1}, {-1, 0, 0}}, k_upright, Interval::in_front()));
  CHECK_FALSE(intersect({{5, 0, 1}, {-k_infinity, 0, 0}}, k_upright, Interval::in_front()));
}

TEST_CASE("seeded: every hit lies on the cylinder within a bound that scales with the magnitudes",
          "[exercise][ch07]") {
  Random random(0x07b0);
  int hits = 0;
  for (int i = 0; i < 3000; ++i) {
    const real scale = std::pow(10.0, random.uniform(-3, 3));
    const vec3 base = std::pow(10.0, random.uniform(0, 4)) * random.unit_vector();
    const Cylinder c{base, base + scale * random.unit_vector() * random.uniform(0.2, 3),
                     scale * random.uniform(0.1, 1), i % 3 != 0};
    const vec3 centre = (c.base + c.top) / 2.0;
    const vec3 origin = centre + 4 * scale * random.unit_vector();
    const vec3 aim = centre + scale * random.in_cube(1);
    const HitResult h = intersect({origin, aim - origin}, c, Interval::in_front());
    if (!h) continue;
    ++hits;
    REQUIRE(std::isfinite(h->t));
    const real bound = 64 * k_eps * (glm::length(base) + glm::length(origin - base) + scale);
    INFO("case " << i << ": distance " << distance_to_cylinder(h->point, c) << ", bound " << bound);
    CHECK(distance_to_cylinder(h->point, c) <= bound);
  }
  CHECK(hits > 1000);
}

namespace {

// The distance between the ray's line and the cylinder's axis, and where along the axis they
// come closest, in long double (64-bit mantissa) from the inputs as given: a reference with
// eleven more bits than the solution has.
struct Approach {
  long double distance, along;
};
Approach closest_to_axis(const Ray& ray, const Cylinder& c) {
  using ld = long double;
  const ld a[3] = {ld(c.top.x) - c.base.x, ld(c.top.y) - c.base.y, ld(c.top.z) - c.base.z};
  const ld d[3] = {ray.direction.x, ray.direction.y, ray.direction.z};
  const ld f[3] = {ld(ray.origin.x) - c.base.x, ld(ray.origin.y) - c.base.y,
                   ld(ray.origin.z) - c.base.z};
  const ld n[3] = {d[1] * a[2] - d[2] * a[1], d[2] * a[0] - d[0] * a[2], d[0] * a[1] - d[1] * a[0]};
  const auto dot = [](const ld* x, const ld* y) { return x[0] * y[0] + x[1] * y[1] + x[2] * y[2]; };
  const ld nn = dot(n, n), aa = dot(a, a), ad = dot(a, d), dd = dot(d, d), fa = dot(f, a),
           fd = dot(f, d);
  // The point of the axis nearest the line: base + s a with s from the 2 x 2 normal equations.
  const ld s = (fa * dd - fd * ad) / (aa * dd - ad * ad);
  return {std::fabs(dot(f, n)) / std::sqrt(nn), s * std::sqrt(aa)};
}

}  // namespace

TEST_CASE("a thin tube far from the origin: lines that pass inside it hit, lines beside it miss",
          "[exercise][ch07]") {
  Random random(0x07b1);
  int checked = 0;
  for (int i = 0; i < 2000; ++i) {
    const real r = 1e-7, height = random.uniform(0.01, 1);
    const vec3 u = random.unit_vector(), base = 1e8 * random.unit_vector();
    const Cylinder c{base, base + height * u, r, true};
    const Basis across = orthonormal_basis(u);
    // A line through a point at about rho r from the axis, perpendicular to that offset, so
    // that the point is where it comes closest (the reference below decides, not this aim).
    const real rho = random.uniform(0, 2), angle = random.uniform(0.2, 1.5707963267948966);
    const vec3 closest = base + random.uniform(0.2, 0.8) * height * u + rho * r * across.tangent;
    const vec3 direction = std::cos(angle) * u + std::sin(angle) * across.bitangent;
    const Ray ray{closest - 1e-3 * direction, direction};
    const Approach exact = closest_to_axis(ray, c);
    if (std::fabs(exact.distance / r - 1) < 0.02L || exact.along < 0.05L * height ||
        exact.along > 0.95L * height)
      continue;  // too close to call, or near an end: not this test's question
    ++checked;
    const bool inside = exact.distance < r;
    INFO("case " << i << ": the line passes at " << double(exact.distance / r)
                 << " r from the axis");
    INFO(
        "hint: solve the circle about 0 with origin f_across: base + f_across rounds f_across to "
        "the spacing of the "
        "base's coordinates (1.5e-8 at 1e8)");
    CHECK(intersect(ray, c, Interval::in_front()).has_value() == inside);
  }
  CHECK(checked > 1500);
}

TEST_CASE(
    "a cylinder a billion times longer than wide, seen from afar, has side normals perpendicular "
    "to its axis",
    "[exercise][ch07]") {
  Random random(0x07b2);
  int side_hits = 0;
  for (int i = 0; i < 500; ++i) {
    const vec3 u = random.unit_vector(), base = random.in_cube(1);
    const real r = 1e-3, height = 1e6;
    const Cylinder c{base, base + height * u, r, false};
    const Basis across = orthonormal_basis(u);
    const vec3 aim = base + random.uniform(0.1, 0.9) * height * u +
                     random.uniform(-0.9, 0.9) * r * across.tangent;
    const vec3 origin = aim + 1e3 * glm::normalize(random.uniform(-1, 1) * u + across.bitangent);
    const HitResult h = intersect({origin, aim - origin}, c, Interval::in_front());
    REQUIRE(h.has_value());
    ++side_hits;
    INFO("case " << i << ": n.u = " << glm::dot(h->normal, u));
    INFO(
        "hint: take what rounding left along the axis out of the normal: n - (n.u) u, then "
        "normalize");
    CHECK(std::abs(glm::dot(h->normal, u)) <= 4 * k_eps);
    CHECK(std::abs(glm::length(h->normal) - 1) <= 4 * k_eps);
  }
  CHECK(side_hits == 500);
}

// --- The whole range of double ---------------------------------------------------------------
// The contract allows any size and any direction length (cylinder.h): the same scenes as at
// unit size, scaled by powers of two (exactly), must give the same answers scaled: t by
// 2^(m - k) for the scene scaled by 2^m and the direction by 2^k.

namespace {

// The page's cylinder without scaling: the model of the mistakes this test looks for. The
// height |top - base| and r^2 underflow below 1e-154 (1e-308 squared), and chapter 02's sphere
// refuses a projected ray whose coordinates sum to more than k_max_coordinate.
HitResult unscaled_model(const Ray& ray, const Cylinder& c) {
  const vec3 axis = c.top - c.base;
  const real height = glm::length(axis), r = c.radius;
  const vec3 u = axis / height;
  const vec3 f = ray.origin - c.base;
  const real f_along = glm::dot(f, u), d_along = glm::dot(ray.direction, u);
  const Ray across{f - f_along * u, ray.direction - d_along * u};
  const auto on_side = [&](real t) {
    return f_along + t * d_along >= 0 && f_along + t * d_along <= height;
  };
  HitResult best;
  if (const HitResult near = intersect(across, Sphere{vec3(0), r}, Interval::in_front())) {
    if (on_side(near->t))
      best = near;
    else if (const HitResult far =
                 intersect(across, Sphere{vec3(0), r}, Interval::open(near->t, k_infinity)))
      if (on_side(far->t)) best = far;
  }
  if (c.capped)
    for (const auto& [centre, outward] : {std::pair{c.base, -u}, std::pair{c.top, u}})
      if (const HitResult h =
              intersect(ray, plane_through(centre, outward), Interval::in_front())) {
        const vec3 from_axis = across.origin + h->t * across.direction;
        if (glm::dot(from_axis, from_axis) <= r * r && (!best || h->t < best->t)) best = h;
      }
  return best;
}

// Unit-sized, tilted cylinders, capped and open, and rays at each: from outside aimed at a
// point of the axis (they hit), aimed anywhere near (some miss), and from a point inside.
std::vector<rt::test::UnitCase<Cylinder>> unit_sized_cylinders(Random& rng) {
  std::vector<rt::test::UnitCase<Cylinder>> cases;
  for (int i = 0; i < 40; ++i) {
    Cylinder c{rng.in_cube(1), {}, rng.uniform(0.3, 1), i % 2 == 0};
    c.top = c.base + rng.uniform(0.6, 1.8) * rng.unit_vector();
    const vec3 inside = c.base + rng.uniform(0.1, 0.9) * (c.top - c.base);
    const vec3 centre = (c.base + c.top) / real(2);
    for (const vec3& aim : {inside, centre + rng.in_cube(1.5)}) {
      const vec3 origin = centre + rng.uniform(2.5, 5) * rng.unit_vector();
      cases.push_back({c, {origin, rng.uniform(0.3, 3) * glm::normalize(aim - origin)}});
    }
    cases.push_back({c, {inside, rng.uniform(0.3, 3) * rng.unit_vector()}});
  }
  return cases;
}

}  // namespace

TEST_CASE(
    "a cylinder 1e144 large or 1e-271 small, along a direction up to 1e149 long or 1e-301 short, "
    "is hit as at unit size",
    "[exercise][ch07]") {
  using namespace rt::test;
  Random rng(0x07a13);
  const std::vector<UnitCase<Cylinder>> unit = unit_sized_cylinders(rng);
  int hits = 0;
  for (const auto& c : unit) hits += intersect(c.ray, c.shape, Interval::in_front()).has_value();
  CHECK(hits > int(unit.size()) / 2);
  CHECK(hits < int(unit.size()));
  std::vector<int> scenes = k_scene_exponents;
  scenes.insert(scenes.end(), k_tiny_scene_exponents.begin(), k_tiny_scene_exponents.end());
  std::vector<int> directions = k_direction_exponents;
  directions.push_back(k_longest_direction_exponent);
  const auto intersect_cylinder = [](const Ray& ray, const Cylinder& c) {
    return intersect(ray, c, Interval::in_front());
  };
  const auto scale = [](const Cylinder& c, int m) {
    return Cylinder{scale_by_power_of_two(c.base, m), scale_by_power_of_two(c.top, m),
                    std::ldexp(c.radius, m), c.capped};
  };
  const auto describe = [](const Cylinder& c) {
    return std::string(c.capped ? "capped" : "open") + " cylinder " + str(c.base) + " to " +
           str(c.top) + " r " + num(c.radius);
  };
  const auto hint = [](const ScaledRun<Cylinder>& run) {
    const HitResult model = unscaled_model(run.ray, run.shape);
    const bool same_as_model =
        model.has_value() == run.got.has_value() &&
        (!model || std::abs(model->t - run.got->t) <= 1e-9 * std::abs(run.got->t));
    if (!same_as_model)
      return std::string(
          "hint: at unit size this case passes; something in your computation depends on the "
          "scale. See "
          "docs/07_more_primitives.md#the-whole-range-of-double");
    const real size =
        std::min(largest_coordinate(run.shape.top - run.shape.base), run.shape.radius);
    std::string why =
        size < 1e-150 ? "|top - base|^2 and r^2 are subnormal or 0 at this size (the square of a "
                        "length below "
                        "1.5e-154 is below the smallest normal double, 2.2e-308): take the unit "
                        "axis with unit_vector_of (rt/basis.h) and the "
                        "height as dot(axis, u), and test the cap's radius in units of 2^ilogb(r)"
                      : "the projected ray's coordinates sum to more than k_max_coordinate, which "
                        "chapter 02's "
                        "sphere refuses: scale f_across, d_across and r by one power of two before "
                        "calling it "
                        "(std::ilogb, std::ldexp: exact, and t stays as it is)";
    return "hint: your answer is what the page's cylinder gives unscaled: " + why +
           "; see docs/07_more_primitives.md#the-whole-range-of-double";
  };
  Failures failures("the same cylinder at another scale gives the same hit, scaled");
  check_every_scale(failures, unit, scenes, directions, intersect_cylinder, scale, describe, hint);
  INFO(failures.report());
  CHECK(failures.none());
}
