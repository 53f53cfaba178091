# Chapter 01's typical mistakes, each an edit of the reference solution (see rt_mistake).
# Each must make its named test fail with its own hint first (TEST is the first test, in
# the order ctest runs them, that the mistake fails); docs/01_rays.md#testing-your-work
# lists them.

# --- point_at ---
rt_mistake(CHAPTER 01 NAME point_at_normalized FILE rays.cpp
  REPLACE "return ray.origin + t * ray.direction;" "return ray.origin + t * glm::normalize(ray.direction);"
  TEST "t counts whole directions from the origin: the direction is used as it is, not normalized"
  HINT "your point is o . t normalize.d.")
rt_mistake(CHAPTER 01 NAME point_at_clamped FILE rays.cpp
  REPLACE "return ray.origin + t * ray.direction;" "return ray.origin + std::max(t, real(0)) * ray.direction;"
  TEST "a negative t is a point behind the ray's origin, on the same line"
  HINT "as if t were clamped")
rt_mistake(CHAPTER 01 NAME point_at_origin_forgotten FILE rays.cpp
  REPLACE "return ray.origin + t * ray.direction;" "return t * ray.direction;"
  TEST "t counts whole directions from the origin: the direction is used as it is, not normalized"
  HINT "the origin forgotten")

# --- camera_frame ---
rt_mistake(CHAPTER 01 NAME no_validate FILE rays.cpp
  REPLACE "validate(spec);" ""
  TEST "an invalid camera is rejected with a message that says what is wrong"
  HINT "first call validate.spec.")
rt_mistake(CHAPTER 01 NAME forward_not_normalized FILE rays.cpp
  REPLACE "frame.forward = glm::normalize(spec.look_at - spec.eye);" "frame.forward = spec.look_at - spec.eye;"
  TEST "forward is the unit vector from the eye towards look_at"
  HINT "your forward is look_at - eye, not unit length")
rt_mistake(CHAPTER 01 NAME forward_reversed FILE rays.cpp
  REPLACE "glm::normalize(spec.look_at - spec.eye)" "glm::normalize(spec.eye - spec.look_at)"
  TEST "forward is the unit vector from the eye towards look_at"
  HINT "points from look_at back to the eye")
rt_mistake(CHAPTER 01 NAME left_handed FILE rays.cpp
  REPLACE "glm::cross(frame.forward, spec.up)" "glm::cross(spec.up, frame.forward)"
  TEST "right is forward x up, normalized: perpendicular to the view and to the given up, to the image's right"
  HINT "your right is up x forward")
rt_mistake(CHAPTER 01 NAME right_not_normalized FILE rays.cpp
  REPLACE "glm::normalize(glm::cross(frame.forward, spec.up))" "glm::cross(frame.forward, spec.up)"
  TEST "right is forward x up, normalized: perpendicular to the view and to the given up, to the image's right"
  HINT "your right is forward x up without normalize")
rt_mistake(CHAPTER 01 NAME up_not_orthogonalized FILE rays.cpp
  REPLACE "frame.up = glm::cross(frame.right, frame.forward);" "frame.up = glm::normalize(spec.up);"
  TEST "up' is right x forward: perpendicular to the view, on the side of the given up"
  HINT "your up' is the given up, normalized")
rt_mistake(CHAPTER 01 NAME up_flipped FILE rays.cpp
  REPLACE "glm::cross(frame.right, frame.forward)" "glm::cross(frame.forward, frame.right)"
  TEST "up' is right x forward: perpendicular to the view, on the side of the given up"
  HINT "your up' is forward x right")
rt_mistake(CHAPTER 01 NAME degrees_as_radians FILE rays.cpp
  REPLACE "std::tan(radians(spec.vertical_fov_degrees) / 2)" "std::tan(spec.vertical_fov_degrees / 2)"
  TEST "the image plane is 2 h high: h = tan(fov / 2), the fov in degrees and the full angle"
  HINT "given in degrees")
rt_mistake(CHAPTER 01 NAME fov_as_half_angle FILE rays.cpp
  REPLACE "std::tan(radians(spec.vertical_fov_degrees) / 2)" "std::tan(radians(spec.vertical_fov_degrees))"
  TEST "the image plane is 2 h high: h = tan(fov / 2), the fov in degrees and the full angle"
  HINT "FULL angle")
rt_mistake(CHAPTER 01 NAME aspect_ignored FILE rays.cpp
  REPLACE "frame.half_width = frame.half_height * real(spec.width) / real(spec.height);"
          "frame.half_width = frame.half_height;"
  TEST "the image plane is 2 w wide: w = h * width / height, for 320 x 180, 37 x 23, 640 x 240 and 180 x 320"
  HINT "your w equals h")
