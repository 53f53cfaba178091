// Chapter 01: rays and the pinhole camera. Scenarios from the lecture (docs/01_rays.md).
//
// Every check that fails says what was asked, what came back, and one hint. The hint comes
// from the chapter's typical mistakes, each written below as a small model of the computation
// (Slip): the test runs every model on the same cases as your code, and the first model that
// gives your answers on ALL of them names your mistake. When none does, the fallback says
// which property fails and which section of the page to read. The cameras are general on
// purpose: not at the origin, not looking along an axis, up not perpendicular to the view,
// fields of view other than 90 degrees, and sizes such as 320 x 180 and 37 x 23 whose aspect
// ratio is not a whole number, so that no two mistakes give the same answer by coincidence.
#include "01_rays/rays.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <initializer_list>
#include <sstream>
#include <string>
#include <vector>

#include "rt/error.h"
#include "support/rt_test.h"

using namespace rt;
using rt::test::num;
using rt::test::Random;
using rt::test::str;

namespace {

// --- Tolerances ----------------------------------------------------------------------------
// A correct unit vector (normalize, or v / length(v)) has length 1 to within a few units in
// the last place of 1.0 (2.2e-16 each); 1e-12 leaves room for any correct order of operations.
constexpr real k_unit_tolerance = 1e-12;
// A correct answer may order its arithmetic differently from the test's formula: it then
// differs by a few ulp of its largest term. Relative to the size of what is compared.
constexpr real k_same_tolerance = 1e-12;
// A mistake's model "reproduces" your answer when they agree to this relative difference:
// loose against differences in operation order (about 1e-15), tight against every other
// mistake, which on these general values differs by 1e-3 or more.
constexpr real k_model_tolerance = 1e-9;
// Angles come from atan2 and atan of the test's own formulas; a correct ray agrees to about
// 1e-15 rad. 1e-9 rad is far below any mistake (half a pixel is more than 1e-3 rad here).
constexpr real k_angle_tolerance = 1e-9;
// A pixel width is the difference of two neighbouring rays on the image plane: that
// subtraction cancels up to 3 digits, so k_same_tolerance is widened by 1e3.
constexpr real k_pixel_size_tolerance = k_same_tolerance * 1e3;
// A pixel index read back from a wrong ray is a whole or half number to within the rounding
// of its u, v (about 1e-13 pixel); 1e-6 pixel is far below the half-pixel slips it names.
constexpr real k_pixel_shift_tolerance = 1e-6;
// o and d are too close to parallel to write a point as a o + b d when sin^2 of their angle
// (det / (o.o d.d)) is below this: 1 / det would amplify rounding past k_model_tolerance.
constexpr real k_parallel_sin2 = 1e-6;
// Random cameras keep |up x forward| (unit vectors) above this, so that the models' frames
// are well conditioned (their error grows as 1 / sin of the angle of up to the view).
constexpr real k_random_up_view_sine = 0.1;

bool close(real a, real b, real tolerance) {
  return std::abs(a - b) <= tolerance * std::max(real(1), std::abs(b));
}
bool close(const vec3& a, const vec3& b, real tolerance) {
  return glm::length(a - b) <= tolerance * std::max(real(1), glm::length(b));
}

// atan2 of |a x b| and a.b is accurate for small angles, where acos(a.b) is not.
real angle_between(const vec3& a, const vec3& b) {
  return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
}
real degrees(real radians) { return radians * (180 / k_pi); }

// Numbers and vectors in full precision (%.17g), so that a case can be pasted back.
std::string text(const vec3& v) { return str(v); }
std::string text(real x) { return num(x); }

// --- The typical mistakes, as models ---------------------------------------------------------
enum class Slip {
  none,
  // point_at
  point_direction_normalized,
  point_t_clamped,
  point_origin_forgotten,
  point_minus,
  point_t_on_origin,
  point_o_d_swapped,
  point_t_times_sum,
  point_two_points,
  point_abs_t,
  point_t_ignored,
  // camera_frame
  forward_not_normalized,
  forward_reversed,
  forward_eye_forgotten,
  forward_plus,
  left_handed,
  right_from_zero_up,
  right_not_normalized,
  up_not_orthogonalized,
  up_as_given,
  up_flipped,
  degrees_as_radians,
  full_fov_as_half,
  tan_halved,
  h_atan,
  h_sine,
  h_cotangent,
  h_no_tan,  // h = radians(fov) / 2, the half angle itself
  aspect_ignored,
  aspect_inverted,
  aspect_integer_division,
  w_without_h,
  w_tan_of_scaled_angle,
  size_swapped,
  right_from_look_at,
  up_from_given_up,
  // primary_ray
  pixel_corner,
  y_not_flipped,
  x_flipped,
  half_sizes_ignored,
  eye_added,
  direction_not_normalized,
  origin_not_eye,
  edges_to_edges,
  u_edges_to_edges,
  v_edges_to_edges,
  v_over_width,
  u_over_height,
  y_flip_off_by_one,
  w_h_swapped,
  u_factor_two_missing,
  v_factor_two_missing,
  u_int_division,
  v_int_division,
  forward_left_out,
  right_up_swapped,
  eye_subtracted,
  u_plus_one,
  v_one_plus,
  xy_exchanged,
  xy_exchanged_with_sizes,
  u_precedence,
  v_precedence,
  u_centre_over_width_minus_one,
  direction_forward,
};

const std::initializer_list<Slip> k_point_slips = {Slip::point_direction_normalized,
                                                   Slip::point_t_clamped,
                                                   Slip::point_origin_forgotten,
                                                   Slip::point_minus,
                                                   Slip::point_t_on_origin,
                                                   Slip::point_o_d_swapped,
                                                   Slip::point_t_times_sum,
                                                   Slip::point_two_points,
                                                   Slip::point_abs_t,
                                                   Slip::point_t_ignored};
const std::initializer_list<Slip> k_frame_slips = {Slip::forward_not_normalized,
                                                   Slip::forward_reversed,
                                                   Slip::forward_eye_forgotten,
                                                   Slip::forward_plus,
                                                   Slip::left_handed,
                                                   Slip::right_from_zero_up,
                                                   Slip::right_not_normalized,
                                                   Slip::up_not_orthogonalized,
                                                   Slip::up_as_given,
                                                   Slip::up_flipped,
                                                   Slip::degrees_as_radians,
                                                   Slip::full_fov_as_half,
                                                   Slip::tan_halved,
                                                   Slip::h_atan,
                                                   Slip::h_sine,
                                                   Slip::h_cotangent,
                                                   Slip::h_no_tan,
                                                   Slip::aspect_ignored,
                                                   Slip::aspect_inverted,
                                                   Slip::aspect_integer_division,
                                                   Slip::w_without_h,
                                                   Slip::w_tan_of_scaled_angle,
                                                   Slip::size_swapped,
                                                   Slip::right_from_look_at,
                                                   Slip::up_from_given_up};
const std::initializer_list<Slip> k_ray_slips = {Slip::pixel_corner,
                                                 Slip::y_not_flipped,
                                                 Slip::x_flipped,
                                                 Slip::half_sizes_ignored,
                                                 Slip::eye_added,
                                                 Slip::direction_not_normalized,
                                                 Slip::origin_not_eye,
                                                 Slip::edges_to_edges,
                                                 Slip::u_edges_to_edges,
                                                 Slip::v_edges_to_edges,
                                                 Slip::v_over_width,
                                                 Slip::u_over_height,
                                                 Slip::y_flip_off_by_one,
                                                 Slip::w_h_swapped,
                                                 Slip::u_factor_two_missing,
                                                 Slip::v_factor_two_missing,
                                                 Slip::u_int_division,
                                                 Slip::v_int_division,
                                                 Slip::forward_left_out,
                                                 Slip::right_up_swapped,
                                                 Slip::eye_subtracted,
                                                 Slip::u_plus_one,
                                                 Slip::v_one_plus,
                                                 Slip::xy_exchanged,
                                                 Slip::xy_exchanged_with_sizes,
                                                 Slip::u_precedence,
                                                 Slip::v_precedence,
                                                 Slip::u_centre_over_width_minus_one,
                                                 Slip::direction_forward};
std::vector<Slip> all_camera_slips() {
  std::vector<Slip> slips(k_frame_slips);
  slips.insert(slips.end(), k_ray_slips.begin(), k_ray_slips.end());
  return slips;
}

const char* name_of(Slip s) {
  switch (s) {
    case Slip::none:
      return "no mistake";
    case Slip::point_direction_normalized:
      return "point_at normalizes the direction";
    case Slip::point_t_clamped:
      return "point_at clamps t to t >= 0";
    case Slip::point_origin_forgotten:
      return "point_at forgets the origin";
    case Slip::point_minus:
      return "o - t d";
    case Slip::point_t_on_origin:
      return "t o + d";
    case Slip::point_o_d_swapped:
      return "d + t o";
    case Slip::forward_eye_forgotten:
      return "forward = normalize(look_at)";
    case Slip::point_t_times_sum:
      return "t (o + d)";
    case Slip::point_two_points:
      return "o + t (d - o)";
    case Slip::point_abs_t:
      return "o + |t| d";
    case Slip::point_t_ignored:
      return "o + d";
    case Slip::forward_plus:
      return "forward = normalize(look_at + eye)";
    case Slip::right_from_zero_up:
      return "right = normalize(forward x (0, 0, 0))";
    case Slip::h_sine:
      return "h = sin(fov / 2)";
    case Slip::h_cotangent:
      return "h = 1 / tan(fov / 2)";
    case Slip::h_no_tan:
      return "h = radians(fov) / 2";
    case Slip::w_tan_of_scaled_angle:
      return "w = tan(fov / 2 * width / height)";
    case Slip::size_swapped:
      return "width and height swapped";
    case Slip::u_factor_two_missing:
      return "u = (x + 0.5) / width - 1";
    case Slip::v_factor_two_missing:
      return "v = 1 - (y + 0.5) / height";
    case Slip::u_int_division:
      return "u = (2 x + 1) / width - 1 in int";
    case Slip::v_int_division:
      return "v = 1 - (2 y + 1) / height in int";
    case Slip::forward_left_out:
      return "u w right + v h up', forward left out";
    case Slip::right_up_swapped:
      return "u w up' + v h right";
    case Slip::eye_subtracted:
      return "normalize(through - eye)";
    case Slip::h_atan:
      return "h = atan(fov / 2)";
    case Slip::tan_halved:
      return "h = tan(fov) / 2";
    case Slip::w_without_h:
      return "w = width / height";
    case Slip::edges_to_edges:
      return "u = 2 x / (width - 1) - 1";
    case Slip::u_edges_to_edges:
      return "u = 2 x / (width - 1) - 1";
    case Slip::v_edges_to_edges:
      return "v = 1 - 2 y / (height - 1)";
    case Slip::v_over_width:
      return "v divided by width";
    case Slip::u_over_height:
      return "u divided by height";
    case Slip::y_flip_off_by_one:
      return "y flipped as height - y";
    case Slip::w_h_swapped:
      return "u h right + v w up'";
    case Slip::forward_not_normalized:
      return "forward not normalized";
    case Slip::forward_reversed:
      return "forward = eye - look_at";
    case Slip::left_handed:
      return "right = up x forward";
    case Slip::right_not_normalized:
      return "right not normalized";
    case Slip::up_not_orthogonalized:
      return "up' = normalize(up)";
    case Slip::up_as_given:
      return "up' = up";
    case Slip::up_flipped:
      return "up' = forward x right";
    case Slip::degrees_as_radians:
      return "degrees passed to tan";
    case Slip::full_fov_as_half:
      return "h = tan(fov)";
    case Slip::aspect_ignored:
      return "w = h";
    case Slip::aspect_inverted:
      return "w = h * height / width";
    case Slip::aspect_integer_division:
      return "w = h * (width / height) in int";
    case Slip::pixel_corner:
      return "the pixel's corner";
    case Slip::y_not_flipped:
      return "y not flipped";
    case Slip::x_flipped:
      return "x flipped";
    case Slip::half_sizes_ignored:
      return "u, v not scaled by w, h";
    case Slip::eye_added:
      return "the image-plane point as direction";
    case Slip::direction_not_normalized:
      return "direction not normalized";
    case Slip::origin_not_eye:
      return "origin (0, 0, 0)";
    case Slip::right_from_look_at:
      return "right = normalize(look_at x up)";
    case Slip::up_from_given_up:
      return "up' = right x up";
    case Slip::u_plus_one:
      return "u = 2 (x + 0.5) / width + 1";
    case Slip::v_one_plus:
      return "v = 1 + 2 (y + 0.5) / height";
    case Slip::xy_exchanged:
      return "u from y, v from x";
    case Slip::xy_exchanged_with_sizes:
      return "u from y / height, v from x / width";
    case Slip::u_precedence:
      return "u = 2 (x + 0.5) / (width - 1)";
    case Slip::v_precedence:
      return "v = (1 - 2 (y + 0.5)) / height";
    case Slip::u_centre_over_width_minus_one:
      return "u = 2 (x + 0.5) / (width - 1) - 1";
    case Slip::direction_forward:
      return "direction = forward";
  }
  return "?";
}

// Each hint in the page's notation (o, d, t; forward, right, up', h, w, u, v, fov), with the
// section to read.
std::string hint_of(Slip s) {
  const std::string frame = "; see docs/01_rays.md#building-the-cameras-frame";
  const std::string rays = "; see docs/01_rays.md#generating-primary-rays";
  switch (s) {
    case Slip::none:
      return "";
    case Slip::point_direction_normalized:
      return "hint: your point is o + t normalize(d): r(t) = o + t d uses the direction as it is, "
             "do not "
             "normalize it (t counts whole directions); see "
             "docs/01_rays.md#exercise-1-the-point-on-a-ray";
    case Slip::point_t_clamped:
      return "hint: your point for a negative t is the origin, as if t were clamped to t >= 0: "
             "point_at takes any "
             "t, and a negative t is a point behind o on the same line; see "
             "docs/01_rays.md#the-ray-equation";
    case Slip::point_origin_forgotten:
      return "hint: your point is t d, the origin forgotten: r(t) = o + t d; see "
             "docs/01_rays.md#the-ray-equation";
    case Slip::point_minus:
      return "hint: your point is o - t d, the step taken backwards: r(t) = o + t d; see "
             "docs/01_rays.md#the-ray-equation";
    case Slip::point_t_on_origin:
      return "hint: your point is t o + d = d + t o, origin and direction swapped (t on the "
             "origin): r(t) = o + t d, t scales the direction; see "
             "docs/01_rays.md#the-ray-equation";
    case Slip::point_o_d_swapped:
      return "hint: your point is d + t o, origin and direction swapped: r(t) = o + t d; see "
             "docs/01_rays.md#the-ray-equation";
    case Slip::point_t_times_sum:
      return "hint: your point is t (o + d), t on the origin too: r(t) = o + t d, only the "
             "direction is scaled by t; see docs/01_rays.md#the-ray-equation";
    case Slip::point_two_points:
      return "hint: your point is o + t (d - o), as if d were a second point on the ray: d is "
             "the direction itself, r(t) = o + t d; see docs/01_rays.md#the-ray-equation";
    case Slip::point_abs_t:
      return "hint: your point is o + |t| d, t taken without its sign: a negative t is a point "
             "behind o, r(t) = o + t d for any t; see docs/01_rays.md#the-ray-equation";
    case Slip::point_t_ignored:
      return "hint: your point is o + d whatever t, t left out: r(t) = o + t d; see "
             "docs/01_rays.md#the-ray-equation";
    case Slip::forward_plus:
      return "hint: your forward is normalize(look_at + eye), a sign: the vector from the eye "
             "to look_at is the difference, forward = normalize(look_at - eye)" +
             frame;
    case Slip::right_from_zero_up:
      return "hint: your right is NaN, normalize of forward x (0, 0, 0): cross forward with the "
             "camera's given up (spec.up), not the frame's up', which is not computed yet; right "
             "= normalize(forward x up)" +
             frame;
    case Slip::h_sine:
      return "hint: your h is sin(fov / 2): the image plane at distance 1 is tan(fov / 2) high "
             "above forward, h = half_height = tan(radians(fov) / 2)" +
             frame;
    case Slip::h_cotangent:
      return "hint: your h is 1 / tan(fov / 2) (the focal length for a height of 2): at "
             "distance 1 the image plane reaches h = half_height = tan(radians(fov) / 2)" +
             frame;
    case Slip::h_no_tan:
      return "hint: your h is fov / 2 in radians, the half angle itself, without the tan: the "
             "image plane at distance 1 reaches h = half_height = tan(radians(fov) / 2)" +
             frame;
    case Slip::w_tan_of_scaled_angle:
      return "hint: your w is tan(fov / 2 * width / height), the angle scaled: scale the "
             "image plane's size, not the angle, w = half_width = h * width / height" +
             frame;
    case Slip::size_swapped:
      return "hint: your frame's width and height are swapped (width = camera height, height = "
             "camera width): copy width into width and height into height" +
             std::string("; see docs/01_rays.md#exercise-2-the-cameras-frame");
    case Slip::u_factor_two_missing:
      return "hint: your u is (x + 0.5) / width - 1, the factor 2 missing, so u only reaches "
             "[-1, 0]: u = 2 (x + 0.5) / width - 1 maps the columns onto [-1, 1]" +
             rays;
    case Slip::v_factor_two_missing:
      return "hint: your v is 1 - (y + 0.5) / height, the factor 2 missing, so v only reaches "
             "[0, 1]: v = 1 - 2 (y + 0.5) / height maps the rows onto [1, -1]" +
             rays;
    case Slip::u_int_division:
      return "hint: your u is (2 x + 1) / width - 1 divided in int, so it is a whole number: "
             "divide in real, u = 2 (x + 0.5) / width - 1 with real(x), real(width)" +
             rays;
    case Slip::v_int_division:
      return "hint: your v is 1 - (2 y + 1) / height divided in int, so it is a whole number: "
             "divide in real, v = 1 - 2 (y + 0.5) / height with real(y), real(height)" +
             rays;
    case Slip::forward_left_out:
      return "hint: your direction is normalize(u w right + v h up'), forward left out (NaN at "
             "the centre, where u = v = 0): direction = normalize(forward + u w right + v h up')" +
             rays;
    case Slip::right_up_swapped:
      return "hint: your ray goes through forward + u w up' + v h right, right and up' swapped: "
             "u goes along right, v along up'" +
             rays;
    case Slip::eye_subtracted:
      return "hint: your direction is normalize(forward + u w right + v h up' - eye), the eye "
             "subtracted: forward + u w right + v h up' is already a direction (the image-plane "
             "point minus the eye)" +
             rays;
    case Slip::forward_eye_forgotten:
      return "hint: your forward is normalize(look_at), the eye left out: forward = "
             "normalize(look_at - eye), from the eye towards look_at" +
             frame;
    case Slip::h_atan:
      return "hint: your h is atan(fov / 2): h = half_height = tan(fov / 2), the tangent of the "
             "half-angle" +
             frame;
    case Slip::tan_halved:
      return "hint: your h is tan(fov) / 2, the half taken outside the tan: halve the angle "
             "first, h = half_height = tan(radians(fov) / 2)" +
             frame;
    case Slip::w_without_h:
      return "hint: your w is width / height, the factor h left out: w = half_width = h * width "
             "/ height" +
             frame;
    case Slip::edges_to_edges:
      return "hint: your u and v put the first and last pixels' centres on the image's edges "
             "(u = 2 x / (width - 1) - 1): the centres are half a pixel inside, u = 2 (x + 0.5) "
             "/ width - 1, v = 1 - 2 (y + 0.5) / height" +
             rays;
    case Slip::u_edges_to_edges:
      return "hint: your u = 2 x / (width - 1) - 1 puts the first and last columns' centres on "
             "the image's edges: the centres are half a pixel inside, u = 2 (x + 0.5) / width - 1" +
             rays;
    case Slip::v_edges_to_edges:
      return "hint: your v = 1 - 2 y / (height - 1) puts the top and bottom rows' centres on the "
             "image's edges: the centres are half a pixel inside, v = 1 - 2 (y + 0.5) / height" +
             rays;
    case Slip::v_over_width:
      return "hint: your v divides by width: v = 1 - 2 (y + 0.5) / height, rows over the height" +
             rays;
    case Slip::u_over_height:
      return "hint: your u divides by height: u = 2 (x + 0.5) / width - 1, columns over the "
             "width" +
             rays;
    case Slip::y_flip_off_by_one:
      return "hint: your v is one row off, v = 1 - 2 (y - 0.5) / height (y - 0.5 for y + 0.5, "
             "or y flipped as height - y instead of height - 1 - y): v = 1 - 2 (y + 0.5) / height" +
             rays;
    case Slip::w_h_swapped:
      return "hint: your ray goes through forward + u h right + v w up', w and h swapped: u "
             "scales with w = half_width, v with h = half_height" +
             rays;
    case Slip::forward_not_normalized:
      return "hint: your forward is look_at - eye, not unit length: forward = normalize(look_at - "
             "eye)" +
             frame;
    case Slip::forward_reversed:
      return "hint: your forward points from look_at back to the eye: forward = normalize(look_at "
             "- eye), "
             "not eye - look_at" +
             frame;
    case Slip::left_handed:
      return "hint: your right is up x forward, which points left: right = normalize(forward x "
             "up); the order "
             "of a cross product matters, b x a = -(a x b)" +
             frame;
    case Slip::right_not_normalized:
      return "hint: your right is forward x up without normalize: its length is the sine of the "
             "angle between "
             "forward and up, not 1; right = normalize(forward x up)" +
             frame;
    case Slip::up_not_orthogonalized:
      return "hint: your up' is the given up, normalized; but the given up need not be "
             "perpendicular to the "
             "view: up' = right x forward" +
             frame;
    case Slip::up_as_given:
      return "hint: your up' is the given up as it is; it need not be unit or perpendicular to the "
             "view: "
             "up' = right x forward" +
             frame;
    case Slip::up_flipped:
      return "hint: your up' is forward x right, which points down: up' = right x forward" + frame;
    case Slip::degrees_as_radians:
      return "hint: your h is tan(fov / 2) of the fov in degrees: the field of view is given in "
             "degrees; "
             "h = half_height = tan(radians(fov) / 2)" +
             frame;
    case Slip::full_fov_as_half:
      return "hint: your h is tan(fov): the field of view is the FULL angle between the top and "
             "bottom edges, "
             "so h = half_height = tan(fov / 2)" +
             frame;
    case Slip::aspect_ignored:
      return "hint: your w equals h (half_width = half_height, the aspect ratio forgotten): pixels "
             "are square, "
             "so w = h * width / height" +
             frame;
    case Slip::aspect_inverted:
      return "hint: your w is h * height / width, the aspect ratio upside down: w = h * width / "
             "height" +
             frame;
    case Slip::aspect_integer_division:
      return "hint: your w is h * (width / height) divided in int (37 / 23 = 1, 640 / 240 = 2): "
             "convert to "
             "real before dividing, w = h * real(width) / real(height)" +
             frame;
    case Slip::pixel_corner:
      return "hint: your ray goes through the pixel's corner (x, y); it must pass the pixel's "
             "centre "
             "(x + 0.5, y + 0.5): u = 2 (x + 0.5) / width - 1, v = 1 - 2 (y + 0.5) / height" +
             rays;
    case Slip::y_not_flipped:
      return "hint: your v grows downwards: image y counts rows DOWN, up' points UP, so flip y: "
             "v = 1 - 2 (y + 0.5) / height" +
             rays;
    case Slip::x_flipped:
      return "hint: your u is 1 - 2 (x + 0.5) / width, mirrored left to right: image x grows along "
             "right, "
             "u = 2 (x + 0.5) / width - 1; only v is flipped" +
             rays;
    case Slip::half_sizes_ignored:
      return "hint: your ray goes through forward + u right + v up': scale by the image plane's "
             "half sizes, "
             "direction = normalize(forward + u w right + v h up') with w = half_width, h = "
             "half_height" +
             rays;
    case Slip::eye_added:
      return "hint: your direction is the image-plane point eye + forward + u w right + v h up', "
             "normalized: "
             "the direction is that point minus the eye, normalize(forward + u w right + v h up')" +
             rays;
    case Slip::direction_not_normalized:
      return "hint: your direction is forward + u w right + v h up' as it is: normalize the "
             "direction, so that "
             "t is the distance from the eye" +
             rays;
    case Slip::origin_not_eye:
      return "hint: your ray starts at (0, 0, 0): every primary ray starts at camera.eye" + rays;
    case Slip::right_from_look_at:
      return "hint: your right is normalize(look_at x up), the point look_at where the view "
             "direction was meant: right = normalize(forward x up), forward = normalize(look_at "
             "- eye)" +
             frame;
    case Slip::up_from_given_up:
      return "hint: your up' is right x up, with the given up where forward was meant: up' = "
             "right x forward (perpendicular to both)" +
             frame;
    case Slip::u_plus_one:
      return "hint: your u is 2 (x + 0.5) / width + 1, the - 1 written + 1: u then runs over [1, "
             "3], off the image; u = 2 (x + 0.5) / width - 1 maps the columns onto [-1, 1]" +
             rays;
    case Slip::v_one_plus:
      return "hint: your v is 1 + 2 (y + 0.5) / height, the minus written +: v then runs over [1, "
             "3], off the image; v = 1 - 2 (y + 0.5) / height maps the rows onto [1, -1]" +
             rays;
    case Slip::xy_exchanged:
      return "hint: your u is computed from the row y and v from the column x, x and y "
             "exchanged: u = 2 (x + 0.5) / width - 1 goes with the column x, v = 1 - 2 (y + 0.5) "
             "/ height with the row y" +
             rays;
    case Slip::xy_exchanged_with_sizes:
      return "hint: your u is 2 (y + 0.5) / height - 1 and v is 1 - 2 (x + 0.5) / width, x and y "
             "exchanged (with their sizes): u goes with the column x and width, v with the row y "
             "and height" +
             rays;
    case Slip::u_precedence:
      return "hint: your u is 2 (x + 0.5) / (width - 1), the - 1 inside the division (a missing "
             "pair of brackets): u = 2 (x + 0.5) / width - 1, the 1 subtracted after dividing" +
             rays;
    case Slip::v_precedence:
      return "hint: your v is (1 - 2 (y + 0.5)) / height, the 1 inside the division (brackets "
             "around 1 - 2 (y + 0.5)): v = 1 - 2 (y + 0.5) / height, only 2 (y + 0.5) is divided" +
             rays;
    case Slip::u_centre_over_width_minus_one:
      return "hint: your u is 2 (x + 0.5) / (width - 1) - 1, the pixel's centre over width - 1: "
             "with x + 0.5 the columns span width, u = 2 (x + 0.5) / width - 1" +
             rays;
    case Slip::direction_forward:
      return "hint: every ray of yours is forward, whatever the pixel: the direction is "
             "normalize(forward + u w right + v h up'), through the pixel's own (u, v)" +
             rays;
  }
  return "";
}

vec3 model_point(const Ray& ray, real t, Slip s) {
  switch (s) {
    case Slip::point_direction_normalized:
      return ray.origin + t * glm::normalize(ray.direction);
    case Slip::point_t_clamped:
      return ray.origin + std::max(t, real(0)) * ray.direction;
    case Slip::point_origin_forgotten:
      return t * ray.direction;
    case Slip::point_minus:
      return ray.origin - t * ray.direction;
    case Slip::point_t_on_origin:
      return t * ray.origin + ray.direction;
    case Slip::point_o_d_swapped:
      return ray.direction + t * ray.origin;
    case Slip::point_t_times_sum:
      return t * (ray.origin + ray.direction);
    case Slip::point_two_points:
      return ray.origin + t * (ray.direction - ray.origin);
    case Slip::point_abs_t:
      return ray.origin + std::abs(t) * ray.direction;
    case Slip::point_t_ignored:
      return ray.origin + ray.direction;
    default:
      return ray.origin + t * ray.direction;
  }
}

// The page's frame (Slip::none), or the frame a mistake makes.
CameraFrame model_frame(const CameraSpec& spec, Slip s) {
  CameraFrame f;
  f.eye = spec.eye;
  f.forward = s == Slip::forward_eye_forgotten ? spec.look_at
              : s == Slip::forward_plus        ? spec.look_at + spec.eye
                                               : spec.look_at - spec.eye;
  if (s == Slip::forward_reversed) f.forward = -f.forward;
  if (s != Slip::forward_not_normalized) f.forward = glm::normalize(f.forward);
  f.right = s == Slip::left_handed          ? glm::cross(spec.up, f.forward)
            : s == Slip::right_from_look_at ? glm::cross(spec.look_at, spec.up)
                                            : glm::cross(f.forward, spec.up);
  if (s == Slip::right_from_zero_up) f.right = glm::cross(f.forward, vec3(0));
  if (s != Slip::right_not_normalized) f.right = glm::normalize(f.right);
  f.up = s == Slip::up_not_orthogonalized ? glm::normalize(spec.up)
         : s == Slip::up_as_given         ? spec.up
         : s == Slip::up_flipped          ? glm::cross(f.forward, f.right)
         : s == Slip::up_from_given_up    ? glm::cross(f.right, spec.up)
                                          : glm::cross(f.right, f.forward);
  const real fov = radians(spec.vertical_fov_degrees);
  f.half_height = s == Slip::degrees_as_radians ? std::tan(spec.vertical_fov_degrees / 2)
                  : s == Slip::full_fov_as_half ? std::tan(fov)
                  : s == Slip::tan_halved       ? std::tan(fov) / 2
                  : s == Slip::h_atan           ? std::atan(fov / 2)
                  : s == Slip::h_sine           ? std::sin(fov / 2)
                  : s == Slip::h_cotangent      ? 1 / std::tan(fov / 2)
                  : s == Slip::h_no_tan         ? fov / 2
                                                : std::tan(fov / 2);
  f.half_width =
      s == Slip::aspect_ignored            ? f.half_height
      : s == Slip::aspect_inverted         ? f.half_height * real(spec.height) / real(spec.width)
      : s == Slip::aspect_integer_division ? f.half_height * real(spec.width / spec.height)
      : s == Slip::w_without_h             ? real(spec.width) / real(spec.height)
      : s == Slip::w_tan_of_scaled_angle ? std::tan(fov / 2 * real(spec.width) / real(spec.height))
                                         : f.half_height * real(spec.width) / real(spec.height);
  f.width = s == Slip::size_swapped ? spec.height : spec.width;
  f.height = s == Slip::size_swapped ? spec.width : spec.height;
  return f;
}

// The frame the page's formulas give: what the primary_ray tests use, so that exercise 3 can
// be done before exercise 2.
CameraFrame reference_frame(const CameraSpec& spec) { return model_frame(spec, Slip::none); }

Ray model_ray(const CameraFrame& c, int x, int y, Slip s) {
  const real px = s == Slip::pixel_corner ? real(x) : real(x) + real(0.5);
  const real py = s == Slip::pixel_corner ? real(y) : real(y) + real(0.5);
  const real across = s == Slip::u_over_height ? real(c.height) : real(c.width);
  const real down = s == Slip::v_over_width ? real(c.width) : real(c.height);
  real u = s == Slip::x_flipped ? 1 - 2 * px / across : 2 * px / across - 1;
  real v = s == Slip::y_not_flipped ? 2 * py / down - 1 : 1 - 2 * py / down;
  if (s == Slip::edges_to_edges || s == Slip::u_edges_to_edges)
    u = 2 * real(x) / real(c.width - 1) - 1;
  if (s == Slip::edges_to_edges || s == Slip::v_edges_to_edges)
    v = 1 - 2 * real(y) / real(c.height - 1);
  if (s == Slip::y_flip_off_by_one) v = 2 * (real(c.height - y) + real(0.5)) / down - 1;
  if (s == Slip::u_factor_two_missing) u = px / across - 1;
  if (s == Slip::v_factor_two_missing) v = 1 - py / down;
  if (s == Slip::u_int_division) u = real((2 * x + 1) / c.width) - 1;
  if (s == Slip::v_int_division) v = 1 - real((2 * y + 1) / c.height);
  if (s == Slip::u_plus_one) u = 2 * px / across + 1;
  if (s == Slip::v_one_plus) v = 1 + 2 * py / down;
  if (s == Slip::xy_exchanged) u = 2 * py / across - 1, v = 1 - 2 * px / down;
  if (s == Slip::xy_exchanged_with_sizes) u = 2 * py / down - 1, v = 1 - 2 * px / across;
  if (s == Slip::u_precedence) u = 2 * px / (across - 1);
  if (s == Slip::v_precedence) v = (1 - 2 * py) / down;
  if (s == Slip::u_centre_over_width_minus_one) u = 2 * px / (across - 1) - 1;
  real w = s == Slip::half_sizes_ignored ? 1 : c.half_width;
  real h = s == Slip::half_sizes_ignored ? 1 : c.half_height;
  if (s == Slip::w_h_swapped) std::swap(w, h);
  vec3 through = s == Slip::forward_left_out   ? (u * w) * c.right + (v * h) * c.up
                 : s == Slip::right_up_swapped ? c.forward + (u * w) * c.up + (v * h) * c.right
                                               : c.forward + (u * w) * c.right + (v * h) * c.up;
  if (s == Slip::eye_added) through += c.eye;
  if (s == Slip::eye_subtracted) through -= c.eye;
  if (s == Slip::direction_forward) through = c.forward;
  if (s != Slip::direction_not_normalized) through = glm::normalize(through);
  return {s == Slip::origin_not_eye ? vec3(0, 0, 0) : c.eye, through};
}

// NaN reproduces NaN: a model of a 0/0 (normalize of a zero vector) explains a NaN answer.
bool reproduces(const vec3& model, const vec3& got) {
  if (!is_finite(model) || !is_finite(got)) return !is_finite(model) && !is_finite(got);
  return close(got, model, k_model_tolerance);
}
bool reproduces(real model, real got) {
  if (!std::isfinite(model) || !std::isfinite(got))
    return !std::isfinite(model) && !std::isfinite(got);
  return close(got, model, k_model_tolerance);
}
bool reproduces(const Ray& model, const Ray& got) {
  return reproduces(model.origin, got.origin) && reproduces(model.direction, got.direction);
}
bool reproduces(const CameraFrame& m, const CameraFrame& g) {
  return reproduces(m.eye, g.eye) && reproduces(m.forward, g.forward) &&
         reproduces(m.right, g.right) && reproduces(m.up, g.up) &&
         reproduces(m.half_height, g.half_height) && reproduces(m.half_width, g.half_width) &&
         m.width == g.width && m.height == g.height;
}

// The hint of the first suspect whose model gives `got` on every case of the test (all cases,
// not only the failing ones: two mistakes that agree on one case rarely agree on all of
// them), or `otherwise`. model(i, slip) is what code with that slip answers on case i.
// A model that gives the right answers on every case of the test (a clamp of t where every t
// is positive) explains nothing there, however close to your answers it comes: it is skipped.
template <class Answer>
std::string diagnosis(const std::vector<Answer>& got, const std::vector<Slip>& suspects,
                      const std::function<Answer(std::size_t, Slip)>& model,
                      const std::string& otherwise) {
  std::vector<test::Mistake<std::vector<Answer>>> mistakes;
  const auto same_as_right = [&](Slip s) {
    for (std::size_t i = 0; i < got.size(); ++i)
      if (!reproduces(model(i, Slip::none), model(i, s))) return false;
    return true;
  };
  for (const Slip s : suspects)
    if (!same_as_right(s))
      mistakes.push_back({name_of(s),
                          [&, s] {
                            std::vector<Answer> answers;
                            for (std::size_t i = 0; i < got.size(); ++i)
                              answers.push_back(model(i, s));
                            return answers;
                          },
                          hint_of(s)});
  return test::diagnose<std::vector<Answer>>(
      [&](const std::vector<Answer>& answers) {
        for (std::size_t i = 0; i < got.size(); ++i)
          if (!reproduces(answers[i], got[i])) return false;
        return true;
      },
      mistakes, otherwise);
}

// The one message of a failing property: how many cases fail, the worst in full, the hint.
void expect_none(const test::Failures& failures, const std::function<std::string()>& hint) {
  RT_EXPECT(failures.none(), [&] { return failures.report() + "\n" + hint(); });
}

// --- The cameras -----------------------------------------------------------------------------

CameraSpec camera(vec3 eye, vec3 look_at, vec3 up, real fov_degrees, int width, int height) {
  CameraSpec spec;
  spec.eye = eye;
  spec.look_at = look_at;
  spec.up = up;
  spec.vertical_fov_degrees = fov_degrees;
  spec.width = width;
  spec.height = height;
  return spec;
}

// A camera in a general position: not at the origin, not axis-aligned, up not perpendicular.
CameraSpec oblique(int width, int height, real fov_degrees) {
  return camera({3, -2, 5}, {-1, 4, 0.5}, {0.3, 0.2, 1}, fov_degrees, width, height);
}

// Four general cameras: wide, odd-sized, very wide and tall images, none at a whole-number
// aspect ratio, and fields of view of 50, 75, 130 and 20 degrees.
std::vector<CameraSpec> general_cameras() {
  return {oblique(320, 180, 50), camera({-4.5, 1.25, -2}, {2, 3.5, 1}, {-0.2, 1, 0.35}, 75, 37, 23),
          camera({0.5, 7, -3}, {0.25, -1, 2}, {1, 0.1, 0.4}, 130, 640, 240),
          camera({10, 10, 10}, {9, 8.5, 11.25}, {0, 0.6, 1}, 20, 180, 320)};
}

std::string describe(const CameraSpec& s) {
  std::ostringstream out;
  out << "camera eye " << str(s.eye) << "\n    look_at " << str(s.look_at) << "\n    up "
      << str(s.up) << ", fov " << num(s.vertical_fov_degrees) << " degrees, " << s.width << " x "
      << s.height;
  return out.str();
}

// One pixel of one camera. The primary_ray tests build the frame from the page's formulas
// (reference_frame), the scenarios of the whole camera with your camera_frame.
struct PixelCase {
  CameraSpec spec;
  int x, y;
};
enum class FrameFrom { page, your_camera_frame };

std::vector<Ray> rays_of(const std::vector<PixelCase>& cases, FrameFrom from) {
  std::vector<Ray> rays;
  for (const PixelCase& c : cases) {
    const CameraFrame frame =
        from == FrameFrom::page ? reference_frame(c.spec) : camera_frame(c.spec);
    rays.push_back(primary_ray(frame, c.x, c.y));
  }
  return rays;
}

// A frame and the ray primary_ray makes with it: with your camera_frame a mistake is named
// only when its model gives your frame too (a flipped up' and an unflipped y, together, make
// the same rays as neither).
struct Shot {
  CameraFrame frame;
  Ray ray;
};
bool reproduces(const Shot& model, const Shot& got) {
  return reproduces(model.frame, got.frame) && reproduces(model.ray, got.ray);
}

// The image-plane point (u, v) a ray passes, in the page's frame: its direction scaled to
// direction.forward = 1 is forward + u w right + v h up'.
struct PlanePoint {
  real u, v;
};
PlanePoint plane_point(const PixelCase& c, const Ray& r) {
  const CameraFrame f = reference_frame(c.spec);
  const real ahead = glm::dot(r.direction, f.forward);
  return {glm::dot(r.direction, f.right) / ahead / f.half_width,
          glm::dot(r.direction, f.up) / ahead / f.half_height};
}

// What a wrong ray shows by itself when no model reproduces it: where it starts, and which of
// u and v is wrong, in pixels (one column off, half a row off ...). Empty when none applies.
std::string ray_shape(const std::vector<PixelCase>& cases, const std::vector<Ray>& got) {
  const std::string see = "; see docs/01_rays.md#generating-primary-rays";
  for (std::size_t i = 0; i < cases.size(); ++i)
    if (!close(got[i].origin, cases[i].spec.eye, k_same_tolerance)) {
      const std::string relation = test::looks_like(got[i].origin, cases[i].spec.eye, "origin");
      return "hint: your ray starts at " + str(got[i].origin) + ", not at camera.eye " +
             str(cases[i].spec.eye) + (relation.empty() ? "" : " (" + relation + ")") +
             ": every primary ray starts at the eye" + see;
    }
  // Which coordinate is wrong on every failing case, and by how many pixels.
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const PixelCase& c = cases[i];
    if (!is_finite(got[i].direction))
      return "hint: at pixel (" + std::to_string(c.x) + ", " + std::to_string(c.y) +
             ") your direction is " + str(got[i].direction) +
             ": a normalize of (0, 0, 0) or a division by 0; forward + u w right + v h up' is "
             "never zero (forward is unit and perpendicular to right and up')" +
             see;
    if (!(glm::dot(got[i].direction, reference_frame(c.spec).forward) > 0))
      return "hint: at pixel (" + std::to_string(c.x) + ", " + std::to_string(c.y) +
             ") your direction " + str(got[i].direction) +
             " does not point ahead (direction.forward <= 0): it is forward + u w right + v h "
             "up', normalized" +
             see;
    const PlanePoint g = plane_point(c, got[i]);
    const real u = 2 * (real(c.x) + real(0.5)) / real(c.spec.width) - 1;
    const real v = 1 - 2 * (real(c.y) + real(0.5)) / real(c.spec.height);
    const bool u_ok = close(g.u, u, k_model_tolerance), v_ok = close(g.v, v, k_model_tolerance);
    if (u_ok && v_ok) continue;
    // A whole-number u or v where the right one is not: divided in int.
    const auto whole = [](real got_value, real right, const char* name) -> std::string {
      if (std::abs(got_value - std::round(got_value)) > k_model_tolerance ||
          std::abs(right - std::round(right)) <= k_model_tolerance)
        return "";
      return std::string("; your ") + name + " is a whole number (" + num(std::round(got_value)) +
             "): a division in int, where real(...) / real(...) was meant";
    };
    const std::string pixel = "at pixel (" + std::to_string(c.x) + ", " + std::to_string(c.y) +
                              ") of " + std::to_string(c.spec.width) + " x " +
                              std::to_string(c.spec.height) + " your ray passes ";
    // The column (row) whose centre the ray passes: u = 2 (x' + 0.5) / width - 1.
    const auto off = [&](real got_index, int index, const char* unit) -> std::string {
      const real shift = got_index - real(index);
      if (std::abs(shift) < k_pixel_shift_tolerance) return "";
      // The point x + a of the pixel the ray passes (the centre is a = 0.5): when a is a
      // quarter step within the pixel and the same on every case, it is what the code added.
      const bool columns = std::string(unit) == "column";
      const real within = real(0.5) + shift;
      const auto within_of = [&](std::size_t j) {
        const PlanePoint q = plane_point(cases[j], got[j]);
        return columns ? (q.u + 1) * real(cases[j].spec.width) / 2 - real(cases[j].x)
                       : (1 - q.v) * real(cases[j].spec.height) / 2 - real(cases[j].y);
      };
      bool same_everywhere =
          std::abs(4 * within - std::round(4 * within)) < k_pixel_shift_tolerance && within >= -1 &&
          within <= 2;
      for (std::size_t j = 0; j < cases.size() && same_everywhere; ++j)
        same_everywhere = std::abs(within_of(j) - within) < k_pixel_shift_tolerance;
      std::string point;
      if (same_everywhere) {
        const real quarter = std::round(4 * within) / 4;  // printed without its rounding
        const std::string letter = columns ? "x" : "y";
        const std::string at = quarter == 0  ? letter
                               : quarter < 0 ? letter + " - " + num(-quarter)
                                             : letter + " + " + num(quarter);
        point = ": in every pixel your ray passes " + at + (quarter == 0 ? ", its corner" : "") +
                ", where the pixel's centre is " + letter + " + 0.5";
      }
      const real halves = 2 * shift;
      if (std::abs(halves - std::round(halves)) < k_pixel_shift_tolerance) {
        const real n = std::round(std::abs(halves)) / 2;
        const std::string amount = n == real(0.5) ? std::string("half a ")
                                   : n == 1       ? std::string("one ")
                                                  : num(n) + " ";
        return point + ": " + amount + unit + (n > 1 ? "s " : " ") +
               (shift > 0 ? "further along" : "back");
      }
      return point;
    };
    if (!u_ok && v_ok) {
      const real column = (g.u + 1) * real(c.spec.width) / 2 - real(0.5);
      const std::string relation = test::looks_like(g.u, u, "u");
      return "hint: " + pixel + "u = " + num(g.u) + ", the centre of column " + num(column) +
             off(column, c.x, "column") + "; v is right. u = 2 (x + 0.5) / width - 1 = " + num(u) +
             (relation.empty() ? "" : "; " + relation) + whole(g.u, u, "u") + see;
    }
    if (u_ok && !v_ok) {
      const real row = (1 - g.v) * real(c.spec.height) / 2 - real(0.5);
      const std::string relation = test::looks_like(g.v, v, "v");
      return "hint: " + pixel + "v = " + num(g.v) + ", the centre of row " + num(row) +
             off(row, c.y, "row") + "; u is right. v = 1 - 2 (y + 0.5) / height = " + num(v) +
             (relation.empty() ? "" : "; " + relation) + whole(g.v, v, "v") + see;
    }
    return "hint: " + pixel + "(u, v) = (" + num(g.u) + ", " + num(g.v) +
           "), the pixel's centre is at u = 2 (x + 0.5) / width - 1 = " + num(u) +
           ", v = 1 - 2 (y + 0.5) / height = " + num(v) + whole(g.u, u, "u") + whole(g.v, v, "v") +
           see;
  }
  for (std::size_t i = 0; i < cases.size(); ++i)
    if (std::abs(glm::length(got[i].direction) - 1) > k_unit_tolerance)
      return "hint: your direction passes the right image-plane point but has length " +
             num(glm::length(got[i].direction)) + ": normalize it" + see;
  return "";
}

