#pragma once
// minimal_tracer.h: a Heckbert-style minimal ray tracer for contest scenes (not an exercise;
// it shades with the chapter's exercises, so in the student build it renders with yours).
#include <cstdint>
#include <optional>

#include "06_minimal_tracer/contest_scene.h"
#include "06_minimal_tracer/shading.h"

namespace rt {

// How many rays of each kind a render traced.
struct RayCounts {
  std::uint64_t primary = 0, shadow = 0, reflection = 0, refraction = 0;
  std::uint64_t total() const { return primary + shadow + reflection + refraction; }
  RayCounts& operator+=(const RayCounts& o) {
    primary += o.primary, shadow += o.shadow, reflection += o.reflection,
        refraction += o.refraction;
    return *this;
  }
};

// The contest's self-intersection tolerance: a hit must be at least this far along the ray
// (unit directions, so a distance): a ray leaving a surface does not hit it again at t ~ 0.
inline constexpr real k_contest_tolerance = 1e-7;

// The nearest sphere the ray meets at t >= k_contest_tolerance, by the contest's own formula
// (unit direction): its index and t.
struct ContestHit {
  std::size_t sphere;
  real t;
};
std::optional<ContestHit> contest_first_hit(const ContestScene& scene, const vec3& origin,
                                            const vec3& direction);

// The colour (intensity) along a ray, with `level` levels of the ray tree left.
radiance trace_minimal(const ContestScene& scene, int level, const vec3& origin,
                       const vec3& direction, RayCounts& counts);

// The whole picture: 255 times the intensity of every pixel, as the contest prints it.
ContestPicture render_minimal(const ContestScene& scene, RayCounts& counts);

}  // namespace rt
