# Chapter 09's typical mistakes, each an edit of the reference solution (see rt_mistake). Each
# must make its test fail with its own hint first (the models in box_models.h name it).
rt_mistake(CHAPTER 09 NAME no_swap_for_negative_directions FILE box.cpp
  REPLACE "const real t_near = ((d > 0 ? lo : hi) - o) * inverse;" "const real t_near = (lo - o) * inverse;"
          "const real t_far = ((d > 0 ? hi : lo) - o) * inverse;" "const real t_far = (hi - o) * inverse;"
  TEST "an oblique ray enters the box through one face and leaves through another"
  HINT "entering at lo and leaving at hi gives whatever the sign")
rt_mistake(CHAPTER 09 NAME nan_from_zero_times_infinity FILE box.cpp
  REPLACE "if (d == 0) { if (o < lo || o > hi) return std::nullopt; continue; }" ""
          "t_enter = std::max(t_enter, t_near);" "t_enter = std::max(t_near, t_enter);"
          "t_exit = std::min(t_exit, t_far);" "t_exit = std::min(t_far, t_exit);"
  TEST "a ray inside a face's plane touches the box (there 0 * inf is NaN)"
  HINT "you miss a ray that lies in a face's plane .* 0 \\* inf = NaN")
rt_mistake(CHAPTER 09 NAME face_plane_counted_outside FILE box.cpp
  REPLACE "if (o < lo || o > hi) return std::nullopt;" "if (o <= lo || o >= hi) return std::nullopt;"
  TEST "a ray inside a face's plane touches the box (there 0 * inf is NaN)"
  HINT "you miss a ray that lies in a face's plane")
rt_mistake(CHAPTER 09 NAME strict_comparison FILE box.cpp
  REPLACE "if (!(span.t_enter <= span.t_exit)) return std::nullopt;"
          "if (!(span.t_enter < span.t_exit)) return std::nullopt;"
  TEST "a box of zero thickness (a flat triangle's box) is hit, also from its plane"
  HINT "you miss a span of a single point")
rt_mistake(CHAPTER 09 NAME interval_not_clipped FILE box.cpp
  REPLACE "const BoxSpan span{std::max(t_enter, interval.min), std::min(t_exit, interval.max)};"
          "const BoxSpan span{t_enter, t_exit};"
  TEST "a box behind the ray is missed, and a span is clipped to the interval"
  HINT "your span is not clipped to the interval")
rt_mistake(CHAPTER 09 NAME max_instead_of_min FILE box.cpp
  REPLACE "t_exit = std::min(t_exit, t_far);" "t_exit = std::max(t_exit, t_far);"
  TEST "a ray that passes beside the box misses it"
  HINT "your t_exit is the largest of the exits")
rt_mistake(CHAPTER 09 NAME no_rounding_enlargement FILE box.cpp
  REPLACE "t_enter -= k_slab_slack * std::abs(t_enter);" ""
          "t_exit += k_slab_slack * std::abs(t_exit);" ""
  TEST "rays aimed at a box's edges are never missed when they touch it (the test is conservative)"
  HINT "your answers are the naive slab test's")
rt_mistake(CHAPTER 09 NAME enlargement_by_factor FILE box.cpp
  REPLACE "t_enter -= k_slab_slack * std::abs(t_enter);" "t_enter *= 1 - k_slab_slack;"
          "t_exit += k_slab_slack * std::abs(t_exit);" "t_exit *= 1 + k_slab_slack;"
  TEST "rays aimed at a box's edges are never missed when they touch it (the test is conservative)"
  HINT "your enlargement multiplies t by \\(1 \\+ slack\\)")
rt_mistake(CHAPTER 09 NAME divided_by_the_inverse FILE box.cpp
  REPLACE "const real t_near = ((d > 0 ? lo : hi) - o) * inverse;" "const real t_near = ((d > 0 ? lo : hi) - o) / inverse;"
          "const real t_far = ((d > 0 ? hi : lo) - o) * inverse;" "const real t_far = ((d > 0 ? hi : lo) - o) / inverse;"
  TEST "an oblique ray enters the box through one face and leaves through another"
  HINT "your t is \\(b - o\\) \\* d, not \\(b - o\\) / d")
