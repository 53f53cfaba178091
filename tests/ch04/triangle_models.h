#pragma once
// triangle_models.h: chapter 04's typical mistakes, each a small model of the computation.
//
// A failing check runs every model that could explain it on the same cases as your code; the
// first model that gives your answers on ALL of them names your mistake (its hint). The models
// are the lecture's method (docs/04_triangle_implicit.md) with one slip each, in plain double:
// the cases they are run on are unit-sized (edges 1e-12 to 1e6 at most), where nothing needs
// the scaling of "The whole range of double".
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "04_triangle_implicit/triangle_implicit.h"
#include "rt/basis.h"
#include "support/rt_test.h"

namespace rt::test {

enum class Slip {
  none,
  // supporting_plane
  plane_not_normalized,
  plane_d_negated,
  plane_cross_reversed,
  plane_degenerate_nan,
  // dominant_axis
  axis_signed,
  axis_last_on_tie,
  axis_smallest,
  axis_or_for_and,
  axis_yz_tie_later,
  // drop_axis
  drop_swapped,
  drop_sorted,
  drop_keeps_axis,
  // inside_triangle_2d
  inside_ccw_only,
  inside_strict,
  inside_margin_unscaled,
  inside_margin_ignored,
  inside_degenerate_accepted,
  inside_skips_ab,
  inside_skips_bc,
  inside_skips_ca,
  inside_margin_added,
  inside_margin_edge_squared,
  inside_always,
  inside_reversed_ab,
  inside_reversed_bc,
  inside_reversed_ca,
  inside_one_edge_length,
  edge_x_from_b,
  edge_y_from_b,
  inside_orientation_inverted,
  inside_margin_divided,
  inside_margin_length_of_to,     // margin * |to|, the corner's distance from the origin
  inside_margin_length_of_from,   // margin * |from|
  inside_margin_length_of_point,  // margin * |p - from|, the point's distance from the corner
  edge_plus,                      // (b.x - a.x)(p.y - a.y) + (b.y - a.y)(p.x - a.x)
  edge_xy_swapped,                // (b.x - a.x)(p.x - a.x) - (b.y - a.y)(p.y - a.y)
  // implicit::intersect
  wrong_axis_dropped,
  margin_absolute,
  margin_zero,
  margin_signed_cosine,
  margin_float_epsilon,
  margin_cosine_unnormalized,
  margin_no_grazing_term,
  weights_negated,
  weights_rotated,
  weights_reversed,
  weights_not_divided,
  normal_faces_ray,
  front_face_inverted,
  axis_of_direction,
  inside_tests_origin,
  margin_one_plus_cosine,
  margin_grazing_only,
  margin_no_point,
  margin_no_corners,
  margin_no_ulps,
  margin_cosine_dir_squared,
};

// The hint of each mistake, in the page's notation (n, d, E_ab(p), alpha, beta, gamma, ...).
inline std::string hint_of(Slip s) {
  const std::string page = "docs/04_triangle_implicit.md";
  switch (s) {
    case Slip::none:
      return "";
    case Slip::plane_not_normalized:
      return "hint: your n is (b - a) x (c - a) itself, not divided by its length: n must be a "
             "unit vector, "
             "n = (b - a) x (c - a) / |(b - a) x (c - a)| (rt::unit_vector_of), and d = n.a with "
             "that n; see " +
             page + "#exercise-1-the-supporting-plane";
    case Slip::plane_d_negated:
      return "hint: your d is -n.a: the plane is n.x = d and passes through the corners, so d = "
             "n.a (plus, not "
             "minus); see " +
             page + "#the-supporting-plane";
    case Slip::plane_cross_reversed:
      return "hint: your n is -(b - a) x (c - a): the cross product in the wrong order, (c - a) x "
             "(b - a). The "
             "front is the side from which a, b, c run counter-clockwise, n = (b - a) x (c - a) / "
             "|...| (or one edge reversed: a - b for b - a, a - c for c - a); see " +
             page + "#the-supporting-plane";
    case Slip::plane_degenerate_nan:
      return "hint: your normal is NaN: a degenerate triangle has (b - a) x (c - a) = (0, 0, 0), "
             "and "
             "normalizing it gives NaN. Test for the zero cross product first and return the "
             "normal (0, 0, 0), "
             "d = 0; see " +
             page + "#exercise-1-the-supporting-plane";
    case Slip::axis_signed:
      return "hint: your axis is that of the largest signed component: compare |n.x|, |n.y|, |n.z| "
             "(glm::abs); a normal pointing down -y has y as its dominant axis; see " +
             page + "#projecting-to-2d";
    case Slip::axis_last_on_tie:
      return "hint: on a tie your axis is the later one (a strict >): the contract takes the first "
             "one, so "
             "compare with >= (|n.x| >= |n.y| and |n.x| >= |n.z| gives x); see " +
             page + "#exercise-2-the-projection";
    case Slip::axis_smallest:
      return "hint: your axis is that of the SMALLEST |n_k|: drop the axis where |n_k| is "
             "largest (the dominant one), so that the projected triangle keeps the most area; "
             "see " +
             page + "#projecting-to-2d";
    case Slip::axis_or_for_and:
      return "hint: your axis is x whenever |n.x| is at least ONE of |n.y|, |n.z|: x is dominant "
             "only when |n.x| >= |n.y| and |n.x| >= |n.z| (&&, not ||); see " +
             page + "#exercise-2-the-projection";
    case Slip::axis_yz_tie_later:
      return "hint: on a tie of |n.y| and |n.z| your axis is z, the later one (a strict > in "
             "m.y > m.z): the contract takes the first one, y (>=); your ties with x are right; "
             "see " +
             page + "#exercise-2-the-projection";
    case Slip::inside_always:
      return "hint: every point is inside for you, also those beyond an edge: a point is inside "
             "only when it is within ALL three edges (within(a, b) && within(b, c) && within(c, "
             "a), not ||), each on the side of the area's sign (orientation * E_ab(p), not "
             "|E_ab(p)|); see " +
             page + "#inside-with-edge-functions";
    case Slip::inside_reversed_ab:
    case Slip::inside_reversed_bc:
    case Slip::inside_reversed_ca: {
      const char* edge = s == Slip::inside_reversed_ab   ? "ab: you test b -> a"
                         : s == Slip::inside_reversed_bc ? "bc: you test c -> b"
                                                         : "ca: you test a -> c";
      return std::string("hint: your test runs the wrong way along the edge ") + edge +
             ", and E_ba(p) = -E_ab(p): points inside are outside for you and points beyond that "
             "edge inside. The edges go round the triangle, E_ab(p), E_bc(p), E_ca(p); see " +
             page + "#inside-with-edge-functions";
    }
    case Slip::inside_margin_length_of_to:
    case Slip::inside_margin_length_of_from:
      return std::string("hint: your margin is multiplied by |") +
             (s == Slip::inside_margin_length_of_to ? "b" : "a") +
             "| for the edge ab (the length of a corner, its distance from the origin), not by "
             "the edge's length |b - a|: compare orientation * E_ab(p) >= -margin * |b - a|, a "
             "difference of corners, so that moving the triangle changes nothing; see " +
             page + "#the-seam-margin";
    case Slip::inside_margin_length_of_point:
      return "hint: your margin is multiplied by |p - a| for the edge ab (the point's distance "
             "from the edge's first corner), not by the edge's length |b - a|: a point 0.6 "
             "margins outside the middle of an edge is outside for you, one as far out near the "
             "edge's end inside; compare orientation * E_ab(p) >= -margin * |b - a|; see " +
             page + "#the-seam-margin";
    case Slip::edge_plus:
      return "hint: your edge function is (b.x - a.x)(p.y - a.y) + (b.y - a.y)(p.x - a.x), a + "
             "where the cross product has a -: E_ab(p) = (b.x - a.x)(p.y - a.y) - (b.y - a.y)(p.x "
             "- a.x), the 2D cross product (b - a) x (p - a); see " +
             page + "#inside-with-edge-functions";
    case Slip::edge_xy_swapped:
      return "hint: your edge function is (b.x - a.x)(p.x - a.x) - (b.y - a.y)(p.y - a.y), x and "
             "y of p - a exchanged (a dot product's pattern): E_ab(p) = (b.x - a.x)(p.y - a.y) - "
             "(b.y - a.y)(p.x - a.x), each x times the other's y; see " +
             page + "#inside-with-edge-functions";
    case Slip::inside_one_edge_length:
      return "hint: your margin is multiplied by |b - a| for every edge: each edge function is "
             "compared with -margin times ITS edge's length, |b - a| for ab, |c - b| for bc, "
             "|a - c| for ca; see " +
             page + "#the-seam-margin";
    case Slip::edge_x_from_b:
    case Slip::edge_y_from_b:
      return "hint: your edge function E_ab(p) is not 0 at p = a: it looks like (b - a) x (p - a) "
             "with p - b in one of its terms. E_ab(p) = (b.x - a.x)(p.y - a.y) - (b.y - a.y)(p.x "
             "- a.x), p - a in both, which is 0 at a and at b; see " +
             page + "#inside-with-edge-functions";
    case Slip::inside_orientation_inverted:
      return "hint: no point is inside for you, not even the centroid: your orientation has the "
             "opposite of the area's sign, or one edge is tested both ways (within(b, c) and "
             "within(c, b)). orientation = +1 when E_ab(c) > 0, -1 when E_ab(c) < 0, and the "
             "three edges go round the triangle: ab, bc, ca; see " +
             page + "#inside-with-edge-functions";
    case Slip::inside_margin_divided:
      return "hint: your margin is divided by the edge's length, not multiplied: E_ab(p) is "
             "|b - a| times p's distance from the line ab, so compare orientation * E_ab(p) >= "
             "-margin * |b - a|; see " +
             page + "#the-seam-margin";
    case Slip::axis_of_direction:
      return "hint: your intersect drops the dominant axis of the ray's direction: drop that of "
             "the plane's normal, dominant_axis(plane.normal); a ray along the plane then "
             "squashes the triangle to a line; see " +
             page + "#projecting-to-2d";
    case Slip::inside_tests_origin:
      return "hint: your inside test is given the ray's origin o, not the hit point o + t dir: "
             "test p = drop_axis(hit point, axis); see " +
             page + "#exercise-4-the-hit";
    case Slip::margin_one_plus_cosine:
      return "hint: your margin's last factor is (1 + |cos angle|), not (1 + 1 / |cos angle|): "
             "a grazing ray (cos 0.2) needs 6 times epsilon (M + |p|), not 1.2 times; see " +
             page + "#the-seam-margin";
    case Slip::margin_grazing_only:
      return "hint: your margin's last factor is 1 / |cos angle|, without the 1 of (1 + 1 / "
             "|cos angle|): the point's own rounding error counts for a steep ray too; see " +
             page + "#the-seam-margin";
    case Slip::margin_no_point:
    case Slip::margin_no_corners:
      return "hint: your margin has M or |p| but not both: the contract's (M + |p|) adds the "
             "largest corner coordinate M and the point's largest coordinate |p| "
             "(largest_coordinate of each), about twice either alone; see " +
             page + "#the-seam-margin";
    case Slip::margin_no_ulps:
      return "hint: your margin is 32 times too narrow: k_seam_margin_ulps (32) left out of "
             "k_seam_margin_ulps * epsilon * (M + |p|) * (1 + 1 / |cos angle|); see " +
             page + "#the-seam-margin";
    case Slip::margin_cosine_dir_squared:
      return "hint: your margin's cosine is |n.dir| / |dir|^2 (divided by dir.dir, without the "
             "square root): cos angle = |n.dir| / |dir|, with |dir| = std::sqrt(dir.dir); see " +
             page + "#the-seam-margin";
    case Slip::drop_swapped:
      return "hint: your drop_axis returns the two coordinates the other way round: keep "
             "(p[(axis + 1) % 3], p[(axis + 2) % 3]) in this order, dropping z gives (x, y), x "
             "gives (y, z), "
             "y gives (z, x); see " +
             page + "#projecting-to-2d";
    case Slip::drop_sorted:
      return "hint: your drop_axis keeps the coordinates in the order x, y, z: dropping y must "
             "give (z, x), "
             "not (x, z), the cyclic order (p[(axis + 1) % 3], p[(axis + 2) % 3]); see " +
             page + "#projecting-to-2d";
    case Slip::drop_keeps_axis:
      return "hint: your drop_axis keeps the coordinate `axis` itself, it must leave it out: "
             "(p[(axis + 1) % 3], p[(axis + 2) % 3]); see " +
             page + "#projecting-to-2d";
    case Slip::inside_ccw_only:
      return "hint: your test finds nothing inside a clockwise triangle (a, c, b): the edge "
             "functions must "
             "have the sign of the area E_ab(c), negative for a clockwise triangle (orientation = "
             "-1); do not "
             "assume counter-clockwise; see " +
             page + "#inside-with-edge-functions";
    case Slip::inside_strict:
      return "hint: a point exactly on an edge (its edge function is 0) is outside for you: points "
             "on an "
             "edge are inside, compare orientation * E_ab(p) >= -margin * |b - a| with >=, not >; "
             "see " +
             page + "#exercise-3-inside-in-2d";
    case Slip::inside_margin_unscaled:
      return "hint: your margin is compared with the edge function as it is (or divided by the "
             "edge's length): E_ab(p) is |b - a| times p's distance from the line ab, so compare "
             "orientation * E_ab(p) >= -margin * |edge| (|b "
             "- a| for ab, "
             "and so for bc, ca); see " +
             page + "#the-seam-margin";
    case Slip::inside_margin_ignored:
      return "hint: your test ignores the margin: a point outside an edge by less than `margin` (a "
             "distance "
             "from the edge's line) is inside, orientation * E_ab(p) >= -margin * |b - a|; see " +
             page + "#exercise-3-inside-in-2d";
    case Slip::inside_degenerate_accepted:
      return "hint: your test finds points inside a triangle of zero area (E_ab(c) = 0): it has no "
             "inside. "
             "Return false when the area is 0, before the edges are compared, whatever the margin; "
             "see " +
             page + "#exercise-3-inside-in-2d";
    case Slip::inside_skips_ab:
    case Slip::inside_skips_bc:
    case Slip::inside_skips_ca: {
      const char* edge = s == Slip::inside_skips_ab   ? "ab"
                         : s == Slip::inside_skips_bc ? "bc"
                                                      : "ca";
      return std::string("hint: your test never looks at the edge ") + edge +
             ": points beyond it count as inside. Test all three edges, E_ab(p), E_bc(p) and "
             "E_ca(p), each against -margin times its edge's length; see " +
             page + "#inside-with-edge-functions";
    }
    case Slip::inside_margin_added:
      return "hint: your margin shrinks the triangle: a point up to `margin` OUTSIDE an edge is "
             "inside, so compare orientation * E_ab(p) >= -margin * |b - a| (minus), not "
             ">= +margin * |b - a|; see " +
             page + "#the-seam-margin";
    case Slip::margin_zero:
      return "hint: your answers are those of an exact inside test (margin 0, or one far "
             "below the contract's, as with std::numeric_limits<real>::min() for epsilon): pass "
             "inside_triangle_2d the margin k_seam_margin_ulps * epsilon * (M + |p|) * "
             "(1 + 1 / |cos angle|) of triangle_implicit.h, not 0; see " +
             page + "#the-seam-margin";
    case Slip::inside_margin_edge_squared:
      return "hint: your margin is multiplied by |b - a|^2 (a dot product of the edge with "
             "itself), not by |b - a|: E_ab(p) is |b - a| times a distance, so compare "
             "orientation * E_ab(p) >= -margin * |b - a| (glm::length); see " +
             page + "#the-seam-margin";
    case Slip::margin_signed_cosine:
      return "hint: your margin uses the signed cosine n.dir / |dir|: from the front (n.dir < 0) "
             "1 + 1 / cos is negative or near 0, and the margin vanishes or turns negative. The "
             "contract's cos angle is |n.dir| / |dir| (std::abs); see " +
             page + "#the-seam-margin";
    case Slip::margin_float_epsilon:
      return "hint: your margin is about 5e8 times too wide: that is float's epsilon (1.2e-7), "
             "not double's (2.2e-16); use std::numeric_limits<real>::epsilon() (rt::real is "
             "double); see " +
             page + "#the-seam-margin";
    case Slip::margin_cosine_unnormalized:
      return "hint: your margin's cosine is |n.dir| without dividing by |dir|: for a direction "
             "that is not 1 long it is not a cosine at all. cos angle = |n.dir| / |dir|; see " +
             page + "#the-seam-margin";
    case Slip::margin_no_grazing_term:
      return "hint: your margin leaves out the factor (1 + 1 / |cos angle|): a grazing ray "
             "stretches the plane's error along itself by 1 / |cos angle|, and a ray at cos 0.2 "
             "needs a margin 6 times that of epsilon (M + |p|); see " +
             page + "#the-seam-margin";
    case Slip::weights_negated:
      return "hint: your weights are the right ones negated (they sum to -1): divide by the area "
             "E_ab(c) = (b - a) x (c - a), not by E_ac(b) or -E_ab(c); alpha = E_bc(p) / E_ab(c), "
             "... in the 2D projection; see " +
             page + "#barycentric-weights";
    case Slip::wrong_axis_dropped:
      return "hint: your intersect drops an axis other than the dominant one: a triangle with a "
             "zero normal "
             "component projects to a line there and is missed; drop the axis along which |normal| "
             "is largest "
             "(dominant_axis of the plane's normal); see " +
             page + "#projecting-to-2d";
    case Slip::margin_absolute:
      return "hint: your tolerance is absolute (a fixed epsilon): for a triangle of 1e-12 it is "
             "far larger "
             "than the triangle. No absolute epsilon: the margin k_seam_margin_ulps * epsilon * (M "
             "+ |p|) * "
             "(1 + 1 / |cos angle|) scales with the coordinates; see " +
             page + "#the-seam-margin";
    case Slip::weights_rotated:
      return "hint: your weights are in the wrong order, (gamma, alpha, beta): each corner's "
             "weight is the "
             "area opposite to it, alpha = E_bc(p) / E_ab(c) for a, beta = E_ca(p) / E_ab(c) for "
             "b, "
             "gamma = E_ab(p) / E_ab(c) for c; see " +
             page + "#barycentric-weights";
    case Slip::weights_reversed:
      return "hint: your weights are in the wrong order, (gamma, beta, alpha): alpha = E_bc(p) / "
             "E_ab(c) "
             "belongs to a (the edge opposite a), gamma = E_ab(p) / E_ab(c) to c; see " +
             page + "#barycentric-weights";
    case Slip::weights_not_divided:
      return "hint: your weights are the edge functions themselves: divide each by the whole area, "
             "alpha = E_bc(p) / E_ab(c), beta = E_ca(p) / E_ab(c), gamma = E_ab(p) / E_ab(c), so "
             "that they "
             "sum to 1; see " +
             page + "#barycentric-weights";
    case Slip::normal_faces_ray:
      return "hint: your normal is turned towards the ray on a back-face hit: the hit keeps the "
             "plane's unit "
             "normal n (the side of the winding) whichever side the ray comes from, and says the "
             "side in "
             "front_face; see " +
             page + "#exercise-4-the-hit";
    case Slip::front_face_inverted:
      return "hint: your front_face is inverted: it is true when the ray comes from the side n "
             "points to, "
             "n.dir < 0, as chapter 03's intersect returns it; see " +
             page + "#exercise-4-the-hit";
  }
  return "";
}

// --- The models ------------------------------------------------------------------------------

// E_ab(p) = (b - a) x (p - a), the page's edge function.
inline real edge_function(const vec2& a, const vec2& b, const vec2& p) {
  return (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
}

inline Plane model_plane(const Triangle& t, Slip s) {
  const vec3 u = t.b - t.a, v = t.c - t.a;
  const vec3 area_normal = s == Slip::plane_cross_reversed ? glm::cross(v, u) : glm::cross(u, v);
  if (area_normal == vec3(0) && s != Slip::plane_degenerate_nan) return {vec3(0), 0};
  const vec3 n = s == Slip::plane_not_normalized ? area_normal : unit_vector_of(area_normal);
  const real d = glm::dot(n, t.a);
  return {n, s == Slip::plane_d_negated ? -d : d};
}

inline int model_dominant_axis(const vec3& normal, Slip s) {
  const vec3 m = s == Slip::axis_signed ? normal : glm::abs(normal);
  if (s == Slip::axis_or_for_and) {
    if (m.x >= m.y || m.x >= m.z) return 0;
    return m.y >= m.z ? 1 : 2;
  }
  if (s == Slip::axis_yz_tie_later) {
    if (m.x >= m.y && m.x >= m.z) return 0;
    return m.y > m.z ? 1 : 2;
  }
  if (s == Slip::axis_smallest) {
    if (m.x <= m.y && m.x <= m.z) return 0;
    return m.y <= m.z ? 1 : 2;
  }
  if (s == Slip::axis_last_on_tie) {
    if (m.x > m.y && m.x > m.z) return 0;
    return m.y > m.z ? 1 : 2;
  }
  if (m.x >= m.y && m.x >= m.z) return 0;
  return m.y >= m.z ? 1 : 2;
}

inline vec2 model_drop_axis(const vec3& p, int axis, Slip s) {
  switch (s) {
    case Slip::drop_swapped:
      return {p[(axis + 2) % 3], p[(axis + 1) % 3]};
    case Slip::drop_sorted:
      return axis == 0 ? vec2(p.y, p.z) : axis == 1 ? vec2(p.x, p.z) : vec2(p.x, p.y);
    case Slip::drop_keeps_axis:
      return {p[axis], p[(axis + 1) % 3]};
    default:
      return {p[(axis + 1) % 3], p[(axis + 2) % 3]};
  }
}

// E_ab(p) with an edge-function slip (one p - a written p - b), else the page's.
inline real model_edge_function(const vec2& a, const vec2& b, const vec2& p, Slip s) {
  if (s == Slip::edge_x_from_b) return (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - b.x);
  if (s == Slip::edge_y_from_b) return (b.x - a.x) * (p.y - b.y) - (b.y - a.y) * (p.x - a.x);
  if (s == Slip::edge_plus) return (b.x - a.x) * (p.y - a.y) + (b.y - a.y) * (p.x - a.x);
  if (s == Slip::edge_xy_swapped) return (b.x - a.x) * (p.x - a.x) - (b.y - a.y) * (p.y - a.y);
  return edge_function(a, b, p);
}

inline bool model_inside_2d(const vec2& p, const vec2& a, const vec2& b, const vec2& c, real margin,
                            Slip s) {
  const real area = model_edge_function(a, b, c, s);
  if (!(area != 0) && s != Slip::inside_degenerate_accepted) return false;
  const real orientation = (s == Slip::inside_ccw_only || area > 0 ? 1 : -1) *
                           (s == Slip::inside_orientation_inverted ? -1 : 1);
  const real m = s == Slip::inside_margin_ignored ? 0 : margin;
  const auto within = [&](const vec2& from, const vec2& to) {
    const real lhs = s == Slip::inside_always ? std::abs(edge_function(from, to, p))
                                              : orientation * model_edge_function(from, to, p, s);
    const real rhs = s == Slip::inside_one_edge_length          ? -m * glm::length(b - a)
                     : s == Slip::inside_margin_divided         ? -m / glm::length(to - from)
                     : s == Slip::inside_margin_length_of_to    ? -m * glm::length(to)
                     : s == Slip::inside_margin_length_of_from  ? -m * glm::length(from)
                     : s == Slip::inside_margin_length_of_point ? -m * glm::length(p - from)
                     : s == Slip::inside_margin_unscaled        ? -m
                     : s == Slip::inside_margin_added           ? m * glm::length(to - from)
                     : s == Slip::inside_margin_edge_squared ? -m * glm::dot(to - from, to - from)
                                                             : -m * glm::length(to - from);
    return s == Slip::inside_strict ? lhs > rhs : lhs >= rhs;
  };
  return (s == Slip::inside_skips_ab ||
          (s == Slip::inside_reversed_ab ? within(b, a) : within(a, b))) &&
         (s == Slip::inside_skips_bc ||
          (s == Slip::inside_reversed_bc ? within(c, b) : within(b, c))) &&
         (s == Slip::inside_skips_ca ||
          (s == Slip::inside_reversed_ca ? within(a, c) : within(c, a)));
}

// The fixed margin of Slip::margin_absolute: a student's absolute epsilon, of a typical size,
// which is far too wide for tiny triangles and drowns in the ulps of far ones.
constexpr real k_absolute_margin_slip = 1e-9;

// implicit::intersect with one slip, the plane's hit computed here (plain double, as chapter
// 03 computes it for unit-sized scenes).
// `margin_factor` multiplies the margin (a margin not scaled with the points, 2^m too wide).
inline HitResult model_intersect(const Ray& ray, const Triangle& t, const Interval& interval,
                                 Slip s, real margin_factor = 1) {
  const Plane plane = model_plane(t, s);
  if (!(largest_coordinate(plane.normal) > 0) || !std::isfinite(largest_coordinate(plane.normal)))
    return std::nullopt;
  const real approach = glm::dot(plane.normal, ray.direction);
  if (!(approach != 0) || !std::isfinite(approach)) return std::nullopt;
  const real t_hit = (plane.distance - glm::dot(plane.normal, ray.origin)) / approach;
  if (!std::isfinite(t_hit) || !interval.contains(t_hit)) return std::nullopt;
  const vec3 point = ray.origin + t_hit * ray.direction;
  const vec3 n = unit_vector_of(plane.normal);
  int axis = model_dominant_axis(s == Slip::axis_of_direction ? ray.direction : n, s);
  if (s == Slip::wrong_axis_dropped) axis = (axis + 1) % 3;
  const vec2 p = model_drop_axis(s == Slip::inside_tests_origin ? ray.origin : point, axis, s),
             a = model_drop_axis(t.a, axis, s), b = model_drop_axis(t.b, axis, s),
             c = model_drop_axis(t.c, axis, s);
  const real signed_cosine = s == Slip::margin_cosine_unnormalized
                                 ? glm::dot(n, ray.direction)
                                 : glm::dot(n, ray.direction) / glm::length(ray.direction);
  const real cosine =
      s == Slip::margin_signed_cosine ? signed_cosine
      : s == Slip::margin_cosine_dir_squared
          ? std::abs(glm::dot(n, ray.direction)) / glm::dot(ray.direction, ray.direction)
          : std::abs(signed_cosine);
  const real epsilon = s == Slip::margin_float_epsilon ? std::numeric_limits<float>::epsilon()
                                                       : std::numeric_limits<real>::epsilon();
  const real grazing = s == Slip::margin_no_grazing_term   ? 1
                       : s == Slip::margin_one_plus_cosine ? 1 + cosine
                       : s == Slip::margin_grazing_only    ? 1 / cosine
                                                           : 1 + 1 / cosine;
  const real corners =
      std::max({largest_coordinate(t.a), largest_coordinate(t.b), largest_coordinate(t.c)});
  const real magnitude = s == Slip::margin_no_point     ? corners
                         : s == Slip::margin_no_corners ? largest_coordinate(point)
                                                        : corners + largest_coordinate(point);
  const real margin =
      (s == Slip::margin_zero ? 0 : margin_factor) *
      (s == Slip::margin_absolute
           ? k_absolute_margin_slip
           : (s == Slip::margin_no_ulps ? 1 : k_seam_margin_ulps) * epsilon * magnitude * grazing);
  if (!model_inside_2d(p, a, b, c, margin, s)) return std::nullopt;
  const real area = edge_function(a, b, c);
  const vec3 e{edge_function(b, c, p), edge_function(c, a, p), edge_function(a, b, p)};
  vec3 w = s == Slip::weights_not_divided ? e : s == Slip::weights_negated ? -e / area : e / area;
  if (s == Slip::weights_rotated) w = {w.z, w.x, w.y};
  if (s == Slip::weights_reversed) w = {w.z, w.y, w.x};
  Hit hit{t_hit, point, n, approach < 0, w};
  if (s == Slip::normal_faces_ray && !hit.front_face) hit.normal = -n;
  if (s == Slip::front_face_inverted) hit.front_face = !hit.front_face;
  return hit;
}

// The hint of the first slip for which `reproduces(slip)` holds (it gives your answers on all
// of a test's cases), else `otherwise`: rt::test::diagnose over the models.
inline std::string explain(const std::vector<Slip>& slips,
                           const std::function<bool(Slip)>& reproduces,
                           const std::string& otherwise) {
  std::vector<Mistake<bool>> mistakes;
  for (const Slip s : slips)
    mistakes.push_back({"", [&reproduces, s] { return reproduces(s); }, hint_of(s)});
  return diagnose<bool>([](bool yes) { return yes; }, mistakes, otherwise);
}

inline std::string str2(const vec2& v) { return "(" + num(v.x) + ", " + num(v.y) + ")"; }
inline std::string str_triangle(const Triangle& t) {
  return str(t.a) + ", " + str(t.b) + ", " + str(t.c);
}
inline std::string str_hit(const HitResult& h) {
  if (!h) return "a miss";
  return "a hit at t = " + num(h->t) + ", point " + str(h->point) + ", n = " + str(h->normal) +
         (h->front_face ? " (front)" : " (back)") + ", weights " + str(h->barycentric);
}

}  // namespace rt::test
