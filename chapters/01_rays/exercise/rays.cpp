// Chapter 01 exercises: read docs/01_rays.md, then replace each RT_TODO with your code.
// Check your work with:  ctest --preset student -L ch01
#include "01_rays/rays.h"

#include "rt/todo.h"

namespace rt {

vec3 point_at(const Ray& ray, real t) {
  (void)ray, (void)t;
  RT_TODO("01", "rt::point_at(ray, t)", "docs/01_rays.md#exercise-1-the-point-on-a-ray");
}

CameraFrame camera_frame(const CameraSpec& spec) {
  (void)spec;
  RT_TODO("01", "rt::camera_frame(spec)", "docs/01_rays.md#exercise-2-the-cameras-frame");
}

Ray primary_ray(const CameraFrame& camera, int x, int y) {
  (void)camera, (void)x, (void)y;
  RT_TODO("01", "rt::primary_ray(camera, x, y)",
          "docs/01_rays.md#exercise-3-the-primary-ray-through-a-pixel");
}

}  // namespace rt