rt_mistake(CHAPTER 09 NAME another_axis_inverse FILE box.cpp
  REPLACE "const real inverse = 1 / d;" "const real inverse = 1 / ray.direction[(axis + 1) % 3];"
  TEST "an oblique ray enters the box through one face and leaves through another"
  HINT "your t uses another axis's 1 / d")
rt_mistake(CHAPTER 09 NAME input_not_checked FILE box.cpp
  REPLACE "if (!is_finite(ray.origin) || !is_finite(ray.direction) || !is_finite(box.lo) || !is_finite(box.hi) || std::isnan(interval.min) || std::isnan(interval.max)) return std::nullopt;" ""
  TEST "NaN input is a miss, never a span with a NaN end"
  HINT "NaN or infinite input must be a miss")
rt_mistake(CHAPTER 09 NAME inverted_box_accepted FILE box.cpp
  REPLACE "if (!(lo <= hi)) return std::nullopt;" ""
  TEST "a box inverted by a single ulp on one axis holds no point: a miss"
  HINT "lo > hi on one axis .here by one ulp. is a box with no point")
rt_mistake(CHAPTER 09 NAME parallel_by_epsilon FILE box.cpp
  REPLACE "if (d == 0) {" "if (std::abs(d) < 1e-12) {"
  TEST "a tiny direction component (1e-200) is not parallel: the ray crosses the slab far out"
  HINT "a small d_i is an ordinary")

# --- The faces, the ends and the slack: a face exchanged, an end or a rounding bound slipped ---
rt_mistake(CHAPTER 09 NAME near_far_faces_swapped FILE box.cpp
  REPLACE "const real t_near = ((d > 0 ? lo : hi) - o) * inverse;" "const real t_near = ((d < 0 ? lo : hi) - o) * inverse;"
          "const real t_far = ((d > 0 ? hi : lo) - o) * inverse;" "const real t_far = ((d < 0 ? hi : lo) - o) * inverse;"
  TEST "an oblique ray enters the box through one face and leaves through another"
  HINT "your near and far faces are swapped")
rt_mistake(CHAPTER 09 NAME slack_inward FILE box.cpp
  REPLACE "t_enter -= k_slab_slack * std::abs(t_enter);" "t_enter += k_slab_slack * std::abs(t_enter);"
          "t_exit += k_slab_slack * std::abs(t_exit);" "t_exit -= k_slab_slack * std::abs(t_exit);"
  TEST "an oblique ray enters the box through one face and leaves through another"
  HINT "your slack moves the ends inward")
rt_mistake(CHAPTER 09 NAME clip_min_max_swapped FILE box.cpp
  REPLACE "std::max(t_enter, interval.min)" "std::min(t_enter, interval.min)"
  TEST "an oblique ray enters the box through one face and leaves through another"
  HINT "clipped with min\\(t_enter, interval.min\\)")
rt_mistake(CHAPTER 09 NAME t_enter_starts_at_0 FILE box.cpp
  REPLACE "real t_enter = -k_infinity, t_exit = k_infinity;" "real t_enter = 0, t_exit = k_infinity;"
  TEST "a box behind the ray is missed, and a span is clipped to the interval"
  HINT "your t_enter starts at 0")
rt_mistake(CHAPTER 09 NAME exit_clipped_by_max FILE box.cpp
  REPLACE "std::min(t_exit, interval.max)" "std::max(t_exit, interval.max)"
  TEST "an oblique ray enters the box through one face and leaves through another"
  HINT "clipped with max\\(t_exit, interval.max\\)")
rt_mistake(CHAPTER 09 NAME hi_read_from_lo FILE box.cpp
  REPLACE "const real lo = box.lo[axis], hi = box.hi[axis];" "const real lo = box.lo[axis], hi = box.lo[axis];"
  TEST "an oblique ray enters the box through one face and leaves through another"
  HINT "a box with hi = lo")
