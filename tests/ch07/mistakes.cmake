# Chapter 07's typical mistakes, each an edit of the reference solution (see rt_mistake).
rt_mistake(CHAPTER 07 NAME caps_forgotten FILE cylinder.cpp
  REPLACE "if (cylinder.capped) {" "if (false) {"
  TEST "a ray along the axis hits the cap, not the side"
  HINT "intersect their planes too")
rt_mistake(CHAPTER 07 NAME far_root_never_tried FILE cylinder.cpp
  REPLACE "} else if (const HitResult far =
                   intersect(across, circle, {near->t, window.max, End::open, window.max_end})) {"
          "} else if (const HitResult far = HitResult{}) {"
  TEST "looking into an open tube from above, the ray hits the far wall inside"
  HINT "try the far root")
rt_mistake(CHAPTER 07 NAME axis_assumed_z FILE cylinder.cpp
  REPLACE "const vec3 u = unit_vector_of(axis);" "const vec3 u = vec3(0, 0, 1);"
  TEST "a cylinder along x is hit where its own axis says"
  HINT "do not assume it is z")
rt_mistake(CHAPTER 07 NAME side_normal_with_axial_part FILE cylinder.cpp
  REPLACE "return Hit{h.t, point, normal, h.front_face};"
          "return Hit{h.t, point, glm::normalize(point - cylinder.base), h.front_face};"
  TEST "the normal on the side is perpendicular to the axis"
  HINT "perpendicular to the axis")
rt_mistake(CHAPTER 07 NAME no_rim_allowance FILE cylinder.cpp
  REPLACE "return within_ends(along(h.t), 0, height, along_reach(h.t));" "return within_ends(along(h.t), 0, height, 0 * along_reach(h.t));"
          "if (within_disc(from_axis, r * r, r, reach)) keep(*h);" "if (glm::dot(from_axis, from_axis) <= r * r) keep(*h);"
          "if (within_disc(from, rs * rs, rs, reach)) keep(*h);" "if (glm::dot(from, from) <= rs * rs) keep(*h);"
  TEST "rays aimed at a cap's rim never slip through"
  HINT "allow k_rim_ulps")
rt_mistake(CHAPTER 07 NAME circle_about_the_base FILE cylinder.cpp
  REPLACE "m == 0 ? Ray{f_across, d_across}" "m == 0 ? Ray{cylinder.base + f_across, d_across}"
          "const Sphere circle{vec3(0)," "const Sphere circle{m == 0 ? cylinder.base : vec3(0),"
  TEST "a thin tube far from the origin: lines that pass inside it hit, lines beside it miss"
  HINT "solve the circle about 0")
rt_mistake(CHAPTER 07 NAME side_normal_not_reprojected FILE cylinder.cpp
  REPLACE "const vec3 normal = unit_vector_of(h.normal - glm::dot(h.normal, u) * u);" "const vec3 normal = h.normal;"
  TEST "a cylinder a billion times longer than wide, seen from afar, has side normals perpendicular to its axis"
  HINT "take what rounding left along the axis")
rt_mistake(CHAPTER 07 NAME no_scaling FILE cylinder.cpp
  REPLACE "const vec3 u = unit_vector_of(axis);" "const vec3 u = axis / glm::length(axis);"
          "const real height = glm::dot(axis, u);" "const real height = glm::length(axis);"
          "const int m = largest < k_ordinary_max ? 0 : std::ilogb(largest);" "const int m = 0 * std::ilogb(largest);"
          "const bool ordinary =
      m == 0 &&" "const bool ordinary = true ||"
  TEST "a cylinder 1e144 large or 1e-271 small, along a direction up to 1e149 long or 1e-301 short, is hit as at unit size"
  HINT "what the page's cylinder gives unscaled")
rt_mistake(CHAPTER 07 NAME caps_only_when_side_misses FILE cylinder.cpp
  REPLACE "if (cylinder.capped) {" "if (cylinder.capped && !best) {"
  TEST "a capped cylinder entered through its cap is hit at the cap, not at the far wall behind it"
  HINT "you returned the far wall behind the cap")
rt_mistake(CHAPTER 07 NAME cap_radius_not_squared FILE cylinder.cpp
  REPLACE "if (within_disc(from_axis, r * r, r, reach)) keep(*h);"
          "if (within_disc(from_axis, r, r, reach)) keep(*h);"
  TEST "a cap is a disc of the cylinder's radius: rays along the axis just inside its rim hit it, just outside miss"
  HINT "your cap accepts")
