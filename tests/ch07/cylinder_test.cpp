// Chapter 07: the finite cylinder, the lecture's exercise. Regular cases first, with general
// values (tilted axes, radii and heights other than 1, directions of other lengths, rays not
// head-on), then the hard ones: along the axis, tangent to the side, exactly at a rim,
// degenerate input, thin tubes far away, every scale.
//
// A failing check prints the case in full precision, what was expected, what came back, and
// the hint of the typical mistake that reproduces the answer (cylinder_models.h). Sets of many
// cases report one failure per property: how many cases fail, and the worst one.
#include "07_more_primitives/cylinder.h"

#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "02_sphere/sphere.h"
#include "03_plane/plane.h"
#include "ch07/cylinder_models.h"
#include "ch07/every_scale.h"
#include "rt/basis.h"
#include "support/rt_test.h"

using namespace rt;
using namespace rt::ch07_test;
using rt::test::Failures;

namespace {

const std::string k_page = "docs/07_more_primitives.md";

// One case, all outputs (or those in `checked`), one message: true when it passes.
bool check_case(const Ray& ray, const Cylinder& cylinder, const Interval& interval,
                const std::string& otherwise, Checked checked = k_all) {
  const HitResult got = intersect(ray, cylinder, interval);
  const std::optional<Failure> failure = examine(
      ray, cylinder, interval, got, expected_hit(ray, cylinder, interval), otherwise, checked);
  RT_EXPECT(!failure, [&] { return failure->message; });
  return !failure;
}

// The cases of one scenario in order, stopping at the first that fails: one message.
bool check_cases(const std::vector<Ray>& rays, const Cylinder& cylinder,
                 const std::string& otherwise) {
  for (const Ray& ray : rays)
    if (!check_case(ray, cylinder, Interval::in_front(), otherwise)) return false;
  return true;
}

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

std::string show_hit(const HitResult& h) {
  return h ? "a hit at t = " + num(h->t) + ", p = " + str(h->point) + ", n = " + str(h->normal) +
                 (h->front_face ? ", front_face true" : ", front_face false")
           : std::string("a miss");
}

}  // namespace

// --- Regular cases ---------------------------------------------------------------------------
// The tilted cylinder of cylinder_models.h: base (0.2, -0.1, 0.05), top (0.5, 0.3, 2.25),
// height 2.24, its axis along no coordinate axis; radii 0.8, 2.5 and 0.6, so that r^2 != r.

TEST_CASE("a ray across a capped cylinder hits the side at the radius", "[exercise][ch07]") {
  const Tilted w = tilted(0.8);
  const Cylinder& c = w.cylinder;
  const vec3 mid = c.base + 0.45 * w.height * w.u;
  const vec3 o1 = mid + 3.1 * w.across + 0.7 * w.across2 + 0.2 * w.u;
  const vec3 o2 = c.base + 0.3 * w.height * w.u - 2.6 * w.across2 + 1.1 * w.across;
  const vec3 o3 = c.base + 0.1 * w.height * w.u + 2.2 * w.across - 1.4 * w.across2;
  check_cases(
      {{o1, 0.7 * (mid + 0.1 * w.u - o1)},
       {o2, 1.9 * (c.base + 0.25 * w.height * w.u + 0.2 * w.across - o2)},
       {o3, 0.45 * (c.base + 0.8 * w.height * w.u - o3)}},
      c,
      "hint: from outside the side is hit at the near root t1 of |f_across + t d_across| = "
      "r (chapter 02 on Ray{f_across, d_across} and Sphere{0, r}) where 0 <= s(t) <= h; the "
      "point is base + r n + s(t) u, the normal n = normalize(f_across + t d_across), "
      "front_face true; see " +
          k_page + "#the-side-is-chapter-02s-sphere-seen-along-the-axis");
}

