#pragma once
// filters.h: the course tracer's filters. A filter may only skip work it proves cannot change
// the picture: it answers "certainly no hit" or "ask the chapter's routine", never a hit of
// its own, and its rounding is accounted for (the speed rule of docs/06_minimal_tracer.md).
// The searches ask them unless told not to (tracer --no-filters), and the tests check that
// the pictures are the same bit for bit either way.
#include <cmath>

#include "02_sphere/sphere.h"

namespace rt {

// How far a value computed here may be from the exact one, relative to the size of its
// terms: f = o - centre rounds once, f.f, f.d and d.d are dot products of three terms, r^2
// and f.f - r^2 round once more. c = f.f - r^2 is off by less than 4 epsilon (f.f + r^2), b =
// f.d by less than 2 epsilon (|f.x d.x| + |f.y d.y| + |f.z d.z|), the discriminant b^2 - a c
// by less than 9 epsilon (b^2 + a (f.f + r^2)); 16 epsilon bounds them all with room.
inline constexpr real k_filter_guard = 16 * k_epsilon;

// Below about 2^-1022 a rounding error is no longer relative (subnormal numbers): every error
// bound gets this much more, far above the few subnormal roundings of these formulas (each at
// most 2^-1075) and far below any number a scene of the course computes with.
inline constexpr real k_filter_tiny = 0x1p-960;

// The routine's t may be off the exact root of the ray and sphere given by up to this much,
// relative: chapter 02's tests hold it to 1e-9 (the tiny t of a ray that starts on the
// surface, the worst case), the reference to a few units of the last place. A root this
// filter puts below t_min (1 - k_filter_t_relative) is below t_min as the routine computes it
// too, with a thousandfold margin over the chapter's tolerance; the margin also covers the
// few roundings of the comparison itself (each 1.1e-16 relative).
inline constexpr real k_filter_t_relative = 1e-6;

// True only when the ray certainly has no hit on the sphere with t >= t_min (t_min >= 0): the
// line misses the sphere by more than rounding, or the ray moves away from the centre
// (f.d > 0) and its only root ahead lies below t_min (1 - k_filter_t_relative) (a ray leaving
// the surface it starts on, or starting outside: then no root ahead at all). With f = o - c,
// a = d.d, b = f.d and c = f.f - r^2 the roots are (-b -+ sqrt(b^2 - a c)) / a; for b > 0 the
// larger one is -c / (b + sqrt(b^2 - a c)) <= -c / 2b when c < 0, and negative when c > 0. The
// exact b and c lie within their error bounds of the computed ones, so the bound is taken with
// b at its smallest and -c at its largest. About two dozen flops, no division, no square root.
// False for NaN or infinite input (the comparisons fail): the routine decides.
// The same test with what a search computes once: a = d.d for the ray, rr = r * r for the
// sphere (the same numbers, so the same answers).
inline bool clearly_missed(const Ray& ray, real a, const vec3& centre, real rr, real t_min) {
  const vec3 f = ray.origin - centre;
  const vec3& d = ray.direction;
  const real b = glm::dot(f, d), ff = glm::dot(f, f);
  const real c = ff - rr;
  const real c_error = k_filter_guard * (ff + rr) + k_filter_tiny;
  // The exact discriminant is then below -7 epsilon (b^2 + a (f.f + r^2)): the line passes
  // the sphere at more than r (1 + 3 epsilon), a miss for any routine whose distance from
  // the centre to the line is right to within 3 epsilon of |f| + r (the reference's is).
  if (b * b - a * c < -(k_filter_guard * (b * b + a * (ff + rr)) + k_filter_tiny))
    return true;               // the line misses it
  if (!(b > 0)) return false;  // towards the centre, or not clearly away: the routine decides
  const real b_error =
      k_filter_guard * (std::abs(f.x * d.x) + std::abs(f.y * d.y) + std::abs(f.z * d.z)) +
      k_filter_tiny;
  const real b_low = b - b_error;
  if (!(b_low > 0)) return false;  // maybe moving towards the centre
  // -c_exact <= c_error - c; the root ahead is at most that over 2 b_low, or none when it is <= 0.
  return c_error - c < 2 * b_low * t_min * (1 - k_filter_t_relative);
}

inline bool clearly_missed(const Ray& ray, const Sphere& sphere, real t_min = 0) {
  return clearly_missed(ray, glm::dot(ray.direction, ray.direction), sphere.centre,
                        sphere.radius * sphere.radius, t_min);
}

}  // namespace rt
