# Chapter 02's typical mistakes, each an edit of the reference solution (see rt_mistake).
rt_mistake(CHAPTER 02 NAME missing_factor_2 FILE sphere.cpp
  REPLACE "const real b = glm::dot(f, d);" "const real b = glm::dot(f, d) / 2;"
  TEST "a ray aimed at the centre hits the near side at its distance minus the radius"
  HINT "factor 2")
rt_mistake(CHAPTER 02 NAME far_root FILE sphere.cpp
  REPLACE "if (t_near > t_far) std::swap(t_near, t_far);" "if (t_near < t_far) std::swap(t_near, t_far);"
  TEST "a ray aimed at the centre hits the near side at its distance minus the radius"
  HINT "NEAR root")
rt_mistake(CHAPTER 02 NAME negative_t_accepted FILE sphere.cpp
  REPLACE "if (interval.contains(to_world(t_near))) {" "if (to_world(t_near) <= interval.max) {"
          "if (b > 0 && interval.min >= 0 && f_squared > k_clear_miss * r_squared) return std::nullopt;" ""
  TEST "a sphere behind the ray is missed"
  HINT "negative t is no hit")
rt_mistake(CHAPTER 02 NAME inside_missed FILE sphere.cpp
  REPLACE "} else if (interval.contains(to_world(t_far))) {" "} else if (false) {"
  TEST "a ray that starts inside the sphere hits the far side from within"
  HINT "take the far root")
rt_mistake(CHAPTER 02 NAME normal_not_normalized FILE sphere.cpp
  REPLACE "Hit hit{to_world(t_solved), sphere.center + sphere.radius * normal, normal, entering};"
          "Hit hit{to_world(t_solved), sphere.center + sphere.radius * normal, f + t_solved * d, entering};"
  TEST "the normal is the outward unit vector at the hit point"
  HINT "unit length and pointing outward")
rt_mistake(CHAPTER 02 NAME normal_inward FILE sphere.cpp
  REPLACE "Hit hit{to_world(t_solved), sphere.center + sphere.radius * normal, normal, entering};"
          "Hit hit{to_world(t_solved), sphere.center + sphere.radius * normal, -normal, entering};"
  TEST "the normal is the outward unit vector at the hit point"
  HINT "pointing outward")
rt_mistake(CHAPTER 02 NAME interval_ignored FILE sphere.cpp
  REPLACE "interval.contains(to_world(t_near))" "(t_near > 0)" "interval.contains(to_world(t_far))" "(t_far > 0)"
  TEST "the interval's ends decide: open ends exclude, closed ends include, a far end cuts off"
  HINT "interval.contains")
rt_mistake(CHAPTER 02 NAME textbook_discriminant FILE sphere.cpp
  REPLACE "const real discriminant = a * ((r - l_length) * (r + l_length));"
          "const real discriminant = b * b - a * (glm::dot(f, f) - r_squared);"
  TEST "a small sphere far away: hit or miss is decided right over the whole silhouette"
  HINT "Hearn and Baker")
rt_mistake(CHAPTER 02 NAME plain_c FILE sphere.cpp
  REPLACE "c = power_of_point(ray.origin, sphere.center, sphere.radius, -p.size_exponent);" "c = f_squared - r_squared;"
  TEST "a ray that starts a hair off the surface hits it at the right tiny distance"
  HINT "power_of_point")
rt_mistake(CHAPTER 02 NAME cancelling_roots FILE sphere.cpp
  REPLACE "real t_near = q / a;" "real t_near = (-b - std::sqrt(discriminant)) / a;"
          "real t_far = q != 0 ? c / q : t_near;" "real t_far = (-b + std::sqrt(discriminant)) / a;"
  TEST "a huge sphere as the ground, seen from close by, is hit at the right distance"
  HINT "without cancellation")
rt_mistake(CHAPTER 02 NAME no_scaling FILE sphere.cpp
  REPLACE "if (a > k_unscaled_min_square" "if (true || a > k_unscaled_min_square"
  TEST "a sphere 1e144 large or 1e-144 small, along a direction up to 1e141 long or 1e-301 short, is hit as at unit size"
  HINT "what the page's formula gives unscaled")
rt_mistake(CHAPTER 02 NAME scaled_t_returned FILE sphere.cpp
  REPLACE "return scaled ? std::ldexp(t_solved, p.t_exponent) : t_solved;" "return t_solved;"
  TEST "a sphere 1e144 large or 1e-144 small, along a direction up to 1e141 long or 1e-301 short, is hit as at unit size"
  HINT "the scaled problem's t'")
