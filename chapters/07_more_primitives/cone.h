#pragma once
// Chapter 07: the finite cone (docs/07_more_primitives.md#the-cone). Not an exercise.
//
// Every point x whose distance from the axis is k s, where s = (x - apex) . u is how far along
// the axis u it lies and k = radius / height, for 0 <= s <= height; with a cap, also the disc
// of the given radius at the base. Inserting the ray gives a quadratic, as for the sphere.
#include "rt/hit.h"
#include "rt/interval.h"
#include "rt/ray.h"

namespace rt {

struct Cone {
  vec3 apex{0, 0, 1};
  vec3 base{0, 0, 0};  // the centre of the base disc
  real radius = 1;     // of the base disc
  bool capped = true;
};

// The nearest hit of ray with cone whose t lies inside interval, or std::nullopt. The normal
// is the outward unit normal (at the apex itself, where the side has none, the axis away from
// the base); front_face = true when the ray arrives from outside. Degenerate input (radius
// not positive and finite, apex == base, NaN or infinite components, zero direction) is a miss.
// The whole range of double, as for every quadric (quadric.h): any size and any direction
// length, coordinates and radius up to k_max_coordinate (1e150), t a finite double.
HitResult intersect(const Ray& ray, const Cone& cone, const Interval& interval);

}  // namespace rt
