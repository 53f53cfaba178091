#include "06_minimal_tracer/tracer/scene_search.h"

#include "06_minimal_tracer/tracer/scene_intersect.h"

namespace rt {

ListSearch::ListSearch(const Scene& scene, bool filters) : scene_(scene), filters_(filters) {
  candidates_.reserve(scene.objects.size());
  for (const SceneObject& object : scene.objects) {
    const Sphere* s = std::get_if<Sphere>(&object.shape);
    candidates_.push_back(s ? Candidate{s->centre, s->radius * s->radius, s} : Candidate{});
  }
}

// With the filters, a sphere the filter turns away is skipped here, before any call: what
// intersect(ray, object, interval, true) would answer for it (std::nullopt), without building
// that answer; a sphere it lets through goes straight to chapter 02's routine, as there.
// Every other object is asked as the list asks it.
std::optional<NearestHit> ListSearch::nearest(const Ray& ray, const Interval& interval) const {
  if (!filters_ || !(interval.min >= 0))
    return rt::nearest(scene_.objects.size(), interval,
                       [&](std::size_t id, const Interval& within) {
                         return intersect(ray, scene_.objects[id], within, filters_);
                       });
  const real a = glm::dot(ray.direction, ray.direction);
  NearestSoFar<Hit> search;
  for (std::size_t id = 0; id < candidates_.size(); ++id) {
    const Candidate& k = candidates_[id];
    if (!k.sphere) {
      search.offer(intersect(ray, scene_.objects[id], search.narrowed(interval), true), id);
    } else if (!clearly_missed(ray, a, k.centre, k.rr, interval.min)) {
      search.offer(intersect(ray, *k.sphere, search.narrowed(interval)), id);
    }
  }
  return search.best();
}

std::optional<std::size_t> ListSearch::first_blocker(const Ray& ray, const Interval& interval,
                                                     std::size_t skip) const {
  if (!filters_ || !(interval.min >= 0))
    return rt::first_blocker(
        scene_.objects.size(), interval, [&](std::size_t id, const Interval& within) {
          return id != skip && is_hit(ray, scene_.objects[id], within, filters_);
        });
  const real a = glm::dot(ray.direction, ray.direction);
  for (std::size_t id = 0; id < candidates_.size(); ++id) {
    const Candidate& k = candidates_[id];
    if (id == skip) continue;
    if (!k.sphere ? is_hit(ray, scene_.objects[id], interval, true)
                  : !clearly_missed(ray, a, k.centre, k.rr, interval.min) &&
                        intersect(ray, *k.sphere, interval).has_value())
      return id;
  }
  return std::nullopt;
}

std::string ListSearch::statistics() const {
  return "list: " + std::to_string(scene_.objects.size()) + " objects (" +
         std::to_string(scene_.triangle_count()) + " triangles), each tested by every ray" +
         (filters_ ? "" : ", no filters");
}

}  // namespace rt
