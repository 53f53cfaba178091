// Chapter 02: ray-sphere. Regular cases first, then the hard cases, each run against the
// textbook formula too, which must really fail it (otherwise the case is not hard).
#include <cmath>
#include <sstream>
#include <vector>

#include "rt_test.h"
#include "sphere.h"
#include "sphere_cases.h"

using namespace rt;
using rt::test::Failures;
using rt::test::num;
using rt::test::str;

namespace {

constexpr real k_eps = std::numeric_limits<real>::epsilon();

const char* const k_hint_far_root = "hint: take the NEAR root first; the far one only when the near one is outside the interval";

}  // namespace

// --- Regular cases ---------------------------------------------------------------------------

TEST_CASE("a ray aimed at the centre hits the near side at its distance minus the radius", "[exercise][ch02]") {
  const Sphere sphere{{0, 0, 0}, 2};
  const HitResult hit = intersect({{0, 0, 5}, {0, 0, -1}}, sphere, Interval::in_front());
  {
    INFO("hint: a = d.d, b = 2 f.d, c = f.f - r^2; check the factor 2 in b (or b / 2 in the half-b form)");
    REQUIRE(hit.has_value());
    INFO("t = " << hit->t << ", expected 3");
    INFO(k_hint_far_root);
    CHECK(std::abs(hit->t - 3) < 1e-14);
  }
  CHECK(glm::length(hit->point - vec3(0, 0, 2)) < 1e-14);
  CHECK(glm::length(hit->normal - vec3(0, 0, 1)) < 1e-14);
  CHECK(hit->front_face);
}

TEST_CASE("a ray that passes beside the sphere misses it", "[exercise][ch02]") {
  const Sphere sphere{{0, 0, 0}, 1};
  CHECK_FALSE(intersect({{1.5, 0, 5}, {0, 0, -1}}, sphere, Interval::in_front()));
  CHECK_FALSE(intersect({{0, 0, 5}, {0, 1, 0}}, sphere, Interval::in_front()));
}

TEST_CASE("a ray tangent to the sphere touches it once", "[exercise][ch02]") {
  const Sphere sphere{{0, 0, 0}, 2};
  const HitResult hit = intersect({{2, 0, 5}, {0, 0, -1}}, sphere, Interval::in_front());
  INFO("hint: a discriminant of exactly 0 is a (double) hit, not a miss: test D >= 0");
  REQUIRE(hit.has_value());
  CHECK(std::abs(hit->t - 5) < 1e-12);
  CHECK(glm::length(hit->normal - vec3(1, 0, 0)) < 1e-12);
}

TEST_CASE("a ray that starts inside the sphere hits the far side from within", "[exercise][ch02]") {
  const Sphere sphere{{1, 1, 1}, 3};
  const HitResult hit = intersect({{1, 1, 2}, {0, 0, 1}}, sphere, Interval::in_front());
  INFO("hint: from inside, the near root is behind the origin (t < 0): then take the far root");
  REQUIRE(hit.has_value());
  CHECK(std::abs(hit->t - 2) < 1e-14);
  CHECK(glm::length(hit->point - vec3(1, 1, 4)) < 1e-14);
  INFO("hint: the normal points outward also when the ray leaves; front_face says it leaves");
  CHECK(glm::length(hit->normal - vec3(0, 0, 1)) < 1e-14);
  CHECK_FALSE(hit->front_face);
}

TEST_CASE("a sphere behind the ray is missed", "[exercise][ch02]") {
  const Sphere sphere{{0, 0, 0}, 1};
  INFO("hint: both roots are negative, so both points are behind the origin: a negative t is no hit");
  CHECK_FALSE(intersect({{0, 0, 5}, {0, 0, 1}}, sphere, Interval::in_front()));
  CHECK_FALSE(intersect({{0, 0, 1.5}, {0, 0.01, 1}}, sphere, Interval::in_front()));
}

