// Chapter 09: the ray-box slab test. Regular cases first, then the hard cases, then seeded
// random rays against the double-double reference. A failing test prints one message: how
// many cases fail, the worst one in full precision, and one hint from the models of the
// typical mistakes (box_models.h).
#include "09_acceleration/box.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "09_acceleration/box_variants.h"
#include "ch09/box_models.h"
#include "support/rt_test.h"

using namespace rt;
using namespace rt::ch09_test;
using rt::test::Failures;

namespace {

// The tests' bound on how far outward an end may lie: the contract's slack, plus the roundings
// of computing it (two of the enlargement itself).
constexpr real k_outer_slack = k_box_slack_allowed + 2 * k_epsilon;

// A general box: not a cube, not at the origin.
const Box k_box{{-1.25, 0.5, -3}, {0.75, 1.75, -1.5}};

// Fixed general scenes with hits from every side, misses beside and behind, a ray in a face's
// plane and a flat box crossed from its plane: a model names a mistake only if it also agrees
// with your code on all of them.
const std::vector<Case>& probes() {
  static const std::vector<Case> cases = {
      {{{2, 3, 1}, {-0.45, -0.31, -0.72}}, k_box},
      {{{-3, -1, -5}, {0.62, 0.41, 0.53}}, k_box},
      {{{2, 3, 1}, {-0.2, 0.31, -0.72}}, k_box},
      {{{2, 3, 1}, {0.45, 0.31, 0.72}}, k_box},
      {{{0.75, 1, 1}, {0, 0, -1}}, k_box},
      {{{0, 1, -2}, {0.3, 0, 0.2}}, {{-1, 1, -3}, {1, 1, -1}}},
      {{{-0.5, 1.75, 2}, {0.1, -0.0, -1}}, k_box},
      {{{0.25, 1, -2.2}, {0.1, 0.2, 0.9}}, k_box, Interval::closed(-k_infinity, k_infinity)},
      // Into the box through its corner lo, at t = 2 on all three axes at once.
      {{{-3.25, -0.5, -4.5}, {1, 0.5, 0.75}}, k_box},
      // A finite interval.max inside the span: clipping decides t_exit.
      {{{2, 3, 1}, {-0.45, -0.31, -0.72}}, k_box, Interval::closed(0, 4.5)},
      // From inside the x and z slabs, leaving through y first: y's exit is the span's end,
      // not the last axis's.
      {{{-0.25, 0, -2.25}, {0.1, 1, 0.05}}, k_box},
      // Parallel to the y slab, below it and above it: misses.
      {{{0, 0, 1}, {0, 0, -1}}, k_box},
      {{{0, 2, 1}, {0, 0, -1}}, k_box},
      // An origin with equal coordinates, towards the box's centre: a hit that an o_i read from
      // another axis gets right.
      {{{-2, -2, -2}, {1.75, 3.125, -0.25}}, k_box},
      // A box behind the origin, asked for with every t: a hit at t < 0.
      {{{2, 3, 1}, {0.45, 0.31, 0.72}}, k_box, Interval::closed(-k_infinity, k_infinity)},
      // Along x only, through a box flat in x: the one slab gives t_enter == t_exit = 3.125.
      {{{-2, 1, -2}, {0.8, 0, 0}},
       {{0.5, 0.5, -3}, {0.5, 1.75, -1.5}},
       Interval::closed(-k_infinity, k_infinity)},
  };
  return cases;
}

struct Expected {
  std::optional<ReferenceSpan> exact, outer;
};

Expected expected(const Case& c) {
  return {reference_box_span(c.ray, c.box, c.interval),
          reference_box_span(c.ray, c.box, c.interval, k_outer_slack)};
}

std::string case_text(const Case& c) {
  return "  ray o = " + str(c.ray.origin) + "\n      dir = " + str(c.ray.direction) +
         "\n  box lo = " + str(c.box.lo) + ", hi = " + str(c.box.hi) + "\n  interval " +
         interval_text(c.interval);
}

std::string reference_text(const std::optional<ReferenceSpan>& r) {
  return r ? "the span [" + num(real(r->t_enter)) + ", " + num(real(r->t_exit)) + "]" : "a miss";
}

// What is wrong with got, in words (empty when nothing): the contract's properties in order.
std::string fault(const Expected& e, const std::optional<BoxSpan>& got) {
  using dd = double_double;
  if (got && (std::isnan(got->t_enter) || std::isnan(got->t_exit))) return "a span with a NaN end";
  if (e.exact && !got) return "a miss, but the ray touches the box within the interval";
  if (e.exact && !(dd(got->t_enter) <= e.exact->t_enter))
    return "a span that leaves out part of where the ray is inside the box: your t_enter is " +
           num(real(dd(got->t_enter) - e.exact->t_enter)) + " above the exact one";
  if (e.exact && !(dd(got->t_exit) >= e.exact->t_exit))
    return "a span that leaves out part of where the ray is inside the box: your t_exit is " +
           num(real(e.exact->t_exit - dd(got->t_exit))) + " below the exact one";
  if (got && !e.outer) return "a hit, but the ray passes the box farther than the allowed slack";
  if (got && !(dd(got->t_enter) >= e.outer->t_enter && dd(got->t_exit) <= e.outer->t_exit))
    return "a span reaching beyond the box (or the interval) by more than the allowed slack";
  return "";
}

// One case of a set: records it, and on failure describes it with its hint.
void check(Failures& failures, const Case& c, const std::string& otherwise) {
  const std::optional<BoxSpan> got = intersect(c.ray, c.box, c.interval);
  const Expected e = expected(c);
  const std::string what = fault(e, got);
  failures.record(what.empty(), 1, [&] {
    return case_text(c) + "\n  expected " + reference_text(e.exact) +
           " (each end may move outward by up to " + num(k_box_slack_allowed) +
           " |t|)\n  got      " + span_text(got) + ": " + what + "\n" +
           diagnose_case(c, got, probes(), otherwise);
  });
}

void expect_none(const Failures& failures) {
  RT_EXPECT(failures.none(), [&] { return failures.report(); });
}

// How far your ends move outward, relative to |t|: the median over the ends the interval does
// not clip of (naive end - your t_enter) / |naive end| (and your t_exit - naive end for the
// exit), the naive end being the page's steps in double without the enlargement. A median, so
// that the last-bit differences of another order of operations do not move it.
std::optional<real> median_slack(const std::vector<Case>& cases) {
  std::vector<real> shares;
  for (const Case& c : cases) {
    const std::optional<BoxSpan> got = intersect(c.ray, c.box, c.interval);
    const std::optional<BoxSpan> naive = intersect_naive(c.ray, c.box, c.interval);
    if (!got || !naive || !std::isfinite(got->t_enter) || !std::isfinite(got->t_exit)) continue;
    if (naive->t_enter > c.interval.min && naive->t_enter != 0 && std::isfinite(naive->t_enter))
      shares.push_back((naive->t_enter - got->t_enter) / std::abs(naive->t_enter));
    if (naive->t_exit < c.interval.max && naive->t_exit != 0 && std::isfinite(naive->t_exit))
      shares.push_back((got->t_exit - naive->t_exit) / std::abs(naive->t_exit));
  }
  if (shares.empty()) return std::nullopt;
  std::nth_element(shares.begin(), shares.begin() + std::ptrdiff_t(shares.size() / 2),
                   shares.end());
  return shares[shares.size() / 2];
}

// A slack that moves the ends outward, but by less than the contract's 2 gamma(3) |t| (with
// room for the median's rounding): named by its size. Empty for any other slack.
constexpr real k_slack_below_share = 0.75;
std::string small_slack_hint(const std::optional<real>& slack) {
  if (!slack || !(*slack > 0) || !(*slack < k_slack_below_share * k_model_slack)) return "";
  constexpr real u = k_epsilon / 2;  // the unit roundoff
  const auto gamma_of = [](int n) { return n * u / (1 - n * u); };
  // Within a sixth of a candidate: the candidates below are at least a third apart.
  const auto about = [&](real x) { return std::abs(*slack - x) <= x / 6; };
  const std::string which =
      about(gamma_of(3)) ? ": gamma(3), the factor 2 of 2 gamma(3) left out"
      : about(k_epsilon) ? ": one k_epsilon (or gamma(2)), the bound of two roundings, not of three"
      : about(gamma_of(1)) ? ": gamma(1) = eps / 2, the bound of one rounding, not of three"
                           : "";
  return "hint: your ends move outward by about " + num(*slack) +
         " |t| (the median over the "
         "ends the interval does not clip)" +
         which +
         ". Each end is three roundings from its "
         "exact value: move it by at least 2 gamma(3) |t| = " +
         num(k_model_slack) + " |t|; see " + k_sec_fix;
}

}  // namespace

