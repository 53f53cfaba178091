// Chapter 05: barycentric coordinates and Cramer's rule. Scenarios from the lecture
// (docs/05_triangle_barycentric.md).
//
// Every check that fails says what was asked, what came back, and one hint. The hint comes
// from the chapter's typical mistakes, each written below as a small model of the computation
// (Slip for intersect, WeightSlip for barycentric): the test runs the models on the same input
// as your code, and the first model that gives your answer names your mistake. When none does,
// the hint says which output or property is wrong and which section of the page to read. The
// triangles are tilted on purpose (no axis-aligned plane, no corner at the origin), the rays
// oblique and of other lengths than 1, the weights all different, and back faces are hit too,
// so that no two mistakes give the same answer by coincidence.
#include "05_triangle_barycentric/triangle_barycentric.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <initializer_list>
#include <sstream>
#include <string>
#include <vector>

#include "04_triangle_implicit/triangle_cases.h"
#include "05_triangle_barycentric/moller_trumbore.h"
#include "ch04/triangle_range_cases.h"
#include "ch05/barycentric_models.h"
#include "rt/basis.h"
#include "rt/exact.h"
#include "rt/mesh.h"
#include "support/rt_test.h"

using namespace rt;
using rt::test::num;
using rt::test::str;

namespace {

const auto k_solution = [](const Ray& r, const Triangle& t, const Interval& i) {
  return intersect(r, t, i);
};

// --- Tolerances ----------------------------------------------------------------------------
// A correct answer may order its arithmetic differently from the test's model: then t, the
// point, the normal and the weights differ by a few ulps of their size (about 1e-15 here,
// where every case is unit-sized and no triangle is thin). Relative to the size compared.
constexpr real k_same_tolerance = 1e-12;
// A mistake's model "reproduces" your answer when they agree to this: loose against
// differences in operation order, tight against every other mistake, which on these general
// values differs by 1e-2 or more.
constexpr real k_model_tolerance = 1e-9;

std::string text(const Triangle& t) { return str(t.a) + ", " + str(t.b) + ", " + str(t.c); }
std::string text(const Ray& r) { return str(r.origin) + " + t " + str(r.direction); }
std::string text(const Interval& i) {
  return std::string(i.min_end == End::closed ? "[" : "(") + num(i.min) + ", " + num(i.max) +
         (i.max_end == End::closed ? "]" : ")");
}
std::string text(const HitResult& h) {
  if (!h) return "a miss";
  return "a hit at t = " + num(h->t) + ", point " + str(h->point) + ", normal " + str(h->normal) +
         (h->front_face ? " (front_face)" : " (back face)") + ", weights " + str(h->barycentric);
}
std::string text(const std::optional<vec3>& w) { return w ? str(*w) : std::string("std::nullopt"); }

const std::string k_ex1 =
    "; see docs/05_triangle_barycentric.md#exercise-1-barycentric-coordinates";
const std::string k_areas =
    "; see docs/05_triangle_barycentric.md#barycentric-coordinates-as-ratios-of-signed-areas";
const std::string k_ex2 =
    "; see docs/05_triangle_barycentric.md#exercise-2-the-hit-by-cramers-rule";
const std::string k_expanded =
    "; see docs/05_triangle_barycentric.md#the-determinants-expanded-around-the-rays-origin";
const std::string k_watertight = "; see docs/05_triangle_barycentric.md#watertight-by-construction";

// --- Exercise 2's typical mistakes, as models ------------------------------------------------
// Each is the page's computation at unit size (w_a = d.(b x c), w_b = d.(c x a),
// w_c = d.(a x b) with a = A - o, ..., t = n.(A - o) / n.d, n = (B - A) x (C - A)) with one
// slip in it.
enum class Slip {
  none,
  determinant_sign,  // w_b = d.(a x c): one determinant with its columns swapped
  weights_negated,  // (w_a, w_b, w_c) / -(w_a + w_b + w_c): Cramer's D = -n.d kept on one side only
  weights_swapped,  // (w_b, w_a, w_c) / ...: the weights of a and b in the wrong order
  weights_not_divided,    // (w_a, w_b, w_c) as the weights, not divided by their sum
  no_alpha_check,         // only w_b and w_c compared: beta + gamma <= 1 forgotten
  strict_edges,           // a w of exactly 0 refused: the edges and corners left out
  plain_triple_products,  // glm::dot(d, glm::cross(b, c)) instead of triple_product_adaptive
  absolute_epsilon,       // |w_a + w_b + w_c| > 1e-6 required, as in Moller-Trumbore
  negative_t_accepted,    // only t <= interval.max checked
  t_plain_dot,            // t = glm::dot(n, a) / glm::dot(n, d) instead of rt::dot_adaptive
  back_normal_flipped,    // the normal of a back face turned towards the ray
  front_face_inverted,    // front_face = (n.d > 0)
  t_negated,              // t = n.(o - A) / n.d: the difference the other way round
  t_origin_forgotten,     // t = n.A / n.d: A - o with the origin left out
  normal_not_normalized,  // the normal n = (B - A) x (C - A) itself, not its unit vector
  weights_over_abs_d,     // (w_a, w_b, w_c) / |w_a + w_b + w_c|: negated on front hits
  point_minus,            // the point o - t d
  cross_reversed,         // n = (C - A) x (B - A): the normal and front_face of the other side
  determinant_sign_a,     // w_a = d.(c x b)
  determinant_sign_c,     // w_c = d.(b x a)
};

std::string hint_of(Slip s) {
  switch (s) {
    case Slip::none:
      return "";
    case Slip::determinant_sign:
      return "hint: your answer is what a sign error in one of Cramer's determinants gives: w_b = "
             "d.(a x c) "
             "instead of d.(c x a) turns an inside point outside; the cyclic order is w_a = d.(b x "
             "c), "
             "w_b = d.(c x a), w_c = d.(a x b)" +
             k_expanded;
    case Slip::weights_negated:
      return "hint: your weights are the right ones negated: Cramer's D = -n.d and the numerators "
             "share the "
             "factor -1, which cancels: alpha = w_a / (w_a + w_b + w_c), not w_a / -(w_a + w_b + "
             "w_c)" +
             k_expanded;
    case Slip::weights_swapped:
      return "hint: your weights of a and b are swapped: w_a = d.(b x c) belongs to the corner A "
             "(it is the edge BC "
             "opposite A), w_b = d.(c x a) to B; Hit::barycentric is (alpha, beta, gamma) in the "
             "order a, b, c" +
             k_expanded;
    case Slip::weights_not_divided:
      return "hint: your weights are w_a, w_b, w_c themselves: they are only in the ratio alpha : "
             "beta : gamma; "
             "divide each by their sum, the determinant w_a + w_b + w_c, so that they sum to 1" +
             k_expanded;
    case Slip::no_alpha_check:
      return "hint: your hits go past the edge bc: inside means alpha, beta, gamma >= 0, that is "
             "beta >= 0, "
             "gamma >= 0 AND beta + gamma <= 1; compare all three w's (miss when two have opposite "
             "signs)" +
             k_ex2;
    case Slip::strict_edges:
      return "hint: your test refuses a w of exactly 0 (w > 0 instead of w >= 0): a ray through an "
             "edge or a corner "
             "then misses every triangle there and slips through the mesh; miss only when two w's "
             "have opposite "
             "signs, zeros allowed" +
             k_watertight;
    case Slip::plain_triple_products:
      return "hint: your leaks are those of plain triple products glm::dot(d, glm::cross(b, c)): "
             "at a vertex every "
             "w is rounding noise of either sign; use rt::triple_product_adaptive(d, b, c), whose "
             "sign is always "
             "right" +
             k_watertight;
    case Slip::absolute_epsilon:
      return "hint: your misses are those of an absolute epsilon on the determinant (|w_a + w_b + "
             "w_c| > 1e-6): its "
             "size is |d| times the triangle's size squared; refuse only a determinant of exactly "
             "0 (or not finite)" +
             k_ex2;
    case Slip::negative_t_accepted:
      return "hint: your hit has a t that is not in the interval (a negative t is behind the "
             "origin): accept t only if "
             "interval.contains(t)" +
             k_ex2;
    case Slip::t_plain_dot:
      return "hint: your t is what glm::dot gives for t = n.(A - o) / n.d: far from the corners "
             "n.(A - o) is the "
             "small difference of large products and loses its digits; compute both with "
             "rt::dot_adaptive" +
             k_ex2;
    case Slip::back_normal_flipped:
      return "hint: your normal of a back face points towards the ray: the contract's normal is "
             "the unit normal of "
             "n = (B - A) x (C - A) on both sides; front_face (n.d < 0) says which side was hit" +
             k_ex2;
    case Slip::front_face_inverted:
      return "hint: your front_face is inverted: the ray hits the front when it travels against "
             "the normal, "
             "front_face = (n.d < 0)" +
             k_ex2;
    case Slip::t_negated:
      return "hint: your t is -n.(A - o) / n.d, the right one negated: the difference is A - o "
             "(the corner minus the origin), t = n.(A - o) / n.d, not n.(o - A) / n.d" +
             k_ex2;
    case Slip::t_origin_forgotten:
      return "hint: your t is n.A / n.d: the origin is left out; t = n.(A - o) / n.d, with "
             "a = A - o, the corner relative to the ray's origin" +
             k_ex2;
    case Slip::normal_not_normalized:
      return "hint: your normal is n = (B - A) x (C - A) itself, |n| long: the hit's normal is "
             "its unit vector, rt::unit_vector_of(n)" +
             k_ex2;
    case Slip::weights_over_abs_d:
      return "hint: your weights are negated on front hits only: you divide by |w_a + w_b + w_c|; "
             "the determinant D = w_a + w_b + w_c = n.d is negative for a front hit, and alpha = "
             "w_a / D keeps its sign: divide by D, not |D|" +
             k_expanded;
    case Slip::point_minus:
      return "hint: your point is o - t d: t is right, and the point is o + t d, along the ray's "
             "direction" +
             k_ex2;
    case Slip::determinant_sign_a:
    case Slip::determinant_sign_c: {
      const bool a = s == Slip::determinant_sign_a;
      return std::string("hint: your w_") + (a ? "a" : "c") +
             " has the wrong sign: points inside miss and points beyond the edge " +
             (a ? "bc" : "ab") + " hit. The cyclic order is w_a = d.(b x c), w_b = d.(c x a), " +
             "w_c = d.(a x b); " + (a ? "d.(c x b)" : "d.(b x a)") + " is its negative" +
             k_expanded;
    }
    case Slip::cross_reversed:
      return "hint: your normal and front_face are those of n = (C - A) x (B - A), the other "
             "side: the front is the side from which A, B, C run counter-clockwise, n = "
             "(B - A) x (C - A)" +
             k_ex2;
  }
  return "";
}

// The determinant threshold of Slip::absolute_epsilon, as in Moller-Trumbore: a fixed size
// that refuses small triangles, whose determinant scales as the cube of their size.
constexpr real k_absolute_epsilon_slip = 1e-6;

// Intersect at unit size, as the page writes it, with the slip s.
HitResult model(const Ray& ray, const Triangle& tri, const Interval& interval, Slip s) {
  const vec3& d = ray.direction;
  const vec3 a = tri.a - ray.origin, b = tri.b - ray.origin, c = tri.c - ray.origin;
  const auto triple = [&](const vec3& x, const vec3& y, const vec3& z) {
    return s == Slip::plain_triple_products ? glm::dot(x, glm::cross(y, z))
                                            : triple_product_adaptive(x, y, z);
  };
  const real w_a = s == Slip::determinant_sign_a ? triple(d, c, b) : triple(d, b, c);
  const real w_b = s == Slip::determinant_sign ? triple(d, a, c) : triple(d, c, a);
  const real w_c = s == Slip::determinant_sign_c ? triple(d, b, a) : triple(d, a, b);
  const real determinant = w_a + w_b + w_c;
  bool some_negative = w_a < 0 || w_b < 0 || w_c<0, some_positive = w_a> 0 || w_b > 0 || w_c > 0;
  if (s == Slip::strict_edges) {
    some_negative = w_a <= 0 || w_b <= 0 || w_c <= 0;
    some_positive = w_a >= 0 || w_b >= 0 || w_c >= 0;
  } else if (s == Slip::no_alpha_check) {
    some_negative = w_b < 0 || w_c < 0;
    some_positive = w_b > 0 || w_c > 0;
  }
  if (some_negative && some_positive) return std::nullopt;
  if (!(determinant != 0) || !std::isfinite(determinant)) return std::nullopt;
  if (s == Slip::absolute_epsilon && !(std::abs(determinant) > k_absolute_epsilon_slip))
    return std::nullopt;
  const vec3 n = s == Slip::cross_reversed ? glm::cross(tri.c - tri.a, tri.b - tri.a)
                                           : glm::cross(tri.b - tri.a, tri.c - tri.a);
  const bool plain = s == Slip::t_plain_dot;
  const real approach = plain ? glm::dot(n, d) : dot_adaptive(n, d);
  if (!(approach != 0)) return std::nullopt;
  const vec3& corner = s == Slip::t_origin_forgotten ? tri.a : a;
  const real t = (s == Slip::t_negated ? -1 : 1) *
                 (plain ? glm::dot(n, corner) : dot_adaptive(n, corner)) / approach;
  const bool counts = s == Slip::negative_t_accepted ? t <= interval.max : interval.contains(t);
  if (!counts || !std::isfinite(t)) return std::nullopt;
  vec3 normal = s == Slip::normal_not_normalized ? n : unit_vector_of(n);
  if (s == Slip::back_normal_flipped && approach > 0) normal = -normal;
  const bool front_face = s == Slip::front_face_inverted ? approach > 0 : approach < 0;
  vec3 w(w_a, w_b, w_c);
  if (s == Slip::weights_swapped) w = vec3(w_b, w_a, w_c);
  if (s == Slip::weights_negated) w = -w;
  if (s == Slip::weights_over_abs_d)
    w /= std::abs(determinant);
  else if (s != Slip::weights_not_divided)
    w /= determinant;
  Hit hit{t, s == Slip::point_minus ? ray.origin - t * d : ray.origin + t * d, normal, front_face,
          w};
  if (!is_finite(hit.point) || !is_finite(hit.normal) || !is_finite(hit.barycentric))
    return std::nullopt;
  return hit;
}

// The slips in the order they are tried: the ones that change the answer most plainly first.
const std::initializer_list<Slip> k_slips = {
    Slip::determinant_sign,    Slip::weights_negated,    Slip::weights_swapped,
    Slip::weights_not_divided, Slip::no_alpha_check,     Slip::strict_edges,
    Slip::negative_t_accepted, Slip::absolute_epsilon,   Slip::front_face_inverted,
    Slip::back_normal_flipped, Slip::t_plain_dot,        Slip::plain_triple_products,
    Slip::t_negated,           Slip::t_origin_forgotten, Slip::normal_not_normalized,
    Slip::weights_over_abs_d,  Slip::point_minus,        Slip::cross_reversed,
    Slip::determinant_sign_a,  Slip::determinant_sign_c};

bool same_hit(const HitResult& x, const HitResult& y, real tolerance) {
  if (x.has_value() != y.has_value()) return false;
  if (!x) return true;
  return test::relative_distance(x->t, y->t) <= tolerance &&
         test::relative_distance(x->point, y->point) <= tolerance &&
         test::relative_distance(x->normal, y->normal) <= tolerance &&
         x->front_face == y->front_face &&
         test::relative_distance(x->barycentric, y->barycentric) <= tolerance;
}

// Exercise 2's weights in the page's notation, for the localising hints.
const test::ch05::WeightNotation k_ex2_notation{
    {"alpha", "beta", "gamma"},
    {"alpha = w_a / D with w_a = d.(b x c)", "beta = w_b / D with w_b = d.(c x a)",
     "gamma = w_c / D with w_c = d.(a x b)"},
    "divide w_a, w_b, w_c by their sum D = w_a + w_b + w_c itself, with its sign (D = n.d is "
    "negative for a front hit, and so are the w's: the signs cancel)",
    "divide w_a, w_b, w_c by their sum D = w_a + w_b + w_c, so that the weights sum to 1",
    k_expanded};

// The w's of the page's computation, for saying why a ray hits or misses.
struct Ws {
  real a, b, c, sum;
};
Ws ws_of(const Ray& ray, const Triangle& tri) {
  const vec3& d = ray.direction;
  const vec3 a = tri.a - ray.origin, b = tri.b - ray.origin, c = tri.c - ray.origin;
  const real w_a = triple_product_adaptive(d, b, c), w_b = triple_product_adaptive(d, c, a),
             w_c = triple_product_adaptive(d, a, b);
  return {w_a, w_b, w_c, w_a + w_b + w_c};
}
std::string side_of(const Ws& w) {
  return w.sum < 0 ? "from the front (n.d < 0: w_a, w_b, w_c and their sum D all <= 0)"
                   : "from the back (n.d > 0: w_a, w_b, w_c and their sum D all >= 0)";
}

std::string output_hint(const Ray& ray, const Triangle& tri, const Interval& interval,
                        const HitResult& expected, const HitResult& got);

// Why this ray hits or misses, when your code says the other.
std::string hit_or_miss_hint(const Ray& ray, const Triangle& tri, const Interval& interval,
                             const HitResult& expected) {
  const Ws w = ws_of(ray, tri);
  // Your code on the whole line: a hit there says your inside test is right and your t is not.
  const Interval line_interval = Interval::closed(-k_infinity, k_infinity);
  const HitResult on_line = intersect(ray, tri, line_interval);
  const HitResult right_on_line = model(ray, tri, line_interval, Slip::none);
  if (expected && on_line && right_on_line &&
      test::relative_distance(on_line->t, right_on_line->t) > k_same_tolerance)
    return "hint: with the whole line [-inf, inf] as the interval your code hits this ray, at t "
           "= " +
           num(on_line->t) + " (the right t is " + num(right_on_line->t) +
           "): your inside test is right, your t is not, and falls outside the interval. " +
           output_hint(ray, tri, line_interval, right_on_line, on_line).substr(6);
  if (expected)
    return "hint: this ray hits the triangle " + side_of(w) + ", at t = " + num(expected->t) +
           " in the interval " + text(interval) +
           ": inside means the three w's share a sign (zeros allowed), negative from the front, "
           "positive from the back" +
           k_ex2;
  const bool agree = !((w.a < 0 || w.b < 0 || w.c < 0) && (w.a > 0 || w.b > 0 || w.c > 0));
  if (!agree) {
    // The w's whose sign differs from D's: the edges the ray passes beyond.
    const char* edges[3] = {"bc (w_a = d.(b x c))", "ca (w_b = d.(c x a))", "ab (w_c = d.(a x b))"};
    const real each[3] = {w.a, w.b, w.c};
    std::vector<std::string> beyond;
    for (int i = 0; i < 3; ++i)
      if (each[i] != 0 && (each[i] < 0) != (w.sum < 0)) beyond.push_back(edges[i]);
    return "hint: this ray misses: it passes beyond the edge " + test::ch05::list_of(beyond) +
           ", whose w has the sign opposite to the other w's; your inside test lets it through: "
           "does it compare " +
           (beyond.size() == 1 ? "that w, with that formula" : "those w's, with those formulas") +
           "? Miss when some w < 0 and some w > 0" + k_ex2;
  }
  const HitResult line = model(ray, tri, Interval::closed(-k_infinity, k_infinity), Slip::none);
  if (line)
    return "hint: this ray's line meets the triangle at t = " + num(line->t) +
           (line->t < 0 ? ", behind the origin," : "") + " which is not in the interval " +
           text(interval) + ": a miss; accept t only if interval.contains(t)" + k_ex2;
  return "hint: this ray misses: it is parallel to the plane, or the triangle is degenerate "
         "(D = w_a + w_b + w_c = 0), or something is NaN or infinite" +
         k_ex2;
}

// Which output of `got` differs from `expected`, how, and the hint for it.
std::string output_hint(const Ray& ray, const Triangle& tri, const Interval& interval,
                        const HitResult& expected, const HitResult& got) {
  if (expected.has_value() != got.has_value())
    return hit_or_miss_hint(ray, tri, interval, expected);
  if (!got) return "";
  const std::string which = test::ch05::which_outputs_wrong(*got, *expected, k_same_tolerance);
  // How the wrong output relates to the right one (a sign, a factor, float), when it says.
  const auto with = [&](const std::string& looks, const std::string& property) {
    return "hint: " + which + (looks.empty() ? ": " : ". " + looks + ". ") + property;
  };
  const vec3& d = ray.direction;
  const vec3 n = glm::cross(tri.b - tri.a, tri.c - tri.a);
  const std::vector<test::Quantity> lengths = {{"|d|", glm::length(d)}, {"|n|", glm::length(n)}};
  if (test::relative_distance(got->t, expected->t) > k_same_tolerance) {
    const std::string looks =
        test::ch05::weight_near(got->t * expected->t, 1)
            ? "your t (" + num(got->t) + ") is 1 / t: n.d / n.(A - o), the fraction upside down"
            : test::looks_like(got->t, expected->t, "t", lengths);
    // The point o + t d follows from a wrong t: say so in a few words.
    Hit others = *got;
    others.t = expected->t;
    if (test::relative_distance(got->point, ray.origin + got->t * d) <= k_model_tolerance)
      others.point = expected->point;
    const std::string rest = test::ch05::which_outputs_wrong(others, *expected, k_same_tolerance);
    const std::string wrong_t =
        "your t is wrong" +
        std::string(others.point == expected->point ? ", and the point o + t d with it" : "") +
        (rest.empty() ? " (the rest is right)" : "; " + rest);
    return "hint: " + wrong_t + (looks.empty() ? ": " : ". " + looks + ". ") +
           "t = n.(A - o) / n.d, both dot products by rt::dot_adaptive" + k_ex2;
  }
  if (test::relative_distance(got->point, expected->point) > k_same_tolerance) {
    // Where your point lies relative to the ray: o + s d for some s, or t d without o.
    std::string looks;
    const vec3 from_o = got->point - ray.origin;
    const real s = glm::dot(from_o, d) / glm::dot(d, d);
    const vec3 offset = got->point - (ray.origin + got->t * d);
    const char* corners[3] = {"A", "B", "C"};
    const vec3 corner_of[3] = {tri.a, tri.b, tri.c};
    for (int i = 0; i < 3 && looks.empty(); ++i)
      if (test::relative_distance(offset, corner_of[i] - ray.origin) <= k_model_tolerance)
        looks =
            std::string("your point is ") + corners[i] + " + t d: the ray starts at o, p = o + t d";
    if (!looks.empty())
      ;  // a corner for the origin, said above
    else if (test::relative_distance(got->point, got->t * d) <= k_model_tolerance)
      looks = "your point is t d: the origin o is not added";
    else if (glm::length(from_o - s * d) <= k_model_tolerance * glm::length(from_o))
      looks = "your point is o + s d with s = " + num(s) + ", not t = " + num(got->t) +
              (test::ch05::weight_near(s * glm::length(d), got->t)
                   ? ": s = t / |d|, the point goes along the unit direction d / |d|, while t "
                     "counts lengths of d itself"
                   : "");
    else
      looks = test::looks_like(got->point, expected->point, "point");
    return with(looks, "the point is o + t d, with your t" + k_ex2);
  }
  if (glm::length(got->normal - expected->normal) > k_same_tolerance)
    return with(test::looks_like(got->normal, expected->normal, "normal", lengths),
                "the normal is the unit vector of n = (B - A) x (C - A), on both sides" + k_ex2);
  if (got->front_face != expected->front_face) return with("", "front_face = (n.d < 0)" + k_ex2);
  const std::string relation =
      test::ch05::weights_relation(got->barycentric, expected->barycentric, k_ex2_notation,
                                   {{"|d|", glm::length(d)}, {"|n|", glm::length(n)}});
  if (!relation.empty()) return "hint: " + which + ". " + relation.substr(6);
  return with(
      test::looks_like(got->barycentric, expected->barycentric, "weights (alpha, beta, gamma)"),
      "(alpha, beta, gamma) = (w_a, w_b, w_c) / (w_a + w_b + w_c), in the order a, b, c" +
          k_expanded);
}

// What a wrong hit shows: the mistake whose model reproduces it, else the first wrong output.
std::string hit_hint(const Ray& ray, const Triangle& tri, const Interval& interval,
                     const HitResult& expected, const HitResult& got) {
  // A miss is what many mistakes give: a model that misses here does not say which one.
  for (Slip s : k_slips) {
    const HitResult m = model(ray, tri, interval, s);
    if (m && same_hit(m, got, k_model_tolerance) && !same_hit(m, expected, k_same_tolerance))
      return hint_of(s);
  }
  return output_hint(ray, tri, interval, expected, got);
}

// Scenarios' hits, checked output by output against the right answer: one message for all,
// with the worst case (a hit for a miss before a wrong output) and its hint.
struct HitCase {
  std::string scenario;
  Ray ray;
  Triangle triangle;
  Interval interval;
};
// Which of the hits a code misses, when that set says something: exactly those from one side
// (the w's of a front hit are all negative, of a back hit all positive), or every hit.
std::string missed_hits_hint(const std::vector<HitCase>& cases,
                             const std::vector<HitResult>& expected,
                             const std::vector<HitResult>& got) {
  int front = 0, back = 0, front_missed = 0, back_missed = 0;
  const Interval line = Interval::closed(-k_infinity, k_infinity);
  for (std::size_t i = 0; i < cases.size(); ++i) {
    if (!expected[i]) continue;
    // A missed hit that your code finds on the whole line, at another t: a t problem, which
    // the case's own hint says.
    if (!got[i]) {
      const HitResult on_line = intersect(cases[i].ray, cases[i].triangle, line);
      const HitResult right = model(cases[i].ray, cases[i].triangle, line, Slip::none);
      if (on_line && right && test::relative_distance(on_line->t, right->t) > k_same_tolerance)
        return "";
    }
    (expected[i]->front_face ? front : back) += 1;
    if (!got[i]) (expected[i]->front_face ? front_missed : back_missed) += 1;
  }
  if (front == 0 || back == 0 || front_missed + back_missed == 0) return "";
  const std::string share =
      "inside means the three w's share a sign, either sign (zeros allowed): miss only when some "
      "w < 0 AND some w > 0" +
      k_ex2;
  if (front_missed == front && back_missed == 0)
    return "hint: you miss exactly the hits from the front (n.d < 0, where w_a, w_b, w_c and "
           "their sum D are all negative); every hit from the back (all positive) is right: "
           "your test refuses negative w's, or a negative D? " +
           share;
  if (back_missed == back && front_missed == 0)
    return "hint: you miss exactly the hits from the back (n.d > 0, where w_a, w_b, w_c and "
           "their sum D are all positive); every hit from the front (all negative) is right: "
           "your test refuses positive w's, or a positive D? " +
           share;
  if (front_missed == front && back_missed == back) {
    // Two w's that are each other's negatives share a sign only where both are 0: at the corner
    // between their edges. A ray exactly through that corner (exact here: few bits) hits.
    const Triangle exact{{0.25, -0.5, 1.125}, {2.125, 0.375, 0.25}, {0.875, 1.75, -0.375}};
    const vec3 o(1.5, 2.25, 3.5);
    const vec3 corners[3] = {exact.a, exact.b, exact.c};
    const char* tied[3] = {"w_b = d.(c x a) and w_c = d.(a x b)",
                           "w_c = d.(a x b) and w_a = d.(b x c)",
                           "w_a = d.(b x c) and w_b = d.(c x a)"};
    int hit_corner = -1, corner_hits = 0;
    for (int i = 0; i < 3; ++i)
      if (intersect({o, corners[i] - o}, exact, Interval::in_front())) {
        ++corner_hits;
        hit_corner = i;
      }
    if (corner_hits == 1)
      return std::string("hint: you miss every hit but a ray exactly through corner ") +
             "ABC"[hit_corner] + ", where two w's are 0: " + tied[hit_corner] +
             " share a sign nowhere else, so one of them is the other's negative (its corners in "
             "the wrong order, or the wrong corner): w_a = d.(b x c), w_b = d.(c x a), w_c = "
             "d.(a x b)" +
             k_ex2;
    return "hint: you miss every hit, from the front and from the back, also through the "
           "middle of the triangle: either your inside test refuses w's that share a sign (|| "
           "where && belongs: miss when some w < 0 AND some w > 0), or one w has the wrong "
           "formula (two w's that are negatives of each other never share a sign): w_a = "
           "d.(b x c), w_b = d.(c x a), w_c = d.(a x b)" +
           k_ex2;
  }
  return "";
}

// Moved with the ray so that its origin is 0, a problem keeps its hit (t, the normal, the
// weights; the point moves with it): the w's and t depend only on A - o, B - o, C - o and d. A
// code that is right there and wrong where the ray starts elsewhere uses a corner (or o) by
// itself where its difference belongs. "" when the moved problems do not tell that.
std::string translation_hint(const std::vector<HitCase>& cases,
                             const std::vector<HitResult>& expected,
                             const std::vector<HitResult>& got) {
  int wrong = 0, right_when_moved = 0;
  std::size_t shown = cases.size();
  for (std::size_t i = 0; i < cases.size(); ++i) {
    if (same_hit(got[i], expected[i], k_same_tolerance)) continue;
    ++wrong;
    const HitCase& c = cases[i];
    const vec3 o = c.ray.origin;
    if (!(glm::length(o) > 0)) return "";  // already at 0: moving says nothing
    const Triangle moved{c.triangle.a - o, c.triangle.b - o, c.triangle.c - o};
    const Ray at_zero{vec3(0), c.ray.direction};
    const HitResult there = intersect(at_zero, moved, c.interval);
    if (same_hit(there, model(at_zero, moved, c.interval, Slip::none), k_model_tolerance)) {
      ++right_when_moved;
      if (shown == cases.size()) shown = i;
    }
  }
  if (wrong == 0 || right_when_moved != wrong) return "";
  return "hint: each case you get wrong comes out right when the ray and the triangle move "
         "together so that the ray starts at 0 (o = " +
         str(cases[shown].ray.origin) +
         " here): your w's or t use the corners A, B, C themselves where a = A - o, b = B - o, "
         "c = C - o belong, or o is subtracted in some of them only; w_a = d.(b x c), w_b = "
         "d.(c x a), w_c = d.(a x b) and t = n.(A - o) / n.d" +
         k_expanded;
}

void expect_hits(const std::string& property, const std::vector<HitCase>& cases) {
  std::vector<HitResult> expected, got;
  for (const HitCase& c : cases) {
    expected.push_back(model(c.ray, c.triangle, c.interval, Slip::none));
    got.push_back(intersect(c.ray, c.triangle, c.interval));
  }
  // The mistake whose model gives all of your answers, with at least one hit among them.
  std::string whole;
  for (Slip s : k_slips) {
    bool all = true, wrong = false, hits = false;
    for (std::size_t i = 0; i < cases.size() && all; ++i) {
      const HitResult m = model(cases[i].ray, cases[i].triangle, cases[i].interval, s);
      all = same_hit(m, got[i], k_model_tolerance);
      wrong = wrong || !same_hit(m, expected[i], k_same_tolerance);
      hits = hits || m.has_value();
    }
    if (all && wrong && hits) {
      whole = hint_of(s);
      break;
    }
  }
  // Else, whether the answers depend on where the ray starts; else which hits are missed:
  // those from one side only, or all of them.
  if (whole.empty()) whole = translation_hint(cases, expected, got);
  const std::string missed = whole.empty() ? missed_hits_hint(cases, expected, got) : "";
  test::Failures failures(property);
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const HitCase& c = cases[i];
    const bool missed_hit = expected[i] && !got[i];
    failures.record(same_hit(got[i], expected[i], k_same_tolerance),
                    expected[i].has_value() != got[i].has_value() ? 2 : 1, [&] {
                      return "  " + c.scenario + ": ray " + text(c.ray) + ", triangle " +
                             text(c.triangle) + ", interval " + text(c.interval) + "\n  expected " +
                             text(expected[i]) + "\n  got      " + text(got[i]) + "\n" +
                             (!whole.empty() ? whole
                              : missed_hit && !missed.empty()
                                  ? missed
                                  : hit_hint(c.ray, c.triangle, c.interval, expected[i], got[i]));
                    });
  }
  RT_EXPECT(failures.none(), [&] { return failures.report(); });
}

