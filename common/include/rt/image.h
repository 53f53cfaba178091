#pragma once
// image.h: a picture of linear RGB floats, its PNG files, and how two pictures differ.
//
// Pixel (x, y) has x to the right and y down; (0, 0) is the top-left pixel. Colours are
// linear (proportional to light); PNG files hold sRGB-encoded 8-bit values unless the
// caller asks for PngEncoding::linear (for pictures that are data, not light).
#include <cstddef>
#include <glm/glm.hpp>
#include <limits>
#include <string>
#include <vector>

#include "rt/real.h"

namespace rt {

using colour = glm::vec3;  // linear RGB; float is plenty for a picture

// A double-precision colour stored as a colour: each component clamped to float's range first
// (a finite double beyond 3.4e38, which a scene with weights of 1e6 and depth 20 can reach,
// has no float, and converting it is undefined behaviour). NaN stays NaN, so that writing it
// is still refused. A PNG saturates at 1 anyway: the picture is the same.
inline colour to_colour(const vec3& c) {
  constexpr double k_float_max = std::numeric_limits<float>::max();
  const auto clamp = [](double x) {
    return x > k_float_max ? k_float_max : x < -k_float_max ? -k_float_max : x;
  };
  return {float(clamp(c.x)), float(clamp(c.y)), float(clamp(c.z))};
}

enum class PngEncoding { srgb, linear };

class Image {
 public:
  Image() = default;
  // Throws rt::invalid_input for a size the course refuses to allocate (camera.h).
  Image(int width, int height, colour fill = colour(0));

  int width() const { return width_; }
  int height() const { return height_; }
  colour& at(int x, int y) { return pixels_[index(x, y)]; }
  const colour& at(int x, int y) const { return pixels_[index(x, y)]; }
  const std::vector<colour>& pixels() const { return pixels_; }
  std::vector<colour>& pixels() { return pixels_; }

 private:
  std::size_t index(int x, int y) const {
    return static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) +
           static_cast<std::size_t>(x);
  }
  int width_ = 0;
  int height_ = 0;
  std::vector<colour> pixels_;
};

// Writes an 8-bit RGB PNG; values are clamped to [0, 1]. The file appears whole or not at
// all (written to a temporary file in the same folder, then renamed). Throws rt::io_error
// when it cannot be written, rt::invalid_input when a pixel is NaN or infinite (a picture
// with NaN in it is a bug to report, not to hide as black).
void write_png(const std::string& path, const Image& image,
               PngEncoding encoding = PngEncoding::srgb);

// Reads a PNG (any bit depth and channel count stb understands) as linear RGB.
// Throws rt::io_error when the file is missing, a folder, not a picture, or claims a size
// over the pixel budget of camera.h (checked before its pixels are decoded).
Image read_png(const std::string& path, PngEncoding encoding = PngEncoding::srgb);

// sRGB transfer function, per channel, for values in [0, 1].
float srgb_encode(float linear);
float srgb_decode(float encoded);

// How far apart two pictures of the same size are, over all channel values (0..1 scale).
struct ImageDifference {
  double max_abs = 0;                // largest |a - b| of one channel value
  double rmse = 0;                   // root of the mean squared difference
  double psnr = 0;                   // 10 log10(1 / mse) in dB; +infinity when identical
  std::size_t differing_values = 0;  // channel values with a != b
  std::size_t total_values = 0;
};

// Throws rt::invalid_input when the sizes differ.
ImageDifference compare(const Image& a, const Image& b);

// |a - b| per channel, times gain, so that small differences become visible.
Image difference_image(const Image& a, const Image& b, float gain = 1.0f);

}  // namespace rt

namespace rt {

// dir/file_name, after making sure dir exists and a file can be created in it, so that a
// render fails before it starts, not after. Throws rt::io_error naming the folder, or the
// path when file_name is empty or the path is a folder already.
std::string prepare_output_path(const std::string& dir, const std::string& file_name);

// The same for a path with its folder in it ("out/picture.png", or "picture.png" for here).
std::string prepare_output_path(const std::string& file_path);

}  // namespace rt
