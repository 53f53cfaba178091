// Chapter 04: ray-triangle, the implicit way.
#include <cmath>
#include <vector>

#include "rt/basis.h"
#include "rt/mesh.h"
#include "rt_test.h"
#include "triangle_cases.h"
#include "triangle_implicit.h"
#include "triangle_range_cases.h"

using namespace rt;
using rt::test::str;

namespace {
constexpr real k_eps = std::numeric_limits<real>::epsilon();
const auto k_solution = [](const Ray& r, const Triangle& t, const Interval& i) { return implicit::intersect(r, t, i); };
// A triangle in the plane z = -2, counter-clockwise seen from +z (its front).
const Triangle k_front_facing{{-1, -1, -2}, {1, -1, -2}, {0, 1, -2}};
}  // namespace

// --- Exercise 1 ------------------------------------------------------------------------------

TEST_CASE("the supporting plane has the unit normal of the winding and passes through the corners", "[exercise][ch04]") {
  const Plane plane = supporting_plane(k_front_facing);
  INFO("hint: n = normalize((b - a) x (c - a)), d = n . a");
  CHECK(glm::length(plane.normal - vec3(0, 0, 1)) < 1e-15);
  CHECK(std::abs(plane.distance + 2) < 1e-15);
  const Plane flipped = supporting_plane({k_front_facing.a, k_front_facing.c, k_front_facing.b});
  CHECK(glm::length(flipped.normal - vec3(0, 0, -1)) < 1e-15);
  const Triangle oblique{{1, 2, 3}, {4, 0, 1}, {-2, 5, 2}};
  const Plane p = supporting_plane(oblique);
  CHECK(std::abs(glm::length(p.normal) - 1) < 4 * k_eps);
  for (const vec3& corner : {oblique.a, oblique.b, oblique.c}) CHECK(std::abs(glm::dot(p.normal, corner) - p.distance) < 1e-14);
}

TEST_CASE("a degenerate triangle has no supporting plane: its normal is zero", "[exercise][ch04]") {
  INFO("hint: a zero cross product cannot be normalized; return a zero normal instead of NaN");
  for (const Triangle& t : {Triangle{{1, 1, 1}, {1, 1, 1}, {2, 3, 4}}, Triangle{{0, 0, 0}, {1, 1, 1}, {3, 3, 3}}}) {
    const Plane plane = supporting_plane(t);
    CHECK(plane.normal == vec3(0, 0, 0));
  }
}

// --- Exercise 2 ------------------------------------------------------------------------------

TEST_CASE("the dominant axis is the one where the normal's absolute value is largest", "[exercise][ch04]") {
  INFO("hint: compare |n.x|, |n.y|, |n.z|: a normal pointing down -y has y as its dominant axis");
  CHECK(dominant_axis({0.9, 0.1, 0.3}) == 0);
  CHECK(dominant_axis({0.1, -0.9, 0.3}) == 1);
  CHECK(dominant_axis({-0.2, 0.3, -0.95}) == 2);
  CHECK(dominant_axis({0.5, 0.5, 0.1}) == 0);  // the first one on a tie
}

TEST_CASE("dropping an axis keeps the other two coordinates in cyclic order", "[exercise][ch04]") {
  const vec3 p{1, 2, 3};
  CHECK(drop_axis(p, 0) == vec2(2, 3));
  CHECK(drop_axis(p, 1) == vec2(3, 1));
  CHECK(drop_axis(p, 2) == vec2(1, 2));
}

// --- Exercise 3 ------------------------------------------------------------------------------

TEST_CASE("a 2D point is inside a triangle of either winding, on its edges too", "[exercise][ch04]") {
  const vec2 a{0, 0}, b{4, 0}, c{0, 4};
  INFO("hint: the three edge functions must all have the sign of the triangle's own area, "
       "which is negative for a clockwise triangle: do not assume counter-clockwise");
  for (bool clockwise : {false, true}) {
    INFO((clockwise ? "clockwise" : "counter-clockwise"));
    const auto inside = [&](vec2 p, real margin = 0) {
      return clockwise ? inside_triangle_2d(p, a, c, b, margin) : inside_triangle_2d(p, a, b, c, margin);
    };
    CHECK(inside({1, 1}));
    CHECK(inside({2, 0}));  // on an edge
    CHECK(inside({0, 4}));  // on a corner
    CHECK(inside({2, 2}));  // on the long edge
    CHECK_FALSE(inside({3, 3}));
    CHECK_FALSE(inside({-0.001, 1}));
    CHECK_FALSE(inside({1, -1e-12}));
    INFO("hint: the margin is a distance from each edge's line: compare the edge function with margin * |edge|");
    CHECK(inside({1, -0.5}, 0.6));
    CHECK_FALSE(inside({1, -0.5}, 0.4));
    CHECK(inside({2.5, 2.5}, 0.8));   // 0.707 from the long edge
    CHECK_FALSE(inside({2.5, 2.5}, 0.6));
  }
}

