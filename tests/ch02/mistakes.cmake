# Chapter 02's typical mistakes, each an edit of the reference solution (see rt_mistake).
# The table in docs/02_sphere.md ("Testing your work") lists them with their tests and hints.
set(ch02_centre "a ray aimed at the centre hits the near side at its distance minus the radius")
set(ch02_range "a sphere 1e144 large or 1e-144 small, along a direction up to 1e141 long or 1e-301 short, is hit as at unit size")
set(ch02_hit "Hit hit{to_world(t_solved), sphere.centre + sphere.radius * normal, normal, entering};")
set(ch02_problem "Problem problem{ray.origin - sphere.centre, ray.direction, sphere.radius};")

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
  REPLACE "${ch02_problem}" "Problem problem{sphere.centre - ray.origin, ray.direction, sphere.radius};"
  TEST "${ch02_centre}"
  HINT "what f = c - o gives")
rt_mistake(CHAPTER 02 NAME a_is_one FILE sphere.cpp
  REPLACE "const real a = glm::dot(d, d);" "const real a = 1;"
  TEST "${ch02_centre}"
  HINT "what a = 1 gives")
rt_mistake(CHAPTER 02 NAME direction_normalized FILE sphere.cpp
  REPLACE "${ch02_problem}" "Problem problem{ray.origin - sphere.centre, glm::normalize(ray.direction), sphere.radius};"
  TEST "${ch02_centre}"
  HINT "measured along the normalized direction")

# --- Which root -------------------------------------------------------------------------------
rt_mistake(CHAPTER 02 NAME far_root FILE sphere.cpp
  REPLACE "if (t_near > t_far) std::swap(t_near, t_far);" "if (t_near < t_far) std::swap(t_near, t_far);"
  TEST "${ch02_centre}"
  HINT "take the NEAR root")
rt_mistake(CHAPTER 02 NAME negative_t_accepted FILE sphere.cpp
  REPLACE "if (interval.contains(to_world(t_near))) {" "if (to_world(t_near) <= interval.max) {"
          "if (b > 0 && interval.min >= 0 && f_squared > k_clear_miss * r_squared) return std::nullopt;" ""
  TEST "a ray that starts inside the sphere hits the far side from within"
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
  REPLACE "${ch02_hit}" "Hit hit{to_world(t_solved), sphere.centre + sphere.radius * normal, f + t_solved * d, entering};"
  TEST "${ch02_centre}"
  HINT "the normal must have unit length")
rt_mistake(CHAPTER 02 NAME normal_inward FILE sphere.cpp
  REPLACE "${ch02_hit}" "Hit hit{to_world(t_solved), sphere.centre + sphere.radius * normal, -normal, entering};"
  TEST "${ch02_centre}"
  HINT "your normal points inward")
rt_mistake(CHAPTER 02 NAME normal_from_unprojected_point FILE sphere.cpp
  REPLACE "${ch02_hit}"
          "Hit hit{to_world(t_solved), ray.origin + to_world(t_solved) * ray.direction, (ray.origin + to_world(t_solved) * ray.direction - sphere.centre) / sphere.radius, entering};"
  TEST "random rays at every scale: hits lie on the surface, normals face out, t is the nearest"
  HINT "p carries the rounding error")
rt_mistake(CHAPTER 02 NAME front_face_flipped FILE sphere.cpp
  REPLACE "${ch02_hit}" "Hit hit{to_world(t_solved), sphere.centre + sphere.radius * normal, normal, !entering};"
  TEST "${ch02_centre}"
  HINT "your front_face is the opposite")

# --- The hard cases ---------------------------------------------------------------------------
rt_mistake(CHAPTER 02 NAME textbook_discriminant FILE sphere.cpp
  REPLACE "const real discriminant = a * ((r - l_length) * (r + l_length));"
          "const real discriminant = b * b - a * (glm::dot(f, f) - r_squared);"
  TEST "a small sphere far away: hit or miss is decided right over the whole silhouette"
  HINT "the textbook discriminant gives")
rt_mistake(CHAPTER 02 NAME plain_c FILE sphere.cpp
  REPLACE "c = power_of_point(ray.origin, sphere.centre, sphere.radius, -p.size_exponent);" "c = f_squared - r_squared;"
  TEST "a ray that starts a hair off the surface hits it at the right tiny distance"
  HINT "what the plain c")
