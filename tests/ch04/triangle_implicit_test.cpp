// Chapter 04: ray-triangle, the implicit way. Scenarios from the lecture
// (docs/04_triangle_implicit.md).
//
// Every check that fails says what was asked, what came back, and one hint. The hint comes
// from the chapter's typical mistakes, each a small model of the computation
// (triangle_models.h): the test runs the models on the same cases as your code, and the first
// one that gives your answers on all of them names your mistake; when none does, the hint says
// which property fails and where to read. The values are general on purpose: triangles that
// are not axis-aligned, of both windings, rays at oblique angles, from both sides, points
// exactly on edges, so that no two mistakes give the same answers by coincidence.
#include "04_triangle_implicit/triangle_implicit.h"

#include <cmath>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "04_triangle_implicit/triangle_cases.h"
#include "ch04/triangle_models.h"
#include "ch04/triangle_range_cases.h"
#include "rt/basis.h"
#include "rt/mesh.h"
#include "support/rt_test.h"

using namespace rt;
using rt::test::num;
using rt::test::Slip;
using rt::test::str;
using rt::test::str2;
using rt::test::str_hit;
using rt::test::str_triangle;

namespace {

// --- Tolerances ----------------------------------------------------------------------------
// A unit normal, a d, a t or a weight computed right differs from the test's own formula by a
// few ulps of the values (about 1e-16 at these unit sizes); 1e-12 leaves room for any correct
// order of operations, and every mistake below differs by 1e-2 or more.
constexpr real k_value_tolerance = 1e-12;
// A mistake's model "reproduces" your answer when they agree to this, relative: loose against
// the order of operations, tight against the other mistakes.
constexpr real k_model_tolerance = 1e-9;
// Random triangles may be thin, and their weights carry that conditioning: a weights model
// reproduces yours to this, where the slips of the weights differ by a whole weight.
constexpr real k_weights_model_tolerance = 1e-6;
// w.x a + w.y b + w.z c rebuilds the hit point to this, relative to 1 + |point|: the weights of
// a thin random triangle lose some digits, a wrong weight misses by a fraction of an edge.
constexpr real k_rebuild_tolerance = 1e-9;
// A measured margin, in units of the contract's, matches a prediction to this share of it plus
// this absolute amount (so that a predicted 0 can match): well above the point's rounding, 1/32
// of a margin at most, below the differences between the margin slips.
constexpr real k_margin_ratio_share = 0.15;
constexpr real k_margin_ratio_slack = 0.01;

bool same(const vec3& a, const vec3& b, real tolerance = k_model_tolerance) {
  return test::relative_distance(a, b) <= tolerance;
}
bool same(real a, real b, real tolerance = k_model_tolerance) {
  return test::relative_distance(a, b) <= tolerance;
}

Triangle flipped(const Triangle& t) { return {t.a, t.c, t.b}; }  // the other winding
vec3 point_of(const Triangle& t, const vec3& w) { return w.x * t.a + w.y * t.b + w.z * t.c; }
vec3 unit_normal(const Triangle& t) { return glm::normalize(glm::cross(t.b - t.a, t.c - t.a)); }
vec2 drop_axis_of(const vec3& p, int axis) { return test::model_drop_axis(p, axis, Slip::none); }

// A tilted triangle: not axis-aligned, not through the origin, counter-clockwise seen from
// the side of (b - a) x (c - a).
const Triangle k_tilted{{0.7, -1.3, 2.1}, {2.9, 0.4, 1.6}, {-0.6, 1.7, 3.2}};

// A ray aimed at `target` from `side` (+1 the front of `t`, -1 its back), 2.5 away along the
// normal and sideways by `slant` along an edge, so that it meets the plane at an oblique angle;
// its direction is 0.7 times the way from the origin to the target.
Ray oblique_ray(const Triangle& t, const vec3& target, real side, real slant = 1.3) {
  const vec3 along = glm::normalize(t.b - t.a);
  const vec3 origin = target + 2.5 * side * unit_normal(t) + slant * along;
  return {origin, 0.7 * (target - origin)};
}

}  // namespace

// --- Exercise 1 ------------------------------------------------------------------------------

TEST_CASE(
    "the supporting plane of a tilted triangle has the unit normal of its winding and d = n.a",
    "[exercise][ch04]") {
  const std::vector<Triangle> triangles = {k_tilted, flipped(k_tilted)};
  std::vector<Plane> got;
  for (const Triangle& t : triangles) got.push_back(supporting_plane(t));
  const auto reproduces = [&](Slip s) {
    for (std::size_t i = 0; i < triangles.size(); ++i)
      if (!same(test::model_plane(triangles[i], s).normal, got[i].normal)) return false;
    return true;
  };
  test::Failures normals(
      "n = (b - a) x (c - a) / |(b - a) x (c - a)|, for (a, b, c) and (a, c, b)");
  test::Failures distances("d = n.a: the plane n.x = d passes through the three corners");
  for (std::size_t i = 0; i < triangles.size(); ++i) {
    const Triangle& t = triangles[i];
    const Plane& plane = got[i];
    const vec3 n = unit_normal(t);
    const auto asked = [&] { return "  supporting_plane(" + str_triangle(t) + ")\n"; };
    normals.record(
        same(plane.normal, n, k_value_tolerance), test::relative_distance(plane.normal, n), [&] {
          return asked() + "  expected n = " + str(n) +
                 " (|n| = 1)\n  got      n = " + str(plane.normal) +
                 " (|n| = " + num(glm::length(plane.normal)) + ")\n" + [&] {
                   const std::string rule =
                       "n = (b - a) x (c - a) / |(b - a) x (c - a)|, the unit normal on the side "
                       "from which a, b, c run counter-clockwise; see "
                       "docs/04_triangle_implicit.md#the-supporting-plane";
                   const std::string named =
                       test::explain({Slip::plane_not_normalized, Slip::plane_cross_reversed},
                                     reproduces, "hint: " + rule);
                   if (named != "hint: " + rule) return named;
                   const real area = glm::length(glm::cross(t.b - t.a, t.c - t.a));
                   const std::string looks =
                       test::looks_like(plane.normal, n, "n", {{"|(b - a) x (c - a)|", area}});
                   return looks.empty() ? named : "hint: " + looks + ". " + rule;
                 }();
        });
    // d is checked against your own n: a wrong n is the message above, not this one.
    real worst = 0;
    for (const vec3& corner : {t.a, t.b, t.c})
      worst =
          std::max(worst, test::relative_distance(glm::dot(plane.normal, corner), plane.distance));
    distances.record(worst <= k_value_tolerance, worst, [&] {
      return asked() + "  got n = " + str(plane.normal) + ", d = " + num(plane.distance) +
             "\n  but n.a = " + num(glm::dot(plane.normal, t.a)) +
             ", n.b = " + num(glm::dot(plane.normal, t.b)) +
             ", n.c = " + num(glm::dot(plane.normal, t.c)) + "\n" +
             test::explain(
                 {Slip::plane_d_negated},
                 [&](Slip) { return same(plane.distance, -glm::dot(plane.normal, t.a)); },
                 "hint: d = n.a, with the n you return: then n.x = d for every corner x; see "
                 "docs/04_triangle_implicit.md#the-supporting-plane");
    });
  }
  RT_EXPECT(normals.none(), [&] { return normals.report(); });
  RT_EXPECT(distances.none(), [&] { return distances.report(); });
}

TEST_CASE("a degenerate triangle has no supporting plane: its normal is zero, never NaN",
          "[exercise][ch04]") {
  const vec3 p{0.5, -1, 2};
  // Exactly degenerate in double: two corners equal; c - a = 2 (b - a) with dyadic edges.
  const std::vector<Triangle> degenerate = {
      {p, {2, 2, 1.25}, p}, {p, {2, 2, 1.25}, {3.5, 5, 0.5}}, {p, p, p}};
  test::Failures failures("a degenerate triangle returns the normal (0, 0, 0) and d = 0");
  for (const Triangle& t : degenerate) {
    const Plane plane = supporting_plane(t);
    failures.record(plane.normal == vec3(0) && plane.distance == 0, 1, [&] {
      return "  supporting_plane(" + str_triangle(t) +
             ")\n  expected n = (0, 0, 0), d = 0\n  got      n = " + str(plane.normal) +
             ", d = " + num(plane.distance) + "\n" +
             test::explain(
                 {Slip::plane_degenerate_nan}, [&](Slip) { return std::isnan(plane.normal.x); },
                 "hint: (b - a) x (c - a) is (0, 0, 0) for two equal corners or three on one line: "
                 "return the normal (0, 0, 0) and d = 0; see "
                 "docs/04_triangle_implicit.md#exercise-1-the-supporting-plane");
    });
  }
  RT_EXPECT(failures.none(), [&] { return failures.report(); });
}

