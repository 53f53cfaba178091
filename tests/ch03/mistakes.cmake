# Chapter 03's typical mistakes, each an edit of the reference solution (see rt_mistake).
rt_mistake(CHAPTER 03 NAME hit_behind_accepted FILE plane.cpp
  REPLACE "if (!interval.contains(t) || !std::isfinite(t)) return std::nullopt;"
          "if (!(std::abs(t) <= interval.max) || !std::isfinite(t)) return std::nullopt;"
  TEST "a plane behind the ray is missed"
  HINT "behind the origin")
rt_mistake(CHAPTER 03 NAME interval_ignored FILE plane.cpp
  REPLACE "if (!interval.contains(t) || !std::isfinite(t)) return std::nullopt;"
          "if (!(t > 0) || !std::isfinite(t)) return std::nullopt;"
  TEST "the interval's ends decide whether a hit counts"
  HINT "interval.contains")
rt_mistake(CHAPTER 03 NAME sign_error FILE plane.cpp
  REPLACE "const real t_solved = -dot_minus_adaptive(n, ray.origin, d) / approach;"
          "const real t_solved = dot_minus_adaptive(n, ray.origin, d) / approach;"
  TEST "a ray straight down hits the floor below its origin"
  HINT "mind both signs")
rt_mistake(CHAPTER 03 NAME parallel_not_guarded FILE plane.cpp
  REPLACE "if (!interval.contains(t) || !std::isfinite(t)) return std::nullopt;"
          "if (t < interval.min || t > interval.max) return std::nullopt;"
          "if (approach == 0) return std::nullopt;" ""
          "if (!is_finite(hit.point) || !is_finite(hit.normal)) return std::nullopt;" ""
  TEST "a ray parallel to the plane misses it, whatever the interval"
  HINT "means parallel")
rt_mistake(CHAPTER 03 NAME normal_not_normalized FILE plane.cpp
  REPLACE "Hit hit{t, ray.origin + t_solved * dir, unit_vector_of(n), approach < 0};"
          "Hit hit{t, ray.origin + t_solved * dir, n, approach < 0};"
  TEST "the direction and the normal need not be unit length"
  HINT "made unit length")
rt_mistake(CHAPTER 03 NAME normal_flipped_to_ray FILE plane.cpp
  REPLACE "Hit hit{t, ray.origin + t_solved * dir, unit_vector_of(n), approach < 0};"
          "Hit hit{t, ray.origin + t_solved * dir, approach < 0 ? unit_vector_of(n) : -unit_vector_of(n), approach < 0};"
  TEST "a ray from below hits the plane's back face, and the normal still points to the front"
  HINT "own unit normal")
rt_mistake(CHAPTER 03 NAME plain_denominator FILE plane.cpp
  REPLACE "const real approach = dot_adaptive(n, dir);" "const real approach = glm::dot(n, dir);"
  TEST "a grazing ray hits a plane far away at the right distance"
  HINT "dot_adaptive")
rt_mistake(CHAPTER 03 NAME plain_numerator FILE plane.cpp
  REPLACE "const real t_solved = -dot_minus_adaptive(n, ray.origin, d) / approach;"
          "const real t_solved = (d - glm::dot(n, ray.origin)) / approach;"
  TEST "a ray starting a hair off a far plane hits it at the right tiny distance"
  HINT "dot_minus_adaptive")
rt_mistake(CHAPTER 03 NAME glm_normalize FILE plane.cpp
  REPLACE "unit_vector_of(n), approach < 0};" "glm::normalize(plane.normal), approach < 0};"
  TEST "tiny and huge plane normals still give the right hit and a unit normal"
  HINT "scales first")
rt_mistake(CHAPTER 03 NAME direction_not_scaled FILE plane.cpp
  REPLACE "const bool direction_in_range = steep > k_min_unscaled && steep < k_max_unscaled;" "const bool direction_in_range = true;"
  TEST "a direction 1e-300 short or 1e100 long hits a tiny or huge plane where the unit-sized one does"
  HINT "scale the direction by a power of two too")
