// Chapter 01, reference solution.
#include "01_rays/rays.h"

namespace rt {

vec3 point_at(const Ray& ray, real t) { return ray.origin + t * ray.direction; }

CameraFrame camera_frame(const CameraSpec& spec) {
  validate(spec);
  CameraFrame frame;
  frame.eye = spec.eye;
  frame.forward = glm::normalize(spec.look_at - spec.eye);
  // Gram-Schmidt in two cross products: right is perpendicular to the view and to the
  // given up; the true up is then perpendicular to both, whatever angle "up" made.
  frame.right = glm::normalize(glm::cross(frame.forward, spec.up));
  frame.up = glm::cross(frame.right, frame.forward);
  frame.half_height = std::tan(radians(spec.vertical_fov_degrees) / 2);
  frame.half_width = frame.half_height * real(spec.width) / real(spec.height);
  frame.width = spec.width;
  frame.height = spec.height;
  return frame;
}

Ray primary_ray(const CameraFrame& camera, int x, int y) {
  // The pixel's centre in [-1, 1] image coordinates: +0.5 for the centre, and y flipped
  // because image rows count downwards while camera.up points upwards.
  const real u = 2 * (real(x) + real(0.5)) / real(camera.width) - 1;
  const real v = 1 - 2 * (real(y) + real(0.5)) / real(camera.height);
  const vec3 through = camera.forward + (u * camera.half_width) * camera.right +
                       (v * camera.half_height) * camera.up;
  return {camera.eye, glm::normalize(through)};
}

}  // namespace rt
