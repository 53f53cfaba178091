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
# The areas and the weights' own terms: a length for a squared length, a corner for another.
rt_mistake(CHAPTER 05 NAME area_is_length FILE triangle_barycentric.cpp
  REPLACE "const real area = glm::dot(n, n);  // n . n = |n|^2" "const real area = glm::length(n);  // n . n = |n|^2"
  TEST "the corners have weights (1,0,0), (0,1,0), (0,0,1) and the centroid a third each"
  HINT "divide by n.n = [|]n[|]\\^2, not by [|]n[|]")
rt_mistake(CHAPTER 05 NAME beta_corners_swapped FILE triangle_barycentric.cpp
  REPLACE "const real beta = signed_area(triangle.a, point, triangle.c) / area;" "const real beta = signed_area(triangle.a, triangle.c, point) / area;"
  TEST "the corners have weights (1,0,0), (0,1,0), (0,0,1) and the centroid a third each"
  HINT "your beta has the wrong sign")
rt_mistake(CHAPTER 05 NAME barycentric_not_divided FILE triangle_barycentric.cpp
  REPLACE "const real alpha = signed_area(point, triangle.b, triangle.c) / area;" "const real alpha = signed_area(point, triangle.b, triangle.c);"
          "const real beta = signed_area(triangle.a, point, triangle.c) / area;" "const real beta = signed_area(triangle.a, point, triangle.c);"
          "const real gamma = signed_area(triangle.a, triangle.b, point) / area;" "const real gamma = signed_area(triangle.a, triangle.b, point);"
  TEST "the corners have weights (1,0,0), (0,1,0), (0,0,1) and the centroid a third each"
  HINT "the signed areas n.[(][(]v - u[)] x [(]w - u[)][)] themselves")
rt_mistake(CHAPTER 05 NAME t_sign_o_minus_a FILE triangle_barycentric.cpp
  REPLACE "const real t_solved = dot_adaptive(n, a) / approach;" "const real t_solved = -dot_adaptive(n, a) / approach;"
  TEST "Cramer's rule finds t, the point, the normal and the weights of a hit"
  HINT "your t is -n.[(]A - o[)] / n.d")
rt_mistake(CHAPTER 05 NAME t_origin_forgotten FILE triangle_barycentric.cpp
  REPLACE "const real t_solved = dot_adaptive(n, a) / approach;" "const real t_solved = dot_adaptive(n, triangle.a) / approach;"
  TEST "Cramer's rule finds t, the point, the normal and the weights of a hit"
  HINT "the origin is left out")
rt_mistake(CHAPTER 05 NAME t_in_float FILE triangle_barycentric.cpp
  REPLACE "const real t_solved = dot_adaptive(n, a) / approach;" "const real t_solved = float(dot_adaptive(n, a) / approach);"
  TEST "Cramer's rule finds t, the point, the normal and the weights of a hit"
  HINT "computed in float")
rt_mistake(CHAPTER 05 NAME normal_not_normalized FILE triangle_barycentric.cpp
  REPLACE "Hit hit{t, ray.origin + t * ray.direction, unit_vector_of(n), approach < 0," "Hit hit{t, ray.origin + t * ray.direction, n, approach < 0,"
  TEST "Cramer's rule finds t, the point, the normal and the weights of a hit"
  HINT "your normal is n = [(]B - A[)] x [(]C - A[)] itself")
rt_mistake(CHAPTER 05 NAME point_minus FILE triangle_barycentric.cpp
  REPLACE "Hit hit{t, ray.origin + t * ray.direction," "Hit hit{t, ray.origin - t * ray.direction,"
  TEST "Cramer's rule finds t, the point, the normal and the weights of a hit"
  HINT "your point is o - t d")
rt_mistake(CHAPTER 05 NAME cross_reversed FILE triangle_barycentric.cpp
  REPLACE ": glm::cross(triangle.b - triangle.a, triangle.c - triangle.a);" ": glm::cross(triangle.c - triangle.a, triangle.b - triangle.a);"
  TEST "Cramer's rule finds t, the point, the normal and the weights of a hit"
  HINT "those of n = [(]C - A[)] x [(]B - A[)]")