// --- Exercise 1's typical mistakes, as models ------------------------------------------------
enum class WeightSlip {
  none,
  unsigned_areas,  // |n| |(v - u) x (w - u)|: the lengths of the cross products, no sign
  lengths_signed,  // the same lengths with the sign of n.((v - u) x (w - u)): the height not
                   // dropped
  xy_dropped,  // the weights of the point and the corners with z dropped (projected along z, not n)
  not_divided,               // n.((v - u) x (w - u)) not divided by n.n
  order_swapped,             // (beta, alpha, gamma)
  divided_by_length,         // divided by |n| instead of n.n
  alpha_reversed,            // area(p, c, b): one weight's corners in the other order
  beta_reversed,             // area(a, c, p)
  gamma_reversed,            // area(b, a, p)
  normal_reversed,           // n = (c - a) x (b - a): every signed area negated, n.n not
  first_vector_not_from_u,   // n.(v x (w - u)): the first vector not taken from u
  second_vector_not_from_u,  // n.((v - u) x w): the second vector not taken from u
};

std::string hint_of(WeightSlip s) {
  switch (s) {
    case WeightSlip::none:
      return "";
    case WeightSlip::unsigned_areas:
      return "hint: your weights are those of UNSIGNED areas (the lengths of cross products), "
             "never negative: the "
             "areas must be SIGNED along n = (b - a) x (c - a), each weight n.((v - u) x (w - u)) "
             "/ (n.n)" +
             k_areas;
    case WeightSlip::lengths_signed:
      return "hint: your weights for a point off the plane are those of the lengths |(v - u) x (w "
             "- u)|, which grow "
             "with the point's height: n.((v - u) x (w - u)) / (n.n) drops the height, and gives "
             "the weights of the "
             "point's projection onto the plane" +
             k_areas;
    case WeightSlip::xy_dropped:
      return "hint: your weights are those of the point and the triangle with z dropped, a "
             "projection along z: a "
             "tilted triangle needs the projection along its normal, which n.((v - u) x (w - u)) / "
             "(n.n) does" +
             k_areas;
    case WeightSlip::not_divided:
      return "hint: your weights are the signed areas n.((v - u) x (w - u)) themselves: divide "
             "each by n.n, so "
             "that they are ratios of areas and sum to 1" +
             k_areas;
    case WeightSlip::divided_by_length:
      return "hint: your weights are |n| times too large: each signed area n.((v - u) x (w - u)) "
             "is |n| times an area, so divide by n.n = |n|^2, not by |n|; or n was normalised "
             "before the areas (then n.n = 1, and the areas lose their factor |n| too): n = "
             "(b - a) x (c - a) as it is" +
             k_areas;
    case WeightSlip::first_vector_not_from_u:
    case WeightSlip::second_vector_not_from_u: {
      const bool first = s == WeightSlip::first_vector_not_from_u;
      return std::string("hint: your signed areas take the ") + (first ? "first" : "second") +
             " vector as " + (first ? "v" : "w") + " itself, not " + (first ? "v - u" : "w - u") +
             ": n." + (first ? "(v x (w - u))" : "((v - u) x w)") +
             " changes when the whole scene moves; each area is n.((v - u) x (w - u)), both "
             "vectors from u" +
             k_areas;
    }
    case WeightSlip::alpha_reversed:
    case WeightSlip::beta_reversed:
    case WeightSlip::gamma_reversed: {
      const bool alpha = s == WeightSlip::alpha_reversed, beta = s == WeightSlip::beta_reversed;
      return std::string("hint: your ") +
             (alpha  ? "alpha"
              : beta ? "beta"
                     : "gamma") +
             " has the wrong sign, the other two are right: its area lists the corners the other "
             "way round. Put p in the place of its corner, keeping the order a, b, c: " +
             (alpha  ? "alpha = area(p, b, c)"
              : beta ? "beta = area(a, p, c)"
                     : "gamma = area(a, b, p)") +
             " / area(a, b, c)" + k_areas;
    }
    case WeightSlip::normal_reversed:
      return "hint: your weights are all negated: your n is (c - a) x (b - a), or each signed "
             "area is n.((w - u) x (v - u)) with its two vectors the other way round; with n = "
             "(b - a) x (c - a) the signed areas n.((v - u) x (w - u)) have the sign of the "
             "winding a, b, c" +
             k_areas;
    case WeightSlip::order_swapped:
      return "hint: your alpha and beta are swapped: alpha = area(p, b, c) / area(a, b, c) is the "
             "weight of a, "
             "beta = area(a, p, c) / area(a, b, c) that of b" +
             k_areas;
  }
  return "";
}