TEST_CASE("a ray that passes beside or above the cylinder misses it", "[exercise][ch07]") {
  const Tilted w = tilted(0.8);
  const Cylinder& c = w.cylinder;
  const vec3 mid = c.base + 0.5 * w.height * w.u;
  // Beside: a line 1.2 r from the axis (its closest point is mid + 1.2 r across2).
  const vec3 beside = mid + 1.2 * c.radius * w.across2;
  // Above the top and below the base: across the infinite cylinder, beyond an end.
  const vec3 above = c.top + 0.35 * w.height * w.u + 2.4 * w.across + 0.3 * w.across2;
  const vec3 below = c.base - 0.2 * w.height * w.u - 2.1 * w.across2;
  check_cases({{beside - 2.5 * (w.across + 0.3 * w.u), 1.3 * (w.across + 0.3 * w.u)},
               {above, -(1.3 * w.across + 0.05 * w.u)},
               {below, 0.9 * w.across2 - 0.02 * w.u},
               {mid + 3.0 * w.across, 0.8 * w.across + 0.1 * w.u}},  // the cylinder behind it
              c,
              "hint: a line farther than r from the axis, one that crosses the infinite cylinder "
              "beyond an end (s(t) < 0 or s(t) > h at both roots, and no cap on its way), and a "
              "cylinder behind the origin (t <= 0) are misses; see " +
                  k_page + "#the-axial-test-and-the-far-root");
}

TEST_CASE("a ray along the axis hits the cap, not the side", "[exercise][ch07]") {
  const Tilted w = tilted(0.8);
  const Cylinder& c = w.cylinder;
  // From above onto the top (normal +u), from below onto the base (normal -u); off the axis,
  // directions of lengths 1.7 and 0.6.
  check_cases({{c.top + 0.5 * c.radius * w.across + 1.3 * w.u, -1.7 * w.u},
               {c.base - 0.3 * c.radius * w.across2 - 0.9 * w.u, 0.6 * w.u}},
              c,
              "hint: along the axis d_across = 0, so only a cap can be hit: the plane through top "
              "with normal +u or through base with normal -u, at t = (d - n.o) / (n.d), within r "
              "of the axis; see " +
                  k_page + "#the-caps-are-chapter-03s-planes");
}

TEST_CASE(
    "a capped cylinder entered through its cap is hit at the cap, not at the far wall behind it",
    "[exercise][ch07]") {
  // The ray enters the top cap at half the radius (t = 0.6) and leaves through the side,
  // opposite, at 0.7 of the height (t = 1.6). Its near root on the side lies above the top.
  const Tilted w = tilted(0.8);
  const vec3 on_cap = w.cylinder.top + 0.5 * w.cylinder.radius * w.across;
  const vec3 on_side = w.cylinder.base + 0.7 * w.height * w.u - w.cylinder.radius * w.across;
  const vec3 d = on_side - on_cap;
  check_case({on_cap - 0.6 * d, d}, w.cylinder, Interval::in_front(),
             "hint: the nearest of the side's roots and the two caps' hits counts: here the top "
             "cap at t = 0.6 (normal +u, front_face true), before the far wall at t = 1.6; see " +
                 k_page + "#the-caps-are-chapter-03s-planes");
}

TEST_CASE(
    "a cap is a disc of the cylinder's radius: rays along the axis just inside its rim hit it, "
    "just outside miss",
    "[exercise][ch07]") {
  // Radii 2.5 and 0.6, not 1: a disc test that compares |from_axis|^2 with r instead of r^2
  // is then too small or too large.
  for (const real radius : {2.5, 0.6}) {
    const Tilted w = tilted(radius);
    std::vector<Ray> rays;
    for (const real at : {0.97, 1.03})
      rays.push_back({w.cylinder.top + at * radius * w.across + 1.3 * w.u, -1.7 * w.u});
    if (!check_cases(rays, w.cylinder,
                     "hint: a cap is the disc of radius r about the axis in the end's plane: "
                     "|f_across + t d_across|^2 <= r^2 (plus the rim allowance), its normal "
                     "outward; see " +
                         k_page + "#the-caps-are-chapter-03s-planes"))
      break;
  }
}

TEST_CASE("an open tube seen along its axis is not hit, and nothing is NaN", "[exercise][ch07]") {
  const Tilted w = tilted(0.8, false);
  const Cylinder& c = w.cylinder;
  check_cases({{c.top + 0.5 * c.radius * w.across + 1.3 * w.u, -1.7 * w.u},
               {c.top + 1.3 * w.u, -0.4 * w.u},
               {c.base - 0.3 * c.radius * w.across2 - 0.9 * w.u, 2.5 * w.u}},
              c,
              "hint: along the axis d_across = 0, so the side's quadratic has a = 0: that is no "
              "side hit (chapter 02 calls a zero direction a miss), not a division by 0; an open "
              "tube has no caps; see " +
                  k_page + "#the-side-is-chapter-02s-sphere-seen-along-the-axis");
}