// --- Regular cases -----------------------------------------------------------------------------

TEST_CASE("an oblique ray enters the box through one face and leaves through another",
          "[exercise][ch09]") {
  // Directions with components of both signs, not unit length, from every side of the box.
  Failures failures("the span [t_enter, t_exit] of an oblique ray through a box");
  const std::string why =
      "hint: per axis t = (lo_i - o_i) / d_i and (hi_i - o_i) / d_i; t_enter is "
      "the largest entry, t_exit the smallest exit; see " +
      k_sec_slab;
  check(failures, {{{2, 3, 1}, {-0.45, -0.31, -0.72}}, k_box}, why);
  check(failures, {{{-3, -1, -5}, {0.62, 0.41, 0.53}}, k_box}, why);
  check(failures, {{{1.5, 0, -6}, {-0.2, 0.25, 0.9}}, k_box}, why);
  check(failures, {{{-2.5, 4, -1}, {1.1, -1.3, -0.55}}, k_box}, why);
  check(failures, {{{0.5, -2, 2}, {-0.3, 1.5, -2.1}}, k_box}, why);
  expect_none(failures);
}

TEST_CASE("a ray that passes beside the box misses it", "[exercise][ch09]") {
  // Each ray crosses every slab, but leaves one before it enters another.
  Failures failures("a ray whose slab spans do not overlap is a miss");
  const std::string why =
      "hint: the ray is inside the box only while it is inside all three slabs "
      "at once: a miss when max of the entries > min of the exits; see " +
      k_sec_slab;
  check(failures, {{{2, 3, 1}, {-0.2, 0.31, -0.72}}, k_box}, why);
  check(failures, {{{-3, -1, -5}, {0.1, 0.6, 0.53}}, k_box}, why);
  check(failures, {{{2.5, 1, -2}, {-0.5, 0.9, 0.1}}, k_box}, why);
  expect_none(failures);
}