std::optional<vec3> weight_model(const vec3& p, const Triangle& t, WeightSlip s) {
  if (s == WeightSlip::xy_dropped) {
    const auto cross2 = [](const vec3& u, const vec3& v) { return u.x * v.y - u.y * v.x; };
    const real area = cross2(t.b - t.a, t.c - t.a);
    if (!(area != 0)) return std::nullopt;
    return vec3(cross2(t.b - p, t.c - p), cross2(p - t.a, t.c - t.a), cross2(t.b - t.a, p - t.a)) /
           area;
  }
  const vec3 n = s == WeightSlip::normal_reversed ? glm::cross(t.c - t.a, t.b - t.a)
                                                  : glm::cross(t.b - t.a, t.c - t.a);
  const real area = glm::dot(n, n);
  if (!(area > 0) || !std::isfinite(area)) return std::nullopt;
  const auto signed_area = [&](const vec3& u, const vec3& v, const vec3& w) {
    const vec3 x = s == WeightSlip::first_vector_not_from_u    ? glm::cross(v, w - u)
                   : s == WeightSlip::second_vector_not_from_u ? glm::cross(v - u, w)
                                                               : glm::cross(v - u, w - u);
    if (s == WeightSlip::unsigned_areas) return glm::length(n) * glm::length(x);
    if (s == WeightSlip::lengths_signed)
      return std::copysign(glm::length(n) * glm::length(x), glm::dot(n, x));
    return glm::dot(n, x);
  };
  const real divisor = s == WeightSlip::not_divided         ? 1
                       : s == WeightSlip::divided_by_length ? glm::length(n)
                                                            : area;
  const real alpha =
                 (s == WeightSlip::alpha_reversed ? -1 : 1) * signed_area(p, t.b, t.c) / divisor,
             beta = (s == WeightSlip::beta_reversed ? -1 : 1) * signed_area(t.a, p, t.c) / divisor,
             gamma =
                 (s == WeightSlip::gamma_reversed ? -1 : 1) * signed_area(t.a, t.b, p) / divisor;
  return s == WeightSlip::order_swapped ? vec3(beta, alpha, gamma) : vec3(alpha, beta, gamma);
}

