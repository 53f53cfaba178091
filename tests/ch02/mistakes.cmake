# Chapter 02's typical mistakes, each an edit of the reference solution (see rt_mistake).
# The table in docs/02_sphere.md ("Testing your work") lists them with their tests and hints.
set(ch02_centre "a ray aimed at the centre hits the near side at its distance minus the radius")
set(ch02_direction "the direction need not be unit length: t scales, the hit point does not")
set(ch02_normal "the normal is the outward unit vector at the hit point")
set(ch02_range "a sphere 1e144 large or 1e-144 small, along a direction up to 1e141 long or 1e-301 short, is hit as at unit size")
set(ch02_hit "Hit hit{to_world(t_solved), sphere.center + sphere.radius * normal, normal, entering};")
set(ch02_problem "Problem problem{ray.origin - sphere.center, ray.direction, sphere.radius};")

# --- The quadratic: factors 2, the form, signs ------------------------------------------------
rt_mistake(CHAPTER 02 NAME missing_factor_2 FILE sphere.cpp
  REPLACE "const real b = glm::dot(f, d);" "const real b = glm::dot(f, d) / 2;"
  TEST "${ch02_centre}"
  HINT "a lost factor 2 in b")
rt_mistake(CHAPTER 02 NAME half_b_with_full_b FILE sphere.cpp
  REPLACE "const real b = glm::dot(f, d);" "const real b = 2 * glm::dot(f, d);"
  TEST "${ch02_centre}"
  HINT "b = 2 f.d put into the half-b formulas")
rt_mistake(CHAPTER 02 NAME press_without_half FILE sphere.cpp
  REPLACE "const real q = -(b + std::copysign(std::sqrt(discriminant), b));"
          "const real q = -2 * (b + std::copysign(std::sqrt(discriminant), b));"
  TEST "${ch02_centre}"
  HINT "Press et al.'s q gives in the textbook form without its / 2")
rt_mistake(CHAPTER 02 NAME f_reversed FILE sphere.cpp
  REPLACE "${ch02_problem}" "Problem problem{sphere.center - ray.origin, ray.direction, sphere.radius};"
  TEST "a ray that starts inside the sphere hits the far side from within"
  HINT "what f = c - o gives")
rt_mistake(CHAPTER 02 NAME a_is_one FILE sphere.cpp
  REPLACE "const real a = glm::dot(d, d);" "const real a = 1;"
  TEST "${ch02_direction}"
  HINT "what a = 1 gives")
rt_mistake(CHAPTER 02 NAME direction_normalized FILE sphere.cpp
  REPLACE "${ch02_problem}" "Problem problem{ray.origin - sphere.center, glm::normalize(ray.direction), sphere.radius};"
  TEST "${ch02_direction}"
  HINT "measured along the normalized direction")

# --- Which root -------------------------------------------------------------------------------
rt_mistake(CHAPTER 02 NAME far_root FILE sphere.cpp
  REPLACE "if (t_near > t_far) std::swap(t_near, t_far);" "if (t_near < t_far) std::swap(t_near, t_far);"
  TEST "${ch02_centre}"
  HINT "take the NEAR root")
rt_mistake(CHAPTER 02 NAME negative_t_accepted FILE sphere.cpp
  REPLACE "if (interval.contains(to_world(t_near))) {" "if (to_world(t_near) <= interval.max) {"
          "if (b > 0 && interval.min >= 0 && f_squared > k_clear_miss * r_squared) return std::nullopt;" ""
  TEST "a sphere behind the ray is missed"
  HINT "a negative t is no hit")
rt_mistake(CHAPTER 02 NAME inside_missed FILE sphere.cpp
  REPLACE "} else if (interval.contains(to_world(t_far))) {" "} else if (false) {"
  TEST "a ray that starts inside the sphere hits the far side from within"
  HINT "take the far root")
