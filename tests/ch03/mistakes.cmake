# Chapter 03's typical mistakes, each an edit of the reference solution (see rt_mistake). Each
# must make its test fail with its own hint first (the test's models of the mistakes name it).
rt_mistake(CHAPTER 03 NAME hit_behind_accepted FILE plane.cpp
  REPLACE "if (!interval.contains(t) || !std::isfinite(t)) return std::nullopt;"
          "if (!(std::abs(t) <= interval.max) || !std::isfinite(t)) return std::nullopt;"
  TEST "a plane behind the ray is missed"
  HINT "behind the origin")
rt_mistake(CHAPTER 03 NAME interval_ignored FILE plane.cpp
  REPLACE "if (!interval.contains(t) || !std::isfinite(t)) return std::nullopt;"
          "if (!(t > 0) || !std::isfinite(t)) return std::nullopt;"
  TEST "front_face is true exactly when the ray arrives on the side the normal points to"
  HINT "ignores the interval's ends")
rt_mistake(CHAPTER 03 NAME sign_error FILE plane.cpp
  REPLACE "const real t_solved = -dot_minus_adaptive(n, ray.origin, d) / approach;"
          "const real t_solved = dot_minus_adaptive(n, ray.origin, d) / approach;"
  TEST "a ray straight down hits the floor below its origin"
  HINT "your t has the wrong sign, as \\(n.o - d\\) / \\(n.dir\\) gives")
rt_mistake(CHAPTER 03 NAME parallel_not_guarded FILE plane.cpp
  REPLACE "if (!interval.contains(t) || !std::isfinite(t)) return std::nullopt;"
          "if (t < interval.min || t > interval.max) return std::nullopt;"
          "if (approach == 0) return std::nullopt;" ""
          "if (!is_finite(hit.point) || !is_finite(hit.normal)) return std::nullopt;" ""
  TEST "a ray parallel to the plane misses it, whatever the interval"
  HINT "your answers are the plain division.s")
rt_mistake(CHAPTER 03 NAME normal_not_normalized FILE plane.cpp
  REPLACE "Hit hit{t, ray.origin + t_solved * dir, unit_vector_of(n), approach < 0};"
          "Hit hit{t, ray.origin + t_solved * dir, n, approach < 0};"
  TEST "an oblique ray hits a tilted plane away from the origin, whatever the normal's length"
  HINT "your normal is the plane's n as given")
rt_mistake(CHAPTER 03 NAME normal_flipped_to_ray FILE plane.cpp
  REPLACE "Hit hit{t, ray.origin + t_solved * dir, unit_vector_of(n), approach < 0};"
          "Hit hit{t, ray.origin + t_solved * dir, approach < 0 ? unit_vector_of(n) : -unit_vector_of(n), approach < 0};"
  TEST "an oblique ray hits a tilted plane away from the origin, whatever the normal's length"
  HINT "your normal is flipped to face the ray")
rt_mistake(CHAPTER 03 NAME plain_denominator FILE plane.cpp
  REPLACE "const real approach = dot_adaptive(n, dir);" "const real approach = glm::dot(n, dir);"
  TEST "a grazing ray hits a plane far away at the right distance"
  HINT "what the plain n.dir \\(glm::dot\\) gives")
rt_mistake(CHAPTER 03 NAME plain_numerator FILE plane.cpp
  REPLACE "const real t_solved = -dot_minus_adaptive(n, ray.origin, d) / approach;"
          "const real t_solved = (d - glm::dot(n, ray.origin)) / approach;"
  TEST "a ray starting a hair off a far plane hits it at the right tiny distance"
  HINT "what the plain d - n.o gives")
rt_mistake(CHAPTER 03 NAME glm_normalize FILE plane.cpp
  REPLACE "unit_vector_of(n), approach < 0};" "glm::normalize(plane.normal), approach < 0};"
  TEST "tiny and huge plane normals still give the right hit and a unit normal"
  HINT "glm::normalize\\(n\\) .* which scales first")
