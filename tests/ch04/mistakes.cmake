# Chapter 04's typical mistakes, each an edit of the reference solution (see rt_mistake).
# Exercise 1: the supporting plane.
rt_mistake(CHAPTER 04 NAME normal_not_normalized FILE triangle_implicit.cpp
  REPLACE "const vec3 n = unit_vector_of(area_normal);" "const vec3 n = area_normal;"
  TEST "the supporting plane of a tilted triangle has the unit normal of its winding and d = n.a"
  HINT "not divided by its length")
rt_mistake(CHAPTER 04 NAME plane_distance_negated FILE triangle_implicit.cpp
  REPLACE "return {n, glm::dot(n, triangle.a)};" "return {n, -glm::dot(n, triangle.a)};"
  TEST "the supporting plane of a tilted triangle has the unit normal of its winding and d = n.a"
  HINT "your d is -n.a")
rt_mistake(CHAPTER 04 NAME cross_product_reversed FILE triangle_implicit.cpp
  REPLACE "vec3 area_normal = glm::cross(u, v);" "vec3 area_normal = glm::cross(v, u);"
  TEST "the supporting plane of a tilted triangle has the unit normal of its winding and d = n.a"
  HINT "the cross product in the wrong order")
rt_mistake(CHAPTER 04 NAME degenerate_plane_not_refused FILE triangle_implicit.cpp
  REPLACE "if (area_normal == vec3(0)) return {vec3(0), 0};  // degenerate: no plane" ""
  TEST "a degenerate triangle has no supporting plane: its normal is zero, never NaN"
  HINT "your normal is NaN")
# Exercise 2: the projection.
rt_mistake(CHAPTER 04 NAME dominant_axis_signed FILE triangle_implicit.cpp
  REPLACE "const vec3 m = glm::abs(normal);" "const vec3 m = normal;"
  TEST "the dominant axis is the one where the normal's absolute value is largest, the first on a tie"
  HINT "compare |n.x|")
rt_mistake(CHAPTER 04 NAME dominant_axis_last_on_tie FILE triangle_implicit.cpp
  REPLACE "if (m.x >= m.y && m.x >= m.z) return 0;\n  return m.y >= m.z ? 1 : 2;"
          "if (m.x > m.y && m.x > m.z) return 0;\n  return m.y > m.z ? 1 : 2;"
  TEST "the dominant axis is the one where the normal's absolute value is largest, the first on a tie"
  HINT "on a tie your axis is the later one")
rt_mistake(CHAPTER 04 NAME drop_axis_sorted FILE triangle_implicit.cpp
  REPLACE "vec2 drop_axis(const vec3& point, int axis) {
  return {point[(axis + 1) % 3], point[(axis + 2) % 3]};
}"
          "vec2 drop_axis(const vec3& point, int axis) { return axis == 0 ? vec2(point.y, point.z) : axis == 1 ? vec2(point.x, point.z) : vec2(point.x, point.y); }"
  TEST "dropping an axis keeps the other two coordinates in cyclic order"
  HINT "keeps the coordinates in the order x, y, z")
rt_mistake(CHAPTER 04 NAME wrong_axis_dropped FILE triangle_implicit.cpp
  REPLACE "const int axis = dominant_axis(plane.normal);" "const int axis = (dominant_axis(plane.normal) + 1) % 3;"
  TEST "triangles with a zero normal component are hit: the projection must drop the dominant axis"
  HINT "drop the axis along which")
# Exercise 3: inside, in 2D.
rt_mistake(CHAPTER 04 NAME winding_dependent FILE triangle_implicit.cpp
  REPLACE "const real orientation = area > 0 ? 1 : -1;" "const real orientation = 1;"
  TEST "a 2D point inside a triangle is inside whichever its winding, and one outside is outside"
  HINT "do not assume counter-clockwise")
rt_mistake(CHAPTER 04 NAME edge_excluded FILE triangle_implicit.cpp
  REPLACE ">= -margin * glm::length(to - from);" "> -margin * glm::length(to - from);"
  TEST "a 2D point exactly on an edge or at a corner is inside, whichever the winding"
  HINT "with >=, not >")
