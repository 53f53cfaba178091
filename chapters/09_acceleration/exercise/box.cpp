// Chapter 09 exercise: read docs/09_acceleration.md, then replace the RT_TODO with your code.
// Check your work with:  ctest --preset student -L ch09
#include "09_acceleration/box.h"

#include <cmath>

#include "rt/todo.h"

namespace rt {

std::optional<BoxSpan> intersect(const Ray& ray, const Box& box, const Interval& interval) {
  (void)ray, (void)box, (void)interval;
  RT_TODO("09", "rt::intersect(ray, box, interval)",
          "docs/09_acceleration.md#the-exercise-the-slab-test");
}

}  // namespace rt
