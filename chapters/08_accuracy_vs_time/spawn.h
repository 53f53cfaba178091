#pragma once
// Chapter 08's exercise: where a secondary ray starts
// (docs/08_accuracy_vs_time.md#exercise-the-error-bound-offset).
//
// A hit point carries rounding error, so it lies a little above or below the surface. A ray
// that leaves the surface from there can hit the same surface again at a tiny t: shadow acne,
// speckled reflections. Three ways out, all measured by this chapter:
//  - a fixed t_min (hits below it do not count): an absolute length, too short at large
//    scene scales, too long for contact shadows at small ones;
//  - a fixed offset along the normal: the same trouble, and it moves the origin;
//  - an offset from a bound on the point's error (pbrt's OffsetRayOrigin): the origin is moved
//    along the normal just past the box of all points the rounding could have meant, and
//    then rounded away from the surface. It scales with the magnitudes by construction.
#include "08_accuracy_vs_time/variants.h"

namespace rt::study {

// --- Exercise: the error-bound offset ------------------------------------------------------
// The origin for a ray leaving a surface at point p in direction d, where p's coordinates
// each carry an absolute rounding error of at most error[i] (all >= 0) and n is the surface's
// unit normal (either side):
//  - move p along n by the distance dot(|n|, error) (the farthest the error box reaches along
//    n), to the side d points to (d . n > 0: along n; otherwise, d . n = 0 included, along
//    -n): origin = p + offset with offset = +-dot(|n|, error) n;
//  - round each coordinate of the result (x, y and z) whose offset_i is not 0 one representable
//    step further in the direction offset_i points (std::nextafter towards +inf where
//    offset_i > 0, -inf where < 0; not the sign of n_i), so that rounding in p + offset cannot
//    undo the offset; a coordinate with offset_i = 0 stays as it is.
// With error = 0 the origin is still moved by that last step where the offset is not 0.
template <class T>
V3<T> offset_ray_origin(const V3<T>& p, const V3<T>& error, const V3<T>& n, const V3<T>& d);

// What the study spawns with: the three ways, in the scalar T.
inline constexpr double k_fixed_t_min =
    1e-4;  // a typical fixed value (Ray Tracing in One Weekend uses 1e-3)
inline constexpr double k_fixed_offset = 1e-4;  // the same length, as an offset along the normal

}  // namespace rt::study