TEST_CASE(
    "a tiny or huge triangle is not degenerate: its supporting plane has the unit normal of the "
    "same triangle at unit size",
    "[exercise][ch04]") {
  // The tilted triangle scaled by 2^k (exact): edges from 2^-1000 (1e-301) to 2^490 (1e147).
  // Its (b - a) x (c - a) is about |edge|^2: 1e-13 at 2^-21, still an ordinary double at
  // 2^-432 (1e-260), below the normal doubles at 2^-560, beyond the largest at 2^490.
  const int exponents[] = {-21, -40, -432, -560, -1000, 100, 432, 490};
  const vec3 n0 = unit_normal(k_tilted);
  struct Result {
    int k;
    Triangle t;
    Plane plane;
    bool ok;
  };
  std::vector<Result> results;
  for (const int k : exponents) {
    const Triangle t{std::ldexp(1.0, k) * k_tilted.a, std::ldexp(1.0, k) * k_tilted.b,
                     std::ldexp(1.0, k) * k_tilted.c};
    const Plane plane = supporting_plane(t);
    const bool ok = same(plane.normal, n0, k_value_tolerance) &&
                    same(plane.distance, glm::dot(n0, t.a), k_value_tolerance);
    results.push_back({k, t, plane, ok});
  }
  const auto wrong_at = [&](int k) {
    for (const Result& r : results)
      if (r.k == k) return !r.ok;
    return false;
  };
  test::Failures failures(
      "supporting_plane of the tilted triangle scaled by 2^k: the same unit n, d = n.a");
  for (const Result& r : results)
    failures.record(r.ok, 1, [&] {
      const vec3 area_normal = glm::cross(r.t.b - r.t.a, r.t.c - r.t.a);
      const std::string got = str(r.plane.normal) + ", d = " + num(r.plane.distance);
      const std::string edges =
          "edges of 2^" + std::to_string(r.k) + " (" + num(std::ldexp(1.0, r.k)) + ")";
      std::string hint;
      if ((wrong_at(-21) || wrong_at(-40)) && r.plane.normal == vec3(0))
        hint =
            "hint: your supporting_plane refuses a triangle with " + edges +
            " as degenerate (normal (0, 0, 0)), yet its (b - a) x (c - a) = " + str(area_normal) +
            " is not zero: a tiny triangle is not a degenerate one. Refuse only the exact "
            "(0, 0, 0), with no absolute epsilon on |(b - a) x (c - a)|; see "
            "docs/04_triangle_implicit.md#exercise-1-the-supporting-plane";
      else if (wrong_at(-432) && !wrong_at(-40) && !wrong_at(100)) {
        // The exponent's sign turned: 2^+e makes tiny edges tinier, and their cross product 0.
        const Triangle& tiny = results[2].t;
        const int e = std::ilogb(
            std::max(largest_coordinate(tiny.b - tiny.a), largest_coordinate(tiny.c - tiny.a)));
        const bool sign_turned = results[2].plane.normal == vec3(0) &&
                                 glm::cross(std::ldexp(1.0, e) * (tiny.b - tiny.a),
                                            std::ldexp(1.0, e) * (tiny.c - tiny.a)) == vec3(0);
        hint =
            "hint: for edges of 2^-432 (1e-130) the plain cross product, 1e-260, is an "
            "ordinary double, yet your n is " +
            str(results[2].plane.normal) +
            (sign_turned ? ", what edges scaled by 2^+e give (e = " + std::to_string(e) +
                               ": the exponent's sign turned makes them tinier still, and "
                               "their cross product 0)"
                         : std::string()) +
            "; at 2^-40 it is right: where you scale, the edges must come out about 1 "
            "long, scaled by 2^-e with 2^e their size (std::ilogb, std::ldexp); see "
            "docs/04_triangle_implicit.md#the-whole-range-of-double";
      } else if (!wrong_at(-432) && !wrong_at(100) && !wrong_at(-40))
        hint = "hint: your n is right for edges of 2^-432 to 2^100 but not for " + edges +
               ": (b - a) x (c - a), about |edge|^2, is then below the normal doubles (0 for "
               "1e-301) or beyond the largest (edges of 1e147). That is what the page's method "
               "gives unscaled: scale both edges by the same 2^-e, 2^e their size (std::ilogb, "
               "std::ldexp: exact), before the cross product; see "
               "docs/04_triangle_implicit.md#the-whole-range-of-double";
      else {
        const real area = glm::length(area_normal);
        const std::string looks =
            test::looks_like(r.plane.normal, n0, "n", {{"|(b - a) x (c - a)|", area}});
        hint = "hint: " + (looks.empty() ? "" : looks + ". ") +
               "n = (b - a) x (c - a) / |(b - a) x (c - a)| and d = n.a at every size; see "
               "docs/04_triangle_implicit.md#the-whole-range-of-double";
      }
      return "  supporting_plane(" + str_triangle(r.t) + "), " + edges +
             "\n  expected n = " + str(n0) + ", d = " + num(glm::dot(n0, r.t.a)) +
             "\n  got      n = " + got + "\n" + hint;
    });
  RT_EXPECT(failures.none(), [&] { return failures.report(); });
}

// --- Exercise 2 ------------------------------------------------------------------------------

TEST_CASE(
    "the dominant axis is the one where the normal's absolute value is largest, the first on a tie",
    "[exercise][ch04]") {
  struct Case {
    vec3 normal;
    int axis;
  };
  // No tie, each axis first; ties of x with y, of x with z, of y with z (both signs).
  const std::vector<Case> cases = {
      {{0.48, -0.8, 0.36}, 1},  {{-0.64, 0.6, -0.48}, 0}, {{0.36, 0.48, -0.8}, 2},
      {{0.3, -0.45, -0.84}, 2}, {{0.6, -0.6, 0.53}, 0},   {{0.6, 0.6, 0.53}, 0},
      {{0.62, 0.48, -0.62}, 0}, {{-0.28, 0.7, 0.7}, 1},   {{0.2, -0.69, 0.69}, 1}};
  std::vector<int> got;
  test::Failures failures(
      "dominant_axis(n) is the axis of the largest |n_k|, the first one on a tie");
  for (const Case& c : cases) got.push_back(dominant_axis(c.normal));
  const auto reproduces = [&](Slip s) {
    for (std::size_t i = 0; i < cases.size(); ++i)
      if (test::model_dominant_axis(cases[i].normal, s) != got[i]) return false;
    return true;
  };
  for (std::size_t i = 0; i < cases.size(); ++i)
    failures.record(got[i] == cases[i].axis, 1, [&] {
      return "  dominant_axis(" + str(cases[i].normal) + ")\n  expected " +
             std::to_string(cases[i].axis) + "\n  got      " + std::to_string(got[i]) + "\n" +
             test::explain({Slip::axis_signed, Slip::axis_last_on_tie, Slip::axis_smallest,
                            Slip::axis_or_for_and, Slip::axis_yz_tie_later},
                           reproduces, [&] {
                             // Which kind of normal you get wrong: ties, or not.
                             const auto tie = [](const vec3& n) {
                               const vec3 m = glm::abs(n);
                               const real top = std::max({m.x, m.y, m.z});
                               return (m.x == top) + (m.y == top) + (m.z == top) > 1;
                             };
                             bool wrong_tie = false, wrong_plain = false;
                             for (std::size_t k = 0; k < cases.size(); ++k)
                               if (got[k] != cases[k].axis)
                                 (tie(cases[k].normal) ? wrong_tie : wrong_plain) = true;
                             const std::string where =
                                 wrong_plain ? "you are wrong for normals with one largest |n_k| "
                                               "(no tie), e.g. this one"
                                             : "you are wrong only on ties (two equal largest "
                                               "|n_k|), and right without a tie: the first axis "
                                               "wins a tie, so compare with >=";
                             return "hint: " + where +
                                    ". dominant_axis is 0, 1 or 2 for the largest of |n.x|, "
                                    "|n.y|, |n.z|, the first one on a tie; see "
                                    "docs/04_triangle_implicit.md#exercise-2-the-projection";
                           }());
    });
  RT_EXPECT(failures.none(), [&] { return failures.report(); });
}

TEST_CASE("dropping an axis keeps the other two coordinates in cyclic order", "[exercise][ch04]") {
  const vec3 p{0.75, -2.5, 4.125};
  const vec2 expected[3] = {{-2.5, 4.125}, {4.125, 0.75}, {0.75, -2.5}};
  vec2 got[3];
  for (int axis = 0; axis < 3; ++axis) got[axis] = drop_axis(p, axis);
  const auto reproduces = [&](Slip s) {
    for (int axis = 0; axis < 3; ++axis)
      if (test::model_drop_axis(p, axis, s) != got[axis]) return false;
    return true;
  };
  test::Failures failures("drop_axis(p, axis) = (p[(axis + 1) % 3], p[(axis + 2) % 3])");
  for (int axis = 0; axis < 3; ++axis)
    failures.record(got[axis] == expected[axis], 1, [&] {
      return "  drop_axis(" + str(p) + ", " + std::to_string(axis) + ")\n  expected " +
             str2(expected[axis]) + "\n  got      " + str2(got[axis]) + "\n" +
             test::explain(
                 {Slip::drop_swapped, Slip::drop_sorted, Slip::drop_keeps_axis}, reproduces, [&] {
                   // Each coordinate you return, as p[...] relative to axis, when it is the same
                   // for the three axes.
                   const auto which = [&](int component) {
                     std::string said;
                     for (int ax = 0; ax < 3; ++ax) {
                       std::string here = "something else";
                       for (int k = 0; k < 3; ++k)
                         if (got[ax][component] == p[(ax + k) % 3])
                           here = k == 0 ? "p[axis]" : "p[(axis + " + std::to_string(k) + ") % 3]";
                       if (ax > 0 && here != said) return std::string();
                       said = here;
                     }
                     return said;
                   };
                   const std::string first = which(0), second = which(1);
                   const std::string rule =
                       "leave out p[axis] and keep the other two in cyclic order: dropping z gives "
                       "(x, y), x gives (y, z), y gives (z, x); see "
                       "docs/04_triangle_implicit.md#projecting-to-2d";
                   if (first.empty() || second.empty()) return "hint: " + rule;
                   return "hint: your drop_axis returns (" + first + ", " + second +
                          ") for every axis, not (p[(axis + 1) % 3], p[(axis + 2) % 3]): " + rule;
                 }());
    });
  RT_EXPECT(failures.none(), [&] { return failures.report(); });
}

// --- Exercise 3 ------------------------------------------------------------------------------

