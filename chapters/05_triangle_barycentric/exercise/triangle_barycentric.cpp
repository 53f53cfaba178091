// Chapter 05 exercises: read docs/05_triangle_barycentric.md, then replace each RT_TODO.
// Check your work with:  ctest --preset student -L ch05
#include "05_triangle_barycentric/triangle_barycentric.h"

#include "rt/basis.h"  // rt::unit_vector_of
#include "rt/exact.h"  // rt::dot_adaptive, rt::triple_product_adaptive
#include "rt/todo.h"

namespace rt {

std::optional<vec3> barycentric(const vec3& point, const Triangle& triangle) {
  (void)point, (void)triangle;
  RT_TODO("05", "rt::barycentric(point, triangle)",
          "docs/05_triangle_barycentric.md#exercise-1-barycentric-coordinates");
}

HitResult intersect(const Ray& ray, const Triangle& triangle, const Interval& interval) {
  (void)ray, (void)triangle, (void)interval;
  RT_TODO("05", "rt::intersect(ray, triangle, interval)",
          "docs/05_triangle_barycentric.md#exercise-2-the-hit-by-cramers-rule");
}

}  // namespace rt
