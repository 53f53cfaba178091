#include "06_minimal_tracer/tracer/tracer.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <exception>
#include <mutex>
#include <thread>

#include "01_rays/rays.h"
#include "06_minimal_tracer/tracer/scene_search.h"
#include "rt/progress.h"
#include "rt/search.h"
#include "rt/timer.h"

namespace rt {

Effects effects_needed(const Scene& scene) {
  Effects e{false, false, false, true};
  const bool any_light = !scene.lights().empty();
  bool any_diffuse = false;
  for (const Material& m : scene.materials) {
    any_diffuse |= m.kd != 0;
    e.reflection |= m.ks != 0;
    e.refraction |= m.kt != 0;
  }
  e.shadows = any_light && any_diffuse;
  return e;
}

namespace {

// Where a secondary ray starts, so that it does not hit the surface it leaves again at t ~ 0
// (acne). Two rules, chosen once per render:
//  - contest scenes: the contest's tolerance, a hit must be at least 1e-7 along the ray (the
//    directions are unit length), and the ray starts at the hit point. The minimal tracer's
//    rule, so that both draw the same picture. A fixed length, it fails at large scales
//    (chapter 08 measures that).
//  - JSON scenes: the ray starts off the surface, moved along the normal to the side it
//    leaves to, by k_spawn_relative times a bound on the size of the numbers the hit point
//    was computed from (its own coordinates, the incoming ray's origin, and a sphere's radius,
//    since a point put back onto a sphere is as exact as centre + radius); every hit with
//    t > 0 counts. It scales with the scene: moved 1e9 from the origin, a scene renders
//    without acne. (pbrt keeps a per-point error bound instead; chapter 08 measures that.)
constexpr Interval k_contest_hits{k_contest_tolerance, k_infinity, End::closed, End::open};
// The hit points of spheres, planes and triangles lie within a few ulps of those sizes (o + t d
// rounds at |o| + |t d|, a sphere's point at |centre| + r): 64 ulps is a tenfold margin, and
// far below anything a picture shows (at 1e9 from the origin it lifts a ray by 3e-5).
constexpr real k_spawn_relative = 64 * k_epsilon;

// distance - radius, for a point outside a light, is rounded by a few ulps of distance: 16 of
// them, and a point is certainly not on the light's surface (see first_in_front_of_light).
constexpr real k_outside_light_ulps = 16;

// The lights from last to first, the order in which the contest sums them.
std::vector<std::size_t> last_to_first(std::vector<std::size_t> ids) {
  std::reverse(ids.begin(), ids.end());
  return ids;
}

class Tracer {
 public:
  Tracer(const Scene& scene, const RenderOptions& options, const SceneSearch& search)
      : scene_(scene),
        options_(options),
        search_(search),
        hits_(scene.contest_size ? k_contest_hits : Interval::in_front()),
        lift_(scene.contest_size ? 0 : k_spawn_relative),
        lights_(last_to_first(scene.lights())),
        contest_camera_(scene.contest_size, scene.contest_aov) {}

