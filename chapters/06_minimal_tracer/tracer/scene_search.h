#pragma once
// scene_search.h: how the course tracer finds what a ray hits among a scene's objects. Every
// search answers as a search of the whole list in order does (rt/search.h: the nearest hit,
// ties to the smaller id), bit for bit; a faster one (chapter 09's BVH) only skips objects it
// proves the ray cannot hit.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "06_minimal_tracer/tracer/scene.h"
#include "rt/search.h"

namespace rt {

class SceneSearch {
 public:
  virtual ~SceneSearch() = default;
  // The nearest object hit inside `interval`, ties to the smaller id; std::nullopt when none.
  virtual std::optional<NearestHit> nearest(const Ray& ray, const Interval& interval) const = 0;
  // Some object other than `skip` with a hit inside `interval` (a shadow ray's blocker; not
  // necessarily the nearest), or std::nullopt when none.
  virtual std::optional<std::size_t> first_blocker(const Ray& ray, const Interval& interval,
                                                   std::size_t skip) const = 0;
  // What the search is and what building it cost, one line ("list: 12 objects").
  virtual std::string statistics() const = 0;
};

// Every object in turn, in the order of the file (scene_intersect.h): the reference. With
// filters = false it asks the chapters' routines about every object (tracer --no-filters).
class ListSearch final : public SceneSearch {
 public:
  explicit ListSearch(const Scene& scene, bool filters = true);
  std::optional<NearestHit> nearest(const Ray& ray, const Interval& interval) const override;
  std::optional<std::size_t> first_blocker(const Ray& ray, const Interval& interval,
                                           std::size_t skip) const override;
  std::string statistics() const override;

 private:
  // An object as the filtered search sees it: a sphere's centre and r^2 side by side with
  // the others', so that a ray the filter turns away costs no call and no Hit record.
  struct Candidate {
    vec3 centre{};
    real rr = 0;
    const Sphere* sphere = nullptr;  // nullptr for any other kind of object
  };
  const Scene& scene_;
  bool filters_;
  std::vector<Candidate> candidates_;  // one per object, in the order of the file
};

}  // namespace rt