namespace {

// A 2D triangle, counter-clockwise (E_ab(c) = 11.6875 > 0), not axis-aligned, with dyadic
// corners: the points on its edges below have edge functions of exactly 0.
const vec2 k_a{0.5, -1.25}, k_b{3.75, 0.5}, k_c{1.25, 2.75};

struct InsideCase {
  vec2 p, a, b, c;
  real margin;
  bool inside;
  const char* what;
};

// Both windings of each case: (a, b, c) and (a, c, b).
std::vector<InsideCase> both_windings(const std::vector<InsideCase>& cases) {
  std::vector<InsideCase> out;
  for (const InsideCase& c : cases) {
    out.push_back(c);
    out.push_back({c.p, c.a, c.c, c.b, c.margin, c.inside, c.what});
  }
  return out;
}

// When no model explains your answers: the corners first (E is exactly 0 there), then which
// cases are wrong, by winding and by the edge a point is beyond; else `otherwise`.
std::string inside_localised(const std::vector<InsideCase>& cases, const std::vector<bool>& got,
                             const std::string& otherwise) {
  const char* names[3] = {"a", "b", "c"};
  // Moving the whole picture changes no edge function: (b - a) x (p - a) has only differences.
  const vec2 shift{5.5, -3.25};
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const InsideCase& c = cases[i];
    if (inside_triangle_2d(c.p + shift, c.a + shift, c.b + shift, c.c + shift, c.margin) == got[i])
      continue;
    // One more number before blaming the edge function: with margin 0 does moving change
    // anything? If it never does, the margin term is what depends on where the triangle is.
    bool moves_without_margin = false;
    for (const InsideCase& d : cases)
      moves_without_margin = moves_without_margin ||
                             inside_triangle_2d(d.p + shift, d.a + shift, d.b + shift, d.c + shift,
                                                0) != inside_triangle_2d(d.p, d.a, d.b, d.c, 0);
    if (!moves_without_margin && c.margin > 0)
      return "hint: your answer changes when p and the corners are all moved by " + str2(shift) +
             ": for p = " + str2(c.p) + " with margin " + num(c.margin) + " it is " +
             (got[i] ? "true" : "false") + ", moved it is " + (got[i] ? "false" : "true") +
             "; with margin 0 moving changes none of your answers, so your margin term depends on "
             "where the corners are: -margin * |b - a| uses the edge b - a, a difference of "
             "corners (not |b| or |a|); see docs/04_triangle_implicit.md#the-seam-margin";
    return "hint: your answer changes when p and the corners are all moved by " + str2(shift) +
           ": for p = " + str2(c.p) + " it is " + (got[i] ? "true" : "false") + ", moved it is " +
           (got[i] ? "false" : "true") +
           ". An edge function has only differences of coordinates, E_ab(p) = (b.x - a.x)(p.y "
           "- a.y) - (b.y - a.y)(p.x - a.x): somewhere a coordinate (or the wrong one, y for "
           "x) stands where p - a belongs; see "
           "docs/04_triangle_implicit.md#inside-with-edge-functions";
  }
  bool centroid_inside = false;
  for (const bool clockwise : {false, true}) {
    const vec2 a = k_a, b = clockwise ? k_c : k_b, c = clockwise ? k_b : k_c;
    centroid_inside = centroid_inside || inside_triangle_2d((a + b + c) / 3.0, a, b, c, 0);
  }
  if (!centroid_inside)
    return "hint: even the centroid (a + b + c) / 3 of (" + str2(k_a) + ", " + str2(k_b) + ", " +
           str2(k_c) +
           ") is outside for you, in both windings: check the edge function E_ab(p) = (b.x - "
           "a.x)(p.y - a.y) - (b.y - a.y)(p.x - a.x), the orientation (the sign of E_ab(c)) and "
           "the three edges ab, bc, ca; see "
           "docs/04_triangle_implicit.md#inside-with-edge-functions";
  for (const bool clockwise : {false, true}) {
    const vec2 a = k_a, b = clockwise ? k_c : k_b, c = clockwise ? k_b : k_c;
    const vec2 corners[3] = {a, b, c};
    if (!inside_triangle_2d((a + b + c) / 3.0, a, b, c, 0)) continue;  // not a corner problem
    for (int k = 0; k < 3; ++k)
      if (!inside_triangle_2d(corners[k], a, b, c, 0))
        return std::string("hint: with margin 0 the corner ") + names[k] + " " + str2(corners[k]) +
               " of (a, b, c) = (" + str2(a) + ", " + str2(b) + ", " + str2(c) +
               ") is outside for you; it lies on two edges' lines, where their edge functions "
               "are exactly 0 (inside). Either your E_ab(p) is not (b - a) x (p - a) = (b.x - "
               "a.x)(p.y - a.y) - (b.y - a.y)(p.x - a.x), 0 at a and at b, or you compare with > "
               "where >= is needed; see docs/04_triangle_implicit.md#inside-with-edge-functions";
  }
  int wrong_in = 0, wrong_out = 0, wrong_ccw = 0, wrong_cw = 0, cases_cw = 0, cases_ccw = 0;
  int beyond[3] = {0, 0, 0};
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const InsideCase& c = cases[i];
    const real area = test::edge_function(c.a, c.b, c.c);
    (area < 0 ? cases_cw : cases_ccw)++;
    if (got[i] == c.inside) continue;
    if (area == 0) return otherwise;  // a degenerate case: its own test says it
    (area < 0 ? wrong_cw : wrong_ccw)++;
    (c.inside ? wrong_in : wrong_out)++;
    const vec2 corners[3] = {c.a, c.b, c.c};
    for (int e = 0; e < 3; ++e) {
      const vec2 from = corners[e], to = corners[(e + 1) % 3];
      if ((area > 0 ? 1 : -1) * test::edge_function(from, to, c.p) <
          -c.margin * glm::length(to - from))
        ++beyond[e];
    }
  }
  const char* edges[3] = {"ab", "bc", "ca"};
  std::string hint;
  if (wrong_cw > 0 && wrong_ccw == 0 && cases_ccw > 0)
    hint =
        "only your answers for clockwise triangles (E_ab(c) < 0) are wrong, every "
        "counter-clockwise one is right: the edge functions must have the sign of the area "
        "E_ab(c) (orientation)";
  else if (wrong_ccw > 0 && wrong_cw == 0 && cases_cw > 0)
    hint =
        "only your answers for counter-clockwise triangles (E_ab(c) > 0) are wrong, every "
        "clockwise one is right: the edge functions must have the sign of the area E_ab(c) "
        "(orientation)";
  else if (wrong_in == 0) {
    int edges_beyond = 0, edge = 0;
    for (int e = 0; e < 3; ++e)
      if (beyond[e] > 0) ++edges_beyond, edge = e;
    hint = edges_beyond == 1
               ? std::string("you say inside for points beyond the edge ") + edges[edge] +
                     " only, and are right for the other edges and for points "
                     "inside: look at how you test E_" +
                     edges[edge] + "(p)"
               : "you say inside for points beyond the edges (" + std::to_string(wrong_out) +
                     " cases), and are right for every point inside: a point "
                     "beyond any one edge is outside";
  } else if (wrong_out == 0)
    hint = "you say outside for points inside (" + std::to_string(wrong_in) +
           " cases), and are right for every point outside: inside, E_ab(p), E_bc(p), E_ca(p) "
           "all have the sign of E_ab(c) (or are within the margin)";
  if (hint.empty()) return otherwise;
  return "hint: " + hint + ". " + otherwise.substr(6);
}

// Runs inside_triangle_2d on every case: one message, with the first wrong case and the hint of
// the first mistake that gives all of your answers.
void check_inside_cases(const std::string& property, const std::vector<InsideCase>& cases,
                        const std::vector<Slip>& slips, const std::string& otherwise) {
  std::vector<bool> got;
  for (const InsideCase& c : cases) got.push_back(inside_triangle_2d(c.p, c.a, c.b, c.c, c.margin));
  // A model must also give your answers on a grid of probe points around the test triangle
  // (margin 0, both windings): two slips that both say "outside" for every case of a test (an
  // inverted orientation, an edge function with + for -) differ there. The grid and the corners
  // are dyadic, so every edge function on it is exact, in any order of operations.
  std::vector<InsideCase> probes;
  for (int i = -1; i <= 9; ++i)
    for (int j = -4; j <= 7; ++j)
      probes.push_back({{0.5 * i, 0.5 * j}, k_a, k_b, k_c, 0, false, "a probe"});
  probes = both_windings(probes);
  std::vector<bool> probe_got;
  for (const InsideCase& c : probes) probe_got.push_back(inside_triangle_2d(c.p, c.a, c.b, c.c, 0));
  const auto reproduces = [&](Slip s) {
    for (std::size_t i = 0; i < cases.size(); ++i)
      if (test::model_inside_2d(cases[i].p, cases[i].a, cases[i].b, cases[i].c, cases[i].margin,
                                s) != got[i])
        return false;
    for (std::size_t i = 0; i < probes.size(); ++i)
      if (test::model_inside_2d(probes[i].p, probes[i].a, probes[i].b, probes[i].c, 0, s) !=
          probe_got[i])
        return false;
    return true;
  };
  test::Failures failures(property);
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const InsideCase& c = cases[i];
    failures.record(got[i] == c.inside, 1, [&] {
      const real area = test::edge_function(c.a, c.b, c.c);
      return "  inside_triangle_2d(p = " + str2(c.p) + ", a = " + str2(c.a) + ", b = " + str2(c.b) +
             ", c = " + str2(c.c) + ", margin = " + num(c.margin) + "): " + c.what +
             "; E_ab(c) = " + num(area) +
             (area > 0   ? " (counter-clockwise)"
              : area < 0 ? " (clockwise)"
                         : " (degenerate)") +
             "\n  expected " + (c.inside ? "true" : "false") + ", got " +
             (got[i] ? "true" : "false") + "\n" +
             test::explain(slips, reproduces, inside_localised(cases, got, otherwise));
    });
  }
  RT_EXPECT(failures.none(), [&] { return failures.report(); });
}

const std::vector<Slip> k_inside_slips = {Slip::inside_ccw_only,
                                          Slip::inside_strict,
                                          Slip::inside_margin_unscaled,
                                          Slip::inside_margin_ignored,
                                          Slip::inside_degenerate_accepted,
                                          Slip::inside_skips_ab,
                                          Slip::inside_skips_bc,
                                          Slip::inside_skips_ca,
                                          Slip::inside_margin_added,
                                          Slip::inside_margin_edge_squared,
                                          Slip::inside_always,
                                          Slip::inside_reversed_ab,
                                          Slip::inside_reversed_bc,
                                          Slip::inside_reversed_ca,
                                          Slip::inside_one_edge_length,
                                          Slip::edge_x_from_b,
                                          Slip::edge_y_from_b,
                                          Slip::edge_plus,
                                          Slip::edge_xy_swapped,
                                          Slip::inside_orientation_inverted,
                                          Slip::inside_margin_divided,
                                          Slip::inside_margin_length_of_to,
                                          Slip::inside_margin_length_of_from,
                                          Slip::inside_margin_length_of_point};

vec2 at(const vec3& w) { return w.x * k_a + w.y * k_b + w.z * k_c; }

}  // namespace

TEST_CASE(
    "a 2D point inside a triangle is inside whichever its winding, and one outside is outside",
    "[exercise][ch04]") {
  check_inside_cases(
      "inside_triangle_2d, for (a, b, c) and (a, c, b)",
      both_windings({{at({0.5, 0.25, 0.25}), k_a, k_b, k_c, 0, true, "inside"},
                     {at({0.2, 0.3, 0.5}), k_a, k_b, k_c, 0, true, "inside"},
                     {at({0.1, 0.85, 0.05}), k_a, k_b, k_c, 0, true, "inside, near b"},
                     {at({-0.3, 0.6, 0.7}), k_a, k_b, k_c, 0, false, "outside bc"},
                     {at({0.6, -0.2, 0.6}), k_a, k_b, k_c, 0, false, "outside ca"},
                     {at({1.3, 0.1, -0.4}), k_a, k_b, k_c, 0, false, "outside ab, beyond a"}}),
      k_inside_slips,
      "hint: p is inside when E_ab(p), E_bc(p), E_ca(p) all have the sign of the area E_ab(c) (or "
      "are 0); see docs/04_triangle_implicit.md#inside-with-edge-functions");
}

TEST_CASE("a 2D point exactly on an edge or at a corner is inside, whichever the winding",
          "[exercise][ch04]") {
  // Dyadic points on the edges: their edge function is exactly 0 (no rounding).
  check_inside_cases(
      "points on an edge are inside (an edge function of 0 counts)",
      both_windings({{{2.125, -0.375}, k_a, k_b, k_c, 0, true, "the middle of ab"},
                     {{2.5, 1.625}, k_a, k_b, k_c, 0, true, "the middle of bc"},
                     {{1.0625, 1.75}, k_a, k_b, k_c, 0, true, "on ca, a quarter from c"},
                     {k_c, k_a, k_b, k_c, 0, true, "the corner c"},
                     {at({0.3, 0.3, 0.4}), k_a, k_b, k_c, 0, true, "inside"}}),
      k_inside_slips,
      "hint: a point on an edge's line has the edge function 0 and is inside; see "
      "docs/04_triangle_implicit.md#exercise-3-inside-in-2d");
}