const std::initializer_list<WeightSlip> k_weight_slips = {WeightSlip::not_divided,
                                                          WeightSlip::order_swapped,
                                                          WeightSlip::lengths_signed,
                                                          WeightSlip::unsigned_areas,
                                                          WeightSlip::xy_dropped,
                                                          WeightSlip::divided_by_length,
                                                          WeightSlip::alpha_reversed,
                                                          WeightSlip::beta_reversed,
                                                          WeightSlip::gamma_reversed,
                                                          WeightSlip::normal_reversed,
                                                          WeightSlip::first_vector_not_from_u,
                                                          WeightSlip::second_vector_not_from_u};

bool same_weights(const std::optional<vec3>& x, const std::optional<vec3>& y, real tolerance) {
  if (x.has_value() != y.has_value()) return false;
  return !x || test::relative_distance(*x, *y) <= tolerance;
}
real weight_badness(const std::optional<vec3>& got, const vec3& expected) {
  return got ? test::relative_distance(*got, expected) : k_infinity;
}

// The mistake whose model gives your weights on every case of a test (and not the right ones on
// all of them), else "": one case alone may fit several (a corner's weights (-1, 0, 0) are both
// "alpha's sign" and "all negated").
struct WeightCase {
  vec3 p;
  Triangle t;
};
std::string whole_weight_hint(const std::vector<WeightCase>& cases) {
  std::vector<std::optional<vec3>> got;
  for (const WeightCase& c : cases) got.push_back(barycentric(c.p, c.t));
  for (WeightSlip s : k_weight_slips) {
    bool all = true, wrong = false;
    for (std::size_t i = 0; i < cases.size() && all; ++i) {
      const std::optional<vec3> m = weight_model(cases[i].p, cases[i].t, s);
      all = same_weights(m, got[i], k_model_tolerance);
      wrong = wrong || !same_weights(m, weight_model(cases[i].p, cases[i].t, WeightSlip::none),
                                     k_same_tolerance);
    }
    if (all && wrong) return hint_of(s);
  }
  return "";
}

// Exercise 1's weights in the page's notation, for the localising hints.
const test::ch05::WeightNotation k_ex1_notation{
    {"alpha", "beta", "gamma"},
    {"alpha = area(p, b, c) / area(a, b, c)", "beta = area(a, p, c) / area(a, b, c)",
     "gamma = area(a, b, p) / area(a, b, c)"},
    "each signed area n.((v - u) x (w - u)) has the other sign: n = (c - a) x (b - a) instead of "
    "(b - a) x (c - a), or the two vectors of each cross product the other way round",
    "the three signed areas are right relative to each other, so the divisor (or the n in "
    "them) is wrong: divide each n.((v - u) x (w - u)) by n.n = |n|^2, with n = (b - a) x (c - a)",
    k_areas};
// A correct code moved by a few units changes its weights by rounding only (1e-15 of the
// triangle's size over its area); a corner used where a difference belongs, by 1e-1 or more.
constexpr real k_translation_tolerance = 1e-6;

// Points with weights w (summing to 1), on the plane of t.
vec3 at_weights(const Triangle& t, const vec3& w) { return w.x * t.a + w.y * t.b + w.z * t.c; }

// What wrong weights show: `whole` when a model explains the whole test, else the mistake whose
// model reproduces them here, else how they relate to the right ones, else `otherwise`.
std::string weight_hint(const vec3& p, const Triangle& t, const std::optional<vec3>& got,
                        const std::string& otherwise, const std::string& whole = "") {
  if (!whole.empty()) return whole;
  const std::optional<vec3> right = weight_model(p, t, WeightSlip::none);
  // A model names the mistake only if it also gives your weights at a general point of the
  // same triangle: at a corner, a slip in one weight looks like a slip in all three.
  const vec3 general = at_weights(t, vec3(0.2, 0.3, 0.5));
  const std::optional<vec3> yours_there = barycentric(general, t);
  for (WeightSlip s : k_weight_slips) {
    const std::optional<vec3> m = weight_model(p, t, s);
    if (same_weights(m, got, k_model_tolerance) && !same_weights(m, right, k_same_tolerance) &&
        same_weights(weight_model(general, t, s), yours_there, k_model_tolerance))
      return hint_of(s);
  }
  if (got && right) {
    // The weights depend only on differences of points: moved together, they stay the same.
    const vec3 shift(1.75, -2.5, 3.25);
    const auto moved = barycentric(p + shift, {t.a + shift, t.b + shift, t.c + shift});
    if (moved && !(test::relative_distance(*moved, *got) <= k_translation_tolerance))
      return "hint: your weights change when the point and the triangle move together by " +
             str(shift) + ": " + str(*got) + " becomes " + str(*moved) +
             ". Weights depend only on differences of points: somewhere a corner or p is used "
             "itself where a difference belongs (b - a and c - a in n, v - u and w - u in each "
             "area n.((v - u) x (w - u)))" +
             k_areas;
    // A general point of the same triangle (weights all different, none 0) tells which
    // weight is wrong and what it is instead, where p itself (a corner, the centroid) may not.
    const vec3 n = glm::cross(t.b - t.a, t.c - t.a);
    const std::vector<test::Quantity> inputs = {{"|n|", glm::length(n)}, {"n.n", glm::dot(n, n)}};
    const vec3 probe_weights(0.2, 0.3, 0.5);
    const vec3 probe = at_weights(t, probe_weights);
    const auto at_probe = barycentric(probe, t);
    if (at_probe && !(test::relative_distance(*at_probe, probe_weights) <= k_same_tolerance)) {
      const std::string relation =
          test::ch05::weights_relation(*at_probe, probe_weights, k_ex1_notation, inputs);
      if (!relation.empty())
        return "hint: at p = 0.2 a + 0.3 b + 0.5 c = " + str(probe) + " your weights are " +
               str(*at_probe) + ". " + relation.substr(6);
    }
    const std::string relation = test::ch05::weights_relation(*got, *right, k_ex1_notation, inputs);
    if (!relation.empty()) return relation;
  }
  if (!got && right) {
    const vec3 n = glm::cross(t.b - t.a, t.c - t.a);
    return "hint: you return std::nullopt, but this triangle is not degenerate: n.n = |n|^2 = " +
           num(glm::dot(n, n)) +
           " > 0 with n = (b - a) x (c - a); std::nullopt only when n.n is 0 (or not finite): "
           "is what you test n.n itself?" +
           k_ex1;
  }
  const std::string looks =
      got && right ? test::looks_like(*got, *right, "weights (alpha, beta, gamma)") : "";
  return looks.empty() ? otherwise : "hint: " + looks + ". " + otherwise.substr(6);
}

std::string describe_weights(const vec3& p, const Triangle& t, const vec3& expected,
                             const std::optional<vec3>& got) {
  return "  point " + str(p) + ", triangle " + text(t) + "\n  expected " + str(expected) +
         "\n  got      " + text(got) + "\n";
}

// A tilted triangle: no side along an axis, no corner at the origin, all sides different.
const Triangle k_tilted{{0.3, -0.2, 1.1}, {2.1, 0.4, 0.2}, {0.9, 1.8, -0.4}};

}  // namespace

// --- Exercise 1 ------------------------------------------------------------------------------

TEST_CASE("the corners have weights (1,0,0), (0,1,0), (0,0,1) and the centroid a third each",
          "[exercise][ch05]") {
  const Triangle t{{1, 2, 3}, {4, 0, 1}, {-2, 5, 2}};
  const std::pair<vec3, vec3> cases[] = {{t.a, {1, 0, 0}},
                                         {t.b, {0, 1, 0}},
                                         {t.c, {0, 0, 1}},
                                         {(t.a + t.b + t.c) / 3.0, vec3(1.0 / 3)}};
  test::Failures failures("a corner has the weight 1 for itself, the centroid a third each");
  std::vector<WeightCase> all;
  for (const auto& each : cases) all.push_back({each.first, t});
  const std::string whole = whole_weight_hint(all);
  for (const auto& each : cases) {
    const vec3& p = each.first;
    const vec3& expected = each.second;
    const auto got = barycentric(p, t);
    const real badness = weight_badness(got, expected);
    failures.record(badness <= k_same_tolerance, badness, [&] {
      return describe_weights(p, t, expected, got) +
             weight_hint(
                 p, t, got,
                 "hint: alpha = area(p, b, c) / area(a, b, c), beta = area(a, p, c) / area(a, b, "
                 "c), "
                 "gamma = area(a, b, p) / area(a, b, c), each area n.((v - u) x (w - u)) / (n.n)" +
                     k_ex1,
                 whole);
    });
  }
  RT_EXPECT(failures.none(), [&] { return failures.report(); });
}

TEST_CASE("weights sum to 1 and rebuild the point, which is their affine combination",
          "[exercise][ch05]") {
  Random rng(0x05ba);
  test::Failures failures(
      "the weights of an affine combination alpha a + beta b + gamma c are (alpha, beta, gamma)");
  // Random corners in [-10, 10]^3 may make a thin triangle: the weights then lose digits
  // relative to 1 in proportion; 1e-9 leaves room for that, far below any mistake.
  constexpr real k_random_tolerance = 1e-9;
  for (int i = 0; i < 1000; ++i) {
    const Triangle t{rng.in_cube(10), rng.in_cube(10), rng.in_cube(10)};
    const vec3 w0{rng.uniform(-1, 2), rng.uniform(-1, 2), 0};
    const vec3 w{w0.x, w0.y, 1 - w0.x - w0.y};  // an affine combination, inside or not
    const vec3 p = at_weights(t, w);
    const auto got = barycentric(p, t);
    const real badness = weight_badness(got, w);
    failures.record(badness <= k_random_tolerance, badness, [&] {
      const std::string sum = got ? "  their sum " + num(got->x + got->y + got->z) + "\n" : "";
      return describe_weights(p, t, w, got) + sum +
             weight_hint(p, t, got,
                         "hint: the weights must sum to 1 and rebuild p = alpha a + beta b + gamma "
                         "c: each is "
                         "n.((v - u) x (w - u)) / (n.n) with n = (b - a) x (c - a)" +
                             k_ex1);
    });
  }
  RT_EXPECT(failures.none(), [&] { return failures.report(); });
}

