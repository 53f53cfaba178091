# Chapter 08's typical mistakes, each an edit of the reference solution (see rt_mistake).
# TEST is the first test, in the order ctest runs them, that the mistake fails; its first
# hint must be the mistake's. docs/08_accuracy_vs_time.md#tests lists them.
rt_mistake(CHAPTER 08 NAME offset_always_along_n FILE spawn.cpp
  REPLACE "(glm::dot(d, n) > T(0) ? distance : -distance) * n" "distance * n"
  TEST "a transmitted ray starts below the surface"
  HINT "move to the side d points to")
rt_mistake(CHAPTER 08 NAME no_step_past_rounding FILE spawn.cpp
  REPLACE "for (int i = 0; i < 3; ++i) {" "for (int i = 0; i < 0; ++i) {"
  TEST "the offset is how far the error box reaches along the normal"
  HINT "rounded back towards p and you stopped there")
rt_mistake(CHAPTER 08 NAME signed_dot FILE spawn.cpp
  REPLACE "const T distance = glm::dot(glm::abs(n), error);" "const T distance = glm::dot(n, error);"
  TEST "a ray leaving the surface starts on its side, beyond the error box"
  HINT "your distance is dot\\(n, error\\)")
rt_mistake(CHAPTER 08 NAME error_length FILE spawn.cpp
  REPLACE "const T distance = glm::dot(glm::abs(n), error);" "const T distance = glm::length(error);"
  TEST "the offset is how far the error box reaches along the normal"
  HINT "the length of the error vector")
rt_mistake(CHAPTER 08 NAME step_wrong_way FILE spawn.cpp
  REPLACE "if (offset[i] > T(0)) origin[i] = std::nextafter(origin[i], std::numeric_limits<T>::infinity());"
          "if (offset[i] > T(0)) origin[i] = std::nextafter(origin[i], -std::numeric_limits<T>::infinity());"
          "else if (offset[i] < T(0)) origin[i] = std::nextafter(origin[i], -std::numeric_limits<T>::infinity());"
          "else if (offset[i] < T(0)) origin[i] = std::nextafter(origin[i], std::numeric_limits<T>::infinity());"
  TEST "a ray leaving the surface starts on its side, beyond the error box"
  HINT "stepped towards the surface")
rt_mistake(CHAPTER 08 NAME step_every_coordinate FILE spawn.cpp
  REPLACE "if (offset[i] > T(0)) origin[i]" "if (offset[i] >= T(0)) origin[i]"
  TEST "rounding cannot undo the offset: the origin moves at least one step"
  HINT "you stepped coordinates the offset did not move")
rt_mistake(CHAPTER 08 NAME side_reversed FILE spawn.cpp
  REPLACE "(glm::dot(d, n) > T(0) ? distance : -distance) * n" "(glm::dot(d, n) < T(0) ? distance : -distance) * n"
  TEST "a ray leaving the surface starts on its side, beyond the error box"
  HINT "the side d points away from")

# --- The offset's size: the error box's reach halved, doubled or taken the wrong way ---------
rt_mistake(CHAPTER 08 NAME half_the_box FILE spawn.cpp
  REPLACE "const T distance = glm::dot(glm::abs(n), error);" "const T distance = glm::dot(glm::abs(n), error) / T(2);"
  TEST "a ray leaving the surface starts on its side, beyond the error box"
  HINT "your distance is dot\\(\\|n\\|, error\\) / 2, half the box's reach")
rt_mistake(CHAPTER 08 NAME largest_error_component FILE spawn.cpp
  REPLACE "const T distance = glm::dot(glm::abs(n), error);" "const T distance = std::max(error.x, std::max(error.y, error.z));"
  TEST "a ray leaving the surface starts on its side, beyond the error box"
  HINT "your distance is the largest error component")
rt_mistake(CHAPTER 08 NAME abs_outside_dot FILE spawn.cpp
  REPLACE "const T distance = glm::dot(glm::abs(n), error);" "const T distance = std::abs(glm::dot(n, error));"
  TEST "a ray leaving the surface starts on its side, beyond the error box"
  HINT "the \\|.\\| outside the dot")
rt_mistake(CHAPTER 08 NAME side_test_inclusive FILE spawn.cpp
  REPLACE "glm::dot(d, n) > T(0) ? distance" "glm::dot(d, n) >= T(0) ? distance"
  TEST "a ray along the surface (d . n = 0 exactly) starts below it: d . n > 0 is strict"
  HINT "for d . n = 0 exactly your origin moved along \\+n")
rt_mistake(CHAPTER 08 NAME offset_along_d FILE spawn.cpp
  REPLACE "(glm::dot(d, n) > T(0) ? distance : -distance) * n;" "(glm::dot(d, n) > T(0) ? distance : -distance) * d;"
  TEST "a ray leaving the surface starts on its side, beyond the error box"
  HINT "your origin moved along d, the ray's direction")
