#pragma once
// contest_scene.h: scene headers in the format of Heckbert's 1987 minimal ray tracer contest.
//
//   #define DEPTH 3      ray tree depth: 0 = black, 1 = primary rays only, 2 = one bounce...
//   #define SIZE 32      the picture is SIZE x SIZE pixels
//   #define AOV 25       total angle of view, degrees
//   #define NSPHERE 5
//   AMBIENT = {.02, .02, .02};
//   SPHERE = { x y z  r g b  rad  kd ks kt kl  ir, ... };   (commas between all numbers)
//
// C comments and any white space are allowed; the entries may come in any order. Not an
// exercise: the minimal tracer and the course tracer both read scenes through this.
#include <string>
#include <vector>

#include "rt/real.h"

namespace rt {

struct ContestSphere {
  vec3 centre{};
  vec3 colour{};  // SURFCOLOR: r, g, b
  real radius = 1;
  real kd = 0, ks = 0, kt = 0, kl = 0;  // diffuse, specular, transmitted, luminous
  real ir = 1;                          // index of refraction (see docs/06 on its convention)
};

struct ContestScene {
  int depth = 0;
  int size = 0;
  real aov = 0;  // degrees
  vec3 ambient{};
  std::vector<ContestSphere> spheres;
};

// A ray tree of depth d has up to 2^d - 1 rays per pixel when every sphere reflects and
// refracts: beyond this depth a picture would take hours.
inline constexpr int k_max_contest_depth = 20;

// A colour, an AMBIENT value or a coefficient (kd, ks, kt, kl) larger than this in size is
// refused, in contest headers and JSON scenes alike. Real scenes use values near 1; with all
// of them below 1e6, a ray tree of depth 20 (k_max_contest_depth) over 1e5 spheres sums to
// below 1e155 (about N W^4 (2W)^19), far from overflowing a double: the picture stays finite.
inline constexpr real k_max_weight = 1e6;
// The rule for every weight, in both formats: light and its coefficients are never negative
// (a negative colour would become a negative value in the ASCII picture), and at most k_max_weight.
constexpr bool is_valid_weight(real x) { return x >= 0 && x <= k_max_weight; }
// What a message says was expected of a weight: "from 0 to 1e+06".
std::string valid_weight_range();
// Indices of refraction outside [1e-3, 1e3] are refused: no material comes near either end
// (diamond is 2.42), and far beyond them Snell's law computes eta^2 (1 - cos^2) as inf x 0.
inline constexpr real k_min_index_of_refraction = 1e-3;
inline constexpr real k_max_index_of_refraction = 1e3;

// Reads a header. Throws rt::invalid_input with one line "NAME:LINE: what is wrong; what was
// expected" for a malformed header, and for numbers that cannot make a picture: a SIZE or
// DEPTH out of range, an AOV outside (0, 180), a radius <= 0, a centre or radius beyond
// chapter 02's k_max_coordinate, a colour, AMBIENT or coefficient beyond k_max_weight, an
// index of refraction outside [k_min_index_of_refraction, k_max_index_of_refraction], a NaN or
// infinite number, NSPHERE not matching the list. `name` is what the messages call the file.
ContestScene parse_contest_scene(const std::string& text, const std::string& name);

// Reads the file at path (rt::io_error when it cannot be read).
ContestScene read_contest_scene(const std::string& path);

}  // namespace rt

namespace rt {

// The contest's camera: the eye at the origin looking along +y, z up, x right. Pixel (x, y)
// of a size x size picture looks along (x - size/2, (size/2) / tan(aov/2), size/2 - y), with
// C's integer division for size/2 and no half-pixel offset. The unit direction is returned.
// tan takes aov / 114.5915590261, the constant Heckbert's program divides by (its value of
// 360 / pi): with it the reference pictures come out to the last digit.
vec3 contest_primary_direction(int size, real aov, int x, int y);

// The same camera with its tangent computed once, for a renderer that asks for every pixel:
// direction(x, y) == contest_primary_direction(size, aov, x, y), bit for bit.
class ContestCamera {
 public:
  ContestCamera(int size, real aov);
  vec3 direction(int x, int y) const { return glm::normalize(vec3(x - half_, depth_, half_ - y)); }

 private:
  int half_;
  real depth_;  // (size/2) / tan(aov/2), the distance to the picture plane in pixels
};

// The contest's picture format ("ascii picture", .ap): "xsize ysize", then one "r g b" line
// per pixel in row-major order, each value 255 times the intensity, printed as C's "%.0f".
struct ContestPicture {
  int size = 0;
  std::vector<vec3> values;  // 255 x intensity, before rounding; row-major
};
// Throws rt::invalid_input naming the first pixel whose value is NaN or infinite: a broken
// picture is never printed.
std::string to_ascii_picture(const ContestPicture& picture);

// Reads an .ap file's integers back (rt::invalid_input naming the line when malformed).
struct AsciiPicture {
  int width = 0, height = 0;
  std::vector<double> values;  // 3 per pixel: whole numbers, and exact as printed up to 2^53
};
AsciiPicture parse_ascii_picture(const std::string& text, const std::string& name);

// How far apart two pictures of the same size are, value by value (rt::invalid_input when
// their sizes differ).
struct AsciiDifference {
  double largest = 0;         // the largest |a - b| of one value
  std::size_t differing = 0;  // how many values differ
};
AsciiDifference difference(const AsciiPicture& a, const AsciiPicture& b);

}  // namespace rt