rt_mistake(CHAPTER 02 NAME cancelling_roots FILE sphere.cpp
  REPLACE "real t_near = q / a;" "real t_near = (-b - std::sqrt(discriminant)) / a;"
          "real t_far = q != 0 ? c / q : t_near;" "real t_far = (-b + std::sqrt(discriminant)) / a;"
  TEST "a ray that starts a hair off the surface hits it at the right tiny distance"
  HINT "what the cancelling roots give")
rt_mistake(CHAPTER 02 NAME no_scaling FILE sphere.cpp
  REPLACE "if (a > k_unscaled_min_square" "if (true || a > k_unscaled_min_square"
  TEST "${ch02_range}"
  HINT "what the page's formula gives unscaled")
rt_mistake(CHAPTER 02 NAME scaled_t_returned FILE sphere.cpp
  REPLACE "return scaled ? std::ldexp(t_solved, p.t_exponent) : t_solved;" "return t_solved;"
  TEST "${ch02_range}"
  HINT "the scaled problem's t'")

# --- The inside case, the front face, the roots' order ---------------------------------------
rt_mistake(CHAPTER 02 NAME inside_front_face_true FILE sphere.cpp
  REPLACE "t_solved = t_far; entering = false;" "t_solved = t_far; entering = true;"
  TEST "a ray that starts inside the sphere hits the far side from within"
  HINT "your front_face is true where the ray leaves")
rt_mistake(CHAPTER 02 NAME press_sign_reversed FILE sphere.cpp
  REPLACE "std::copysign(std::sqrt(discriminant), b)" "std::copysign(std::sqrt(discriminant), -b)"
  TEST "a ray that starts a hair off the surface hits it at the right tiny distance"
  HINT "what the cancelling roots give")
rt_mistake(CHAPTER 02 NAME near_root_open_ends FILE sphere.cpp
  REPLACE "if (interval.contains(to_world(t_near))) {"
          "if (to_world(t_near) > interval.min && to_world(t_near) < interval.max) {"
  TEST "the interval's ends decide: open ends exclude, closed ends include, a far end cuts off"
  HINT "treats a closed end of the interval as open")
rt_mistake(CHAPTER 02 NAME radius_not_checked FILE sphere.cpp
  REPLACE "if (!(sphere.radius > 0) || !(magnitude" "if (!(magnitude"
  TEST "NaN, infinity and degenerate spheres give a miss, never a NaN hit"
  HINT "check the input first \\(radius > 0")
rt_mistake(CHAPTER 02 NAME sqrt_in_float FILE sphere.cpp
  REPLACE "const real l_length = std::sqrt(l_squared);" "const real l_length = std::sqrt(float(l_squared));"
  TEST "a ray that starts inside the sphere hits the far side from within"
  HINT "right to only about 7 digits .*computed in float")
rt_mistake(CHAPTER 02 NAME early_miss_sign FILE sphere.cpp
  REPLACE "if (b > 0 && interval.min >= 0" "if (b < 0 && interval.min >= 0"
  TEST "${ch02_centre}"
  HINT "a miss for a ray coming towards the sphere")
rt_mistake(CHAPTER 02 NAME clear_miss_r_not_squared FILE sphere.cpp
  REPLACE "if (l_squared > k_clear_miss * r_squared) return std::nullopt;"
          "if (l_squared > k_clear_miss * r) return std::nullopt;"
  TEST "a ray tangent to the sphere touches it once"
  HINT "the clear-miss test \\|l\\|\\^2 > r gives")
rt_mistake(CHAPTER 02 NAME discriminant_without_a FILE sphere.cpp
  REPLACE "const real discriminant = a * ((r - l_length) * (r + l_length));"
          "const real discriminant = (r - l_length) * (r + l_length);"
  TEST "${ch02_centre}"
  HINT "D' without its factor a")

