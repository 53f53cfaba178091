// Fuzzes the contest scene header parser (chapters/06_minimal_tracer/contest_scene.h): any
// bytes either make a scene within the ranges the header promises, which both tracers render
// to a finite picture, or rt::invalid_input with one line "fuzz.h:LINE: ..." (or "fuzz.h: ..."
// for a file that is not text).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include "06_minimal_tracer/contest_scene.h"
#include "06_minimal_tracer/minimal_tracer.h"
#include "06_minimal_tracer/tracer/scene.h"
#include "fuzz/fuzz_support.h"
#include "rt/camera.h"
#include "rt/error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using rt::fuzz::require;
  const std::string text(reinterpret_cast<const char*>(data), size);
  const std::optional<rt::ContestScene> parsed = rt::fuzz::parsed_or_refused(
      "fuzz.h", [&] { return rt::parse_contest_scene(text, "fuzz.h"); });
  if (!parsed) return 0;
  const rt::ContestScene& scene = *parsed;
  require(scene.depth >= 0 && scene.depth <= rt::k_max_contest_depth, "DEPTH out of range");
  require(scene.size >= 1 && scene.size <= rt::k_max_square_side, "SIZE out of range");
  require(scene.aov > 0 && scene.aov < 180, "AOV out of range");
  require(rt::is_finite(scene.ambient), "AMBIENT not finite");
  for (const rt::ContestSphere& s : scene.spheres) {
    require(rt::is_finite(s.centre) && rt::is_finite(s.colour),
            "a sphere with a non-finite number");
    require(std::isfinite(s.radius) && s.radius > 0, "a sphere radius <= 0");
    require(std::isfinite(s.ir) && s.ir > 0, "an index of refraction <= 0");
    require(
        std::isfinite(s.kd) && std::isfinite(s.ks) && std::isfinite(s.kt) && std::isfinite(s.kl),
        "a non-finite coefficient");
  }
  // Both tracers render it to a finite picture that prints.
  rt::ContestScene small = scene;
  small.size = std::min(small.size, 3);
  small.depth = std::min(small.depth, 4);
  if (small.spheres.size() <= 300) {
    rt::RayCounts counts;
    const rt::ContestPicture minimal = rt::render_minimal(small, counts);
    for (const rt::vec3& v : minimal.values)
      require(rt::is_finite(v), "the minimal tracer renders a non-finite value");
    rt::fuzz::require_renders(rt::from_contest(small));
  }
  return 0;
}