rt_mistake(CHAPTER 09 NAME t_enter_overwritten FILE box.cpp
  REPLACE "t_enter = std::max(t_enter, t_near);" "t_enter = t_near;"
  TEST "an oblique ray enters the box through one face and leaves through another"
  HINT "your t_enter is the last axis's entry")
rt_mistake(CHAPTER 09 NAME empty_tested_before_clipping FILE box.cpp
  REPLACE "if (!(span.t_enter <= span.t_exit)) return std::nullopt;" "if (!(t_enter <= t_exit)) return std::nullopt;"
  TEST "a box behind the ray is missed, and a span is clipped to the interval"
  HINT "you test t_enter <= t_exit before clipping")
rt_mistake(CHAPTER 09 NAME parallel_without_continue FILE box.cpp
  REPLACE "if (o < lo || o > hi) return std::nullopt; continue;" "if (o < lo || o > hi) return std::nullopt;"
  TEST "direction components of +0 and -0: parallel to a slab, inside it or not"
  HINT "after the d_i == 0 test, continue")

# --- issue 15: a mutation sweep's slips (t < 0 refused, the empty test before the slack, a slack
# below 2 gamma(3)) ---
rt_mistake(CHAPTER 09 NAME box_behind_refused FILE box.cpp
  REPLACE "if (!(span.t_enter <= span.t_exit)) return std::nullopt;"
          "if (!(span.t_enter <= span.t_exit) || t_exit < 0) return std::nullopt;"
  TEST "a box behind the ray is missed, and a span is clipped to the interval"
  HINT "you miss a box behind the origin .t_exit < 0. even where the interval asks for t <= 0")
rt_mistake(CHAPTER 09 NAME enter_below_zero_refused FILE box.cpp
  REPLACE "if (!(span.t_enter <= span.t_exit)) return std::nullopt;"
          "if (!(span.t_enter <= span.t_exit) || t_enter < 0) return std::nullopt;"
  TEST "a box behind the ray is missed, and a span is clipped to the interval"
  HINT "you miss every span with t_enter < 0")
rt_mistake(CHAPTER 09 NAME empty_tested_before_slack FILE box.cpp
  REPLACE "t_enter -= k_slab_slack * std::abs(t_enter);"
          "if (!(t_enter <= t_exit)) return std::nullopt; t_enter -= k_slab_slack * std::abs(t_enter);"
  TEST "rays aimed at a box's edges are never missed when they touch it (the test is conservative)"
  HINT "you test t_enter <= t_exit before moving the ends outward")
rt_mistake(CHAPTER 09 NAME slack_gamma3 FILE box.cpp
  REPLACE "constexpr real k_slab_slack = 2 * gamma(3);" "constexpr real k_slab_slack = gamma(3);"
  TEST "each end moves outward by 2 gamma(3) |t|, the bound on its three roundings"
  HINT "about 3.*e-16 .t. .the median.*gamma.3., the factor 2 of 2")
rt_mistake(CHAPTER 09 NAME slack_one_epsilon FILE box.cpp
  REPLACE "constexpr real k_slab_slack = 2 * gamma(3);" "constexpr real k_slab_slack = k_epsilon;"
  TEST "rays aimed at a box's edges are never missed when they touch it (the test is conservative)"
  HINT "one k_epsilon .or gamma.2.., the bound of two roundings")
rt_mistake(CHAPTER 09 NAME slack_gamma1 FILE box.cpp
  REPLACE "constexpr real k_slab_slack = 2 * gamma(3);" "constexpr real k_slab_slack = gamma(1);"
  TEST "rays aimed at a box's edges are never missed when they touch it (the test is conservative)"
  HINT "gamma.1. = eps / 2, the bound of one rounding")
rt_mistake(CHAPTER 09 NAME parallel_below_only FILE box.cpp
  REPLACE "if (o < lo || o > hi) return std::nullopt;" "if (o < lo) return std::nullopt;"
  TEST "direction components of +0 and -0: parallel to a slab, inside it or not"
  HINT "with d_i = 0 you refuse only o_i < lo_i")