TEST_CASE("a degenerate 2D triangle contains nothing", "[exercise][ch04]") {
  INFO("hint: a triangle of zero area has no inside; check its area first");
  CHECK_FALSE(inside_triangle_2d({1, 1}, {0, 0}, {2, 2}, {4, 4}, 0));
  CHECK_FALSE(inside_triangle_2d({1, 1}, {1, 1}, {1, 1}, {1, 1}, 0.5));
}

// --- Exercise 4: regular cases -----------------------------------------------------------------

TEST_CASE("a ray through the triangle hits it with the plane's normal and barycentric weights", "[exercise][ch04]") {
  const HitResult hit = implicit::intersect({{0, 0, 0}, {0, 0, -1}}, k_front_facing, Interval::in_front());
  REQUIRE(hit.has_value());
  CHECK(std::abs(hit->t - 2) < 1e-15);
  CHECK(glm::length(hit->normal - vec3(0, 0, 1)) < 1e-15);
  CHECK(hit->front_face);
  INFO("hint: barycentric weights are the areas of the sub-triangles over the whole area");
  CHECK(glm::length(hit->barycentric - vec3(0.25, 0.25, 0.5)) < 1e-15);
}

TEST_CASE("a ray beside the triangle misses it, and one from behind hits the back face", "[exercise][ch04]") {
  CHECK_FALSE(implicit::intersect({{1, 1, 0}, {0, 0, -1}}, k_front_facing, Interval::in_front()));
  CHECK_FALSE(implicit::intersect({{0, 0, 0}, {0, 0, 1}}, k_front_facing, Interval::in_front()));  // behind the origin
  const HitResult back = implicit::intersect({{0, 0, -5}, {0, 0, 1}}, k_front_facing, Interval::in_front());
  REQUIRE(back.has_value());
  CHECK(std::abs(back->t - 3) < 1e-15);
  CHECK_FALSE(back->front_face);
  CHECK(glm::length(back->normal - vec3(0, 0, 1)) < 1e-15);
}

TEST_CASE("hits just inside each edge and vertex count, just outside they do not, from both sides", "[exercise][ch04]") {
  const Triangle t{{0.3, -0.2, 1.1}, {2.1, 0.4, 0.2}, {0.9, 1.8, -0.4}};
  const vec3 n = glm::normalize(glm::cross(t.b - t.a, t.c - t.a));
  const vec3 centroid = (t.a + t.b + t.c) / 3.0;
  const vec3 corners[3] = {t.a, t.b, t.c};
  for (real side : {1.0, -1.0})
    for (int i = 0; i < 3; ++i) {
      const vec3 corner = corners[i], next = corners[(i + 1) % 3];
      const vec3 edge_middle = (corner + next) / 2.0;
      for (const vec3& target : {corner, edge_middle}) {
        const vec3 inward = centroid - target;
        INFO("side " << side << ", " << (target == corner ? "vertex " : "edge ") << i);
        const auto shoot = [&](const vec3& at) {
          return implicit::intersect({at + side * 3.0 * n, -side * n}, t, Interval::in_front()).has_value();
        };
        CHECK(shoot(target + 1e-9 * inward));
        CHECK_FALSE(shoot(target - 1e-9 * inward));
      }
    }
}

TEST_CASE("the interval decides whether a triangle hit counts", "[exercise][ch04]") {
  const Ray ray{{0, 0, 0}, {0, 0, -1}};  // hits at exactly t = 2
  CHECK(implicit::intersect(ray, k_front_facing, Interval::closed(0, 2)));
  CHECK_FALSE(implicit::intersect(ray, k_front_facing, Interval::open(0, 2)));
  CHECK_FALSE(implicit::intersect(ray, k_front_facing, Interval::open(2, 5)));
}