std::string ray_diagnosis(const std::vector<PixelCase>& cases, const std::vector<Ray>& got,
                          FrameFrom from, const std::string& otherwise) {
  const std::vector<Slip> suspects =
      from == FrameFrom::page ? std::vector<Slip>(k_ray_slips) : all_camera_slips();
  std::vector<Shot> shots;
  for (std::size_t i = 0; i < cases.size(); ++i)
    shots.push_back(
        {from == FrameFrom::page ? reference_frame(cases[i].spec) : camera_frame(cases[i].spec),
         got[i]});
  const std::string named = diagnosis<Shot>(
      shots, suspects,
      [&](std::size_t i, Slip s) {
        const PixelCase& c = cases[i];
        const CameraFrame frame =
            from == FrameFrom::page ? reference_frame(c.spec) : model_frame(c.spec, s);
        return Shot{frame, model_ray(frame, c.x, c.y, s)};
      },
      "");
  if (!named.empty()) return named;
  const std::string shape = ray_shape(cases, got);
  return shape.empty() ? otherwise : shape;
}

std::string describe(const PixelCase& c, FrameFrom from) {
  return "  " + describe(c.spec) +
         (from == FrameFrom::page ? " (frame from the page's formulas)" : "") + ", pixel (" +
         std::to_string(c.x) + ", " + std::to_string(c.y) + ")\n";
}

}  // namespace

