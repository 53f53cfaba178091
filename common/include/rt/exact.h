#pragma once
// exact.h: error-free transformations, and the few quantities the course computes with them.
//
// a + b and a * b are rounded; two_sum and two_product also return what the rounding threw
// away, so that hi + lo equals the exact result (Knuth; Dekker and Veltkamp). With them a
// sum or dot product can be computed as if in twice the precision (Ogita, Rump and Oishi,
// "Accurate sum and dot product", 2005). They need IEEE double evaluated as written: no
// -ffast-math, no contraction into FMA (cmake/RtFlags.cmake); two_product uses no FMA, so
// it is exact on machines without one too.
#include "rt/real.h"

namespace rt {

struct Expansion {
  real hi = 0;  // the rounded result
  real lo = 0;  // the rounding error: hi + lo is exact
};

// a + b = hi + lo exactly, for any finite a and b.
constexpr Expansion two_sum(real a, real b) {
  const real hi = a + b;
  const real b_virtual = hi - a;
  const real a_virtual = hi - b_virtual;
  return {hi, (a - a_virtual) + (b - b_virtual)};
}

// a * b = hi + lo exactly, for |a|, |b| below about 1e150 and |a * b| above about 1e-290
// (Veltkamp's split must not overflow; the error term must not underflow).
constexpr Expansion two_product(real a, real b) {
  constexpr real k_split = 134217729.0;  // 2^27 + 1 splits a double into two 26-bit halves
  const real a_big = k_split * a;
  const real a_hi = a_big - (a_big - a);
  const real a_lo = a - a_hi;
  const real b_big = k_split * b;
  const real b_hi = b_big - (b_big - b);
  const real b_lo = b - b_hi;
  const real hi = a * b;
  return {hi, ((a_hi * b_hi - hi) + a_hi * b_lo + a_lo * b_hi) + a_lo * b_lo};
}

// a . b, as accurate as if computed in twice the precision and then rounded (Dot2): the
// error is about one ulp of the result plus 1e-32 times sum |a_i b_i|, where the plain dot
// product's is 1e-16 times sum |a_i b_i|, which is everything when the terms cancel.
real dot_accurate(const vec3& a, const vec3& b);

// a . b - c with the same accuracy: the signed offset of a point b from the plane a . x = c,
// where the plain formula cancels exactly when b is close to the plane.
real dot_minus_accurate(const vec3& a, const vec3& b, real c);

// The same quantities, fast where that is safe: the plain formula when its terms do not
// cancel (its result is then at least 1/16 of the terms' magnitude, so its relative error is
// a few dozen ulps at most), the accurate one only where they do. Near the hard cases this
// costs what the accurate version costs; elsewhere little more than the plain one.
real dot_adaptive(const vec3& a, const vec3& b);
real dot_minus_adaptive(const vec3& a, const vec3& b, real c);

// d . (b x c), the triple product, with its sign always right: the plain formula where it is
// safely away from zero, double-double arithmetic where rounding could have flipped it. It
// is also exactly antisymmetric, triple_product_adaptive(d, c, b) == -triple_product_adaptive(d, b,
// c) to the last bit (the pair is put in a fixed order first): two triangles that share an edge
// compute the same number with opposite signs, which is what makes Cramer's rule watertight.
real triple_product_adaptive(const vec3& d, const vec3& b, const vec3& c);

// |p - q|^2 - r^2 (the "power" of the point p with respect to the sphere around q with
// radius r: positive outside, zero on the surface, negative inside), accurate to a few ulps
// of the result even when p lies close to the surface, where the plain formula subtracts
// two nearly equal numbers. The difference p - q is carried exactly, too.
// With exponent e the scene is scaled by 2^e first (exactly: only powers of two), and the
// result is (|p - q|^2 - r^2) 4^e: for a sphere whose size squared would leave double's range.
real power_of_point(const vec3& p, const vec3& q, real r, int exponent = 0);

}  // namespace rt
