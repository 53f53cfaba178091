# Chapter 03's typical mistakes, each an edit of the reference solution (see rt_mistake). Each
# must make its test fail with its own hint first (the test's models of the mistakes name it).
rt_mistake(CHAPTER 03 NAME hit_behind_accepted FILE plane.cpp
  REPLACE "if (!interval.contains(t) || !std::isfinite(t)) return std::nullopt;"
          "if (!(std::abs(t) <= interval.max) || !std::isfinite(t)) return std::nullopt;"
  TEST "a plane behind the ray is missed"
  HINT "you accept a negative t, a point behind the origin, as if \\|t\\| were tested")
rt_mistake(CHAPTER 03 NAME interval_ignored FILE plane.cpp
  REPLACE "if (!interval.contains(t) || !std::isfinite(t)) return std::nullopt;"
          "if (!(t > 0) || !std::isfinite(t)) return std::nullopt;"
  TEST "the interval's ends decide whether a hit counts"
  HINT "ignores the interval's ends")
rt_mistake(CHAPTER 03 NAME sign_error FILE plane.cpp
  REPLACE "const real t_solved = -dot_minus_adaptive(n, ray.origin, d) / approach;"
          "const real t_solved = dot_minus_adaptive(n, ray.origin, d) / approach;"
  TEST "an oblique ray hits a tilted plane away from the origin, whatever the normal's length"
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
  TEST "the direction and the normal need not be unit length"
  HINT "your normal is the plane's n as given")
rt_mistake(CHAPTER 03 NAME normal_flipped_to_ray FILE plane.cpp
  REPLACE "Hit hit{t, ray.origin + t_solved * dir, unit_vector_of(n), approach < 0};"
          "Hit hit{t, ray.origin + t_solved * dir, approach < 0 ? unit_vector_of(n) : -unit_vector_of(n), approach < 0};"
  TEST "a ray from below hits the plane's back face, and the normal still points to the front"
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
  TEST "front_face is true exactly when the ray arrives on the side the normal points to"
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
  HINT "your point is off along the ray by 2\\^")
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
