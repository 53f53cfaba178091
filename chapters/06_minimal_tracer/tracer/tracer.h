#pragma once
// tracer.h: the course's Whitted-style tracer (not an exercise; it intersects with chapters
// 02 to 05 and shades with chapter 06's exercises, so the student build renders with yours).
//
// It simulates only the effects a scene calls for. From the scene it decides whether there
// are shadow rays (a light and a diffuse surface), reflection rays (a material with ks > 0)
// and refraction rays (one with kt > 0), and renders with a kernel compiled for exactly that
// set; inside it, a hit traces a secondary ray only where its material's coefficient is not
// zero. The picture is the same, bit for bit, as with every effect on for every hit
// (Effects::all(), what the minimal tracer does): a skipped ray would have been multiplied by 0.
#include <cstdint>
#include <string>

#include "06_minimal_tracer/minimal_tracer.h"  // RayCounts
#include "06_minimal_tracer/tracer/scene.h"
#include "06_minimal_tracer/tracer/scene_search.h"
#include "rt/image.h"

namespace rt {

struct Effects {
  bool shadows = true, reflection = true, refraction = true;
  bool skip_zero_weights = true;  // trace a secondary ray only where its coefficient is not 0

  static Effects all() { return {true, true, true, false}; }
  bool operator==(const Effects&) const = default;
};

// What the scene calls for.
Effects effects_needed(const Scene& scene);

// How the lecture previews shading: only the surface colour, then + diffuse, + specular, all.
enum class Shading { colour_only, diffuse, specular, full };

struct RenderOptions {
  Effects effects;  // usually effects_needed(scene)
  Shading shading = Shading::full;
  int threads = 0;       // 0: all hardware threads
  bool progress = true;  // a progress bar on a terminal for renders longer than a second
  // How rays find their hits: nullptr is every object in turn (ListSearch); chapter 09's
  // BVH gives the same picture, bit for bit, faster. It must be made for this scene.
  const SceneSearch* search = nullptr;
  // For the search made when `search` is nullptr: whether it asks the filters (filters.h)
  // before the chapters' routines. The picture is the same either way.
  bool filters = true;
};

struct Render {
  int width = 0, height = 0;
  std::vector<radiance> pixels;  // intensities, row-major, y down
  RayCounts counts;
  double seconds = 0;
};

// Renders the scene. The picture does not depend on the number of threads.
Render render(const Scene& scene, const RenderOptions& options);

// The render in the contest's ASCII format (255 x intensity).
ContestPicture to_contest_picture(const Render& render);

// The render as a picture (PNG: PngEncoding::linear keeps the contest's convention).
Image to_image(const Render& render);

// "rays primary=N shadow=N reflection=N refraction=N total=N"
std::string ray_statistics(const RayCounts& counts);

}  // namespace rt