rt_mistake(CHAPTER 01 NAME aspect_inverted FILE rays.cpp
  REPLACE "real(spec.width) / real(spec.height)" "real(spec.height) / real(spec.width)"
  TEST "the image plane is 2 w wide: w = h * width / height, for 320 x 180, 37 x 23, 640 x 240 and 180 x 320"
  HINT "the aspect ratio upside down")
rt_mistake(CHAPTER 01 NAME aspect_integer_division FILE rays.cpp
  REPLACE "real(spec.width) / real(spec.height)" "real(spec.width / spec.height)"
  TEST "the image plane is 2 w wide: w = h * width / height, for 320 x 180, 37 x 23, 640 x 240 and 180 x 320"
  HINT "divided in int")

# --- primary_ray ---
rt_mistake(CHAPTER 01 NAME pixel_corner FILE rays.cpp
  REPLACE "(real(x) + real(0.5))" "real(x)" "(real(y) + real(0.5))" "real(y)"
  TEST "the centre pixel of an odd-sized image looks along forward"
  HINT "through the pixel's corner")
rt_mistake(CHAPTER 01 NAME y_not_flipped FILE rays.cpp
  REPLACE "const real v = 1 - 2 * (real(y) + real(0.5)) / real(camera.height);"
          "const real v = 2 * (real(y) + real(0.5)) / real(camera.height) - 1;"
  TEST "the top row looks up and the bottom row looks down"
  HINT "flip y")
rt_mistake(CHAPTER 01 NAME x_flipped FILE rays.cpp
  REPLACE "const real u = 2 * (real(x) + real(0.5)) / real(camera.width) - 1;"
          "const real u = 1 - 2 * (real(x) + real(0.5)) / real(camera.width);"
  TEST "the left column looks left and the right column looks right"
  HINT "mirrored left to right")
rt_mistake(CHAPTER 01 NAME half_sizes_ignored FILE rays.cpp
  REPLACE "(u * camera.half_width)" "u" "(v * camera.half_height)" "v"
  TEST "a ray through any pixel has direction normalize(forward + u w right + v h up')"
  HINT "scale by the image plane's half sizes")
rt_mistake(CHAPTER 01 NAME eye_added FILE rays.cpp
  REPLACE "const vec3 through = camera.forward" "const vec3 through = camera.eye + camera.forward"
  TEST "the centre pixel of an odd-sized image looks along forward"
  HINT "the image-plane point eye")
rt_mistake(CHAPTER 01 NAME direction_not_normalized FILE rays.cpp
  REPLACE "return {camera.eye, glm::normalize(through)};" "return {camera.eye, through};"
  TEST "every primary ray starts at the eye and has a unit direction"
  HINT "normalize the direction")

# --- Slips of notation: a sign, a factor, a term, a variable in the wrong place --------------
rt_mistake(CHAPTER 01 NAME point_at_minus FILE rays.cpp
  REPLACE "return ray.origin + t * ray.direction;" "return ray.origin - t * ray.direction;"
  TEST "t counts whole directions from the origin: the direction is used as it is, not normalized"
  HINT "your point is o - t d, the step taken backwards")
rt_mistake(CHAPTER 01 NAME tan_then_halved FILE rays.cpp
  REPLACE "std::tan(radians(spec.vertical_fov_degrees) / 2)" "std::tan(radians(spec.vertical_fov_degrees)) / 2"
  TEST "the image plane is 2 h high: h = tan(fov / 2), the fov in degrees and the full angle"
  HINT "your h is tan.fov. / 2, the half taken outside the tan")
rt_mistake(CHAPTER 01 NAME half_width_without_h FILE rays.cpp
  REPLACE "frame.half_width = frame.half_height * real(spec.width) / real(spec.height);"
          "frame.half_width = real(spec.width) / real(spec.height);"
  TEST "the image plane is 2 w wide: w = h * width / height, for 320 x 180, 37 x 23, 640 x 240 and 180 x 320"
  HINT "your w is width / height, the factor h left out")
rt_mistake(CHAPTER 01 NAME u_corner_to_corner FILE rays.cpp
  REPLACE "const real u = 2 * (real(x) + real(0.5)) / real(camera.width) - 1;"
          "const real u = 2 * real(x) / real(camera.width - 1) - 1;"
  TEST "a ray through any pixel has direction normalize(forward + u w right + v h up')"
  HINT "your u = 2 x / .width - 1. - 1 puts the first and last columns' centres on the image's edges")
