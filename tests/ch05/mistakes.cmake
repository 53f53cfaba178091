# Chapter 05's typical mistakes, each an edit of the reference solution (see rt_mistake).
rt_mistake(CHAPTER 05 NAME determinant_sign FILE triangle_barycentric.cpp
  REPLACE "const real w_b = triple_product_adaptive(d, c, a);" "const real w_b = triple_product_adaptive(d, a, c);"
  TEST "Cramer's rule finds t, the point, the normal and the weights of a hit"
  HINT "sign error")
rt_mistake(CHAPTER 05 NAME no_beta_plus_gamma_check FILE triangle_barycentric.cpp
  REPLACE "const bool some_negative = w_a < 0 || w_b < 0 || w_c < 0;" "const bool some_negative = w_b < 0 || w_c < 0;"
          "const bool some_positive = w_a > 0 || w_b > 0 || w_c > 0;" "const bool some_positive = w_b > 0 || w_c > 0;"
  TEST "just inside each edge and vertex is a hit, just outside is not, from both sides"
  HINT "beta [+] gamma <= 1")
rt_mistake(CHAPTER 05 NAME negative_t_accepted FILE triangle_barycentric.cpp
  REPLACE "if (!interval.contains(t) || !std::isfinite(t)) return std::nullopt;"
          "if (!(t <= interval.max) || !std::isfinite(t)) return std::nullopt;"
  TEST "a triangle behind the ray is missed, one seen from behind shows its back face"
  HINT "behind the origin")
rt_mistake(CHAPTER 05 NAME unsigned_areas FILE triangle_barycentric.cpp
  REPLACE "return glm::dot(n, glm::cross(v - u, w - u));" "return glm::length(n) * glm::length(glm::cross(v - u, w - u));"
  TEST "a point outside the triangle gets a negative weight for the corner it is away from"
  HINT "SIGNED")
rt_mistake(CHAPTER 05 NAME plain_triple_products FILE triangle_barycentric.cpp
  REPLACE "const real w_a = triple_product_adaptive(d, b, c);" "const real w_a = glm::dot(d, glm::cross(b, c));"
          "const real w_b = triple_product_adaptive(d, c, a);" "const real w_b = glm::dot(d, glm::cross(c, a));"
          "const real w_c = triple_product_adaptive(d, a, b);" "const real w_c = glm::dot(d, glm::cross(a, b));"
  TEST "watertight: rays from inside a closed icosphere aimed at vertices and edges all hit (Cramer)"
  HINT "triple_product_adaptive")
rt_mistake(CHAPTER 05 NAME absolute_epsilon FILE triangle_barycentric.cpp
  REPLACE "if (!(determinant != 0) || !std::isfinite(determinant)) return std::nullopt;"
          "if (!(std::abs(determinant) > 1e-6) || !std::isfinite(determinant)) return std::nullopt;"
  TEST "tiny and huge triangles are hit where they should be: no absolute epsilon"
  HINT "absolute epsilon")
rt_mistake(CHAPTER 05 NAME no_scaling FILE triangle_barycentric.cpp
  REPLACE "if (mode == Mode::fast && !sure(w_a, w_b, w_c, determinant)) return solve_checked(ray, triangle, interval);" ""
          "if (mode == Mode::fast && !in_range(d, a, b, c, edge_size(triangle))) return solve_checked(ray, triangle, interval);" ""
  TEST "a triangle 1e144 large or 1e-271 small, along a direction up to 1e141 long or 1e-301 short, is hit as at unit size (Cramer)"
  HINT "what the page's formulas give unscaled")
rt_mistake(CHAPTER 05 NAME scaled_t_returned FILE triangle_barycentric.cpp
  REPLACE "const real t = mode == Mode::scaled ? std::ldexp(t_solved, scaling.t_exponent) : t_solved;" "const real t = t_solved;"
  TEST "a triangle 1e144 large or 1e-271 small, along a direction up to 1e141 long or 1e-301 short, is hit as at unit size (Cramer)"
  HINT "the scaled problem's t'")
rt_mistake(CHAPTER 05 NAME barycentric_no_scaling FILE triangle_barycentric.cpp
  REPLACE "if (unscaled(size)) {" "if (true) {"
  TEST "barycentric coordinates in a triangle 1e144 large or 1e-271 small are those at unit size"
  HINT "n.n is about [|]edge[|]")
