#pragma once
// render.h: the pixel loop every chapter's picture uses (not an exercise).
//
// render(camera, shade) calls shade(primary_ray(camera, x, y)) for every pixel and returns
// the picture. Rows are independent; this loop runs them in order, on one thread.
#include "01_rays/rays.h"
#include "rt/image.h"

namespace rt {

template <class Shade>
Image render(const CameraFrame& camera, Shade&& shade) {
  Image image(camera.width, camera.height);
  for (int y = 0; y < camera.height; ++y)
    for (int x = 0; x < camera.width; ++x) image.at(x, y) = shade(primary_ray(camera, x, y));
  return image;
}

}  // namespace rt