rt_mistake(CHAPTER 07 NAME cap_normals_inward FILE cylinder.cpp
  REPLACE "{std::pair{cylinder.base, -u}, std::pair{cylinder.top, u}}" "{std::pair{cylinder.base, u}, std::pair{cylinder.top, -u}}"
  TEST "a cap is a disc of the cylinder's radius: rays along the axis just inside its rim hit it, just outside miss"
  HINT "a cap's normal points out of the cylinder")
rt_mistake(CHAPTER 07 NAME axial_height_sign_reversed FILE cylinder.cpp
  REPLACE "const auto along = [&](real t) { return f_along + t * d_along; };"
          "const auto along = [&](real t) { return -f_along + t * d_along; };"
  TEST "a ray across a capped cylinder hits the side at the radius"
  HINT "the reversed sign moves the ends")
rt_mistake(CHAPTER 07 NAME infinite_cylinder FILE cylinder.cpp
  REPLACE "return within_ends(along(h.t), 0, height, along_reach(h.t));" "return true || within_ends(along(h.t), 0, height, along_reach(h.t));"
  TEST "a ray that passes beside or above the cylinder misses it"
  HINT "what the infinite cylinder gives")
rt_mistake(CHAPTER 07 NAME far_root_first FILE cylinder.cpp
  REPLACE "if (const HitResult near = intersect(across, circle, window)) {"
          "if (const HitResult near = [&]() -> HitResult {
        const HitResult n = intersect(across, circle, window);
        if (!n) return n;
        const HitResult f = intersect(across, circle, {n->t, window.max, End::open, window.max_end});
        return f ? f : n;
      }()) {"
  TEST "a ray across a capped cylinder hits the side at the radius"
  HINT "your t is the side's far root")
rt_mistake(CHAPTER 07 NAME front_face_always_true FILE cylinder.cpp
  REPLACE "return Hit{h.t, point, normal, h.front_face};" "return Hit{h.t, point, normal, true};"
  TEST "a ray that starts inside the cylinder hits the wall from within"
  HINT "your front_face is true where the ray leaves")
rt_mistake(CHAPTER 07 NAME base_cap_normal_up FILE cylinder.cpp
  REPLACE "{std::pair{cylinder.base, -u}, std::pair{cylinder.top, u}}" "{std::pair{cylinder.base, u}, std::pair{cylinder.top, u}}"
  TEST "a ray along the axis hits the cap, not the side"
  HINT "your base cap's normal is")
rt_mistake(CHAPTER 07 NAME caps_not_narrowed FILE cylinder.cpp
  REPLACE "intersect(ray, plane_through(centre, outward), window)" "intersect(ray, plane_through(centre, outward), interval)"
  TEST "a ray along the axis hits the cap, not the side"
  HINT "a cap's hit behind a nearer one")
rt_mistake(CHAPTER 07 NAME side_radius_squared FILE cylinder.cpp
  REPLACE "const Sphere circle{vec3(0), m == 0 ? r : std::ldexp(r, -m)};"
          "const Sphere circle{vec3(0), m == 0 ? r * r : std::ldexp(r, -m)};"
  TEST "a ray across a capped cylinder hits the side at the radius"
  HINT "your side lies at r")
rt_mistake(CHAPTER 07 NAME direction_normalized FILE cylinder.cpp
  REPLACE "HitResult intersect(const Ray& ray, const Cylinder& cylinder, const Interval& interval) {"
          "HitResult intersect(const Ray& ray_as_given, const Cylinder& cylinder, const Interval& interval) {
  const Ray ray{ray_as_given.origin, glm::normalize(ray_as_given.direction)};"
  TEST "a ray across a capped cylinder hits the side at the radius"
  HINT "measured along the normalized direction")
rt_mistake(CHAPTER 07 NAME open_tube_capped FILE cylinder.cpp
  REPLACE "if (cylinder.capped) {" "if (true) {"
  TEST "an open tube seen along its axis is not hit, and nothing is NaN"
  HINT "your open tube has caps")