TEST_CASE("the interval's ends decide: open ends exclude, closed ends include, a far end cuts off", "[exercise][ch02]") {
  // Origin 5 from the centre of a sphere of radius 2: the roots are exactly 3 and 7.
  const Sphere sphere{{0, 0, 0}, 2};
  const Ray ray{{0, 0, 5}, {0, 0, -1}};
  INFO("hint: accept a root only if interval.contains(t); try the near root, then the far one");
  CHECK(intersect(ray, sphere, Interval::closed(0, 3)).has_value());
  CHECK_FALSE(intersect(ray, sphere, Interval::open(0, 3)).has_value());
  CHECK_FALSE(intersect(ray, sphere, Interval::open(0, 2.5)).has_value());
  const HitResult far_side = intersect(ray, sphere, Interval::open(3, 10));
  REQUIRE(far_side.has_value());
  CHECK(far_side->t == 7);
  CHECK_FALSE(far_side->front_face);
  CHECK(intersect(ray, sphere, Interval::closed_open(7, 8)).has_value());
  CHECK_FALSE(intersect(ray, sphere, Interval::open(7, 8)).has_value());
  CHECK_FALSE(intersect(ray, sphere, Interval::open(3.5, 6.5)).has_value());
}

TEST_CASE("the direction need not be unit length: t scales, the hit point does not", "[exercise][ch02]") {
  const Sphere sphere{{0.5, -0.25, -4}, 1.5};
  const Ray unit_ray{{0, 0, 0}, glm::normalize(vec3(0.1, -0.05, -1))};
  const HitResult reference = intersect(unit_ray, sphere, Interval::in_front());
  REQUIRE(reference.has_value());
  for (real scale : {1e-3, 0.37, 3.0, 1e5}) {
    const HitResult hit = intersect({unit_ray.origin, scale * unit_ray.direction}, sphere, Interval::in_front());
    INFO("direction scaled by " << scale);
    INFO("hint: with a direction that is not unit length, a = d.d is not 1; keep it in the formula");
    REQUIRE(hit.has_value());
    CHECK(std::abs(hit->t * scale - reference->t) <= 1e-14 * reference->t);
    CHECK(glm::length(hit->point - reference->point) <= 1e-14);
  }
}

TEST_CASE("the normal is the outward unit vector at the hit point", "[exercise][ch02]") {
  const Sphere sphere{{3, -2, 1}, 2.5};
  Random rng(0x02a11);
  for (int i = 0; i < 500; ++i) {
    const Ray ray = ray_with_impact(sphere.center + 10.0 * rng.unit_vector(), sphere, rng.uniform(0, 2.4), rng);
    const HitResult hit = intersect(ray, sphere, Interval::in_front());
    REQUIRE(hit.has_value());
    INFO("hint: the normal is (point - center) / radius: unit length and pointing outward");
    CHECK(std::abs(glm::length(hit->normal) - 1) < 1e-14);
    CHECK(glm::dot(hit->normal, hit->point - sphere.center) > 0);
    CHECK(glm::dot(hit->normal, ray.direction) < 0);  // the ray came from outside
    CHECK(hit->front_face);
  }
}

// --- Hard cases ------------------------------------------------------------------------------
// Each set comes from sphere_cases.h, with its reference answer in double-double; each test
// also runs the textbook formula, which must really fail the case (otherwise it is not hard).

namespace {
const auto k_solution = [](const Ray& r, const Sphere& s, const Interval& i) { return intersect(r, s, i); };

const char* const k_hint_near_surface =
    "hint: near the surface c = f.f - r^2 cancels (compute it with rt::power_of_point), and so does "
    "-b + sqrt(D) (take the root without cancellation, q = -(b + sign(b) sqrt(D)), then t = c / q)";
}  // namespace

TEST_CASE("a small sphere far away: hit or miss is decided right over the whole silhouette", "[exercise][ch02]") {
  for (auto [distance, radius] : {std::pair{1e6, 1e-3}, {1e8, 1.0}, {1e4, 1e-5}}) {
    INFO("sphere of radius " << radius << " at distance " << distance);
    const auto cases = far_sphere_cases(distance, radius, 2000, 0x02f4a);
    const int textbook = wrong_decisions(cases, intersect_textbook);
    const int solution = wrong_decisions(cases, k_solution);
    INFO("wrong decisions of 2000: textbook " << textbook << ", yours " << solution);
    CHECK(textbook > 20);  // the textbook formula really fails here
    INFO("hint: b^2 - 4ac subtracts two numbers of size |f|^4 to get one of size r^2 |f|^2; compute the "
         "discriminant as a (r^2 - |l|^2) with l = f - (f.d / d.d) d (Hearn and Baker)");
    CHECK(solution == 0);
  }
}