rt_mistake(CHAPTER 03 NAME direction_not_scaled FILE plane.cpp
  REPLACE "const bool direction_in_range = steep > k_min_unscaled && steep < k_max_unscaled;" "const bool direction_in_range = true;"
  TEST "a direction 1e-300 short or 1e100 long hits a tiny or huge plane where the unit-sized one does"
  HINT "scale the direction by a power of two too")
# Added with issue 15.
rt_mistake(CHAPTER 03 NAME distance_zero_degenerate FILE plane.cpp
  REPLACE "!std::isfinite(plane.distance))" "!std::isfinite(plane.distance) || plane.distance == 0)"
  TEST "a plane through the world origin (d = 0) is hit like any other"
  HINT "you miss every plane through the world origin")
rt_mistake(CHAPTER 03 NAME front_face_inverted FILE plane.cpp
  REPLACE "unit_vector_of(n), approach < 0};" "unit_vector_of(n), approach > 0};"
  TEST "a ray straight down hits the floor below its origin"
  HINT "your front_face is inverted")
rt_mistake(CHAPTER 03 NAME epsilon_parallel FILE plane.cpp
  REPLACE "if (approach == 0) return std::nullopt;" "if (std::abs(approach) < 1e-8) return std::nullopt;"
  TEST "a grazing ray hits a plane far away at the right distance"
  HINT "you miss a grazing ray that does meet the plane")
rt_mistake(CHAPTER 03 NAME infinite_t_accepted FILE plane.cpp
  REPLACE "if (!interval.contains(t) || !std::isfinite(t)) return std::nullopt;"
          "if (!interval.contains(t)) return std::nullopt;"
  TEST "NaN, infinity and degenerate planes give a miss, never a NaN hit"
  HINT "beyond the largest double, which the contract makes a miss")
rt_mistake(CHAPTER 03 NAME point_from_unscaled_t FILE plane.cpp
  REPLACE "Hit hit{t, ray.origin + t_solved * dir," "Hit hit{t, ray.origin + t * dir,"
  TEST "a direction 1e-300 short or 1e100 long hits a tiny or huge plane where the unit-sized one does"
  HINT "your point is o \\+ t dir' \\(t with the scaled dir'")
rt_mistake(CHAPTER 03 NAME plane_through_minus_d FILE plane.cpp
  REPLACE "return {normal, dot_accurate(normal, point)};" "return {normal, -dot_accurate(normal, point)};"
  TEST "a plane through a point contains that point and keeps its normal"
  HINT "your d has the wrong sign")
rt_mistake(CHAPTER 03 NAME plane_through_normalized FILE plane.cpp
  REPLACE "return {normal, dot_accurate(normal, point)};"
          "return {glm::normalize(normal), dot_accurate(glm::normalize(normal), point)};"
  TEST "a plane through a point contains that point and keeps its normal"
  HINT "your plane has the normal made unit length")
rt_mistake(CHAPTER 03 NAME plane_through_distance_form FILE plane.cpp
  REPLACE "return {normal, dot_accurate(normal, point)};"
          "return {normal, dot_accurate(normal, point) / glm::length(normal)};"
  TEST "a plane through a point contains that point and keeps its normal"
  HINT "your d is n.p / \\|n\\|")
# The scaled path and the interval: t tested before it is scaled back, and more of their kinds.
rt_mistake(CHAPTER 03 NAME interval_on_scaled_t FILE plane.cpp
  REPLACE "if (!interval.contains(t) || !std::isfinite(t)) return std::nullopt;"
          "if (!interval.contains(t_solved) || !std::isfinite(t)) return std::nullopt;"
  TEST "a direction 1e-300 short or 1e100 long hits a tiny or huge plane where the unit-sized one does"
  HINT "your interval test is applied to t'")
rt_mistake(CHAPTER 03 NAME interval_always_open FILE plane.cpp
  REPLACE "if (!interval.contains(t) || !std::isfinite(t)) return std::nullopt;"
          "if (!(t > interval.min && t < interval.max) || !std::isfinite(t)) return std::nullopt;"
  TEST "a ray whose origin lies in the plane hits it at t = 0 only if the interval includes 0"
  HINT "you treat both ends of the interval as open")