rt_mistake(CHAPTER 04 NAME margin_not_scaled_by_edge FILE triangle_implicit.cpp
  REPLACE ">= -margin * glm::length(to - from);" ">= -margin;"
  TEST "the margin is a distance from each edge's line, whatever the edge's length"
  HINT "margin [*] |edge|")
rt_mistake(CHAPTER 04 NAME degenerate_2d_not_refused FILE triangle_implicit.cpp
  REPLACE "if (!(area != 0)) return false;            // degenerate (or NaN)" ""
  TEST "a degenerate 2D triangle contains nothing, whatever the margin"
  HINT "a triangle of zero area")
# Exercise 4: the hit.
rt_mistake(CHAPTER 04 NAME no_margin FILE triangle_implicit.cpp
  REPLACE "if (!inside_triangle_2d(p, a, b, c, margin)) return std::nullopt;"
          "if (!inside_triangle_2d(p, a, b, c, 0)) return std::nullopt;"
  TEST "watertight: rays from inside a closed icosphere aimed at vertices and edges all hit"
  HINT "k_seam_margin_ulps")
rt_mistake(CHAPTER 04 NAME absolute_margin FILE triangle_implicit.cpp
  REPLACE "real margin =
      k_seam_margin_ulps * k_epsilon * magnitude * (1 + 1 / cosine);"
          "real margin = 1e-9;"
  TEST "tiny and huge triangles are hit where they should be, near the origin and far from it"
  HINT "your tolerance is absolute")
rt_mistake(CHAPTER 04 NAME normal_faces_ray FILE triangle_implicit.cpp
  REPLACE "const int axis = dominant_axis(plane.normal);"
          "if (!hit->front_face) hit->normal = -hit->normal;\n  const int axis = dominant_axis(plane.normal);"
  TEST "a ray at an oblique angle hits a tilted triangle with its t, point, unit normal, front face and weights"
  HINT "your normal is turned towards the ray")
rt_mistake(CHAPTER 04 NAME front_face_inverted FILE triangle_implicit.cpp
  REPLACE "const int axis = dominant_axis(plane.normal);"
          "hit->front_face = !hit->front_face;\n  const int axis = dominant_axis(plane.normal);"
  TEST "a ray at an oblique angle hits a tilted triangle with its t, point, unit normal, front face and weights"
  HINT "your front_face is inverted")
rt_mistake(CHAPTER 04 NAME weights_rotated FILE triangle_implicit.cpp
  REPLACE "hit->barycentric = {edge_function(b, c, p) / area, edge_function(c, a, p) / area,
                      edge_function(a, b, p) / area};"
          "hit->barycentric = {edge_function(a, b, p) / area, edge_function(b, c, p) / area, edge_function(c, a, p) / area};"
  TEST "a ray at an oblique angle hits a tilted triangle with its t, point, unit normal, front face and weights"
  HINT "wrong order, [(]gamma, alpha, beta[)]")
rt_mistake(CHAPTER 04 NAME weights_not_divided FILE triangle_implicit.cpp
  REPLACE "hit->barycentric = {edge_function(b, c, p) / area, edge_function(c, a, p) / area,
                      edge_function(a, b, p) / area};"
          "hit->barycentric = {edge_function(b, c, p), edge_function(c, a, p), edge_function(a, b, p)};"
  TEST "barycentric weights sum to 1 and rebuild the hit point"
  HINT "the edge functions themselves")
# The whole range of double.
rt_mistake(CHAPTER 04 NAME no_scaling FILE triangle_implicit.cpp
  REPLACE "if (!unscaled_product(size)) {" "if (false) {" "if (!unscaled_edge(size) && size > 0) {" "if (false) {"
          "if (!unscaled_product(dir_squared)) {" "if (false) {"
  TEST "a triangle 1e144 large or 1e-271 small, along a direction up to 1e141 long or 1e-301 short, is hit as at unit size"
  HINT "what the page's method gives unscaled")
# The plane's terms, the projection's and the edges': a variable or a sign slipped.
rt_mistake(CHAPTER 04 NAME d_from_area_normal FILE triangle_implicit.cpp
  REPLACE "return {n, glm::dot(n, triangle.a)};" "return {n, glm::dot(area_normal, triangle.a)};"
  TEST "the supporting plane of a tilted triangle has the unit normal of its winding and d = n.a"
  HINT "d = n.a, with the n you return")