TEST_CASE("a point outside the triangle gets a negative weight for the corner it is away from",
          "[exercise][ch05]") {
  const Triangle& t = k_tilted;
  // Beyond each edge in turn, and beyond a corner (two negative weights).
  const vec3 cases[] = {{-0.4, 0.7, 0.7}, {0.6, -0.25, 0.65}, {0.2, 0.9, -0.1}, {1.5, -0.2, -0.3}};
  test::Failures failures("a point beyond an edge gets a negative weight");
  std::vector<WeightCase> all;
  for (const vec3& w : cases) all.push_back({at_weights(t, w), t});
  const std::string whole = whole_weight_hint(all);
  for (const vec3& w : cases) {
    const vec3 p = at_weights(t, w);
    const auto got = barycentric(p, t);
    const real badness = weight_badness(got, w);
    failures.record(badness <= k_same_tolerance, badness, [&] {
      return describe_weights(p, t, w, got) +
             weight_hint(p, t, got,
                         "hint: beyond the edge opposite a corner its weight is negative: the "
                         "areas are signed "
                         "along n = (b - a) x (c - a)" +
                             k_areas,
                         whole);
    });
  }
  RT_EXPECT(failures.none(), [&] { return failures.report(); });
}

TEST_CASE("a point off the plane gets the weights of its projection onto it", "[exercise][ch05]") {
  const Triangle& t = k_tilted;
  const vec3 n = glm::normalize(glm::cross(t.b - t.a, t.c - t.a));
  // Projections inside and outside, the points above and below the plane.
  const std::pair<vec3, real> cases[] = {{{0.2, 0.3, 0.5}, 0.7},
                                         {{0.5, 0.35, 0.15}, -1.3},
                                         {{-0.3, 0.6, 0.7}, 0.9},
                                         {{0.45, 0.8, -0.25}, -0.4}};
  test::Failures failures(
      "a point at a height h above the plane has the weights of the point below it");
  for (const auto& each : cases) {
    const vec3& w = each.first;
    const real height = each.second;
    const vec3 p = at_weights(t, w) + height * n;
    const auto got = barycentric(p, t);
    const real badness = weight_badness(got, w);
    failures.record(badness <= k_same_tolerance, badness, [&] {
      return describe_weights(p, t, w, got) + "  (the point is " + num(height) +
             " from the plane)\n" +
             weight_hint(p, t, got,
                         "hint: a point off the plane has the weights of its projection along n: "
                         "n.((v - u) x (w - u)) / (n.n) drops the height" +
                             k_areas);
    });
  }
  RT_EXPECT(failures.none(), [&] { return failures.report(); });
}

TEST_CASE("a degenerate triangle has no barycentric coordinates", "[exercise][ch05]") {
  const std::pair<vec3, Triangle> cases[] = {
      {{0.5, 0.25, -0.75},
       {{0.25, 0.5, 1}, {1.25, 1.25, 0.5}, {2.25, 2, 0}}},      // corners on one tilted line
      {{0, 0, 0}, {{1, 0.5, -2}, {1, 0.5, -2}, {1, 0.5, -2}}},  // one point three times
      {{0.3, 0.1, 0.2},
       {{0.3, -0.2, 1.1}, {2.1, 0.4, 0.2}, {2.1, 0.4, 0.2}}},  // two corners the same
  };
  test::Failures failures("a triangle of zero area has no weights");
  for (const auto& each : cases) {
    const vec3& p = each.first;
    const Triangle& t = each.second;
    const auto got = barycentric(p, t);
    failures.record(!got.has_value(), 1, [&] {
      return "  point " + str(p) + ", triangle " + text(t) +
             " (zero area)\n  expected std::nullopt\n  got      " + text(got) +
             "\nhint: a degenerate triangle has n = (b - a) x (c - a) = 0, so n.n = 0 and no "
             "weight can "
             "be divided by it: return std::nullopt when n.n is 0 (or not finite)" +
             k_ex1;
    });
  }
  RT_EXPECT(failures.none(), [&] { return failures.report(); });
}

// --- Exercise 2: regular cases -----------------------------------------------------------------

TEST_CASE("Cramer's rule finds t, the point, the normal and the weights of a hit",
          "[exercise][ch05]") {
  // An oblique ray of length 1.7 at a tilted triangle's front, through a point with weights
  // (0.2, 0.3, 0.5); and one through the weights (0.55, 0.15, 0.3) from farther away.
  const Triangle& t = k_tilted;
  const vec3 n = glm::normalize(glm::cross(t.b - t.a, t.c - t.a));
  const std::pair<vec3, vec3> cases[] = {{{0.2, 0.3, 0.5}, {0.3, -0.2, 0.1}},
                                         {{0.55, 0.15, 0.3}, {-0.4, 0.1, 0.5}}};
  std::vector<HitCase> hits;
  for (const auto& each : cases) {
    const vec3& w = each.first;
    const vec3& tilt = each.second;
    const vec3 target = at_weights(t, w);
    const vec3 origin = target + 2.5 * n + tilt;
    hits.push_back({"a hit on the front",
                    {origin, 1.7 * glm::normalize(target - origin)},
                    t,
                    Interval::in_front()});
  }
  // A hit on the back (n.d > 0: D = w_a + w_b + w_c changes sign), and the whole line as the
  // interval for a triangle behind the origin (t = -1.3: only a t of the right sign is right).
  const vec3 target = at_weights(t, {0.45, 0.35, 0.2});
  const vec3 below = target - 1.9 * n + vec3(0.25, 0.15, -0.3);
  hits.push_back({"a hit on the back", {below, 0.8 * (target - below)}, t, Interval::in_front()});
  const vec3 behind = target + 2.1 * n + vec3(-0.2, 0.35, 0.1);
  hits.push_back({"the whole line [-inf, inf], the triangle behind the origin",
                  {behind, (behind - target) / 1.3},
                  t,
                  Interval::closed(-k_infinity, k_infinity)});
  // Beside the triangle, beyond each edge in turn: misses, which tell apart the mistakes that
  // make an inside point miss.
  for (const vec3& w : {vec3(-0.2, 0.55, 0.65), vec3(0.6, -0.15, 0.55), vec3(0.45, 0.7, -0.15)}) {
    const vec3 beside = at_weights(t, w);
    const vec3 from = beside + 2.2 * n + vec3(0.3, -0.1, 0.2);
    hits.push_back({"a miss beyond an edge, weights " + str(w),
                    {from, 1.4 * (beside - from)},
                    t,
                    Interval::in_front()});
  }
  expect_hits("t, the point, the normal, front_face and the weights of a hit", hits);
}

TEST_CASE("a triangle behind the ray is missed, one seen from behind shows its back face",
          "[exercise][ch05]") {
  const Triangle& t = k_tilted;
  const vec3 n = glm::normalize(glm::cross(t.b - t.a, t.c - t.a));
  const vec3 target = at_weights(t, {0.35, 0.45, 0.2});
  // From behind the plane (the side n points away from), obliquely: a back face. Its normal is
  // still the unit normal of (B - A) x (C - A), and front_face is false.
  const vec3 behind = target - 1.8 * n + vec3(0.2, 0.3, -0.1);
  // The same ray turned round: the triangle is behind it (t < 0); and one from the front,
  // pointing away.
  const vec3 front = target + 1.2 * n + vec3(-0.1, 0.2, 0.3);
  expect_hits(
      "a back face is hit with the same normal, a triangle behind the ray is missed",
      {{"a hit on the back face", {behind, 0.6 * (target - behind)}, t, Interval::in_front()},
       {"the triangle behind the ray", {behind, -0.6 * (target - behind)}, t, Interval::in_front()},
       {"the triangle behind the ray", {front, front - target}, t, Interval::in_front()}});
}

TEST_CASE("just inside each edge and vertex is a hit, just outside is not, from both sides",
          "[exercise][ch05]") {
  const Triangle& t = k_tilted;
  const vec3 n = glm::normalize(glm::cross(t.b - t.a, t.c - t.a));
  const vec3 centroid = (t.a + t.b + t.c) / 3.0;
  const vec3 corners[3] = {t.a, t.b, t.c};
  const char* names[3] = {"a", "b", "c"};
  test::Failures failures("a point 1e-9 inside an edge or corner is hit, 1e-9 outside is missed");
  for (real side : {1.0, -1.0})
    for (int i = 0; i < 3; ++i) {
      const vec3 edge_middle = (corners[i] + corners[(i + 1) % 3]) / 2.0;
      for (const vec3& target : {corners[i], edge_middle})
        for (real inward : {1.0, -1.0}) {
          const vec3 at = target + inward * 1e-9 * (centroid - target);
          const Ray ray{at + side * 3.0 * n + vec3(0.1, -0.2, 0.05),
                        -side * 3.0 * n - vec3(0.1, -0.2, 0.05)};
          const HitResult got = intersect(ray, t, Interval::in_front());
          const bool ok = got.has_value() == (inward > 0);
          failures.record(ok, 1, [&] {
            const std::string where =
                target == corners[i] ? std::string("the corner ") + names[i]
                                     : std::string("the edge ") + names[i] + names[(i + 1) % 3];
            const HitResult expected = model(ray, t, Interval::in_front(), Slip::none);
            return "  ray " + text(ray) + " (from the " + (side > 0 ? "front" : "back") +
                   "), 1e-9 " + (inward > 0 ? "inside " : "outside ") + where + ", triangle " +
                   text(t) + "\n  expected " + (inward > 0 ? "a hit" : "a miss") + "\n  got      " +
                   text(got) + "\n" + hit_hint(ray, t, Interval::in_front(), expected, got);
          });
        }
    }
  RT_EXPECT(failures.none(), [&] { return failures.report(); });
}

TEST_CASE(
    "a ray aimed exactly at a corner or at the middle of an edge hits, with that point's weights",
    "[exercise][ch05]") {
  // Corners and origins with few bits, so that A - o, B - o, C - o and the edges' middles are
  // exact: a ray aimed at a corner has w = 0 exactly for the two edges through it (weights
  // (1, 0, 0) and so on), one aimed at an edge's middle w = 0 for that edge. The edge belongs
  // to the triangle: both are hits, from either side.
  const Triangle t{{0.25, -0.5, 1.125}, {2.125, 0.375, 0.25}, {0.875, 1.75, -0.375}};
  const vec3 targets[] = {t.a, t.b, t.c, (t.a + t.b) / 2.0, (t.b + t.c) / 2.0, (t.c + t.a) / 2.0};
  const vec3 origins[] = {{1.5, 2.25, 3.5}, {-0.75, -1.25, -2.5}};
  test::Failures failures("a ray exactly through a corner or an edge hits");
  std::vector<HitResult> got_all;
  std::vector<Ray> rays;
  for (const vec3& origin : origins)
    for (const vec3& target : targets) {
      rays.push_back({origin, target - origin});
      got_all.push_back(intersect(rays.back(), t, Interval::in_front()));
    }
  // The mistake is the one whose model gives your answers on every one of these rays.
  std::string hint =
      "hint: a ray exactly through an edge has that edge's w = 0, which is on the triangle: miss "
      "only "
      "when two w's have opposite signs" +
      k_expanded;
  bool modelled = false;
  for (Slip s : k_slips) {
    bool all = true;
    for (std::size_t i = 0; i < rays.size() && all; ++i)
      all = same_hit(model(rays[i], t, Interval::in_front(), s), got_all[i], k_model_tolerance);
    if (all) {
      hint = hint_of(s);
      modelled = true;
      break;
    }
  }
  // Else: right where the ray starts at 0, wrong elsewhere (a corner for its difference)?
  if (!modelled) {
    std::vector<HitCase> cases;
    std::vector<HitResult> right;
    for (const Ray& ray : rays) {
      cases.push_back({"", ray, t, Interval::in_front()});
      right.push_back(model(ray, t, Interval::in_front(), Slip::none));
    }
    const std::string moved = translation_hint(cases, right, got_all);
    if (!moved.empty()) {
      hint = moved;
      modelled = true;
    }
  }
  // Else: do the misses come from one side only (a w of 0 counted with the wrong sign)?
  int front_missed = 0, back_missed = 0, front = 0, back = 0;
  for (std::size_t i = 0; i < rays.size(); ++i) {
    const bool from_front = ws_of(rays[i], t).sum < 0;
    (from_front ? front : back) += 1;
    if (!got_all[i]) (from_front ? front_missed : back_missed) += 1;
  }
  if (!modelled && back_missed > 0 && front_missed == 0 && front > 0)
    hint =
        "hint: only rays from the back miss (n.d > 0, where the other w's are positive); from "
        "the front every one hits: your test counts a w of exactly 0 as negative (w <= 0 where "
        "w < 0 belongs)" +
        k_expanded;
  else if (!modelled && front_missed > 0 && back_missed == 0 && back > 0)
    hint =
        "hint: only rays from the front miss (n.d < 0, where the other w's are negative); from "
        "the back every one hits: your test counts a w of exactly 0 as positive (w >= 0 where "
        "w > 0 belongs)" +
        k_expanded;
  for (std::size_t i = 0; i < rays.size(); ++i) {
    const HitResult expected = model(rays[i], t, Interval::in_front(), Slip::none);
    const bool ok = same_hit(got_all[i], expected, k_same_tolerance);
    failures.record(ok, got_all[i] ? 1 : 2, [&] {
      return "  ray " + text(rays[i]) + ", triangle " + text(t) + "\n  expected " + text(expected) +
             "\n  got      " + text(got_all[i]) + "\n" + hint;
    });
  }
  RT_EXPECT(failures.none(), [&] { return failures.report(); });
}

