// Chapter 07: the cone, the torus and the quartic beneath it (framework code: these pass in
// the student build too), and the new kinds of object in scene files.
#include <cmath>
#include <limits>
#include <string>

#include "06_minimal_tracer/tracer/scene.h"
#include "07_more_primitives/cone.h"
#include "07_more_primitives/more_primitives.h"
#include "07_more_primitives/primitive_cases.h"
#include "07_more_primitives/quadric.h"
#include "07_more_primitives/quartic.h"
#include "07_more_primitives/torus.h"
#include "ch07/every_scale.h"
#include "rt/basis.h"
#include "rt/error.h"
#include "support/rt_test.h"

using namespace rt;
using rt::test::check_every_scale;
using rt::test::Failures;
using rt::test::k_direction_exponents;
using rt::test::k_every_scale_t_tolerance;
using rt::test::k_longest_direction_exponent;
using rt::test::k_scene_exponents;
using rt::test::k_tiny_scene_exponents;
using rt::test::num;
using rt::test::ScaledRun;
using rt::test::str;
using rt::test::UnitCase;

namespace {

constexpr real k_eps = std::numeric_limits<real>::epsilon();
const real k_nan = std::numeric_limits<real>::quiet_NaN();

// --- Tolerances ------------------------------------------------------------------------------
// The bracketing solver refines a simple root to the last bits: within 4 ulps of its size.
constexpr real k_root_tolerance = 4 * k_eps;
// sqrt(2), in [1, 2) where an ulp is eps, from the quadratic: within 2 ulps.
constexpr real k_quadratic_root_tolerance = 2 * k_eps;
// A double root is known to about half the digits (sqrt(eps), 1.5e-8), with room.
constexpr real k_double_root_tolerance = 1e-7;
// Ferrari's closed form cancels a few digits even where the roots are well apart.
constexpr real k_ferrari_tolerance = 1e-12;
// Hand-made unit-size cases: t, the point and the normal to a few ulps (2.2e-16) of them.
constexpr real k_exact_tolerance = 1e-14;
// The same where t takes more roundings to reach (not a short binary number, 6.6 or 2.96, or
// the rim of an open end): some ulps more.
constexpr real k_rounded_tolerance = 1e-13;
// A grazing t is a double root, known to about half the digits, with room; the point still
// lies on the surface to a few ulps.
constexpr real k_graze_t_tolerance = 1e-6;
constexpr real k_graze_surface_tolerance = 1e-12;
// The careful torus's hits lie within this many tube radii of the surface on every hard case:
// far above its rounding, far below the closed form's misses.
constexpr real k_careful_distance = 1e-11;
// A hit lies on the surface within 64 ulps of the sizes around it (centre, eye, the shape),
// 256 for the quadrics, whose coefficients carry the roundings of their construction.
constexpr real k_surface_ulps = 64;
constexpr real k_quadric_surface_ulps = 256;
// A normalized normal has length 1 to a few ulps, with room.
constexpr real k_unit_normal_tolerance = 1e-14;
// Scaled by powers of 10 (not exact), the torus and the ray round: t and the normal are those
// at unit size to 16 ulps.
constexpr real k_scaled_ulps = 16;
// A scale / length ratio outside these leaves t outside the normal doubles, with room.
constexpr real k_smallest_t_ratio = 1e-290, k_largest_t_ratio = 1e290;
// Lines within 5% of r of the tube's surface are too close to call in double.
constexpr real k_too_close_to_call = 0.05;
// The thinnest tube (r = 1e-6 R): the point's rounding at the scale of R is a larger share of
// r, so its hits lie within this share of r of the surface.
constexpr real k_thin_surface_share = 1e-3;

bool near(const vec3& a, const vec3& b, real tolerance) { return glm::length(a - b) <= tolerance; }

// (x - a)(x - b)(x - c)(x - d) expanded.
Quartic with_roots(real a, real b, real c, real d) {
  return {a * b * c * d, -(a * b * c + a * b * d + a * c * d + b * c * d),
          a * b + a * c + a * d + b * c + b * d + c * d, -(a + b + c + d), 1};
}

const Torus k_ring{{0, 0, 0}, {0, 0, 1}, 1, 0.25};

}  // namespace

// --- The quartic -------------------------------------------------------------------------------

TEST_CASE("the bracketing solver finds four separate roots to the last bits", "[ch07]") {
  const PolynomialRoots r = polynomial_roots_in(with_roots(-2, 0.5, 1, 3), -10, 10);
  REQUIRE(r.count == 4);
  CHECK(std::abs(r.roots[0] + 2) <= k_root_tolerance * 2);
  CHECK(std::abs(r.roots[1] - 0.5) <= k_root_tolerance);
  CHECK(std::abs(r.roots[2] - 1) <= k_root_tolerance);
  CHECK(std::abs(r.roots[3] - 3) <= k_root_tolerance * 3);
}

TEST_CASE("a double root (a grazing ray) is reported once", "[ch07]") {
  const PolynomialRoots r = polynomial_roots_in(with_roots(-1, 2, 2, 5), -10, 10);
  REQUIRE(r.count == 3);
  CHECK(std::abs(r.roots[1] - 2) <
        k_double_root_tolerance);  // a double root is known to about half the digits
}