# --- More of the same kinds: the stable form's steps, the interval, the scaling -----------------
rt_mistake(CHAPTER 02 NAME discriminant_times_4 FILE sphere.cpp
  REPLACE "const real discriminant = a * ((r - l_length) * (r + l_length));"
          "const real discriminant = 4 * a * ((r - l_length) * (r + l_length));"
  TEST "${ch02_centre}"
  HINT "a discriminant 4 times too large")
rt_mistake(CHAPTER 02 NAME l_sign FILE sphere.cpp
  REPLACE "const vec3 l = f - (b / a) * d;" "const vec3 l = f + (b / a) * d;"
  TEST "${ch02_centre}"
  HINT "what l = f \\+ \\(f.d / d.d\\) d gives")
rt_mistake(CHAPTER 02 NAME l_without_a FILE sphere.cpp
  REPLACE "const vec3 l = f - (b / a) * d;" "const vec3 l = f - b * d;"
  TEST "${ch02_centre}"
  HINT "what l = f - \\(f.d\\) d gives")
rt_mistake(CHAPTER 02 NAME c_r_not_squared FILE sphere.cpp
  REPLACE "real c = f_squared - r_squared;" "real c = f_squared - r;"
  TEST "${ch02_centre}"
  HINT "what c = f.f - r gives")
rt_mistake(CHAPTER 02 NAME roots_not_sorted FILE sphere.cpp
  REPLACE "if (t_near > t_far) std::swap(t_near, t_far);" ""
  TEST "${ch02_centre}"
  HINT "your t is the far root")
rt_mistake(CHAPTER 02 NAME interval_max_ignored FILE sphere.cpp
  REPLACE "interval.contains(to_world(t_near))" "(to_world(t_near) > interval.min)"
          "interval.contains(to_world(t_far))" "(to_world(t_far) > interval.min)"
  TEST "the interval's ends decide: open ends exclude, closed ends include, a far end cuts off"
  HINT "ignores the interval's far end")
rt_mistake(CHAPTER 02 NAME interval_closed_ends FILE sphere.cpp
  REPLACE "interval.contains(to_world(t_near))" "(to_world(t_near) >= interval.min && to_world(t_near) <= interval.max)"
          "interval.contains(to_world(t_far))" "(to_world(t_far) >= interval.min && to_world(t_far) <= interval.max)"
  TEST "the interval's ends decide: open ends exclude, closed ends include, a far end cuts off"
  HINT "treats an open end of the interval as closed")
rt_mistake(CHAPTER 02 NAME early_out_inside FILE sphere.cpp
  REPLACE "if (b > 0 && interval.min >= 0 && f_squared > k_clear_miss * r_squared) return std::nullopt;"
          "if (b > 0 && interval.min >= 0) return std::nullopt;"
  TEST "a ray that starts inside the sphere hits the far side from within"
  HINT "a miss for a ray from inside that moves away from the centre")
rt_mistake(CHAPTER 02 NAME early_out_any_interval FILE sphere.cpp
  REPLACE "if (b > 0 && interval.min >= 0 && f_squared" "if (b > 0 && f_squared"
  TEST "the interval's ends decide: open ends exclude, closed ends include, a far end cuts off"
  HINT "only when interval.min >= 0")
rt_mistake(CHAPTER 02 NAME t_exponent_reversed FILE sphere.cpp
  REPLACE "std::ldexp(problem.r, -m), m, m - k};" "std::ldexp(problem.r, -m), m, k - m};"
  TEST "${ch02_range}"
  HINT "is not scaled back right")
rt_mistake(CHAPTER 02 NAME interval_on_scaled_t FILE sphere.cpp
  REPLACE "interval.contains(to_world(t_near))" "interval.contains(t_near)"
          "interval.contains(to_world(t_far))" "interval.contains(t_far)"
  TEST "a hit farther than the largest double is a miss, and a short direction still hits"
  HINT "the interval decides: it holds the world's t")
rt_mistake(CHAPTER 02 NAME vieta_inverted FILE sphere.cpp
  REPLACE "real t_far = q != 0 ? c / q : t_near;" "real t_far = q != 0 ? q / c : t_near;"
  TEST "${ch02_centre}"
  HINT "what q / c for the second root gives")