TEST_CASE("looking into an open tube from above, the ray hits the far wall inside",
          "[exercise][ch07]") {
  // From above the top and outside the radius, through the open top end: the near wall is met
  // above the top; the ray reaches the far wall from inside (front_face false, n outward).
  const Tilted w = tilted(0.8, false);
  const Cylinder& c = w.cylinder;
  const vec3 far1 = c.base + 0.6 * w.height * w.u + c.radius * w.across;
  const vec3 o1 = c.top - 1.6 * w.across + 0.9 * w.u;
  const vec3 far2 = c.base + 0.3 * w.height * w.u - 0.6 * w.across2 - 0.53 * w.across;
  const vec3 o2 = c.top + 1.4 * w.across2 + 1.2 * w.across + 0.5 * w.u;
  check_cases({{o1, 1.25 * (far1 - o1)}, {o2, 0.4 * (far2 - o2)}}, c,
              "hint: when the near root is beyond an end, try the far root: the ray enters "
              "through the open end and meets the far wall from inside (front_face false, the "
              "normal outward, away from the axis); see " +
                  k_page + "#the-axial-test-and-the-far-root");
}

TEST_CASE("a cylinder along x is hit where its own axis says", "[exercise][ch07]") {
  const std::string why =
      "hint: the axis is u = (top - base) / h for any top - base, here along x or tilted; "
      "split f and d along and across it; see " +
      k_page + "#along-the-axis-and-across-it";
  const Cylinder along_x{{0, 0, 0}, {4, 0, 0}, 1.1, true};
  if (!check_cases({{{2, 0.3, 5}, {0.1, 0, -2}}, {{7, 0.2, 0.1}, {-1.5, 0.05, 0}}}, along_x, why))
    return;
  // A tilted one, off the origin, radius 0.5.
  const Cylinder tilted_c{{1, -2, 3}, {2, 0, 5}, 0.5, true};
  check_cases({{{10, 10, 10}, vec3(1.5, -1, 4) - vec3(10, 10, 10)},
               {{-3, 1, 4.5}, vec3(1.7, -0.6, 4.4) - vec3(-3, 1, 4.5)}},
              tilted_c, why);
}

TEST_CASE("the normal on the side is perpendicular to the axis", "[exercise][ch07]") {
  const Cylinder c{{0.3, -0.2, 0.1}, {1.3, 0.8, 2.1}, 0.7, true};
  const vec3 centre = (c.base + c.top) / real(2);
  Random random(0x07c1);
  Failures failures(
      "the hit of a ray at a tilted cylinder of radius 0.7 (the side's normal "
      "perpendicular to the axis, outward)");
  int hits = 0;
  for (int i = 0; i < 200; ++i) {
    const vec3 origin = 6.0 * random.unit_vector() + centre;
    const vec3 aim = centre + random.in_cube(0.5);
    const Ray ray{origin, random.uniform(0.5, 2) * (aim - origin)};
    const HitResult got = intersect(ray, c, Interval::in_front());
    hits += got.has_value();
    const std::optional<Failure> f =
        examine(ray, c, Interval::in_front(), got, expected_hit(ray, c, Interval::in_front()),
                "hint: on the side n = normalize(f_across + t d_across): unit length, "
                "perpendicular to the axis, pointing away from it; on a cap +u or -u; see " +
                    k_page + "#the-side-is-chapter-02s-sphere-seen-along-the-axis");
    failures.record(!f, f ? f->badness : 0, [&] { return f->message; });
  }
  RT_EXPECT(failures.none(), [&] { return failures.report(); });
  // The test's own check of its cases, once the answers are right: one message.
  if (failures.none())
    RT_EXPECT(hits > 50, [&] {
      return "only " + std::to_string(hits) +
             " of 200 rays aimed at the cylinder's middle hit it (more than 50 must)\nhint: a ray "
             "aimed at the axis from outside meets the side or a cap; see " +
             k_page + "#exercise-the-finite-cylinder";
    });
}

TEST_CASE("a ray that starts inside the cylinder hits the wall from within", "[exercise][ch07]") {
  const Tilted w = tilted(0.8);
  const Cylinder& c = w.cylinder;
  const vec3 mid = c.base + 0.45 * w.height * w.u;
  check_cases({{mid + 0.3 * c.radius * w.across, 1.3 * w.across2 + 0.2 * w.u},
               {c.base + 0.8 * w.height * w.u, 0.9 * w.u + 0.1 * w.across},
               {mid - 0.2 * c.radius * w.across2, -0.7 * w.u + 0.15 * w.across}},
              c,
              "hint: from inside the ray leaves: on the side at the far root t2 (the near one is "
              "behind the origin), or through a cap; front_face false, the normal still outward; "
              "see " +
                  k_page + "#the-contract");
}

