#pragma once
// triangle_range_cases.h: the whole range of double for chapters 04 and 05's ray-triangle
// tests. Unit-sized scenes whose exact answer is known (double-double reference), scaled by
// powers of two, which is exact: the scene by 2^m and the direction by 2^k give the same hit
// with t scaled by 2^(m - k), the same weights, the same normal and front face.
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "04_triangle_implicit/triangle_cases.h"
#include "support/rt_test.h"

namespace rt::test {

struct UnitTriangleCase {
  Ray ray;
  Triangle triangle;
  bool hit = false;  // t > 0 and all weights >= 0
  real t = 0;
  vec3 weights{0};
  vec3 normal{0};  // the unit normal of (b - a) x (c - a)
  bool front_face = false;
};

// Triangles with corners in [-1, 1]^3, none thin, none axis-aligned, each with one ray of
// length 0.3 to 3 from 0.5 to 3 away (|cos| >= 0.3 with the normal, from either side) aimed
// at a point inside it (weights >= 0.05), a hair inside an edge (1e-6), a hair outside it
// (-1e-6) or well outside (-0.2); every fifth ray points away (t < 0, a miss).
// The unit cases are well conditioned: no thin triangle (|(b - a) x (c - a)| at least this
// times the longest edge squared) and no grazing ray (|cos| to the normal at least this).
inline constexpr real k_range_min_fatness = 0.3;
inline constexpr real k_range_min_cosine = 0.3;
inline std::vector<UnitTriangleCase> unit_triangle_cases(std::uint64_t seed, int count) {
  Random rng(seed);
  std::vector<UnitTriangleCase> cases;
  while (static_cast<int>(cases.size()) < count) {
    const Triangle t{rng.in_cube(1), rng.in_cube(1), rng.in_cube(1)};
    const vec3 area_normal = glm::cross(t.b - t.a, t.c - t.a);
    const real edge =
        std::max({glm::length(t.b - t.a), glm::length(t.c - t.a), glm::length(t.c - t.b)});
    if (glm::length(area_normal) < k_range_min_fatness * edge * edge) continue;
    const vec3 n = glm::normalize(area_normal);
    const int kind = static_cast<int>(cases.size()) % 4;
    const real off_edge[4] = {0, 1e-6, -1e-6, -0.2};
    vec3 w{rng.uniform(0.05, 1), rng.uniform(0.05, 1), rng.uniform(0.05, 1)};
    w /= w.x + w.y + w.z;
    if (kind != 0) {  // one weight set off its edge, the other two sharing the rest
      const int corner = static_cast<int>(rng.uniform(0, 3)) % 3;
      const real rest = 1 - off_edge[kind], share = rng.uniform(0.2, 0.8);
      w[corner] = off_edge[kind];
      w[(corner + 1) % 3] = share * rest;
      w[(corner + 2) % 3] = (1 - share) * rest;
    }
    const vec3 target = w.x * t.a + w.y * t.b + w.z * t.c;
    const real side = rng.uniform() < 0.5 ? 1 : -1;
    const vec3 towards = glm::normalize(-side * n + 0.8 * rng.unit_vector());
    if (std::abs(glm::dot(towards, n)) < k_range_min_cosine) continue;
    const vec3 origin = target - rng.uniform(0.5, 3) * towards;
    vec3 direction = rng.uniform(0.3, 3) * towards;
    if (cases.size() % 5 == 4) direction = -direction;  // pointing away
    const Ray ray{origin, direction};
    const auto exact = reference_triangle_hit(ray, t);
    if (!exact) continue;
    UnitTriangleCase c{ray, t};
    c.t = real(exact->t);
    c.weights = {real(exact->alpha), real(exact->beta), real(exact->gamma)};
    c.hit = c.t > 0 && c.weights.x >= 0 && c.weights.y >= 0 && c.weights.z >= 0;
    c.normal = n;
    c.front_face = glm::dot(n, direction) < 0;
    cases.push_back(c);
  }
  return cases;
}

// The scales: the scene by 2^m (coordinates of up to 4 stay below k_max_coordinate = 1e150
// at 2^478 = 7.8e143; at 2^-900 = 1.5e-271, edges of 1e-272 have products of 1e-544, far
// below the smallest double), the direction by 2^k; pairs with |m - k| > 1000 are left out
// (t itself would leave double's range).
inline constexpr int k_range_scene_exponents[] = {-900, -700, -478, -332, -100, 0, 100, 332, 478};
inline constexpr int k_range_direction_exponents[] = {-1000, -332, -100, 0, 100, 332, 468};

struct ScaledTriangleCase {
  Ray ray;
  Triangle triangle;
  real t = 0;  // the unit case's t, times 2^(m - k)
};
inline ScaledTriangleCase scaled_case(const UnitTriangleCase& unit, int m, int k) {
  const Triangle& t = unit.triangle;
  return {
      {scale_by_power_of_two(unit.ray.origin, m), scale_by_power_of_two(unit.ray.direction, k)},
      {scale_by_power_of_two(t.a, m), scale_by_power_of_two(t.b, m), scale_by_power_of_two(t.c, m)},
      std::ldexp(unit.t, m - k)};
}

// t relative to the reference, the weights and the normal: what double gives at unit size
// (a few ulps), with room.
inline constexpr real k_range_tolerance = 1e-12;

// How wrong a hit is: infinite for a wrong hit or miss or front face, else the largest of
// the relative error of t and the errors of the weights and the normal.
inline real range_badness(const UnitTriangleCase& unit, const ScaledTriangleCase& scaled,
                          const HitResult& hit) {
  if (hit.has_value() != unit.hit) return k_infinity;
  if (!hit) return 0;
  if (hit->front_face != unit.front_face) return k_infinity;
  const real errors[] = {std::abs(hit->t - scaled.t) / scaled.t,
                         glm::length(hit->barycentric - unit.weights),
                         glm::length(hit->normal - unit.normal)};
  const real worst = std::max({errors[0], errors[1], errors[2]});
  return std::isnan(worst) ? k_infinity : worst;
}

// What was asked and what came back, for the report.
inline std::string describe_range_case(const UnitTriangleCase& unit,
                                       const ScaledTriangleCase& scaled, int m, int k,
                                       const HitResult& hit) {
  std::ostringstream out;
  const Triangle& t = scaled.triangle;
  out << "  scene scaled by 2^" << m << ", direction by 2^" << k << ": ray "
      << str(scaled.ray.origin) << " + t " << str(scaled.ray.direction) << ", triangle " << str(t.a)
      << ", " << str(t.b) << ", " << str(t.c) << "\n";
  out << "  expected ";
  if (unit.hit)
    out << "a hit at t = " << num(scaled.t) << ", weights " << str(unit.weights)
        << ", n = " << str(unit.normal) << (unit.front_face ? " (front)" : " (back)");
  else
    out << "a miss";
  out << "\n  got      ";
  if (hit)
    out << "a hit at t = " << num(hit->t) << ", weights " << str(hit->barycentric)
        << ", n = " << str(hit->normal) << (hit->front_face ? " (front)" : " (back)");
  else
    out << "a miss";
  out << "\n";
  return out.str();
}

// A log2 of a ratio of two t is whole when it is within this of an integer: its rounding is
// some 1e-16, and ratios that are not powers of two are off by far more.
inline constexpr real k_range_whole_power = 1e-9;

// 2^p when hit's t is a power of two (other than 1) times the right one, else 0.
inline int power_of_two_off(const ScaledTriangleCase& scaled, const HitResult& hit) {
  if (!hit || !(scaled.t > 0)) return 0;
  const real power = std::log2(hit->t / scaled.t);
  if (!std::isfinite(power) || std::abs(power) < 1 ||
      std::abs(power - std::round(power)) > k_range_whole_power)
    return 0;
  return static_cast<int>(std::round(power));
}

}  // namespace rt::test