rt_mistake(CHAPTER 08 NAME step_by_normal_sign FILE spawn.cpp
  REPLACE "if (offset[i] > T(0)) origin[i]" "if (n[i] > T(0)) origin[i]"
          "else if (offset[i] < T(0)) origin[i]" "else if (n[i] < T(0)) origin[i]"
  TEST "a transmitted ray starts below the surface"
  HINT "you stepped by the sign of n_i, not of offset_i")
rt_mistake(CHAPTER 08 NAME step_loop_off_by_one FILE spawn.cpp
  REPLACE "for (int i = 0; i < 3; ++i) {" "for (int i = 0; i < 2; ++i) {"
  TEST "the offset is how far the error box reaches along the normal"
  HINT "your z .* not stepped on")
rt_mistake(CHAPTER 08 NAME distance_in_float FILE spawn.cpp
  REPLACE "const T distance = glm::dot(glm::abs(n), error);" "const T distance = T(float(glm::dot(glm::abs(n), error)));"
  TEST "the offset is how far the error box reaches along the normal"
  HINT "rounded to float")
rt_mistake(CHAPTER 08 NAME error_sum FILE spawn.cpp
  REPLACE "const T distance = glm::dot(glm::abs(n), error);" "const T distance = error.x + error.y + error.z;"
  TEST "a ray leaving the surface starts on its side, beyond the error box"
  HINT "error_x \\+ error_y \\+ error_z, the \\|n_i\\| left out")
rt_mistake(CHAPTER 08 NAME reach_along_d FILE spawn.cpp
  REPLACE "const T distance = glm::dot(glm::abs(n), error);" "const T distance = glm::dot(glm::abs(d), error);"
  TEST "a ray leaving the surface starts on its side, beyond the error box"
  HINT "your distance is dot\\(\\|d\\|, error\\)")
rt_mistake(CHAPTER 08 NAME origin_minus_offset FILE spawn.cpp
  REPLACE "V3<T> origin = p + offset;" "V3<T> origin = p - offset;"
  TEST "a ray leaving the surface starts on its side, beyond the error box"
  HINT "your origin is p - offset")
rt_mistake(CHAPTER 08 NAME zero_offset_stepped_down FILE spawn.cpp
  REPLACE "else if (offset[i] < T(0)) origin[i]" "else origin[i]"
  TEST "rounding cannot undo the offset: the origin moves at least one step"
  HINT "moved by a step although offset_y = 0")
rt_mistake(CHAPTER 08 NAME step_loop_skips_x FILE spawn.cpp
  REPLACE "for (int i = 0; i < 3; ++i) {" "for (int i = 1; i < 3; ++i) {"
  TEST "rounding cannot undo the offset: the origin moves at least one step"
  HINT "your x .* not stepped on")
rt_mistake(CHAPTER 08 NAME step_from_p FILE spawn.cpp
  REPLACE "if (offset[i] > T(0)) origin[i] = std::nextafter(origin[i],"
          "if (offset[i] > T(0)) origin[i] = std::nextafter(p[i],"
          "else if (offset[i] < T(0)) origin[i] = std::nextafter(origin[i],"
          "else if (offset[i] < T(0)) origin[i] = std::nextafter(p[i],"
  TEST "a ray leaving the surface starts on its side, beyond the error box"
  HINT "you stepped p_i, not p_i \\+ offset_i")

# --- The step past the surface: by epsilon, by an ulp the wrong way, on the wrong components ---
rt_mistake(CHAPTER 08 NAME step_by_epsilon FILE spawn.cpp
  REPLACE "origin[i] = std::nextafter(origin[i], std::numeric_limits<T>::infinity());"
          "origin[i] += std::numeric_limits<T>::epsilon();"
          "origin[i] = std::nextafter(origin[i], -std::numeric_limits<T>::infinity());"
          "origin[i] -= std::numeric_limits<T>::epsilon();"
  TEST "rounding cannot undo the offset: the origin moves at least one step"
  HINT "you stepped by \\+-epsilon")
rt_mistake(CHAPTER 08 NAME no_offset_inward FILE spawn.cpp
  REPLACE "(glm::dot(d, n) > T(0) ? distance : -distance)" "(glm::dot(d, n) > T(0) ? distance : T(0))"
  TEST "a transmitted ray starts below the surface"
  HINT "where d . n <= 0 .* your origin is p itself")
rt_mistake(CHAPTER 08 NAME grazing_returns_p FILE spawn.cpp
  REPLACE "const T distance = glm::dot(glm::abs(n), error);"
          "if (glm::dot(d, n) == T(0)) return p; const T distance = glm::dot(glm::abs(n), error);"
  TEST "a ray along the surface (d . n = 0 exactly) starts below it: d . n > 0 is strict"
  HINT "for d . n = 0 exactly your origin is p itself")
rt_mistake(CHAPTER 08 NAME step_if_moved FILE spawn.cpp
  REPLACE "if (offset[i] > T(0))" "if (origin[i] > p[i])"
          "else if (offset[i] < T(0))" "else if (origin[i] < p[i])"
  TEST "rounding cannot undo the offset: the origin moves at least one step"
  HINT "not stepped on: step every coordinate the offset moved")