TEST_CASE("the margin is a distance from each edge's line, whatever the edge's length",
          "[exercise][ch04]") {
  // The triangle at its size (edges 3.4 to 4.1 long) and at 1/8 of it (edges 0.42 to 0.51):
  // points off the middle of each edge by 0.6 and 1.4 times the margin along the outward normal,
  // and 0.6 times the margin inwards; and 0.6 times outward at 0.9 of the edge's length from its
  // first corner.
  // And a thin triangle whose edges are 4.4, 0.97 and 3.9 long: a margin scaled by one edge's
  // length for all three is wrong on it by a factor 4.5.
  std::vector<InsideCase> cases;
  for (const real scale : {1.0, 0.125, -1.0}) {
    const bool thin = scale < 0;
    const vec2 a = thin ? vec2(0.25, -0.5) : scale * k_a, b = thin ? vec2(4.5, 0.75) : scale * k_b,
               c = thin ? vec2(3.75, 1.375) : scale * k_c;
    const real margin = thin ? 0.03 : 0.05 * scale;
    const vec2 corners[3] = {a, b, c};
    for (int i = 0; i < 3; ++i) {
      const vec2 from = corners[i], to = corners[(i + 1) % 3], edge = to - from;
      const vec2 outward =
          vec2(edge.y, -edge.x) / glm::length(edge);  // counter-clockwise: right of from -> to
      const vec2 middle = (from + to) / 2.0;
      cases.push_back(
          {middle + 0.6 * margin * outward, a, b, c, margin, true, "0.6 margins outside an edge"});
      cases.push_back(
          {middle + 1.4 * margin * outward, a, b, c, margin, false, "1.4 margins outside an edge"});
      cases.push_back(
          {middle - 0.6 * margin * outward, a, b, c, margin, true, "0.6 margins inside an edge"});
      // Near the edge's end, where |p - from| is about the edge's length (unlike the middle).
      cases.push_back({from + 0.9 * edge + 0.6 * margin * outward, a, b, c, margin, true,
                       "0.6 margins outside an edge, near its end"});
    }
  }
  check_inside_cases("a point at most `margin` (a distance) outside the edges' lines is inside",
                     both_windings(cases), k_inside_slips,
                     "hint: the margin is a distance: compare orientation * E_ab(p) >= -margin * "
                     "|b - a| (and so for "
                     "bc and ca); see docs/04_triangle_implicit.md#the-seam-margin");
}

TEST_CASE("a degenerate 2D triangle contains nothing, whatever the margin", "[exercise][ch04]") {
  // Exactly collinear: c - a = (5/3) (b - a) with dyadic coordinates, E_ab(c) = 0.
  const vec2 a{0.5, -1}, b{2, 2}, c{3, 4};
  check_inside_cases(
      "a triangle of zero area contains nothing",
      {{{1.25, 0.5}, a, b, c, 0, false, "collinear corners, p on their line"},
       {{1.25, 0.75}, a, b, c, 0.5, false, "collinear corners, p near their line"},
       {{1.5, -0.25}, {1.5, -0.25}, {1.5, -0.25}, {1.5, -0.25}, 0.5, false, "three equal corners"}},
      k_inside_slips,
      "hint: a triangle with E_ab(c) = 0 contains nothing, whatever the margin; see "
      "docs/04_triangle_implicit.md#exercise-3-inside-in-2d");
}

// --- Exercise 4: regular cases -----------------------------------------------------------------

namespace {

struct HitCase {
  Ray ray;
  Triangle triangle;
  std::string what;
};

// The expected hit of a case, from the double-double reference (triangle_cases.h).
HitResult expected_hit(const Ray& ray, const Triangle& t,
                       const Interval& interval = Interval::in_front()) {
  const auto exact = reference_triangle_hit(ray, t);
  if (!exact) return std::nullopt;
  const real t_hit = real(exact->t);
  const vec3 w{real(exact->alpha), real(exact->beta), real(exact->gamma)};
  if (!interval.contains(t_hit) || w.x < 0 || w.y < 0 || w.z < 0) return std::nullopt;
  const vec3 n = unit_normal(t);
  return Hit{t_hit, ray.origin + t_hit * ray.direction, n, glm::dot(n, ray.direction) < 0, w};
}

// The hit of every case, with your answers; `field` compares one output (t, the normal, ...).
struct Answers {
  std::vector<HitCase> cases;
  std::vector<HitResult> got;
  bool reproduced_by(Slip s,
                     const std::function<bool(const HitResult&, const HitResult&)>& field) const {
    for (std::size_t i = 0; i < cases.size(); ++i)
      if (!field(test::model_intersect(cases[i].ray, cases[i].triangle, Interval::in_front(), s),
                 got[i]))
        return false;
    return true;
  }
};
Answers answers_of(const std::vector<HitCase>& cases) {
  Answers answers{cases, {}};
  for (const HitCase& c : cases)
    answers.got.push_back(implicit::intersect(c.ray, c.triangle, Interval::in_front()));
  return answers;
}

bool same_hit_or_miss(const HitResult& a, const HitResult& b) {
  return a.has_value() == b.has_value();
}

// Exercises 1 to 3 on the triangle and ray of one case: when one of them answers wrong there,
// that is the first thing to fix, and its hint says so (empty when they all answer right).
std::string earlier_exercise_hint(const Ray& ray, const Triangle& t) {
  try {
    const Plane plane = supporting_plane(t);
    const vec3 n = unit_normal(t);
    if (!same(plane.normal, n, k_value_tolerance) ||
        !same(plane.distance, glm::dot(n, t.a), k_value_tolerance))
      return test::explain(
          {Slip::plane_not_normalized, Slip::plane_cross_reversed, Slip::plane_d_negated},
          [&](Slip s) {
            const Plane m = test::model_plane(t, s);
            return same(m.normal, plane.normal) && same(m.distance, plane.distance);
          },
          "hint: your supporting_plane(triangle) returns n = " + str(plane.normal) + ", d = " +
              num(plane.distance) + ", not n = " + str(n) + ", d = " + num(glm::dot(n, t.a)) +
              "; see docs/04_triangle_implicit.md#exercise-1-the-supporting-plane");
    const int axis = dominant_axis(n);
    if (axis != test::model_dominant_axis(n, Slip::none))
      return test::explain(
          {Slip::axis_signed, Slip::axis_last_on_tie, Slip::axis_smallest},
          [&](Slip s) { return test::model_dominant_axis(n, s) == axis; },
          "hint: your dominant_axis(" + str(n) + ") is " + std::to_string(axis) +
              "; see docs/04_triangle_implicit.md#exercise-2-the-projection");
    // The inside test on the point and corners as the reference projects them.
    const real approach = glm::dot(n, ray.direction);
    const vec3 point =
        ray.origin + (glm::dot(n, t.a) - glm::dot(n, ray.origin)) / approach * ray.direction;
    const vec2 p = test::model_drop_axis(point, axis, Slip::none),
               a = test::model_drop_axis(t.a, axis, Slip::none),
               b = test::model_drop_axis(t.b, axis, Slip::none),
               c = test::model_drop_axis(t.c, axis, Slip::none);
    const real margin =
        k_seam_margin_ulps * std::numeric_limits<real>::epsilon() *
        (std::max({largest_coordinate(t.a), largest_coordinate(t.b), largest_coordinate(t.c)}) +
         largest_coordinate(point)) *
        (1 + glm::length(ray.direction) / std::abs(approach));
    const bool inside = inside_triangle_2d(p, a, b, c, margin);
    if (inside != test::model_inside_2d(p, a, b, c, margin, Slip::none))
      return test::explain(
          {Slip::inside_ccw_only, Slip::inside_strict, Slip::inside_margin_unscaled,
           Slip::inside_margin_ignored, Slip::inside_skips_ab, Slip::inside_skips_bc,
           Slip::inside_skips_ca, Slip::inside_margin_added},
          [&](Slip s) { return test::model_inside_2d(p, a, b, c, margin, s) == inside; },
          "hint: your inside_triangle_2d(" + str2(p) + ", " + str2(a) + ", " + str2(b) + ", " +
              str2(c) + ", " + num(margin) +
              ") is wrong; see docs/04_triangle_implicit.md#exercise-3-inside-in-2d");
  } catch (...) {  // an exercise not written yet (RT_TODO): nothing to say about it here
  }
  return "";
}

// One output of every case in one message: `ok` says whether it is right, `field` whether a
// model gives the same (both on hits).
// `relation` (may be empty) says how a wrong output relates to the right one
// (rt::test::looks_like) when no model reproduces it; then `otherwise`.
using Relation = std::function<std::string(const HitResult& got, const HitResult& expected)>;
bool check_output(const Answers& answers, const std::string& property,
                  const std::function<bool(const HitResult& got, const HitResult& expected)>& ok,
                  const std::vector<Slip>& slips,
                  const std::function<bool(const HitResult&, const HitResult&)>& field,
                  const std::string& otherwise, const Relation& relation = {}) {
  test::Failures failures(property);
  for (std::size_t i = 0; i < answers.cases.size(); ++i) {
    const HitCase& c = answers.cases[i];
    const HitResult expected = expected_hit(c.ray, c.triangle);
    const HitResult& got = answers.got[i];
    failures.record(ok(got, expected), 1, [&] {
      return "  " + c.what + ": ray " + str(c.ray.origin) + " + t " + str(c.ray.direction) +
             ", triangle " + str_triangle(c.triangle) + "\n  expected " + str_hit(expected) +
             "\n  got      " + str_hit(got) + "\n" + [&] {
               const std::string earlier = earlier_exercise_hint(c.ray, c.triangle);
               if (!earlier.empty()) return earlier;
               const std::string named = test::explain(
                   slips, [&](Slip s) { return answers.reproduced_by(s, field); }, otherwise);
               const std::string looks =
                   named == otherwise && relation && got && expected ? relation(got, expected) : "";
               // "hint: <how yours relates to the right one>. <the property>; see <section>"
               return looks.empty() ? named : "hint: " + looks + ". " + otherwise.substr(6);
             }();
    });
  }
  RT_EXPECT(failures.none(), [&] { return failures.report(); });
  return failures.none();
}

// Rays at oblique angles from both sides of both windings of the tilted triangle.
std::vector<HitCase> oblique_hits() {
  std::vector<HitCase> cases;
  for (const bool clockwise : {false, true})
    for (const real side : {1.0, -1.0}) {
      const Triangle t = clockwise ? flipped(k_tilted) : k_tilted;
      const std::string what = std::string(clockwise ? "(a, c, b) " : "(a, b, c) ") +
                               (side > 0 ? "from the front" : "from the back");
      cases.push_back({oblique_ray(t, point_of(t, {0.2, 0.3, 0.5}), side), t,
                       what + ", weights (0.2, 0.3, 0.5)"});
      cases.push_back({oblique_ray(t, point_of(t, {0.6, 0.15, 0.25}), side, -0.9), t,
                       what + ", weights (0.6, 0.15, 0.25)"});
    }
  return cases;
}

const std::vector<Slip> k_hit_slips = {Slip::inside_ccw_only,    Slip::plane_d_negated,
                                       Slip::wrong_axis_dropped, Slip::axis_signed,
                                       Slip::drop_keeps_axis,    Slip::plane_cross_reversed,
                                       Slip::inside_strict,      Slip::inside_margin_ignored,
                                       Slip::axis_of_direction,  Slip::inside_tests_origin};

}  // namespace