TEST_CASE("a ray tangent to the side touches it", "[exercise][ch07]") {
  // Exact numbers: base (0.5, -0.25, 0.75), r 1.25, f_across = (1.25, -3, 0), d_across =
  // (0, 1.5, 0): b' = -4.5, a = 2.25, l = f_across - (b' / a) d_across = (1.25, 0, 0), |l| = r:
  // D' = 0, the double root t = 2, at s = 1.25 + 0.5, between the ends.
  const Cylinder c{{0.5, -0.25, 0.75}, {0.5, -0.25, 3.25}, 1.25, true};
  check_case({c.base + vec3(1.25, -3, 1.25), {0, 1.5, 0.25}}, c, Interval::in_front(),
             "hint: a tangent ray has the double root t = -b' / a (D' = 0 in the half-b form, D "
             "= 0 in the textbook form): one hit, entering; test D >= 0, not D > 0; see " +
                 k_page + "#the-side-is-chapter-02s-sphere-seen-along-the-axis");
}

TEST_CASE("the interval's ends decide which hit counts", "[exercise][ch07]") {
  // Exact numbers: f_across = (4, 0.75, 0), d_across = (-2, 0, 0), r = 1.25: the side's roots
  // are t1 = 1.5 and t2 = 2.5 exactly, at s = 1.375 and 1.625, between the ends (h = 2.5).
  const Cylinder c{{0.5, -0.25, 0.75}, {0.5, -0.25, 3.25}, 1.25, true};
  const Ray ray{c.base + vec3(4, 0.75, 1), {-2, 0, 0.25}};
  for (const Interval& interval :
       {Interval::closed(0, 1.5), Interval::open(0, 1.5), Interval::open(1.5, k_infinity),
        Interval::closed_open(2.5, 3), Interval::open(2.5, 3), Interval::open(1.6, 2.4),
        Interval::open_closed(-1, 1.5)})
    if (!check_case(ray, c, interval,
                    "hint: with the side's roots t1 = 1.5 and t2 = 2.5, the answer is the nearer "
                    "root the interval contains (open ends exclude, closed ends include) that "
                    "passes the axial test, else a miss; see " +
                        k_page + "#the-contract"))
      break;
}

// --- Hard cases ------------------------------------------------------------------------------

TEST_CASE("rays aimed at a cap's rim never slip through", "[exercise][ch07]") {
  Random random(0x07a1);
  Failures failures(
      "a ray aimed at a point of a rim hits the cylinder there (t = 1) or before (t < 1)");
  for (const Cylinder& c : {Cylinder{{0.2, -0.1, 0.05}, {0.5, 0.3, 2.25}, 0.8, true},
                            Cylinder{{1e3, -2e3, 5e2}, {1e3 + 3, -2e3 + 1, 5e2 + 7}, 0.3, true},
                            Cylinder{{0, 0, 0}, {1e-3, 2e-3, 1e-3}, 1e-4, true}}) {
    const vec3 axis = c.top - c.base;
    const Basis b = orthonormal_basis(glm::normalize(axis));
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
      const Ray ray{origin, rim - origin};
      const HitResult h = intersect(ray, c, Interval::in_front());
      // It must hit at the rim (t = 1) or before; 1e-9 is far above t's rounding here.
      constexpr real k_rim_t_slack = 1e-9;
      const bool ok = h && h->t <= 1 + k_rim_t_slack;
      failures.record(ok, 1, [&] {
        const HitResult expected = expected_hit(ray, c, Interval::in_front());
        return "  " + show(ray, c, Interval::in_front()) + ", aimed at the rim point " + str(rim) +
               "\n  expected a hit at t <= 1\n  got      " + show(h, Output::t) + "\n" +
               diagnose(ray, c, Interval::in_front(), h, expected,
                        h ? Output::t : Output::hit_or_miss,
                        "hint: at the rim the side's axial test and the cap's radial test both "
                        "round, and without an allowance a ray slips between them: allow "
                        "k_rim_ulps in both; see " +
                            k_page + "#the-rim-k_rim_ulps");
      });
    }
  }
  RT_EXPECT(failures.none(), [&] { return failures.report(); });
}