rt_mistake(CHAPTER 08 NAME error_as_relative FILE spawn.cpp
  REPLACE "const T distance = glm::dot(glm::abs(n), error);"
          "const T distance = glm::dot(glm::abs(n), error) * glm::length(p);"
  TEST "a ray leaving the surface starts on its side, beyond the error box"
  HINT "dot\\(\\|n\\|, error\\) times \\|p\\|")
rt_mistake(CHAPTER 08 NAME grazing_by_sign FILE spawn.cpp
  REPLACE "(glm::dot(d, n) > T(0) ? distance : -distance) * n" "glm::sign(glm::dot(d, n)) * distance * n"
  TEST "a ray along the surface (d . n = 0 exactly) starts below it: d . n > 0 is strict"
  HINT "glm::sign\\(d . n\\) = 0")
rt_mistake(CHAPTER 08 NAME n_squared FILE spawn.cpp
  REPLACE "const T distance = glm::dot(glm::abs(n), error);" "const T distance = glm::dot(n * n, error);"
  TEST "a ray leaving the surface starts on its side, beyond the error box"
  HINT "dot\\(n \\* n, error\\)")
rt_mistake(CHAPTER 08 NAME always_along_minus_n FILE spawn.cpp
  REPLACE "(glm::dot(d, n) > T(0) ? distance : -distance) * n" "-distance * n"
  TEST "a ray leaving the surface starts on its side, beyond the error box"
  HINT "along -n for every d")
rt_mistake(CHAPTER 08 NAME origin_without_p FILE spawn.cpp
  REPLACE "V3<T> origin = p + offset;" "V3<T> origin = offset;"
  TEST "a ray leaving the surface starts on its side, beyond the error box"
  HINT "the offset alone, p left out")
rt_mistake(CHAPTER 08 NAME step_before_adding FILE spawn.cpp
  REPLACE "V3<T> origin = p + offset;" "V3<T> origin = p;" "return origin;" "return origin + offset;"
  TEST "rounding cannot undo the offset: the origin moves at least one step"
  HINT "you stepped p, then added the offset")

# --- An offset eps times too small (told from a stepped p by a probe with p_x = 0), wrong
# quantities in the reach, and a step in float ----------------------------------------------
rt_mistake(CHAPTER 08 NAME reach_times_epsilon FILE spawn.cpp
  REPLACE "const T distance = glm::dot(glm::abs(n), error);" "const T distance = glm::dot(glm::abs(n), error) * std::numeric_limits<T>::epsilon();"
  TEST "a ray leaving the surface starts on its side, beyond the error box"
  HINT "your distance is dot\\(\\|n\\|, error\\) times epsilon")
rt_mistake(CHAPTER 08 NAME reach_of_p FILE spawn.cpp
  REPLACE "const T distance = glm::dot(glm::abs(n), error);" "const T distance = glm::dot(glm::abs(n), glm::abs(p));"
  TEST "a ray leaving the surface starts on its side, beyond the error box"
  HINT "your distance is dot\\(\\|n\\|, \\|p\\|\\)")
rt_mistake(CHAPTER 08 NAME error_squared FILE spawn.cpp
  REPLACE "const T distance = glm::dot(glm::abs(n), error);" "const T distance = glm::dot(glm::abs(n), error * error);"
  TEST "a ray leaving the surface starts on its side, beyond the error box"
  HINT "each error_i squared")
rt_mistake(CHAPTER 08 NAME step_up_in_float FILE spawn.cpp
  REPLACE "origin[i] = std::nextafter(origin[i], std::numeric_limits<T>::infinity());"
          "origin[i] = T(std::nextafter(float(origin[i]), std::numeric_limits<float>::infinity()));"
  TEST "a ray leaving the surface starts on its side, beyond the error box"
  HINT "is one float step from p_.* the step is taken in float")
rt_mistake(CHAPTER 08 NAME distance_power_of_two_off FILE spawn.cpp
  REPLACE "const T distance = glm::dot(glm::abs(n), error);" "const T distance = glm::dot(glm::abs(n), error) / T(1024);"
  TEST "a ray leaving the surface starts on its side, beyond the error box"
  HINT "your distance is 2\\^-10 times dot\\(\\|n\\|, error\\)")

# --- From the blind audit of chapters 05-08 (issue 15): the tests of whole renders ------------
rt_mistake(CHAPTER 08 NAME side_inverted FILE spawn.cpp
  REPLACE "glm::dot(d, n) > T(0) ? distance : -distance" "glm::dot(d, n) > T(0) ? -distance : distance"
  TEST "spawned rays never hit the sphere they leave, at any scale, in float and double"
  HINT "your origin moved along -n for d . n = 0.6")
rt_mistake(CHAPTER 08 NAME offset_along_d_in_pictures FILE spawn.cpp
  REPLACE "(glm::dot(d, n) > T(0) ? distance : -distance) * n;" "(glm::dot(d, n) > T(0) ? distance : -distance) * d;"
  TEST "with the error-bound offset the float picture at scale 1e4 is the long double one"
  HINT "your origin moved along d, the ray's direction")
