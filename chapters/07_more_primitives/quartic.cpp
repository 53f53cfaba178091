#include "07_more_primitives/quartic.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rt {
namespace {

int degree_of(const Quartic& p) {
  int n = 4;
  while (n > 0 && p[std::size_t(n)] == 0) --n;
  return n;
}

Quartic derivative(const Quartic& p) { return {p[1], 2 * p[2], 3 * p[3], 4 * p[4], 0}; }

// The one root of p in [a, b], where p(a) and p(b) have opposite signs and p is monotone.
real bracketed_root(const Quartic& p, const Quartic& dp, real a, real b, real value_a) {
  // Newton from the midpoint; a step that leaves the bracket, or does not shrink it, is
  // replaced by bisection. The bracket shrinks every step, so this ends; 200 steps are far
  // more than the 64 halvings that reach adjacent doubles from any start.
  constexpr int k_max_steps = 200;
  real x = a + (b - a) / 2;
  for (int step = 0; step < k_max_steps; ++step) {
    const real value = evaluate(p, x).value;
    if (value == 0) return x;
    if ((value < 0) == (value_a < 0))
      a = x, value_a = value;
    else
      b = x;
    if (!(b - a > 2 * k_epsilon * std::max(std::abs(a), std::abs(b))) ||
        b - a <= std::numeric_limits<real>::denorm_min())
      return a + (b - a) / 2;
    const real slope = evaluate(dp, x).value;
    const real newton = x - value / slope;
    x = (newton > a && newton < b && std::isfinite(newton)) ? newton : a + (b - a) / 2;
  }
  return a + (b - a) / 2;
}

PolynomialRoots roots_in(const Quartic& p, real lo, real hi) {
  PolynomialRoots out;
  const int n = degree_of(p);
  if (n == 0) return out;
  if (n == 1) {
    const real x = -p[0] / p[1];
    if (x >= lo && x <= hi) out.add(x);
    return out;
  }
  // The extrema of p split [lo, hi] into pieces where p is monotone.
  const Quartic dp = derivative(p);
  const PolynomialRoots critical = roots_in(dp, lo, hi);
  std::array<real, 6> ends{};
  std::size_t count = 0;
  ends[count++] = lo;
  for (int i = 0; i < critical.count; ++i) {
    const real x = critical.roots[std::size_t(i)];
    if (x > ends[count - 1]) ends[count++] = x;
  }
  if (hi > ends[count - 1]) ends[count++] = hi;

  // A value within its rounding-error bound of 0 is 0: at an extremum that is a double root.
  std::array<real, 6> values{};
  for (std::size_t i = 0; i < count; ++i) {
    const Evaluation e = evaluate(p, ends[i]);
    values[i] = std::abs(e.value) <= e.error_bound ? 0 : e.value;
  }
  for (std::size_t i = 0; i < count; ++i) {
    const real x = ends[i], v = values[i];
    if (v == 0) {
      out.add(x);
      continue;
    }
    if (i + 1 < count && values[i + 1] != 0 && (v < 0) != (values[i + 1] < 0))
      out.add(bracketed_root(p, dp, x, ends[i + 1], v));
  }
  return out;
}

// The real roots of x^2 + b x + c, by the textbook formula (this is the closed form's part).
void textbook_quadratic(real b, real c, PolynomialRoots& out) {
  const real discriminant = b * b - 4 * c;
  if (discriminant < 0) return;
  const real root = std::sqrt(discriminant);
  out.add((-b - root) / 2);
  out.add((-b + root) / 2);
}

// The largest real root of x^3 + a x^2 + b x + c (Cardano, with the trigonometric form for
// three real roots).
real largest_cubic_root(real a, real b, real c) {
  const real q = (a * a - 3 * b) / 9;
  const real r = (2 * a * a * a - 9 * a * b + 27 * c) / 54;
  if (r * r < q * q * q) {
    const real theta = std::acos(std::clamp(r / std::sqrt(q * q * q), real(-1), real(1)));
    return -2 * std::sqrt(q) * std::cos((theta + 2 * k_pi) / 3) - a / 3;
  }
  const real big = -std::copysign(std::cbrt(std::abs(r) + std::sqrt(r * r - q * q * q)), r);
  return big + (big != 0 ? q / big : 0) - a / 3;
}

}  // namespace

Evaluation evaluate(const Quartic& p, real x) {
  real value = 0, size = 0;
  const real ax = std::abs(x);
  for (int i = 4; i >= 0; --i) {
    value = value * x + p[std::size_t(i)];
    size = size * ax + std::abs(p[std::size_t(i)]);
  }
  // gamma_8 for degree 4 (four multiplications and four additions), doubled to cover the
  // rounding of this bound itself.
  constexpr real k_gamma = 2 * 8 * k_epsilon / (1 - 8 * k_epsilon);
  return {value, k_gamma * size};
}

PolynomialRoots polynomial_roots_in(const Quartic& p, real lo, real hi) {
  if (!(lo <= hi)) return {};
  for (real c : p)
    if (!std::isfinite(c)) return {};
  return roots_in(p, lo, hi);
}

PolynomialRoots quartic_roots_ferrari(const Quartic& p) {
  PolynomialRoots out;
  if (p[4] == 0) return out;
  for (real c : p)
    if (!std::isfinite(c)) return out;
  // x^4 + a x^3 + b x^2 + c x + d, then x = y - a/4: y^4 + P y^2 + Q y + R.
  const real a = p[3] / p[4], b = p[2] / p[4], c = p[1] / p[4], d = p[0] / p[4];
  const real P = b - 3 * a * a / 8;
  const real Q = c - a * b / 2 + a * a * a / 8;
  const real R = d - a * c / 4 + a * a * b / 16 - 3 * a * a * a * a / 256;
  PolynomialRoots y;
  if (Q == 0) {  // biquadratic: y^2 from a quadratic
    PolynomialRoots z;
    textbook_quadratic(P, R, z);
    for (int i = 0; i < z.count; ++i)
      if (z.roots[std::size_t(i)] >= 0) {
        y.add(-std::sqrt(z.roots[std::size_t(i)]));
        y.add(std::sqrt(z.roots[std::size_t(i)]));
      }
  } else {
    // (y^2 + P/2 + m)^2 = 2m (y - Q / 4m)^2 where 8m^3 + 8P m^2 + (2P^2 - 8R) m - Q^2 = 0.
    const real m = largest_cubic_root(P, (2 * P * P - 8 * R) / 8, -Q * Q / 8);
    if (!(m > 0)) return out;
    const real s = std::sqrt(2 * m);
    textbook_quadratic(-s, P / 2 + m + Q / (2 * s), y);
    textbook_quadratic(s, P / 2 + m - Q / (2 * s), y);
  }
  for (int i = 0; i < y.count; ++i) out.add(y.roots[std::size_t(i)] - a / 4);
  return out;
}

}  // namespace rt