rt_mistake(CHAPTER 04 NAME dominant_axis_argmin FILE triangle_implicit.cpp
  REPLACE "if (m.x >= m.y && m.x >= m.z) return 0;\n  return m.y >= m.z ? 1 : 2;"
          "if (m.x <= m.y && m.x <= m.z) return 0;\n  return m.y <= m.z ? 1 : 2;"
  TEST "the dominant axis is the one where the normal's absolute value is largest, the first on a tie"
  HINT "your axis is that of the SMALLEST")
rt_mistake(CHAPTER 04 NAME drop_axis_anticyclic FILE triangle_implicit.cpp
  REPLACE "return {point[(axis + 1) % 3], point[(axis + 2) % 3]};" "return {point[(axis + 2) % 3], point[(axis + 1) % 3]};"
  TEST "dropping an axis keeps the other two coordinates in cyclic order"
  HINT "the other way round")
rt_mistake(CHAPTER 04 NAME third_edge_forgotten FILE triangle_implicit.cpp
  REPLACE "return within(a, b) && within(b, c) && within(c, a);" "return within(a, b) && within(b, c);"
  TEST "a 2D point inside a triangle is inside whichever its winding, and one outside is outside"
  HINT "never looks at the edge ca")
rt_mistake(CHAPTER 04 NAME cosine_signed FILE triangle_implicit.cpp
  REPLACE "real cosine = std::abs(glm::dot(plane.normal, ray.direction)) / std::sqrt(dir_squared);"
          "real cosine = glm::dot(plane.normal, ray.direction) / std::sqrt(dir_squared);"
  TEST "the seam margin is the contract's: a point 0.4 margins outside an edge hits, 3 margins outside misses, from both sides, at steep and grazing angles"
  HINT "your margin uses the signed cosine")
rt_mistake(CHAPTER 04 NAME margin_float_epsilon FILE triangle_implicit.cpp
  REPLACE "k_seam_margin_ulps * k_epsilon" "k_seam_margin_ulps * std::numeric_limits<float>::epsilon()"
  TEST "oblique rays just inside each edge and vertex hit, just outside they miss, both sides and windings"
  HINT "float's epsilon")
rt_mistake(CHAPTER 04 NAME weights_area_reversed FILE triangle_implicit.cpp
  REPLACE "const real area = edge_function(a, b, c);\n  hit->barycentric" "const real area = edge_function(a, c, b);\n  hit->barycentric"
  TEST "a ray at an oblique angle hits a tilted triangle with its t, point, unit normal, front face and weights"
  HINT "your weights are the right ones negated")
rt_mistake(CHAPTER 04 NAME margin_not_rescaled FILE triangle_implicit.cpp
  REPLACE "    margin = std::ldexp(margin, -e);\n" ""
  TEST "a triangle 1e144 large or 1e-271 small, along a direction up to 1e141 long or 1e-301 short, is hit as at unit size"
  HINT "not the margin")
rt_mistake(CHAPTER 04 NAME margin_cosine_unnormalized FILE triangle_implicit.cpp
  REPLACE "real cosine = std::abs(glm::dot(plane.normal, ray.direction)) / std::sqrt(dir_squared);"
          "real cosine = std::abs(glm::dot(plane.normal, ray.direction));"
  TEST "the seam margin is the contract's: a point 0.4 margins outside an edge hits, 3 margins outside misses, from both sides, at steep and grazing angles"
  HINT "without dividing by [|]dir[|]")
rt_mistake(CHAPTER 04 NAME margin_no_grazing_term FILE triangle_implicit.cpp
  REPLACE "k_seam_margin_ulps * k_epsilon * magnitude * (1 + 1 / cosine);"
          "k_seam_margin_ulps * k_epsilon * magnitude;"
  TEST "the seam margin is the contract's: a point 0.4 margins outside an edge hits, 3 margins outside misses, from both sides, at steep and grazing angles"
  HINT "leaves out the factor")