TEST_CASE("a box behind the ray is missed, and a span is clipped to the interval",
          "[exercise][ch09]") {
  Failures failures("the span clipped to [interval.min, interval.max], a miss when empty");
  const std::string why =
      "hint: the span is [max(t_enter, interval.min), min(t_exit, interval.max)], "
      "a miss when that is empty; see " +
      k_sec_exercise;
  check(failures, {{{2, 3, 1}, {0.45, 0.31, 0.72}}, k_box}, why);  // behind
  for (const Interval& interval :
       {Interval::closed(0, 4), Interval::closed(2.5, 3), Interval::open(0, 2),
        Interval::closed(4.5, 9), Interval::closed(-5, -1)})
    check(failures, {{{2, 3, 1}, {-0.45, -0.31, -0.72}}, k_box, interval}, why);
  // Behind the origin, asked for with an interval below 0: negative t on both ends.
  check(failures, {{{2, 3, 1}, {0.45, 0.31, 0.72}}, k_box, Interval::closed(-10, 0)}, why);
  expect_none(failures);
}

TEST_CASE("an origin inside the box: the span starts at the interval's start", "[exercise][ch09]") {
  Failures failures("from inside, t_enter < 0 < t_exit, clipped to the interval");
  const std::string why =
      "hint: from inside the box t_enter < 0 < t_exit; clipped to (0, inf) the "
      "span starts at 0; see " +
      k_sec_exercise;
  const vec3 inside{0.25, 1, -2.2};
  for (const vec3& dir : {vec3(0.1, 0.2, 0.9), vec3(-0.7, 0.3, -0.2), vec3(0.4, -1.1, 0.05)}) {
    check(failures, {{inside, dir}, k_box}, why);
    check(failures, {{inside, dir}, k_box, Interval::closed(-k_infinity, k_infinity)}, why);
  }
  expect_none(failures);
}

// --- Hard cases --------------------------------------------------------------------------------