TEST_CASE("only the roots inside [lo, hi] are reported, lower degrees and bad input work",
          "[ch07]") {
  CHECK(polynomial_roots_in(with_roots(-2, 0.5, 1, 3), 0, 2).count == 2);
  CHECK(polynomial_roots_in(with_roots(-2, 0.5, 1, 3), 4, 5).count == 0);
  const PolynomialRoots quadratic = polynomial_roots_in({-2, 0, 1, 0, 0}, -5, 5);  // x^2 - 2
  REQUIRE(quadratic.count == 2);
  CHECK(std::abs(quadratic.roots[1] - std::sqrt(2.0)) <= k_quadratic_root_tolerance);
  CHECK(polynomial_roots_in({1, 0, 1, 0, 0}, -5, 5).count == 0);  // x^2 + 1
  CHECK(polynomial_roots_in({3, 0, 0, 0, 0}, -5, 5).count == 0);
  CHECK(polynomial_roots_in({0, 0, 0, 0, 0}, -5, 5).count == 0);
  CHECK(polynomial_roots_in({k_nan, 1, 0, 0, 1}, -5, 5).count == 0);
  CHECK(polynomial_roots_in(with_roots(-2, 0.5, 1, 3), 5, -5).count == 0);
}

TEST_CASE("Ferrari's closed form agrees where the roots are well apart", "[ch07]") {
  const PolynomialRoots r = quartic_roots_ferrari(with_roots(-2, 0.5, 1, 3));
  REQUIRE(r.count == 4);
  CHECK(std::abs(r.roots[0] + 2) < k_ferrari_tolerance);
  CHECK(std::abs(r.roots[3] - 3) < k_ferrari_tolerance);
}

// --- The torus ---------------------------------------------------------------------------------

TEST_CASE("a ray straight down the middle of the tube hits its top at R", "[ch07]") {
  const HitResult hit = intersect({{1, 0, 5}, {0, 0, -1}}, k_ring, Interval::in_front());
  REQUIRE(hit.has_value());
  CHECK(std::abs(hit->t - 4.75) < k_exact_tolerance);
  CHECK(near(hit->normal, {0, 0, 1}, k_exact_tolerance));
  CHECK(hit->front_face);
}

TEST_CASE("a ray through the torus's hole along its axis misses it", "[ch07]") {
  CHECK_FALSE(intersect({{0, 0, 5}, {0, 0, -1}}, k_ring, Interval::in_front()));
  CHECK_FALSE(intersect({{0, 0, -1e6}, {0, 0, 1}}, k_ring, Interval::in_front()));
}

TEST_CASE("a ray in the torus's plane hits the outside first, and from the hole the inside wall",
          "[ch07]") {
  const HitResult outside = intersect({{5, 0, 0}, {-1, 0, 0}}, k_ring, Interval::in_front());
  REQUIRE(outside.has_value());
  CHECK(std::abs(outside->t - 3.75) < k_exact_tolerance);
  CHECK(near(outside->normal, {1, 0, 0}, k_exact_tolerance));
  const HitResult from_hole = intersect({{0, 0, 0}, {0, 1, 0}}, k_ring, Interval::in_front());
  REQUIRE(from_hole.has_value());
  CHECK(std::abs(from_hole->t - 0.75) < k_exact_tolerance);
  CHECK(near(from_hole->normal, {0, -1, 0},
             k_exact_tolerance));  // outward from the tube, into the hole
  CHECK(from_hole->front_face);
}

TEST_CASE("a ray that starts inside the tube hits its wall from within", "[ch07]") {
  const HitResult hit = intersect({{1, 0, 0}, {0, 0, 1}}, k_ring, Interval::in_front());
  REQUIRE(hit.has_value());
  CHECK(std::abs(hit->t - 0.25) < k_exact_tolerance);
  CHECK(near(hit->normal, {0, 0, 1}, k_exact_tolerance));
  CHECK_FALSE(hit->front_face);
}

TEST_CASE("grazing the top of the tube touches it; a hair above misses, a hair below hits",
          "[ch07]") {
  const HitResult graze = intersect({{-5, 0, 0.25}, {1, 0, 0}}, k_ring, Interval::in_front());
  REQUIRE(graze.has_value());
  CHECK(std::abs(graze->t - 4) < k_graze_t_tolerance);
  CHECK(std::abs(distance_to_surface(graze->point, k_ring)) < k_graze_surface_tolerance);
  CHECK_FALSE(intersect({{-5, 0, 0.25 + 1e-6}, {1, 0, 0}}, k_ring, Interval::in_front()));
  const HitResult below =
      intersect({{-5, 0, 0.25 - 1e-6}, {1, 0, 0}}, k_ring, Interval::in_front());
  REQUIRE(below.has_value());
  CHECK(std::abs(distance_to_surface(below->point, k_ring)) < k_exact_tolerance);
}

TEST_CASE("the careful torus hits every aimed ray, thin or edge-on from far, on the surface",
          "[ch07]") {
  for (const TorusCase& c : torus_cases()) {
    const TorusScore s = score(c, intersect, 300, 0x07d1);
    INFO(c.name << ": " << s.wrong << " of " << s.rays << " wrong, largest distance "
                << s.max_distance << " r");
    CHECK(s.wrong == 0);
    CHECK(s.max_distance < k_careful_distance);
  }
}

TEST_CASE("the closed form loses the torus edge-on from far away: the case is really hard",
          "[ch07]") {
  const TorusCase far = torus_cases()[4];  // edge-on from distance 1e4
  REQUIRE(far.name.find("1e4") != std::string::npos);
  const TorusScore closed = score(far, intersect_closed_form, 300, 0x07d1);
  INFO(closed.wrong << " of " << closed.rays << " wrong");
  CHECK(closed.wrong > 30);
}