TEST_CASE("a small sphere far away: t is accurate relative to the radius", "[exercise][ch02]") {
  std::vector<SphereCase> cases;
  for (const SphereCase& c : far_sphere_cases(1e6, 1e-3, 4000, 0x02f4b))
    if (c.impact < 0.99) cases.push_back(c);  // at the silhouette t itself is ill-conditioned
  real worst_textbook = 0, worst_solution = 0;
  for (const SphereCase& c : cases) {
    const real length = glm::length(c.ray.direction);
    const auto error = [&](const HitResult& h) { return h ? std::abs(h->t - c.t_near) * length / c.sphere.radius : 0.0; };
    worst_textbook = std::max(worst_textbook, error(intersect_textbook(c.ray, c.sphere, Interval::in_front())));
    worst_solution = std::max(worst_solution, error(intersect(c.ray, c.sphere, Interval::in_front())));
  }
  INFO("largest |t - exact| |d| / r over the hits: textbook " << worst_textbook << ", yours " << worst_solution);
  CHECK(worst_textbook > 1e-2);
  INFO("hint: the error in the discriminant moves t by sqrt(error): use Hearn and Baker's discriminant");
  // t is about 1e6: one ulp of it is 1.2e-10, that is 1.2e-7 of the radius.
  CHECK(worst_solution < 1e-5);
}

TEST_CASE("a ray that starts a hair off the surface hits it at the right tiny distance", "[exercise][ch02]") {
  std::vector<SphereCase> cases;
  for (real scale : {1.0, 1e4})
    for (real hair : {1e-6, 1e-9, 1e-12}) {
      const auto some = near_surface_cases(scale, hair, 300, 0x02ba1);
      cases.insert(cases.end(), some.begin(), some.end());
    }
  const real textbook = worst_relative_error(cases, false, intersect_textbook);
  const real solution = worst_relative_error(cases, false, k_solution);
  INFO("relative error of the near t: textbook " << textbook << ", yours " << solution);
  CHECK(textbook > 1e-6);
  INFO(k_hint_near_surface);
  CHECK(solution < 1e-12);
}

TEST_CASE("a ray that starts on the surface finds the surface at its origin and the far side beyond", "[exercise][ch02]") {
  // The rounded origin is a little inside or outside; the reference knows which.
  const auto cases = near_surface_cases(10, 0, 1000, 0x02ba2);
  const real textbook = worst_relative_error(cases, false, intersect_textbook);
  const real solution = worst_relative_error(cases, false, k_solution);
  INFO("relative error of the tiny near t: textbook " << textbook << ", yours " << solution);
  CHECK(textbook > 1e-2);
  INFO(k_hint_near_surface);
  CHECK(solution < 1e-9);
  INFO("hint: the far root must not be disturbed by the near one");
  CHECK(worst_relative_error(cases, true, k_solution) < 1e-13);
}

TEST_CASE("a huge sphere as the ground, seen from close by, is hit at the right distance", "[exercise][ch02]") {
  std::vector<SphereCase> cases;
  for (real radius : {1e6, 6.4e6 /* the Earth, in metres */, 1e9}) {
    const auto some = ground_cases(radius, 500, 0x02a7d);
    cases.insert(cases.end(), some.begin(), some.end());
  }
  const real textbook = worst_relative_error(cases, false, intersect_textbook);
  const real solution = worst_relative_error(cases, false, k_solution);
  INFO("relative error of the distance to the ground: textbook " << textbook << ", yours " << solution);
  CHECK(textbook > 1e-9);
  INFO(k_hint_near_surface);
  CHECK(solution < 1e-12);
}

TEST_CASE("grazing rays from far away: hit or miss is decided right a hair inside and outside", "[exercise][ch02]") {
  const auto cases = grazing_cases(4000, 0x026a2);
  const int textbook = wrong_decisions(cases, intersect_textbook);
  const int solution = wrong_decisions(cases, k_solution);
  INFO("wrong decisions of 4000: textbook " << textbook << ", yours " << solution);
  CHECK(textbook > 50);
  INFO("hint: at the silhouette D is the difference of two large numbers; compute it as a (r - |l|)(r + |l|)");
  CHECK(solution == 0);
}

