#pragma once
// triangle_cases.h: the hard cases of ray-triangle intersection, and the textbook implicit
// method to compare with. Not an exercise: the tests, the chapters' executables and
// chapter 08 measure on these same sets.
#include <cstdint>
#include <cstdio>
#include <optional>
#include <vector>

#include "04_triangle_implicit/triangle_implicit.h"
#include "rt/double_double.h"
#include "rt/mesh.h"
#include "rt/random.h"
#include "rt/search.h"

namespace rt {

// --- Watertightness ------------------------------------------------------------------------
// Rays from points near `inside` (within 1e-3 of the mesh's size) aimed exactly at every
// vertex of the mesh and at `points_per_edge` points on every edge (as rounded): rays that
// cross the surface where two or more triangles meet. A closed mesh must stop every one.
std::vector<Ray> seam_rays(const Mesh& mesh, const vec3& inside, int points_per_edge,
                           std::uint64_t seed);

// The nearest hit of the ray on any of the mesh's triangles, by brute force (rt::nearest,
// search.h: each triangle may only report a hit no farther than the nearest so far; ties go
// to the first triangle).
template <class Intersect>
HitResult intersect_mesh(const Ray& ray, const Mesh& mesh, const Interval& interval,
                         Intersect&& intersect_triangle) {
  const std::optional<NearestHit> found =
      nearest(mesh.triangles.size(), interval, [&](std::size_t i, const Interval& within) {
        const auto [a, b, c] = mesh.corners(i);
        return intersect_triangle(ray, Triangle{a, b, c}, within);
      });
  return found ? HitResult(found->hit) : std::nullopt;
}

// How many of the rays hit none of the mesh's triangles (t > 0).
template <class Intersect>
int count_leaks(const Mesh& mesh, const std::vector<Ray>& rays, Intersect&& intersect_triangle) {
  int leaks = 0;
  for (const Ray& ray : rays)
    leaks += !intersect_mesh(ray, mesh, Interval::in_front(), intersect_triangle);
  return leaks;
}

// The chapters' leak table: rays from inside an icosphere of radius 1 (320 triangles) aimed
// at its vertices and edge points, near the origin and far from it (offsets 0, 1e4, 1e6), and
// how many hit nothing by method a and by method b, in columns `width` characters wide.
template <class IntersectA, class IntersectB>
void print_leak_table(const char* name_a, IntersectA&& a, const char* name_b, IntersectB&& b,
                      int width) {
  std::printf(
      "  precision: leaks (rays from inside aimed at vertices and edge points that hit "
      "nothing)\n");
  std::printf("    %-40s %*s %*s\n", "icosphere of radius 1, 320 triangles, at", width, name_a,
              width, name_b);
  for (double offset : {0.0, 1e4, 1e6}) {
    const vec3 centre = offset * vec3(1, -1, 1);
    const Mesh mesh = icosphere(2, centre, 1);
    const std::vector<Ray> rays = seam_rays(mesh, centre, 4, 0x04ea);
    std::printf("    offset %-33g %*d/%-5zu %*d/%-5zu\n", offset, width - 5,
                count_leaks(mesh, rays, a), rays.size(), width - 6, count_leaks(mesh, rays, b),
                rays.size());
  }
}

// --- Small and large triangles ------------------------------------------------------------
// Triangles with edges of about `size` at `distance` from the world origin, each with one ray
// from 3 sizes away aimed at a point inside it (even indices, barycentric weights of at least
// 0.05) or outside it (odd indices: a weight of -beta or beta + gamma = 1.2). Thin draws are
// left out, so there may be fewer than `count`.
struct TriangleProbe {
  Ray ray;
  Triangle triangle;
  bool inside = false;
};
std::vector<TriangleProbe> scaled_triangle_probes(real size, real distance, int count,
                                                  std::uint64_t seed);

// --- The reference -------------------------------------------------------------------------
// The hit of the ray's line with the triangle's plane and its barycentric weights, in
// double-double: t = n.(a - o) / n.d with n = (b - a) x (c - a), weights from the signed
// volumes d.((b - o) x (c - o)) and so on. nullopt when the line is parallel to the plane.
struct ReferenceTriangleHit {
  double_double t;
  double_double alpha, beta, gamma;  // the weights of a, b, c; inside when all are >= 0
};
std::optional<ReferenceTriangleHit> reference_triangle_hit(const Ray& ray,
                                                           const Triangle& triangle);

// --- The textbook implicit method ------------------------------------------------------------
// As the lecture first writes it: glm::normalize for the normal, the plain division for the
// plane (plane_variants.h), and an exact inside test (margin 0): every step right on paper,
// and leaky at the seams, because neighbours compute slightly different hit points.
HitResult intersect_implicit_textbook(const Ray& ray, const Triangle& triangle,
                                      const Interval& interval);

}  // namespace rt
