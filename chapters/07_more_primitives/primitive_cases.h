#pragma once
// Chapter 07's hard cases, shared by its tests and its executable (which prints how each
// method does on them). Every set is seeded: the same rays on every run and every machine.
#include <cstdint>
#include <string>
#include <vector>

#include "07_more_primitives/torus.h"

namespace rt {

// Rays from eye aimed at points on the torus's surface (uniform in the two angles): each one
// must hit the torus no farther than its aim point.
struct AimedRay {
  Ray ray;
  real t_aim;  // the aim point is ray.origin + t_aim * ray.direction (|direction| = 1)
};
std::vector<AimedRay> rays_at_torus(const Torus& torus, const vec3& eye, int count,
                                    std::uint64_t seed);

// The torus cases the page's precision table lists: a name, the torus, the eye.
struct TorusCase {
  std::string name;
  Torus torus;
  vec3 eye;
};
std::vector<TorusCase> torus_cases();

// How one intersection method does on one case: the share of aimed rays it misses (or hits
// beyond the aim point), and how far its hit points lie from the surface, relative to r.
struct TorusScore {
  int rays = 0, wrong = 0;
  real median_distance = 0, max_distance = 0;  // |distance_to_surface| / minor_radius
};
using TorusIntersect = HitResult (*)(const Ray&, const Torus&, const Interval&);
TorusScore score(const TorusCase& c, TorusIntersect method, int count, std::uint64_t seed);

}  // namespace rt