// --- Exercise 1: the point on a ray ---------------------------------------------------------

namespace {

struct PointCase {
  Ray ray;
  real t;
};

// A fallback "hint: <formula>; see ..." led by what the answer looks like, when known.
std::string with_relation(const std::string& relation, const std::string& otherwise) {
  const std::string tag = "hint: ";
  if (relation.empty()) return otherwise;
  return tag + relation + ";\n  " +
         (otherwise.rfind(tag, 0) == 0 ? otherwise.substr(tag.size()) : otherwise);
}

// A wrong point written as a o + b d (least squares in the plane of o and d, which are not
// parallel in the tests): how often it counts the origin and how far it steps along d, against
// a = 1 and b = t. Empty when the point is not in that plane.
std::string as_combination(const PointCase& c, const vec3& got) {
  const vec3 o = c.ray.origin, d = c.ray.direction;
  const real oo = glm::dot(o, o), od = glm::dot(o, d), dd = glm::dot(d, d);
  const real det = oo * dd - od * od;
  if (!(det > k_parallel_sin2 * oo * dd) || !is_finite(got)) return "";
  const real a = (dd * glm::dot(o, got) - od * glm::dot(d, got)) / det;
  const real b = (oo * glm::dot(d, got) - od * glm::dot(o, got)) / det;
  if (!close(a * o + b * d, got, k_model_tolerance)) return "";
  std::string says = "your point is a o + b d with a = " + num(a) + ", b = " + num(b) +
                     ", where r(t) = o + t d has a = 1, b = t = " + num(c.t);
  const bool a_right = close(a, 1, k_model_tolerance), b_right = close(b, c.t, k_model_tolerance);
  if (a_right && !b_right) says += ": the origin is right, your step along d is not t d";
  if (!a_right && b_right)
    says += ": the step t d is right, your origin counts " + num(a) + " times";
  return says;
}

// How the worst wrong point relates to the right one: its step from the origin, got - o,
// against t d; empty when no relation applies.
std::string point_shape(const std::vector<PointCase>& cases, const std::vector<vec3>& got,
                        std::size_t worst) {
  if (worst >= cases.size()) return "";
  const PointCase& c = cases[worst];
  // t and |d| first: a step t or |d| times too long is not "a normalize missing".
  std::string relation =
      test::looks_like(got[worst] - c.ray.origin, c.t * c.ray.direction, "step got - o",
                       {{"t", c.t}, {"|d|", glm::length(c.ray.direction)}});
  if (relation.empty())
    relation = test::looks_like(got[worst], c.ray.origin + c.t * c.ray.direction, "point");
  if (relation.empty()) relation = as_combination(c, got[worst]);
  return relation.empty() ? "" : "at t = " + num(c.t) + " " + relation;
}

// Checks point_at on `cases`: one message for all of them, with the hint of the mistake.
void check_points(const std::string& property, const std::vector<PointCase>& cases) {
  std::vector<vec3> got;
  for (const PointCase& c : cases) got.push_back(point_at(c.ray, c.t));
  test::Failures failures(property);
  std::size_t worst = cases.size();
  real worst_distance = -1;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const PointCase& c = cases[i];
    const vec3 expected = c.ray.origin + c.t * c.ray.direction;
    if (!close(got[i], expected, k_same_tolerance) &&
        test::relative_distance(got[i], expected) > worst_distance) {
      worst = i;
      worst_distance = test::relative_distance(got[i], expected);
    }
    failures.record(close(got[i], expected, k_same_tolerance),
                    test::relative_distance(got[i], expected), [&] {
                      return "  ray o = " + str(c.ray.origin) + ", d = " + str(c.ray.direction) +
                             ", t = " + num(c.t) + "\n  expected o + t d = " + str(expected) +
                             "\n  got                " + str(got[i]);
                    });
  }
  expect_none(failures, [&] {
    return diagnosis<vec3>(
        got, std::vector<Slip>(k_point_slips),
        [&](std::size_t i, Slip s) { return model_point(cases[i].ray, cases[i].t, s); },
        with_relation(point_shape(cases, got, worst),
                      "hint: r(t) = o + t d, for any t and with d as it is; see "
                      "docs/01_rays.md#exercise-1-the-point-on-a-ray"));
  });
}

