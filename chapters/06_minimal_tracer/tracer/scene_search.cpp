#include "06_minimal_tracer/tracer/scene_search.h"

#include "06_minimal_tracer/tracer/scene_intersect.h"

namespace rt {

std::optional<NearestHit> ListSearch::nearest(const Ray& ray, const Interval& interval) const {
  return rt::nearest(scene_.objects.size(), interval, [&](std::size_t id, const Interval& within) {
    return intersect(ray, scene_.objects[id], within, filters_);
  });
}

std::optional<std::size_t> ListSearch::first_blocker(const Ray& ray, const Interval& interval,
                                                     std::size_t skip) const {
  return rt::first_blocker(scene_.objects.size(), interval,
                           [&](std::size_t id, const Interval& within) {
                             return id != skip && is_hit(ray, scene_.objects[id], within, filters_);
                           });
}

std::string ListSearch::statistics() const {
  return "list: " + std::to_string(scene_.objects.size()) + " objects (" +
         std::to_string(scene_.triangle_count()) + " triangles), each tested by every ray" +
         (filters_ ? "" : ", no filters");
}

}  // namespace rt