rt_mistake(CHAPTER 04 NAME margin_added FILE triangle_implicit.cpp
  REPLACE ">= -margin * glm::length(to - from);" ">= margin * glm::length(to - from);"
  TEST "the margin is a distance from each edge's line, whatever the edge's length"
  HINT "your margin shrinks the triangle")
rt_mistake(CHAPTER 04 NAME interval_ignored FILE triangle_implicit.cpp
  REPLACE "HitResult hit = rt::intersect(ray, plane, interval);" "HitResult hit = rt::intersect(ray, plane, Interval::in_front());"
  TEST "the interval decides whether a triangle hit counts"
  HINT "pass the interval on")
rt_mistake(CHAPTER 04 NAME alpha_edge_reversed FILE triangle_implicit.cpp
  REPLACE "hit->barycentric = {edge_function(b, c, p) / area," "hit->barycentric = {edge_function(c, b, p) / area,"
  TEST "a ray at an oblique angle hits a tilted triangle with its t, point, unit normal, front face and weights"
  HINT "with the sign of its x reversed")
rt_mistake(CHAPTER 04 NAME margin_times_edge_squared FILE triangle_implicit.cpp
  REPLACE ">= -margin * glm::length(to - from);" ">= -margin * glm::dot(to - from, to - from);"
  TEST "the margin is a distance from each edge's line, whatever the edge's length"
  HINT "multiplied by [|]b - a[|]\\^2")
# One term of a formula slipped: the edge function, the margin, the scaling.
rt_mistake(CHAPTER 04 NAME edge_function_typo FILE triangle_implicit.cpp
  REPLACE "return (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);" "return (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - b.x);"
  TEST "a 2D point inside a triangle is inside whichever its winding, and one outside is outside"
  HINT "is not 0 at p = a: it looks like")
rt_mistake(CHAPTER 04 NAME drop_axis_keeps_axis FILE triangle_implicit.cpp
  REPLACE "return {point[(axis + 1) % 3], point[(axis + 2) % 3]};" "return {point[axis], point[(axis + 1) % 3]};"
  TEST "dropping an axis keeps the other two coordinates in cyclic order"
  HINT "keeps the coordinate `axis` itself")
rt_mistake(CHAPTER 04 NAME margin_one_plus_cosine FILE triangle_implicit.cpp
  REPLACE "(1 + 1 / cosine)" "(1 + cosine)"
  TEST "the seam margin is the contract's: a point 0.4 margins outside an edge hits, 3 margins outside misses, from both sides, at steep and grazing angles"
  HINT "not 1.2 times")
rt_mistake(CHAPTER 04 NAME degenerate_absolute_eps FILE triangle_implicit.cpp
  REPLACE "if (area_normal == vec3(0)) return" "if (glm::length(area_normal) < 1e-12) return"
  TEST "a tiny or huge triangle is not degenerate: its supporting plane has the unit normal of the same triangle at unit size"
  HINT "no absolute epsilon")
rt_mistake(CHAPTER 04 NAME inside_any_edge FILE triangle_implicit.cpp
  REPLACE "return within(a, b) && within(b, c) && within(c, a);" "return within(a, b) || within(b, c) || within(c, a);"
  TEST "a 2D point inside a triangle is inside whichever its winding, and one outside is outside"
  HINT "within ALL three edges")
# And five more of the same kinds: a slip in a comparison, an index, a factor, a term.
rt_mistake(CHAPTER 04 NAME dominant_axis_or FILE triangle_implicit.cpp
  REPLACE "if (m.x >= m.y && m.x >= m.z) return 0;" "if (m.x >= m.y || m.x >= m.z) return 0;"
  TEST "the dominant axis is the one where the normal's absolute value is largest, the first on a tie"
  HINT "at least ONE of")
rt_mistake(CHAPTER 04 NAME drop_axis_duplicate FILE triangle_implicit.cpp
  REPLACE "return {point[(axis + 1) % 3], point[(axis + 2) % 3]};" "return {point[(axis + 1) % 3], point[(axis + 1) % 3]};"
  TEST "dropping an axis keeps the other two coordinates in cyclic order"
  HINT "returns .p..axis . 1. % 3., p..axis . 1. % 3.. for every axis")