const Ray k_ray_a{{1.5, -2, 3.25}, {4, -5, 6}};
const Ray k_ray_b{{-7, 0.125, 2}, {0.3, 0.4, -1.2}};

}  // namespace

TEST_CASE(
    "t counts whole directions from the origin: the direction is used as it is, not normalized",
    "[exercise][ch01]") {
  check_points(
      "point_at(ray, t) = o + t d",
      {{k_ray_a, 0}, {k_ray_a, 1}, {k_ray_a, 2.5}, {k_ray_b, 1}, {k_ray_b, 0.1}, {k_ray_b, 7.25}});
}

TEST_CASE("a negative t is a point behind the ray's origin, on the same line", "[exercise][ch01]") {
  // One positive t too, so that o + |t| d and o - t d differ.
  check_points("point_at(ray, t) = o + t d for t < 0 (and one t > 0)",
               {{k_ray_a, -2}, {k_ray_a, -0.375}, {k_ray_b, -10.5}, {k_ray_b, 1.75}});
}

// --- Exercise 2: the camera's frame ---------------------------------------------------------

namespace {

// Checks one output of camera_frame on the general cameras: one message, with the hint of
// the mistake that gives your whole frame.
template <class Get>
void check_frame_field(
    const std::string& property, const std::string& formula, Get field,
    const std::string& otherwise,
    const std::function<std::string(const CameraSpec&, const CameraFrame&)>& shape = nullptr) {
  const std::vector<CameraSpec> specs = general_cameras();
  std::vector<CameraFrame> got;
  for (const CameraSpec& s : specs) got.push_back(camera_frame(s));
  test::Failures failures(property);
  std::string relation;  // how the worst wrong answer relates to the right one
  real worst_distance = -1;
  for (std::size_t i = 0; i < specs.size(); ++i) {
    const auto expected = field(reference_frame(specs[i]));
    const auto answer = field(got[i]);
    if (!close(answer, expected, k_same_tolerance) &&
        test::relative_distance(answer, expected) > worst_distance) {
      worst_distance = test::relative_distance(answer, expected);
      relation = test::looks_like(answer, expected, formula);
      if (relation.empty() && shape) relation = shape(specs[i], got[i]);
    }
    failures.record(close(answer, expected, k_same_tolerance),
                    test::relative_distance(answer, expected), [&] {
                      std::ostringstream out;
                      out << "  " << describe(specs[i]) << "\n  expected " << formula << " = "
                          << text(expected) << "\n  got " << text(answer);
                      return out.str();
                    });
  }
  expect_none(failures, [&] {
    return diagnosis<CameraFrame>(
        got, std::vector<Slip>(k_frame_slips),
        [&](std::size_t i, Slip s) { return model_frame(specs[i], s); },
        with_relation(relation, otherwise));
  });
}

// What a wrong forward is made of: the camera's points combined another way, or else how far
// it turns from the right one.
std::string forward_shape(const CameraSpec& s, const CameraFrame& f) {
  const struct {
    const char* name;
    vec3 v;
  } candidates[] = {{"look_at - eye", s.look_at - s.eye},
                    {"eye - look_at", s.eye - s.look_at},
                    {"look_at + eye", s.look_at + s.eye},
                    {"look_at", s.look_at},
                    {"eye", s.eye},
                    {"up", s.up}};
  for (const auto& c : candidates) {
    if (c.v == vec3(0)) continue;
    if (close(f.forward, glm::normalize(c.v), k_model_tolerance))
      return "your forward is normalize(" + std::string(c.name) + ")";
    if (close(f.forward, c.v, k_model_tolerance))
      return "your forward is " + std::string(c.name) + ", not normalized";
  }
  const vec3 expected = glm::normalize(s.look_at - s.eye);
  if (!is_finite(f.forward)) return "";
  return "your forward " + str(f.forward) + " has length " + num(glm::length(f.forward)) +
         " and turns " + num(degrees(angle_between(f.forward, expected))) +
         " degrees from normalize(look_at - eye) " + str(expected);
}

// A wrong h as the tangent of some angle, against the half field of view.
std::string h_shape(const CameraSpec& s, const CameraFrame& f) {
  if (!std::isfinite(f.half_height)) return "";
  // The angle as a simple multiple of fov (n or 1 / n of it, n up to 8), also 180 degrees on,
  // where the tangent repeats: tan(2 fov) of 50 degrees is tan(100) = tan(-80).
  const real angle = degrees(std::atan(f.half_height)), fov = s.vertical_fov_degrees;
  std::string multiple;
  for (const real turn : {0.0, 180.0, -180.0})
    for (int n = 1; n <= 8 && multiple.empty(); ++n)
      for (const real times : {real(n), 1 / real(n)}) {
        const real at = angle + turn;
        if (multiple.empty() && times != real(0.5) &&
            std::abs(at - times * fov) <= k_model_tolerance * std::abs(at))
          multiple =
              "; that is the tangent of " +
              (times >= 1 ? num(times) + " fov" : "fov / " + std::to_string(n)) +
              (turn != 0 ? " (" + num(at) + " degrees, the tangent repeats every 180)" : "") +
              ", where h takes half of fov";
      }
  return "your h (" + num(f.half_height) + ") is tan(" + num(angle) +
         " degrees), where h = tan(fov / 2) is tan(" + num(fov / 2) +
         " degrees) = " + num(std::tan(radians(fov) / 2)) + multiple;
}

// A wrong w against your own h: is the ratio w / h the aspect ratio width / height?
std::string w_shape(const CameraSpec& s, const CameraFrame& f) {
  if (!(f.half_height != 0) || !std::isfinite(f.half_width)) return "";
  const real aspect = real(s.width) / real(s.height), ratio = f.half_width / f.half_height;
  if (close(ratio, aspect, k_model_tolerance))
    return "your w is your h times width / height, but your h is wrong: see the test of h";
  return "your w / h is " + num(ratio) + " for " + std::to_string(s.width) + " x " +
         std::to_string(s.height) +
         ", where w = h * width / height makes it width / height = " + num(aspect);
}

// Which of the copied fields are wrong, and what they are instead (another field of the
// camera, or never set), on the first camera where any is wrong.
std::string copied_fields(const std::vector<CameraSpec>& specs,
                          const std::vector<CameraFrame>& got) {
  for (std::size_t i = 0; i < specs.size(); ++i) {
    const CameraSpec& s = specs[i];
    const CameraFrame& f = got[i];
    std::vector<std::string> wrong;
    if (f.eye != s.eye)
      wrong.push_back("your eye " + str(f.eye) +
                      (f.eye == s.look_at ? " is the camera's look_at"
                       : f.eye == s.up    ? " is the camera's up"
                       : f.eye == vec3(0) ? " is (0, 0, 0), never set"
                                          : " is not the camera's eye " + str(s.eye)));
    const auto size = [&](const char* name, int value, int right, int other, const char* is) {
      if (value != right)
        wrong.push_back(std::string("your ") + name + " " + std::to_string(value) +
                        (value == other ? std::string(" is the camera's ") + is
                                        : " is not the camera's " + std::to_string(right)));
    };
    size("width", f.width, s.width, s.height, "height");
    size("height", f.height, s.height, s.width, "width");
    if (wrong.empty()) continue;
    std::string says = "hint: ";
    for (std::size_t k = 0; k < wrong.size(); ++k) says += (k ? ", " : "") + wrong[k];
    const bool only_these = wrong.size() < 3;
    return says + (only_these ? " (the other copied fields are right)" : "") +
           ": copy eye, width and height from the camera into the frame, each into its own "
           "field; see docs/01_rays.md#exercise-2-the-cameras-frame";
  }
  return "hint: copy eye, width and height from the camera into the frame; see "
         "docs/01_rays.md#exercise-2-the-cameras-frame";
}

}  // namespace