rt_mistake(CHAPTER 02 NAME near_root_tested_as_far FILE sphere.cpp
  REPLACE "if (interval.contains(to_world(t_near))) {" "if (interval.contains(to_world(t_far))) {"
  TEST "a ray that starts inside the sphere hits the far side from within"
  HINT "lies outside the interval")

# --- The roots' special cases, the point, the scaled c ----------------------------------------
rt_mistake(CHAPTER 02 NAME q_sign_of_b_dropped FILE sphere.cpp
  REPLACE "const real q = -(b + std::copysign(std::sqrt(discriminant), b));"
          "const real q = -(b + std::sqrt(discriminant));"
  TEST "a ray that starts a hair off the surface hits it at the right tiny distance"
  HINT "what the cancelling roots give")
rt_mistake(CHAPTER 02 NAME q_zero_case_skipped FILE sphere.cpp
  REPLACE "real t_far = q != 0 ? c / q : t_near;" "real t_far = c / q;"
  TEST "a ray tangent at its own origin on the surface touches it there, entering"
  HINT "take t_far = t_near when q = 0")
rt_mistake(CHAPTER 02 NAME normal_faces_ray_inside FILE sphere.cpp
  REPLACE "${ch02_hit}" "Hit hit{to_world(t_solved), sphere.centre + sphere.radius * normal, entering ? normal : -normal, entering};"
  TEST "a ray that starts inside the sphere hits the far side from within"
  HINT "your normal points inward")
rt_mistake(CHAPTER 02 NAME point_radius_forgotten FILE sphere.cpp
  REPLACE "${ch02_hit}" "Hit hit{to_world(t_solved), sphere.centre + normal, normal, entering};"
  TEST "${ch02_centre}"
  HINT "your point is c \\+ n: the radius is left out")
rt_mistake(CHAPTER 02 NAME cancellation_test_absolute FILE sphere.cpp
  REPLACE "if (!(std::abs(c) > k_cancellation_ratio * f_squared))" "if (!(std::abs(c) > k_cancellation_ratio))"
  TEST "a ray that starts a hair off the surface hits it at the right tiny distance"
  HINT "what the plain c")
rt_mistake(CHAPTER 02 NAME power_of_point_exponent_sign FILE sphere.cpp
  REPLACE "c = power_of_point(ray.origin, sphere.centre, sphere.radius, -p.size_exponent);"
          "c = power_of_point(ray.origin, sphere.centre, sphere.radius, p.size_exponent);"
  TEST "${ch02_range}"
  HINT "power_of_point\\(o, c, r, \\+m\\)")

# --- Slips of single steps, named by the localisers (own outputs, both signs, the scaled point) --
rt_mistake(CHAPTER 02 NAME c_sign FILE sphere.cpp
  REPLACE "real c = f_squared - r_squared;" "real c = r_squared - f_squared;"
  TEST "${ch02_centre}"
  HINT "a sign of c gives: c = r\\^2 - f.f \\(reversed\\), or the other root as -c / q")
rt_mistake(CHAPTER 02 NAME q_minus_lost FILE sphere.cpp
  REPLACE "const real q = -(b + std::copysign(std::sqrt(discriminant), b));"
          "const real q = b + std::copysign(std::sqrt(discriminant), b);"
  TEST "${ch02_centre}"
  HINT "or a q that lost its minus")
rt_mistake(CHAPTER 02 NAME normal_centre_not_subtracted FILE sphere.cpp
  REPLACE "vec3 normal = glm::normalize(f + t_solved * d);"
          "vec3 normal = glm::normalize(ray.origin + t_solved * ray.direction);"
  TEST "${ch02_centre}"
  HINT "the centre is not subtracted")
rt_mistake(CHAPTER 02 NAME point_scaled_radius FILE sphere.cpp
  REPLACE "${ch02_hit}" "Hit hit{to_world(t_solved), sphere.centre + r * normal, normal, entering};"
  TEST "${ch02_range}"
  HINT "your point is c \\+ r' n with the scaled radius")
rt_mistake(CHAPTER 02 NAME t_finite_check_dropped FILE sphere.cpp
  REPLACE "if (!std::isfinite(hit.t) || !is_finite(hit.point)" "if (!is_finite(hit.point)"
  TEST "a hit farther than the largest double is a miss, and a short direction still hits"
  HINT "your t is infinite")