rt_mistake(CHAPTER 01 NAME v_divides_by_width FILE rays.cpp
  REPLACE "const real v = 1 - 2 * (real(y) + real(0.5)) / real(camera.height);"
          "const real v = 1 - 2 * (real(y) + real(0.5)) / real(camera.width);"
  TEST "the centre pixel of an odd-sized image looks along forward"
  HINT "your v divides by width")
rt_mistake(CHAPTER 01 NAME y_flip_off_by_one FILE rays.cpp
  REPLACE "const real v = 1 - 2 * (real(y) + real(0.5)) / real(camera.height);"
          "const real v = 2 * (real(camera.height - y) + real(0.5)) / real(camera.height) - 1;"
  TEST "the centre pixel of an odd-sized image looks along forward"
  HINT "your v is one row off, v = 1 - 2 .y - 0.5. / height .*y flipped as height - y")
rt_mistake(CHAPTER 01 NAME eye_not_copied FILE rays.cpp
  REPLACE "frame.eye = spec.eye;" ""
  TEST "the frame keeps the eye and the image size"
  HINT "copy eye, width and height")
rt_mistake(CHAPTER 01 NAME fov_in_float FILE rays.cpp
  REPLACE "std::tan(radians(spec.vertical_fov_degrees) / 2)" "std::tan(float(radians(spec.vertical_fov_degrees)) / 2)"
  TEST "the image plane is 2 h high: h = tan(fov / 2), the fov in degrees and the full angle"
  HINT "computed in float somewhere")
rt_mistake(CHAPTER 01 NAME w_h_swapped FILE rays.cpp
  REPLACE "(u * camera.half_width)" "(u * camera.half_height)" "(v * camera.half_height)" "(v * camera.half_width)"
  TEST "a ray through any pixel has direction normalize(forward + u w right + v h up')"
  HINT "w and h swapped")
rt_mistake(CHAPTER 01 NAME u_minus_one_forgotten FILE rays.cpp
  REPLACE "const real u = 2 * (real(x) + real(0.5)) / real(camera.width) - 1;"
          "const real u = 2 * (real(x) + real(0.5)) / real(camera.width);"
  TEST "the centre pixel of an odd-sized image looks along forward"
  HINT "columns further along; v is right")
rt_mistake(CHAPTER 01 NAME h_doubled FILE rays.cpp
  REPLACE "frame.half_height = std::tan(" "frame.half_height = 2 * std::tan("
  TEST "the image plane is 2 h high: h = tan(fov / 2), the fov in degrees and the full angle"
  HINT "your h .* is exactly 2 times the right one")
rt_mistake(CHAPTER 01 NAME x_minus_half FILE rays.cpp
  REPLACE "const real u = 2 * (real(x) + real(0.5)) / real(camera.width) - 1;"
          "const real u = 2 * (real(x) - real(0.5)) / real(camera.width) - 1;"
  TEST "the centre pixel of an odd-sized image looks along forward"
  HINT "one column back; v is right")
rt_mistake(CHAPTER 01 NAME u_divides_by_height FILE rays.cpp
  REPLACE "const real u = 2 * (real(x) + real(0.5)) / real(camera.width) - 1;"
          "const real u = 2 * (real(x) + real(0.5)) / real(camera.height) - 1;"
  TEST "the centre pixel of an odd-sized image looks along forward"
  HINT "your u divides by height")
rt_mistake(CHAPTER 01 NAME forward_eye_forgotten FILE rays.cpp
  REPLACE "glm::normalize(spec.look_at - spec.eye)" "glm::normalize(spec.look_at)"
  TEST "forward is the unit vector from the eye towards look_at"
  HINT "your forward is normalize.look_at., the eye left out")

# --- Slips of order: operands exchanged, a step done twice or not at all -----------------------
rt_mistake(CHAPTER 01 NAME o_and_d_swapped FILE rays.cpp
  REPLACE "return ray.origin + t * ray.direction;" "return ray.direction + t * ray.origin;"
  TEST "t counts whole directions from the origin: the direction is used as it is, not normalized"
  HINT "your point is t o . d = d . t o, origin and direction swapped")
rt_mistake(CHAPTER 01 NAME pi_as_3_14159 FILE rays.cpp
  REPLACE "std::tan(radians(spec.vertical_fov_degrees) / 2)" "std::tan(spec.vertical_fov_degrees * real(3.14159) / 180 / 2)"
  TEST "the image plane is 2 h high: h = tan(fov / 2), the fov in degrees and the full angle"
  HINT "a constant written with too few digits .3.14159 for pi.")
