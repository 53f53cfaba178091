#pragma once
// Chapter 08: one scene rendered in float, double and long double with each way of spawning
// shadow rays, to see what the per-test numbers mean for a picture. The scene (three spheres
// on a ground plane, one point light, diffuse shading with hard shadows) is built at a scale:
// every coordinate and length times `scale`, so that only the rounding changes with it.
#include <string>

#include "08_accuracy_vs_time/study.h"
#include "rt/image.h"

namespace rt::study {

struct RenderSetup {
  double scale = 1;
  Spawn spawn = Spawn::error_bound;
  int width = 160, height = 100;
};

// Grey values (0..1) of the scene in the scalar T, rendered on one thread.
template <class T>
Image render_scene(const RenderSetup& setup);

struct RenderScore {
  double seconds = 0;
  double rmse = 0;            // against the reference render
  int visibly_different = 0;  // pixels more than 2/255 away from the reference
};
// The reference: long double with the error-bound offset, at the same scale and size.
RenderScore score_render(const Image& image, const Image& reference, double seconds);

}  // namespace rt::study