TEST_CASE("degenerate cylinders and rays are a miss, never a NaN", "[exercise][ch07]") {
  const real nan = std::numeric_limits<real>::quiet_NaN();
  const Ray ray{{5, 0.3, 1.2}, {-1.5, 0.1, 0.05}};
  const vec3 base{0.2, -0.1, 0.05}, top{0.5, 0.3, 2.25};
  struct Degenerate {
    const char* what;
    Ray ray;
    Cylinder cylinder;
  };
  const std::vector<Degenerate> cases = {
      {"radius 0", ray, {base, top, 0, true}},
      {"a negative radius", ray, {base, top, -0.8, true}},
      {"a NaN radius", ray, {base, top, nan, true}},
      {"an infinite radius", ray, {base, top, k_infinity, true}},
      {"base == top", ray, {base, base, 0.8, true}},
      {"an infinite top", ray, {base, {0.5, 0.3, k_infinity}, 0.8, true}},
      {"a NaN base", ray, {{nan, -0.1, 0.05}, top, 0.8, true}},
      {"a zero direction", {{5, 0.3, 1.2}, {0, 0, 0}}, {base, top, 0.8, true}},
      {"a NaN origin", {{nan, 0.3, 1.2}, {-1.5, 0.1, 0.05}}, {base, top, 0.8, true}},
      {"an infinite direction", {{5, 0.3, 1.2}, {-k_infinity, 0, 0}}, {base, top, 0.8, true}},
  };
  for (const Degenerate& d : cases) {
    const HitResult h = intersect(d.ray, d.cylinder, Interval::in_front());
    RT_EXPECT(!h, [&] {
      return std::string("degenerate input (") + d.what +
             "): " + show(d.ray, d.cylinder, Interval::in_front()) +
             "\n  expected a miss\n  got      " + show_hit(h) +
             "\nhint: degenerate input is a miss, never a NaN: refuse a radius that is not a "
             "positive finite number, base == top, NaN or infinite components and a zero "
             "direction before solving; see " +
             k_page + "#the-contract";
    });
  }
}

TEST_CASE("seeded: every hit lies on the cylinder within a bound that scales with the magnitudes",
          "[exercise][ch07]") {
  Random random(0x07b0);
  // A hit lies on the surface within 64 ulps of the sizes around it (base, eye, cylinder).
  constexpr real k_surface_ulps = 64;
  int hits = 0;
  Failures failures("every hit's point lies on the cylinder to 64 eps of the magnitudes");
  for (int i = 0; i < 3000; ++i) {
    const real scale = std::pow(10.0, random.uniform(-3, 3));
    const vec3 base = std::pow(10.0, random.uniform(0, 4)) * random.unit_vector();
    const Cylinder c{base, base + scale * random.unit_vector() * random.uniform(0.2, 3),
                     scale * random.uniform(0.1, 1), i % 3 != 0};
    const vec3 centre = (c.base + c.top) / 2.0;
    const vec3 origin = centre + 4 * scale * random.unit_vector();
    const vec3 aim = centre + scale * random.in_cube(1);
    const Ray ray{origin, aim - origin};
    const HitResult h = intersect(ray, c, Interval::in_front());
    if (!h) continue;
    ++hits;
    const real bound =
        k_surface_ulps * k_eps * (glm::length(base) + glm::length(origin - base) + scale);
    const real distance = std::isfinite(h->t) ? distance_to_cylinder(h->point, c) : k_infinity;
    failures.record(distance <= bound, std::isnan(distance) ? k_infinity : distance / bound, [&] {
      const HitResult expected = expected_hit(ray, c, Interval::in_front());
      return "  case " + std::to_string(i) + ": " + show(ray, c, Interval::in_front()) +
             "\n  got " + show(h, Output::point) + ", " + num(distance) +
             " from the surface (bound " + num(bound) + ")\n  expected " +
             show(expected, Output::point) + "\n" +
             diagnose(ray, c, Interval::in_front(), h, expected, Output::point,
                      "hint: the point must lie on the cylinder: base + r n + s(t) u on the side "
                      "(not o + t d, which carries the rounding of |o| and |t d|), o + t d on a "
                      "cap; see " +
                          k_page + "#the-side-is-chapter-02s-sphere-seen-along-the-axis");
    });
  }
  RT_EXPECT(failures.none(), [&] { return failures.report(); });
  if (failures.none())
    RT_EXPECT(hits > 1000, [&] {
      return "only " + std::to_string(hits) +
             " of 3000 rays aimed near the middle of a cylinder hit it (more than 1000 "
             "must)\nhint: "
             "see " +
             k_page + "#exercise-the-finite-cylinder";
    });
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
  Failures failures(
      "a line closer to the axis than r hits a capped tube of r 1e-7 at 1e8 from the origin, a "
      "line farther misses");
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
    // Lines within 2% of r of the surface are left out, too close to call for points rounded at
    // 1e8 from the origin; and so are those within 5% of the height of an end, where a cap decides.
    constexpr long double k_too_close_to_call = 0.02L;
    constexpr long double k_first_along = 0.05L, k_last_along = 0.95L;
    if (std::fabs(exact.distance / r - 1) < k_too_close_to_call ||
        exact.along < k_first_along * height || exact.along > k_last_along * height)
      continue;  // too close to call, or near an end: not this test's question
    ++checked;
    const bool inside = exact.distance < r;
    const HitResult got = intersect(ray, c, Interval::in_front());
    failures.record(got.has_value() == inside, 1, [&] {
      const HitResult expected = inside ? expected_hit(ray, c, Interval::in_front()) : std::nullopt;
      return "  case " + std::to_string(i) + ": " + show(ray, c, Interval::in_front()) +
             "\n  the line passes at " + num(real(exact.distance / r)) +
             " r from the axis (long double): expected " + (inside ? "a hit" : "a miss") +
             "\n  got " + show(got, Output::t) + "\n" +
             diagnose(ray, c, Interval::in_front(), got, expected, Output::hit_or_miss,
                      "hint: hit or miss is decided by |f_across + t d_across| = r, which a thin "
                      "tube far away needs to the last bits: solve the circle about 0 with "
                      "origin f_across, not base + f_across about base; see " +
                          k_page + "#the-side-is-chapter-02s-sphere-seen-along-the-axis");
    });
  }
  RT_EXPECT(failures.none(), [&] { return failures.report(); });
  if (failures.none())
    RT_EXPECT(checked > 1500, [&] {
      return "the test's own cases: only " + std::to_string(checked) + " of 2000 decidable";
    });
}