rt_mistake(CHAPTER 01 NAME size_swapped_in_frame FILE rays.cpp
  REPLACE "frame.width = spec.width;\n  frame.height = spec.height;" "frame.width = spec.height;\n  frame.height = spec.width;"
  TEST "the frame keeps the eye and the image size"
  HINT "your frame's width and height are swapped")
rt_mistake(CHAPTER 01 NAME origin_on_image_plane FILE rays.cpp
  REPLACE "return {camera.eye, glm::normalize(through)};" "return {camera.eye + through, glm::normalize(through)};"
  TEST "every primary ray starts at the eye and has a unit direction"
  HINT "not at camera.eye")
rt_mistake(CHAPTER 01 NAME v_factor_two_forgotten FILE rays.cpp
  REPLACE "const real v = 1 - 2 * (real(y) + real(0.5)) / real(camera.height);" "const real v = 1 - (real(y) + real(0.5)) / real(camera.height);"
  TEST "the centre pixel of an odd-sized image looks along forward"
  HINT "your v is 1 - .y . 0.5. / height, the factor 2 missing")

# --- issue 15: slips of the kinds no list had (a term as a point, an unset field, int, axes) ---
rt_mistake(CHAPTER 01 NAME point_two_points FILE rays.cpp
  REPLACE "return ray.origin + t * ray.direction;" "return ray.origin + t * (ray.direction - ray.origin);"
  TEST "t counts whole directions from the origin: the direction is used as it is, not normalized"
  HINT "as if d were a second point on the ray")
rt_mistake(CHAPTER 01 NAME right_from_frame_up FILE rays.cpp
  REPLACE "glm::cross(frame.forward, spec.up)" "glm::cross(frame.forward, frame.up)"
  TEST "right is forward x up, normalized: perpendicular to the view and to the given up, to the image's right"
  HINT "your right is NaN, normalize of forward x .0, 0, 0.")
rt_mistake(CHAPTER 01 NAME u_int_division FILE rays.cpp
  REPLACE "const real u = 2 * (real(x) + real(0.5)) / real(camera.width) - 1;" "const real u = (2 * x + 1) / camera.width - 1;"
  TEST "the left column looks left and the right column looks right"
  HINT "your u is .2 x . 1. / width - 1 divided in int")
rt_mistake(CHAPTER 01 NAME right_up_swapped FILE rays.cpp
  REPLACE "(u * camera.half_width) * camera.right" "(u * camera.half_width) * camera.up" "(v * camera.half_height) * camera.up" "(v * camera.half_height) * camera.right"
  TEST "the top row looks up and the bottom row looks down"
  HINT "right and up' swapped")
rt_mistake(CHAPTER 01 NAME eye_subtracted FILE rays.cpp
  REPLACE "return {camera.eye, glm::normalize(through)};" "return {camera.eye, glm::normalize(through - camera.eye)};"
  TEST "the centre pixel of an odd-sized image looks along forward"
  HINT "the eye subtracted")

# --- issue 15: a mutation sweep's slips (one of each kind a line of primary_ray allows) ---
rt_mistake(CHAPTER 01 NAME quarter_pixel FILE rays.cpp
  REPLACE "(real(x) + real(0.5))" "(real(x) + real(0.25))"
  TEST "the centre pixel of an odd-sized image looks along forward"
  HINT "in every pixel your ray passes x . 0.25, where the pixel's centre is x . 0.5")
rt_mistake(CHAPTER 01 NAME v_minus_half FILE rays.cpp
  REPLACE "(real(y) + real(0.5))" "(real(y) - real(0.5))"
  TEST "the centre pixel of an odd-sized image looks along forward"
  HINT "your v is one row off, v = 1 - 2 .y - 0.5. / height")
rt_mistake(CHAPTER 01 NAME xy_exchanged FILE rays.cpp
  REPLACE "2 * (real(x) + real(0.5)) / real(camera.width) - 1;" "2 * (real(y) + real(0.5)) / real(camera.width) - 1;"
          "1 - 2 * (real(y) + real(0.5)) / real(camera.height);" "1 - 2 * (real(x) + real(0.5)) / real(camera.height);"
  TEST "the centre pixel of an odd-sized image looks along forward"
  HINT "your u is computed from the row y and v from the column x, x and y exchanged")