TEST_CASE(
    "a ray at an oblique angle hits a tilted triangle with its t, point, unit normal, front face "
    "and weights",
    "[exercise][ch04]") {
  const Answers answers = answers_of(oblique_hits());
  // One output at a time: the first that fails is the message (the later ones would repeat it).
  if (!check_output(
          answers, "the ray hits the triangle",
          [](const HitResult& got, const HitResult&) { return got.has_value(); }, k_hit_slips,
          same_hit_or_miss,
          "hint: the ray meets the plane inside the triangle (all weights > 0): find its t with "
          "chapter 03's "
          "rt::intersect(ray, plane, interval), then test the dropped point with "
          "inside_triangle_2d; see "
          "docs/04_triangle_implicit.md#exercise-4-the-hit"))
    return;
  const auto hits = [](const HitResult& got) { return got.has_value(); };
  if (!check_output(
          answers, "t and the point o + t dir",
          [&](const HitResult& got, const HitResult& e) {
            return !hits(got) || (same(got->t, e->t, k_value_tolerance) &&
                                  same(got->point, e->point, k_value_tolerance));
          },
          {Slip::plane_d_negated, Slip::plane_not_normalized},
          [](const HitResult& m, const HitResult& g) { return !g || (m && same(m->t, g->t)); },
          "hint: t is that of the ray's hit on the supporting plane, (d - n.o) / (n.dir), and the "
          "point o + t dir; see "
          "docs/04_triangle_implicit.md#exercise-4-the-hit",
          [](const HitResult& g, const HitResult& e) {
            const std::string t = test::looks_like(g->t, e->t, "t");
            return !t.empty() ? t : test::looks_like(g->point, e->point, "point");
          }))
    return;
  if (!check_output(
          answers, "the hit's normal is the plane's unit normal n, on the side of the winding",
          [&](const HitResult& got, const HitResult& e) {
            return !hits(got) || same(got->normal, e->normal, k_value_tolerance);
          },
          {Slip::normal_faces_ray, Slip::plane_cross_reversed},
          [](const HitResult& m, const HitResult& g) {
            return !g || (m && same(m->normal, g->normal));
          },
          "hint: the hit's normal is n = (b - a) x (c - a) / |(b - a) x (c - a)|, whichever side "
          "the ray comes from; see "
          "docs/04_triangle_implicit.md#exercise-4-the-hit",
          [](const HitResult& g, const HitResult& e) {
            return test::looks_like(g->normal, e->normal, "normal");
          }))
    return;
  if (!check_output(
          answers, "front_face: the ray comes from the side n points to (n.dir < 0)",
          [&](const HitResult& got, const HitResult& e) {
            return !hits(got) || got->front_face == e->front_face;
          },
          {Slip::front_face_inverted, Slip::plane_cross_reversed},
          [](const HitResult& m, const HitResult& g) {
            return !g || (m && m->front_face == g->front_face);
          },
          "hint: front_face is true when the ray comes from the front, n.dir < 0; see "
          "docs/04_triangle_implicit.md#exercise-4-the-hit"))
    return;
  check_output(
      answers, "the barycentric weights of a, b, c",
      [&](const HitResult& got, const HitResult& e) {
        return !hits(got) || same(got->barycentric, e->barycentric, k_value_tolerance);
      },
      {Slip::weights_rotated, Slip::weights_reversed, Slip::weights_not_divided,
       Slip::weights_negated},
      [](const HitResult& m, const HitResult& g) {
        return !g || (m && same(m->barycentric, g->barycentric));
      },
      "hint: alpha = E_bc(p) / E_ab(c), beta = E_ca(p) / E_ab(c), gamma = E_ab(p) / E_ab(c), in "
      "the 2D projection; "
      "see docs/04_triangle_implicit.md#barycentric-weights",
      [](const HitResult& g, const HitResult& e) {
        return test::looks_like(g->barycentric, e->barycentric, "weights (alpha, beta, gamma)");
      });
}

TEST_CASE("a ray beside the triangle or pointing away from it misses, from either side and winding",
          "[exercise][ch04]") {
  std::vector<HitCase> cases;
  for (const Triangle& t : {k_tilted, flipped(k_tilted)})
    for (const real side : {1.0, -1.0}) {
      const std::string what = side > 0 ? "from the front" : "from the back";
      cases.push_back(
          {oblique_ray(t, point_of(t, {-0.15, 0.6, 0.55}), side), t, what + ", aimed outside bc"});
      cases.push_back(
          {oblique_ray(t, point_of(t, {0.7, 0.4, -0.1}), side), t, what + ", aimed outside ab"});
      const Ray towards = oblique_ray(t, point_of(t, {0.3, 0.3, 0.4}), side);
      cases.push_back({{towards.origin, -towards.direction}, t, what + ", pointing away (t < 0)"});
    }
  check_output(
      answers_of(cases), "the ray misses the triangle",
      [](const HitResult& got, const HitResult&) { return !got.has_value(); },
      {Slip::plane_d_negated, Slip::margin_absolute}, same_hit_or_miss,
      "hint: a point with a negative weight is outside, and a hit with t <= 0 is behind the ray's "
      "origin "
      "(outside the interval); see docs/04_triangle_implicit.md#exercise-4-the-hit");
}

TEST_CASE(
    "oblique rays just inside each edge and vertex hit, just outside they miss, both sides and "
    "windings",
    "[exercise][ch04]") {
  std::vector<HitCase> cases;
  for (const Triangle& t : {k_tilted, flipped(k_tilted)}) {
    const vec3 centroid = (t.a + t.b + t.c) / 3.0;
    const vec3 corners[3] = {t.a, t.b, t.c};
    for (const real side : {1.0, -1.0})
      for (int i = 0; i < 3; ++i) {
        const vec3 corner = corners[i], next = corners[(i + 1) % 3];
        for (const vec3& target : {corner, (corner + next) / 2.0}) {
          const std::string what = std::string(side > 0 ? "from the front, " : "from the back, ") +
                                   (target == corner ? "at a vertex" : "at an edge's middle");
          const vec3 inward = centroid - target;
          cases.push_back(
              {oblique_ray(t, target + 1e-9 * inward, side, 0.8), t, what + ", 1e-9 inside"});
          cases.push_back(
              {oblique_ray(t, target - 1e-9 * inward, side, 0.8), t, what + ", 1e-9 outside"});
        }
      }
  }
  check_output(
      answers_of(cases), "a point 1e-9 inside an edge hits, 1e-9 outside it misses",
      [](const HitResult& got, const HitResult& e) { return got.has_value() == e.has_value(); },
      {Slip::inside_ccw_only, Slip::plane_d_negated, Slip::margin_float_epsilon,
       Slip::margin_cosine_unnormalized, Slip::margin_absolute, Slip::inside_margin_unscaled},
      same_hit_or_miss,
      "hint: the margin is a few dozen ulps of the coordinates (k_seam_margin_ulps, about 1e-14 "
      "here), "
      "far below 1e-9; see docs/04_triangle_implicit.md#the-seam-margin");
}

