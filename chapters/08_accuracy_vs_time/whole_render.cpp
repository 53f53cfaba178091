#include "08_accuracy_vs_time/whole_render.h"

#include <cmath>
#include <limits>
#include <optional>

#include "01_rays/rays.h"
#include "08_accuracy_vs_time/spawn.h"
#include "rt/search.h"

namespace rt::study {
namespace {

template <class T>
struct Ball {
  V3<T> centre;
  T radius;
};

}  // namespace

template <class T>
Image render_scene(const RenderSetup& setup) {
  const double s = setup.scale;
  const Ball<T> balls[3] = {{as<T>(s * vec3(0, 1, 0)), T(s)},
                            {as<T>(s * vec3(2.2, 0.7, 1)), T(0.7 * s)},
                            {as<T>(s * vec3(-2, 0.5, 0.8)), T(0.5 * s)}};
  const V3<T> light = as<T>(s * vec3(4, 8, 6));
  const CameraFrame camera = camera_frame(
      {s * vec3(0, 2.5, 7), s * vec3(0, 0.7, 0), {0, 1, 0}, 40, setup.width, setup.height});
  constexpr T eps = std::numeric_limits<T>::epsilon();

  // The nearest hit of the scene: which object (-1: none; 3: the ground y = 0), t, the point
  // and its error bound, the normal.
  struct Found {
    int object = -1;
    T t = 0;
    V3<T> point{}, error{}, normal{};
  };
  // Object i's nearest hit beyond t_min (std::nullopt: none): the three balls, then the ground.
  struct Candidate {
    T t;
  };
  const auto hit_of = [&](int i, const V3<T>& o, const V3<T>& d,
                          T t_min) -> std::optional<Candidate> {
    const Answer a = i < 3 ? sphere_stable<T>({o, d, balls[i].centre, balls[i].radius}, t_min)
                           : plane_guarded<T>({o, d, V3<T>(0, 1, 0), T(0)}, t_min);
    return a.hit ? std::optional<Candidate>(Candidate{T(a.t)}) : std::nullopt;
  };
  constexpr int k_objects = 4;
  // The one rule of every search (search.h): the smallest t, ties to the smaller id.
  const auto nearest = [&](const V3<T>& o, const V3<T>& d, T t_min, T t_max) {
    NearestSoFar<Candidate> search;
    for (int i = 0; i < k_objects; ++i)
      if (const auto hit = hit_of(i, o, d, t_min); hit && hit->t < t_max)
        search.offer(*hit, std::size_t(i));
    Found f;
    if (!search.best()) return f;
    f.object = int(search.best()->id);
    f.t = search.best()->hit.t;
    const V3<T> on_line = o + f.t * d;
    if (f.object < 3) {  // put back on the sphere, as chapter 02 does
      const Ball<T>& b = balls[f.object];
      f.normal = glm::normalize(on_line - b.centre);
      f.point = b.centre + b.radius * f.normal;
      f.error = reprojected_point_error(b.centre, b.radius);
    } else {  // o + t d: its rounding, a few ulps of |o| + |t d| (the plane is exact: y = 0)
      f.normal = V3<T>(0, 1, 0);
      f.point = V3<T>(on_line.x, T(0), on_line.z);
      f.error = T(8) * eps * (glm::abs(o) + glm::abs(f.t * d));
    }
    return f;
  };

  Image image(setup.width, setup.height);
  for (int y = 0; y < setup.height; ++y)
    for (int x = 0; x < setup.width; ++x) {
      const Ray ray = primary_ray(camera, x, y);
      const Found hit = nearest(as<T>(ray.origin), as<T>(ray.direction), T(0),
                                std::numeric_limits<T>::infinity());
      float grey = 0.05f;
      if (hit.object >= 0) {
        const V3<T> to_light = light - hit.point;
        const T cosine = glm::dot(hit.normal, glm::normalize(to_light));
        bool lit = cosine > T(0);
        if (lit) {
          // The shadow ray runs from the point (t = 0) to the light (t = 1).
          V3<T> origin = hit.point;
          T t_min = 0;
          if (setup.spawn == Spawn::fixed_t_min) t_min = T(k_fixed_t_min) / glm::length(to_light);
          if (setup.spawn == Spawn::fixed_offset)
            origin = hit.point + T(k_fixed_offset) * hit.normal;
          if (setup.spawn == Spawn::error_bound)
            origin = offset_ray_origin(hit.point, hit.error, hit.normal, to_light);
          // Lit when no object has a hit before the light (t < 1): any hit will do.
          lit = true;
          for (int i = 0; i < k_objects && lit; ++i)
            if (const auto hit = hit_of(i, origin, light - origin, t_min)) lit = !(hit->t < T(1));
        }
        grey = float(0.1 + 0.85 * (lit ? double(cosine) : 0.0));
      }
      image.at(x, y) = colour(grey);
    }
  return image;
}

template Image render_scene<float>(const RenderSetup&);
template Image render_scene<double>(const RenderSetup&);
template Image render_scene<long double>(const RenderSetup&);

RenderScore score_render(const Image& image, const Image& reference, double seconds) {
  RenderScore score;
  score.seconds = seconds;
  double sum = 0;
  for (std::size_t i = 0; i < image.pixels().size(); ++i) {
    const double difference = double(image.pixels()[i].r) - double(reference.pixels()[i].r);
    sum += difference * difference;
    score.visibly_different += std::abs(difference) > 2.0 / 255;
  }
  score.rmse = std::sqrt(sum / double(image.pixels().size()));
  return score;
}

}  // namespace rt::study