  // The kernel for one set of effects, chosen once per render.
  template <bool Shadows, bool Reflection, bool Refraction>
  radiance trace(int level, const Ray& ray, RayCounts& counts) const {
    if (level-- == 0) return radiance(0);
    const std::optional<NearestHit> found = nearest(ray, hits_);
    if (!found) return scene_.ambient;
    const SceneObject& object = scene_.objects[found->id];
    const Material& m = scene_.materials[object.material];
    if (options_.shading == Shading::colour_only) return m.colour;

    const vec3& point = found->hit.point;
    const bool from_outside = glm::dot(ray.direction, found->hit.normal) < 0;
    const vec3 normal = from_outside ? found->hit.normal : -found->hit.normal;  // facing the ray
    const real eta = from_outside ? 1 / m.ir : m.ir;
    const bool skip = options_.effects.skip_zero_weights;
    // Where the secondary rays start: on the ray's side of the surface (shadow and reflection
    // rays) or on the other (refraction). For contest scenes lift_ is 0 and both are point.
    vec3 above = point, below = point;
    if (lift_ != 0) {
      const Sphere* sphere = std::get_if<Sphere>(&object.shape);
      const real radius = sphere ? sphere->radius : 0;
      const vec3 lift =
          lift_ * (largest_coordinate(point) + largest_coordinate(ray.origin) + radius) * normal;
      above = point + lift, below = point - lift;
    }

    radiance incoming = scene_.ambient;
    if constexpr (Shadows) {
      if (!skip || m.kd != 0)
        for (std::size_t j : lights_) {
          const Material& light = scene_.materials[scene_.objects[j].material];
          const vec3& centre = std::get<Sphere>(scene_.objects[j].shape).centre;
          const real strength = light.kl * glm::dot(normal, glm::normalize(centre - point));
          const ShadowQuery query{this, j, &counts};
          if (strength > 0 && lit(above, centre, j, shadow_probe(query)))
            incoming += strength * light.colour;
        }
    }
    radiance transmitted(0), reflected(0);
    if constexpr (Refraction) {
      if (!skip || m.kt != 0)
        if (const std::optional<vec3> refracted = refract(ray.direction, normal, eta)) {
          counts.refraction += level > 0;
          transmitted = trace<Shadows, Reflection, Refraction>(level, {below, *refracted}, counts);
        }
    }
    if constexpr (Reflection) {
      if (!skip || m.ks != 0) {
        counts.reflection += level > 0;
        reflected = trace<Shadows, Reflection, Refraction>(
            level, {above, reflect(ray.direction, normal)}, counts);
      }
    }
    return shade({m.colour, m.kd, m.ks, m.kt, m.kl}, incoming, reflected, transmitted);
  }

  Ray primary(const CameraFrame& frame, int x, int y) const {
    if (scene_.contest_size) return {vec3(0), contest_camera_.direction(x, y)};
    return primary_ray(frame, x, y);
  }

 private:
  // The one search of the scene: the nearest object hit in the interval, ties to the smaller id.
  std::optional<NearestHit> nearest(const Ray& ray, const Interval& interval) const {
    return search_.nearest(ray, interval);
  }

  // For lit(): the light if nothing lies between the point and it, else something that does.
  // The ray is aimed at the light's centre, so from outside the light it meets the light at
  // t = |centre - point| - r (times 1 / |direction|): only the other objects need a test, up
  // to there, and the search stops at the first one found.
  struct ShadowQuery {
    const Tracer* tracer;
    std::size_t light;
    RayCounts* counts;
  };
  static FirstHit shadow_probe(const ShadowQuery& query) {
    return [q = &query](const Ray& ray) {
      return q->tracer->first_in_front_of_light(ray, q->light, *q->counts);
    };
  }

  std::optional<std::size_t> first_in_front_of_light(const Ray& ray, std::size_t light,
                                                     RayCounts& counts) const {
    ++counts.shadow;
    const Sphere& shape = std::get<Sphere>(scene_.objects[light].shape);
    const real distance = glm::length(shape.centre - ray.origin);
    // Only from clearly outside does the ray meet the light's near side first. From inside,
    // or from the light's own surface (a luminous sphere seen from within, shading itself),
    // it meets the far side, and whatever lies between can block it: the full search, as the
    // minimal tracer does. "Clearly": beyond the hit interval's start and the rounding of
    // distance - radius (a few ulps of distance).
    const real t_light = (distance - shape.radius) / glm::length(ray.direction);
    if (!(t_light > hits_.min + k_outside_light_ulps * k_epsilon * distance))
      return nearest_id(ray);
    const Interval before{hits_.min, t_light, hits_.min_end, End::open};
    const std::optional<std::size_t> blocker = search_.first_blocker(ray, before, light);
    return blocker ? blocker : light;
  }

  std::optional<std::size_t> nearest_id(const Ray& ray) const {
    const auto hit = nearest(ray, hits_);
    return hit ? std::optional<std::size_t>(hit->id) : std::nullopt;
  }