TEST_CASE("the interval decides whether the hit counts", "[exercise][ch05]") {
  // A triangle in z = -2 (tilted in x and y), an oblique ray from the origin: t = 2 exactly.
  const Triangle t{{-1, -1.5, -2}, {1.25, -1, -2}, {0.25, 1.5, -2}};
  const Ray ray{{0, 0, 0}, {0.125, 0.25, -1}};
  test::Failures failures("the hit at t = 2 counts only when interval.contains(2)");
  const std::vector<Interval> intervals = {Interval::closed(0, 2),
                                           Interval::open(0, 2),
                                           Interval::open(2, 5),
                                           Interval::closed(2, 5),
                                           Interval::open(-5, 0),
                                           Interval::closed(0.5, 1.5),
                                           Interval::closed(2.5, 5),
                                           Interval::open(1.5, 2.5),
                                           Interval::closed(-k_infinity, k_infinity)};
  // Which kinds of interval your code gets wrong: an end at t = 2, open or closed, or t = 2
  // beyond an end, or inside.
  std::vector<std::string> wrong_kinds;
  const auto kind_of = [](const Interval& i) {
    const bool at_min = i.min == 2, at_max = i.max == 2;
    if (at_min || at_max) {
      const bool open = (at_min ? i.min_end : i.max_end) == End::open;
      return std::string(open ? "includes t = 2 at an open end"
                              : "excludes t = 2 at a closed end") +
             (at_min ? " (the min)" : " (the max)");
    }
    if (2 > i.max) return std::string("accepts t = 2 beyond interval.max");
    if (2 < i.min) return std::string("accepts t = 2 below interval.min");
    return std::string("refuses t = 2 inside the interval");
  };
  for (const Interval& i : intervals)
    if (intersect(ray, t, i).has_value() != i.contains(2)) {
      const std::string kind = kind_of(i) + " " + text(i);
      wrong_kinds.push_back(kind);
    }
  const std::string hint = "hint: your code " + test::ch05::list_of(wrong_kinds) +
                           "; every other interval is right. The hit counts only when "
                           "interval.contains(t): an open end excludes t = 2, a closed one "
                           "includes it, and t beyond either end is a miss" +
                           k_ex2;
  for (const Interval& i : intervals) {
    const HitResult got = intersect(ray, t, i);
    const bool expected = i.contains(2);
    failures.record(got.has_value() == expected, 1, [&] {
      return "  ray " + text(ray) + ", triangle " + text(t) + ": the hit is at t = 2, interval " +
             text(i) + "\n  expected " + (expected ? "a hit" : "a miss") + "\n  got      " +
             text(got) + "\n" + hint;
    });
  }
  RT_EXPECT(failures.none(), [&] { return failures.report(); });
}

TEST_CASE(
    "a ray that starts just above a large triangle, far from its corners, finds t to 12 digits",
    "[exercise][ch05]") {
  // Corners 1e6 from the ray's origin, with whole-number coordinates (n exact), a plane 1e-3
  // to 5e-2 from the origin, which has few bits (A - o exact): n.(A - o) is the difference of
  // products of 1e18, and plain doubles keep of it only about 1e-7 relative. rt::dot_adaptive keeps
  // it to the last digit.
  const Triangle t{
      {-1187213, 823417, 311939}, {1453309, -341201, 1102213}, {-207713, -1311677, -901237}};
  const vec3 n = glm::normalize(glm::cross(t.b - t.a, t.c - t.a));
  test::Failures failures("t relative to the double-double reference");
  for (const real height : {1e-3, 7.3e-3, 5.2e-2})
    for (const real side : {1.0, -1.0}) {
      const vec3 on_plane = at_weights(t, {0.31, 0.27, 0.42});
      // On a grid of 2^-24, so that A - o is exact (as the reference's): only n.(A - o) loses
      // digits.
      const vec3 origin = glm::round((on_plane + side * height * n) * 0x1p24) * 0x1p-24;
      const Ray ray{origin, -side * n + vec3(0.21, -0.13, 0.17)};
      const auto exact = reference_triangle_hit(ray, t);
      const HitResult got = intersect(ray, t, Interval::in_front());
      const real expected_t = real(exact->t);
      const real badness = got ? std::abs(got->t - expected_t) / expected_t : k_infinity;
      failures.record(badness <= k_same_tolerance, std::isnan(badness) ? k_infinity : badness, [&] {
        const HitResult expected = model(ray, t, Interval::in_front(), Slip::none);
        return "  ray " + text(ray) + ", triangle " + text(t) +
               "\n  expected t = " + num(expected_t) + "\n  got      " + text(got) +
               "\n  relative error of t: " + num(badness) + "\n" +
               hit_hint(ray, t, Interval::in_front(), expected, got);
      });
    }
  RT_EXPECT(failures.none(), [&] { return failures.report(); });
}

TEST_CASE("Cramer's rule and the implicit method agree on many random rays", "[exercise][ch05]") {
  Random rng(0x05a9);
  int hits = 0;
  test::Failures failures("Cramer's rule and chapter 04's implicit::intersect give the same hit");
  // t to 1e-12 relative; the weights to 1e-9: random triangles may be thin, and the implicit
  // method's weights come from its projection, which loses digits in proportion.
  constexpr real k_weights_tolerance = 1e-9;
  // Lines within this of an edge (in weights) are skipped: there the two methods' roundings
  // and a one-ulp seam margin may decide differently, both rightly.
  constexpr real k_seam_skip = 1e-9;
  for (int i = 0; i < 20000; ++i) {
    const Triangle t{rng.in_cube(5), rng.in_cube(5), rng.in_cube(5)};
    const vec3 origin = rng.in_cube(20);
    const vec3 target = (t.a + t.b + t.c) / 3.0 + rng.in_cube(3);
    const Ray ray{origin, target - origin};
    const HitResult cramer = intersect(ray, t, Interval::in_front());
    const HitResult implicit = implicit::intersect(ray, t, Interval::in_front());
    const auto exact = reference_triangle_hit(ray, t);
    // Where the reference puts the line within 1e-9 of an edge, a one-ulp seam margin may decide.
    if (exact &&
        std::min({real(exact->alpha), real(exact->beta), real(exact->gamma)}) > -k_seam_skip &&
        std::min({real(exact->alpha), real(exact->beta), real(exact->gamma)}) < k_seam_skip)
      continue;
    hits += cramer.has_value();
    real badness = 0;
    if (cramer.has_value() != implicit.has_value())
      badness = k_infinity;
    else if (cramer) {
      if (cramer->front_face != implicit->front_face) badness = k_infinity;
      const real errors[] = {
          std::abs(cramer->t - implicit->t) / std::abs(implicit->t) / k_same_tolerance,
          glm::length(cramer->barycentric - implicit->barycentric) / k_weights_tolerance};
      badness = std::max({badness, errors[0], errors[1]});
      if (std::isnan(badness)) badness = k_infinity;
    }
    failures.record(badness <= 1, badness, [&] {
      const HitResult expected = model(ray, t, Interval::in_front(), Slip::none);
      return "  ray " + text(ray) + ", triangle " + text(t) + "\n  implicit " + text(implicit) +
             "\n  yours    " + text(cramer) + "\n" +
             hit_hint(ray, t, Interval::in_front(), expected, cramer);
    });
  }
  RT_EXPECT(failures.none(), [&] { return failures.report(); });
  // The test's own check of its cases, once the answers agree: one message.
  if (failures.none())
    RT_EXPECT(hits > 2000, [&] {
      return "only " + std::to_string(hits) +
             " of the 20000 random rays hit (at least 2000 should)\n"
             "hint: most of these rays are aimed near the centroid: all three w's have the sign of "
             "their sum" +
             k_ex2;
    });
}

// --- Hard cases ------------------------------------------------------------------------------

namespace {

// Which of the rays leak through the mesh with this intersect.
template <class Intersect>
std::vector<bool> leaks_of(const Mesh& mesh, const std::vector<Ray>& rays,
                           Intersect&& intersect_triangle) {
  std::vector<bool> leaks;
  for (const Ray& ray : rays)
    leaks.push_back(!intersect_mesh(ray, mesh, Interval::in_front(), intersect_triangle));
  return leaks;
}

// The seam mistakes: a model reproduces your leaks when it leaks exactly the same rays.
const std::initializer_list<Slip> k_seam_slips = {Slip::strict_edges, Slip::plain_triple_products,
                                                  Slip::absolute_epsilon};

}  // namespace

TEST_CASE(
    "watertight: rays from inside a closed icosphere aimed at vertices and edges all hit (Cramer)",
    "[exercise][ch05]") {
  test::Failures failures("no ray through an edge or vertex of the closed icosphere slips through");
  std::vector<std::vector<bool>> yours;
  std::vector<std::vector<Ray>> ray_sets;
  std::vector<Mesh> meshes;
  const real offsets[] = {0.0, 1e4, 1e6};
  for (real offset : offsets) {
    const vec3 centre = offset * vec3(1, -1, 1);
    meshes.push_back(icosphere(2, centre, 1));
    ray_sets.push_back(seam_rays(meshes.back(), centre, 4, 0x04ea));
    const int moller_trumbore =
        count_leaks(meshes.back(), ray_sets.back(), intersect_moller_trumbore);
    RT_EXPECT(moller_trumbore > 0, [&] {
      return "the test's own check: Moller-Trumbore should leak at offset " + num(offset) +
             ", or the case is not hard";
    });
    yours.push_back(leaks_of(meshes.back(), ray_sets.back(), k_solution));
  }
  std::string hint =
      "hint: rays through shared edges and vertices slip between the triangles: expand Cramer's "
      "determinants around the ray's origin (a = A - o, ...) so that neighbours share each edge's "
      "w "
      "exactly, accept a w of 0, and use rt::triple_product_adaptive for its sign" +
      k_watertight;
  for (Slip s : k_seam_slips) {
    bool same = true;
    for (std::size_t i = 0; i < meshes.size() && same; ++i)
      same = leaks_of(meshes[i], ray_sets[i],
                      [s](const Ray& r, const Triangle& t, const Interval& in) {
                        return model(r, t, in, s);
                      }) == yours[i];
    if (same) {
      hint = hint_of(s);
      break;
    }
  }
  for (std::size_t i = 0; i < meshes.size(); ++i)
    for (std::size_t j = 0; j < ray_sets[i].size(); ++j)
      failures.record(!yours[i][j], 1, [&] {
        return "  icosphere of radius 1 at offset " + num(offsets[i]) +
               " (320 triangles): the ray " + text(ray_sets[i][j]) + " hits none of them\n" + hint;
      });
  RT_EXPECT(failures.none(), [&] { return failures.report(); });
}

