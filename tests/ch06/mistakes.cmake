# Chapter 06's typical mistakes, each an edit of the reference solution (see rt_mistake).
# The table in docs/06_minimal_tracer.md ("Testing your work") lists them with their tests and
# hints.
set(ch06_reflect "reflection: r = d - 2 (d.n) n, the angle in equals the angle out, in the plane of the ray and the normal")
set(ch06_reflect_length "reflection keeps the length of d: |r| = |d| for a direction of any length")
set(ch06_reflect_facing "reflection works whichever way the normal faces: n and -n give the same r")
set(ch06_snell "refraction obeys Snell's law n1 sin(theta1) = n2 sin(theta2), with a unit t in the plane of d and n, through the surface")
set(ch06_tir "total internal reflection: no refracted ray beyond the critical angle sin(theta_c) = 1 / eta, a unit t just before it")
set(ch06_shadow_ray "the shadow ray starts at the point and heads for the light's centre with a unit direction")
set(ch06_lit "lit is true exactly when the light is what the shadow ray hits first; another object first, or nothing, is a shadow")
set(ch06_shadow_scene "a point is in shadow only when an object lies between it and the light, not beyond the light, behind the point or beside the ray")
set(ch06_shade "the contest's shading formula: C = kd S incoming + ks CS + kt CT + kl S, products of colours per channel")
set(ch06_reflect_line "return d - (2 * glm::dot(d, n)) * n;")

# --- Exercise 1: reflection ----------------------------------------------------------------------
rt_mistake(CHAPTER 06 NAME reflect_sign FILE shading.cpp
  REPLACE "${ch06_reflect_line}" "return d + (2 * glm::dot(d, n)) * n;"
  TEST "${ch06_reflect}"
  HINT "the sign of the normal part is wrong")
rt_mistake(CHAPTER 06 NAME reflect_factor_2_lost FILE shading.cpp
  REPLACE "${ch06_reflect_line}" "return d - glm::dot(d, n) * n;"
  TEST "${ch06_reflect}"
  HINT "the factor 2 is lost")
rt_mistake(CHAPTER 06 NAME reflect_normalized FILE shading.cpp
  REPLACE "${ch06_reflect_line}" "return glm::normalize(d - (2 * glm::dot(d, n)) * n);"
  TEST "${ch06_reflect_length}"
  HINT "reflection keeps the length")
rt_mistake(CHAPTER 06 NAME reflect_assumes_facing FILE shading.cpp
  REPLACE "${ch06_reflect_line}" "return d + (2 * std::abs(glm::dot(d, n))) * n;"
  TEST "${ch06_reflect_facing}"
  HINT "right only when n faces against d")

# --- Exercise 2: refraction ----------------------------------------------------------------------
rt_mistake(CHAPTER 06 NAME eta_inverted FILE shading.cpp
  REPLACE "const real cos_out_squared = 1 - eta * eta * (1 - c * c);" "eta = 1 / eta; const real cos_out_squared = 1 - eta * eta * (1 - c * c);"
  TEST "${ch06_snell}"
  HINT "what 1 / eta gives")
rt_mistake(CHAPTER 06 NAME cos_sign FILE shading.cpp
  REPLACE "const real c = -glm::dot(d, n);" "const real c = glm::dot(d, n);"
  TEST "${ch06_snell}"
  HINT "what c = d.n gives")
rt_mistake(CHAPTER 06 NAME root_sign FILE shading.cpp
  REPLACE "return (eta * c - std::sqrt(cos_out_squared)) * n + eta * d;" "return (eta * c + std::sqrt(cos_out_squared)) * n + eta * d;"
  TEST "${ch06_snell}"
  HINT "the root enters with a minus")
rt_mistake(CHAPTER 06 NAME no_total_internal_reflection FILE shading.cpp
  REPLACE "if (!(cos_out_squared > 0)) return std::nullopt;" "if (!(cos_out_squared > 0)) return d;"
  TEST "${ch06_tir}"
  HINT "beyond the critical angle you return d")
rt_mistake(CHAPTER 06 NAME total_internal_reflection_not_tested FILE shading.cpp
  REPLACE "if (!(cos_out_squared > 0)) return std::nullopt;" ""
  TEST "${ch06_tir}"
  HINT "your t is NaN")

# --- Exercise 3: the shadow test -----------------------------------------------------------------
rt_mistake(CHAPTER 06 NAME shadow_ray_not_unit FILE shading.cpp
  REPLACE "first_hit({point, glm::normalize(light_centre - point)})" "first_hit({point, light_centre - point})"
  TEST "${ch06_shadow_ray}"
  HINT "is light_centre - point, not unit")