TEST_CASE("NaN, infinity and degenerate spheres give a miss, never a NaN hit", "[exercise][ch02]") {
  const real nan = std::nan(""), inf = k_infinity;
  const Sphere unit{{0, 0, 0}, 1};
  const Ray good{{0, 0, 5}, {0, 0, -1}};
  const std::vector<std::pair<Ray, Sphere>> bad = {
      {{{nan, 0, 5}, {0, 0, -1}}, unit},        {{{0, 0, 5}, {0, nan, -1}}, unit},
      {{{0, 0, inf}, {0, 0, -1}}, unit},        {{{0, 0, 5}, {0, 0, -inf}}, unit},
      {{{0, 0, 5}, {0, 0, 0}}, unit},           {good, {{0, 0, 0}, 0}},
      {good, {{0, 0, 0}, -1}},                  {good, {{0, 0, 0}, nan}},
      {good, {{0, 0, 0}, inf}},                 {good, {{nan, 0, 0}, 1}},
      {good, {{0, 0, -inf}, 1}},                {{{0, 0, 5}, {0, 0, -1e200}}, unit},
      {{{0, 0, 1e300}, {0, 0, -1}}, unit},      {good, {{0, 0, 0}, 1e151}},
  };
  INFO("hint: check the input first (radius > 0, finite numbers, d.d > 0), and that t is finite");
  for (const auto& [ray, sphere] : bad)
    for (const Interval& interval : {Interval::in_front(), Interval::closed(-inf, inf), Interval::closed(0, inf)}) {
      INFO("ray " << str(ray.origin) << " + t " << str(ray.direction) << ", sphere " << str(sphere.center) << " r "
                  << sphere.radius);
      const HitResult hit = intersect(ray, sphere, interval);
      CHECK_FALSE(hit.has_value());
    }
}

TEST_CASE("random rays at every scale: hits lie on the surface, normals face out, t is the nearest", "[exercise][ch02]") {
  Random rng(0x02d0e);
  int hits = 0;
  for (int i = 0; i < 20000; ++i) {
    const real scale = std::pow(10.0, rng.uniform(-3, 6));
    const Sphere sphere{scale * vec3(rng.uniform(-10, 10), rng.uniform(-10, 10), rng.uniform(-10, 10)),
                        scale * rng.uniform(0.1, 3)};
    const vec3 origin = scale * vec3(rng.uniform(-20, 20), rng.uniform(-20, 20), rng.uniform(-20, 20));
    const Ray ray = ray_with_impact(origin, sphere, sphere.radius * rng.uniform(0, 1.3), rng);
    const Ray scaled{ray.origin, ray.direction * std::pow(10.0, rng.uniform(-3, 3))};
    const SphereCase exact = reference_case(scaled, sphere);
    const HitResult hit = intersect(scaled, sphere, Interval::in_front());
    INFO("case " << i << ": ray " << str(scaled.origin) << " + t " << str(scaled.direction) << ", sphere "
                 << str(sphere.center) << " r " << sphere.radius);
    if (std::abs(exact.impact - 1) < 1e-9) continue;  // too close to the silhouette to call
    const bool expected = exact.hit && (exact.t_near > 0 || exact.t_far > 0);
    REQUIRE(hit.has_value() == expected);
    if (!hit) continue;
    ++hits;
    // Everything is computed from coordinates of size |center| + r and |origin|.
    const real magnitude = glm::length(sphere.center) + sphere.radius + glm::length(scaled.origin);
    CHECK(std::abs(glm::length(hit->point - sphere.center) - sphere.radius) <= 64 * k_eps * magnitude);
    CHECK(std::abs(glm::length(hit->normal) - 1) <= 4 * k_eps);
    CHECK(glm::dot(hit->normal, hit->point - sphere.center) > 0);
    INFO(k_hint_far_root);
    const real expected_t = exact.t_near > 0 ? exact.t_near : exact.t_far;
    CHECK(std::abs(hit->t - expected_t) * glm::length(scaled.direction) <= 1e-6 * sphere.radius + 64 * k_eps * magnitude);
    CHECK(hit->front_face == (exact.t_near > 0));
  }
  CHECK(hits > 5000);
}