rt_mistake(CHAPTER 07 NAME cap_disc_unbounded FILE cylinder.cpp
  REPLACE "if (within_disc(from_axis, r * r, r, reach)) keep(*h);" "keep(*h);"
  TEST "a ray that passes beside or above the cylinder misses it"
  HINT "your cap is the whole plane")
rt_mistake(CHAPTER 07 NAME far_root_unchecked FILE cylinder.cpp
  REPLACE "if (on_side(*far)) keep(side_hit(*far));" "keep(side_hit(*far));"
  TEST "a ray that passes beside or above the cylinder misses it"
  HINT "your t is a far root beyond an end")
rt_mistake(CHAPTER 07 NAME origin_not_projected FILE cylinder.cpp
  REPLACE "m == 0 ? Ray{f_across, d_across}" "m == 0 ? Ray{f, d_across}"
  TEST "a ray across a capped cylinder hits the side at the radius"
  HINT "the 2D ray's origin is f_across")
rt_mistake(CHAPTER 07 NAME direction_not_projected FILE cylinder.cpp
  REPLACE "m == 0 ? Ray{f_across, d_across}" "m == 0 ? Ray{f_across, ray.direction}"
  TEST "a ray across a capped cylinder hits the side at the radius"
  HINT "the 2D ray's direction is d_across")
rt_mistake(CHAPTER 07 NAME top_cap_normal_down FILE cylinder.cpp
  REPLACE "std::pair{cylinder.top, u}}" "std::pair{cylinder.top, -u}}"
  TEST "a ray along the axis hits the cap, not the side"
  HINT "your top cap's normal is")
# One quantity for another in the side's projection, named by the models of cylinder_models.h.
rt_mistake(CHAPTER 07 NAME d_across_uses_f_along FILE cylinder.cpp
  REPLACE "d_across = ray.direction - d_along * u;" "d_across = ray.direction - f_along * u;"
  TEST "a ray across a capped cylinder hits the side at the radius"
  HINT "what d_across = d - f_along u gives")
rt_mistake(CHAPTER 07 NAME side_point_s_times_axis FILE cylinder.cpp
  REPLACE "const vec3 point = cylinder.base + r * normal + s * u;"
          "const vec3 point = cylinder.base + r * normal + s * axis;"
  TEST "a ray across a capped cylinder hits the side at the radius"
  HINT "is a length along the unit u")
rt_mistake(CHAPTER 07 NAME on_side_unit_height FILE cylinder.cpp
  REPLACE "return within_ends(along(h.t), 0, height, along_reach(h.t));" "return within_ends(along(h.t), 0, 1, along_reach(h.t));"
  TEST "a ray across a capped cylinder hits the side at the radius"
  HINT "your side ends at s = 1")
rt_mistake(CHAPTER 07 NAME window_not_narrowed FILE cylinder.cpp
  REPLACE "window = window.up_to(hit.t);" "(void)0;"
  TEST "a ray across a capped cylinder hits the side at the radius"
  HINT "a cap's hit behind a nearer one")
rt_mistake(CHAPTER 07 NAME axis_reversed FILE cylinder.cpp
  REPLACE "const vec3 axis = cylinder.top - cylinder.base;" "const vec3 axis = cylinder.base - cylinder.top;"
  TEST "a ray across a capped cylinder hits the side at the radius"
  HINT "u points from base to top")
# Slips of the split and the point (issue 15, round 3).
rt_mistake(CHAPTER 07 NAME f_from_top FILE cylinder.cpp
  REPLACE "const vec3 f = ray.origin - cylinder.base;" "const vec3 f = ray.origin - cylinder.top;"
  TEST "a ray across a capped cylinder hits the side at the radius"
  HINT "what f = o - top gives")
rt_mistake(CHAPTER 07 NAME along_t_sign FILE cylinder.cpp
  REPLACE "const auto along = [&](real t) { return f_along + t * d_along; };"
          "const auto along = [&](real t) { return f_along - t * d_along; };"
  TEST "a ray across a capped cylinder hits the side at the radius"
  HINT "f_along - t d_along gives")
rt_mistake(CHAPTER 07 NAME side_point_radius_forgotten FILE cylinder.cpp
  REPLACE "const vec3 point = cylinder.base + r * normal + s * u;"
          "const vec3 point = cylinder.base + normal + s * u;"
  TEST "a ray across a capped cylinder hits the side at the radius"
  HINT "the unit n needs the radius")