rt_mistake(CHAPTER 05 NAME weights_over_abs_determinant FILE triangle_barycentric.cpp
  REPLACE "vec3(w_a, w_b, w_c) / determinant}" "vec3(w_a, w_b, w_c) / std::abs(determinant)}"
  TEST "Cramer's rule finds t, the point, the normal and the weights of a hit"
  HINT "divide by D, not [|]D[|]")
rt_mistake(CHAPTER 05 NAME interval_always_open FILE triangle_barycentric.cpp
  REPLACE "if (!interval.contains(t) || !std::isfinite(t)) return std::nullopt;" "if (!(t > interval.min && t < interval.max) || !std::isfinite(t)) return std::nullopt;"
  TEST "the interval decides whether the hit counts"
  HINT "an open end excludes t = 2, a closed one includes it")
rt_mistake(CHAPTER 05 NAME t_exponent_reversed FILE triangle_barycentric.cpp
  REPLACE "scale_by_power_of_two(triangle.c - triangle.a, -j), m - k};" "scale_by_power_of_two(triangle.c - triangle.a, -j), k - m};"
  TEST "a triangle 1e144 large or 1e-271 small, along a direction up to 1e141 long or 1e-301 short, is hit as at unit size (Cramer)"
  HINT "scaled back the wrong way")
rt_mistake(CHAPTER 05 NAME w_a_sign FILE triangle_barycentric.cpp
  REPLACE "const real w_a = triple_product_adaptive(d, b, c);" "const real w_a = triple_product_adaptive(d, c, b);"
  TEST "Cramer's rule finds t, the point, the normal and the weights of a hit"
  HINT "your w_a has the wrong sign")
rt_mistake(CHAPTER 05 NAME barycentric_normal_reversed FILE triangle_barycentric.cpp
  REPLACE "const vec3 n = glm::cross(edge_b, edge_c);" "const vec3 n = glm::cross(edge_c, edge_b);"
  TEST "the corners have weights (1,0,0), (0,1,0), (0,0,1) and the centroid a third each"
  HINT "your weights are all negated")
# A corner or the point in the wrong place of a signed area, named by localising hints: which
# weight or which hits are wrong, and how.
rt_mistake(CHAPTER 05 NAME alpha_uses_corner_a FILE triangle_barycentric.cpp
  REPLACE "signed_area(point, triangle.b, triangle.c)" "signed_area(triangle.a, triangle.b, triangle.c)"
  TEST "the corners have weights (1,0,0), (0,1,0), (0,0,1) and the centroid a third each"
  HINT "only your alpha is wrong .*yours is 1: its numerator is the whole triangle's")
rt_mistake(CHAPTER 05 NAME second_edge_not_from_u FILE triangle_barycentric.cpp
  REPLACE "return glm::dot(n, glm::cross(v - u, w - u));" "return glm::dot(n, glm::cross(v - u, w));"
  TEST "the corners have weights (1,0,0), (0,1,0), (0,0,1) and the centroid a third each"
  HINT "second vector as w itself, not w - u")
rt_mistake(CHAPTER 05 NAME only_negative_rejected FILE triangle_barycentric.cpp
  REPLACE "  const bool some_positive = w_a > 0 || w_b > 0 || w_c > 0;\n" ""
          "if (some_negative && some_positive) return std::nullopt;" "if (some_negative) return std::nullopt;"
  TEST "Cramer's rule finds t, the point, the normal and the weights of a hit"
  HINT "you miss exactly the hits from the front")
rt_mistake(CHAPTER 05 NAME weight_exponent_once FILE triangle_barycentric.cpp
  REPLACE "x.exponent + y.exponent - 2 * e" "x.exponent + y.exponent - e"
  TEST "barycentric coordinates in a triangle 1e144 large or 1e-271 small are those at unit size"
  HINT "exact powers of two times the right ones")
