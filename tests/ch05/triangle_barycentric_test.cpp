// Chapter 05: barycentric coordinates and Cramer's rule.
#include <cmath>
#include <vector>

#include "moller_trumbore.h"
#include "rt/basis.h"
#include "rt/exact.h"
#include "rt/mesh.h"
#include "rt_test.h"
#include "triangle_barycentric.h"
#include "triangle_cases.h"
#include "../ch04/triangle_range_cases.h"

using namespace rt;
using rt::test::str;

namespace {
const auto k_solution = [](const Ray& r, const Triangle& t, const Interval& i) { return intersect(r, t, i); };
const Triangle k_front_facing{{-1, -1, -2}, {1, -1, -2}, {0, 1, -2}};  // in z = -2, front towards +z
}  // namespace

// --- Exercise 1 ------------------------------------------------------------------------------

TEST_CASE("the corners have weights (1,0,0), (0,1,0), (0,0,1) and the centroid a third each", "[exercise][ch05]") {
  const Triangle t{{1, 2, 3}, {4, 0, 1}, {-2, 5, 2}};
  INFO("hint: alpha = area(p, b, c) / area(a, b, c), and so on, with areas from cross products");
  CHECK(glm::length(*barycentric(t.a, t) - vec3(1, 0, 0)) < 1e-15);
  CHECK(glm::length(*barycentric(t.b, t) - vec3(0, 1, 0)) < 1e-15);
  CHECK(glm::length(*barycentric(t.c, t) - vec3(0, 0, 1)) < 1e-15);
  CHECK(glm::length(*barycentric((t.a + t.b + t.c) / 3.0, t) - vec3(1.0 / 3)) < 1e-15);
}

TEST_CASE("weights sum to 1 and rebuild the point, which is their affine combination", "[exercise][ch05]") {
  Random rng(0x05ba);
  for (int i = 0; i < 1000; ++i) {
    const Triangle t{rng.in_cube(10), rng.in_cube(10), rng.in_cube(10)};
    const vec3 w0{rng.uniform(-1, 2), rng.uniform(-1, 2), 0};
    const vec3 w{w0.x, w0.y, 1 - w0.x - w0.y};  // an affine combination, inside or not
    const vec3 p = w.x * t.a + w.y * t.b + w.z * t.c;
    const auto got = barycentric(p, t);
    REQUIRE(got.has_value());
    CHECK(std::abs(got->x + got->y + got->z - 1) < 1e-12);
    CHECK(glm::length(*got - w) < 1e-9);
  }
}