rt_mistake(CHAPTER 03 NAME normal_scale_exponent_sign FILE plane.cpp
  REPLACE "const int exponent = in_range ? 0 : -std::ilogb(largest);"
          "const int exponent = in_range ? 0 : std::ilogb(largest);"
  TEST "tiny and huge plane normals still give the right hit and a unit normal"
  HINT "a normal scaled the wrong way")
rt_mistake(CHAPTER 03 NAME distance_not_rescaled FILE plane.cpp
  REPLACE "const real d = in_range ? plane.distance : std::ldexp(plane.distance, exponent);"
          "const real d = plane.distance;"
  TEST "tiny and huge plane normals still give the right hit and a unit normal"
  HINT "n scaled by 2\\^-e with d left as given")
rt_mistake(CHAPTER 03 NAME t_unscale_sign FILE plane.cpp
  REPLACE "const real t = direction_in_range ? t_solved : std::ldexp(t_solved, -k);"
          "const real t = direction_in_range ? t_solved : std::ldexp(t_solved, k);"
  TEST "a direction 1e-300 short or 1e100 long hits a tiny or huge plane where the unit-sized one does"
  HINT "your t is t' 2\\^\\+k")
rt_mistake(CHAPTER 03 NAME t_in_float FILE plane.cpp
  REPLACE "const real t_solved = -dot_minus_adaptive(n, ray.origin, d) / approach;"
          "const real t_solved = float(-dot_minus_adaptive(n, ray.origin, d) / approach);"
  TEST "an oblique ray hits a tilted plane away from the origin, whatever the normal's length"
  HINT "your t is the right one rounded to float")
rt_mistake(CHAPTER 03 NAME plus_d_convention FILE plane.cpp
  REPLACE "const real t_solved = -dot_minus_adaptive(n, ray.origin, d) / approach;"
          "const real t_solved = -dot_minus_adaptive(n, ray.origin, -d) / approach;"
  TEST "a ray straight down hits the floor below its origin"
  HINT "the other convention n.x \\+ d = 0")
rt_mistake(CHAPTER 03 NAME point_origin_forgotten FILE plane.cpp
  REPLACE "Hit hit{t, ray.origin + t_solved * dir," "Hit hit{t, t_solved * dir,"
  TEST "a ray straight down hits the floor below its origin"
  HINT "your point is t dir: the origin is not added")
# More typical mistakes (issue 15).
rt_mistake(CHAPTER 03 NAME distance_forgotten FILE plane.cpp
  REPLACE "const real t_solved = -dot_minus_adaptive(n, ray.origin, d) / approach;"
          "const real t_solved = -dot_adaptive(n, ray.origin) / approach;"
  TEST "a ray straight down hits the floor below its origin"
  HINT "your t is -n.o / \\(n.dir\\), as if d were 0")
rt_mistake(CHAPTER 03 NAME direction_normalized FILE plane.cpp
  REPLACE "const int k = direction_in_range ? 0 : std::ilogb(steep);" "const int k = 0;"
          "const vec3 dir = direction_in_range ? ray.direction : scale_by_power_of_two(ray.direction, -k);"
          "const vec3 dir = unit_vector_of(ray.direction);"
  TEST "a ray straight down hits the floor below its origin"
  HINT "your t is \\|dir\\| times the right one")
rt_mistake(CHAPTER 03 NAME closed_ends FILE plane.cpp
  REPLACE "if (!interval.contains(t) || !std::isfinite(t)) return std::nullopt;"
          "if (!(t >= interval.min && t <= interval.max) || !std::isfinite(t)) return std::nullopt;"
  TEST "a ray whose origin lies in the plane hits it at t = 0 only if the interval includes 0"
  HINT "you treat both ends of the interval as closed")
rt_mistake(CHAPTER 03 NAME max_ignored FILE plane.cpp
  REPLACE "if (!interval.contains(t) || !std::isfinite(t)) return std::nullopt;"
          "if (!(interval.min_end == End::closed ? t >= interval.min : t > interval.min) || !std::isfinite(t)) return std::nullopt;"
  TEST "the interval's ends decide whether a hit counts"
  HINT "you test only the interval's lower end")
