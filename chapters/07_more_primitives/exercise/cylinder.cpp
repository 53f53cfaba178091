// Chapter 07 exercise: read docs/07_more_primitives.md, then replace the RT_TODO.
// Check your work with:  ctest --preset student -L ch07
#include "07_more_primitives/cylinder.h"

#include "02_sphere/sphere.h"  // chapter 02: rt::intersect(ray, sphere, interval) for the side
#include "03_plane/plane.h"    // chapter 03: rt::intersect(ray, plane, interval) for the caps
#include "rt/todo.h"

namespace rt {

HitResult intersect(const Ray& ray, const Cylinder& cylinder, const Interval& interval) {
  (void)ray, (void)cylinder, (void)interval;
  RT_TODO("07", "rt::intersect(ray, cylinder, interval)",
          "docs/07_more_primitives.md#exercise-the-finite-cylinder");
}

}  // namespace rt