rt_mistake(CHAPTER 04 NAME margin_one_edge_length FILE triangle_implicit.cpp
  REPLACE ">= -margin * glm::length(to - from);" ">= -margin * glm::length(b - a);"
  TEST "the margin is a distance from each edge's line, whatever the edge's length"
  HINT "for every edge: each edge function is compared")
rt_mistake(CHAPTER 04 NAME margin_without_point FILE triangle_implicit.cpp
  REPLACE "largest_coordinate(triangle.c)}) +\n                         largest_coordinate(hit->point);" "largest_coordinate(triangle.c)});"
  TEST "the seam margin is the contract's: a point 0.4 margins outside an edge hits, 3 margins outside misses, from both sides, at steep and grazing angles"
  HINT "but not both")
rt_mistake(CHAPTER 04 NAME axis_of_direction FILE triangle_implicit.cpp
  REPLACE "const int axis = dominant_axis(plane.normal);" "const int axis = dominant_axis(ray.direction);"
  TEST "triangles with a zero normal component are hit: the projection must drop the dominant axis"
  HINT "the dominant axis of the ray's direction")

# --- issue 15: a mutation sweep's slips (the margin's length of a corner, the edge function) ---
rt_mistake(CHAPTER 04 NAME margin_length_of_corner FILE triangle_implicit.cpp
  REPLACE "-margin * glm::length(to - from)" "-margin * glm::length(to)"
  TEST "the margin is a distance from each edge's line, whatever the edge's length"
  HINT "your margin is multiplied by .b. for the edge ab .the length of a corner")
rt_mistake(CHAPTER 04 NAME margin_length_of_from FILE triangle_implicit.cpp
  REPLACE "-margin * glm::length(to - from)" "-margin * glm::length(from)"
  TEST "the margin is a distance from each edge's line, whatever the edge's length"
  HINT "your margin is multiplied by .a. for the edge ab")
rt_mistake(CHAPTER 04 NAME edge_function_plus FILE triangle_implicit.cpp
  REPLACE "return (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);"
          "return (b.x - a.x) * (p.y - a.y) + (b.y - a.y) * (p.x - a.x);"
  TEST "a 2D point inside a triangle is inside whichever its winding, and one outside is outside"
  HINT "a . where the cross product has a -")
rt_mistake(CHAPTER 04 NAME edge_function_xy_swapped FILE triangle_implicit.cpp
  REPLACE "return (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);"
          "return (b.x - a.x) * (p.x - a.x) - (b.y - a.y) * (p.y - a.y);"
  TEST "a 2D point inside a triangle is inside whichever its winding, and one outside is outside"
  HINT "x and y of p - a exchanged")
rt_mistake(CHAPTER 04 NAME orientation_inverted FILE triangle_implicit.cpp
  REPLACE "const real orientation = area > 0 ? 1 : -1;" "const real orientation = area > 0 ? -1 : 1;"
  TEST "a 2D point inside a triangle is inside whichever its winding, and one outside is outside"
  HINT "your orientation has the opposite of the area's sign")
rt_mistake(CHAPTER 04 NAME point_2d_not_scaled FILE triangle_implicit.cpp
  REPLACE "p = scaled(p), a = scaled(a)" "a = scaled(a)"
  TEST "a triangle 1e144 large or 1e-271 small, along a direction up to 1e141 long or 1e-301 short, is hit as at unit size"
  HINT "every one of p, a, b, c by the same 2.-e")

# --- The margin scaled by the point's distance from the corner, not by the edge's length -------
rt_mistake(CHAPTER 04 NAME margin_times_p_distance FILE triangle_implicit.cpp
  REPLACE "-margin * glm::length(to - from)" "-margin * glm::length(p - from)"
  TEST "the margin is a distance from each edge's line, whatever the edge's length"
  HINT "your margin is multiplied by .p - a. for the edge ab")
rt_mistake(CHAPTER 04 NAME edge_scale_sign FILE triangle_implicit.cpp
  REPLACE "const int exponent = -std::ilogb(edges);" "const int exponent = std::ilogb(edges);"
  TEST "a tiny or huge triangle is not degenerate: its supporting plane has the unit normal of the same triangle at unit size"
  HINT "what edges scaled by 2.\\+e give")