rt_mistake(CHAPTER 02 NAME tangent_missed FILE sphere.cpp
  REPLACE "if (!(discriminant >= 0)) return std::nullopt;" "if (!(discriminant > 0)) return std::nullopt;"
  TEST "a ray tangent to the sphere touches it once"
  HINT "test D >= 0, not D > 0")
rt_mistake(CHAPTER 02 NAME interval_ignored FILE sphere.cpp
  REPLACE "interval.contains(to_world(t_near))" "(t_near > 0)" "interval.contains(to_world(t_far))" "(t_far > 0)"
  TEST "the interval's ends decide: open ends exclude, closed ends include, a far end cuts off"
  HINT "ignores the interval")

# --- The normal and front_face ------------------------------------------------------------------
rt_mistake(CHAPTER 02 NAME normal_not_normalized FILE sphere.cpp
  REPLACE "${ch02_hit}" "Hit hit{to_world(t_solved), sphere.center + sphere.radius * normal, f + t_solved * d, entering};"
  TEST "${ch02_normal}"
  HINT "the normal must have unit length")
rt_mistake(CHAPTER 02 NAME normal_inward FILE sphere.cpp
  REPLACE "${ch02_hit}" "Hit hit{to_world(t_solved), sphere.center + sphere.radius * normal, -normal, entering};"
  TEST "${ch02_normal}"
  HINT "your normal points inward")
rt_mistake(CHAPTER 02 NAME normal_from_unprojected_point FILE sphere.cpp
  REPLACE "${ch02_hit}"
          "Hit hit{to_world(t_solved), ray.origin + to_world(t_solved) * ray.direction, (ray.origin + to_world(t_solved) * ray.direction - sphere.center) / sphere.radius, entering};"
  TEST "random rays at every scale: hits lie on the surface, normals face out, t is the nearest"
  HINT "p carries the rounding error")
rt_mistake(CHAPTER 02 NAME front_face_flipped FILE sphere.cpp
  REPLACE "${ch02_hit}" "Hit hit{to_world(t_solved), sphere.center + sphere.radius * normal, normal, !entering};"
  TEST "${ch02_centre}"
  HINT "your front_face is the opposite")

# --- The hard cases ---------------------------------------------------------------------------
rt_mistake(CHAPTER 02 NAME textbook_discriminant FILE sphere.cpp
  REPLACE "const real discriminant = a * ((r - l_length) * (r + l_length));"
          "const real discriminant = b * b - a * (glm::dot(f, f) - r_squared);"
  TEST "a small sphere far away: hit or miss is decided right over the whole silhouette"
  HINT "the textbook discriminant gives")
rt_mistake(CHAPTER 02 NAME plain_c FILE sphere.cpp
  REPLACE "c = power_of_point(ray.origin, sphere.center, sphere.radius, -p.size_exponent);" "c = f_squared - r_squared;"
  TEST "a ray that starts a hair off the surface hits it at the right tiny distance"
  HINT "what the plain c")
rt_mistake(CHAPTER 02 NAME cancelling_roots FILE sphere.cpp
  REPLACE "real t_near = q / a;" "real t_near = (-b - std::sqrt(discriminant)) / a;"
          "real t_far = q != 0 ? c / q : t_near;" "real t_far = (-b + std::sqrt(discriminant)) / a;"
  TEST "a huge sphere as the ground, seen from close by, is hit at the right distance"
  HINT "what the cancelling roots give")
rt_mistake(CHAPTER 02 NAME no_scaling FILE sphere.cpp
  REPLACE "if (a > k_unscaled_min_square" "if (true || a > k_unscaled_min_square"
  TEST "${ch02_range}"
  HINT "what the page's formula gives unscaled")
rt_mistake(CHAPTER 02 NAME scaled_t_returned FILE sphere.cpp
  REPLACE "return scaled ? std::ldexp(t_solved, p.t_exponent) : t_solved;" "return t_solved;"
  TEST "${ch02_range}"
  HINT "the scaled problem's t'")