TEST_CASE("forward is the unit vector from the eye towards look_at", "[exercise][ch01]") {
  check_frame_field(
      "forward = normalize(look_at - eye)", "forward",
      [](const CameraFrame& f) { return f.forward; },
      "hint: forward = normalize(look_at - eye); see docs/01_rays.md#building-the-cameras-frame",
      forward_shape);
}

TEST_CASE(
    "right is forward x up, normalized: perpendicular to the view and to the given up, to the "
    "image's right",
    "[exercise][ch01]") {
  check_frame_field(
      "right = normalize(forward x up)", "right", [](const CameraFrame& f) { return f.right; },
      "hint: right = normalize(forward x up), with the normalized forward and the given up; see "
      "docs/01_rays.md#building-the-cameras-frame");
}

TEST_CASE("up' is right x forward: perpendicular to the view, on the side of the given up",
          "[exercise][ch01]") {
  check_frame_field(
      "up' = right x forward", "up'", [](const CameraFrame& f) { return f.up; },
      "hint: up' = right x forward, from the unit right and forward (so it is unit too); see "
      "docs/01_rays.md#building-the-cameras-frame");
}

TEST_CASE("the image plane is 2 h high: h = tan(fov / 2), the fov in degrees and the full angle",
          "[exercise][ch01]") {
  check_frame_field(
      "half_height h = tan(fov / 2)", "h", [](const CameraFrame& f) { return f.half_height; },
      "hint: h = half_height = tan(fov / 2), with fov converted from degrees to radians; see "
      "docs/01_rays.md#building-the-cameras-frame",
      h_shape);
}

