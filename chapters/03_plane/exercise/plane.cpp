// Chapter 03 exercises: read docs/03_plane.md, then replace each RT_TODO with your code.
// Check your work with:  ctest --preset student -L ch03
#include "03_plane/plane.h"

#include "rt/basis.h"  // rt::unit_vector_of: a normalize that survives tiny normals
#include "rt/exact.h"  // rt::dot_accurate, rt::dot_minus_accurate: for the hard cases
#include "rt/todo.h"

namespace rt {

Plane plane_through(const vec3& point, const vec3& normal) {
  (void)point, (void)normal;
  RT_TODO("03", "rt::plane_through(point, normal)",
          "docs/03_plane.md#exercise-1-from-a-point-and-a-normal");
}

HitResult intersect(const Ray& ray, const Plane& plane, const Interval& interval) {
  (void)ray, (void)plane, (void)interval;
  RT_TODO("03", "rt::intersect(ray, plane, interval)", "docs/03_plane.md#exercise-2-the-hit");
}

}  // namespace rt
