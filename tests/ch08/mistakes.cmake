# Chapter 08's typical mistakes, each an edit of the reference solution (see rt_mistake).
rt_mistake(CHAPTER 08 NAME offset_always_along_n FILE spawn.cpp
  REPLACE "(glm::dot(d, n) > T(0) ? distance : -distance) * n" "distance * n"
  TEST "a transmitted ray starts below the surface"
  HINT "move to the side d points to")
rt_mistake(CHAPTER 08 NAME no_step_past_rounding FILE spawn.cpp
  REPLACE "for (int i = 0; i < 3; ++i) {" "for (int i = 0; i < 0; ++i) {"
  TEST "rounding cannot undo the offset: the origin moves at least one step"
  HINT "rounded back towards p and you stopped there")
rt_mistake(CHAPTER 08 NAME signed_dot FILE spawn.cpp
  REPLACE "const T distance = glm::dot(glm::abs(n), error);" "const T distance = glm::dot(n, error);"
  TEST "the offset is how far the error box reaches along the normal"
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
  TEST "rounding cannot undo the offset: the origin moves at least one step"
  HINT "stepped towards the surface")
rt_mistake(CHAPTER 08 NAME step_every_coordinate FILE spawn.cpp
  REPLACE "if (offset[i] > T(0)) origin[i]" "if (offset[i] >= T(0)) origin[i]"
  TEST "rounding cannot undo the offset: the origin moves at least one step"
  HINT "you stepped coordinates the offset did not move")
rt_mistake(CHAPTER 08 NAME side_reversed FILE spawn.cpp
  REPLACE "(glm::dot(d, n) > T(0) ? distance : -distance) * n" "(glm::dot(d, n) < T(0) ? distance : -distance) * n"
  TEST "a ray leaving the surface starts on its side, beyond the error box"
  HINT "the side d points away from")