TEST_CASE(
    "the image plane is 2 w wide: w = h * width / height, for 320 x 180, 37 x 23, 640 x 240 and "
    "180 x 320",
    "[exercise][ch01]") {
  check_frame_field(
      "half_width w = h * width / height", "w", [](const CameraFrame& f) { return f.half_width; },
      "hint: w = half_width = h * width / height (square pixels), in real arithmetic; see "
      "docs/01_rays.md#building-the-cameras-frame",
      w_shape);
}

TEST_CASE("the frame keeps the eye and the image size", "[exercise][ch01]") {
  const std::vector<CameraSpec> specs = general_cameras();
  std::vector<CameraFrame> got;
  for (const CameraSpec& s : specs) got.push_back(camera_frame(s));
  test::Failures failures("the frame's eye, width and height are the camera's");
  for (std::size_t i = 0; i < specs.size(); ++i) {
    const CameraSpec& s = specs[i];
    const CameraFrame& f = got[i];
    const bool ok = f.eye == s.eye && f.width == s.width && f.height == s.height;
    failures.record(ok, 1, [&] {
      return "  " + describe(s) + "\n  got eye " + str(f.eye) + ", " + std::to_string(f.width) +
             " x " + std::to_string(f.height);
    });
  }
  expect_none(failures, [&] {
    return diagnosis<CameraFrame>(
        got, std::vector<Slip>(k_frame_slips),
        [&](std::size_t i, Slip s) { return model_frame(specs[i], s); }, copied_fields(specs, got));
  });
}

