# Chapter 04's typical mistakes, each an edit of the reference solution (see rt_mistake).
rt_mistake(CHAPTER 04 NAME dominant_axis_signed FILE triangle_implicit.cpp
  REPLACE "const vec3 m = glm::abs(normal);" "const vec3 m = normal;"
  TEST "the dominant axis is the one where the normal's absolute value is largest"
  HINT "compare |n.x|")
rt_mistake(CHAPTER 04 NAME wrong_axis_dropped FILE triangle_implicit.cpp
  REPLACE "const int axis = dominant_axis(plane.normal);" "const int axis = (dominant_axis(plane.normal) + 1) % 3;"
  TEST "a triangle standing upright is hit: the projection must drop the dominant axis"
  HINT "drop the axis along which")
rt_mistake(CHAPTER 04 NAME winding_dependent FILE triangle_implicit.cpp
  REPLACE "const real orientation = area > 0 ? 1 : -1;" "const real orientation = 1;"
  TEST "a 2D point is inside a triangle of either winding, on its edges too"
  HINT "do not assume counter-clockwise")
rt_mistake(CHAPTER 04 NAME no_margin FILE triangle_implicit.cpp
  REPLACE "if (!inside_triangle_2d(p, a, b, c, margin)) return std::nullopt;"
          "if (!inside_triangle_2d(p, a, b, c, 0)) return std::nullopt;"
  TEST "watertight: rays from inside a closed icosphere aimed at vertices and edges all hit"
  HINT "k_seam_margin_ulps")
rt_mistake(CHAPTER 04 NAME margin_not_scaled_by_edge FILE triangle_implicit.cpp
  REPLACE ">= -margin * glm::length(to - from);" ">= -margin;"
  TEST "a 2D point is inside a triangle of either winding, on its edges too"
  HINT "margin [*] |edge|")
rt_mistake(CHAPTER 04 NAME no_scaling FILE triangle_implicit.cpp
  REPLACE "if (!unscaled_product(size)) {" "if (false) {" "if (!unscaled_edge(size) && size > 0) {" "if (false) {"
          "if (!unscaled_product(dir_squared)) {" "if (false) {"
  TEST "a triangle 1e144 large or 1e-271 small, along a direction up to 1e141 long or 1e-301 short, is hit as at unit size"
  HINT "what the page's method gives unscaled")