namespace {

// A triangle some 700 from the origin: there M + |p| is about twice M or |p| alone.
const vec3 k_far{310.5, -720.25, 455.125};
const Triangle k_far_tilted{k_tilted.a + k_far, k_tilted.b + k_far, k_tilted.c + k_far};

// A ray whose target on the triangle's plane is off the edge `e` (corners e, e + 1) by f times
// the contract's margin
//   k_seam_margin_ulps * epsilon * (M + |p|) * (1 + 1 / |cos angle|),
// measured in the 2D projection the inside test sees; from `side` (+1 the front), at
// `cosine`, with a direction `length` long.
struct MarginCase {
  Ray ray;
  Triangle triangle;
  real f, margin;
  std::string what;
};
MarginCase margin_case(const Triangle& t, int e, real cosine, real side, real f, real length) {
  const vec3 n = unit_normal(t);
  const int axis = test::model_dominant_axis(n, Slip::none);
  const int i = (axis + 1) % 3, j = (axis + 2) % 3;
  const vec3 corners[3] = {t.a, t.b, t.c};
  const real area = test::edge_function(drop_axis_of(t.a, axis), drop_axis_of(t.b, axis),
                                        drop_axis_of(t.c, axis));
  const real M =
      std::max({largest_coordinate(t.a), largest_coordinate(t.b), largest_coordinate(t.c)});
  const vec3 from = corners[e], to = corners[(e + 1) % 3];
  const vec3 on_edge = from + 0.37 * (to - from);
  const vec2 edge2 = drop_axis_of(to, axis) - drop_axis_of(from, axis);
  // Outward in 2D: right of from -> to for a counter-clockwise projection, left otherwise.
  const vec2 outward = (area > 0 ? 1.0 : -1.0) * vec2(edge2.y, -edge2.x) / glm::length(edge2);
  const vec3 along = glm::normalize(to - from);
  const vec3 towards = -side * cosine * n + std::sqrt(1 - cosine * cosine) *
                                                glm::normalize(along - n * glm::dot(along, n));
  const real margin = k_seam_margin_ulps * std::numeric_limits<real>::epsilon() *
                      (M + largest_coordinate(on_edge)) * (1 + 1 / cosine);
  // The target: the 2D point off the edge, lifted back onto the plane along the axis.
  const vec2 q = drop_axis_of(on_edge, axis) + f * margin * outward;
  vec3 target = on_edge;
  target[i] = q.x;
  target[j] = q.y;
  target[axis] = (glm::dot(n, t.a) - n[i] * q.x - n[j] * q.y) / n[axis];
  return {{target - 1.3 * towards, length * towards},
          t,
          f,
          margin,
          std::string(side > 0 ? "from the front" : "from the back") + ", cos angle " +
              num(cosine) + ", |dir| " + num(length) + ", " + num(f) + " margins outside an edge"};
}

// Your margin in units of the contract's: the largest f (off an edge, in margins) that still
// hits, found by bisection. Negative when points inside the edge miss too.
real measured_margin(const Triangle& t, real cosine, real side, real length) {
  const auto hits = [&](real f) {
    const MarginCase c = margin_case(t, 0, cosine, side, f, length);
    return implicit::intersect(c.ray, c.triangle, Interval::in_front()).has_value();
  };
  const real grid[] = {-0.9, -0.5, -0.2, 0,   0.01, 0.02, 0.05, 0.1, 0.2, 0.4, 0.7, 1,
                       1.5,  3,    10,   100, 1e3,  1e4,  1e5,  1e6, 1e7, 1e8, 1e9, 1e10};
  if (!hits(grid[0])) return -k_infinity;
  real lo = grid[0], hi = k_infinity;
  for (const real f : grid) {
    if (!hits(f)) {
      hi = f;
      break;
    }
    lo = f;
  }
  if (hi == k_infinity) return k_infinity;
  for (int step = 0; step < 40; ++step) {
    const real mid = lo > 0 ? std::sqrt(lo * hi) : (lo + hi) / 2;
    (hits(mid) ? lo : hi) = mid;
  }
  return (lo + hi) / 2;
}

// The margin of each typical mistake in units of the contract's, for cos angle c, a direction
// `length` long from `side`, corners of size M and a point of size P; NaN when not a margin slip.
real predicted_margin(Slip s, real c, real length, real side, real M, real P) {
  const real C = 1 + 1 / c;
  switch (s) {
    case Slip::margin_zero:
      return 0;
    case Slip::margin_no_ulps:
      return 1 / k_seam_margin_ulps;
    case Slip::margin_float_epsilon:
      return real(std::numeric_limits<float>::epsilon()) / std::numeric_limits<real>::epsilon();
    case Slip::margin_signed_cosine:
      return side > 0 ? (1 - 1 / c) / C : 1;
    case Slip::margin_cosine_unnormalized:
      return (1 + 1 / (c * length)) / C;
    case Slip::margin_cosine_dir_squared:
      return (1 + length / c) / C;
    case Slip::margin_no_grazing_term:
      return 1 / C;
    case Slip::margin_one_plus_cosine:
      return (1 + c) / C;
    case Slip::margin_grazing_only:
      return (1 / c) / C;
    case Slip::margin_no_point:
      return M / (M + P);
    case Slip::margin_no_corners:
      return P / (M + P);
    default:
      return std::nan("");
  }
}

// A measured ratio, to the 3 digits a bisection through rounded points can tell.
std::string three_digits(real x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", x);
  return text;
}

// Measures your margin on 16 rays (near the origin and 700 away, cos angle 0.9 and 0.2, front
// and back, |dir| 0.05 and 3.7) and names the mistake whose margin it is on all of them;
// otherwise describes how yours relates to the contract's. Empty when your margin is right.
std::string margin_diagnosis() {
  struct Measure {
    bool far;
    real cosine, side, length, M, P, ratio;
  };
  std::vector<Measure> measures;
  for (const bool far : {false, true})
    for (const real length : {0.05, 3.7})
      for (const real side : {1.0, -1.0})
        for (const real cosine : {0.9, 0.2}) {
          const Triangle& t = far ? k_far_tilted : k_tilted;
          const real M =
              std::max({largest_coordinate(t.a), largest_coordinate(t.b), largest_coordinate(t.c)});
          const real P = largest_coordinate(t.a + 0.37 * (t.b - t.a));
          measures.push_back(
              {far, cosine, side, length, M, P, measured_margin(t, cosine, side, length)});
        }
  // Rounding moves the point by an ulp or so of its coordinates, 1/32 of a margin at most.
  const auto close = [](real got, real predicted) {
    return std::abs(got - predicted) <=
           k_margin_ratio_share * std::abs(predicted) + k_margin_ratio_slack;
  };
  bool right = true;
  for (const Measure& m : measures) right = right && close(m.ratio, 1);
  if (right) return "";
  for (const Slip s :
       {Slip::margin_zero, Slip::margin_no_ulps, Slip::margin_float_epsilon,
        Slip::margin_signed_cosine, Slip::margin_cosine_unnormalized,
        Slip::margin_cosine_dir_squared, Slip::margin_no_grazing_term, Slip::margin_one_plus_cosine,
        Slip::margin_grazing_only, Slip::margin_no_point, Slip::margin_no_corners}) {
    bool all = true;
    for (const Measure& m : measures)
      all = all && close(m.ratio, predicted_margin(s, m.cosine, m.length, m.side, m.M, m.P));
    if (all) return test::hint_of(s);
  }
  // Which of the four conditions your margin depends on: pairs that differ in one only.
  const auto depends = [&](auto differ) {
    for (const Measure& a : measures)
      for (const Measure& b : measures)
        if (differ(a, b) && !close(a.ratio, b.ratio) && std::isfinite(a.ratio + b.ratio))
          return true;
    return false;
  };
  const auto same_but = [](const Measure& a, const Measure& b, int which) {
    const bool d[4] = {a.far != b.far, a.cosine != b.cosine, a.side != b.side,
                       a.length != b.length};
    for (int k = 0; k < 4; ++k)
      if (d[k] != (k == which)) return false;
    return true;
  };
  const char* names[4] = {"the distance from the origin (M + |p|)", "the angle (cos angle)",
                          "the side (front or back)", "the length of dir"};
  std::string on;
  for (int k = 0; k < 4; ++k)
    if (depends([&](const Measure& a, const Measure& b) { return same_but(a, b, k); }))
      on += std::string(on.empty() ? "" : ", ") + names[k];
  std::string list;
  for (const Measure& m : measures)
    if (!m.far && m.length == 0.05)
      list += (list.empty() ? "" : ", ") + three_digits(m.ratio) + " (cos " +
              three_digits(m.cosine) + (m.side > 0 ? ", front)" : ", back)");
  return "hint: your margin is not the contract's k_seam_margin_ulps * epsilon * (M + |p|) * "
         "(1 + 1 / |cos angle|). Measured (the farthest point off an edge that still hits), "
         "yours is " +
         list + " times it near the origin with |dir| 0.05; the factor " +
         (on.empty() ? "is the same for every ray: a constant in the formula is off (with "
                       "k_seam_margin_ulps = 32 right, your epsilon is " +
                           three_digits(measures[0].ratio * std::numeric_limits<real>::epsilon()) +
                           ", not 2^-52 = 2.2e-16)"
                     : "changes with " + on + ": the term of the formula for that is off") +
         "; see docs/04_triangle_implicit.md#the-seam-margin";
}

}  // namespace

TEST_CASE(
    "the seam margin is the contract's: a point 0.4 margins outside an edge hits, 3 margins "
    "outside misses, from both sides, at steep and grazing angles",
    "[exercise][ch04]") {
  // Targets off an edge by f times the contract's margin (margin_case); f = 0.4 and 0.7 must
  // hit and f = 3, 300, 3e4, 3e7 miss. The rays are 0.05 long (not unit), at cos angle 0.9 and
  // 0.2, from the front and the back, for both windings and a triangle some 700 from the
  // origin: a margin that is off by a factor (float's epsilon, a signed or unnormalized cosine,
  // a term left out) hits or misses in its own pattern, and margin_diagnosis measures it.
  std::vector<MarginCase> cases;
  for (const Triangle& t : {k_tilted, flipped(k_tilted), k_far_tilted})
    for (int e = 0; e < 3; ++e)
      for (const real cosine : {0.9, 0.2})
        for (const real side : {1.0, -1.0})
          for (const real f : {0.4, 0.7, 3.0, 300.0, 3e4, 3e7})
            cases.push_back(margin_case(t, e, cosine, side, f, 0.05));
  std::vector<bool> got;
  for (const MarginCase& c : cases)
    got.push_back(implicit::intersect(c.ray, c.triangle, Interval::in_front()).has_value());
  const auto reproduces = [&](Slip s) {
    for (std::size_t k = 0; k < cases.size(); ++k)
      if (test::model_intersect(cases[k].ray, cases[k].triangle, Interval::in_front(), s)
              .has_value() != got[k])
        return false;
    return true;
  };
  test::Failures failures(
      "a point f margins outside an edge hits for f = 0.4 and 0.7 and misses for f = 3 to 3e7");
  for (std::size_t k = 0; k < cases.size(); ++k) {
    const MarginCase& c = cases[k];
    const bool expected = c.f < 1;
    failures.record(got[k] == expected, 1, [&] {
      const HitResult hit = implicit::intersect(c.ray, c.triangle, Interval::in_front());
      const std::string earlier = earlier_exercise_hint(c.ray, c.triangle);
      const std::string measured = earlier.empty() ? margin_diagnosis() : "";
      return "  " + c.what + " (margin " + num(c.margin) + "): ray " + str(c.ray.origin) + " + t " +
             str(c.ray.direction) + ", triangle " + str_triangle(c.triangle) + "\n  expected " +
             (expected ? "a hit" : "a miss") + "\n  got      " + str_hit(hit) + "\n" +
             (!earlier.empty() ? earlier
              : measured.rfind("hint: your margin is not", 0) != 0 && !measured.empty()
                  ? measured
                  : test::explain({Slip::margin_absolute}, reproduces,
                                  !measured.empty()
                                      ? measured
                                      : "hint: your margin is not the contract's "
                                        "k_seam_margin_ulps * epsilon * (M + |p|) * (1 + 1 / "
                                        "|cos angle|), here " +
                                            num(c.margin) +
                                            ": with M the largest corner coordinate, |p| the "
                                            "point's, cos angle = |n.dir| / |dir|; see "
                                            "docs/04_triangle_implicit.md#the-seam-margin"));
    });
  }
  RT_EXPECT(failures.none(), [&] { return failures.report(); });
}

TEST_CASE("the interval decides whether a triangle hit counts", "[exercise][ch04]") {
  const Ray ray = oblique_ray(k_tilted, point_of(k_tilted, {0.2, 0.3, 0.5}), 1);
  const real t = expected_hit(ray, k_tilted)->t;
  struct Case {
    Interval interval;
    bool hit;
    const char* what;
  };
  const real below = t * (1 - 1e-9), above = t * (1 + 1e-9);
  std::vector<Case> cases = {{Interval::closed(0, above), true, "[0, t + 1e-9 t]"},
                             {Interval::closed(below, k_infinity), true, "[t - 1e-9 t, inf]"},
                             {Interval::open(0, below), false, "(0, t - 1e-9 t)"},
                             {Interval::open(above, k_infinity), false, "(t + 1e-9 t, inf)"},
                             {Interval::closed(-k_infinity, 0), false, "[-inf, 0]"}};
  // The interval's ends exactly at your own t: a closed end keeps the hit, an open one drops it.
  if (const HitResult own = implicit::intersect(ray, k_tilted, Interval::in_front())) {
    const real t_own = own->t;
    cases.push_back({Interval::closed_open(t_own, k_infinity), true, "[your t, inf)"});
    cases.push_back({Interval::open_closed(0, t_own), true, "(0, your t]"});
    cases.push_back({Interval::open_closed(t_own, k_infinity), false, "(your t, inf]"});
    cases.push_back({Interval::closed_open(0, t_own), false, "[0, your t)"});
  }
  test::Failures failures("a hit counts only when its t lies in the interval");
  for (const Case& c : cases) {
    const HitResult got = implicit::intersect(ray, k_tilted, c.interval);
    failures.record(got.has_value() == c.hit, 1, [&] {
      return "  ray " + str(ray.origin) + " + t " + str(ray.direction) + ", hit at t = " + num(t) +
             ", interval " + c.what + "\n  expected " + (c.hit ? "a hit" : "a miss") +
             "\n  got      " + str_hit(got) + "\n" +
             (!earlier_exercise_hint(ray, k_tilted).empty()
                  ? earlier_exercise_hint(ray, k_tilted)
                  : "hint: pass the interval on to chapter 03's rt::intersect(ray, plane, "
                    "interval) unchanged; see "
                    "docs/04_triangle_implicit.md#exercise-4-the-hit");
    });
  }
  RT_EXPECT(failures.none(), [&] { return failures.report(); });
}