// --- The whole range of double ---------------------------------------------------------------
// The contract allows any direction length and any size below k_max_coordinate. The same
// scenes as at unit size, scaled by powers of two (exactly), must give the same answers
// scaled: t by 2^(m - k) for the scene scaled by 2^m and the direction by 2^k.

namespace {

// The stable formula of the page in plain double, without scaling: the model of the mistake
// this test looks for (a r^2 = |d|^2 r^2 leaves double's range).
HitResult unscaled_model(const Ray& ray, const Sphere& sphere) {
  const vec3 f = ray.origin - sphere.center, d = ray.direction;
  const real a = glm::dot(d, d), b = glm::dot(f, d), r = sphere.radius;
  const vec3 l = f - (b / a) * d;
  const real l_length = glm::length(l);
  const real discriminant = a * ((r - l_length) * (r + l_length));
  if (!(a > 0) || !(discriminant >= 0)) return std::nullopt;
  const real q = -(b + std::copysign(std::sqrt(discriminant), b));
  real t1 = q / a, t2 = q != 0 ? (glm::dot(f, f) - r * r) / q : t1;
  if (t1 > t2) std::swap(t1, t2);
  const real t = t1 > 0 ? t1 : t2;
  if (!(t > 0) || !std::isfinite(t)) return std::nullopt;
  return Hit{t, ray.origin + t * d, vec3(0), t1 > 0};
}

// Unit-sized scenes of every kind the chapter has: outside and hitting, outside and missing,
// inside, and a hair (1e-9 r) off the surface, where c cancels. Radii and directions of
// general length, no axis-aligned rays.
std::vector<SphereCase> unit_sized_cases(Random& rng) {
  std::vector<SphereCase> cases;
  for (int i = 0; i < 60; ++i) {
    const Sphere sphere{rng.in_cube(3), rng.uniform(0.3, 2)};
    const vec3 outside = sphere.center + sphere.radius * rng.uniform(1.5, 6) * rng.unit_vector();
    const real impact = i % 3 == 2 ? rng.uniform(1.05, 1.5) : rng.uniform(0, 0.95);
    Ray ray = ray_with_impact(outside, sphere, impact * sphere.radius, rng);
    ray.direction *= rng.uniform(0.3, 3) / glm::length(ray.direction);
    cases.push_back(reference_case(ray, sphere));
    const vec3 inside = sphere.center + sphere.radius * rng.uniform(0, 0.9) * rng.unit_vector();
    cases.push_back(reference_case({inside, rng.uniform(0.3, 3) * rng.unit_vector()}, sphere));
  }
  const auto near_surface = near_surface_cases(1, 1e-9, 40, 0x02ba3);
  cases.insert(cases.end(), near_surface.begin(), near_surface.end());
  return cases;
}

// t relative to the reference, and the normal: what double gives at unit size, with room.
constexpr real k_range_t_tolerance = 1e-12;
constexpr real k_range_normal_tolerance = 1e-12;

}  // namespace