TEST_CASE("direction components of +0 and -0: parallel to a slab, inside it or not",
          "[exercise][ch09]") {
  // 1 / +0 = +inf and 1 / -0 = -inf: parallel to the slab of that axis, the ray is inside it
  // for every t or for none.
  Failures failures("a ray parallel to a slab: inside it (a hit if the others agree) or a miss");
  const std::string why =
      "hint: with d_i = +0 or -0 the ray is inside slab i for every t if lo_i <= "
      "o_i <= hi_i, else never; see " +
      k_sec_zero;
  for (const real zero : {0.0, -0.0}) {
    check(failures, {{{0.1, 1.2, 2}, {-0.2, zero, -1}}, k_box}, why);   // inside the y slab
    check(failures, {{{0.1, 2.5, 2}, {-0.2, zero, -1}}, k_box}, why);   // above it: a miss
    check(failures, {{{-3, 1.1, -2}, {1, zero, zero}}, k_box}, why);    // along x
    check(failures, {{{-3, 1.1, -0.5}, {1, zero, zero}}, k_box}, why);  // beside: a miss
    check(failures, {{{0.3, 1.0, -2}, {zero, zero, zero}}, k_box, Interval::closed(0, 7)}, why);
    check(failures, {{{0.3, 1.0, 2}, {zero, zero, zero}}, k_box, Interval::closed(0, 7)}, why);
  }
  expect_none(failures);
}

TEST_CASE("a ray inside a face's plane touches the box (there 0 * inf is NaN)",
          "[exercise][ch09]") {
  // The origin on a slab's plane and d_i = 0: (lo_i - o_i) * (1 / d_i) = 0 * inf = NaN.
  Failures failures("a ray lying in the plane of a face touches the closed box");
  const std::string why =
      "hint: the box is closed: a ray in a face's plane (d_i = 0, o_i = lo_i or "
      "hi_i) is inside that slab for every t; see " +
      k_sec_zero;
  for (const real zero : {0.0, -0.0}) {
    check(failures, {{{0.1, 0.5, 2}, {-0.2, zero, -1}}, k_box}, why);   // the bottom face y = lo
    check(failures, {{{0.1, 1.75, 2}, {-0.2, zero, -1}}, k_box}, why);  // the top face y = hi
    check(failures, {{{-1.25, 1, 2}, {zero, 0.1, -1}}, k_box}, why);    // x = lo
    check(failures, {{{0.75, 1, 2}, {zero, -0.1, -1}}, k_box}, why);    // x = hi
    check(failures, {{{0, 1, -1.5}, {1, 0.3, zero}}, k_box}, why);      // z = hi
  }
  expect_none(failures);
}

TEST_CASE("a ray grazing along an edge or through a corner touches the box", "[exercise][ch09]") {
  Failures failures("a ray that touches only an edge or a corner is a hit");
  const std::string why =
      "hint: a ray that only touches an edge has t_enter == t_exit: a hit (the "
      "span is empty only when t_enter > t_exit); see " +
      k_sec_exercise;
  for (const real zero : {0.0, -0.0}) {
    check(failures, {{{-3, 0.5, -1.5}, {1, zero, zero}}, k_box}, why);   // along an edge
    check(failures, {{{0.75, 1.75, 3}, {zero, zero, -2}}, k_box}, why);  // along another
  }
  // Across an edge at one point, with exact numbers: the ray through (0.75, 1.75, z) leaving x
  // as it enters y.
  check(failures, {{{1.75, 0.75, -2}, {-1, 1, 0}}, k_box}, why);
  check(failures, {{{2.75, 3.75, -0.5}, {-2, -2, -1}}, k_box},
        why);  // the corner (0.75, 1.75, -1.5)
  // From an origin at a corner, leaving the box: the span is the single point t = 0.
  check(failures, {{{0.75, 1.75, -1.5}, {1, 0.5, 0.25}}, k_box, Interval::closed(0, k_infinity)},
        why);
  expect_none(failures);
}

TEST_CASE("a box of zero thickness (a flat triangle's box) is hit, also from its plane",
          "[exercise][ch09]") {
  // lo_y == hi_y: the slab is a plane, entered and left at the same t.
  const Box flat{{-1, 1, -3}, {1.5, 1, -1}};
  Failures failures("a flat box is crossed at one t (t_enter == t_exit before the slack)");
  const std::string why =
      "hint: crossing a flat box gives t_enter == t_exit: a hit; the span is empty "
      "only when t_enter > t_exit; see " +
      k_sec_exercise;
  check(failures, {{{0, 3, 0}, {0.1, -1, -0.9}}, flat}, why);
  check(failures, {{{0.5, -2, -4}, {-0.1, 1.5, 0.6}}, flat}, why);
  // From an origin in its plane, crossing it: t = 0 exactly, the span [0, 0].
  check(failures, {{{0.2, 1, -2}, {0.3, 0.8, 0.2}}, flat, Interval::closed(0, 5)}, why);
  check(failures, {{{0.2, 1, -2}, {0.3, -0.8, 0.2}}, flat, Interval::closed(0, k_infinity)}, why);
  // Along its plane (d_y = 0, o_y = 1).
  check(failures, {{{0, 1, 2}, {0.3, 0, -1}}, flat}, why);
  expect_none(failures);
}