rt_mistake(CHAPTER 03 NAME origin_in_plane_refused FILE plane.cpp
  REPLACE "if (approach == 0) return std::nullopt;"
          "if (approach == 0 || dot_minus_adaptive(n, ray.origin, d) == 0) return std::nullopt;"
  TEST "a ray whose origin lies in the plane hits it at t = 0 only if the interval includes 0"
  HINT "you miss the hit at t = 0 of an origin that lies in the plane")
rt_mistake(CHAPTER 03 NAME front_face_origin_side FILE plane.cpp
  REPLACE "unit_vector_of(n), approach < 0};" "unit_vector_of(n), dot_minus_adaptive(n, ray.origin, d) > 0};"
  TEST "front_face is true exactly when the ray arrives on the side the normal points to"
  HINT "your front_face says on which side the origin is")
rt_mistake(CHAPTER 03 NAME normal_reversed FILE plane.cpp
  REPLACE "unit_vector_of(n), approach < 0};" "-unit_vector_of(n), approach < 0};"
  TEST "a ray straight down hits the floor below its origin"
  HINT "your normal is -n / \\|n\\|")
rt_mistake(CHAPTER 03 NAME point_minus FILE plane.cpp
  REPLACE "Hit hit{t, ray.origin + t_solved * dir," "Hit hit{t, ray.origin - t_solved * dir,"
  TEST "a ray straight down hits the floor below its origin"
  HINT "your point is o - t dir")
rt_mistake(CHAPTER 03 NAME t_not_unscaled FILE plane.cpp
  REPLACE "const real t = direction_in_range ? t_solved : std::ldexp(t_solved, -k);"
          "const real t = t_solved;"
  TEST "a direction 1e-300 short or 1e100 long hits a tiny or huge plane where the unit-sized one does"
  HINT "your t is t', the parameter of the scaled direction")
rt_mistake(CHAPTER 03 NAME rounded_numerator FILE plane.cpp
  REPLACE "const real t_solved = -dot_minus_adaptive(n, ray.origin, d) / approach;"
          "const real t_solved = -(dot_accurate(n, ray.origin) - d) / approach;"
  TEST "a ray starting a hair off a far plane hits it at the right tiny distance"
  HINT "what dot_accurate\\(n, o\\) - d gives")
rt_mistake(CHAPTER 03 NAME normal_normalized_alone FILE plane.cpp
  REPLACE "const real d = in_range ? plane.distance : std::ldexp(plane.distance, exponent);"
          "const real d = plane.distance;"
          "const vec3 n = in_range ? plane.normal : scale_by_power_of_two(plane.normal, exponent);"
          "const vec3 n = unit_vector_of(plane.normal);"
  TEST "an oblique ray hits a tilted plane away from the origin, whatever the normal's length"
  HINT "you made n unit length but kept d")
rt_mistake(CHAPTER 03 NAME plane_through_float FILE plane.cpp
  REPLACE "return {normal, dot_accurate(normal, point)};" "return {normal, float(glm::dot(normal, point))};"
  TEST "a plane through a point contains that point and keeps its normal"
  HINT "computed in float")
rt_mistake(CHAPTER 03 NAME min_closed_max_open FILE plane.cpp
  REPLACE "if (!interval.contains(t) || !std::isfinite(t)) return std::nullopt;"
          "if (!(t >= interval.min && t < interval.max) || !std::isfinite(t)) return std::nullopt;"
  TEST "a ray whose origin lies in the plane hits it at t = 0 only if the interval includes 0"
  HINT "the interval test t >= min && t < max, whatever the ends")
rt_mistake(CHAPTER 03 NAME normal_from_direction FILE plane.cpp
  REPLACE "unit_vector_of(n), approach < 0};" "unit_vector_of(dir), approach < 0};"
  TEST "a ray straight down hits the floor below its origin"
  HINT "your normal is the ray's direction made unit length")