rt_mistake(CHAPTER 05 NAME n_normalized_first FILE triangle_barycentric.cpp
  REPLACE "const vec3 n = glm::cross(edge_b, edge_c);" "const vec3 n = glm::normalize(glm::cross(edge_b, edge_c));"
  TEST "the corners have weights (1,0,0), (0,1,0), (0,0,1) and the centroid a third each"
  HINT "or n was normalised before the areas")
# More of the kinds no model lists, each named by a localiser.
rt_mistake(CHAPTER 05 NAME inside_test_or FILE triangle_barycentric.cpp
  REPLACE "if (some_negative && some_positive) return std::nullopt;" "if (some_negative || some_positive) return std::nullopt;"
  TEST "Cramer's rule finds t, the point, the normal and the weights of a hit"
  HINT "you miss every hit, from the front and from the back")
rt_mistake(CHAPTER 05 NAME w_b_not_compared FILE triangle_barycentric.cpp
  REPLACE "const bool some_negative = w_a < 0 || w_b < 0 || w_c < 0;" "const bool some_negative = w_a < 0 || w_c < 0;"
          "const bool some_positive = w_a > 0 || w_b > 0 || w_c > 0;" "const bool some_positive = w_a > 0 || w_c > 0;"
  TEST "Cramer's rule finds t, the point, the normal and the weights of a hit"
  HINT "it passes beyond the edge ca [(]w_b = d.[(]c x a[)][)]")
rt_mistake(CHAPTER 05 NAME point_unit_direction FILE triangle_barycentric.cpp
  REPLACE "Hit hit{t, ray.origin + t * ray.direction," "Hit hit{t, ray.origin + t * glm::normalize(ray.direction),"
  TEST "Cramer's rule finds t, the point, the normal and the weights of a hit"
  HINT "s = t / [|]d[|], the point goes along the unit direction")
rt_mistake(CHAPTER 05 NAME edge_not_from_a FILE triangle_barycentric.cpp
  REPLACE "const vec3 edge_b = triangle.b - triangle.a, edge_c = triangle.c - triangle.a;" "const vec3 edge_b = triangle.b, edge_c = triangle.c - triangle.a;"
  TEST "the corners have weights (1,0,0), (0,1,0), (0,0,1) and the centroid a third each"
  HINT "your weights change when the point and the triangle move together")
rt_mistake(CHAPTER 05 NAME interval_max_ignored FILE triangle_barycentric.cpp
  REPLACE "if (!interval.contains(t) || !std::isfinite(t)) return std::nullopt;" "if (!(t >= interval.min) || !std::isfinite(t)) return std::nullopt;"
  TEST "the interval decides whether the hit counts"
  HINT "accepts t = 2 beyond interval.max")
# The mutation sweep of issue 15 (round 4): the corners relative to the origin, and each
# quantity and exponent of the scaled paths, named by what they do to t and the weights.
rt_mistake(CHAPTER 05 NAME corners_not_from_origin FILE triangle_barycentric.cpp
  REPLACE "const vec3 a = triangle.a - ray.origin, b = triangle.b - ray.origin, c = triangle.c - ray.origin;
  return solve<Mode::fast>"
          "const vec3 a = triangle.a, b = triangle.b, c = triangle.c;
  return solve<Mode::fast>"
  TEST "Cramer's rule finds t, the point, the normal and the weights of a hit"
  HINT "comes out right when the ray and the triangle move together so that the ray starts at 0")
rt_mistake(CHAPTER 05 NAME scaled_b_not_from_origin FILE triangle_barycentric.cpp
  REPLACE "b = triangle.b - ray.origin, c = triangle.c - ray.origin;
  const real edges"
          "b = triangle.b, c = triangle.c - ray.origin;
  const real edges"
  TEST "a ray aimed exactly at a corner or at the middle of an edge hits, with that point's weights"
  HINT "o is subtracted in some of them only")
rt_mistake(CHAPTER 05 NAME corner_scaled_by_edge_exponent FILE triangle_barycentric.cpp
  REPLACE "scale_by_power_of_two(c, -m), scaling);" "scale_by_power_of_two(c, -j), scaling);"
  TEST "a triangle 1e144 large or 1e-271 small, along a direction up to 1e141 long or 1e-301 short, is hit as at unit size (Cramer)"
  HINT "your t is right: the w's are not all the unscaled ones times one power of two")