TEST_CASE("huge coordinates (1e150): boxes far away and far apart are hit and missed rightly",
          "[exercise][ch09]") {
  Failures failures("coordinates up to 1e150");
  const std::string why =
      "hint: nothing here overflows: b - o and (b - o) / d stay below 1e300; see " + k_sec_exercise;
  const Box far{{1e150, -2e149, 3e149}, {1.5e150, 1e149, 6e149}};
  check(failures, {{{0, 0, 0}, {1.2, -0.02, 0.4}}, far}, why);
  check(failures, {{{0, 0, 0}, {1.2, 0.3, 0.4}}, far}, why);
  check(failures, {{{-1e150, 1e150, -1e150}, {2.2, -0.95, 1.6}}, far}, why);
  const Box small{{1e8, 1e8, 1e8}, {1e8 + 1, 1e8 + 0.5, 1e8 + 2}};
  check(failures, {{{0, 0, 0}, {1, 1, 1.00000000001}}, small}, why);
  check(failures, {{{0, 0, 0}, {1, 1.00000001, 1}}, small}, why);
  expect_none(failures);
}

TEST_CASE("NaN input is a miss, never a span with a NaN end", "[exercise][ch09]") {
  const real nan = std::nan(""), inf = k_infinity;
  const Ray ray{{2, 3, 1}, {-0.45, -0.31, -0.72}};  // it hits k_box
  const std::vector<Case> cases = {
      {{{nan, 3, 1}, ray.direction}, k_box},
      {{ray.origin, {-0.45, nan, -0.72}}, k_box},
      {{ray.origin, {nan, nan, nan}}, k_box},
      {{{inf, 3, 1}, ray.direction}, k_box},
      {{ray.origin, {-inf, -0.31, -0.72}}, k_box},
      {ray, {{-1.25, nan, -3}, {0.75, 1.75, -1.5}}},
      {ray, {{-1.25, 0.5, -3}, {0.75, 1.75, nan}}},
      {ray, {{-inf, 0.5, -3}, {0.75, 1.75, -1.5}}},
      {ray, k_box, Interval{nan, 10, End::open, End::open}},
      {ray, k_box, Interval{0, nan, End::open, End::open}},
      {ray, {{0.75, 0.5, -3}, {-1.25, 1.75, -1.5}}},  // lo > hi on x: no point at all
  };
  Failures failures("NaN or infinite input, or lo > hi: a miss");
  // Which input of the case is degenerate, in the contract's words.
  const auto degenerate = [](const Case& c) -> std::string {
    if (!is_finite(c.ray.origin)) return "a NaN or infinite origin o";
    if (!is_finite(c.ray.direction)) return "a NaN or infinite direction d";
    if (!is_finite(c.box.lo) || !is_finite(c.box.hi)) return "a NaN or infinite box corner";
    if (std::isnan(c.interval.min) || std::isnan(c.interval.max))
      return "a NaN end of the interval";
    return "a box with lo > hi";
  };
  for (const Case& c : cases) {
    const std::optional<BoxSpan> got = intersect(c.ray, c.box, c.interval);
    failures.record(!got, 1, [&] {
      const std::string which = degenerate(c);
      return case_text(c) + "\n  expected a miss\n  got      " + span_text(got) + "\n" +
             (which == "a box with lo > hi"
                  ? "hint: a box with lo > hi on some axis holds no point: test !(lo_i <= hi_i) "
                    "first and return a miss; see " +
                        k_sec_exercise
                  : "hint: NaN or infinite input must be a miss, and you return a span for " +
                        which +
                        ": test the origin, the direction and the box for finite components "
                        "(and the interval for NaN) first; max and min with a NaN can silently "
                        "drop it; see " +
                        k_sec_exercise);
    });
  }
  expect_none(failures);
}