TEST_CASE("a sphere 1e144 large or 1e-144 small, along a direction up to 1e141 long or 1e-301 short, is hit as at unit size",
          "[exercise][ch02]") {
  Random rng(0x02e10);
  const std::vector<SphereCase> unit_cases = unit_sized_cases(rng);
  // 2^478 = 7.8e143 and 2^-478: coordinates of up to 10 stay below k_max_coordinate = 1e150.
  const int scene_exponents[] = {-478, -332, -100, 0, 100, 332, 478};
  const int direction_exponents[] = {-1000, -332, -100, 0, 100, 332, 468};
  Failures failures("the same scene at another scale gives the same hit, scaled");
  for (const int m : scene_exponents)
    for (const int k : direction_exponents) {
      if (std::abs(m - k) > 1000) continue;  // t itself would leave double's range
      for (const SphereCase& unit : unit_cases) {
        const Sphere sphere{scale_by_power_of_two(unit.sphere.center, m), std::ldexp(unit.sphere.radius, m)};
        const Ray ray{scale_by_power_of_two(unit.ray.origin, m), scale_by_power_of_two(unit.ray.direction, k)};
        const bool expected = unit.hit && (unit.t_near > 0 || unit.t_far > 0);
        const real t_unit = unit.t_near > 0 ? unit.t_near : unit.t_far;
        const real t_expected = std::ldexp(t_unit, m - k);
        const vec3 normal_expected =
            expected ? (unit.ray.origin + t_unit * unit.ray.direction - unit.sphere.center) / unit.sphere.radius : vec3(0);
        const HitResult hit = intersect(ray, sphere, Interval::in_front());
        real badness = 0;
        if (hit.has_value() != expected) {
          badness = k_infinity;
        } else if (hit) {
          const real t_error = std::abs(hit->t - t_expected) / t_expected;
          const real normal_error = glm::length(hit->normal - normal_expected);
          badness = std::isnan(t_error + normal_error) ? k_infinity : std::max(t_error, normal_error);
          if (hit->front_face != (unit.t_near > 0)) badness = k_infinity;
        }
        const bool ok = badness <= k_range_t_tolerance && badness <= k_range_normal_tolerance;
        failures.record(ok, badness, [&] {
          std::ostringstream out;
          out << "  scene scaled by 2^" << m << ", direction by 2^" << k << ": ray " << str(ray.origin) << " + t "
              << str(ray.direction) << ", sphere " << str(sphere.center) << " r " << num(sphere.radius) << "\n";
          out << "  expected " << (expected ? "a hit at t = " + num(t_expected) : std::string("a miss"));
          if (expected) out << (unit.t_near > 0 ? " (entering)" : " (leaving)") << ", n = " << str(normal_expected);
          out << "\n  got      " << (hit ? "a hit at t = " + num(hit->t) + ", n = " + str(hit->normal) : std::string("a miss"))
              << "\n";
          const HitResult model = unscaled_model(ray, sphere);
          const bool same_as_model = model.has_value() == hit.has_value() &&
                                     (!hit || std::abs(model->t - hit->t) <= 1e-9 * std::abs(hit->t));
          const real power = hit && expected ? std::log2(hit->t / t_expected) : 0;
          if (std::isfinite(power) && std::abs(power) >= 1 && std::abs(power - std::round(power)) < 1e-9)
            out << "hint: your t is 2^" << std::round(power) << " times the right one: the scaled problem's t'? "
                   "After solving with f' = f 2^-m, r' = r 2^-m and d' = d 2^-k, t = t' 2^(m - k)";
          else if (same_as_model)
            out << "hint: your answer is what the page's formula gives unscaled: a (r - |l|)(r + |l|) is about "
                   "|d|^2 r^2 = 2^" << 2 * (m + k) << ", beyond double's range (2^-1074 to 2^1024). Solve with f, r and d "
                   "scaled by powers of two (std::ilogb, std::ldexp: exact), then t = t' 2^(m - k); see "
                   "docs/02_sphere.md#d-the-whole-range-of-double";
          else
            out << "hint: at unit size this case passes; something in your computation depends on the scale. "
                   "See docs/02_sphere.md#d-the-whole-range-of-double";
          return out.str();
        });
      }
    }
  INFO(failures.report());
  CHECK(failures.none());
}

TEST_CASE("a hit farther than the largest double is a miss, and a short direction still hits", "[exercise][ch02]") {
  const Sphere sphere{{0.25, -0.5, -4}, 1.5};
  const Ray towards{{0, 0, 0}, glm::normalize(vec3(0.06, -0.12, -1))};
  const HitResult unit = intersect(towards, sphere, Interval::in_front());
  REQUIRE(unit.has_value());
  // |d| = 1e-200: t = 2.5e200 is a double, and the hit is the same point.
  const HitResult short_direction = intersect({towards.origin, 1e-200 * towards.direction}, sphere, Interval::in_front());
  INFO("a direction 1e-200 long: d.d = 1e-400 underflows to 0 in the page's formula; hint: scale d by a power of two");
  REQUIRE(short_direction.has_value());
  CHECK(std::abs(short_direction->t * 1e-200 - unit->t) <= 1e-12 * unit->t);
  // |d| = 1e-320 (a subnormal): t would be 4e320, beyond the largest double (1.8e308).
  const HitResult beyond = intersect({towards.origin, 1e-320 * towards.direction}, sphere, Interval::in_front());
  INFO("hint: a t that is not a finite double is a miss (contract in sphere.h)");
  CHECK_FALSE(beyond.has_value());
}
