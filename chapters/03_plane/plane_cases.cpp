#include "03_plane/plane_cases.h"

#include <cmath>

#include "rt/basis.h"
#include "rt/exact.h"

namespace rt {
namespace {

PlaneCase with_reference(const Ray& ray, const Plane& plane) {
  const auto t = reference_plane_t(ray, plane);
  return {ray, plane, t ? real(*t) : std::nan("")};
}

// The plane through a point (not plane_through: that is the student's exercise, and these
// sets must not depend on it).
Plane plane_at(const vec3& point, const vec3& normal) {
  return {normal, dot_accurate(normal, point)};
}

// A random plane: a normal of random direction and length, through a point in a cube.
Plane random_plane(Random& random, real half_size) {
  return plane_at(random.in_cube(half_size), random.unit_vector() * random.uniform(0.5, 2));
}

}  // namespace

std::vector<PlaneCase> grazing_plane_cases(int count, std::uint64_t seed) {
  Random random(seed);
  std::vector<PlaneCase> cases;
  while (int(cases.size()) < count) {
    const Plane plane = random_plane(random, 10);
    const Basis frame = orthonormal_basis(unit_vector_of(plane.normal));
    const real angle = std::pow(10.0, random.uniform(-12, -6));
    const real around = random.uniform(0, 2 * k_pi);
    // Mostly along the plane, a hair towards it: n . dir is a sum of terms that cancel.
    const vec3 along = std::cos(around) * frame.tangent + std::sin(around) * frame.bitangent;
    const vec3 direction = along - angle * frame.normal;
    const vec3 origin = random.in_cube(10) + 5.0 * frame.normal;
    const PlaneCase c = with_reference({origin, direction}, plane);
    if (std::isfinite(c.t) && c.t > 0) cases.push_back(c);
  }
  return cases;
}

std::vector<PlaneCase> near_plane_origin_cases(int count, std::uint64_t seed) {
  Random random(seed);
  std::vector<PlaneCase> cases;
  while (int(cases.size()) < count) {
    const real far = std::pow(10.0, random.uniform(3, 6));
    const vec3 unit_normal = random.unit_vector();
    const vec3 on_plane = unit_normal * far + random.in_cube(far);
    const Plane plane = plane_at(on_plane, unit_normal * random.uniform(0.5, 2));
    const real hair = std::pow(10.0, random.uniform(-15, -9)) * glm::length(on_plane);
    const vec3 origin = on_plane + hair * unit_normal;
    vec3 direction = random.unit_vector();
    if (glm::dot(direction, unit_normal) > -0.3) direction = direction - 1.3 * unit_normal;
    const PlaneCase c = with_reference({origin, direction}, plane);
    if (std::isfinite(c.t) && c.t != 0) cases.push_back(c);
  }
  return cases;
}

std::vector<PlaneCase> extreme_normal_cases(int count, std::uint64_t seed) {
  Random random(seed);
  std::vector<PlaneCase> cases;
  while (int(cases.size()) < count) {
    const real size = std::pow(10.0, (cases.size() % 2 ? 1 : -1) * random.uniform(150, 300));
    const Plane plane = plane_at(random.in_cube(10), random.unit_vector() * size);
    const vec3 origin = random.in_cube(20);
    const PlaneCase c = with_reference({origin, random.unit_vector()}, plane);
    if (std::isfinite(c.t) && c.t > 0) cases.push_back(c);
  }
  return cases;
}

}  // namespace rt