# --- issue 15: a mutation sweep's slips (one term of a line: a sign, a variable of the same type) ---
rt_mistake(CHAPTER 02 NAME c_plus_r_squared FILE sphere.cpp
  REPLACE "real c = f_squared - r_squared;" "real c = f_squared + r_squared;"
  TEST "a ray aimed at the centre hits the near side at its distance minus the radius"
  HINT "your t is what c = f.f . r.2 gives, a sign")
rt_mistake(CHAPTER 02 NAME f_plus_centre FILE sphere.cpp
  REPLACE "Problem problem{ray.origin - sphere.centre, ray.direction, sphere.radius};"
          "Problem problem{ray.origin + sphere.centre, ray.direction, sphere.radius};"
  TEST "a ray aimed at the centre hits the near side at its distance minus the radius"
  HINT "your answers are those of f = o . c")
rt_mistake(CHAPTER 02 NAME b_from_f_f FILE sphere.cpp
  REPLACE "const real b = glm::dot(f, d);" "const real b = glm::dot(f, f);"
  TEST "a ray aimed at the centre hits the near side at its distance minus the radius"
  HINT "your answers are those of b' = f.f")
rt_mistake(CHAPTER 02 NAME a_from_f_d FILE sphere.cpp
  REPLACE "const real a = glm::dot(d, d);\n  const real b = glm::dot(f, d);"
          "const real a = glm::dot(f, d);\n  const real b = glm::dot(f, d);"
  TEST "a ray aimed at the centre hits the near side at its distance minus the radius"
  HINT "your answers are those of a = f.d")
rt_mistake(CHAPTER 02 NAME l_times_a FILE sphere.cpp
  REPLACE "const vec3 l = f - (b / a) * d;" "const vec3 l = f - (b * a) * d;"
  TEST "a ray aimed at the centre hits the near side at its distance minus the radius"
  HINT "your answer is what l = f - .f.d . d.d. d gives")
rt_mistake(CHAPTER 02 NAME r_squared_is_r FILE sphere.cpp
  REPLACE "const real r_squared = r * r;\n  // Most rays" "const real r_squared = r;\n  // Most rays"
  TEST "a ray aimed at the centre hits the near side at its distance minus the radius"
  HINT "your answers are those of r.2 written r")
rt_mistake(CHAPTER 02 NAME radius_exponent_sign FILE sphere.cpp
  REPLACE "std::ldexp(problem.r, -m), m, m - k};" "std::ldexp(problem.r, m), m, m - k};"
  TEST "${ch02_range}"
  HINT "your answer is what r' = r 2.\\+m gives")
rt_mistake(CHAPTER 02 NAME direction_exponent_sign FILE sphere.cpp
  REPLACE "scale_by_power_of_two(problem.d, -k)" "scale_by_power_of_two(problem.d, k)"
  TEST "${ch02_range}"
  HINT "your answer is what d' = d 2.\\+k gives")

# --- The scale's exponent: from |f| alone, an origin at (or near) the centre breaks it ---------
rt_mistake(CHAPTER 02 NAME scale_m_from_f_only FILE sphere.cpp
  REPLACE "std::ilogb(std::max(largest_coordinate(problem.f), problem.r))" "std::ilogb(largest_coordinate(problem.f))"
  TEST "an eye at the centre of a huge sky sphere or of a tiny one hits it at the radius"
  HINT "a scale 2.m from .f. alone gives")
rt_mistake(CHAPTER 02 NAME t_scaled_back_by_m FILE sphere.cpp
  REPLACE "std::ldexp(t_solved, p.t_exponent)" "std::ldexp(t_solved, p.size_exponent)"
  TEST "an eye at the centre of a huge sky sphere or of a tiny one hits it at the radius"
  HINT "your t is t' 2.m, 2.k times the right one")
rt_mistake(CHAPTER 02 NAME radius_zero_only_refused FILE sphere.cpp
  REPLACE "if (!(sphere.radius > 0) ||" "if (sphere.radius == 0 ||"
  TEST "NaN, infinity and degenerate spheres give a miss, never a NaN hit"
  HINT "you return a hit for a negative radius; the check that refuses it")
