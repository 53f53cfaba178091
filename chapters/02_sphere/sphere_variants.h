#pragma once
// sphere_variants.h: other ways to solve the ray-sphere quadratic, for comparison.
//
// Not an exercise: these are what the page and the tests compare the solution with.
//  - textbook: b^2 - 4ac and (-b -+ sqrt(D)) / 2a, as most books write it. In double it is
//    the naive variant that the hard cases break.
//  - geometric: the closest approach of the line to the centre, then half a chord on either
//    side. Evaluated in rt::double_double it is the tests' reference ("the truth").
// Both are templates on the scalar, written once here: chapter 08 runs them in float and
// double.
#include <cmath>
#include <limits>

#include "02_sphere/sphere.h"
#include "rt/double_double.h"

namespace rt {

template <class T>
struct SphereRoots {
  bool real_roots = false;  // false: the line misses the sphere
  T t_near{}, t_far{};      // t_near <= t_far when real_roots
};

namespace variant_detail {
// a[0] b[0] + a[1] b[1] + a[2] b[2], added in glm::dot's order, for any vector indexed 0 to 2:
// a glm::vec<3, T>, or an array of double_double (glm holds floating-point types only).
template <class V>
auto dot3(const V& a, const V& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

// The ray's direction d and f = origin - centre in the scalar T (exact for double-double).
template <class T>
struct Setup {
  T d[3], f[3];
  Setup(const Ray& ray, const Sphere& sphere)
      : d{T(ray.direction.x), T(ray.direction.y), T(ray.direction.z)},
        f{T(ray.origin.x) - T(sphere.centre.x), T(ray.origin.y) - T(sphere.centre.y),
          T(ray.origin.z) - T(sphere.centre.z)} {}
};
}  // namespace variant_detail

// Each method twice: on f = origin - centre, the direction d and the radius r already in the
// scalar T (chapter 08 times them so, in float and double), and on a ray and a sphere.

// a t^2 + b t + c = 0 with b = 2 f.d, c = f.f - r^2; t = (-b -+ sqrt(b^2 - 4ac)) / 2a.
template <class T, class V>
SphereRoots<T> textbook_sphere_roots(const V& f, const V& d, T r) {
  using std::sqrt;
  using variant_detail::dot3;
  const T a = dot3(d, d), b = T(2) * dot3(f, d);
  const T c = dot3(f, f) - r * r;
  const T discriminant = b * b - T(4) * a * c;
  if (!(discriminant >= T(0))) return {};
  const T root = sqrt(discriminant);
  return {true, (-b - root) / (T(2) * a), (-b + root) / (T(2) * a)};
}

template <class T>
SphereRoots<T> textbook_sphere_roots(const Ray& ray, const Sphere& sphere) {
  const variant_detail::Setup<T> in(ray, sphere);
  return textbook_sphere_roots<T>(in.f, in.d, T(sphere.radius));
}

// t_c = -f.d / d.d is the line's closest approach to the centre, at distance |f + t_c d|;
// the roots are t_c -+ sqrt((r^2 - |f + t_c d|^2) / d.d).
template <class T, class V>
SphereRoots<T> geometric_sphere_roots(const V& f, const V& d, T r) {
  using std::sqrt;
  using variant_detail::dot3;
  const T a = dot3(d, d);
  const T t_closest = -dot3(f, d) / a;
  const T l[3] = {f[0] + t_closest * d[0], f[1] + t_closest * d[1], f[2] + t_closest * d[2]};
  const T half_chord_squared = (r * r - dot3(l, l)) / a;
  if (!(half_chord_squared >= T(0))) return {};
  const T half_chord = sqrt(half_chord_squared);
  return {true, t_closest - half_chord, t_closest + half_chord};
}

template <class T>
SphereRoots<T> geometric_sphere_roots(const Ray& ray, const Sphere& sphere) {
  const variant_detail::Setup<T> in(ray, sphere);
  return geometric_sphere_roots<T>(in.f, in.d, T(sphere.radius));
}

// The reference: the geometric roots in double-double. Inputs are exact in double-double,
// and the closest-approach form loses digits only in the subtraction of nearly equal
// numbers that double-double still holds with some 50 bits to spare.
inline SphereRoots<double_double> reference_sphere_roots(const Ray& ray, const Sphere& sphere) {
  return geometric_sphere_roots<double_double>(ray, sphere);
}

// The textbook roots turned into a hit like rt::intersect's, for comparing the two.
inline HitResult intersect_textbook(const Ray& ray, const Sphere& sphere,
                                    const Interval& interval) {
  const SphereRoots<real> roots = textbook_sphere_roots<real>(ray, sphere);
  if (!roots.real_roots) return std::nullopt;
  const bool near = interval.contains(roots.t_near);
  if (!near && !interval.contains(roots.t_far)) return std::nullopt;
  const real t = near ? roots.t_near : roots.t_far;
  const vec3 point = ray.origin + t * ray.direction;
  return Hit{t, point, (point - sphere.centre) / sphere.radius, near};
}

}  // namespace rt