TEST_CASE("degenerate triangles and rays in or parallel to the plane miss, never with NaN (Cramer)",
          "[exercise][ch05]") {
  const real nan = std::nan("");
  const Triangle front_facing{
      {-1, -1, -2}, {1, -1, -2}, {0, 1, -2}};  // in z = -2, front towards +z
  const Triangle& tilted = k_tilted;
  const vec3 along = tilted.b - tilted.a;  // a direction in the tilted plane
  const std::vector<std::pair<Ray, Triangle>> cases = {
      {{{0, 0, 5}, {0, 0, -1}}, {{0, 0, 0}, {0, 0, 0}, {1, 0, 0}}},
      {{{0.5, 0, 5}, {0, 0, -1}}, {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}},
      {{{0.4, 0.3, 2}, {0.1, -0.2, -1}},
       {{0.25, 0.5, 1}, {1.25, 1.25, 0.5}, {2.25, 2, 0}}},              // corners on one line
      {{{-5, 0, -2}, {1, 0.1, 0}}, front_facing},                       // in the plane
      {{{-5, 0, -1}, {1, 0.1, 0}}, front_facing},                       // parallel to it
      {{tilted.a + 0.3 * along - vec3(0.5, 0.5, 0.5), along}, tilted},  // parallel, tilted
      {{{nan, 0, 0}, {0, 0, -1}}, front_facing},
      {{{0, 0, 0}, {0, 0, -k_infinity}}, front_facing},
      {{{0, 0, 0}, {0, 0, -1}}, {{-1, -1, -2}, {1, -1, nan}, {0, 1, -2}}},
  };
  const Interval everything = Interval::closed(-k_infinity, k_infinity);
  test::Failures failures(
      "a degenerate triangle, a ray in or parallel to the plane, NaN or infinity is a miss");
  for (const auto& each : cases) {
    const Ray& ray = each.first;
    const Triangle& triangle = each.second;
    const HitResult got = intersect(ray, triangle, everything);
    failures.record(!got.has_value(), 1, [&] {
      return "  ray " + text(ray) + ", triangle " + text(triangle) + ", interval " +
             text(everything) + "\n  expected a miss\n  got      " + text(got) +
             "\nhint: a determinant w_a + w_b + w_c of 0 means parallel or degenerate: no hit; NaN "
             "and infinity "
             "too: accept only a finite, non-zero determinant and a finite t" +
             k_ex2;
    });
  }
  RT_EXPECT(failures.none(), [&] { return failures.report(); });
}

TEST_CASE("tiny and huge triangles are hit where they should be: no absolute epsilon",
          "[exercise][ch05]") {
  int moller_trumbore_wrong = 0;
  std::vector<TriangleProbe> probes;
  std::vector<real> sizes, offsets;
  for (auto [size, offset] : {std::pair{1e-4, 0.0},
                              {1e-8, 0.0},
                              {1e-12, 0.0},
                              {1e6, 0.0},
                              {1e-4, 1e3},
                              {1e-8, 1e3},
                              {1e6, 1e3}})
    for (const TriangleProbe& p : scaled_triangle_probes(size, offset, 300, 0x0571)) {
      probes.push_back(p);
      sizes.push_back(size);
      offsets.push_back(offset);
      moller_trumbore_wrong +=
          intersect_moller_trumbore(p.ray, p.triangle, Interval::in_front()).has_value() !=
          p.inside;
    }
  std::vector<bool> yours;
  for (const TriangleProbe& p : probes)
    yours.push_back(intersect(p.ray, p.triangle, Interval::in_front()).has_value());
  // The mistake is the one whose model hits and misses exactly where you do, on every probe.
  std::string hint =
      "hint: a triangle's size must not decide whether it is hit: refuse only a determinant "
      "w_a + w_b + w_c of exactly 0, and compare the w's signs, never their sizes" +
      k_ex2;
  for (Slip s : k_slips) {
    bool all = true;
    for (std::size_t i = 0; i < probes.size() && all; ++i)
      all =
          model(probes[i].ray, probes[i].triangle, Interval::in_front(), s).has_value() == yours[i];
    if (all) {
      hint = hint_of(s);
      break;
    }
  }
  test::Failures failures("rays aimed inside tiny and huge triangles hit, rays aimed outside miss");
  for (std::size_t i = 0; i < probes.size(); ++i) {
    const TriangleProbe& p = probes[i];
    // The smallest triangles first: they show an epsilon most plainly.
    failures.record(yours[i] == p.inside, 1 / sizes[i], [&] {
      return "  a triangle of size " + num(sizes[i]) + " at distance " + num(offsets[i]) +
             ": ray " + text(p.ray) + ", triangle " + text(p.triangle) + "\n  expected " +
             (p.inside ? "a hit" : "a miss") + "\n  got      " +
             text(intersect(p.ray, p.triangle, Interval::in_front())) + "\n" + hint;
    });
  }
  RT_EXPECT(failures.none(), [&] { return failures.report(); });
  RT_EXPECT(moller_trumbore_wrong > 100,
            [&] {  // the paper's EPSILON = 1e-6 misses every small triangle
              return "the test's own check: Moller-Trumbore should get more than 100 wrong, got " +
                     std::to_string(moller_trumbore_wrong);
            });
}

TEST_CASE("seams made elsewhere: a box's flat diagonals and a quad's diagonal let no ray through",
          "[exercise][ch05]") {
  // Coplanar neighbours (no angle at the seam), rays from inside the box and from outside at
  // grazing angles, the box near the origin and far from it.
  Random rng(0x05b0);
  const std::string hint =
      "hint: rays through the diagonal of a flat quad slip between its two triangles: expand the "
      "w's around the ray's origin (a = A - o, ...), accept a w of 0, and use "
      "rt::triple_product_adaptive" +
      k_watertight;
  const auto implicit_intersect = [](const Ray& r, const Triangle& t, const Interval& i) {
    return implicit::intersect(r, t, i);
  };
  test::Failures failures("no ray through a seam of the box or of the quad slips through");
  for (real offset : {0.0, 1e5}) {
    const vec3 lo = offset * vec3(1, 1, -1), hi = lo + vec3(2, 3, 1.5);
    const Mesh mesh = box(lo, hi);
    const vec3 centre = (lo + hi) / 2.0;
    std::vector<Ray> rays = seam_rays(mesh, centre, 50, 0x05b1);
    const int leaks = count_leaks(mesh, rays, k_solution);
    failures.record(leaks == 0, leaks, [&] {
      return "  a box from " + str(lo) + " to " + str(hi) + ": " + std::to_string(leaks) + " of " +
             std::to_string(rays.size()) +
             " rays from inside, aimed at its edges and corners, hit nothing\n" + hint;
    });
    RT_EXPECT(count_leaks(mesh, rays, implicit_intersect) == 0, [&] {
      return "a box from " + str(lo) + " to " + str(hi) +
             ": chapter 04's implicit::intersect leaks";
    });
  }
  const Mesh q = quad({-1, -1, 0}, {2, 0, 0}, {0, 2, 0});
  int leaks = 0;
  Ray first_leak{};
  for (int i = 0; i < 2000; ++i) {
    const real s = rng.uniform(0, 1);
    const vec3 on_diagonal = (1 - s) * q.vertices[0] + s * q.vertices[2];
    const vec3 from = on_diagonal + vec3(rng.uniform(-5, 5), rng.uniform(-5, 5),
                                         std::pow(10.0, rng.uniform(-6, 1)));
    const Ray ray{from, on_diagonal - from};
    if (!intersect_mesh(ray, q, Interval::in_front(), k_solution) && leaks++ == 0) first_leak = ray;
  }
  failures.record(leaks == 0, leaks, [&] {
    return "  " + std::to_string(leaks) +
           " of 2000 rays aimed at the diagonal of a flat quad (two triangles) hit neither, "
           "the first: " +
           text(first_leak) + "\n" + hint;
  });
  RT_EXPECT(failures.none(), [&] { return failures.report(); });
}

// --- The whole range of double ---------------------------------------------------------------
// The contract allows triangles of any size below k_max_coordinate and directions of any
// length. The same scenes as at unit size, scaled by powers of two (exactly), must give the
// same answers scaled: t by 2^(m - k) for the scene scaled by 2^m and the direction by 2^k.
// (The scenes are chapter 04's: tests/ch04/triangle_range_cases.h.)

namespace {

// Cramer's rule as the page writes it, in plain double without scaling: the model of the
// mistake this test looks for. w = d.(b x c) is about |d| |b| |c| and n.(A - o) about
// |edge|^2 |A - o|: 1e-400 is 0 and 1e400 infinite.
HitResult unscaled_model(const Ray& ray, const Triangle& t) {
  const vec3& d = ray.direction;
  const vec3 a = t.a - ray.origin, b = t.b - ray.origin, c = t.c - ray.origin;
  const real w_a = triple_product_adaptive(d, b, c), w_b = triple_product_adaptive(d, c, a),
             w_c = triple_product_adaptive(d, a, b);
  if ((w_a < 0 || w_b < 0 || w_c < 0) && (w_a > 0 || w_b > 0 || w_c > 0)) return std::nullopt;
  const real determinant = w_a + w_b + w_c;
  if (!(determinant != 0) || !std::isfinite(determinant)) return std::nullopt;
  const vec3 n = glm::cross(t.b - t.a, t.c - t.a);
  const real approach = dot_adaptive(n, d);
  const real t_hit = dot_adaptive(n, a) / approach;
  if (!(t_hit > 0) || !std::isfinite(t_hit)) return std::nullopt;
  return Hit{t_hit, ray.origin + t_hit * d, unit_vector_of(n), approach < 0,
             vec3(w_a, w_b, w_c) / determinant};
}

// The badness shown for a wrong hit is capped here, below the infinity that puts a t off by a
// power of two first, and above any error of t that is a finite number.
constexpr real k_shown_badness_cap = 1e300;

}  // namespace