  const Scene& scene_;
  const RenderOptions& options_;
  const SceneSearch& search_;
  const Interval hits_;  // which t count as a hit, for every ray
  const real
      lift_;  // secondary rays start this much times the sizes behind the point off the surface
  std::vector<std::size_t> lights_;
  ContestCamera contest_camera_;  // its tangent once per render, not once per pixel
};

template <bool S, bool R, bool T>
void render_rows(const Tracer& tracer, const Scene& scene, const CameraFrame& frame,
                 std::atomic<int>& next_row, Render& out, RayCounts& total, Progress* progress) {
  RayCounts
      counts;  // on this thread's stack: counters shared between threads would share cache lines
  for (int y = next_row++; y < out.height; y = next_row++) {
    for (int x = 0; x < out.width; ++x) {
      ++counts.primary;
      out.pixels[std::size_t(y) * std::size_t(out.width) + std::size_t(x)] =
          tracer.trace<S, R, T>(scene.depth, tracer.primary(frame, x, y), counts);
    }
    if (progress) progress->advance();
  }
  total = counts;
}

using RowRenderer = void (*)(const Tracer&, const Scene&, const CameraFrame&, std::atomic<int>&,
                             Render&, RayCounts&, Progress*);

// One kernel per set of effects, chosen here once.
RowRenderer kernel_for(const Effects& e) {
  static constexpr RowRenderer kernels[8] = {
      render_rows<false, false, false>, render_rows<false, false, true>,
      render_rows<false, true, false>,  render_rows<false, true, true>,
      render_rows<true, false, false>,  render_rows<true, false, true>,
      render_rows<true, true, false>,   render_rows<true, true, true>};
  return kernels[(e.shadows ? 4 : 0) + (e.reflection ? 2 : 0) + (e.refraction ? 1 : 0)];
}

}  // namespace

Render render(const Scene& scene, const RenderOptions& options) {
  Timer timer;
  Render out;
  out.width = scene.width();
  out.height = scene.height();
  validate_image_size(out.width, out.height, "render");
  out.pixels.assign(std::size_t(out.width) * std::size_t(out.height), radiance(0));
  const CameraFrame frame = scene.contest_size ? CameraFrame{} : camera_frame(scene.camera);
  const ListSearch list(scene, options.filters);
  const Tracer tracer(scene, options, options.search ? *options.search : list);
  const unsigned hardware = std::max(1u, std::thread::hardware_concurrency());
  const int threads =
      std::clamp(options.threads > 0 ? options.threads : int(hardware), 1, std::max(1, out.height));
  std::atomic<int> next_row{0};
  std::vector<RayCounts> counts(static_cast<std::size_t>(threads));
  Progress progress("render", std::size_t(out.height));
  Progress* bar = options.progress ? &progress : nullptr;
  const RowRenderer rows = kernel_for(options.effects);
  // An exception on a worker thread (an exercise not implemented yet, memory) must reach the
  // caller, not end the program: the first one is kept, the others stop at their next row.
  std::exception_ptr failure;
  std::mutex failure_mutex;
  const auto work = [&](std::size_t i) {
    try {
      rows(tracer, scene, frame, next_row, out, counts[i], bar);
    } catch (...) {
      const std::lock_guard<std::mutex> lock(failure_mutex);
      if (!failure) failure = std::current_exception();
      next_row = out.height;
    }
  };
  std::vector<std::thread> workers;
  for (int i = 1; i < threads; ++i) workers.emplace_back(work, std::size_t(i));
  work(0);
  for (std::thread& w : workers) w.join();
  if (failure) std::rethrow_exception(failure);
  for (const RayCounts& c : counts) out.counts += c;
  out.seconds = timer.seconds();
  return out;
}

ContestPicture to_contest_picture(const Render& render) {
  ContestPicture p{render.width, {}};
  p.values.reserve(render.pixels.size());
  for (const radiance& c : render.pixels) p.values.push_back(255.0 * c);
  return p;
}

Image to_image(const Render& render) {
  Image image(render.width, render.height);
  for (std::size_t i = 0; i < render.pixels.size(); ++i)
    image.pixels()[i] = to_colour(render.pixels[i]);
  return image;
}

std::string ray_statistics(const RayCounts& c) {
  char line[256];
  std::snprintf(
      line, sizeof line, "rays primary=%llu shadow=%llu reflection=%llu refraction=%llu total=%llu",
      (unsigned long long)c.primary, (unsigned long long)c.shadow, (unsigned long long)c.reflection,
      (unsigned long long)c.refraction, (unsigned long long)c.total());
  return line;
}

}  // namespace rt