rt_mistake(CHAPTER 06 NAME shadow_ray_reversed FILE shading.cpp
  REPLACE "glm::normalize(light_centre - point)" "glm::normalize(point - light_centre)"
  TEST "${ch06_shadow_ray}"
  HINT "points away from the light")
rt_mistake(CHAPTER 06 NAME shadow_ray_from_the_origin FILE shading.cpp
  REPLACE "glm::normalize(light_centre - point)" "glm::normalize(light_centre)"
  TEST "${ch06_shadow_ray}"
  HINT "as seen from the world's origin")
rt_mistake(CHAPTER 06 NAME lit_when_nothing_hit FILE shading.cpp
  REPLACE "return hit && *hit == light;" "return !hit || *hit == light;"
  TEST "${ch06_lit}"
  HINT "you count a ray that hits nothing as lit")
rt_mistake(CHAPTER 06 NAME lit_when_anything_hit FILE shading.cpp
  REPLACE "return hit && *hit == light;" "return hit.has_value();"
  TEST "${ch06_shadow_scene}"
  HINT "you count any hit as lit")

# --- Exercise 4: the shading formula -------------------------------------------------------------
rt_mistake(CHAPTER 06 NAME luminous_term_missing FILE shading.cpp
  REPLACE "return surface.kl * s + surface.kd" "return surface.kd"
  TEST "${ch06_shade}"
  HINT "lacks the luminous term kl S")
rt_mistake(CHAPTER 06 NAME diffuse_not_tinted FILE shading.cpp
  REPLACE "surface.kd * (incoming * s)" "surface.kd * incoming"
  TEST "${ch06_shade}"
  HINT "without the surface's colour")
rt_mistake(CHAPTER 06 NAME mirror_tinted FILE shading.cpp
  REPLACE "surface.ks * reflected" "surface.ks * (reflected * s)"
  TEST "${ch06_shade}"
  HINT "a mirror does not tint")
rt_mistake(CHAPTER 06 NAME reflected_transmitted_swapped FILE shading.cpp
  REPLACE "surface.ks * reflected + surface.kt * transmitted" "surface.ks * transmitted + surface.kt * reflected"
  TEST "${ch06_shade}"
  HINT "reflected and transmitted swapped")

# --- Signs and terms of the reflection, the refraction and the lights ------------------------------
rt_mistake(CHAPTER 06 NAME reflect_negated FILE shading.cpp
  REPLACE "${ch06_reflect_line}" "return (2 * glm::dot(d, n)) * n - d;"
  TEST "${ch06_reflect}"
  HINT "your r is 2 .d.n. n - d, the mirror direction turned round")
rt_mistake(CHAPTER 06 NAME refract_eta_not_squared FILE shading.cpp
  REPLACE "1 - eta * eta * (1 - c * c)" "1 - eta * (1 - c * c)"
  TEST "${ch06_snell}"
  HINT "your root is sqrt.1 - eta .1 - c")
rt_mistake(CHAPTER 06 NAME refract_c_without_eta FILE shading.cpp
  REPLACE "return (eta * c - std::sqrt(cos_out_squared)) * n + eta * d;" "return (c - std::sqrt(cos_out_squared)) * n + eta * d;"
  TEST "${ch06_snell}"
  HINT "your t is eta d . .c - sqrt")
rt_mistake(CHAPTER 06 NAME ks_replaced_by_kd FILE shading.cpp
  REPLACE "surface.ks * reflected" "surface.kd * reflected"
  TEST "${ch06_shade}"
  HINT "your mirror term is kd CS, kd where ks belongs")
rt_mistake(CHAPTER 06 NAME kl_without_colour FILE shading.cpp
  REPLACE "return surface.kl * s +" "return radiance(surface.kl) +"
  TEST "${ch06_shade}"
  HINT "your luminous term is kl on every channel")

# --- issue 15: slips of kinds no list had (operands swapped, a step left out, a test inverted,
# --- an optional read unchecked, the wrong end of the shadow ray) -------------------------------
rt_mistake(CHAPTER 06 NAME reflect_d_n_swapped FILE shading.cpp
  REPLACE "${ch06_reflect_line}" "return n - (2 * glm::dot(d, n)) * d;"
  TEST "${ch06_reflect}"
  HINT "your r is n - 2 .d.n. d, d and n swapped")
rt_mistake(CHAPTER 06 NAME refract_sqrt_forgotten FILE shading.cpp
  REPLACE "return (eta * c - std::sqrt(cos_out_squared)) * n + eta * d;" "return (eta * c - cos_out_squared) * n + eta * d;"
  TEST "${ch06_snell}"
  HINT "the sqrt left out")
