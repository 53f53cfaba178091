#pragma once
// Chapter 09: the ray-box slab test (docs/09_acceleration.md).
//
// An axis-aligned box is every point x with lo <= x <= hi, componentwise: three slabs, one per
// axis, each the closed set of points between two parallel planes. A bounding volume hierarchy
// runs this test at every node it visits, so it must be fast, and it must never miss a box
// that the ray touches: a box missed wrongly is a hole in every object inside it.
// exercise/box.cpp is where you write it, solution/box.cpp the reference.
#include <optional>

#include "rt/box.h"
#include "rt/interval.h"
#include "rt/ray.h"

namespace rt {

// rt::Box (rt/box.h): closed, lo <= x <= hi componentwise; the faces, edges and corners belong
// to the box; lo == hi on an axis is a box of zero thickness (the box of a flat triangle).

// The part of the ray inside a box: every t with t_enter <= t <= t_exit (both ends closed).
struct BoxSpan {
  real t_enter = 0;
  real t_exit = 0;
};

// How far the rounding-safe test may move each end of the span outward, relative to |t|: the
// reference moves each end by 2 gamma(3) |t| (docs/09_acceleration.md "The floating-point trap and
// the fix"), about 6.7e-16 |t|; the tests accept up to this much, so a larger bound of your own
// also passes.
inline constexpr real k_box_slack_allowed = 8 * k_epsilon;

// --- Exercise: the slab test --------------------------------------------------------------
// The t where ray is inside box, clipped to interval, or std::nullopt (a miss).
//  - Per axis i the slab lo_i <= o_i + t d_i <= hi_i holds for t between (lo_i - o_i) / d_i and
//    (hi_i - o_i) / d_i, computed as (lo_i - o_i) * inv_i with inv_i = 1 / d_i; the two swap
//    when d_i < 0. t_enter is the largest of the three entries, t_exit the smallest exit.
//  - A direction component of +0 or -0 (1 / d_i = +-inf): the ray runs parallel to the slab,
//    inside it for every t if lo_i <= o_i <= hi_i (the origin in a face's plane counts: the
//    box is closed; there 0 * inf would be NaN, which must not decide anything), else never
//    (a miss).
//  - Rounding-safe: each end is computed with up to three roundings, so a ray that grazes an
//    edge or a corner could come out with t_enter > t_exit. Each end is moved outward by a
//    bound on its error (t_enter down, t_exit up, by at least 2 gamma(3) |t| = (6 eps / (1 - 3
//    eps)) |t| with eps = k_epsilon / 2, and at most k_box_slack_allowed |t|) before they are
//    compared: the test is conservative, it never misses a ray that touches the box, and it
//    may report a ray that passes within that slack of it.
//  - Clipped: the span returned is [max(t_enter, interval.min), min(t_exit, interval.max)],
//    a hit when that is not empty (t_enter <= t_exit, equal included: a ray that touches only
//    an edge, or crosses a box of zero thickness). The interval's ends count as closed here,
//    whatever they say: a bounding volume that touches the interval's open end is reported
//    (conservative again; the shapes inside decide their own ends).
//  - Origins inside the box: t_enter < 0 < t_exit; clipped to in_front(), the span starts at 0.
//  - Coordinates up to k_max_coordinate (1e150) as everywhere in the course; t may be +-inf
//    (an interval with an infinite end and a ray parallel to every slab it is inside).
//  - NaN or infinity in the origin, the direction or the box, or NaN in the interval, is a
//    miss, never a span with a NaN end. A zero direction is parallel to every slab: a hit (the
//    whole interval) if the origin lies in the box, else a miss. Direction components are 0 or
//    at least 1e-300 in size, so that 1 / d_i is finite.
//  - A box with lo > hi on some axis holds no point: a miss.
std::optional<BoxSpan> intersect(const Ray& ray, const Box& box, const Interval& interval);

}  // namespace rt