TEST_CASE("barycentric weights sum to 1 and rebuild the hit point", "[exercise][ch04]") {
  Random rng(0x04ba);
  for (int i = 0; i < 2000; ++i) {
    const Triangle t{rng.in_cube(5), rng.in_cube(5), rng.in_cube(5)};
    const real beta = rng.uniform(0, 1), gamma = rng.uniform(0, 1 - beta);
    const vec3 target = (1 - beta - gamma) * t.a + beta * t.b + gamma * t.c;
    const vec3 origin = rng.in_cube(20);
    const HitResult hit = implicit::intersect({origin, target - origin}, t, Interval::closed(-k_infinity, k_infinity));
    if (!hit) continue;  // degenerate or parallel draws
    const vec3 w = hit->barycentric;
    CHECK(std::abs(w.x + w.y + w.z - 1) < 1e-12);
    CHECK(glm::length(w.x * t.a + w.y * t.b + w.z * t.c - hit->point) < 1e-9 * (1 + glm::length(hit->point)));
  }
}

TEST_CASE("a triangle standing upright is hit: the projection must drop the dominant axis", "[exercise][ch04]") {
  // In the plane y = 0 (normal along y): dropping x or z would flatten it to a line.
  const Triangle t{{0, 0, 0}, {0, 0, 1}, {1, 0, 0}};
  INFO("hint: drop the axis along which |normal| is largest; dropping another one squashes the triangle");
  CHECK(implicit::intersect({{0.3, 5, 0.2}, {0, -1, 0}}, t, Interval::in_front()));
  CHECK_FALSE(implicit::intersect({{0.3, 5, 0.8}, {0, -1, 0}}, t, Interval::in_front()));
}

// --- Hard cases ------------------------------------------------------------------------------

TEST_CASE("watertight: rays from inside a closed icosphere aimed at vertices and edges all hit", "[exercise][ch04]") {
  for (real offset : {0.0, 1e4, 1e6}) {
    const vec3 centre = offset * vec3(1, -1, 1);
    const Mesh mesh = icosphere(2, centre, 1);
    REQUIRE(is_closed(mesh));
    const std::vector<Ray> rays = seam_rays(mesh, centre, 4, 0x04ea);
    const int textbook = count_leaks(mesh, rays, intersect_implicit_textbook);
    const int solution = count_leaks(mesh, rays, k_solution);
    INFO("offset " << offset << ": leaks of " << rays.size() << " rays: textbook " << textbook << ", yours " << solution);
    CHECK(textbook > 0);
    INFO("hint: each triangle computes the hit point from its own plane, so neighbours disagree in the last "
         "bits at their shared edge; accept points up to the margin of k_seam_margin_ulps (triangle_implicit.h)");
    CHECK(solution == 0);
  }
}

TEST_CASE("degenerate triangles and rays in or parallel to the plane miss, never with NaN", "[exercise][ch04]") {
  const real nan = std::nan("");
  INFO("hint: a zero normal, a zero area, or n . dir = 0 all mean: no hit");
  const std::vector<std::pair<Ray, Triangle>> cases = {
      {{{0, 0, 5}, {0, 0, -1}}, {{0, 0, 0}, {0, 0, 0}, {1, 0, 0}}},     // two corners equal
      {{{0.5, 0, 5}, {0, 0, -1}}, {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}},   // collinear
      {{{-5, 0, -2}, {1, 0.1, 0}}, k_front_facing},                     // in the plane
      {{{-5, 0, -1}, {1, 0.1, 0}}, k_front_facing},                     // parallel
      {{{nan, 0, 0}, {0, 0, -1}}, k_front_facing},
      {{{0, 0, 0}, {0, 0, -k_infinity}}, k_front_facing},
      {{{0, 0, 0}, {0, 0, -1}}, {{-1, -1, -2}, {1, -1, nan}, {0, 1, -2}}},
  };
  for (const auto& [ray, triangle] : cases) {
    INFO("ray " << str(ray.origin) << " + t " << str(ray.direction));
    CHECK_FALSE(implicit::intersect(ray, triangle, Interval::closed(-k_infinity, k_infinity)));
  }
}

TEST_CASE("tiny and huge triangles are hit where they should be, near the origin and far from it", "[exercise][ch04]") {
  for (auto [size, offset] : {std::pair{1e-4, 0.0}, {1e-8, 0.0}, {1e-12, 0.0}, {1e6, 0.0}, {1e-4, 1e3}, {1e-8, 1e3}, {1e6, 1e3}}) {
    int wrong = 0;
    for (const TriangleProbe& p : scaled_triangle_probes(size, offset, 300, 0x0471))
      wrong += implicit::intersect(p.ray, p.triangle, Interval::in_front()).has_value() != p.inside;
    INFO("triangles of size " << size << " at distance " << offset << " from the origin: " << wrong << " wrong of 300");
    INFO("hint: no absolute epsilon: every tolerance must scale with the triangle's coordinates");
    CHECK(wrong == 0);
  }
}