rt_mistake(CHAPTER 06 NAME tir_test_inverted FILE shading.cpp
  REPLACE "if (!(cos_out_squared > 0)) return std::nullopt;" "if (cos_out_squared > 0) return std::nullopt;"
  TEST "${ch06_snell}"
  HINT "the test of total internal reflection is the wrong way round")
rt_mistake(CHAPTER 06 NAME lit_reads_empty_hit FILE shading.cpp
  REPLACE "return hit && *hit == light;" "return hit.value() == light;"
  TEST "${ch06_lit}"
  HINT "your lit reads the value of first_hit's answer when it is std::nullopt")
rt_mistake(CHAPTER 06 NAME shadow_ray_starts_at_light FILE shading.cpp
  REPLACE "first_hit({point, glm::normalize(light_centre - point)})" "first_hit({light_centre, glm::normalize(light_centre - point)})"
  TEST "${ch06_shadow_ray}"
  HINT "your shadow ray starts at light_centre .its direction is right.")
# The mutation sweep of issue 15 (round 4): slips that only the property checks caught.
rt_mistake(CHAPTER 06 NAME refract_n_d_swapped FILE shading.cpp
  REPLACE "return (eta * c - std::sqrt(cos_out_squared)) * n + eta * d;" "return (eta * c - std::sqrt(cos_out_squared)) * d + eta * n;"
  TEST "refraction obeys Snell's law n1 sin(theta1) = n2 sin(theta2), with a unit t in the plane of d and n, through the surface"
  HINT "d and n in each other's place")
rt_mistake(CHAPTER 06 NAME refract_sin_squared_sign FILE shading.cpp
  REPLACE "const real cos_out_squared = 1 - eta * eta * (1 - c * c);" "const real cos_out_squared = 1 - eta * eta * (1 + c * c);"
  TEST "refraction obeys Snell's law n1 sin(theta1) = n2 sin(theta2), with a unit t in the plane of d and n, through the surface"
  HINT "a sign in sin\\^2[(]theta1[)]")
rt_mistake(CHAPTER 06 NAME shadow_ray_sum FILE shading.cpp
  REPLACE "glm::normalize(light_centre - point)" "glm::normalize(light_centre + point)"
  TEST "the shadow ray starts at the point and heads for the light's centre with a unit direction"
  HINT "normalize[(]light_centre [+] point[)]")

# --- From the blind audit of chapters 05-08 (issue 15): abs in the reflection, and the tests of
# whole pictures, each of which names the exercise the picture follows from ---------------------
rt_mistake(CHAPTER 06 NAME reflect_abs FILE shading.cpp
  REPLACE "${ch06_reflect_line}" "return d - (2 * std::abs(glm::dot(d, n))) * n;"
  TEST "${ch06_reflect}"
  HINT "your r is d - 2 \\|d.n\\| n")
rt_mistake(CHAPTER 06 NAME shade_ks_kt_swapped FILE shading.cpp
  REPLACE "surface.ks * reflected + surface.kt * transmitted" "surface.ks * transmitted + surface.kt * reflected"
  TEST "the specialised picture is bit for bit the picture with every effect on"
  HINT "this picture follows from your shade\\(\\) \\(exercise 4\\)")
rt_mistake(CHAPTER 06 NAME lit_from_light FILE shading.cpp
  REPLACE "first_hit({point, glm::normalize(light_centre - point)})" "first_hit({light_centre, glm::normalize(point - light_centre)})"
  TEST "a shadow ray is blocked by any kind of object between the point and the light"
  HINT "this picture follows from your lit\\(\\) \\(exercise 3\\)")
rt_mistake(CHAPTER 06 NAME refract_eta_not_on_d FILE shading.cpp
  REPLACE "* n + eta * d" "* n + d"
  TEST "the course tracer draws the contest's scenes as the minimal tracer does"
  HINT "this picture follows from your refract\\(\\) \\(exercise 2\\)")
rt_mistake(CHAPTER 06 NAME reflect_no_factor2 FILE shading.cpp
  REPLACE "${ch06_reflect_line}" "return d - glm::dot(d, n) * n;"
  TEST "the two tracers agree where spheres overlap, touch, nest, and hold the eye"
  HINT "this picture follows from your reflect\\(\\) \\(exercise 1\\)")
rt_mistake(CHAPTER 06 NAME refract_c_sign FILE shading.cpp
  REPLACE "const real c = -glm::dot(d, n)" "const real c = glm::dot(d, n)"
  TEST "rays that start inside glass, and deep ray trees, stay finite and non-negative"
  HINT "this picture follows from your refract\\(\\) \\(exercise 2\\)")