TEST_CASE(
    "seeded: every torus hit lies on the surface within a bound that scales with the magnitudes",
    "[ch07]") {
  Random random(0x07e0);
  int hits = 0;
  for (int i = 0; i < 2000; ++i) {
    const real R = std::pow(10.0, random.uniform(-2, 2));
    const real r = R * std::pow(10.0, random.uniform(-3, std::log10(0.9)));
    const Torus torus{std::pow(10.0, random.uniform(0, 3)) * random.unit_vector(),
                      random.unit_vector(), R, r};
    const vec3 origin =
        torus.centre + R * std::pow(10.0, random.uniform(0.5, 3)) * random.unit_vector();
    const vec3 aim = torus.centre + R * random.in_cube(1.2);
    const HitResult h = intersect({origin, aim - origin}, torus, Interval::in_front());
    if (!h) continue;
    ++hits;
    REQUIRE(std::isfinite(h->t));
    REQUIRE(h->t > 0);
    const real bound = k_surface_ulps * k_eps * (glm::length(torus.centre) + R) +
                       k_surface_ulps * k_eps * glm::length(origin - torus.centre);
    INFO("case " << i << ": R " << R << ", r " << r << ", distance "
                 << distance_to_surface(h->point, torus) << ", bound " << bound);
    CHECK(std::abs(distance_to_surface(h->point, torus)) <= bound);
    CHECK(std::abs(glm::length(h->normal) - 1) < k_unit_normal_tolerance);
  }
  CHECK(hits > 200);
}

TEST_CASE("degenerate tori and rays are a miss, never a NaN", "[ch07]") {
  const Ray ray{{5, 0, 0}, {-1, 0, 0}};
  for (const Torus& t :
       {Torus{{0, 0, 0}, {0, 0, 1}, 1, 1}, Torus{{0, 0, 0}, {0, 0, 1}, 1, 2},
        Torus{{0, 0, 0}, {0, 0, 1}, 0, 0.1}, Torus{{0, 0, 0}, {0, 0, 1}, 1, -0.1},
        Torus{{0, 0, 0}, {0, 0, 0}, 1, 0.25}, Torus{{k_nan, 0, 0}, {0, 0, 1}, 1, 0.25},
        Torus{{0, 0, 0}, {0, 0, 1}, k_infinity, 0.25}})
    CHECK_FALSE(intersect(ray, t, Interval::in_front()));
  CHECK_FALSE(intersect({{5, 0, 0}, {0, 0, 0}}, k_ring, Interval::in_front()));
  CHECK_FALSE(intersect({{k_nan, 0, 0}, {-1, 0, 0}}, k_ring, Interval::in_front()));
  CHECK_FALSE(intersect({{5, 0, 0}, {-k_infinity, 0, 0}}, k_ring, Interval::in_front()));
}

// --- The cone ----------------------------------------------------------------------------------

// The cone's cap is chapter 03's plane (your rt::intersect(ray, plane)), so the tests that
// reach it are exercise tests: in the student build they wait for chapter 03.
const Cone k_cone{{0, 0, 2}, {0, 0, 0}, 1, true};  // apex at z = 2, base disc of radius 1 at z = 0

TEST_CASE("a ray at the cone's side hits it where the radius has shrunk linearly",
          "[exercise][ch07]") {
  const HitResult hit = intersect({{5, 0, 1}, {-1, 0, 0}}, k_cone, Interval::in_front());
  REQUIRE(hit.has_value());
  CHECK(std::abs(hit->t - 4.5) < k_exact_tolerance);
  CHECK(near(hit->normal, glm::normalize(vec3(2, 0, 1)), k_exact_tolerance));
  CHECK(hit->front_face);
}

TEST_CASE(
    "a ray up the cone's axis hits the base disc; the mirrored nappe above the apex is no part",
    "[exercise][ch07]") {
  const HitResult up = intersect({{0.2, 0, -5}, {0, 0, 1}}, k_cone, Interval::in_front());
  REQUIRE(up.has_value());
  CHECK(std::abs(up->t - 5) < k_exact_tolerance);
  CHECK(near(up->normal, {0, 0, -1}, k_exact_tolerance));
  CHECK_FALSE(intersect({{5, 0, 3}, {-1, 0, 0}}, k_cone, Interval::in_front()));
  Cone open = k_cone;
  open.capped = false;
  const HitResult inside = intersect({{0.2, 0, -5}, {0, 0, 1}}, open, Interval::in_front());
  REQUIRE(inside.has_value());
  CHECK_FALSE(inside->front_face);
  CHECK(std::abs(inside->t - 6.6) < k_rounded_tolerance);  // radius 0.2 at height 1.6
}

TEST_CASE("a ray parallel to a line of the cone meets it once", "[exercise][ch07]") {
  const vec3 d = glm::normalize(vec3(1, 0, -2));
  const HitResult hit = intersect({{-1, 0, 2}, d}, k_cone, Interval::in_front());
  REQUIRE(hit.has_value());
  CHECK(std::abs(hit->t - std::sqrt(5.0) / 2) < k_exact_tolerance);
  CHECK(near(hit->point, {-0.5, 0, 1}, k_exact_tolerance));
}

TEST_CASE("degenerate cones and rays are a miss, never a NaN", "[ch07]") {
  const Ray ray{{5, 0, 1}, {-1, 0, 0}};
  for (const Cone& c :
       {Cone{{0, 0, 2}, {0, 0, 0}, 0, true}, Cone{{0, 0, 0}, {0, 0, 0}, 1, true},
        Cone{{0, 0, k_nan}, {0, 0, 0}, 1, true}, Cone{{0, 0, 2}, {0, 0, 0}, k_infinity, true}})
    CHECK_FALSE(intersect(ray, c, Interval::in_front()));
  CHECK_FALSE(intersect({{5, 0, 1}, {0, 0, 0}}, k_cone, Interval::in_front()));
}

// --- Scene files -------------------------------------------------------------------------------

