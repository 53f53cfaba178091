// Chapter 02 exercise: read docs/02_sphere.md, then replace the RT_TODO with your code.
// Check your work with:  ctest --preset student -L ch02
#include "02_sphere/sphere.h"

#include "rt/exact.h"  // rt::power_of_point: you will want it for the hard cases
#include "rt/todo.h"

namespace rt {

HitResult intersect(const Ray& ray, const Sphere& sphere, const Interval& interval) {
  (void)ray, (void)sphere, (void)interval;
  RT_TODO("02", "rt::intersect(ray, sphere, interval)", "docs/02_sphere.md#the-exercise");
}

}  // namespace rt
