#pragma once
// Chapter 08: every intersection variant the study compares, on the scalar T (float or
// double), from inputs already in T so that the timing measures the test, not a conversion.
//
// Each method is written once. In double the study measures the chapters' own solutions
// (rt::intersect of chapters 02, 03 and 05, rt::implicit::intersect of chapter 04). The
// methods a chapter shows for comparison are templates in that chapter's header, and this
// file only adapts them to the study's inputs: the textbook and geometric sphere roots
// (sphere_variants.h), the plain plane division (plane_variants.h), Moller-Trumbore
// (moller_trumbore.h). The chapters' own methods are written here a second time, on T, for
// the float columns (a student writes the solutions in double; tests/ch08 checks that in
// double each template gives the solution's answers on the study's sets), and so is the one
// no chapter has: the watertight triangle test of Woop, Benthin and Wald (JCGT 2013).
#include <algorithm>
#include <cmath>
#include <limits>

#include "02_sphere/sphere_variants.h"
#include "03_plane/plane_variants.h"
#include "05_triangle_barycentric/moller_trumbore.h"
#include "rt/exact.h"
#include "rt/real.h"

namespace rt::study {

template <class T>
using V3 = glm::vec<3, T>;

// A double vector in the scalar T (rounded to nearest).
template <class T>
V3<T> as(const vec3& v) {
  return V3<T>(T(v.x), T(v.y), T(v.z));
}

// The answer of a test: hit or miss, and the t of the nearest hit with t > t_min.
struct Answer {
  bool hit = false;
  double t = 0;
};

template <class T>
struct SphereInput {
  V3<T> origin, direction, centre;
  T radius;
};
template <class T>
struct PlaneInput {
  V3<T> origin, direction, normal;
  T distance;
};
template <class T>
struct TriangleInput {
  V3<T> origin, direction, a, b, c;
};

// The nearest of two roots above t_min.
template <class T>
Answer nearest_root(T t_near, T t_far, T t_min) {
  if (t_near > t_min) return {true, double(t_near)};
  if (t_far > t_min) return {true, double(t_far)};
  return {};
}

// The axis of v's largest |component|, the first on a tie: chapter 04's dominant axis, on T.
template <class T>
int largest_axis(const V3<T>& v) {
  const V3<T> m = glm::abs(v);
  return (m.x >= m.y && m.x >= m.z) ? 0 : (m.y >= m.z ? 1 : 2);
}

// --- Sphere -------------------------------------------------------------------------------------
// The textbook quadratic and the geometric method: chapter 02's sphere_variants.h.
template <class T>
Answer sphere_textbook(const SphereInput<T>& s, T t_min) {
  const SphereRoots<T> roots = textbook_sphere_roots<T>(s.origin - s.centre, s.direction, s.radius);
  return roots.real_roots ? nearest_root<T>(roots.t_near, roots.t_far, t_min) : Answer{};
}

template <class T>
Answer sphere_geometric(const SphereInput<T>& s, T t_min) {
  const SphereRoots<T> roots =
      geometric_sphere_roots<T>(s.origin - s.centre, s.direction, s.radius);
  return roots.real_roots ? nearest_root<T>(roots.t_near, roots.t_far, t_min) : Answer{};
}

// f.f - r^2 where it cancels: float computes it in double from exact float inputs; double
// uses chapter 02's error-free rt::power_of_point.
template <class T>
T careful_power(const SphereInput<T>& s) {
  if constexpr (std::is_same_v<T, float>) {
    const glm::dvec3 f = glm::dvec3(s.origin) - glm::dvec3(s.centre);
    return T(glm::dot(f, f) - double(s.radius) * double(s.radius));
  } else if constexpr (std::is_same_v<T, double>) {
    return power_of_point(s.origin, s.centre, s.radius);
  } else {  // long double, the whole render's reference: its own 64 bits
    const V3<T> f = s.origin - s.centre;
    return glm::dot(f, f) - s.radius * s.radius;
  }
}

// Chapter 02's method: Hearn and Baker's discriminant a (r - |l|)(r + |l|), the roots by the
// stable q-form, c recomputed carefully where it cancels.
template <class T>
Answer sphere_stable(const SphereInput<T>& s, T t_min) {
  const V3<T> f = s.origin - s.centre, &d = s.direction;
  const T r = s.radius, a = glm::dot(d, d), b = glm::dot(f, d), ff = glm::dot(f, f);
  if (!(a > T(0))) return {};
  const V3<T> l = f - (b / a) * d;
  const T l_length = std::sqrt(glm::dot(l, l));
  const T discriminant = a * ((r - l_length) * (r + l_length));
  if (!(discriminant >= T(0))) return {};
  T c = ff - r * r;
  if (!(std::abs(c) > ff / T(16))) c = careful_power(s);
  const T q = -(b + std::copysign(std::sqrt(discriminant), b));
  T t0 = q / a, t1 = q != T(0) ? c / q : t0;
  if (t0 > t1) std::swap(t0, t1);
  return nearest_root<T>(t0, t1, t_min);
}

// --- Sphere, filtered ----------------------------------------------------------------------------
// The stable method pays for its care on every ray, and most rays need none: the plain half-b
// quadratic is as good wherever its own rounding provably cannot change the answer. The filter
// proves that from a bound known before the computation (an a-priori bound, from the sizes of
// the terms), and only where it cannot does the stable method run.
//
// The bound. With f = o - centre as computed (both methods start from the same f), a = d.d,
// b = f.d, c = f.f - r^2 and the discriminant D = b^2 - a c of these exact inputs, every term
// of D is at most M = a (f.f + r^2): b^2 <= f.f a (Cauchy-Schwarz) and |a c| <= M. Counting
// the roundings (u = epsilon / 2; Higham's gamma(3) for each three-term dot product): b is off
// by 3u sqrt(f.f a), so b^2 by 7u f.f a with its own rounding; a c by 9u M with the errors of
// a, f.f, r^2, their difference and the product; the subtraction by 2u M. The computed D is
// within 18u M = 9 epsilon M of the exact one, to first order in u.
namespace filter {
// The plain discriminant's error bound E, in epsilons of T times M: 9 counted, 16 for the
// terms of order u^2 and the rounding of M itself (a product of a sum: 2 roundings).
inline constexpr int k_discriminant_error = 16;
// Where D is not clear of E, the plain and the careful discriminant may disagree on hit or
// miss: a miss is proven below -k_decision_margin epsilon M. Chapter 02's a (r - |l|)(r + |l|)
// errs by about 20 epsilon M by the same kind of count (l = f - (b / a) d inherits b's error,
// so |l| is off by some 12u |f|): past 16 + 20, doubled for the roughness of that count, the
// exact, the plain and the careful discriminant share a sign.
inline constexpr int k_decision_margin = 64;
// The roots: sqrt(D) moves by at most E / sqrt(D) when D moves by E, and q = -(b + sign(b)
// sqrt(D)) adds two numbers of one sign, so q, and each root (q / a and c / q), moves by at most
// E / (sqrt(D) |q|) <= E / (sqrt(D) |b|), relative. The plain roots are used when that is at
// most k_root_tolerance epsilons, tested before the square root as E^2 <= tol^2 D b^2 (the
// test's own few roundings, some 4u relative, are inside the slack of the 16 over the 9
// counted). 1024 epsilons is 2.3e-13 in double (chapter 02 promises 1e-12 near the surface,
// tests/ch02), 1.2e-4 in float; all but 0.3% of the study's regular hits, those nearest the
// silhouette, pass. The test also proves the hit: D >= E^2 / (tol^2 b^2) >= M / 4096, as
// b^2 <= M, far beyond k_decision_margin.
inline constexpr int k_root_tolerance = 1024;
// c = f.f - r^2 is the careful method's own c where it does not cancel (the same condition,
// the same operations, bit for bit); where it does, the careful path runs.
inline constexpr int k_cancellation_divisor = 16;
// a and f.f + r^2 within 2^-e to 2^e, e a fifth of T's largest exponent (2^204 in double,
// 2^25 in float): M^2 and everything before it stay normal and finite, and no underflow
// reaches the size of E. Beyond, the careful path runs.
template <class T>
constexpr T range_limit() {
  T limit = 1;
  for (int i = 0; i < std::numeric_limits<T>::max_exponent / 5; ++i) limit *= 2;
  return limit;
}
}  // namespace filter

// Which path sphere_filtered took (the tests ask; the study passes nothing and pays nothing).
enum class FilterPath { plain, careful };

// The careful path, out of line: inlined, its registers and stack frame would be set up on
// the plain path too.
template <class T>
[[gnu::noinline]] Answer sphere_careful_path(const SphereInput<T>& s, T t_min, FilterPath* path) {
  if (path) *path = FilterPath::careful;
  return sphere_stable(s, t_min);
}

// "stable, filtered": the plain half-b answer where the filter proves it, else chapter 02's
// method (sphere_stable, bit for bit). Proven means: the same hit or miss as the exact
// discriminant of the computed f, d and r, and so as sphere_stable, and a t within
// k_root_tolerance epsilons (relative) of the root the exact discriminant gives;
// sphere_stable's is within its own bound of that root (some 20 / 16 of the plain's), so the
// two agree within 4 k_root_tolerance epsilons. For t_min = 0 the signs of the roots are exact
// (c's sign is, where it does not cancel, and q's is -b's in both methods), so both choose the
// same root; for another t_min the chosen root must be clear of it by that tolerance.
template <class T>
[[gnu::always_inline]] inline Answer sphere_filtered(const SphereInput<T>& s, T t_min,
                                                     FilterPath* path) {
  constexpr T eps = std::numeric_limits<T>::epsilon();
  constexpr T k_big = filter::range_limit<T>(), k_small = T(1) / k_big;
  const V3<T> f = s.origin - s.centre, &d = s.direction;
  const T r = s.radius, a = glm::dot(d, d), b = glm::dot(f, d), ff = glm::dot(f, f);
  const T rr = r * r, c = ff - rr, sizes = ff + rr, size = a * sizes;
  const T bb = b * b, discriminant = bb - a * c;
  // E / (k_root_tolerance epsilon), with E = k_discriminant_error epsilon M.
  const T e = T(filter::k_discriminant_error) / T(filter::k_root_tolerance) * size;
  const T c_clear = ff / T(filter::k_cancellation_divisor);
  const bool in_range = a > k_small && a < k_big && sizes > k_small && sizes < k_big;
  // The common case first: an origin outside (c > 0, clear of cancellation) moving towards
  // the centre (b < 0), t_min = 0: both roots ahead, the near one c / q with q = sqrt(D) - b,
  // the very operations of sphere_stable's -(b + copysign(sqrt(D), b)).
  if (in_range && c > c_clear && b < T(0) && t_min == T(0) && e * e <= discriminant * bb) {
    if (path) *path = FilterPath::plain;
    return {true, double(c / (std::sqrt(discriminant) - b))};
  }
  if (!(in_range && std::abs(c) > c_clear)) return sphere_careful_path(s, t_min, path);
  if (path) *path = FilterPath::plain;
  if (!(e * e <= discriminant * bb)) {
    if (discriminant < -T(filter::k_decision_margin) * eps * size) return {};  // a proven miss
    return sphere_careful_path(s, t_min, path);
  }
  const T root = std::sqrt(discriminant);
  const T q = -(b + std::copysign(root, b));
  if (t_min == T(0)) {
    // Outside (c > 0) the roots share a sign, -b's: both ahead, the near one c / q (one
    // division), or both behind. Inside one is ahead: q / a when q > 0, else c / q.
    if (c > T(0)) return b < T(0) ? Answer{true, double(c / q)} : Answer{};
    return {true, double(q > T(0) ? q / a : c / q)};
  }
  T t0 = q / a, t1 = c / q;
  if (t0 > t1) std::swap(t0, t1);
  constexpr T k_clear = T(4 * filter::k_root_tolerance) * eps;
  if (!(std::abs(t0 - t_min) > k_clear * std::abs(t0) &&
        std::abs(t1 - t_min) > k_clear * std::abs(t1)))
    return sphere_careful_path(s, t_min, path);
  return nearest_root<T>(t0, t1, t_min);
}

template <class T>
Answer sphere_filtered(const SphereInput<T>& s, T t_min) {
  return sphere_filtered<T>(s, t_min, nullptr);
}

// --- Plane --------------------------------------------------------------------------------------
// The plain division of chapter 03's plane_variants.h, and its rejection test (a NaN t passes
// it) with no upper end to test: t_max is infinite here.
template <class T>
Answer plane_plain(const PlaneInput<T>& p, T t_min) {
  const T t = plain_plane_t(p.normal, p.distance, p.origin, p.direction);
  if (t < t_min) return {};
  return {true, double(t)};
}

// Chapter 03's method: guards for a ray parallel to the plane (0 or NaN in the denominator)
// and for a t that is not finite, a comparison that accepts only what it affirms, and both
// dot products computed carefully where they cancel (n . o - d near the plane, n . dir when
// grazing): in float from exact products in double, in double by chapter 03's adaptive sums.
template <class T>
T careful_dot_minus(const V3<T>& a, const V3<T>& b, T c) {
  if constexpr (std::is_same_v<T, float>) {
    return T(glm::dot(glm::dvec3(a), glm::dvec3(b)) - double(c));
  } else {
    return dot_minus_adaptive(a, b, c);
  }
}

template <class T>
Answer plane_guarded(const PlaneInput<T>& p, T t_min) {
  const T approach = careful_dot_minus(p.normal, p.direction, T(0));
  if (!(approach != T(0)) || !std::isfinite(approach)) return {};
  const T t = -careful_dot_minus(p.normal, p.origin, p.distance) / approach;
  if (!(t > t_min) || !std::isfinite(t)) return {};
  return {true, double(t)};
}

// --- Triangle -----------------------------------------------------------------------------------
// Chapter 04's method: the supporting plane, then the inside test in the projection that
// drops the normal's largest axis, with the seam margin of chapter 04 (32 ulps of T).
template <class T>
Answer triangle_implicit(const TriangleInput<T>& in, T t_min) {
  const V3<T> n = glm::cross(in.b - in.a, in.c - in.a);
  const T approach = glm::dot(n, in.direction);
  if (!(approach != T(0))) return {};
  const T t = glm::dot(n, in.a - in.origin) / approach;
  if (!(t > t_min) || !std::isfinite(t)) return {};
  const V3<T> p = in.origin + t * in.direction;
  const int axis = largest_axis(n);
  const int i = (axis + 1) % 3, j = (axis + 2) % 3;
  const auto edge = [&](const V3<T>& u, const V3<T>& v) {
    return (v[i] - u[i]) * (p[j] - u[j]) - (v[j] - u[j]) * (p[i] - u[i]);
  };
  const T area =
      (in.b[i] - in.a[i]) * (in.c[j] - in.a[j]) - (in.b[j] - in.a[j]) * (in.c[i] - in.a[i]);
  if (!(area != T(0))) return {};
  const T orientation = area > T(0) ? T(1) : T(-1);
  const T cosine = std::abs(approach) / (glm::length(n) * glm::length(in.direction));
  const T corners =
      std::max({largest_coordinate(in.a), largest_coordinate(in.b), largest_coordinate(in.c)});
  const T margin = T(32) * std::numeric_limits<T>::epsilon() * (corners + largest_coordinate(p)) *
                   (T(1) + T(1) / cosine);
  const auto within = [&](const V3<T>& u, const V3<T>& v) {
    return orientation * edge(u, v) >= -margin * glm::length(v - u);
  };
  if (!(within(in.a, in.b) && within(in.b, in.c) && within(in.c, in.a))) return {};
  return {true, double(t)};
}

// d . (b x c), with its sign right: in float from exact double products; in double through
// chapter 05's rt::triple_product_adaptive.
template <class T>
T triple(const V3<T>& d, const V3<T>& b, const V3<T>& c) {
  if constexpr (std::is_same_v<T, float>) {
    const glm::dvec3 dd(d), bd(b), cd(c);
    return T(glm::dot(dd, glm::cross(bd, cd)));
  } else {
    return triple_product_adaptive(d, b, c);
  }
}

// Chapter 05's method: Cramer's rule around the ray's origin; signs of the triple products
// decide inside, t from the edge normal.
template <class T>
Answer triangle_cramer(const TriangleInput<T>& in, T t_min) {
  const V3<T>& d = in.direction;
  const V3<T> a = in.a - in.origin, b = in.b - in.origin, c = in.c - in.origin;
  const T w_a = triple(d, b, c), w_b = triple(d, c, a), w_c = triple(d, a, b);
  if ((w_a < T(0) || w_b < T(0) || w_c < T(0)) && (w_a > T(0) || w_b > T(0) || w_c > T(0)))
    return {};
  if (!(w_a + w_b + w_c != T(0))) return {};
  const V3<T> n = glm::cross(in.b - in.a, in.c - in.a);
  const T approach = glm::dot(n, d);
  if (!(approach != T(0))) return {};
  const T t = glm::dot(n, a) / approach;
  if (!(t > t_min) || !std::isfinite(t)) return {};
  return {true, double(t)};
}

// Moller and Trumbore (JGT 1997), with the paper's absolute epsilon 1e-6 on the determinant:
// chapter 05's moller_trumbore.h.
template <class T>
Answer triangle_moller_trumbore(const TriangleInput<T>& in, T t_min) {
  const MollerTrumbore<T> found = moller_trumbore(in.origin, in.direction, in.a, in.b, in.c);
  if (!found.found || !(found.t > t_min)) return {};
  return {true, double(found.t)};
}

// The sign of cx by - cy bx, right also where T rounds it to 0: the watertight test's
// fallback, one precision up (double for float, as in the paper; __float128 for double,
// where the products of two doubles are exact).
template <class T>
int edge_sign(T cx, T by, T cy, T bx) {
  if constexpr (std::is_same_v<T, float>) {
    const double e = double(cx) * double(by) - double(cy) * double(bx);
    return (e > 0) - (e < 0);
  } else {
    const __float128 e = __float128(cx) * __float128(by) - __float128(cy) * __float128(bx);
    return (e > 0) - (e < 0);
  }
}

// Woop, Benthin and Wald, "Watertight Ray/Triangle Intersection" (JCGT 2013): shear the
// corners so that the ray runs along z from the origin, then 2D edge functions in a fixed
// orientation: shared edges give exactly opposite values, so no ray slips between
// triangles; an edge function of exactly 0 has its sign recomputed one precision up.
template <class T>
Answer triangle_watertight(const TriangleInput<T>& in, T t_min) {
  const V3<T>& d = in.direction;
  const int kz = largest_axis(d);
  int kx = (kz + 1) % 3, ky = (kx + 1) % 3;
  if (d[kz] < T(0)) std::swap(kx, ky);  // keep the winding
  if (!(d[kz] != T(0))) return {};
  const T sx = d[kx] / d[kz], sy = d[ky] / d[kz], sz = T(1) / d[kz];
  const V3<T> a = in.a - in.origin, b = in.b - in.origin, c = in.c - in.origin;
  const T ax = a[kx] - sx * a[kz], ay = a[ky] - sy * a[kz];
  const T bx = b[kx] - sx * b[kz], by = b[ky] - sy * b[kz];
  const T cx = c[kx] - sx * c[kz], cy = c[ky] - sy * c[kz];
  const T u = cx * by - cy * bx, v = ax * cy - ay * cx, w = bx * ay - by * ax;
  int su = (u > T(0)) - (u < T(0)), sv = (v > T(0)) - (v < T(0)), sw = (w > T(0)) - (w < T(0));
  if (su == 0 || sv == 0 || sw == 0) {
    su = edge_sign(cx, by, cy, bx);
    sv = edge_sign(ax, cy, ay, cx);
    sw = edge_sign(bx, ay, by, ax);
  }
  if ((su < 0 || sv < 0 || sw < 0) && (su > 0 || sv > 0 || sw > 0)) return {};
  const T det = u + v + w;
  if (!(det != T(0))) return {};
  const T t_scaled = u * (sz * a[kz]) + v * (sz * b[kz]) + w * (sz * c[kz]);
  const T t = t_scaled / det;
  if (!(t > t_min) || !std::isfinite(t)) return {};
  return {true, double(t)};
}

}  // namespace rt::study