TEST_CASE("the camera frame is orthonormal and right-handed for 200 random cameras",
          "[exercise][ch01]") {
  Random rng(0x01f7a3e);
  std::vector<CameraSpec> specs;
  while (specs.size() < 200) {
    CameraSpec spec = oblique(64, 48, 50);
    spec.eye = rng.unit_vector() * rng.uniform(0, 100);
    spec.look_at = spec.eye + rng.unit_vector() * rng.uniform(0.01, 10);
    spec.up = rng.unit_vector() * rng.uniform(0.1, 3);
    // Keep up away from the view, so that the models' frames are well conditioned.
    if (glm::length(glm::cross(glm::normalize(spec.up), glm::normalize(spec.look_at - spec.eye))) <
        k_random_up_view_sine)
      continue;
    specs.push_back(spec);
  }
  std::vector<CameraFrame> got;
  for (const CameraSpec& s : specs) got.push_back(camera_frame(s));
  test::Failures failures(
      "forward, right, up' unit, perpendicular, cross(right, forward) = up', up' towards up");
  for (std::size_t i = 0; i < specs.size(); ++i) {
    const CameraFrame& f = got[i];
    const real errors[] = {std::abs(glm::length(f.forward) - 1),
                           std::abs(glm::length(f.right) - 1),
                           std::abs(glm::length(f.up) - 1),
                           std::abs(glm::dot(f.forward, f.right)),
                           std::abs(glm::dot(f.forward, f.up)),
                           std::abs(glm::dot(f.right, f.up)),
                           glm::length(glm::cross(f.right, f.forward) - f.up)};
    real worst = 0;
    for (const real e : errors) worst = std::isnan(e) ? k_infinity : std::max(worst, e);
    const bool leans_up = glm::dot(f.up, specs[i].up) > 0;
    const bool looks_at =
        close(f.forward, glm::normalize(specs[i].look_at - specs[i].eye), k_same_tolerance);
    failures.record(worst <= k_unit_tolerance && leans_up && looks_at,
                    leans_up && looks_at ? worst : k_infinity, [&] {
                      return "  " + describe(specs[i]) + "\n  got forward " + str(f.forward) +
                             "\n      right " + str(f.right) + "\n      up' " + str(f.up) +
                             "\n  worst |length - 1|, |dot| or "
                             "|right x forward - up'| = " +
                             num(worst) + (leans_up ? "" : "; up' leans away from up") +
                             (looks_at ? "" : "; forward is not normalize(look_at - eye)");
                    });
  }
  expect_none(failures, [&] {
    return diagnosis<CameraFrame>(
        got, std::vector<Slip>(k_frame_slips),
        [&](std::size_t i, Slip s) { return model_frame(specs[i], s); },
        "hint: forward = normalize(look_at - eye), right = normalize(forward x up), "
        "up' = right x forward; see docs/01_rays.md#building-the-cameras-frame");
  });
}

TEST_CASE("an invalid camera is rejected with a message that says what is wrong",
          "[exercise][ch01]") {
  struct Invalid {
    CameraSpec spec;
    const char* what;            // what is wrong with it
    const char* expected_words;  // what the message must say
  };
  const CameraSpec good = oblique(320, 180, 60);
  std::vector<Invalid> cases;
  const auto add = [&](const char* what, const char* words, auto change) {
    CameraSpec s = good;
    change(s);
    cases.push_back({s, what, words});
  };
  add("look_at equal to eye", "look_at", [](CameraSpec& s) { s.look_at = s.eye; });
  add("up along the view", "parallel", [](CameraSpec& s) { s.up = s.look_at - s.eye; });
  add("up against the view", "parallel", [](CameraSpec& s) { s.up = s.eye - s.look_at; });
  add("up zero", "up", [](CameraSpec& s) { s.up = {0, 0, 0}; });
  for (const real fov : {0.0, -30.0, 180.0, 270.0, std::nan("")})
    add(fov == 0     ? "fov 0"
        : fov < 0    ? "fov negative"
        : fov >= 180 ? "fov 180 or more"
                     : "fov NaN",
        "field of view", [fov](CameraSpec& s) { s.vertical_fov_degrees = fov; });
  add("width 0", "size", [](CameraSpec& s) { s.width = 0; });
  add("height -1", "size", [](CameraSpec& s) { s.height = -1; });
  add("eye NaN", "eye", [](CameraSpec& s) { s.eye.x = std::nan(""); });
  add("look_at infinite", "look_at", [](CameraSpec& s) { s.look_at.z = k_infinity; });

  test::Failures failures("camera_frame throws rt::invalid_input naming what is wrong");
  int accepted = 0;
  for (const Invalid& c : cases) {
    std::string message;
    bool thrown = false;
    try {
      camera_frame(c.spec);
    } catch (const invalid_input& e) {  // not_implemented and every other error pass through
      thrown = true;
      message = e.what();
    }
    accepted += thrown ? 0 : 1;
    failures.record(
        thrown && message.find(c.expected_words) != std::string::npos, thrown ? 1 : 2, [&] {
          return std::string("  ") + c.what + ": " + describe(c.spec) +
                 "\n  expected rt::invalid_input saying \"" + c.expected_words + "\"\n  got " +
                 (thrown ? "\"" + message + "\"" : std::string("a frame, no exception"));
        });
  }
  expect_none(failures, [&] {
    return accepted > 0
               ? std::string(
                     "hint: camera_frame returned a frame for a camera that cannot work: first "
                     "call validate(spec) (rt::validate), which throws rt::invalid_input with a "
                     "clear message; "
                     "see docs/01_rays.md#exercise-2-the-cameras-frame")
               : std::string(
                     "hint: let rt::validate(spec)'s exception through unchanged, its message "
                     "names "
                     "the field; see docs/01_rays.md#exercise-2-the-cameras-frame");
  });
}

// --- Exercise 3: the primary ray through a pixel ------------------------------------------
// These tests build the frame from the page's formulas, not with your camera_frame, so that
// exercise 3 can be done first.

namespace {

// Checks the rays of `cases` against a property `ok(case, ray) -> badness (0 when right)`.
template <class Badness, class Describe>
void check_rays(const std::string& property, const std::vector<PixelCase>& cases, FrameFrom from,
                Badness badness, Describe describe_wrong, const std::string& otherwise) {
  const std::vector<Ray> got = rays_of(cases, from);
  test::Failures failures(property);
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const real b = badness(cases[i], got[i]);
    failures.record(b == 0, std::isnan(b) ? k_infinity : b,
                    [&] { return describe(cases[i], from) + describe_wrong(cases[i], got[i]); });
  }
  expect_none(failures, [&] { return ray_diagnosis(cases, got, from, otherwise); });
}

// 0 when |x| <= tolerance, else |x| (infinite for NaN).
real beyond(real x, real tolerance) {
  if (std::isnan(x)) return k_infinity;
  return std::abs(x) <= tolerance ? 0 : std::abs(x);
}

}  // namespace

TEST_CASE("the centre pixel of an odd-sized image looks along forward", "[exercise][ch01]") {
  std::vector<PixelCase> cases;
  for (const CameraSpec& s : {general_cameras()[1], oblique(101, 75, 40), oblique(7, 9, 150)})
    cases.push_back({s, s.width / 2, s.height / 2});
  check_rays(
      "the ray through the centre pixel is along forward", cases, FrameFrom::page,
      [](const PixelCase& c, const Ray& r) {
        return beyond(angle_between(r.direction, reference_frame(c.spec).forward),
                      k_angle_tolerance);
      },
      [](const PixelCase& c, const Ray& r) {
        return "  expected direction forward = " + str(reference_frame(c.spec).forward) +
               "\n  got " + str(r.direction) + ", " +
               num(degrees(angle_between(r.direction, reference_frame(c.spec).forward))) +
               " degrees off";
      },
      "hint: the centre pixel's centre is at u = v = 0, so its ray is forward: u = 2 (x + 0.5) / "
      "width - 1, "
      "v = 1 - 2 (y + 0.5) / height; see docs/01_rays.md#generating-primary-rays");
}

TEST_CASE("every primary ray starts at the eye and has a unit direction", "[exercise][ch01]") {
  std::vector<PixelCase> cases;
  for (const CameraSpec& s : {general_cameras()[1], oblique(20, 30, 120), oblique(7, 7, 1)})
    for (int y = 0; y < s.height; ++y)
      for (int x = 0; x < s.width; ++x) cases.push_back({s, x, y});
  check_rays(
      "the ray starts at camera.eye", cases, FrameFrom::page,
      [](const PixelCase& c, const Ray& r) {
        return beyond(test::relative_distance(r.origin, c.spec.eye), 0);
      },
      [](const PixelCase& c, const Ray& r) {
        return "  expected origin " + str(c.spec.eye) + "\n  got " + str(r.origin);
      },
      "hint: every primary ray starts at camera.eye; see docs/01_rays.md#generating-primary-rays");
  check_rays(
      "|direction| = 1", cases, FrameFrom::page,
      [](const PixelCase&, const Ray& r) {
        return beyond(glm::length(r.direction) - 1, k_unit_tolerance);
      },
      [](const PixelCase&, const Ray& r) {
        return "  got direction " + str(r.direction) + " of length " +
               num(glm::length(r.direction));
      },
      "hint: normalize the direction, so that t is the distance from the eye; see "
      "docs/01_rays.md#generating-primary-rays");
}

namespace {

// The direction's component along one of the page's frame vectors (forward, right or up').
real along(const PixelCase& c, const Ray& r, vec3 CameraFrame::*axis) {
  return glm::dot(r.direction, reference_frame(c.spec).*axis);
}

}  // namespace

TEST_CASE("the top row looks up and the bottom row looks down", "[exercise][ch01]") {
  std::vector<PixelCase> cases;
  for (const CameraSpec& s : {general_cameras()[0], general_cameras()[1], general_cameras()[3]})
    for (const int x : {2, s.width / 2, s.width - 3}) {
      cases.push_back({s, x, 0});
      cases.push_back({s, x, s.height - 1});
    }
  check_rays(
      "the top row's rays have direction.up' > 0, the bottom row's < 0", cases, FrameFrom::page,
      [](const PixelCase& c, const Ray& r) {
        const real a = along(c, r, &CameraFrame::up);
        return (c.y == 0 ? a > 0 : a < 0) ? 0 : std::isnan(a) ? k_infinity : 1 + std::abs(a);
      },
      [](const PixelCase& c, const Ray& r) {
        return "  expected direction.up' " + std::string(c.y == 0 ? "> 0" : "< 0") + "\n  got " +
               num(along(c, r, &CameraFrame::up)) + " (direction " + str(r.direction) + ")";
      },
      "hint: image y counts rows DOWN, up' points UP: v = 1 - 2 (y + 0.5) / height, and the ray "
      "goes along "
      "+v h up'; see docs/01_rays.md#generating-primary-rays");
}

TEST_CASE("the left column looks left and the right column looks right", "[exercise][ch01]") {
  // With your camera_frame: a left-handed frame mirrors the picture just like a flipped x.
  std::vector<PixelCase> cases;
  for (const CameraSpec& s : {general_cameras()[0], general_cameras()[1], general_cameras()[3]})
    for (const int y : {1, s.height / 2, s.height - 2}) {
      cases.push_back({s, 0, y});
      cases.push_back({s, s.width - 1, y});
    }
  check_rays(
      "the left column's rays have direction.right < 0, the right column's > 0", cases,
      FrameFrom::your_camera_frame,
      [](const PixelCase& c, const Ray& r) {
        const real a = along(c, r, &CameraFrame::right);
        return (c.x == 0 ? a < 0 : a > 0) ? 0 : std::isnan(a) ? k_infinity : 1 + std::abs(a);
      },
      [](const PixelCase& c, const Ray& r) {
        return "  expected direction.right " + std::string(c.x == 0 ? "< 0" : "> 0") +
               " for right = " + str(reference_frame(c.spec).right) + "\n  got " +
               num(along(c, r, &CameraFrame::right)) + " (direction " + str(r.direction) + ")";
      },
      "hint: image x grows along right = normalize(forward x up): u = 2 (x + 0.5) / width - 1, and "
      "the ray goes "
      "along +u w right; see docs/01_rays.md#generating-primary-rays");
}