TEST_CASE(
    "a cylinder a billion times longer than wide, seen from afar, has side normals perpendicular "
    "to its axis",
    "[exercise][ch07]") {
  Random random(0x07b2);
  // The normal's rounding: a few eps once it is normalized and reprojected.
  constexpr real k_normal_tolerance = 4 * k_eps;
  Failures hits("every ray aimed at the side of a tube 1e6 long and 1e-3 wide hits it");
  Failures normals(
      "|n.u| <= 4 eps and | |n| - 1 | <= 4 eps on the side of a tube 1e6 long and "
      "1e-3 wide, seen from 1e3 away");
  for (int i = 0; i < 500; ++i) {
    const vec3 u = random.unit_vector(), base = random.in_cube(1);
    const real r = 1e-3, height = 1e6;
    const Cylinder c{base, base + height * u, r, false};
    const Basis across = orthonormal_basis(u);
    const vec3 aim = base + random.uniform(0.1, 0.9) * height * u +
                     random.uniform(-0.9, 0.9) * r * across.tangent;
    const vec3 origin = aim + 1e3 * glm::normalize(random.uniform(-1, 1) * u + across.bitangent);
    const Ray ray{origin, aim - origin};
    const HitResult h = intersect(ray, c, Interval::in_front());
    const HitResult expected = expected_hit(ray, c, Interval::in_front());
    hits.record(h.has_value(), 1, [&] {
      return "  case " + std::to_string(i) + ": " + show(ray, c, Interval::in_front()) +
             "\n  expected a hit near t = 1, got a miss\n" +
             diagnose(ray, c, Interval::in_front(), h, expected, Output::hit_or_miss,
                      "hint: a ray aimed at a point of the side hits it; see " + k_page +
                          "#the-side-is-chapter-02s-sphere-seen-along-the-axis");
    });
    if (!h) continue;
    const real along = std::abs(glm::dot(h->normal, u));
    const real length_error = std::abs(glm::length(h->normal) - 1);
    const real badness = std::max(along, length_error);
    normals.record(badness <= k_normal_tolerance, std::isnan(badness) ? k_infinity : badness, [&] {
      return "  case " + std::to_string(i) + ": " + show(ray, c, Interval::in_front()) +
             "\n  got " + show(h, Output::normal) + ", n.u = " + num(glm::dot(h->normal, u)) +
             "\n  expected n.u = 0 and |n| = 1 to " + num(k_normal_tolerance) + "\n" +
             diagnose(ray, c, Interval::in_front(), h, expected, Output::normal,
                      "hint: f_across and d_across keep a part along u of eps times their "
                      "length, which over a radius 1e6 times smaller tilts the normal: take what "
                      "rounding left along the axis out of it, n - (n.u) u, then normalize; see " +
                          k_page + "#the-side-is-chapter-02s-sphere-seen-along-the-axis");
    });
  }
  RT_EXPECT(hits.none(), [&] { return hits.report(); });
  // The normals only once every ray hits: one message, the more basic one first.
  if (hits.none()) RT_EXPECT(normals.none(), [&] { return normals.report(); });
}