rt_mistake(CHAPTER 05 NAME corner_scaled_by_direction_exponent FILE triangle_barycentric.cpp
  REPLACE "scale_by_power_of_two(a, -m), scale_by_power_of_two(b, -m)," "scale_by_power_of_two(a, -k), scale_by_power_of_two(b, -m),"
  TEST "a triangle 1e144 large or 1e-271 small, along a direction up to 1e141 long or 1e-301 short, is hit as at unit size (Cramer)"
  HINT "times the right one: the w's are not all the unscaled ones times one power of two")
rt_mistake(CHAPTER 05 NAME direction_not_scaled FILE triangle_barycentric.cpp
  REPLACE "interval, scale_by_power_of_two(d, -k)," "interval, d,"
  TEST "a triangle 1e144 large or 1e-271 small, along a direction up to 1e141 long or 1e-301 short, is hit as at unit size (Cramer)"
  HINT "what a d left unscaled gives")
rt_mistake(CHAPTER 05 NAME t_exponent_sum FILE triangle_barycentric.cpp
  REPLACE "scale_by_power_of_two(triangle.c - triangle.a, -j), m - k};" "scale_by_power_of_two(triangle.c - triangle.a, -j), m + k};"
  TEST "a triangle 1e144 large or 1e-271 small, along a direction up to 1e141 long or 1e-301 short, is hit as at unit size (Cramer)"
  HINT "what t' scaled back by 2\\^[(]m [+] k[)] gives")
rt_mistake(CHAPTER 05 NAME weights_over_approach FILE triangle_barycentric.cpp
  REPLACE "vec3(w_a, w_b, w_c) / determinant}" "vec3(w_a, w_b, w_c) / approach}"
  TEST "a triangle 1e144 large or 1e-271 small, along a direction up to 1e141 long or 1e-301 short, is hit as at unit size (Cramer)"
  HINT "what you divide them by is scaled by another power of two")
rt_mistake(CHAPTER 05 NAME t_over_determinant FILE triangle_barycentric.cpp
  REPLACE "const real t_solved = dot_adaptive(n, a) / approach;" "const real t_solved = dot_adaptive(n, a) / determinant;"
  TEST "a triangle 1e144 large or 1e-271 small, along a direction up to 1e141 long or 1e-301 short, is hit as at unit size (Cramer)"
  HINT "your t' mixes quantities scaled by different powers of two")
rt_mistake(CHAPTER 05 NAME barycentric_exponent_sign FILE triangle_barycentric.cpp
  REPLACE "return {scale_by_power_of_two(v, -e), e};" "return {scale_by_power_of_two(v, e), e};"
  TEST "barycentric coordinates in a triangle 1e144 large or 1e-271 small are those at unit size"
  HINT "your scaling itself is wrong: at 2\\^150")
rt_mistake(CHAPTER 05 NAME barycentric_edge_unscaled FILE triangle_barycentric.cpp
  REPLACE "scale_by_power_of_two(edge_c, -e));" "edge_c);"
  TEST "barycentric coordinates in a triangle 1e144 large or 1e-271 small are those at unit size"
  HINT "your scaling itself is wrong")
rt_mistake(CHAPTER 05 NAME barycentric_scaled_cross_swapped FILE triangle_barycentric.cpp
  REPLACE "glm::dot(n, glm::cross(x.v, y.v))" "glm::dot(n, glm::cross(y.v, x.v))"
  TEST "barycentric coordinates in a triangle 1e144 large or 1e-271 small are those at unit size"
  HINT "your scaling itself is wrong.*all the right ones negated")
rt_mistake(CHAPTER 05 NAME w_c_with_the_wrong_corner FILE triangle_barycentric.cpp
  REPLACE "const real w_c = triple_product_adaptive(d, a, b);" "const real w_c = triple_product_adaptive(d, a, c);"
  TEST "Cramer's rule finds t, the point, the normal and the weights of a hit"
  HINT "you miss every hit but a ray exactly through corner A, where two w's are 0: w_b = d.[(]c x a[)] and w_c")
