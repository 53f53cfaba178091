// Chapter 06 exercises: read docs/06_minimal_tracer.md, then replace each RT_TODO.
// Check your work with:  ctest --preset student -L ch06
#include "06_minimal_tracer/shading.h"

#include "rt/todo.h"

namespace rt {

vec3 reflect(const vec3& d, const vec3& n) {
  (void)d, (void)n;
  RT_TODO("06", "rt::reflect(d, n)", "docs/06_minimal_tracer.md#exercise-1-reflection");
}

std::optional<vec3> refract(const vec3& d, const vec3& n, real eta) {
  (void)d, (void)n, (void)eta;
  RT_TODO("06", "rt::refract(d, n, eta)", "docs/06_minimal_tracer.md#exercise-2-refraction");
}

bool lit(const vec3& point, const vec3& light_centre, std::size_t light,
         const FirstHit& first_hit) {
  (void)point, (void)light_centre, (void)light, (void)first_hit;
  RT_TODO("06", "rt::lit(point, light_centre, light, first_hit)",
          "docs/06_minimal_tracer.md#exercise-3-the-shadow-test");
}

radiance shade(const Surface& surface, const radiance& incoming, const radiance& reflected,
               const radiance& transmitted) {
  (void)surface, (void)incoming, (void)reflected, (void)transmitted;
  RT_TODO("06", "rt::shade(surface, incoming, reflected, transmitted)",
          "docs/06_minimal_tracer.md#exercise-4-the-shading-formula");
}

}  // namespace rt