TEST_CASE("a box inverted by a single ulp on one axis holds no point: a miss", "[exercise][ch09]") {
  // lo > hi by the smallest step a double has: the slab arithmetic alone would still find a
  // span of rounding width there, so the test must look at lo <= hi itself.
  const Ray ray{{2, 3, 1}, {-0.45, -0.31, -0.72}};
  Failures failures("a box with lo > hi on one axis, by one ulp: a miss");
  for (int axis = 0; axis < 3; ++axis) {
    Box box{{-1.25, 0.5, -3}, {0.75, 1.75, -1.5}};
    box.lo[axis] = std::nextafter(box.hi[axis], k_infinity);
    const Case c{ray, box};
    const std::optional<BoxSpan> got = intersect(c.ray, c.box, c.interval);
    failures.record(!got, 1, [&] {
      return case_text(c) + "\n  expected a miss\n  got      " + span_text(got) +
             "\n  hint: lo > hi on one axis (here by one ulp) is a box with no point in it: test "
             "!(lo <= hi) on every axis first and return a miss, before any slab arithmetic; see " +
             k_sec_exercise;
    });
  }
  expect_none(failures);
}

TEST_CASE("a tiny direction component (1e-200) is not parallel: the ray crosses the slab far out",
          "[exercise][ch09]") {
  // The origin lies just outside the x-slab and the ray creeps towards it: it enters at
  // t = 1e10 and stays inside until t = 1e200. A test that calls |d_x| < some epsilon
  // "parallel" calls this a miss; 1 / d_x is finite (1e200), so the slab test just works.
  const Box box{{0, -1, -1}, {1, 1, 1}};
  const Case c{{{-1e-190, 0.25, -0.5}, {1e-200, 0, 0}}, box};
  const std::optional<BoxSpan> got = intersect(c.ray, c.box, c.interval);
  const bool ok = got && got->t_enter <= 1e10 * (1 + k_box_slack_allowed) &&
                  got->t_enter >= 1e10 * (1 - k_box_slack_allowed) && got->t_exit >= 1e200;
  RT_EXPECT(ok, [&] {
    return case_text(c) +
           "\n  expected the span [1e10, 1e200] (the ray enters the x-slab at t = 1e-190 / "
           "1e-200)\n  got      " +
           span_text(got) +
           "\n  hint: only d_i == 0 (+0 or -0) is parallel to slab i; a small d_i is an ordinary "
           "direction with a large 1 / d_i, and an epsilon there turns real hits into misses; "
           "see " +
           k_sec_exercise;
  });
}

// --- Seeded random rays against the reference ------------------------------------------------

TEST_CASE(
    "rays aimed at a box's edges are never missed when they touch it (the test is conservative)",
    "[exercise][ch09]") {
  int naive_missed = 0, touching = 0;
  Failures failures("a ray that touches the box (by the double-double reference) is a hit");
  std::vector<Case> cases;
  std::uint64_t seed = 0x09a0;
  for (const real offset : {1.0, 1e4, 1e8, 1e12}) {
    const vec3 centre = offset * vec3(0.6, -0.48, 0.64);
    const Box box{centre - vec3(0.5, 0.35, 0.45), centre + vec3(0.5, 0.35, 0.45)};
    for (const Ray& ray : rays_at_box_edges(box, {0, 0, 0}, 0.01, 3000, seed++))
      cases.push_back({ray, box});
  }
  // The same rays turned around, the box behind their origins, asked for with t <= 0: the
  // enlargement must move negative ends outward too.
  for (const real offset : {1.0, 1e4, 1e8}) {
    const vec3 centre = offset * vec3(-0.36, 0.8, 0.48);
    const Box box{centre - vec3(0.3, 0.55, 0.4), centre + vec3(0.3, 0.55, 0.4)};
    for (const Ray& aimed : rays_at_box_edges(box, {0, 0, 0}, 0.01, 3000, seed++))
      cases.push_back({{aimed.origin, -aimed.direction}, box, Interval::closed(-k_infinity, 0)});
  }
  const std::string small = small_slack_hint(median_slack(cases));
  const std::string why = !small.empty() ? small
                                         : "hint: a ray that touches the box must be a hit; move "
                                           "each end outward by a bound on its rounding error "
                                           "before comparing; see " +
                                               k_sec_fix;
  for (const Case& c : cases) {
    const bool touches = reference_box_span(c.ray, c.box, c.interval).has_value();
    touching += touches;
    naive_missed += touches && !intersect_naive(c.ray, c.box, c.interval);
    check(failures, c, why);
  }
  // The set is hard only if the naive slab test misses some of it.
  constexpr int k_naive_misses_at_least = 100;
  RT_EXPECT(naive_missed >= k_naive_misses_at_least, [&] {
    return "the grazing set is not hard: the naive slab test misses only " +
           std::to_string(naive_missed) + " of " + std::to_string(touching) + " touching rays";
  });
  expect_none(failures);
}

