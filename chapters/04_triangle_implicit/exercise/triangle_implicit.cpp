// Chapter 04 exercises: read docs/04_triangle_implicit.md, then replace each RT_TODO.
// Check your work with:  ctest --preset student -L ch04
#include "04_triangle_implicit/triangle_implicit.h"

#include "rt/basis.h"  // rt::unit_vector_of
#include "rt/todo.h"

namespace rt {

Plane supporting_plane(const Triangle& triangle) {
  (void)triangle;
  RT_TODO("04", "rt::supporting_plane(triangle)",
          "docs/04_triangle_implicit.md#exercise-1-the-supporting-plane");
}

int dominant_axis(const vec3& normal) {
  (void)normal;
  RT_TODO("04", "rt::dominant_axis(normal)",
          "docs/04_triangle_implicit.md#exercise-2-the-projection");
}

vec2 drop_axis(const vec3& point, int axis) {
  (void)point, (void)axis;
  RT_TODO("04", "rt::drop_axis(point, axis)",
          "docs/04_triangle_implicit.md#exercise-2-the-projection");
}

bool inside_triangle_2d(const vec2& p, const vec2& a, const vec2& b, const vec2& c, real margin) {
  (void)p, (void)a, (void)b, (void)c, (void)margin;
  RT_TODO("04", "rt::inside_triangle_2d(p, a, b, c, margin)",
          "docs/04_triangle_implicit.md#exercise-3-inside-in-2d");
}

namespace implicit {

HitResult intersect(const Ray& ray, const Triangle& triangle, const Interval& interval) {
  (void)ray, (void)triangle, (void)interval;
  RT_TODO("04", "rt::implicit::intersect(ray, triangle, interval)",
          "docs/04_triangle_implicit.md#exercise-4-the-hit");
}

}  // namespace implicit
}  // namespace rt
