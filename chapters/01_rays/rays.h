#pragma once
// Chapter 01: rays and the pinhole camera (docs/01_rays.md).
//
// Backward ray tracing starts at the eye: for every pixel, one primary ray leaves the
// pinhole and passes through the centre of that pixel on the image plane. This header is
// the contract of the chapter's three exercises; exercise/rays.cpp is where you write them,
// solution/rays.cpp is the reference.
#include "rt/camera.h"
#include "rt/ray.h"

namespace rt {

// --- Exercise 1: the point on a ray -------------------------------------------------------
// r(t) = o + t d (origin + t * direction), for any t: t is not clamped, and a negative t is
// the point behind the origin on the same line. The direction is used as it is, not
// normalized: t = 1 is one whole direction further on.
vec3 point_at(const Ray& ray, real t);

// --- Exercise 2: the camera's frame -------------------------------------------------------
// Everything primary_ray needs, computed once per image. The page's symbols are in [ ].
struct CameraFrame {
  vec3 eye{};      // the camera's eye, the pinhole; every primary ray starts here
  vec3 forward{};  // normalize(look_at - eye): unit, from the eye towards look_at
  vec3 right{};    // normalize(forward x up) with the given up: unit, perpendicular to forward
                   // and to the given up; image x grows along it
  vec3 up{};       // [up'] right x forward: unit, perpendicular to forward and right, on the
                   // side of the given up; image y grows *against* it
  real half_height = 0;  // [h] tan(fov / 2), fov = vertical_fov_degrees in radians: half the
                         // image plane's height at distance 1
  real half_width = 0;   // [w] half_height * width / height in real (not int) arithmetic:
                         // square pixels
  int width = 0;         // the camera's image size, copied
  int height = 0;
};

// Validates spec first (rt::validate, which throws rt::invalid_input with a message naming
// the field; let it through unchanged), then returns its frame. forward, right and up are
// orthonormal and right-handed in the sense cross(right, forward) = up, like x, y, z in a world
// where y looks ahead and z is up.
CameraFrame camera_frame(const CameraSpec& spec);

// --- Exercise 3: the primary ray through a pixel ------------------------------------------
// The ray from camera.eye through the centre (x + 0.5, y + 0.5) of pixel (x, y): x counts
// columns to the right from 0 at the left edge, y counts rows down from 0 at the top edge.
// With u = 2 (x + 0.5) / width - 1 and v = 1 - 2 (y + 0.5) / height (y flipped), the
// direction is normalize(forward + u half_width right + v half_height up): unit length, so t
// is the distance from the eye. Pixels outside the image extrapolate.
Ray primary_ray(const CameraFrame& camera, int x, int y);

}  // namespace rt