namespace {

std::string scene_with(const std::string& object) {
  return R"({ "camera": { "eye": [0, 0, 5], "look_at": [0, 0, 0], "up": [0, 1, 0], "fov": 40, "width": 8, "height": 8 },
  "materials": { "m": { "colour": [1, 1, 1], "kd": 1 } }, "objects": [ )" +
         object + " ] }";
}

std::string error_of(const std::string& object) {
  try {
    parse_json_scene(scene_with(object), "more.json", more_primitive_kinds());
  } catch (const invalid_input& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST_CASE("scene files hold cylinders, cones and tori", "[ch07]") {
  const Scene scene = parse_json_scene(
      scene_with(
          R"({ "cylinder": { "base": [0, 0, 0], "top": [0, 1, 0], "radius": 0.5, "capped": false }, "material": "m" },
                    { "cone": { "apex": [0, 1, 0], "base": [0, 0, 0], "radius": 0.5 }, "material": "m" },
                    { "torus": { "centre": [0, 0, 0], "axis": [0, 1, 0], "major_radius": 1, "minor_radius": 0.2 }, "material": "m" })"),
      "more.json", more_primitive_kinds());
  REQUIRE(scene.count<ShapeHandle>() == 3);
  // The torus in the scene is the torus of the file: hit down the middle of its tube.
  CHECK(std::get<ShapeHandle>(scene.objects[2].shape)
            ->intersect({{1, 5, 0}, {0, -1, 0}}, Interval::in_front())
            .has_value());
  CHECK_FALSE(std::get<ShapeHandle>(scene.objects[2].shape)
                  ->intersect({{0, 5, 0}, {0, -1, 0}}, Interval::in_front())
                  .has_value());
  // Without chapter 07's kinds the same file is refused by name.
  CHECK_THROWS_WITH(
      parse_json_scene(scene_with(R"({ "torus": { "centre": [0, 0, 0] }, "material": "m" })"),
                       "more.json"),
      rt::test::contains("expected exactly one of sphere, plane, triangle or mesh"));
}

TEST_CASE(
    "a bad cylinder, cone, torus, paraboloid or hyperboloid gets one line naming where and what "
    "was expected",
    "[ch07]") {
  const std::pair<const char*, const char*> cases[] = {
      {R"({ "cylinder": { "base": [0, 0, 0], "top": [0, 0, 0], "radius": 1 }, "material": "m" })",
       "more.json: objects[0].cylinder: base and top are the same point; expected a cylinder with "
       "a height"},
      {R"({ "cylinder": { "base": [0, 0, 0], "top": [0, 1, 0], "radius": -1 }, "material": "m" })",
       "more.json: objects[0].cylinder.radius: -1 is out of range; expected a length > 0"},
      {R"({ "cylinder": { "base": [0, 0, 0], "top": [0, 1, 0], "radius": 1, "capped": "yes" }, "material": "m" })",
       "more.json: objects[0].cylinder.capped: expected true or false, found a string"},
      {R"({ "cylinder": { "base": [0, 0, 0], "top": [0, 1, 0], "radius": 1, "cap": true }, "material": "m" })",
       "more.json: objects[0].cylinder: unknown key 'cap'; expected base, top, radius or capped"},
      {R"({ "cylinder": { "base": [0, 0, 0], "top": [0, 0, 1e-200], "radius": 1 }, "material": "m" })",
       "more.json: objects[0].cylinder: base and top are too close (1e-200 apart); expected a "
       "cylinder with a height of at least 1e-150"},
      {R"({ "torus": { "centre": [0, 0, 0], "axis": [0, 0, 1e-200], "major_radius": 1, "minor_radius": 0.5 }, "material": "m" })",
       "more.json: objects[0].torus.axis: is too short (largest component 1e-200); expected an "
       "axis direction at least 1e-150 long"},
      {R"({ "cone": { "apex": [0, 1, 0], "base": [0, 1, 0], "radius": 1 }, "material": "m" })",
       "more.json: objects[0].cone: apex and base are the same point; expected a cone with a "
       "height"},
      {R"({ "torus": { "centre": [0, 0, 0], "axis": [0, 0, 1], "major_radius": 1, "minor_radius": 1 }, "material": "m" })",
       "more.json: objects[0].torus.minor_radius: is not below major_radius; expected a ring with "
       "a hole (minor_radius < major_radius)"},
      {R"({ "torus": { "centre": [0, 0, 0], "axis": [0, 0, 0], "major_radius": 1, "minor_radius": 0.5 }, "material": "m" })",
       "more.json: objects[0].torus.axis: has length 0; expected an axis direction"},
      {R"({ "torus": { "centre": [0, 0, 0], "axis": [0, 0, 1], "major_radius": 0, "minor_radius": 0.5 }, "material": "m" })",
       "more.json: objects[0].torus.major_radius: 0 is out of range; expected a length > 0"},
      {R"({ "torus": { "centre": [0, 0, 0], "axis": [0, 0, 1], "major_radius": 1 }, "material": "m" })",
       "more.json: objects[0].torus: 'minor_radius' is missing"},
      {R"({ "torus": { "centre": [0, 0, 0], "axis": [0, 0, 1], "major_radius": 1, "minor_radius": 0.5 }, "cone": {}, "material": "m" })",
       "more.json: objects[0]: expected exactly one of sphere, plane, triangle, mesh, cone, "
       "cylinder, hyperboloid, paraboloid or torus"},
      {R"({ "paraboloid": { "vertex": [0, 0, 0], "top": [0, 0, 0], "radius": 1 }, "material": "m" })",
       "more.json: objects[0].paraboloid: vertex and top are the same point; expected a paraboloid "
       "with a height"},
      {R"({ "hyperboloid": { "centre": [0, 0, 0], "end": [0, 0, 1], "waist_radius": 1, "end_radius": 0.5 }, "material": "m" })",
       "more.json: objects[0].hyperboloid.end_radius: is not above waist_radius; expected the ends "
       "wider than the waist"},
  };
  for (const auto& [object, expected] : cases) {
    INFO(object);
    CHECK(error_of(object) == expected);
  }
}

TEST_CASE("seeded: every cone hit lies on the cone within a bound that scales with the magnitudes",
          "[exercise][ch07]") {
  Random random(0x07f0);
  int hits = 0;
  for (int i = 0; i < 2000; ++i) {
    const real scale = std::pow(10.0, random.uniform(-3, 3));
    const vec3 base = std::pow(10.0, random.uniform(0, 4)) * random.unit_vector();
    const Cone cone{base + scale * random.uniform(0.5, 2) * random.unit_vector(), base,
                    scale * random.uniform(0.2, 1), i % 2 == 0};
    const vec3 origin = base + 5 * scale * random.unit_vector();
    const HitResult h =
        intersect({origin, base + scale * random.in_cube(1) - origin}, cone, Interval::in_front());
    if (!h) continue;
    ++hits;
    REQUIRE(std::isfinite(h->t));
    // Distance to the surface: to the side's line through the apex, or to the base disc's plane.
    const vec3 axis = cone.base - cone.apex;
    const real height = glm::length(axis);
    const vec3 u = axis / height;
    const real s = glm::dot(h->point - cone.apex, u),
               rho = glm::length(h->point - cone.apex - s * u);
    const real k = cone.radius / height;
    const real to_side = std::abs(rho - k * s) / std::sqrt(1 + k * k),
               to_cap = std::abs(s - height);
    const real bound =
        k_surface_ulps * k_eps * (glm::length(base) + glm::length(origin - base) + scale);
    INFO("case " << i << ": side " << to_side << ", cap " << to_cap << ", bound " << bound);
    CHECK(std::min(to_side, cone.capped ? to_cap : k_infinity) <= bound);
  }
  CHECK(hits > 500);
}

// --- Paraboloid and hyperboloid (with caps they reach chapter 03's planes: exercise tests) ----

TEST_CASE("a ray across a paraboloid hits it where rho^2 grows with the height",
          "[exercise][ch07]") {
  const Quadric bowl = paraboloid({0, 0, 0}, {0, 0, 1}, 1, true);  // rho^2 = z
  const HitResult side = intersect({{5, 0, 0.25}, {-1, 0, 0}}, bowl, Interval::in_front());
  REQUIRE(side.has_value());
  CHECK(std::abs(side->t - 4.5) < k_exact_tolerance);
  CHECK(near(side->normal, glm::normalize(vec3(1, 0, -1)), k_exact_tolerance));
  CHECK(side->front_face);
  const HitResult lid = intersect({{0.2, 0, 3}, {0, 0, -1}}, bowl, Interval::in_front());
  REQUIRE(lid.has_value());
  CHECK(std::abs(lid->t - 2) < k_exact_tolerance);
  CHECK(near(lid->normal, {0, 0, 1}, k_exact_tolerance));
  // Open, the same ray goes in and meets the bowl from inside, at rho^2 = 0.04 = z.
  const HitResult inside = intersect(
      {{0.2, 0, 3}, {0, 0, -1}}, paraboloid({0, 0, 0}, {0, 0, 1}, 1, false), Interval::in_front());
  REQUIRE(inside.has_value());
  CHECK(std::abs(inside->t - 2.96) < k_rounded_tolerance);
  CHECK_FALSE(inside->front_face);
}

TEST_CASE("a ray down a paraboloid's axis meets its vertex, parallel to the axis (A = 0)",
          "[ch07]") {
  const HitResult hit = intersect({{0, 0, 3}, {0, 0, -1}},
                                  paraboloid({0, 0, 0}, {0, 0, 1}, 1, false), Interval::in_front());
  REQUIRE(hit.has_value());
  CHECK(std::abs(hit->t - 3) < k_exact_tolerance);
  CHECK(near(hit->normal, {0, 0, -1}, k_exact_tolerance));
}

TEST_CASE("a hyperboloid is narrowest at its waist and hit from inside through an open end",
          "[ch07]") {
  const Quadric waist =
      hyperboloid({0, 0, 0}, {0, 0, 1}, 0.5, 1, false);  // rho^2 = 0.75 z^2 + 0.25
  const HitResult middle = intersect({{5, 0, 0}, {-1, 0, 0}}, waist, Interval::in_front());
  REQUIRE(middle.has_value());
  CHECK(std::abs(middle->t - 4.5) < k_exact_tolerance);
  CHECK(near(middle->normal, {1, 0, 0}, k_exact_tolerance));
  const HitResult end = intersect({{5, 0, 1}, {-1, 0, 0}}, waist, Interval::in_front());
  REQUIRE(end.has_value());
  CHECK(std::abs(end->t - 4) < k_rounded_tolerance);
  const HitResult through = intersect({{0, 0, 3}, {0.4, 0, -1}}, waist, Interval::in_front());
  REQUIRE(through.has_value());
  CHECK_FALSE(through->front_face);
  CHECK_FALSE(intersect({{0, 0, 3}, {0, 0, -1}}, waist,
                        Interval::in_front()));  // straight through the hole
}

TEST_CASE("seeded: every paraboloid and hyperboloid hit lies on its surface within a scaled bound",
          "[exercise][ch07]") {
  Random random(0x07f1);
  int hits = 0;
  for (int i = 0; i < 2000; ++i) {
    const real scale = std::pow(10.0, random.uniform(-3, 3));
    const vec3 centre = std::pow(10.0, random.uniform(0, 4)) * random.unit_vector();
    const vec3 end = centre + scale * random.uniform(0.5, 2) * random.unit_vector();
    const Quadric q = i % 2 ? paraboloid(centre, end, scale * random.uniform(0.2, 1), i % 4 == 1)
                            : hyperboloid(centre, end, scale * random.uniform(0.1, 0.4),
                                          scale * random.uniform(0.5, 1), i % 4 == 0);
    const vec3 origin = centre + 5 * scale * random.unit_vector();
    const HitResult h =
        intersect({origin, centre + scale * random.in_cube(1) - origin}, q, Interval::in_front());
    if (!h) continue;
    ++hits;
    REQUIRE(std::isfinite(h->t));
    const vec3 u = glm::normalize(q.axis);
    const real z = glm::dot(h->point - q.origin, u), rho = glm::length(h->point - q.origin - z * u);
    const real r = std::sqrt(std::max(real(0), q.a * z * z + q.b * z + q.c));
    const real to_cap = std::min(std::abs(z - q.z_min), std::abs(z - q.z_max));
    const real bound = k_quadric_surface_ulps * k_eps *
                       (glm::length(centre) + glm::length(origin - centre) + scale);
    INFO("case " << i << ": |rho - r| " << std::abs(rho - r) << ", cap " << to_cap << ", bound "
                 << bound);
    CHECK(std::min(std::abs(rho - r), q.capped ? to_cap : k_infinity) <= bound);
  }
  CHECK(hits > 500);
}

// --- From far away, at any size, down to the thinnest tube -------------------------------------

namespace {

// How far p lies from a quadric's side, or from a cap where it has one: |rho - r(z)|, which is
// at least the distance for the slopes used here.
real gap_to_quadric(const vec3& p, const Quadric& q) {
  const vec3 u = glm::normalize(q.axis);
  const real z = glm::dot(p - q.origin, u), rho = glm::length(p - q.origin - z * u);
  const real side = std::abs(rho - std::sqrt(std::max(real(0), q.a * z * z + q.b * z + q.c)));
  const real cap = q.capped ? std::min(std::abs(z - q.z_min), std::abs(z - q.z_max)) : k_infinity;
  return std::min(side, cap);
}

}  // namespace

TEST_CASE("cones, paraboloids and hyperboloids seen from 1e4 to 1e8 away are hit on their surface",
          "[exercise][ch07]") {
  Random random(0x07f2);
  for (const real distance : {1e4, 1e6, 1e8}) {
    int wrong = 0;
    real worst = 0;
    for (int i = 0; i < 600; ++i) {
      const vec3 centre = random.in_cube(1), axis = random.unit_vector();
      const Quadric q =
          i % 3 == 0   ? quadric_of(Cone{centre, centre + axis, random.uniform(0.2, 1), true})
          : i % 3 == 1 ? paraboloid(centre, centre + axis, random.uniform(0.2, 1), true)
                       : hyperboloid(centre, centre + axis, random.uniform(0.1, 0.4),
                                     random.uniform(0.5, 1), true);
      // Aimed at a point of the axis inside the solid: every such line hits it.
      const vec3 aim = q.origin + random.uniform(0.3, 0.9) * q.z_max * axis;
      const vec3 origin = aim + distance * random.unit_vector();
      const HitResult h = intersect({origin, aim - origin}, q, Interval::in_front());
      if (!h) {
        ++wrong;
        continue;
      }
      worst = std::max(worst, gap_to_quadric(h->point, q));
    }
    // The origin itself is only known to a few ulps of the distance: that much, no more.
    const real bound = k_surface_ulps * k_eps * distance;
    INFO("eye at " << distance << ": " << wrong << " of 600 missed, farthest hit " << worst
                   << " off, bound " << bound);
    INFO(
        "hint: solve from the point of the line nearest the quadric (closest_approach in ray.h), "
        "not from the eye");
    CHECK(wrong == 0);
    CHECK(worst <= bound);
  }
}

TEST_CASE(
    "a torus of any size, from 1e-150 to 1e150, is hit as the unit ring is, by rays of any length",
    "[ch07]") {
  const Ray unit_ray{{-5, 0.1, 0.05}, {1, 0, 0}};
  const HitResult unit = intersect(unit_ray, k_ring, Interval::in_front());
  REQUIRE(unit.has_value());
  for (const real size : {1e-150, 1e-100, 1e-30, 1e30, 1e77, 1e100, 1e150}) {
    for (const real length : {1e-170, 1.0, 1e160}) {
      if (!(size / length > k_smallest_t_ratio && size / length < k_largest_t_ratio))
        continue;  // t itself would not be a normal double
      const Torus torus{
          {0, 0, 0}, {0, 0, 1}, size * k_ring.major_radius, size * k_ring.minor_radius};
      const Ray ray{size * unit_ray.origin, length * unit_ray.direction};
      const HitResult h = intersect(ray, torus, Interval::in_front());
      INFO("size " << size << ", direction length " << length);
      REQUIRE(h.has_value());
      CHECK(std::abs(h->t * length / size - unit->t) <= k_scaled_ulps * k_eps * unit->t);
      CHECK(glm::length(h->normal - unit->normal) <= k_scaled_ulps * k_eps);
      CHECK(std::abs(distance_to_surface(h->point, torus)) <= k_surface_ulps * k_eps * size);
    }
  }
}

TEST_CASE(
    "the thinnest torus the solver takes, r = 1e-6 R: lines through the tube hit, lines beside it "
    "miss",
    "[ch07]") {
  Random random(0x07e1);
  int checked = 0;
  for (int i = 0; i < 1000; ++i) {
    const Torus torus{random.in_cube(2), random.unit_vector(), 1, k_min_tube_ratio};
    const Basis frame = orthonormal_basis(glm::normalize(torus.axis));
    // In the meridian plane through frame.tangent: the tube's cross-sections are the circles
    // of radius r about (R, 0) and (-R, 0). A line of that plane through a point at rho r from
    // (R, 0), perpendicular to that offset, comes closest to it there.
    const real rho = random.uniform(0, 3), phi = random.uniform(0, 2 * k_pi);
    const real a = rho * torus.minor_radius * std::cos(phi),
               b = rho * torus.minor_radius * std::sin(phi);
    const vec3 closest = torus.centre + (torus.major_radius + a) * frame.tangent + b * frame.normal;
    const vec3 direction = -std::sin(phi) * frame.tangent + std::cos(phi) * frame.normal;
    // Its distance from the other circle's centre, at -R.
    const real other = std::abs((2 * torus.major_radius + a) * std::cos(phi) + b * std::sin(phi));
    const real nearest = std::min(rho * torus.minor_radius, other) / torus.minor_radius;
    if (std::abs(nearest - 1) < k_too_close_to_call) continue;
    ++checked;
    const Ray ray{closest - real(3) * direction, direction};
    const HitResult h = intersect(ray, torus, Interval::in_front());
    INFO("case " << i << ": the line passes " << nearest << " r from the tube's centre circle");
    REQUIRE(h.has_value() == (nearest < 1));
    if (h)
      CHECK(std::abs(distance_to_surface(h->point, torus)) <=
            k_thin_surface_share * torus.minor_radius);
  }
  CHECK(checked > 900);
}

TEST_CASE(
    "a torus thinner than k_min_tube_ratio is degenerate: a miss, and the scene reader refuses it",
    "[ch07]") {
  const Torus too_thin{{0, 0, 0}, {0, 0, 1}, 1, 0.5 * k_min_tube_ratio};
  CHECK_FALSE(intersect({{1, 0, 5}, {0, 0, -1}}, too_thin, Interval::in_front()));
  CHECK(
      error_of(
          R"({ "torus": { "centre": [0, 0, 0], "axis": [0, 0, 1], "major_radius": 1, "minor_radius": 1e-7 }, "material": "m" })") ==
      "more.json: objects[0].torus.minor_radius: is thinner than 1e-06 major_radius; expected a "
      "tube the torus solver "
      "resolves (see torus.h)");
}

// --- The whole range of double -----------------------------------------------------------------
// The contracts promise any size and any direction length (quadric.h, cone.h, torus.h): the
// same unit-sized scenes, scaled by 2^m and their directions by 2^k, give the same hits.

namespace {

// A quadric as the scene reader makes it, from points and radii, so that scaling it scales
// what the builders get: kind 0 a cone (apex p0, base p1), 1 a paraboloid (vertex p0, top p1),
// 2 a hyperboloid (centre p0, end p1, waist r0, end radius r1).
struct QuadricSpec {
  int kind = 0;
  vec3 p0, p1;
  real r0 = 1, r1 = 1;
  bool capped = true;
};

QuadricSpec scaled_spec(const QuadricSpec& s, int m) {
  return {s.kind,
          scale_by_power_of_two(s.p0, m),
          scale_by_power_of_two(s.p1, m),
          std::ldexp(s.r0, m),
          std::ldexp(s.r1, m),
          s.capped};
}

HitResult intersect_spec(const Ray& ray, const QuadricSpec& s) {
  if (s.kind == 0) return intersect(ray, Cone{s.p0, s.p1, s.r0, s.capped}, Interval::in_front());
  if (s.kind == 1)
    return intersect(ray, paraboloid(s.p0, s.p1, s.r0, s.capped), Interval::in_front());
  return intersect(ray, hyperboloid(s.p0, s.p1, s.r0, s.r1, s.capped), Interval::in_front());
}

std::string describe_spec(const QuadricSpec& s) {
  const char* names[] = {"cone apex ", "paraboloid vertex ", "hyperboloid centre "};
  std::string text =
      names[s.kind] + str(s.p0) +
      (s.kind == 0   ? " base "
       : s.kind == 1 ? " top "
                     : " end ") +
      str(s.p1) +
      (s.kind == 2 ? " waist " + num(s.r0) + " end radius " + num(s.r1) : " radius " + num(s.r0));
  return text + (s.capped ? ", capped" : ", open");
}

// Unit-sized, tilted quadrics of one kind, and rays at each: from outside aimed at a point of
// the axis inside the solid (they hit), from outside aimed anywhere near (some miss), and from
// a point inside (they hit the wall from within, or leave through an open end).
std::vector<UnitCase<QuadricSpec>> quadric_cases(int kind, bool capped, Random& rng) {
  std::vector<UnitCase<QuadricSpec>> cases;
  for (int i = 0; i < 20; ++i) {
    QuadricSpec s{kind, rng.in_cube(1), {}, rng.uniform(0.3, 1), 1, capped};
    s.p1 = s.p0 + rng.uniform(0.6, 1.5) * rng.unit_vector();
    if (kind == 2) s.r0 = rng.uniform(0.1, 0.4), s.r1 = rng.uniform(0.5, 1);
    const vec3 axis = s.p1 - s.p0;
    const vec3 inside = s.p0 + (kind == 2 ? rng.uniform(-0.8, 0.8) : rng.uniform(0.3, 0.9)) * axis;
    const vec3 centre = kind == 2 ? s.p0 : s.p0 + 0.5 * axis;
    for (const vec3& aim : {inside, centre + rng.in_cube(1.5)}) {
      const vec3 origin = centre + rng.uniform(2.5, 5) * rng.unit_vector();
      cases.push_back({s, {origin, rng.uniform(0.3, 3) * glm::normalize(aim - origin)}});
    }
    cases.push_back({s, {inside, rng.uniform(0.3, 3) * rng.unit_vector()}});
  }
  return cases;
}

std::string framework_hint(const char* where) {
  return std::string("hint: at unit size this case passes; something in ") + where +
         " depends on the scale (a product of lengths that overflows or underflows): solve it "
         "scaled by powers of two, "
         "as torus.cpp does; see docs/07_more_primitives.md#the-whole-range-of-double";
}

void check_quadrics_at_every_scale(bool capped) {
  Random rng(capped ? 0x07a10 : 0x07a11);
  Failures failures(std::string("the same ") + (capped ? "capped" : "open") +
                    " quadric at another scale gives the same hit, scaled");
  int hits = 0, cases = 0;
  for (const int kind : {0, 1, 2}) {
    const std::vector<UnitCase<QuadricSpec>> unit = quadric_cases(kind, capped, rng);
    for (const auto& c : unit) hits += intersect_spec(c.ray, c.shape).has_value(), ++cases;
    // The hyperboloid keeps c = w^2: its waist must be at least k_min_length (quadric.h), so no
    // tinier scenes for it.
    std::vector<int> scenes = k_scene_exponents;
    if (kind != 2)
      scenes.insert(scenes.end(), k_tiny_scene_exponents.begin(), k_tiny_scene_exponents.end());
    std::vector<int> directions = k_direction_exponents;
    directions.push_back(k_longest_direction_exponent);
    check_every_scale(failures, unit, scenes, directions, intersect_spec, scaled_spec,
                      describe_spec,
                      [](const ScaledRun<QuadricSpec>&) { return framework_hint("quadric.cpp"); });
  }
  INFO(failures.report());
  CHECK(failures.none());
  CHECK(hits > cases / 2);  // the scenes have both hits and misses
  CHECK(hits < cases);
}

}  // namespace

TEST_CASE(
    "open cones, paraboloids and hyperboloids 1e144 large or 1e-144 small, along directions up to "
    "1e149 long or 1e-301 short, are hit as at unit size",
    "[ch07]") {
  check_quadrics_at_every_scale(false);
}

TEST_CASE(
    "capped cones, paraboloids and hyperboloids 1e144 large or 1e-144 small, along directions up "
    "to 1e149 long or 1e-301 short, are hit as at unit size",
    "[exercise][ch07]") {
  check_quadrics_at_every_scale(true);
}

TEST_CASE(
    "a torus 1e144 large or 1e-271 small, along directions up to 1e149 long or 1e-301 short, is "
    "hit as at unit size, with the same normal",
    "[ch07]") {
  Random rng(0x07a12);
  std::vector<UnitCase<Torus>> unit;
  for (int i = 0; i < 30; ++i) {
    const real R = rng.uniform(0.8, 1.5);
    const Torus torus{rng.in_cube(1), rng.unit_vector() * rng.uniform(0.5, 2), R,
                      R * rng.uniform(0.15, 0.6)};
    const Basis frame = orthonormal_basis(glm::normalize(torus.axis));
    const real phi = rng.uniform(0, 2 * k_pi);
    // A point of the tube's centre circle: aimed at from outside (a hit), and a start inside.
    const vec3 in_tube =
        torus.centre + R * (std::cos(phi) * frame.tangent + std::sin(phi) * frame.bitangent);
    for (const vec3& aim : {in_tube, torus.centre + rng.in_cube(2)}) {
      const vec3 origin = torus.centre + rng.uniform(3, 6) * rng.unit_vector();
      unit.push_back({torus, {origin, rng.uniform(0.3, 3) * glm::normalize(aim - origin)}});
    }
    unit.push_back({torus, {in_tube, rng.uniform(0.3, 3) * rng.unit_vector()}});
  }
  const auto intersect_torus = [](const Ray& ray, const Torus& t) {
    return intersect(ray, t, Interval::in_front());
  };
  const auto scale = [](const Torus& t, int m) {
    return Torus{scale_by_power_of_two(t.centre, m), scale_by_power_of_two(t.axis, m),
                 std::ldexp(t.major_radius, m), std::ldexp(t.minor_radius, m)};
  };
  const auto describe = [](const Torus& t) {
    return "torus centre " + str(t.centre) + " axis " + str(t.axis) + " R " + num(t.major_radius) +
           " r " + num(t.minor_radius);
  };
  std::vector<int> scenes = k_scene_exponents;
  scenes.insert(scenes.end(), k_tiny_scene_exponents.begin(), k_tiny_scene_exponents.end());
  std::vector<int> directions = k_direction_exponents;
  directions.push_back(k_longest_direction_exponent);
  Failures failures("the same torus at another scale gives the same hit, scaled");
  check_every_scale(failures, unit, scenes, directions, intersect_torus, scale, describe,
                    [](const ScaledRun<Torus>& run) {
                      return run.got && run.expected &&
                                     std::abs(run.got->t - run.expected->t) <=
                                         k_every_scale_t_tolerance * run.expected->t
                                 ? std::string(
                                       "hint: t is right, the normal is not: form it from the "
                                       "scaled local point and the scaled R "
                                       "(R p.x underflows at world scale below R = 1e-154); see "
                                       "docs/07_more_primitives.md#the-whole-range-of-double")
                                 : framework_hint("torus.cpp");
                    });
  INFO(failures.report());
  CHECK(failures.none());
}