rt_mistake(CHAPTER 03 NAME point_along_normal FILE plane.cpp
  REPLACE "Hit hit{t, ray.origin + t_solved * dir," "Hit hit{t, ray.origin + t_solved * n,"
  TEST "a ray straight down hits the floor below its origin"
  HINT "your point is o \\+ t n, along the plane's normal")
rt_mistake(CHAPTER 03 NAME distance_scaled_opposite FILE plane.cpp
  REPLACE "const real d = in_range ? plane.distance : std::ldexp(plane.distance, exponent);"
          "const real d = in_range ? plane.distance : std::ldexp(plane.distance, -exponent);"
  TEST "tiny and huge plane normals still give the right hit and a unit normal"
  HINT "n scaled by 2\\^-e and d by 2\\^\\+e, the opposite power")
rt_mistake(CHAPTER 03 NAME denominator_with_origin FILE plane.cpp
  REPLACE "const real approach = dot_adaptive(n, dir);" "const real approach = dot_adaptive(n, ray.origin);"
  TEST "a ray straight down hits the floor below its origin"
  HINT "your t divides by n.o where n.dir belongs")
rt_mistake(CHAPTER 03 NAME plane_through_point_squared FILE plane.cpp
  REPLACE "return {normal, dot_accurate(normal, point)};" "return {normal, dot_accurate(point, point)};"
  TEST "a plane through a point contains that point and keeps its normal"
  HINT "your d is p.p, the point with itself")
# Arguments in the wrong place, and slips of the plane's own terms.
rt_mistake(CHAPTER 03 NAME plane_through_args_swapped FILE plane.cpp
  REPLACE "return {normal, dot_accurate(normal, point)};" "return {point, dot_accurate(normal, point)};"
  TEST "a plane through a point contains that point and keeps its normal"
  HINT "your plane's normal is the point p")
rt_mistake(CHAPTER 03 NAME one_sided_plane FILE plane.cpp
  REPLACE "if (approach == 0) return std::nullopt;" "if (approach >= 0) return std::nullopt;"
  TEST "an oblique ray hits a tilted plane away from the origin, whatever the normal's length"
  HINT "you miss every ray that arrives from behind the plane \\(n.dir > 0\\)")
rt_mistake(CHAPTER 03 NAME t_in_unit_lengths FILE plane.cpp
  REPLACE "const real approach = dot_adaptive(n, dir);"
          "const real approach = dot_adaptive(n, glm::normalize(dir));"
  TEST "a ray straight down hits the floor below its origin"
  HINT "your t is \\|dir\\| times the right one, as n.\\(dir / \\|dir\\|\\) in the denominator")
rt_mistake(CHAPTER 03 NAME in_range_or FILE plane.cpp
  REPLACE "const bool in_range = largest > k_min_unscaled && largest < k_max_unscaled;"
          "const bool in_range = largest > k_min_unscaled || largest < k_max_unscaled;"
  TEST "a direction 1e-300 short or 1e100 long hits a tiny or huge plane where the unit-sized one does"
  HINT "normal used unscaled|used as given, never scaled")
rt_mistake(CHAPTER 03 NAME point_with_unscaled_dir FILE plane.cpp
  REPLACE "Hit hit{t, ray.origin + t_solved * dir," "Hit hit{t, ray.origin + t_solved * ray.direction,"
  TEST "a direction 1e-300 short or 1e100 long hits a tiny or huge plane where the unit-sized one does"
  HINT "your point is o \\+ t' dir \\(t' of the scaled dir' = dir 2\\^-k with dir\\)")
# Slips the models do not list, named by the fits of the formula, the interval test, front_face
# and the terms of d (issue 15, round 3).
rt_mistake(CHAPTER 03 NAME d_term_wrong_component FILE plane.cpp
  REPLACE "return {normal, dot_accurate(normal, point)};"
          "return {normal, normal.x * point.x + normal.y * point.y + normal.z * point.y};"
  TEST "a plane through a point contains that point and keeps its normal"
  HINT "your d has n.z p.y where n.z p.z belongs")