TEST_CASE("random rays at every scale: the span is the exact one, enlarged by at most the slack",
          "[exercise][ch09]") {
  Random rng(0x09b1);
  Failures failures("20000 random rays and boxes, 1e-3 to 1e8 in size and distance");
  const std::string why =
      "hint: the span must contain every t where the ray is in the box, and reach "
      "at most the allowed slack beyond; see " +
      k_sec_exercise;
  for (int i = 0; i < 20000; ++i) {
    const real scale = std::pow(10.0, rng.uniform(-3, 8));
    const vec3 centre = rng.in_cube(scale);
    const vec3 half = vec3(rng.uniform(0, 1), rng.uniform(0, 1), rng.uniform(0, 1)) * scale;
    const Box box{centre - half, centre + half};
    const Ray ray{rng.in_cube(3 * scale), rng.unit_vector() * std::pow(10.0, rng.uniform(-2, 2))};
    const real reach = 4 * scale / glm::length(ray.direction);
    const Interval interval =
        i % 3 == 0   ? Interval::in_front()
        : i % 3 == 1 ? Interval::closed(-k_infinity, k_infinity)
                     : Interval::closed(rng.uniform(-reach, reach), rng.uniform(0, reach));
    check(failures, {ray, box, interval}, why);
  }
  expect_none(failures);
}

TEST_CASE("the naive slab test misses grazing rays that touch the box", "[ch09]") {
  // The reason for the enlargement, on one seeded set (the page's measurement in small).
  const vec3 centre = 1e8 * vec3(0.6, -0.48, 0.64);
  const Box box{centre - vec3(0.5, 0.35, 0.45), centre + vec3(0.5, 0.35, 0.45)};
  int missed = 0;
  for (const Ray& ray : rays_at_box_edges(box, {0, 0, 0}, 0.01, 2000, 0x09c0))
    missed += reference_box_span(ray, box, Interval::in_front()).has_value() &&
              !intersect_naive(ray, box, Interval::in_front());
  RT_EXPECT(missed > 0,
            [&] { return "the naive slab test missed none of 2000 grazing rays at 1e8"; });
}

// Last, so that it is the first failure only when every other test passes: a slack between
// gamma(3) and 2 gamma(3) misses almost no ray, yet it is below the bound the contract asks.
TEST_CASE("each end moves outward by 2 gamma(3) |t|, the bound on its three roundings",
          "[exercise][ch09]") {
  Random rng(0x09d2);
  std::vector<Case> cases;
  for (int i = 0; i < 4000; ++i) {
    const real scale = std::pow(10.0, rng.uniform(-3, 8));
    const vec3 centre = rng.in_cube(scale);
    const vec3 half = vec3(rng.uniform(0, 1), rng.uniform(0, 1), rng.uniform(0, 1)) * scale;
    cases.push_back({{rng.in_cube(3 * scale), rng.unit_vector()},
                     {centre - half, centre + half},
                     Interval::closed(-k_infinity, k_infinity)});
  }
  const std::optional<real> slack = median_slack(cases);
  RT_EXPECT(!slack || !(*slack < k_slack_below_share * k_model_slack), [&] {
    const std::string named = small_slack_hint(slack);
    return "the median outward move of an end, over the hits of 4000 random rays and boxes, is " +
           num(*slack) + " |t|; the contract asks at least 2 gamma(3) |t| = " + num(k_model_slack) +
           " |t|\n" +
           (named.empty() ? "hint: move t_enter down by 2 gamma(3) |t_enter| and t_exit up by 2 "
                            "gamma(3) |t_exit|; see " +
                                k_sec_fix
                          : named);
  });
}