TEST_CASE("a thin cylinder seen from 1e8 away has its side points r from the axis",
          "[exercise][ch07]") {
  Random random(0x07b3);
  // A right point base + r n + s u rounds to some eps (|base| + r + s), 1e-12 r here; o + t d
  // rounds to the spacing of o's coordinates, 1.5e-8 at 1e8, some 1e-5 r.
  constexpr real k_radial_tolerance = 1e-9;
  constexpr real k_far = 1e8;
  Failures hits("every ray from 1e8 away aimed at the side of a tube of r about 1e-3 hits it");
  Failures points("a side point is r from the axis to 1e-9 r, seen from 1e8 away");
  for (int i = 0; i < 300; ++i) {
    const vec3 u = random.unit_vector(), base = random.in_cube(1);
    const real r = 1e-3 * random.uniform(0.5, 2), height = random.uniform(0.5, 1.5);
    const Cylinder c{base, base + height * u, r, true};
    const Basis across = orthonormal_basis(u);
    const real angle = random.uniform(0, 6.283185307179586);
    const vec3 outward = std::cos(angle) * across.tangent + std::sin(angle) * across.bitangent;
    const vec3 aim = base + random.uniform(0.2, 0.8) * height * u + 0.5 * r * outward;
    // From outside on the aim's side, obliquely: the near wall, between the ends.
    const vec3 from =
        glm::normalize(outward + random.uniform(-0.3, 0.3) * u +
                       random.uniform(-0.3, 0.3) * (-std::sin(angle) * across.tangent +
                                                    std::cos(angle) * across.bitangent));
    const Ray ray{aim + k_far * from, -random.uniform(0.5, 2) * from};
    const HitResult h = intersect(ray, c, Interval::in_front());
    hits.record(h.has_value(), 1, [&] {
      return "  case " + std::to_string(i) + ": " + show(ray, c, Interval::in_front()) +
             "\n  expected a hit on the side, got a miss\n" +
             diagnose(ray, c, Interval::in_front(), h, expected_hit(ray, c, Interval::in_front()),
                      Output::hit_or_miss,
                      "hint: a ray aimed at a point of the side hits it; see " + k_page +
                          "#the-side-is-chapter-02s-sphere-seen-along-the-axis");
    });
    if (!h) continue;
    const vec3 from_base = h->point - base;
    const real rho = glm::length(from_base - glm::dot(from_base, u) * u);
    const real badness = std::abs(rho - r) / r;
    points.record(badness <= k_radial_tolerance, std::isnan(badness) ? k_infinity : badness, [&] {
      std::string out = "  case " + std::to_string(i) + ": " + show(ray, c, Interval::in_front()) +
                        "\n  got " + show(h, Output::point) + "\n  its distance from the axis is " +
                        num(rho / r) + " r, expected 1 r to " + num(k_radial_tolerance) + "\n";
      const vec3 on_ray = ray.origin + h->t * ray.direction;
      // Your point is o + t d when it is that to a few spacings of o's coordinates.
      constexpr real k_spacings = 4;
      const real spacing = k_spacings * k_eps * largest_coordinate(ray.origin);
      if (largest_coordinate(h->point - on_ray) <= spacing)
        return out + "hint: your side point is o + t d: right on paper, but from " + num(k_far) +
               " away o + t d is rounded to the spacing of o's coordinates (about " +
               num(k_eps * largest_coordinate(ray.origin)) + ", " +
               num(k_eps * largest_coordinate(ray.origin) / r) +
               " r here): put it at base + r n + s(t) u, r from the axis to the last bits; see " +
               k_page + "#the-side-is-chapter-02s-sphere-seen-along-the-axis";
      return out +
             "hint: the side point is base + r n + s(t) u, with n the unit normal across "
             "the axis and s(t) = f_along + t d_along; see " +
             k_page + "#the-side-is-chapter-02s-sphere-seen-along-the-axis";
    });
  }
  RT_EXPECT(hits.none(), [&] { return hits.report(); });
  // The points only once every ray hits: one message, the more basic one first.
  if (hits.none()) RT_EXPECT(points.none(), [&] { return points.report(); });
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
  RT_EXPECT(hits > int(unit.size()) / 2 && hits < int(unit.size()), [&] {
    return "at unit size " + std::to_string(hits) + " of " + std::to_string(unit.size()) +
           " rays hit (some, not all, must: the unit cases that the scaled ones are compared "
           "with)\nhint: see " +
           k_page + "#exercise-the-finite-cylinder";
  });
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
  // The unscaled model reproduces your t to this, relative: far above rounding (some 1e-15),
  // far below a t that depends on the scale.
  constexpr real k_unscaled_agreement = 1e-9;
  // Below this size |top - base|^2 and r^2 are below 1e-300: subnormal or 0 (2.2e-308).
  constexpr real k_squares_underflow = 1e-150;
  const auto hint = [](const ScaledRun<Cylinder>& run) {
    const HitResult model = unscaled_model(run.ray, run.shape);
    const bool same_as_model =
        model.has_value() == run.got.has_value() &&
        (!model || std::abs(model->t - run.got->t) <= k_unscaled_agreement * std::abs(run.got->t));
    if (!same_as_model) {
      // The same case at 2^200, 2^-200 and 2^-400 with d at unit size: there the page's
      // cylinder unscaled is still right (r^2 at least 2^-800, a normal double; coordinates far
      // below k_max_coordinate), while a code that scales beyond 2^120 (the side) or below
      // 2^-120 (a cap's radius) already scales.
      const Cylinder& c = run.shape;
      const Cylinder unit{scale_by_power_of_two(c.base, -run.m),
                          scale_by_power_of_two(c.top, -run.m), std::ldexp(c.radius, -run.m),
                          c.capped};
      const Ray unit_ray{scale_by_power_of_two(run.ray.origin, -run.m),
                         scale_by_power_of_two(run.ray.direction, -run.k)};
      const HitResult at_unit = intersect(unit_ray, unit, Interval::in_front());
      constexpr int k_moderate_exponent = 200;
      for (const int e : {k_moderate_exponent, -k_moderate_exponent, -2 * k_moderate_exponent}) {
        const Cylinder there{scale_by_power_of_two(unit.base, e),
                             scale_by_power_of_two(unit.top, e), std::ldexp(unit.radius, e),
                             unit.capped};
        const Ray ray{scale_by_power_of_two(unit_ray.origin, e), unit_ray.direction};
        const HitResult got = intersect(ray, there, Interval::in_front());
        const bool right = got.has_value() == at_unit.has_value() &&
                           (!got || (std::abs(got->t - std::ldexp(at_unit->t, e)) <=
                                         k_every_scale_t_tolerance * std::ldexp(at_unit->t, e) &&
                                     glm::length(got->normal - at_unit->normal) <=
                                         k_every_scale_normal_tolerance &&
                                     got->front_face == at_unit->front_face));
        if (right) continue;
        return "hint: at 2^" + std::to_string(e) +
               " (d at unit size) the page's cylinder unscaled is still right (r^2 about 2^" +
               std::to_string(2 * e) + "), and yours gives " +
               (got ? "t = " + num(got->t) : std::string("a miss")) +
               " where the unit answer scaled is " +
               (at_unit ? "t = " + num(std::ldexp(at_unit->t, e)) : std::string("a miss")) +
               ": your scaling itself is wrong, or a length that does not scale. Scale f_across, "
               "d_across and r by one 2^-m (m = std::ilogb of the largest: a large one gets "
               "smaller), t as it is; a cap compares from_axis and r in units of 2^ilogb(r); each "
               "allowance is eps times lengths (8 eps (|f_along| + |t d_along| + h)); see "
               "docs/07_more_primitives.md#the-whole-range-of-double";
      }
      return std::string(
          "hint: at unit size this case passes; something in your computation depends on the "
          "scale. See "
          "docs/07_more_primitives.md#the-whole-range-of-double");
    }
    const real size =
        std::min(largest_coordinate(run.shape.top - run.shape.base), run.shape.radius);
    std::string why =
        size < k_squares_underflow
            ? "|top - base|^2 and r^2 are subnormal or 0 at this size (the square of a "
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
  // Compared with your own unit-sized answers: only once those are plausible, one message.
  if (hits > int(unit.size()) / 2 && hits < int(unit.size()))
    RT_EXPECT(failures.none(), [&] { return failures.report(); });
}
