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
  REPLACE "if (!(determinant != 0) || !std::isfinite(determinant))
    return std::nullopt;"
          "if (!(std::abs(determinant) > 1e-6) || !std::isfinite(determinant)) return std::nullopt;"
  TEST "tiny and huge triangles are hit where they should be: no absolute epsilon"
  HINT "absolute epsilon")
rt_mistake(CHAPTER 05 NAME no_scaling FILE triangle_barycentric.cpp
  REPLACE "if (mode == Mode::fast && !sure(w_a, w_b, w_c, determinant))
    return solve_checked(ray, triangle, interval);" ""
          "if (mode == Mode::fast && !in_range(d, a, b, c, edge_size(triangle)))
    return solve_checked(ray, triangle, interval);" ""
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
rt_mistake(CHAPTER 05 NAME weights_negated FILE triangle_barycentric.cpp
  REPLACE "vec3(w_a, w_b, w_c) / determinant}" "vec3(w_a, w_b, w_c) / -determinant}"
  TEST "Cramer's rule finds t, the point, the normal and the weights of a hit"
  HINT "your weights are the right ones negated")
rt_mistake(CHAPTER 05 NAME weights_swapped FILE triangle_barycentric.cpp
  REPLACE "vec3(w_a, w_b, w_c) / determinant}" "vec3(w_b, w_a, w_c) / determinant}"
  TEST "Cramer's rule finds t, the point, the normal and the weights of a hit"
  HINT "your weights of a and b are swapped")
rt_mistake(CHAPTER 05 NAME weights_not_divided FILE triangle_barycentric.cpp
  REPLACE "vec3(w_a, w_b, w_c) / determinant}" "vec3(w_a, w_b, w_c)}"
  TEST "Cramer's rule finds t, the point, the normal and the weights of a hit"
  HINT "your weights are w_a, w_b, w_c themselves")
rt_mistake(CHAPTER 05 NAME front_face_inverted FILE triangle_barycentric.cpp
  REPLACE "unit_vector_of(n), approach < 0," "unit_vector_of(n), approach > 0,"
  TEST "Cramer's rule finds t, the point, the normal and the weights of a hit"
  HINT "your front_face is inverted")
rt_mistake(CHAPTER 05 NAME back_normal_flipped FILE triangle_barycentric.cpp
  REPLACE "unit_vector_of(n), approach < 0," "approach < 0 ? unit_vector_of(n) : -unit_vector_of(n), approach < 0,"
  TEST "a triangle behind the ray is missed, one seen from behind shows its back face"
  HINT "your normal of a back face points towards the ray")
rt_mistake(CHAPTER 05 NAME strict_edges FILE triangle_barycentric.cpp
  REPLACE "const bool some_negative = w_a < 0 || w_b < 0 || w_c < 0;" "const bool some_negative = w_a <= 0 || w_b <= 0 || w_c <= 0;"
          "const bool some_positive = w_a > 0 || w_b > 0 || w_c > 0;" "const bool some_positive = w_a >= 0 || w_b >= 0 || w_c >= 0;"
  TEST "a ray aimed exactly at a corner or at the middle of an edge hits, with that point's weights"
  HINT "refuses a w of exactly 0")
rt_mistake(CHAPTER 05 NAME strict_edges_leak FILE triangle_barycentric.cpp
  REPLACE "const bool some_negative = w_a < 0 || w_b < 0 || w_c < 0;" "const bool some_negative = w_a <= 0 || w_b <= 0 || w_c <= 0;"
          "const bool some_positive = w_a > 0 || w_b > 0 || w_c > 0;" "const bool some_positive = w_a >= 0 || w_b >= 0 || w_c >= 0;"
  TEST "watertight: rays from inside a closed icosphere aimed at vertices and edges all hit (Cramer)"
  HINT "refuses a w of exactly 0")
rt_mistake(CHAPTER 05 NAME t_plain_dot FILE triangle_barycentric.cpp
  REPLACE "const real approach = dot_adaptive(n, d);" "const real approach = glm::dot(n, d);"
          "const real t_solved = dot_adaptive(n, a) / approach;" "const real t_solved = glm::dot(n, a) / approach;"
  TEST "a ray that starts just above a large triangle, far from its corners, finds t to 12 digits"
  HINT "your t is what glm::dot gives")
rt_mistake(CHAPTER 05 NAME barycentric_height_kept FILE triangle_barycentric.cpp
  REPLACE "return glm::dot(n, glm::cross(v - u, w - u));"
          "const vec3 x = glm::cross(v - u, w - u); return std::copysign(glm::length(n) * glm::length(x), glm::dot(n, x));"
  TEST "a point off the plane gets the weights of its projection onto it"
  HINT "which grow with the point's height")
rt_mistake(CHAPTER 05 NAME barycentric_degenerate_accepted FILE triangle_barycentric.cpp
  REPLACE "if (!(area > 0) || !std::isfinite(area)) return std::nullopt;" ""
  TEST "a degenerate triangle has no barycentric coordinates"
  HINT "return std::nullopt when n.n is 0")
rt_mistake(CHAPTER 05 NAME barycentric_order_swapped FILE triangle_barycentric.cpp
  REPLACE "return vec3(alpha, beta, gamma);" "return vec3(beta, alpha, gamma);"
  TEST "the corners have weights (1,0,0), (0,1,0), (0,0,1) and the centroid a third each"
  HINT "your alpha and beta are swapped")