TEST_CASE("mirror pixels get mirror rays", "[exercise][ch01]") {
  // Pixel (x, y) and pixel (width - 1 - x, height - 1 - y): opposite components along right and
  // up', the same along forward.
  std::vector<PixelCase> cases;
  for (const CameraSpec& s : {general_cameras()[0], general_cameras()[1]})
    for (auto [x, y] : {std::pair{0, 0}, {s.width / 2 - 1, s.height / 2 - 1}, {3, s.height - 5}}) {
      cases.push_back({s, x, y});
      cases.push_back({s, s.width - 1 - x, s.height - 1 - y});
    }
  const std::vector<Ray> got = rays_of(cases, FrameFrom::page);
  test::Failures failures(
      "mirror pixels: direction.right and direction.up' opposite, direction.forward equal");
  for (std::size_t i = 0; i < cases.size(); i += 2) {
    const Ray& a = got[i];
    const Ray& b = got[i + 1];
    const real errors[] = {
        along(cases[i], a, &CameraFrame::right) + along(cases[i + 1], b, &CameraFrame::right),
        along(cases[i], a, &CameraFrame::up) + along(cases[i + 1], b, &CameraFrame::up),
        along(cases[i], a, &CameraFrame::forward) - along(cases[i + 1], b, &CameraFrame::forward)};
    real worst = 0;
    for (const real e : errors) worst = std::max(worst, beyond(e, k_same_tolerance));
    failures.record(worst == 0, worst, [&] {
      return describe(cases[i], FrameFrom::page) + "  and its mirror pixel (" +
             std::to_string(cases[i + 1].x) + ", " + std::to_string(cases[i + 1].y) +
             ")\n  got directions " + str(a.direction) + " and " + str(b.direction) +
             "\n  sums along right and up', difference along forward: " + num(errors[0]) + ", " +
             num(errors[1]) + ", " + num(errors[2]);
    });
  }
  expect_none(failures, [&] {
    return ray_diagnosis(
        cases, got, FrameFrom::page,
        "hint: the ray goes through the pixel's centre (x + 0.5, y + 0.5); then u and v of mirror "
        "pixels are opposite; see docs/01_rays.md#generating-primary-rays");
  });
}

TEST_CASE("a ray through any pixel has direction normalize(forward + u w right + v h up')",
          "[exercise][ch01]") {
  std::vector<PixelCase> cases;
  for (const CameraSpec& s : general_cameras())
    for (auto [x, y] : {std::pair{0, 0},
                        {s.width - 1, 1},
                        {s.width / 3, s.height - 1},
                        {s.width / 2 + 3, s.height / 4},
                        {-3, s.height + 2}})  // the last one outside the image: extrapolated
      cases.push_back({s, x, y});
  check_rays(
      "direction = normalize(forward + u w right + v h up')", cases, FrameFrom::page,
      [](const PixelCase& c, const Ray& r) {
        return beyond(
            test::relative_distance(
                r.direction, model_ray(reference_frame(c.spec), c.x, c.y, Slip::none).direction),
            k_same_tolerance);
      },
      [](const PixelCase& c, const Ray& r) {
        return "  expected direction " +
               str(model_ray(reference_frame(c.spec), c.x, c.y, Slip::none).direction) +
               "\n  got                " + str(r.direction);
      },
      "hint: u = 2 (x + 0.5) / width - 1, v = 1 - 2 (y + 0.5) / height, direction = "
      "normalize(forward + u w right "
      "+ v h up') with w = half_width, h = half_height; see "
      "docs/01_rays.md#generating-primary-rays");
}

// --- The whole camera: camera_frame and primary_ray together ---------------------------------

namespace {

// For a vertical field of view fov (radians) and `rows` pixel rows, the angle between forward
// and the ray through the centre of the top or bottom row: that centre is half a pixel inside
// the image edge, at (1 - 1/rows) of h.
real edge_angle(real fov, int rows) { return std::atan((1 - real(1) / rows) * std::tan(fov / 2)); }

}  // namespace

TEST_CASE(
    "the top and bottom rows make half the field of view's angle with forward, less half a pixel",
    "[exercise][ch01]") {
  std::vector<PixelCase> cases;
  for (const real fov : {30.0, 50.0, 75.0, 130.0}) {
    const CameraSpec s = oblique(97, 81, fov);
    cases.push_back({s, 48, 0});
    cases.push_back({s, 48, 80});
  }
  const auto expected = [](const PixelCase& c) {
    return edge_angle(radians(c.spec.vertical_fov_degrees), 81);
  };
  check_rays(
      "the angle between forward and the top and bottom row's rays is atan((1 - 1/height) tan(fov "
      "/ 2))",
      cases, FrameFrom::your_camera_frame,
      [&](const PixelCase& c, const Ray& r) {
        return beyond(angle_between(r.direction, reference_frame(c.spec).forward) - expected(c),
                      k_angle_tolerance);
      },
      [&](const PixelCase& c, const Ray& r) {
        return "  expected " + num(degrees(expected(c))) + " degrees from forward\n  got      " +
               num(degrees(angle_between(r.direction, reference_frame(c.spec).forward))) +
               " degrees";
      },
      "hint: h = half_height = tan(fov / 2) with the fov in radians, and the row's centre is at "
      "v = 1 - 2 (y + 0.5) / height; see docs/01_rays.md#building-the-cameras-frame");
}

TEST_CASE("corner rays make the right angle with forward", "[exercise][ch01]") {
  std::vector<PixelCase> cases;
  for (const CameraSpec& s : {oblique(320, 180, 75), oblique(37, 23, 50), oblique(640, 240, 30)})
    for (auto [x, y] :
         {std::pair{0, 0}, {s.width - 1, 0}, {0, s.height - 1}, {s.width - 1, s.height - 1}})
      cases.push_back({s, x, y});
  // The corner pixel's centre is half a pixel inside both edges of the image plane.
  const auto expected = [](const PixelCase& c) {
    const CameraFrame f = reference_frame(c.spec);
    const real u = (1 - real(1) / c.spec.width) * f.half_width;
    const real v = (1 - real(1) / c.spec.height) * f.half_height;
    return std::atan(std::sqrt(u * u + v * v));
  };
  check_rays(
      "a corner pixel's ray is atan(sqrt((u w)^2 + (v h)^2)) from forward", cases,
      FrameFrom::your_camera_frame,
      [&](const PixelCase& c, const Ray& r) {
        return beyond(angle_between(r.direction, reference_frame(c.spec).forward) - expected(c),
                      k_angle_tolerance);
      },
      [&](const PixelCase& c, const Ray& r) {
        return "  expected " + num(degrees(expected(c))) + " degrees from forward\n  got      " +
               num(degrees(angle_between(r.direction, reference_frame(c.spec).forward))) +
               " degrees";
      },
      "hint: w = h * width / height, h = tan(fov / 2), and the ray goes through the pixel's "
      "centre; see "
      "docs/01_rays.md#generating-primary-rays");
}

TEST_CASE("a wide image sees more sideways than upwards: pixels are square", "[exercise][ch01]") {
  // On the image plane at distance 1 (the direction scaled to direction.forward = 1), the step
  // from a pixel to its right neighbour must be as long as the step to the one below.
  std::vector<PixelCase> cases;
  for (const CameraSpec& s : {oblique(320, 180, 40), oblique(640, 240, 40), oblique(37, 23, 60)})
    for (auto [x, y] : {std::pair{s.width / 3, s.height / 4}}) {
      cases.push_back({s, x, y});
      cases.push_back({s, x + 1, y});
      cases.push_back({s, x, y + 1});
    }
  const std::vector<Ray> got = rays_of(cases, FrameFrom::your_camera_frame);
  const auto on_plane = [&](std::size_t i) {
    return got[i].direction / along(cases[i], got[i], &CameraFrame::forward);
  };
  test::Failures failures(
      "a pixel is as wide (along right) as it is high (along up') on the image plane");
  for (std::size_t i = 0; i < cases.size(); i += 3) {
    const real width =
        glm::dot(on_plane(i + 1) - on_plane(i), reference_frame(cases[i].spec).right);
    const real height = glm::dot(on_plane(i) - on_plane(i + 2), reference_frame(cases[i].spec).up);
    const real expected = 2 * reference_frame(cases[i].spec).half_height / cases[i].spec.height;
    const real badness =
        std::max(beyond(test::relative_distance(width, expected), k_pixel_size_tolerance),
                 beyond(test::relative_distance(height, expected), k_pixel_size_tolerance));
    failures.record(badness == 0, badness, [&] {
      return describe(cases[i], FrameFrom::your_camera_frame) +
             "  expected a pixel 2 h / height = " + num(expected) + " wide and high\n  got " +
             num(width) + " wide, " + num(height) + " high";
    });
  }
  expect_none(failures, [&] {
    return ray_diagnosis(cases, got, FrameFrom::your_camera_frame,
                         "hint: w = h * width / height for u, h for v; see "
                         "docs/01_rays.md#building-the-cameras-frame");
  });
}

TEST_CASE("extreme but valid cameras still give finite unit rays", "[exercise][ch01]") {
  CameraSpec far_away = oblique(9, 9, 60);
  far_away.eye += vec3(1e12, -1e12, 1e12);
  far_away.look_at += vec3(1e12, -1e12, 1e12);
  CameraSpec tilted =
      camera({0.5, -1, 2}, {0.5, -1, 1}, {0, 1e-5, -1}, 60, 9, 7);  // up almost along the view
  std::vector<PixelCase> cases;
  for (const CameraSpec& s : {oblique(9, 9, 179.9), oblique(9, 9, 1e-4), far_away, tilted})
    for (int y = 0; y < s.height; ++y)
      for (int x = 0; x < s.width; ++x) cases.push_back({s, x, y});
  check_rays(
      "the direction is finite and |direction| = 1", cases, FrameFrom::your_camera_frame,
      [](const PixelCase&, const Ray& r) {
        return is_finite(r.direction) ? beyond(glm::length(r.direction) - 1, k_unit_tolerance)
                                      : k_infinity;
      },
      [](const PixelCase&, const Ray& r) {
        return "  got direction " + str(r.direction) + " of length " +
               num(glm::length(r.direction));
      },
      "hint: normalize forward, right and the direction; nothing here divides by a number that can "
      "be zero; see "
      "docs/01_rays.md#precision");
}