TEST_CASE(
    "a triangle 1e144 large or 1e-271 small, along a direction up to 1e141 long or 1e-301 short, "
    "is hit as at unit size (Cramer)",
    "[exercise][ch05]") {
  const std::vector<test::UnitTriangleCase> unit_cases = test::unit_triangle_cases(0x05a11, 120);
  test::Failures failures("the same scene at another scale gives the same hit, scaled");
  for (const int m : test::k_range_scene_exponents)
    for (const int k : test::k_range_direction_exponents) {
      if (std::abs(m - k) > 1000) continue;  // t itself would leave double's range
      for (const test::UnitTriangleCase& unit : unit_cases) {
        const test::ScaledTriangleCase scaled = test::scaled_case(unit, m, k);
        const HitResult hit = intersect(scaled.ray, scaled.triangle, Interval::in_front());
        const real badness = test::range_badness(unit, scaled, hit);
        // A t off by a power of two says most: such a case is the one shown (where the scales
        // differ a lot, so that the power tells t' 2^(k - m) from t' alone).
        const int power = test::power_of_two_off(scaled, hit);
        const real shown = power != 0 && std::abs(m - k) > 32
                               ? k_infinity
                               : std::min(badness, k_shown_badness_cap);
        failures.record(badness <= test::k_range_tolerance, shown, [&] {
          std::string out = test::describe_range_case(unit, scaled, m, k, hit);
          const HitResult model = unscaled_model(scaled.ray, scaled.triangle);
          const bool same_as_model =
              model.has_value() == hit.has_value() &&
              (!hit || std::abs(model->t - hit->t) <= k_model_tolerance * std::abs(hit->t));
          // Your own exponents are about the test's m and k (within a few): t' alone is
          // 2^(k - m) times t, and t' 2^(k - m) is 2^(2 (k - m)) times t.
          constexpr int k_exponent_slack = 8;
          const bool weights_wrong =
              hit && unit.hit &&
              !(glm::length(hit->barycentric - unit.weights) <= test::k_range_tolerance);
          // What each slip of the scaling makes of t, as a power of two: the one within the
          // slack of the power your t is off by, when only one is.
          const struct {
            int power;
            const char* what;
          } scale_slips[] = {
              {k - m, "the scaled problem's t' gives, not scaled back: t = t' 2^(m - k)"},
              {-k,
               "a d left unscaled gives: t' = n'.a' / n'.d' with d' = d 2^-k, the k of "
               "t = t' 2^(m - k)"},
              {m,
               "corners minus o left unscaled give: t' = n'.a' / n'.d' with a' = (A - o) "
               "2^-m, the m of t = t' 2^(m - k)"},
              {2 * k, "t' scaled back by 2^(m + k) gives: t = t' 2^(m - k)"},
              {-2 * m, "t' scaled back by 2^(-m - k) gives: t = t' 2^(m - k)"},
          };
          std::string slip_named;
          int near = 0;
          for (const auto& slip : scale_slips)
            if (power != 0 && std::abs(power - slip.power) <= k_exponent_slack &&
                std::abs(power - 2 * (k - m)) > k_exponent_slack) {
              ++near;
              slip_named = slip.what;
            }
          // All three weights one power of two times the right ones: the w's are right
          // relative to each other, their divisor is scaled differently.
          int weights_power = 0;
          if (weights_wrong) {
            int largest = 0;
            for (int i = 1; i < 3; ++i)
              if (std::abs(unit.weights[i]) > std::abs(unit.weights[largest])) largest = i;
            const real e = std::log2(hit->barycentric[largest] / unit.weights[largest]);
            bool common = std::isfinite(e) &&
                          std::abs(e - std::round(e)) <= test::k_range_tolerance &&
                          std::abs(e) >= 1;
            for (int i = 0; i < 3 && common; ++i)
              common = test::relative_distance(hit->barycentric[i],
                                               std::ldexp(unit.weights[i], int(std::round(e)))) <=
                       test::k_range_tolerance;
            if (common) weights_power = int(std::round(e));
          }
          if (weights_power != 0)
            out += "hint: your weights are all 2^" + std::to_string(weights_power) +
                   " times the right ones at this scale: w_a, w_b, w_c are right relative to each "
                   "other, and what you divide them by is scaled by another power of two. Divide "
                   "by their own sum D = w_a + w_b + w_c (scaled like them, by 2^-(k + 2m)), not "
                   "by n'.d' (n' from edges scaled by 2^-j); see "
                   "docs/05_triangle_barycentric.md#the-whole-range-of-double";
          else if (weights_wrong && (power != 0 || !same_as_model))
            out +=
                "hint: your weights are wrong at this scale" +
                (power != 0
                     ? ", and your t is 2^" + std::to_string(power) + " times the right one"
                     : std::string(", your t ") +
                           (test::relative_distance(hit->t, scaled.t) <= test::k_range_tolerance
                                ? "is right"
                                : "too is wrong")) +
                ": the w's are not all the unscaled ones times one power of two. Scale A - o, "
                "B - o and C - o by one 2^-m (from the largest of the three) and d by 2^-k: "
                "every w is then w' 2^(k + 2m), w / D does not change, and "
                "t = t' 2^(m - k); see docs/05_triangle_barycentric.md#the-whole-range-of-double";
          else if (power != 0 && near == 1)
            out += "hint: your t is 2^" + std::to_string(power) +
                   " times the right one (the scene scaled by 2^" + std::to_string(m) +
                   ", d by 2^" + std::to_string(k) + "), what " + slip_named +
                   "; see "
                   "docs/05_triangle_barycentric.md#the-whole-range-of-double";
          else if (power != 0 && std::abs(power - 2 * (k - m)) <= k_exponent_slack)
            out += "hint: your t is 2^" + std::to_string(power) +
                   " = 2^(2 (k - m)) times the "
                   "right one: the scaled problem's t' scaled back the wrong way, by 2^(k - m). "
                   "With d' = d 2^-k and A - o, B - o, C - o scaled by 2^-m, t = t' 2^(m - k); "
                   "see docs/05_triangle_barycentric.md#the-whole-range-of-double";
          else if (power != 0)
            out += "hint: your t is 2^" + std::to_string(power) +
                   " times the right one (the scene scaled by 2^" + std::to_string(m) +
                   ", d by 2^" + std::to_string(k) +
                   "): your t' mixes quantities scaled by different powers of two, or is "
                   "scaled back by the wrong one. t' = n'.a' / n'.d' with the same n' (from the "
                   "edges scaled by 2^-j) in both, a' = (A - o) 2^-m, d' = d 2^-k, and "
                   "t = t' 2^(m - k); see "
                   "docs/05_triangle_barycentric.md#the-whole-range-of-double";
          else if (same_as_model)
            out +=
                "hint: your answer is what the page's formulas give unscaled: w = d.(b x c) is "
                "about |d| |b| |c| = "
                "2^" +
                std::to_string(k + 2 * m) + " and n.(A - o) about 2^" + std::to_string(3 * m) +
                ", beyond double's range (2^-1074 to 2^1024). Scale d, the corners minus o and the "
                "edges by "
                "powers of two (std::ilogb, std::ldexp: exact, and the signs stay antisymmetric), "
                "then "
                "t = t' 2^(m - k); see docs/05_triangle_barycentric.md#the-whole-range-of-double";
          else {
            // At 2^+-150 (d at unit size) the page's formulas unscaled are still right (w about
            // 2^+-300, n.(A - o) about 2^+-450) while a code that scales beyond 2^+-100 scales.
            constexpr int k_moderate_exponent = 150;
            std::string moderate;
            for (const int e : {k_moderate_exponent, -k_moderate_exponent}) {
              const test::ScaledTriangleCase there = test::scaled_case(unit, e, 0);
              const HitResult at = intersect(there.ray, there.triangle, Interval::in_front());
              if (!(test::range_badness(unit, there, at) <= test::k_range_tolerance) &&
                  moderate.empty())
                moderate =
                    "hint: your scaling itself is wrong: with the scene at 2^" + std::to_string(e) +
                    " and d at unit size the page's formulas unscaled are still right "
                    "(w about 2^" +
                    std::to_string(2 * e) + "), and yours give " +
                    (at ? "t = " + num(at->t) + " (the right t is " + num(there.t) + "), weights " +
                              str(at->barycentric) + " (right: " + str(unit.weights) + ")"
                        : std::string("a miss")) +
                    ". Scale d by 2^-k and A - o, B - o, C - o by one 2^-m (k, m = "
                    "std::ilogb of their sizes: large vectors get smaller), the edges by "
                    "2^-j for n, and t = t' 2^(m - k); see "
                    "docs/05_triangle_barycentric.md#the-whole-range-of-double";
            }
            out += !moderate.empty()
                       ? moderate
                       : "hint: at unit size this case passes; something in your computation "
                         "depends on the scale. See "
                         "docs/05_triangle_barycentric.md#the-whole-range-of-double";
          }
          return out;
        });
      }
    }
  RT_EXPECT(failures.none(), [&] { return failures.report(); });
}

TEST_CASE(
    "barycentric coordinates in a triangle 1e144 large or 1e-271 small are those at unit size",
    "[exercise][ch05]") {
  const std::vector<test::UnitTriangleCase> unit_cases = test::unit_triangle_cases(0x05b11, 60);
  // A log2 of a weight ratio is a whole exponent when it is within this of one: its rounding
  // is some 1e-16, a ratio that is not a power of two is off by far more.
  constexpr real k_whole_exponent = 1e-6;
  test::Failures failures("the same point and triangle at another scale have the same weights");
  for (const int m : test::k_range_scene_exponents)
    for (const test::UnitTriangleCase& unit : unit_cases) {
      // The ray's point at its reference t (on the plane up to rounding), and one off the plane.
      const vec3 on_plane = unit.ray.origin + unit.t * unit.ray.direction;
      for (const vec3& point : {on_plane, on_plane + 0.5 * unit.normal}) {
        const vec3 expected = unit.weights;
        const vec3 p = scale_by_power_of_two(point, m);
        const Triangle& u = unit.triangle;
        const Triangle t{scale_by_power_of_two(u.a, m), scale_by_power_of_two(u.b, m),
                         scale_by_power_of_two(u.c, m)};
        const auto got = barycentric(p, t);
        const real badness = got ? glm::length(*got - expected) : k_infinity;
        failures.record(
            badness <= test::k_range_tolerance, std::isnan(badness) ? k_infinity : badness, [&] {
              std::ostringstream out;
              out << "  scene scaled by 2^" << m << ": point " << str(p) << ", triangle "
                  << str(t.a) << ", " << str(t.b) << ", " << str(t.c) << "\n  expected "
                  << str(expected) << "\n  got      "
                  << (got ? str(*got) : std::string("std::nullopt")) << "\n";
              // Each weight an exact power of two times the right one: the
              // scaled areas are right, their scale-back exponent is not.
              std::string powers;
              bool all_powers = got.has_value(), some_off = false;
              for (int i = 0; i < 3 && all_powers; ++i) {
                if (expected[i] == 0) continue;
                const real e = std::log2(std::abs((*got)[i] / expected[i]));
                all_powers = std::isfinite(e) && std::abs(e - std::round(e)) < k_whole_exponent &&
                             ((*got)[i] < 0) == (expected[i] < 0);
                some_off = some_off || (all_powers && std::round(e) != 0);
                powers += (powers.empty() ? "2^" : ", 2^") +
                          std::to_string(int(std::round(all_powers ? e : 0)));
              }
              if (all_powers && some_off) {
                out << "hint: your weights are exact powers of two times the right "
                       "ones ("
                    << powers
                    << "): the scaled areas are right, the exponent they are scaled "
                       "back by is not: weight = [n'.(x' x y') / n'.n'] 2^(f + g - "
                       "2e), with 2^f, 2^g the sizes of v - u and w - u and 2^e that "
                       "of the edges (n' from edges scaled by 2^-e is 2^-2e times "
                       "n); see docs/05_triangle_barycentric.md#the-whole-range-of-"
                       "double";
                return out.str();
              }
              // A std::nullopt where n.n = 2^4m is a normal double: not an
              // underflow, a threshold.
              if (!got && std::abs(4 * m) < 1000) {
                out << "hint: you return std::nullopt for a triangle 2^" << m
                    << " large, whose n.n (about 2^" << 4 * m
                    << ") is still a normal double (2^-1022 to 2^1024): it is not "
                       "degenerate; refuse only n.n = 0 (or not finite), never a "
                       "small n.n (an epsilon refuses small triangles); see "
                       "docs/05_triangle_barycentric.md#exercise-1-barycentric-"
                       "coordinates";
                return out.str();
              }
              // At 2^+-150 the page's formulas unscaled are still right (n.n about 2^+-600 is
              // a normal double) while a code that scales beyond 2^+-100 already scales: wrong
              // weights there come from the scaling itself.
              constexpr int k_moderate_exponent = 150;
              for (const int e : {k_moderate_exponent, -k_moderate_exponent}) {
                const Triangle moderate{scale_by_power_of_two(u.a, e),
                                        scale_by_power_of_two(u.b, e),
                                        scale_by_power_of_two(u.c, e)};
                const auto there = barycentric(scale_by_power_of_two(point, e), moderate);
                if (there && glm::length(*there - expected) <= test::k_range_tolerance) continue;
                const std::string relation =
                    there ? test::ch05::weights_relation(*there, expected, k_ex1_notation) : "";
                out << "hint: your scaling itself is wrong: at 2^" << e
                    << " the page's formulas unscaled still give the right weights (n.n is "
                       "about 2^"
                    << 4 * e << ", a normal double), yours are "
                    << (there ? str(*there) : std::string("std::nullopt"))
                    << (relation.empty()
                            ? ""
                            : " (" + relation.substr(6, relation.find(':', 6) - 6) + ")")
                    << ". Scale each vector x by 2^-f with 2^f its size (f = std::ilogb of "
                       "its largest |component|: a large x gets smaller), the edges by the same "
                       "2^-e, and the weight back by 2^(f + g - 2e); see "
                       "docs/05_triangle_barycentric.md#the-whole-range-of-double";
                return out.str();
              }
              out << "hint: n.n is about |edge|^4 = 2^" << 4 * m
                  << ", beyond double's range (2^-1074 to 2^1024) for "
                  << "edges beyond about 1e77 or below 1e-81: scale the edges and each "
                     "pair of vectors of a signed area "
                  << "by powers of two (exact), and the weights back by the difference "
                     "of the exponents; see "
                  << "docs/05_triangle_barycentric.md#the-whole-range-of-double";
              return out.str();
            });
      }
    }
  RT_EXPECT(failures.none(), [&] { return failures.report(); });
}

TEST_CASE(
    "watertight at every scale: an icosphere 1e-271 small or 1e135 large, along short and long "
    "directions",
    "[exercise][ch05]") {
  test::Failures failures("no seam ray leaks through the icosphere at any scale");
  for (const int e : {-900, 450}) {
    const real radius = std::ldexp(1.0, e);
    const Mesh mesh = icosphere(2, {0, 0, 0}, radius);
    for (const int k : {-300 - e, 0}) {  // directions about 2^-300 / radius and about 1 long
      std::vector<Ray> rays = seam_rays(mesh, {0, 0, 0}, 4, 0x04ea);
      for (Ray& ray : rays) ray.direction = scale_by_power_of_two(ray.direction, k);
      const int leaks = count_leaks(mesh, rays, k_solution);
      failures.record(leaks == 0, leaks, [&] {
        return "  icosphere of radius 2^" + std::to_string(e) + ", directions scaled by 2^" +
               std::to_string(k) + ": " + std::to_string(leaks) + " of " +
               std::to_string(rays.size()) +
               " rays leak\n"
               "hint: scale each triangle's corners minus o and d by powers of two only (exact): "
               "then every w is the "
               "unscaled one times 2^-(k + 2m), with the same sign, and neighbours still agree; "
               "see "
               "docs/05_triangle_barycentric.md#the-whole-range-of-double";
      });
    }
  }
  RT_EXPECT(failures.none(), [&] { return failures.report(); });
}
