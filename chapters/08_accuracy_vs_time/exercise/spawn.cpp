// Chapter 08 exercise: read docs/08_accuracy_vs_time.md, then replace the RT_TODO.
// Check your work with:  ctest --preset student -L ch08
#include "08_accuracy_vs_time/spawn.h"

#include <cmath>

#include "rt/todo.h"

namespace rt::study {

template <class T>
V3<T> offset_ray_origin(const V3<T>& p, const V3<T>& error, const V3<T>& n, const V3<T>& d) {
  (void)p, (void)error, (void)n, (void)d;
  RT_TODO("08", "rt::study::offset_ray_origin(p, error, n, d)",
          "docs/08_accuracy_vs_time.md#exercise-the-error-bound-offset");
}

// The study uses these three precisions.
template V3<float> offset_ray_origin(const V3<float>&, const V3<float>&, const V3<float>&,
                                     const V3<float>&);
template V3<double> offset_ray_origin(const V3<double>&, const V3<double>&, const V3<double>&,
                                      const V3<double>&);
template V3<long double> offset_ray_origin(const V3<long double>&, const V3<long double>&,
                                           const V3<long double>&, const V3<long double>&);

}  // namespace rt::study