rt_mistake(CHAPTER 01 NAME xy_exchanged_with_sizes FILE rays.cpp
  REPLACE "2 * (real(x) + real(0.5)) / real(camera.width) - 1;" "2 * (real(y) + real(0.5)) / real(camera.height) - 1;"
          "1 - 2 * (real(y) + real(0.5)) / real(camera.height);" "1 - 2 * (real(x) + real(0.5)) / real(camera.width);"
  TEST "the top row looks up and the bottom row looks down"
  HINT "x and y exchanged .with their sizes.")
rt_mistake(CHAPTER 01 NAME u_plus_one FILE rays.cpp
  REPLACE "/ real(camera.width) - 1;" "/ real(camera.width) + 1;"
  TEST "the centre pixel of an odd-sized image looks along forward"
  HINT "your u is 2 .x . 0.5. / width . 1, the - 1 written . 1")
rt_mistake(CHAPTER 01 NAME v_one_plus FILE rays.cpp
  REPLACE "const real v = 1 - 2 *" "const real v = 1 + 2 *"
  TEST "the centre pixel of an odd-sized image looks along forward"
  HINT "your v is 1 . 2 .y . 0.5. / height, the minus written")
rt_mistake(CHAPTER 01 NAME u_precedence FILE rays.cpp
  REPLACE "2 * (real(x) + real(0.5)) / real(camera.width) - 1;" "2 * (real(x) + real(0.5)) / (real(camera.width) - 1);"
  TEST "the centre pixel of an odd-sized image looks along forward"
  HINT "the - 1 inside the division")
rt_mistake(CHAPTER 01 NAME v_precedence FILE rays.cpp
  REPLACE "1 - 2 * (real(y) + real(0.5)) / real(camera.height);" "(1 - 2 * (real(y) + real(0.5))) / real(camera.height);"
  TEST "the centre pixel of an odd-sized image looks along forward"
  HINT "the 1 inside the division")
rt_mistake(CHAPTER 01 NAME u_centre_over_width_minus_one FILE rays.cpp
  REPLACE "(real(x) + real(0.5)) / real(camera.width)" "(real(x) + real(0.5)) / real(camera.width - 1)"
  TEST "the centre pixel of an odd-sized image looks along forward"
  HINT "the pixel's centre over width - 1")
rt_mistake(CHAPTER 01 NAME right_from_look_at FILE rays.cpp
  REPLACE "glm::cross(frame.forward, spec.up)" "glm::cross(spec.look_at, spec.up)"
  TEST "right is forward x up, normalized: perpendicular to the view and to the given up, to the image's right"
  HINT "your right is normalize.look_at x up.")
rt_mistake(CHAPTER 01 NAME up_from_given_up FILE rays.cpp
  REPLACE "glm::cross(frame.right, frame.forward)" "glm::cross(frame.right, spec.up)"
  TEST "up' is right x forward: perpendicular to the view, on the side of the given up"
  HINT "your up' is right x up, with the given up where forward was meant")
rt_mistake(CHAPTER 01 NAME direction_forward FILE rays.cpp
  REPLACE "return {camera.eye, glm::normalize(through)};" "return {camera.eye, camera.forward};"
  TEST "the top row looks up and the bottom row looks down"
  HINT "every ray of yours is forward, whatever the pixel")
rt_mistake(CHAPTER 01 NAME fov_doubled FILE rays.cpp
  REPLACE "std::tan(radians(spec.vertical_fov_degrees) / 2)" "std::tan(radians(spec.vertical_fov_degrees) * 2)"
  TEST "the image plane is 2 h high: h = tan(fov / 2), the fov in degrees and the full angle"
  HINT "that is the tangent of 2 fov")
rt_mistake(CHAPTER 01 NAME fov_quartered FILE rays.cpp
  REPLACE "std::tan(radians(spec.vertical_fov_degrees) / 2)" "std::tan(radians(spec.vertical_fov_degrees) / 4)"
  TEST "the image plane is 2 h high: h = tan(fov / 2), the fov in degrees and the full angle"
  HINT "that is the tangent of fov / 4")

# --- The tan left out: h is the half angle itself -----------------------------------------------
rt_mistake(CHAPTER 01 NAME h_no_tan FILE rays.cpp
  REPLACE "std::tan(radians(spec.vertical_fov_degrees) / 2)" "radians(spec.vertical_fov_degrees) / 2"
  TEST "the image plane is 2 h high: h = tan(fov / 2), the fov in degrees and the full angle"
  HINT "your h is fov / 2 in radians, the half angle itself, without the tan")