rt_mistake(CHAPTER 09 NAME two_axes_only FILE box.cpp
  REPLACE "for (int axis = 0; axis < 3; ++axis)" "for (int axis = 0; axis < 2; ++axis)"
  TEST "an oblique ray enters the box through one face and leaves through another"
  HINT "a slab test over x and y only")
rt_mistake(CHAPTER 09 NAME axes_from_one FILE box.cpp
  REPLACE "for (int axis = 0; axis < 3; ++axis)" "for (int axis = 1; axis < 3; ++axis)"
  TEST "an oblique ray enters the box through one face and leaves through another"
  HINT "a slab test over y and z only")
rt_mistake(CHAPTER 09 NAME near_face_is_far FILE box.cpp
  REPLACE "const real t_near = ((d > 0 ? lo : hi) - o) * inverse;" "const real t_near = ((d < 0 ? lo : hi) - o) * inverse;"
  TEST "an oblique ray enters the box through one face and leaves through another"
  HINT "your entries are exits: t_near is computed from the far face")
rt_mistake(CHAPTER 09 NAME origin_of_next_axis FILE box.cpp
  REPLACE "const real o = ray.origin[axis], d = ray.direction[axis];" "const real o = ray.origin[(axis + 1) % 3], d = ray.direction[axis];"
  TEST "an oblique ray enters the box through one face and leaves through another"
  HINT "your t uses another axis's o")
rt_mistake(CHAPTER 09 NAME lo_hi_read_swapped FILE box.cpp
  REPLACE "const real lo = box.lo[axis], hi = box.hi[axis];" "const real lo = box.hi[axis], hi = box.lo[axis];"
  TEST "an oblique ray enters the box through one face and leaves through another"
  HINT "you read lo_i from box.hi and hi_i from box.lo")
rt_mistake(CHAPTER 09 NAME t_exit_starts_at_0 FILE box.cpp
  REPLACE "real t_enter = -k_infinity, t_exit = k_infinity;" "real t_enter = -k_infinity, t_exit = 0;"
  TEST "an oblique ray enters the box through one face and leaves through another"
  HINT "your t_exit starts at 0")
rt_mistake(CHAPTER 09 NAME enter_clipped_by_interval_max FILE box.cpp
  REPLACE "std::max(t_enter, interval.min)" "std::max(t_enter, interval.max)"
  TEST "an oblique ray enters the box through one face and leaves through another"
  HINT "your t_enter is clipped with max.t_enter, interval.max.")
rt_mistake(CHAPTER 09 NAME enter_slack_inward FILE box.cpp
  REPLACE "t_enter -= k_slab_slack * std::abs(t_enter);" "t_enter += k_slab_slack * std::abs(t_enter);"
  TEST "an oblique ray enters the box through one face and leaves through another"
  HINT "your t_enter moves inward, up by slack .t_enter.")
rt_mistake(CHAPTER 09 NAME exit_slack_inward FILE box.cpp
  REPLACE "t_exit += k_slab_slack * std::abs(t_exit);" "t_exit -= k_slab_slack * std::abs(t_exit);"
  TEST "an oblique ray enters the box through one face and leaves through another"
  HINT "your t_exit moves inward, down by slack .t_exit.")

# --- One end of the span left unclipped --------------------------------------------------------
rt_mistake(CHAPTER 09 NAME enter_not_clipped FILE box.cpp
  REPLACE "std::max(t_enter, interval.min)" "t_enter"
  TEST "a box behind the ray is missed, and a span is clipped to the interval"
  HINT "your t_enter is not clipped to interval.min")
rt_mistake(CHAPTER 09 NAME exit_not_clipped FILE box.cpp
  REPLACE "std::min(t_exit, interval.max)" "t_exit"
  TEST "a box behind the ray is missed, and a span is clipped to the interval"
  HINT "your t_exit is not clipped to interval.max")
