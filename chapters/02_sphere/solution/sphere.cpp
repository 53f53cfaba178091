// Chapter 02, reference solution: the numerically careful ray-sphere intersection.
#include "02_sphere/sphere.h"

#include <cmath>

#include "rt/exact.h"

namespace rt {
namespace {

// Below this ratio |f.f - r^2| / f.f the plain difference has lost more than 4 of its 53
// bits (relative error up to about 3 * 16 ulps); then it is recomputed exactly.
constexpr real k_cancellation_ratio = 1.0 / 16;

// |l|^2 and r^2 each carry a relative rounding error of a few ulps; beyond this factor the
// line misses the sphere whatever the rounding, and the careful discriminant is not needed.
constexpr real k_clear_miss = 1 + 1e-12;

// The sum of the absolute values is NaN when one is NaN and infinite when one is infinite:
// one comparison checks that all inputs are finite and below k_max_coordinate.
real magnitude(const vec3& v) { return std::abs(v.x) + std::abs(v.y) + std::abs(v.z); }

// Squares within [2^-240, 2^240] (|f|, r and |d| within [2^-120, 2^120]) keep products of
// up to four of the lengths (a c, a r^2, the discriminant) far inside double's range (2^-1022
// to 2^1024). Outside it the problem is solved scaled by powers of two.
constexpr real k_unscaled_max_square = 0x1p240;
constexpr real k_unscaled_min_square = 0x1p-240;

// The problem |f + t d| = r as solved: f = o - centre, d and r, maybe scaled by powers of two
// (then t = t' 2^t_exponent, and c is computed with the scene scaled by 2^-size_exponent).
struct Problem {
  vec3 f, d;
  real r = 0;
  int size_exponent = 0, t_exponent = 0;
};

// The solve. `scaled` is a template parameter so that the common unscaled case pays nothing
// for converting t.
template <bool scaled>
HitResult solve(const Ray& ray, const Sphere& sphere, const Interval& interval, const Problem& p) {
  const auto to_world = [&p](real t_solved) {
    return scaled ? std::ldexp(t_solved, p.t_exponent) : t_solved;
  };
  const vec3& f = p.f;
  const vec3& d = p.d;
  const real r = p.r;

  // a t^2 + 2 b t + c = 0 (the half-b form), with a = d.d, b = f.d, c = f.f - r^2.
  const real a = glm::dot(d, d);
  const real b = glm::dot(f, d);
  const real f_squared = glm::dot(f, f);
  const real r_squared = r * r;
  // Most rays miss most spheres, and many such spheres are behind the ray: an origin clearly
  // outside (f.f > r^2 by more than rounding) moving away from the centre (b > 0) has both
  // roots negative, so no t >= 0 can hit.
  if (b > 0 && interval.min >= 0 && f_squared > k_clear_miss * r_squared) return std::nullopt;

  // The discriminant b^2 - a c, as a (r^2 - |l|^2) where l = f - (b / a) d is the vector
  // from the centre to the closest point of the ray's line (Hearn and Baker). b^2 and a c
  // are both about |f|^4 for a far sphere, and their difference would lose every digit;
  // l is about r, and (r - |l|)(r + |l|) keeps the digits at the silhouette.
  const vec3 l = f - (b / a) * d;
  const real l_squared = glm::dot(l, l);
  // Most rays miss most spheres: say so before the square root, where the answer is clear.
  if (l_squared > k_clear_miss * r_squared) return std::nullopt;
  const real l_length = std::sqrt(l_squared);
  const real discriminant = a * ((r - l_length) * (r + l_length));
  if (!(discriminant >= 0)) return std::nullopt;

  // c cancels when the origin is near the surface (f.f ~ r^2), and there the near root c / q
  // depends on it entirely. Where the plain difference has lost more than a few bits,
  // compute it again with error-free arithmetic (rt::power_of_point, several times the cost).
  real c = f_squared - r_squared;
  if (!(std::abs(c) > k_cancellation_ratio * f_squared))
    c = power_of_point(ray.origin, sphere.centre, sphere.radius, -p.size_exponent);

  // The two roots without cancellation (Press et al.): q adds two numbers of the same sign;
  // the other root then comes from the product of the roots, c / a.
  const real q = -(b + std::copysign(std::sqrt(discriminant), b));
  real t_near = q / a;
  real t_far = q != 0 ? c / q : t_near;  // q = 0 only for a double root at t = 0
  if (t_near > t_far) std::swap(t_near, t_far);

  real t_solved;
  bool entering;
  if (interval.contains(to_world(t_near))) {
    t_solved = t_near;
    entering = true;
  } else if (interval.contains(to_world(t_far))) {
    t_solved = t_far;
    entering = false;
  } else {
    return std::nullopt;
  }

  // Put the point back onto the surface: o + t d carries the rounding error of |o| and
  // |t d|, the re-projected point only that of |centre| and r. (f + t d is r long; for a
  // sphere more than 1e150 times smaller than its distance it can round to nothing, and
  // then the ray meets it head-on.)
  vec3 normal = glm::normalize(f + t_solved * d);
  if (scaled && !is_finite(normal)) normal = glm::normalize(entering ? -d : d);
  Hit hit{to_world(t_solved), sphere.centre + sphere.radius * normal, normal, entering};
  if (!std::isfinite(hit.t) || !is_finite(hit.point) || !is_finite(hit.normal)) return std::nullopt;
  return hit;
}

}  // namespace

HitResult intersect(const Ray& ray, const Sphere& sphere, const Interval& interval) {
  if (!(sphere.radius > 0) || !(magnitude(ray.origin) + magnitude(ray.direction) +
                                    magnitude(sphere.centre) + sphere.radius <
                                k_max_coordinate))
    return std::nullopt;
  Problem problem{ray.origin - sphere.centre, ray.direction, sphere.radius};
  const real a = glm::dot(problem.d, problem.d), f_squared = glm::dot(problem.f, problem.f);
  const real r_squared = problem.r * problem.r;
  if (a > k_unscaled_min_square && a < k_unscaled_max_square && f_squared < k_unscaled_max_square &&
      r_squared > k_unscaled_min_square && r_squared < k_unscaled_max_square)
    return solve<false>(ray, sphere, interval, problem);

  // A direction 1e100 long and a radius of 1e100 make a r^2 = 1e400, beyond double; 1e-100
  // and 1e-100 make 1e-400, which is 0. Powers of two scale exactly, so solve
  // |f' + t' d'| = r' with f' = f 2^-m, r' = r 2^-m, d' = d 2^-k, where 2^m is the size of
  // the larger of |f| and r and 2^k that of d: every product is then of size 1, each
  // operation rounds as the unscaled one would, and t = t' 2^(m - k) exactly.
  if (!(magnitude(problem.d) > 0)) return std::nullopt;  // a zero direction
  const int m = std::ilogb(std::max(largest_coordinate(problem.f), problem.r));
  const int k = std::ilogb(largest_coordinate(problem.d));
  problem = {scale_by_power_of_two(problem.f, -m), scale_by_power_of_two(problem.d, -k),
             std::ldexp(problem.r, -m), m, m - k};
  return solve<true>(ray, sphere, interval, problem);
}

}  // namespace rt