rt_mistake(CHAPTER 07 NAME side_front_face_reversed FILE cylinder.cpp
  REPLACE "return Hit{h.t, point, normal, h.front_face};" "return Hit{h.t, point, normal, !h.front_face};"
  TEST "a ray across a capped cylinder hits the side at the radius"
  HINT "your front_face on the side is reversed")
rt_mistake(CHAPTER 07 NAME cap_test_f_not_projected FILE cylinder.cpp
  REPLACE "const vec3 from_axis = f_across + h->t * d_across;" "const vec3 from_axis = f + h->t * d_across;"
  TEST "a ray along the axis hits the cap, not the side"
  HINT "with f projected like d")
# The mutation sweep of issue 15 (round 4): the side point far from the origin, each quantity
# and exponent of the scaled paths, and the cap test at the wrong point.
rt_mistake(CHAPTER 07 NAME side_point_on_the_ray FILE cylinder.cpp
  REPLACE "const vec3 point = cylinder.base + r * normal + s * u;" "const vec3 point = ray.origin + h.t * ray.direction;"
  TEST "a thin cylinder seen from 1e8 away has its side points r from the axis"
  HINT "your side point is o [+] t d")
rt_mistake(CHAPTER 07 NAME scaled_by_the_wrong_sign FILE cylinder.cpp
  REPLACE ": Ray{scale_by_power_of_two(f_across, -m), scale_by_power_of_two(d_across, -m)};" ": Ray{scale_by_power_of_two(f_across, m), scale_by_power_of_two(d_across, m)};"
  TEST "a cylinder 1e144 large or 1e-271 small, along a direction up to 1e149 long or 1e-301 short, is hit as at unit size"
  HINT "your scaling itself is wrong")
rt_mistake(CHAPTER 07 NAME scaled_radius_left_unscaled FILE cylinder.cpp
  REPLACE "const Sphere circle{vec3(0), m == 0 ? r : std::ldexp(r, -m)};" "const Sphere circle{vec3(0), r};"
  TEST "a cylinder 1e144 large or 1e-271 small, along a direction up to 1e149 long or 1e-301 short, is hit as at unit size"
  HINT "your scaling itself is wrong")
rt_mistake(CHAPTER 07 NAME scaled_d_across_left_unscaled FILE cylinder.cpp
  REPLACE ": Ray{scale_by_power_of_two(f_across, -m), scale_by_power_of_two(d_across, -m)};" ": Ray{scale_by_power_of_two(f_across, -m), d_across};"
  TEST "a cylinder 1e144 large or 1e-271 small, along a direction up to 1e149 long or 1e-301 short, is hit as at unit size"
  HINT "your scaling itself is wrong")
rt_mistake(CHAPTER 07 NAME cap_scaled_test_unscaled_distance FILE cylinder.cpp
  REPLACE "if (within_disc(from, rs * rs, rs, reach)) keep(*h);" "if (within_disc(from_axis, rs * rs, rs, reach)) keep(*h);"
  TEST "a cylinder 1e144 large or 1e-271 small, along a direction up to 1e149 long or 1e-301 short, is hit as at unit size"
  HINT "your scaling itself is wrong")
rt_mistake(CHAPTER 07 NAME axial_slack_without_t FILE cylinder.cpp
  REPLACE "return std::abs(f_along) + std::abs(t * d_along) + height;" "return std::abs(f_along) + std::abs(d_along) + height;"
  TEST "a cylinder 1e144 large or 1e-271 small, along a direction up to 1e149 long or 1e-301 short, is hit as at unit size"
  HINT "or a length that does not scale")
rt_mistake(CHAPTER 07 NAME cap_test_minus_t FILE cylinder.cpp
  REPLACE "const vec3 from_axis = f_across + h->t * d_across;" "const vec3 from_axis = f_across - h->t * d_across;"
  TEST "a capped cylinder entered through its cap is hit at the cap, not at the far wall behind it"
  HINT "cap hits along the axis are right, slanted ones [(]d_across != 0[)] wrong")
rt_mistake(CHAPTER 07 NAME side_point_minus_r_n FILE cylinder.cpp
  REPLACE "const vec3 point = cylinder.base + r * normal + s * u;" "const vec3 point = cylinder.base - r * normal + s * u;"
  TEST "a ray across a capped cylinder hits the side at the radius"
  HINT "what base - r n [+] s[(]t[)] u gives")
