#include "07_more_primitives/more_primitives.h"

#include <algorithm>
#include <cmath>

#include "06_minimal_tracer/tracer/scene_reader.h"

namespace rt {
namespace {

// A solid of revolution between the discs of radius `radius` around `from` and `to`: the box
// of both discs, each taken as the cube of its radius (a little larger, never smaller).
Box disc_bounds(const vec3& from, const vec3& to, real radius) {
  return united(Box{from - vec3(radius), from + vec3(radius)},
                Box{to - vec3(radius), to + vec3(radius)});
}

Box bounds_of(const Cylinder& c) { return disc_bounds(c.base, c.top, c.radius); }
Box bounds_of(const Cone& c) { return disc_bounds(c.apex, c.base, c.radius); }
Box bounds_of(const Torus& t) {
  const real reach = t.major_radius + t.minor_radius;
  return {t.centre - vec3(reach), t.centre + vec3(reach)};
}
// rho^2 = a z^2 + b z + c is largest at an end of [z_min, z_max] (a >= 0: convex in z).
Box bounds_of(const Quadric& q) {
  const auto rho2 = [&](real z) { return q.a * z * z + q.b * z + q.c; };
  const real radius = std::sqrt(std::max({rho2(q.z_min), rho2(q.z_max), real(0)}));
  const vec3 u = glm::normalize(q.axis);
  return disc_bounds(q.origin + q.z_min * u, q.origin + q.z_max * u, radius);
}

template <class Primitive>
class PrimitiveShape final : public Shape {
 public:
  explicit PrimitiveShape(const Primitive& primitive) : primitive_(primitive) {}
  HitResult intersect(const Ray& ray, const Interval& interval) const override {
    return rt::intersect(ray, primitive_, interval);
  }
  std::optional<Box> bounds() const override { return bounds_of(primitive_); }

 private:
  Primitive primitive_;
};

// What every reader below checks: a positive, finite size no larger than a coordinate may be.
real positive_length(const SceneReader& r, const char* key) {
  const real x = r.number(key, 0, k_max_coordinate, "a length > 0");
  if (!(x > 0)) r.at(key).fail("0 is out of range; expected a length > 0");
  return x;
}

// A cylinder (base, top) or a cone (apex, base): two points apart, a radius and "capped".
template <class Solid>
std::shared_ptr<const Shape> read_axial_solid(const SceneReader& r, const char* from,
                                              const char* to, const char* what, const char* keys) {
  const vec3 a = r.vector(from), b = r.vector(to);
  const Solid solid{a, b, positive_length(r, "radius"), r.boolean_or("capped", true)};
  r.require_apart(a, b, from, to, what);
  r.no_other_keys(keys);
  return make_shape(solid);
}

std::shared_ptr<const Shape> read_cylinder(const SceneReader& r) {
  return read_axial_solid<Cylinder>(r, "base", "top", "a cylinder with a height",
                                    "base, top, radius or capped");
}

std::shared_ptr<const Shape> read_cone(const SceneReader& r) {
  return read_axial_solid<Cone>(r, "apex", "base", "a cone with a height",
                                "apex, base, radius or capped");
}

std::shared_ptr<const Shape> read_torus(const SceneReader& r) {
  Torus t{r.vector("centre"), r.vector("axis"), positive_length(r, "major_radius"),
          positive_length(r, "minor_radius")};
  r.direction("axis", "an axis direction");
  if (!(t.minor_radius < t.major_radius))
    r.at("minor_radius")
        .fail(
            "is not below major_radius; expected a ring with a hole (minor_radius < major_radius)");
  if (!(t.minor_radius >= k_min_tube_ratio * t.major_radius))
    r.at("minor_radius")
        .fail("is thinner than " + number_text(k_min_tube_ratio) +
              " major_radius; expected a tube the torus solver resolves (see torus.h)");
  r.no_other_keys("centre, axis, major_radius or minor_radius");
  return make_shape(t);
}

std::shared_ptr<const Shape> read_paraboloid(const SceneReader& r) {
  const vec3 vertex = r.vector("vertex"), top = r.vector("top");
  const real radius = positive_length(r, "radius");
  const bool capped = r.boolean_or("capped", true);
  r.require_apart(vertex, top, "vertex", "top", "a paraboloid with a height");
  r.no_other_keys("vertex, top, radius or capped");
  return make_shape(paraboloid(vertex, top, radius, capped));
}

std::shared_ptr<const Shape> read_hyperboloid(const SceneReader& r) {
  const vec3 centre = r.vector("centre"), end = r.vector("end");
  const real waist = positive_length(r, "waist_radius"),
             end_radius = positive_length(r, "end_radius");
  const bool capped = r.boolean_or("capped", true);
  r.require_apart(centre, end, "centre", "end", "a hyperboloid with a height");
  if (!(end_radius > waist))
    r.at("end_radius").fail("is not above waist_radius; expected the ends wider than the waist");
  r.no_other_keys("centre, end, waist_radius, end_radius or capped");
  return make_shape(hyperboloid(centre, end, waist, end_radius, capped));
}

}  // namespace

std::shared_ptr<const Shape> make_shape(const Quadric& quadric) {
  return std::make_shared<PrimitiveShape<Quadric>>(quadric);
}
std::shared_ptr<const Shape> make_shape(const Cylinder& cylinder) {
  return std::make_shared<PrimitiveShape<Cylinder>>(cylinder);
}
std::shared_ptr<const Shape> make_shape(const Cone& cone) {
  return std::make_shared<PrimitiveShape<Cone>>(cone);
}
std::shared_ptr<const Shape> make_shape(const Torus& torus) {
  return std::make_shared<PrimitiveShape<Torus>>(torus);
}

const ObjectKinds& more_primitive_kinds() {
  static const ObjectKinds kinds{{"cylinder", read_cylinder},
                                 {"cone", read_cone},
                                 {"torus", read_torus},
                                 {"paraboloid", read_paraboloid},
                                 {"hyperboloid", read_hyperboloid}};
  return kinds;
}

}  // namespace rt
