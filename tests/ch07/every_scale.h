#pragma once
// Chapter 07's shapes over the whole range of double: the same unit-sized scene, scaled by 2^m
// (positions and sizes) with its direction scaled by 2^k, both exactly, must give the same hit
// with t scaled by 2^(m - k), the same normal and the same front_face (as chapter 02's test
// "a sphere 1e144 large or 1e-144 small ..."). The unit-sized answer is the reference: the
// tests of each shape check it; these check that the scale changes nothing but the exponent.
#include <cmath>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "rt/hit.h"
#include "rt/interval.h"
#include "rt/ray.h"
#include "support/rt_test.h"

namespace rt::test {

// 2^478 = 7.8e143 and 2^-478: coordinates of up to 10 stay below k_max_coordinate = 1e150.
// Directions from 2^-1000 (1e-301) to 2^468 (7.6e140), as for the sphere.
inline const std::vector<int> k_scene_exponents{-478, -332, -100, 0, 100, 332, 478};
inline const std::vector<int> k_direction_exponents{-1000, -332, -100, 0, 100, 332, 468};
// Beyond the sphere's range, for the shapes that promise it: 2^-700 = 1.9e-211 and 2^-900 =
// 1.2e-271 (squares of such lengths are 0 in double), and a direction 2^496 = 2e149 long,
// whose components sum to more than k_max_coordinate.
inline const std::vector<int> k_tiny_scene_exponents{-700, -900};
inline constexpr int k_longest_direction_exponent = 496;

// t relative to the unit answer scaled, and the normal: what double gives at unit size, with
// room (the scaled solve rounds as the unit one does, so the answers agree to the last bits).
inline constexpr real k_every_scale_t_tolerance = 1e-12;
inline constexpr real k_every_scale_normal_tolerance = 1e-12;
// A ratio of two t that is an exact power of two has a whole log2, to its rounding.
inline constexpr real k_every_scale_whole_power = 1e-9;

template <class Shape>
struct UnitCase {
  Shape shape;
  Ray ray;
};

// One scaled run, for the failure message and the hint.
template <class Shape>
struct ScaledRun {
  int m = 0, k = 0;
  Shape shape;
  Ray ray;
  HitResult expected, got;
};

inline vec3 scaled_by(const vec3& v, int exponent) { return scale_by_power_of_two(v, exponent); }

// Every unit case at every pair of exponents with t inside double's range (|m - k| <= 1000),
// recorded in `failures`. scale(shape, m) is the shape scaled by 2^m; describe(shape) its
// numbers; hint(run) the hint line for a failing run.
template <class Shape, class Intersect, class Scale, class Describe, class Hint>
void check_every_scale(Failures& failures, const std::vector<UnitCase<Shape>>& unit_cases,
                       const std::vector<int>& scene_exponents,
                       const std::vector<int>& direction_exponents, Intersect intersect_shape,
                       Scale scale, Describe describe, Hint hint) {
  for (const UnitCase<Shape>& unit : unit_cases) {
    const HitResult at_unit = intersect_shape(unit.ray, unit.shape);
    for (const int m : scene_exponents)
      for (const int k : direction_exponents) {
        if (std::abs(m - k) > 1000) continue;  // t itself would leave double's range
        ScaledRun<Shape> run{m,
                             k,
                             scale(unit.shape, m),
                             {scaled_by(unit.ray.origin, m), scaled_by(unit.ray.direction, k)},
                             {},
                             {}};
        if (at_unit)
          run.expected = Hit{std::ldexp(at_unit->t, m - k), scaled_by(at_unit->point, m),
                             at_unit->normal, at_unit->front_face};
        run.got = intersect_shape(run.ray, run.shape);
        real badness = 0;
        if (run.got.has_value() != run.expected.has_value()) {
          badness = k_infinity;
        } else if (run.got) {
          const real t_error = std::abs(run.got->t - run.expected->t) / run.expected->t;
          const real normal_error = glm::length(run.got->normal - run.expected->normal);
          badness =
              std::isnan(t_error + normal_error) ? k_infinity : std::max(t_error, normal_error);
          if (run.got->front_face != run.expected->front_face) badness = k_infinity;
        }
        const bool ok =
            badness <= k_every_scale_t_tolerance && badness <= k_every_scale_normal_tolerance;
        failures.record(ok, badness, [&] {
          std::ostringstream out;
          out << "  scene scaled by 2^" << m << ", direction by 2^" << k << ": ray "
              << str(run.ray.origin) << " + t " << str(run.ray.direction) << ", "
              << describe(run.shape) << "\n";
          const auto text = [](const HitResult& h) {
            return h ? "a hit at t = " + num(h->t) + ", n = " + str(h->normal) +
                           (h->front_face ? " (from outside)" : " (from inside)")
                     : std::string("a miss");
          };
          out << "  expected " << text(run.expected)
              << " (the unit-sized answer, scaled)\n  got      " << text(run.got) << "\n";
          const real power = run.got && run.expected ? std::log2(run.got->t / run.expected->t) : 0;
          if (std::isfinite(power) && std::abs(power) >= 1 &&
              std::abs(power - std::round(power)) < k_every_scale_whole_power)
            out << "hint: your t is 2^" << std::round(power)
                << " times the right one: after solving scaled, t = t' 2^(m - k)";
          else
            out << hint(run);
          return out.str();
        });
      }
  }
}

}  // namespace rt::test
