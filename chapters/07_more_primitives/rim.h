#pragma once
// Chapter 07: where a side meets a cap (docs/07_more_primitives.md#the-rim-k_rim_ulps). The
// side's axial test and the cap's radial test, each with the rim allowance, written once for
// the cylinder (the exercise) and the quadrics (quadric.cpp). Not an exercise: the cylinder's
// solution calls them as it calls chapter 02's sphere and chapter 03's plane.
#include "rt/real.h"

namespace rt {

// A point this close to a cap's rim (relative to the magnitudes in the computation) counts
// as on both the side and the cap: the side's axial test and the cap's radial test each
// carry a few rounding errors, and without the allowance a ray aimed exactly at the rim
// could slip between the two. 8 units in the last place is above the error of either.
inline constexpr real k_rim_ulps = 8;

// The side's axial test: z_min - slack <= z <= z_max + slack, slack = k_rim_ulps eps reach,
// where reach is the sum of the magnitudes z was computed from (for the cylinder
// |f_along| + |t d_along| + h). False for a NaN z.
inline bool within_ends(real z, real z_min, real z_max, real reach) {
  const real slack = k_rim_ulps * k_epsilon * reach;
  return z >= z_min - slack && z <= z_max + slack;
}

// The cap's radial test: a point of the cap's plane, `across` from the axis, lies on the disc
// of radius r when |across|^2 <= r^2 + k_rim_ulps eps r (reach + r), reach = |f_across| +
// |t| |d_across|, the magnitudes across was computed from. r_squared is r^2 as the caller has
// it (r * r, or the quadric's radius_squared(z), of which r is the square root); both must be
// normal doubles, so a caller scales extreme sizes by a power of two first.
inline bool within_disc(const vec3& across, real r_squared, real r, real reach) {
  const real slack = k_rim_ulps * k_epsilon * r * (reach + r);
  return glm::dot(across, across) <= r_squared + slack;
}

}  // namespace rt