TEST_CASE("barycentric weights sum to 1 and rebuild the hit point", "[exercise][ch04]") {
  Random rng(0x04ba);
  test::Failures failures("w.x + w.y + w.z = 1 and w.x a + w.y b + w.z c = the hit point");
  for (int i = 0; i < 2000; ++i) {
    const Triangle t{rng.in_cube(5), rng.in_cube(5), rng.in_cube(5)};
    const real beta = rng.uniform(0, 1), gamma = rng.uniform(0, 1 - beta);
    const vec3 target = (1 - beta - gamma) * t.a + beta * t.b + gamma * t.c;
    const vec3 origin = rng.in_cube(20);
    const Ray ray{origin, target - origin};
    const Interval all = Interval::closed(-k_infinity, k_infinity);
    const HitResult hit = implicit::intersect(ray, t, all);
    if (!hit) continue;  // degenerate or parallel draws
    const vec3 w = hit->barycentric;
    // Relative to the size of the scene: the weights of a thin triangle carry its conditioning.
    const real sum_error = std::abs(w.x + w.y + w.z - 1);
    const real rebuild_error =
        glm::length(point_of(t, w) - hit->point) / (1 + glm::length(hit->point));
    const real badness =
        std::isnan(sum_error + rebuild_error)
            ? k_infinity
            : std::max(sum_error / k_value_tolerance, rebuild_error / k_rebuild_tolerance);
    failures.record(badness <= 1, badness, [&] {
      return "  ray " + str(ray.origin) + " + t " + str(ray.direction) + ", triangle " +
             str_triangle(t) + "\n  got " + str_hit(hit) +
             "\n  w.x + w.y + w.z - 1 = " + num(w.x + w.y + w.z - 1) +
             " (at most 1e-12), |w.x a + w.y b + w.z c - point| = " +
             num(glm::length(point_of(t, w) - hit->point)) + "\n" +
             (!earlier_exercise_hint(ray, t).empty()
                  ? earlier_exercise_hint(ray, t)
                  : test::explain(
                        {Slip::weights_rotated, Slip::weights_reversed, Slip::weights_not_divided,
                         Slip::weights_negated},
                        [&](Slip s) {
                          const HitResult m = test::model_intersect(ray, t, all, s);
                          return m && same(m->barycentric, w, k_weights_model_tolerance);
                        },
                        "hint: alpha = E_bc(p) / E_ab(c), beta = E_ca(p) / E_ab(c), gamma = "
                        "E_ab(p) / E_ab(c); see "
                        "docs/04_triangle_implicit.md#barycentric-weights"));
    });
  }
  RT_EXPECT(failures.none(), [&] { return failures.report(); });
}

TEST_CASE(
    "triangles with a zero normal component are hit: the projection must drop the dominant axis",
    "[exercise][ch04]") {
  // Dyadic edges whose cross product has one component exactly 0: normals along (0, -0.6, -0.8)
  // (dominant z), (0.8, 0, 0.6) (dominant x) and (-0.6, 0.8, 0) (dominant y). Dropping the
  // zero component's axis squashes the triangle to a line.
  const auto from_edges = [](const vec3& a, const vec3& u, const vec3& v) {
    return Triangle{a, a + u, a + v};
  };
  const std::vector<Triangle> triangles = {
      from_edges({0.3, -0.5, 1.25}, {1.25, 1, -0.75}, {-0.5, -0.5, 0.375}),
      from_edges({-1.5, 0.25, 0.5}, {0.75, 1.5, -1}, {-0.375, 0.5, 0.5}),
      from_edges({0.5, 1.25, -0.75}, {1, 0.75, -1}, {-0.5, -0.375, -0.5})};
  std::vector<HitCase> cases;
  for (const Triangle& t : triangles)
    for (const real side : {1.0, -1.0}) {
      const vec3 target = point_of(t, {0.3, 0.35, 0.35});
      cases.push_back({oblique_ray(t, target, side, 0.7), t,
                       std::string(side > 0 ? "from the front" : "from the back") + ", normal " +
                           str(unit_normal(t))});
      // A grazing ray along the axis where the normal is 0 (in the plane), cos angle 0.3: its
      // own dominant axis is that one, not the normal's.
      const vec3 n = unit_normal(t);
      vec3 in_plane(0);
      in_plane[n.x == 0 ? 0 : n.y == 0 ? 1 : 2] = 1;
      const vec3 dir = 1.7 * (0.95 * in_plane - side * 0.3 * n);
      cases.push_back({{target - 2.3 * dir, dir},
                       t,
                       std::string(side > 0 ? "from the front" : "from the back") +
                           ", grazing along the plane, normal " + str(n)});
    }
  check_output(
      answers_of(cases), "the ray hits the triangle",
      [](const HitResult& got, const HitResult&) { return got.has_value(); },
      {Slip::wrong_axis_dropped, Slip::axis_signed, Slip::drop_keeps_axis, Slip::inside_ccw_only,
       Slip::axis_of_direction},
      same_hit_or_miss,
      "hint: drop the axis along which |normal| is largest; another one may squash the triangle to "
      "a line; "
      "see docs/04_triangle_implicit.md#projecting-to-2d");
}

// --- Hard cases ------------------------------------------------------------------------------

TEST_CASE("watertight: rays from inside a closed icosphere aimed at vertices and edges all hit",
          "[exercise][ch04]") {
  const auto model = [](Slip s) {
    return [s](const Ray& r, const Triangle& t, const Interval& i) {
      return test::model_intersect(r, t, i, s);
    };
  };
  const auto yours = [](const Ray& r, const Triangle& t, const Interval& i) {
    return implicit::intersect(r, t, i);
  };
  struct Sphere {
    real offset;
    Mesh mesh;
    std::vector<Ray> rays;
    int leaks;
  };
  std::vector<Sphere> spheres;
  for (real offset : {0.0, 1e4, 1e6}) {
    const vec3 centre = offset * vec3(1, -1, 1);
    Mesh mesh = icosphere(2, centre, 1);
    std::vector<Ray> rays = seam_rays(mesh, centre, 4, 0x04ea);
    const int textbook = count_leaks(mesh, rays, intersect_implicit_textbook);
    RT_EXPECT(is_closed(mesh) && textbook > 0, [&] {
      return "the test's own premise: the textbook method must leak at offset " + num(offset) +
             " (it leaks " + std::to_string(textbook) + ")";
    });
    const int leaks = count_leaks(mesh, rays, yours);
    spheres.push_back({offset, std::move(mesh), std::move(rays), leaks});
  }
  // One message for the three spheres: the leaks at each offset, one leaking ray in full.
  const auto leaks_of = [&](const auto& intersect) {
    std::vector<int> leaks;
    for (const Sphere& s : spheres) leaks.push_back(count_leaks(s.mesh, s.rays, intersect));
    return leaks;
  };
  std::vector<int> got;
  for (const Sphere& s : spheres) got.push_back(s.leaks);
  RT_EXPECT(got == std::vector<int>(spheres.size(), 0), [&] {
    std::string out =
        "rays from inside an icosphere of radius 1 (320 triangles) aimed at vertices and edges "
        "that hit "
        "no triangle:";
    for (const Sphere& s : spheres)
      out += " " + std::to_string(s.leaks) + " of " + std::to_string(s.rays.size()) +
             " at offset " + num(s.offset) + ";";
    out += "\n";
    for (const Sphere& s : spheres)
      if (s.leaks > 0) {
        for (const Ray& r : s.rays)
          if (!intersect_mesh(r, s.mesh, Interval::in_front(), yours)) {
            out += "  e.g. at offset " + num(s.offset) + " the ray " + str(r.origin) + " + t " +
                   str(r.direction) + "\n";
            break;
          }
        break;
      }
    // A model's leaks differ from yours in the last bits of a few rays (its plane is plain
    // double): it reproduces yours when both are 0 or within a factor of 2 at every offset.
    const auto similar = [&](const std::vector<int>& leaks) {
      for (std::size_t i = 0; i < got.size(); ++i)
        if ((leaks[i] == 0) != (got[i] == 0) || leaks[i] > 2 * got[i] || got[i] > 2 * leaks[i])
          return false;
      return true;
    };
    const auto by = [&](Slip slip) { return [&, slip] { return similar(leaks_of(model(slip))); }; };
    return out +
           test::diagnose<bool>(
               [](bool reproduces) { return reproduces; },
               {{"winding", by(Slip::inside_ccw_only), test::hint_of(Slip::inside_ccw_only)},
                {"axis", by(Slip::wrong_axis_dropped), test::hint_of(Slip::wrong_axis_dropped)},
                {"margin 0", by(Slip::inside_margin_ignored),
                 "hint: your leaks are about those of an exact inside test (margin 0): each "
                 "triangle computes "
                 "the hit point from its own plane, so neighbours disagree in the last bits at "
                 "their shared "
                 "edge; pass inside_triangle_2d the margin of k_seam_margin_ulps "
                 "(triangle_implicit.h); see "
                 "docs/04_triangle_implicit.md#the-seam-margin"}},
               "hint: each triangle computes the hit point from its own plane, so neighbours "
               "disagree in the "
               "last bits at their shared edge; accept points up to the margin of "
               "k_seam_margin_ulps "
               "(triangle_implicit.h), with |p|, M and cos angle as the contract says; see "
               "docs/04_triangle_implicit.md#the-seam-margin");
  });
}

TEST_CASE("degenerate triangles and rays in or parallel to the plane miss, never with NaN",
          "[exercise][ch04]") {
  const real nan = std::nan("");
  const vec3 p{0.5, -1, 2};
  struct Case {
    Ray ray;
    Triangle triangle;
    const char* what;
  };
  // A tilted triangle whose plane contains the x direction exactly: its cross product
  // (0, -0.09375, -0.125) has an x component of exactly 0 (dyadic edges), so n.dir = 0 exactly
  // for dir along x.
  const Triangle tilted_about_x{{0.3, -0.5, 1.25}, {1.55, 0.5, 0.5}, {-0.2, -1, 1.625}};
  const vec3 along_x{0.75, 0, 0};
  const vec3 n = unit_normal(tilted_about_x),
             centroid = (k_tilted.a + k_tilted.b + k_tilted.c) / 3.0;
  const std::vector<Case> cases = {
      {{{0.3, 2, 4}, {0.2, -0.9, -0.7}}, {p, {2, 2, 1.25}, p}, "two corners equal"},
      {{{1.6, 0.3, 5}, {0.1, 0.2, -1}},
       {p, {2, 2, 1.25}, {3.5, 5, 0.5}},
       "three corners on one line"},
      {{tilted_about_x.a - along_x, along_x}, tilted_about_x, "a ray in the triangle's plane"},
      {{tilted_about_x.a + 0.25 * n - along_x, along_x},
       tilted_about_x,
       "a ray parallel to the plane"},
      {{{nan, 0, 0}, {0, 0.3, 1}}, k_tilted, "a NaN origin"},
      {{{0, 0, 0}, {0.1, 0.05, k_infinity}}, k_tilted, "an infinite direction"},
      {{{0, 0, 0}, centroid}, {k_tilted.a, {2.9, nan, 1.6}, k_tilted.c}, "a NaN corner"},
  };
  test::Failures failures(
      "a degenerate triangle, a ray in or parallel to the plane, NaN or infinity: a miss");
  for (const Case& c : cases) {
    const HitResult hit =
        implicit::intersect(c.ray, c.triangle, Interval::closed(-k_infinity, k_infinity));
    failures.record(!hit, 1, [&] {
      const bool has_nan =
          hit && (std::isnan(hit->t) ||
                  std::isnan(glm::dot(hit->normal + hit->point + hit->barycentric, vec3(1))));
      return "  " + std::string(c.what) + ": ray " + str(c.ray.origin) + " + t " +
             str(c.ray.direction) + ", triangle " + str_triangle(c.triangle) +
             "\n  expected a miss\n  got      " + str_hit(hit) + "\n" +
             (has_nan ? "hint: a NaN hit is a miss: a degenerate triangle's plane has the normal "
                        "(0, 0, 0) (which chapter "
                        "03's intersect misses), and NaN or infinite input gives no hit; see "
                        "docs/04_triangle_implicit.md#exercise-4-the-hit"
                      : "hint: a zero normal, a zero area, or n.dir = 0 all mean: no hit; see "
                        "docs/04_triangle_implicit.md#exercise-4-the-hit");
    });
  }
  RT_EXPECT(failures.none(), [&] { return failures.report(); });
}

