#pragma once
// Chapter 05: barycentric coordinates and Cramer's rule (docs/05_triangle_barycentric.md).
//
// The lecture's second method: write the hit point as a convex combination of the corners,
// o + t d = (1 - beta - gamma) a + beta b + gamma c, and solve that 3x3 linear system for
// (t, beta, gamma) by Cramer's rule. This header is the contract of the chapter's two
// exercises; exercise/triangle_barycentric.cpp is where you write them.
#include <optional>

#include "04_triangle_implicit/triangle_implicit.h"  // rt::Triangle, from chapter 04

namespace rt {

// --- Exercise 1: barycentric coordinates ---------------------------------------------------
// The weights (alpha, beta, gamma) with p = alpha a + beta b + gamma c and
// alpha + beta + gamma = 1, as ratios of signed areas: alpha = area(p, b, c) / area(a, b, c),
// beta = area(a, p, c) / area(a, b, c), gamma = area(a, b, p) / area(a, b, c), each area
// signed along the triangle's normal (b - a) x (c - a). Inside the triangle all three are in
// [0, 1]; outside at least one is negative. A point off the plane gets the weights of its
// projection onto it (the signed areas drop its height; the lengths of cross products do
// not). Returned in the order (alpha, beta, gamma). std::nullopt for a degenerate triangle
// (zero area, n . n = 0).
// Any size (coordinates below k_max_coordinate = 1e150, edges no shorter than 2.2e-308, as
// in exercise 2): n . n is about |edge|^4, infinite for edges of 1e77 and 0 for edges of 1e-81;
// scale the edges, and the two vectors of each signed area, by powers of two, and the weight
// back by 2^(their exponents - twice the edges') (docs/05_triangle_barycentric.md, "The whole
// range of double"). A weight beyond the largest double (a point some 1e300 triangle sizes
// away) comes out infinite.
std::optional<vec3> barycentric(const vec3& point, const Triangle& triangle);

// --- Exercise 2: the hit by Cramer's rule ------------------------------------------------------
// The ray's hit on the triangle if its t lies in interval, else std::nullopt, with the same
// result as chapter 04's implicit::intersect: t = n . (A - o) / n . d with both dot products
// by rt::dot_adaptive (accurate near a large triangle far from its corners), the point, the
// unit normal of n = (b - a) x (c - a) on both sides (a back face's is not turned towards the
// ray), front_face = (n . d < 0), and the barycentric weights of a, b, c in that order,
// (w_a, w_b, w_c) / (w_a + w_b + w_c), divided by that sum with its sign (it is n . d,
// negative for a front hit). A ray exactly through an edge or a corner (a w of 0)
// hits. Watertight: a ray through an edge or vertex shared by triangles of a closed mesh hits
// at least one of them. Degenerate
// triangles, rays in or parallel to the plane, NaN and infinity give a miss, never a NaN.
// The whole range of double, as chapter 04's: coordinates below k_max_coordinate (1e150),
// edges and distances no shorter than 2.2e-308, a direction of any length that is not zero
// (components below k_max_coordinate too).
// The triple products are about |d| |B - o| |C - o| and n . (A - o) about |edge|^2 |A - o|,
// far beyond double's range for a direction 1e-200 short or a triangle 1e120 away: scale d,
// the corners minus o and the edges by powers of two, which keeps every sign, every weight and
// the exact antisymmetry (watertightness), then t = t' 2^(m - k)
// (docs/05_triangle_barycentric.md, "The whole range of double"). A t beyond the largest
// double is a miss.
HitResult intersect(const Ray& ray, const Triangle& triangle, const Interval& interval);

}  // namespace rt