// --- The whole range of double ---------------------------------------------------------------
// The contract allows triangles of any size below k_max_coordinate and directions of any
// length. The same scenes as at unit size, scaled by powers of two (exactly), must give the
// same answers scaled: t by 2^(m - k) for the scene scaled by 2^m and the direction by 2^k.

namespace {

// The lecture's method in plain double, without scaling: the model of the mistake this test
// looks for. The cross product of edges of 1e-200 is 1e-400, which is 0 (the triangle looks
// degenerate), and the 2D edge functions are as small.
HitResult unscaled_model(const Ray& ray, const Triangle& t) {
  const vec3 area_normal = glm::cross(t.b - t.a, t.c - t.a);
  if (area_normal == vec3(0)) return std::nullopt;
  const vec3 n = unit_vector_of(area_normal);
  const real approach = glm::dot(n, ray.direction);
  const real t_hit = glm::dot(n, t.a - ray.origin) / approach;
  if (!(t_hit > 0) || !std::isfinite(t_hit)) return std::nullopt;
  const vec3 point = ray.origin + t_hit * ray.direction;
  const int axis = dominant_axis(n);
  const vec2 p = drop_axis(point, axis), a = drop_axis(t.a, axis), b = drop_axis(t.b, axis), c = drop_axis(t.c, axis);
  const auto edge = [](const vec2& u, const vec2& v, const vec2& q) { return (v.x - u.x) * (q.y - u.y) - (v.y - u.y) * (q.x - u.x); };
  const real area = edge(a, b, c);
  if (area == 0) return std::nullopt;
  const vec3 w{edge(b, c, p) / area, edge(c, a, p) / area, edge(a, b, p) / area};
  if (!(w.x >= 0 && w.y >= 0 && w.z >= 0)) return std::nullopt;
  return Hit{t_hit, point, n, approach < 0, w};
}

}  // namespace

TEST_CASE("a triangle 1e144 large or 1e-271 small, along a direction up to 1e141 long or 1e-301 short, is hit as at unit size",
          "[exercise][ch04]") {
  const std::vector<test::UnitTriangleCase> unit_cases = test::unit_triangle_cases(0x04a11, 120);
  test::Failures failures("the same scene at another scale gives the same hit, scaled");
  for (const int m : test::k_range_scene_exponents)
    for (const int k : test::k_range_direction_exponents) {
      if (std::abs(m - k) > 1000) continue;  // t itself would leave double's range
      for (const test::UnitTriangleCase& unit : unit_cases) {
        const test::ScaledTriangleCase scaled = test::scaled_case(unit, m, k);
        const HitResult hit = implicit::intersect(scaled.ray, scaled.triangle, Interval::in_front());
        const real badness = test::range_badness(unit, scaled, hit);
        failures.record(badness <= test::k_range_tolerance, badness, [&] {
          std::string out = test::describe_range_case(unit, scaled, m, k, hit);
          const HitResult model = unscaled_model(scaled.ray, scaled.triangle);
          const bool same_as_model = model.has_value() == hit.has_value() &&
                                     (!hit || std::abs(model->t - hit->t) <= 1e-9 * std::abs(hit->t));
          if (const int power = test::power_of_two_off(scaled, hit))
            out += "hint: your t is 2^" + std::to_string(power) + " times the right one: a t' solved with a scaled "
                   "direction or scene, not scaled back? See docs/04_triangle_implicit.md#the-whole-range-of-double";
          else if (same_as_model)
            out += "hint: your answer is what the page's method gives unscaled: the cross product and the edge "
                   "functions are about |edge|^2 = 2^" + std::to_string(2 * m) + ", outside double's range "
                   "(2^-1074 to 2^1024) for tiny or huge triangles. Scale the edges (and the 2D points and the "
                   "margin) by 2^-e, 2^e the size of the edges (std::ilogb, std::ldexp: exact); see "
                   "docs/04_triangle_implicit.md#the-whole-range-of-double";
          else
            out += "hint: at unit size this case passes; something in your computation depends on the scale "
                   "(|dir| too: glm::length of a direction 1e-200 long is 0). See "
                   "docs/04_triangle_implicit.md#the-whole-range-of-double";
          return out;
        });
      }
    }
  INFO(failures.report());
  CHECK(failures.none());
}