TEST_CASE("a point outside the triangle gets a negative weight for the corner it is away from", "[exercise][ch05]") {
  const Triangle t{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  INFO("hint: the areas must be SIGNED (along the normal (b - a) x (c - a)); an unsigned area "
       "(the length of a cross product) cannot tell inside from outside");
  const vec3 w = *barycentric({1, 1, 0}, t);  // beyond the edge bc
  CHECK(w.x < 0);
  CHECK(std::abs(w.x + 1) < 1e-15);
  const vec3 u = *barycentric({-0.5, 0.25, 0}, t);  // beyond the edge ca
  CHECK(u.y < 0);
}

TEST_CASE("a point off the plane gets the weights of its projection onto it", "[exercise][ch05]") {
  const Triangle t{{0, 0, 0}, {2, 0, 0}, {0, 2, 0}};
  const auto w = barycentric({0.5, 0.5, 7}, t);
  REQUIRE(w.has_value());
  CHECK(glm::length(*w - vec3(0.5, 0.25, 0.25)) < 1e-15);
}

TEST_CASE("a degenerate triangle has no barycentric coordinates", "[exercise][ch05]") {
  INFO("hint: a zero area cannot be divided by; return std::nullopt");
  CHECK_FALSE(barycentric({0, 0, 0}, {{0, 0, 0}, {1, 1, 1}, {2, 2, 2}}).has_value());
  CHECK_FALSE(barycentric({0, 0, 0}, {{1, 0, 0}, {1, 0, 0}, {1, 0, 0}}).has_value());
}

// --- Exercise 2: regular cases -----------------------------------------------------------------

TEST_CASE("Cramer's rule finds t, the point, the normal and the weights of a hit", "[exercise][ch05]") {
  const HitResult hit = intersect({{0, 0, 0}, {0, 0, -1}}, k_front_facing, Interval::in_front());
  INFO("hint: a sign error in one of Cramer's determinants turns an inside point outside");
  REQUIRE(hit.has_value());
  CHECK(std::abs(hit->t - 2) < 1e-15);
  CHECK(glm::length(hit->point - vec3(0, 0, -2)) < 1e-15);
  CHECK(glm::length(hit->normal - vec3(0, 0, 1)) < 1e-15);
  CHECK(hit->front_face);
  CHECK(glm::length(hit->barycentric - vec3(0.25, 0.25, 0.5)) < 1e-15);
}

TEST_CASE("a triangle behind the ray is missed, one seen from behind shows its back face", "[exercise][ch05]") {
  INFO("hint: t < 0 is behind the origin: check interval.contains(t)");
  CHECK_FALSE(intersect({{0, 0, 0}, {0, 0, 1}}, k_front_facing, Interval::in_front()));
  const HitResult back = intersect({{0, 0, -5}, {0, 0, 1}}, k_front_facing, Interval::in_front());
  REQUIRE(back.has_value());
  CHECK(std::abs(back->t - 3) < 1e-15);
  CHECK_FALSE(back->front_face);
}

TEST_CASE("just inside each edge and vertex is a hit, just outside is not, from both sides", "[exercise][ch05]") {
  const Triangle t{{0.3, -0.2, 1.1}, {2.1, 0.4, 0.2}, {0.9, 1.8, -0.4}};
  const vec3 n = glm::normalize(glm::cross(t.b - t.a, t.c - t.a));
  const vec3 centroid = (t.a + t.b + t.c) / 3.0;
  const vec3 corners[3] = {t.a, t.b, t.c};
  INFO("hint: inside means alpha, beta, gamma >= 0: beta >= 0, gamma >= 0 AND beta + gamma <= 1");
  for (real side : {1.0, -1.0})
    for (int i = 0; i < 3; ++i) {
      const vec3 edge_middle = (corners[i] + corners[(i + 1) % 3]) / 2.0;
      for (const vec3& target : {corners[i], edge_middle}) {
        INFO("side " << side << ", " << (target == corners[i] ? "vertex " : "edge ") << i);
        const vec3 inward = centroid - target;
        const auto shoot = [&](const vec3& at) { return intersect({at + side * 3.0 * n, -side * n}, t, Interval::in_front()).has_value(); };
        CHECK(shoot(target + 1e-9 * inward));
        CHECK_FALSE(shoot(target - 1e-9 * inward));
      }
    }
}

TEST_CASE("the interval decides whether the hit counts", "[exercise][ch05]") {
  const Ray ray{{0, 0, 0}, {0, 0, -1}};
  CHECK(intersect(ray, k_front_facing, Interval::closed(0, 2)));
  CHECK_FALSE(intersect(ray, k_front_facing, Interval::open(0, 2)));
  CHECK_FALSE(intersect(ray, k_front_facing, Interval::open(2, 5)));
}

TEST_CASE("Cramer's rule and the implicit method agree on many random rays", "[exercise][ch05]") {
  Random rng(0x05a9);
  int hits = 0, disagreements = 0;
  for (int i = 0; i < 20000; ++i) {
    const Triangle t{rng.in_cube(5), rng.in_cube(5), rng.in_cube(5)};
    const vec3 origin = rng.in_cube(20);
    const vec3 target = (t.a + t.b + t.c) / 3.0 + rng.in_cube(3);
    const Ray ray{origin, target - origin};
    const HitResult cramer = intersect(ray, t, Interval::in_front());
    const HitResult implicit = implicit::intersect(ray, t, Interval::in_front());
    const auto exact = reference_triangle_hit(ray, t);
    // Where the reference puts the line within 1e-9 of an edge, a one-ulp seam margin may decide.
    if (exact && std::min({real(exact->alpha), real(exact->beta), real(exact->gamma)}) > -1e-9 &&
        std::min({real(exact->alpha), real(exact->beta), real(exact->gamma)}) < 1e-9)
      continue;
    if (cramer.has_value() != implicit.has_value()) {
      ++disagreements;
      continue;
    }
    if (!cramer) continue;
    ++hits;
    CHECK(std::abs(cramer->t - implicit->t) <= 1e-12 * std::abs(cramer->t));
    CHECK(glm::length(cramer->barycentric - implicit->barycentric) < 1e-9);
    CHECK(cramer->front_face == implicit->front_face);
  }
  CHECK(disagreements == 0);
  CHECK(hits > 2000);
}

// --- Hard cases ------------------------------------------------------------------------------

TEST_CASE("watertight: rays from inside a closed icosphere aimed at vertices and edges all hit (Cramer)", "[exercise][ch05]") {
  for (real offset : {0.0, 1e4, 1e6}) {
    const vec3 centre = offset * vec3(1, -1, 1);
    const Mesh mesh = icosphere(2, centre, 1);
    const std::vector<Ray> rays = seam_rays(mesh, centre, 4, 0x04ea);
    const int moller_trumbore = count_leaks(mesh, rays, intersect_moller_trumbore);
    const int solution = count_leaks(mesh, rays, k_solution);
    INFO("offset " << offset << ": leaks of " << rays.size() << " rays: Moller-Trumbore " << moller_trumbore
                   << ", yours " << solution);
    CHECK(moller_trumbore > 0);
    INFO("hint: expand Cramer's determinants around the ray's origin (a = A - o, ...): neighbours then share "
         "each edge's triple product exactly; use rt::triple_product_adaptive so that its sign is right at vertices");
    CHECK(solution == 0);
  }
}

TEST_CASE("degenerate triangles and rays in or parallel to the plane miss, never with NaN (Cramer)", "[exercise][ch05]") {
  const real nan = std::nan("");
  INFO("hint: a zero determinant means parallel or degenerate: no hit; also check t is finite");
  const std::vector<std::pair<Ray, Triangle>> cases = {
      {{{0, 0, 5}, {0, 0, -1}}, {{0, 0, 0}, {0, 0, 0}, {1, 0, 0}}},
      {{{0.5, 0, 5}, {0, 0, -1}}, {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}},
      {{{-5, 0, -2}, {1, 0.1, 0}}, k_front_facing},
      {{{-5, 0, -1}, {1, 0.1, 0}}, k_front_facing},
      {{{nan, 0, 0}, {0, 0, -1}}, k_front_facing},
      {{{0, 0, 0}, {0, 0, -k_infinity}}, k_front_facing},
      {{{0, 0, 0}, {0, 0, -1}}, {{-1, -1, -2}, {1, -1, nan}, {0, 1, -2}}},
  };
  for (const auto& [ray, triangle] : cases) {
    INFO("ray " << str(ray.origin) << " + t " << str(ray.direction));
    CHECK_FALSE(intersect(ray, triangle, Interval::closed(-k_infinity, k_infinity)));
  }
}

TEST_CASE("tiny and huge triangles are hit where they should be: no absolute epsilon", "[exercise][ch05]") {
  int moller_trumbore_wrong = 0;
  for (auto [size, offset] : {std::pair{1e-4, 0.0}, {1e-8, 0.0}, {1e-12, 0.0}, {1e6, 0.0}, {1e-4, 1e3}, {1e-8, 1e3}, {1e6, 1e3}}) {
    int wrong = 0;
    for (const TriangleProbe& p : scaled_triangle_probes(size, offset, 300, 0x0571)) {
      wrong += intersect(p.ray, p.triangle, Interval::in_front()).has_value() != p.inside;
      moller_trumbore_wrong += intersect_moller_trumbore(p.ray, p.triangle, Interval::in_front()).has_value() != p.inside;
    }
    INFO("triangles of size " << size << " at distance " << offset << ": " << wrong << " wrong of 300");
    INFO("hint: never compare a determinant with an absolute epsilon: its size is that of the triangle");
    CHECK(wrong == 0);
  }
  CHECK(moller_trumbore_wrong > 100);  // the paper's EPSILON = 1e-6 misses every small triangle
}

TEST_CASE("seams made elsewhere: a box's flat diagonals and a quad's diagonal let no ray through", "[exercise][ch05]") {
  // Coplanar neighbours (no angle at the seam), rays from inside the box and from outside at
  // grazing angles, the box near the origin and far from it.
  Random rng(0x05b0);
  for (real offset : {0.0, 1e5}) {
    const vec3 lo = offset * vec3(1, 1, -1), hi = lo + vec3(2, 3, 1.5);
    const Mesh mesh = box(lo, hi);
    const vec3 centre = (lo + hi) / 2.0;
    std::vector<Ray> rays = seam_rays(mesh, centre, 50, 0x05b1);
    INFO("box at offset " << offset);
    CHECK(count_leaks(mesh, rays, k_solution) == 0);
    CHECK(count_leaks(mesh, rays, [](const Ray& r, const Triangle& t, const Interval& i) { return implicit::intersect(r, t, i); }) == 0);
  }
  const Mesh q = quad({-1, -1, 0}, {2, 0, 0}, {0, 2, 0});
  int leaks = 0;
  for (int i = 0; i < 2000; ++i) {
    const real s = rng.uniform(0, 1);
    const vec3 on_diagonal = (1 - s) * q.vertices[0] + s * q.vertices[2];
    const vec3 from = on_diagonal + vec3(rng.uniform(-5, 5), rng.uniform(-5, 5), std::pow(10.0, rng.uniform(-6, 1)));
    leaks += !intersect_mesh({from, on_diagonal - from}, q, Interval::in_front(), k_solution);
  }
  CHECK(leaks == 0);
}

// --- The whole range of double ---------------------------------------------------------------
// The contract allows triangles of any size below k_max_coordinate and directions of any
// length. The same scenes as at unit size, scaled by powers of two (exactly), must give the
// same answers scaled: t by 2^(m - k) for the scene scaled by 2^m and the direction by 2^k.
// (The scenes are chapter 04's: tests/ch04/triangle_range_cases.h.)

namespace {

// Cramer's rule as the page writes it, in plain double without scaling: the model of the
// mistake this test looks for. w = d.(b x c) is about |d| |b| |c| and n.(A - o) about
// |edge|^2 |A - o|: 1e-400 is 0 and 1e400 infinite.
HitResult unscaled_model(const Ray& ray, const Triangle& t) {
  const vec3& d = ray.direction;
  const vec3 a = t.a - ray.origin, b = t.b - ray.origin, c = t.c - ray.origin;
  const real w_a = triple_product_adaptive(d, b, c), w_b = triple_product_adaptive(d, c, a),
             w_c = triple_product_adaptive(d, a, b);
  if ((w_a < 0 || w_b < 0 || w_c < 0) && (w_a > 0 || w_b > 0 || w_c > 0)) return std::nullopt;
  const real determinant = w_a + w_b + w_c;
  if (!(determinant != 0) || !std::isfinite(determinant)) return std::nullopt;
  const vec3 n = glm::cross(t.b - t.a, t.c - t.a);
  const real approach = dot_adaptive(n, d);
  const real t_hit = dot_adaptive(n, a) / approach;
  if (!(t_hit > 0) || !std::isfinite(t_hit)) return std::nullopt;
  return Hit{t_hit, ray.origin + t_hit * d, unit_vector_of(n), approach < 0, vec3(w_a, w_b, w_c) / determinant};
}

}  // namespace

TEST_CASE("a triangle 1e144 large or 1e-271 small, along a direction up to 1e141 long or 1e-301 short, is hit as at unit size (Cramer)",
          "[exercise][ch05]") {
  const std::vector<test::UnitTriangleCase> unit_cases = test::unit_triangle_cases(0x05a11, 120);
  test::Failures failures("the same scene at another scale gives the same hit, scaled");
  for (const int m : test::k_range_scene_exponents)
    for (const int k : test::k_range_direction_exponents) {
      if (std::abs(m - k) > 1000) continue;  // t itself would leave double's range
      for (const test::UnitTriangleCase& unit : unit_cases) {
        const test::ScaledTriangleCase scaled = test::scaled_case(unit, m, k);
        const HitResult hit = intersect(scaled.ray, scaled.triangle, Interval::in_front());
        const real badness = test::range_badness(unit, scaled, hit);
        failures.record(badness <= test::k_range_tolerance, badness, [&] {
          std::string out = test::describe_range_case(unit, scaled, m, k, hit);
          const HitResult model = unscaled_model(scaled.ray, scaled.triangle);
          const bool same_as_model = model.has_value() == hit.has_value() &&
                                     (!hit || std::abs(model->t - hit->t) <= 1e-9 * std::abs(hit->t));
          if (const int power = test::power_of_two_off(scaled, hit))
            out += "hint: your t is 2^" + std::to_string(power) + " times the right one: the scaled problem's t'? "
                   "With d' = d 2^-k and A - o, B - o, C - o scaled by 2^-m, t = t' 2^(m - k); see "
                   "docs/05_triangle_barycentric.md#the-whole-range-of-double";
          else if (same_as_model)
            out += "hint: your answer is what the page's formulas give unscaled: w = d.(b x c) is about |d| |b| |c| = "
                   "2^" + std::to_string(k + 2 * m) + " and n.(A - o) about 2^" + std::to_string(3 * m) +
                   ", beyond double's range (2^-1074 to 2^1024). Scale d, the corners minus o and the edges by "
                   "powers of two (std::ilogb, std::ldexp: exact, and the signs stay antisymmetric), then "
                   "t = t' 2^(m - k); see docs/05_triangle_barycentric.md#the-whole-range-of-double";
          else
            out += "hint: at unit size this case passes; something in your computation depends on the scale. See "
                   "docs/05_triangle_barycentric.md#the-whole-range-of-double";
          return out;
        });
      }
    }
  INFO(failures.report());
  CHECK(failures.none());
}

TEST_CASE("barycentric coordinates in a triangle 1e144 large or 1e-271 small are those at unit size", "[exercise][ch05]") {
  const std::vector<test::UnitTriangleCase> unit_cases = test::unit_triangle_cases(0x05b11, 60);
  test::Failures failures("the same point and triangle at another scale have the same weights");
  for (const int m : test::k_range_scene_exponents)
    for (const test::UnitTriangleCase& unit : unit_cases) {
      // The ray's point at its reference t (on the plane up to rounding), and one off the plane.
      const vec3 on_plane = unit.ray.origin + unit.t * unit.ray.direction;
      for (const vec3& point : {on_plane, on_plane + 0.5 * unit.normal}) {
        const vec3 expected = unit.weights;
        const vec3 p = scale_by_power_of_two(point, m);
        const Triangle& u = unit.triangle;
        const Triangle t{scale_by_power_of_two(u.a, m), scale_by_power_of_two(u.b, m), scale_by_power_of_two(u.c, m)};
        const auto got = barycentric(p, t);
        const real badness = got ? glm::length(*got - expected) : k_infinity;
        failures.record(badness <= test::k_range_tolerance, std::isnan(badness) ? k_infinity : badness, [&] {
          std::ostringstream out;
          out << "  scene scaled by 2^" << m << ": point " << str(p) << ", triangle " << str(t.a) << ", " << str(t.b)
              << ", " << str(t.c) << "\n  expected " << str(expected) << "\n  got      "
              << (got ? str(*got) : std::string("std::nullopt")) << "\n";
          out << "hint: n.n is about |edge|^4 = 2^" << 4 * m << ", beyond double's range (2^-1074 to 2^1024) for "
              << "edges beyond about 1e77 or below 1e-81: scale the edges and each pair of vectors of a signed area "
              << "by powers of two (exact), and the weights back by the difference of the exponents; see "
              << "docs/05_triangle_barycentric.md#the-whole-range-of-double";
          return out.str();
        });
      }
    }
  INFO(failures.report());
  CHECK(failures.none());
}

TEST_CASE("watertight at every scale: an icosphere 1e-271 small or 1e135 large, along short and long directions",
          "[exercise][ch05]") {
  for (const int e : {-900, 450}) {
    const real radius = std::ldexp(1.0, e);
    const Mesh mesh = icosphere(2, {0, 0, 0}, radius);
    for (const int k : {-300 - e, 0}) {  // directions about 2^-300 / radius and about 1 long
      std::vector<Ray> rays = seam_rays(mesh, {0, 0, 0}, 4, 0x04ea);
      for (Ray& ray : rays) ray.direction = scale_by_power_of_two(ray.direction, k);
      const int leaks = count_leaks(mesh, rays, k_solution);
      INFO("icosphere of radius 2^" << e << ", directions scaled by 2^" << k << ": " << leaks << " of " << rays.size()
                                    << " rays leak");
      INFO("hint: scale each triangle's corners minus o and d by powers of two only (exact): then every w is the "
           "unscaled one times 2^-(k + 2m), with the same sign, and neighbours still agree; see "
           "docs/05_triangle_barycentric.md#the-whole-range-of-double");
      CHECK(leaks == 0);
    }
  }
}