rt_mistake(CHAPTER 03 NAME numerator_d_plus_no FILE plane.cpp
  REPLACE "const real t_solved = -dot_minus_adaptive(n, ray.origin, d) / approach;"
          "const real t_solved = -dot_minus_adaptive(-n, ray.origin, d) / approach;"
  TEST "a ray straight down hits the floor below its origin"
  HINT "what t = \\(d \\+ n.o\\) / \\(n.dir\\) gives")
rt_mistake(CHAPTER 03 NAME interval_on_minus_t FILE plane.cpp
  REPLACE "if (!interval.contains(t) || !std::isfinite(t)) return std::nullopt;"
          "if (!interval.contains(-t) || !std::isfinite(t)) return std::nullopt;"
  TEST "a ray straight down hits the floor below its origin"
  HINT "what the interval test interval.contains\\(-t\\) gives")
rt_mistake(CHAPTER 03 NAME front_face_origin_behind FILE plane.cpp
  REPLACE "unit_vector_of(n), approach < 0};" "unit_vector_of(n), dot_minus_adaptive(n, ray.origin, d) < 0};"
  TEST "a ray straight down hits the floor below its origin"
  HINT "your front_face is what n.o - d < 0, the origin behind the plane gives")
rt_mistake(CHAPTER 03 NAME direction_scaled_wrong_way FILE plane.cpp
  REPLACE "const int k = direction_in_range ? 0 : std::ilogb(steep);"
          "const int k = direction_in_range ? 0 : -std::ilogb(steep);"
  TEST "a direction 1e-300 short or 1e100 long hits a tiny or huge plane where the unit-sized one does"
  HINT "a direction scaled the wrong way, dir' = dir 2\\^\\+k")

# --- issue 15: a mutation sweep's slips (a quantity left unscaled, an exponent's sign, t <= 0) ---
rt_mistake(CHAPTER 03 NAME normal_left_unscaled FILE plane.cpp
  REPLACE "const vec3 n = in_range ? plane.normal : scale_by_power_of_two(plane.normal, exponent);"
          "const vec3 n = plane.normal;"
  TEST "tiny and huge plane normals still give the right hit and a unit normal"
  HINT "your answers are those of d scaled by 2.-e with n left as given")
rt_mistake(CHAPTER 03 NAME direction_exponent_sign FILE plane.cpp
  REPLACE "scale_by_power_of_two(ray.direction, -k)" "scale_by_power_of_two(ray.direction, k)"
  TEST "a direction 1e-300 short or 1e100 long hits a tiny or huge plane where the unit-sized one does"
  HINT "your answers are those of dir' = dir 2.\\+k, the direction scaled with the wrong sign of k")
rt_mistake(CHAPTER 03 NAME t_zero_and_negative_refused FILE plane.cpp
  REPLACE "if (!interval.contains(t) || !std::isfinite(t)) return std::nullopt;"
          "if (t <= 0 || !interval.contains(t) || !std::isfinite(t)) return std::nullopt;"
  TEST "front_face is true exactly when the ray arrives on the side the normal points to"
  HINT "you miss exactly the hits at t <= 0")
rt_mistake(CHAPTER 03 NAME front_refused_as_parallel FILE plane.cpp
  REPLACE "if (approach == 0) return std::nullopt;" "if (approach <= 0) return std::nullopt;"
  TEST "a ray straight down hits the floor below its origin"
  HINT "you miss exactly the hits from the front .n.dir < 0.*only n.dir == 0 is one")

# --- d outside the compensated sum; a hit whose point is not finite ----------------------------
rt_mistake(CHAPTER 03 NAME d_outside_compensated FILE plane.cpp
  REPLACE "-dot_minus_adaptive(n, ray.origin, d)" "-(dot_adaptive(n, ray.origin) - d)"
  TEST "a ray starting a hair off a far plane hits it at the right tiny distance"
  HINT "your t is what dot_adaptive.n, o. - d gives: d is subtracted after the dot product")
rt_mistake(CHAPTER 03 NAME no_point_check FILE plane.cpp
  REPLACE "if (!is_finite(hit.point) || !is_finite(hit.normal)) return std::nullopt;" ";"
  TEST "NaN, infinity and degenerate planes give a miss, never a NaN hit"
  HINT "is finite, but your point o . t dir = .* is not")