TEST_CASE("tiny and huge triangles are hit where they should be, near the origin and far from it",
          "[exercise][ch04]") {
  struct Probe {
    real size, offset;
    TriangleProbe probe;
    bool got;
  };
  std::vector<Probe> probes;
  for (auto [size, offset] : {std::pair{1e-4, 0.0},
                              {1e-8, 0.0},
                              {1e-12, 0.0},
                              {1e6, 0.0},
                              {1e-4, 1e3},
                              {1e-8, 1e3},
                              {1e6, 1e3}})
    for (const TriangleProbe& p : scaled_triangle_probes(size, offset, 300, 0x0471))
      probes.push_back({size, offset, p,
                        implicit::intersect(p.ray, p.triangle, Interval::in_front()).has_value()});
  // A model reproduces your answers when it disagrees with them on at most this many of the
  // 2000 probes: its plane is plain double, and a probe or two may round the other way.
  constexpr int k_model_disagreements = 2;
  const auto reproduces = [&](Slip s) {
    int disagree = 0;
    for (const Probe& p : probes)
      disagree += test::model_intersect(p.probe.ray, p.probe.triangle, Interval::in_front(), s)
                      .has_value() != p.got;
    return disagree <= k_model_disagreements;
  };
  test::Failures failures(
      "triangles of edges 1e-12 to 1e6, at 0 and 1e3 from the origin: hit when aimed inside, "
      "missed when aimed outside");
  for (const Probe& p : probes)
    failures.record(p.got == p.probe.inside, 1, [&] {
      const TriangleProbe& q = p.probe;
      const HitResult hit = implicit::intersect(q.ray, q.triangle, Interval::in_front());
      const real unit = glm::length(supporting_plane(q.triangle).normal);
      return "  a triangle of size " + num(p.size) + " at " + num(p.offset) +
             " from the origin: ray " + str(q.ray.origin) + " + t " + str(q.ray.direction) +
             ", triangle " + str_triangle(q.triangle) + "\n  expected " +
             (q.inside ? "a hit (aimed inside)"
                       : "a miss (aimed outside, by a weight of 0.05 or more)") +
             "\n  got      " + str_hit(hit) + "\n" +
             (!earlier_exercise_hint(q.ray, q.triangle).empty()
                  ? earlier_exercise_hint(q.ray, q.triangle)
                  : test::explain(
                        {Slip::margin_absolute, Slip::inside_margin_unscaled,
                         Slip::wrong_axis_dropped},
                        reproduces,
                        std::abs(unit - 1) > k_value_tolerance
                            ? "hint: your supporting_plane(triangle).normal has the length " +
                                  num(unit) +
                                  ", not 1: the margin's cos angle = |n.dir| / |dir| needs the "
                                  "unit n; see "
                                  "docs/04_triangle_implicit.md#exercise-1-the-supporting-plane"
                            : "hint: no absolute epsilon: every tolerance must scale with the "
                              "triangle's "
                              "coordinates; see docs/04_triangle_implicit.md#the-seam-margin"));
    });
  RT_EXPECT(failures.none(), [&] { return failures.report(); });
}

// --- The whole range of double ---------------------------------------------------------------
// The contract allows triangles of any size below k_max_coordinate and directions of any
// length. The same scenes as at unit size, scaled by powers of two (exactly), must give the
// same answers scaled: t by 2^(m - k) for the scene scaled by 2^m and the direction by 2^k.

namespace {

// The lecture's method in plain double, without scaling: the model of the mistake this test
// looks for. The cross product of edges of 1e-200 is 1e-400, which is 0 (the triangle looks
// degenerate), and the 2D edge functions are as small.
HitResult unscaled_model(const Ray& ray, const Triangle& t) {
  const vec3 area_normal = glm::cross(t.b - t.a, t.c - t.a);
  if (area_normal == vec3(0)) return std::nullopt;
  const vec3 n = unit_vector_of(area_normal);
  const real approach = glm::dot(n, ray.direction);
  const real t_hit = glm::dot(n, t.a - ray.origin) / approach;
  if (!(t_hit > 0) || !std::isfinite(t_hit)) return std::nullopt;
  const vec3 point = ray.origin + t_hit * ray.direction;
  const int axis = dominant_axis(n);
  const vec2 p = drop_axis(point, axis), a = drop_axis(t.a, axis), b = drop_axis(t.b, axis),
             c = drop_axis(t.c, axis);
  const auto edge = [](const vec2& u, const vec2& v, const vec2& q) {
    return (v.x - u.x) * (q.y - u.y) - (v.y - u.y) * (q.x - u.x);
  };
  const real area = edge(a, b, c);
  if (area == 0) return std::nullopt;
  const vec3 w{edge(b, c, p) / area, edge(c, a, p) / area, edge(a, b, p) / area};
  if (!(w.x >= 0 && w.y >= 0 && w.z >= 0)) return std::nullopt;
  return Hit{t_hit, point, n, approach < 0, w};
}

}  // namespace

TEST_CASE(
    "a triangle 1e144 large or 1e-271 small, along a direction up to 1e141 long or 1e-301 short, "
    "is hit as at unit size",
    "[exercise][ch04]") {
  const std::vector<test::UnitTriangleCase> unit_cases = test::unit_triangle_cases(0x04a11, 120);
  // Which scales fail: any at scene scale 2^0 and none at direction 2^0 says the direction's
  // scaling; the other way round, the scene's.
  bool fails_at_m0 = false, fails_at_k0 = false;
  for (const int m : test::k_range_scene_exponents)
    for (const int k : test::k_range_direction_exponents) {
      if (std::abs(m - k) > 1000 || (m != 0 && k != 0)) continue;
      for (const test::UnitTriangleCase& unit : unit_cases) {
        const test::ScaledTriangleCase scaled = test::scaled_case(unit, m, k);
        const HitResult hit =
            implicit::intersect(scaled.ray, scaled.triangle, Interval::in_front());
        if (test::range_badness(unit, scaled, hit) > test::k_range_tolerance)
          (m == 0 ? fails_at_m0 : fails_at_k0) = true;
      }
    }
  const bool direction_only = fails_at_m0 && !fails_at_k0, scene_only = fails_at_k0 && !fails_at_m0;
  test::Failures failures("the same scene at another scale gives the same hit, scaled");
  for (const int m : test::k_range_scene_exponents)
    for (const int k : test::k_range_direction_exponents) {
      if (std::abs(m - k) > 1000) continue;  // t itself would leave double's range
      for (const test::UnitTriangleCase& unit : unit_cases) {
        const test::ScaledTriangleCase scaled = test::scaled_case(unit, m, k);
        const HitResult hit =
            implicit::intersect(scaled.ray, scaled.triangle, Interval::in_front());
        const real badness = test::range_badness(unit, scaled, hit);
        failures.record(badness <= test::k_range_tolerance, badness, [&] {
          std::string out = test::describe_range_case(unit, scaled, m, k, hit);
          const HitResult model = unscaled_model(scaled.ray, scaled.triangle);
          const bool same_as_model =
              model.has_value() == hit.has_value() &&
              (!hit || std::abs(model->t - hit->t) <= k_model_tolerance * std::abs(hit->t));
          if (const int power = test::power_of_two_off(scaled, hit))
            out += "hint: your t is 2^" + std::to_string(power) +
                   " times the right one: a t' solved with a scaled "
                   "direction or scene, not scaled back? See "
                   "docs/04_triangle_implicit.md#the-whole-range-of-double";
          else if (direction_only)
            out +=
                "hint: you fail for directions 2^-1000 short or 2^468 long even at the "
                "unit-sized scene, and never for a direction of unit length: dir.dir under- or "
                "overflows there (0 or inf), and so does the margin's cos angle = |n.dir| / "
                "|dir|. Take it from dir scaled by 2^-e (e = std::ilogb of its largest "
                "component: exact, the same cosine); see "
                "docs/04_triangle_implicit.md#the-whole-range-of-double";
          else if (same_as_model)
            out +=
                "hint: your answer is what the page's method gives unscaled: the cross product "
                "and the edge functions are about |edge|^2 = 2^" +
                std::to_string(2 * m) +
                ", outside double's range (2^-1074 to 2^1024) for tiny or huge triangles. "
                "Scale the edges (and the 2D points and the margin) by 2^-e, 2^e the size of "
                "the edges (std::ilogb, std::ldexp: exact)" +
                (scene_only ? "; if you do, the exponent's sign (they must come out about 1 "
                              "long, not 2^2e), and every one of p, a, b, c by the same 2^-e (one "
                              "left as it is lies 2^e off from the others)"
                            : "") +
                "; see docs/04_triangle_implicit.md#the-whole-range-of-double";
          else if (m != 0 &&
                   test::model_intersect(unit.ray, unit.triangle, Interval::in_front(), Slip::none,
                                         std::ldexp(1.0, m))
                           .has_value() == hit.has_value() &&
                   hit.has_value() != unit.hit)
            out += "hint: your answer is that of a margin 2^" + std::to_string(m) +
                   " times too wide, relative to the points: you scale the 2D points by 2^-e but "
                   "not the margin. It is a distance: scale it by the same 2^-e; see "
                   "docs/04_triangle_implicit.md#the-whole-range-of-double";
          else if (scene_only)
            out += "hint: you fail for scenes 2^" + std::to_string(m) +
                   " times the unit one whatever the direction, and never at scene scale 2^0; "
                   "supporting_plane has its own test: what is left is the 2D part. The edge "
                   "functions are about |edge|^2: scale the 2D points and the margin by the same "
                   "2^-e, 2^e the size of the 2D edges (std::ilogb, std::ldexp), so that they "
                   "come out about 1 long; see "
                   "docs/04_triangle_implicit.md#the-whole-range-of-double";
          else if (test::range_badness(
                       unit, test::scaled_case(unit, 0, 0),
                       implicit::intersect(unit.ray, unit.triangle, Interval::in_front())) >
                   test::k_range_tolerance)
            out +=
                "hint: this case fails at unit size too (scale 2^0): the tests of the regular "
                "cases above say "
                "what is wrong there; see docs/04_triangle_implicit.md#the-exercises";
          else
            out +=
                "hint: at unit size this case passes; something in your computation depends on the "
                "scale "
                "(|dir| too: glm::length of a direction 1e-200 long is 0). See "
                "docs/04_triangle_implicit.md#the-whole-range-of-double";
          return out;
        });
      }
    }
  RT_EXPECT(failures.none(), [&] { return failures.report(); });
}
