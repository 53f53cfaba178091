#include "rt/image.h"

#include <stb_image.h>
#include <stb_image_write.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <string>

#include "rt/camera.h"
#include "rt/error.h"
#include "rt/file.h"

namespace rt {

Image::Image(int width, int height, colour fill) : width_(width), height_(height) {
  validate_image_size(width, height, "image");
  pixels_.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), fill);
}

// --- sRGB ----------------------------------------------------------------------------
// The piecewise curve of IEC 61966-2-1: linear near black, a 2.4 power above.
float srgb_encode(float linear) {
  const float v = std::clamp(linear, 0.0f, 1.0f);
  return v <= 0.0031308f ? 12.92f * v : 1.055f * std::pow(v, 1.0f / 2.4f) - 0.055f;
}

float srgb_decode(float encoded) {
  const float v = std::clamp(encoded, 0.0f, 1.0f);
  return v <= 0.04045f ? v / 12.92f : std::pow((v + 0.055f) / 1.055f, 2.4f);
}

// --- PNG files -------------------------------------------------------------------------
namespace {

unsigned char to_byte(float linear, PngEncoding encoding) {
  const float v =
      encoding == PngEncoding::srgb ? srgb_encode(linear) : std::clamp(linear, 0.0f, 1.0f);
  return static_cast<unsigned char>(std::lround(v * 255.0f));
}

void append_bytes(void* context, void* data, int size) {
  auto* out = static_cast<std::string*>(context);
  out->append(static_cast<const char*>(data), static_cast<std::size_t>(size));
}

}  // namespace

void write_png(const std::string& path, const Image& image, PngEncoding encoding) {
  if (image.width() == 0 || image.height() == 0)
    throw invalid_input(path + ": refusing to write an empty image");
  std::vector<unsigned char> bytes;
  bytes.reserve(image.pixels().size() * 3);
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) {
      const colour& c = image.at(x, y);
      if (!std::isfinite(c.r) || !std::isfinite(c.g) || !std::isfinite(c.b))
        throw invalid_input(path + ": pixel (" + std::to_string(x) + ", " + std::to_string(y) +
                            ") is not a finite colour; refusing to write a broken picture");
      for (int channel = 0; channel < 3; ++channel) bytes.push_back(to_byte(c[channel], encoding));
    }

  // stb's encoder, set once (its settings are globals): no row filter, and deflate at level
  // 5. Measured on test1 at 1024 x 1024 and the showcase at 1920 x 1080 (one run, medians of
  // 5, 2-core VM): stb's default (level 8, each row tried with all five filters) took 0.166 s
  // and 0.317 s for 184 and 276 kB; no filter at level 5 took 0.060 s and 0.097 s (2.8x and
  // 3.3x faster) for 159 and 292 kB. The course's renders have wide flat areas that deflate
  // matches as they are; trying five filters per row costs five passes and gains little here.
  // Level 5 is stb's lowest (it raises any level below), and 8 saved only 0.1 % more.
  static const bool configured = [] {
    stbi_write_png_compression_level = 5;
    stbi_write_force_png_filter = 0;
    return true;
  }();
  (void)configured;
  std::string encoded;
  if (!stbi_write_png_to_func(append_bytes, &encoded, image.width(), image.height(), 3,
                              bytes.data(), image.width() * 3))
    throw io_error(path + ": PNG encoding failed");

  write_file(path, encoded);
}

namespace {

// The CRC-32 of PNG chunks (ISO 3309, polynomial 0xedb88320), bit by bit: pictures here are
// small, and a table would be one more thing to get right.
std::uint32_t crc32(const unsigned char* data, std::size_t size) {
  std::uint32_t crc = 0xffffffffu;
  for (std::size_t i = 0; i < size; ++i) {
    crc ^= data[i];
    for (int bit = 0; bit < 8; ++bit) crc = (crc >> 1) ^ (0xedb88320u & (0u - (crc & 1u)));
  }
  return crc ^ 0xffffffffu;
}

// A PNG's numbers are big-endian 32-bit.
std::uint32_t big_endian_32(const unsigned char* p) {
  return std::uint32_t(p[0]) << 24 | std::uint32_t(p[1]) << 16 | std::uint32_t(p[2]) << 8 | p[3];
}

// Why bytes are not a whole PNG file, or "" when they are: the signature, then chunks of
// length, type, data and a CRC that matches, up to IEND. stb checks none of this (it reads
// PPM, HDR or a PNG with damaged chunks as well), and "expected a PNG file, whole" is a promise.
std::string png_damage(const std::string& bytes) {
  static const unsigned char k_signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  const auto* b = reinterpret_cast<const unsigned char*>(bytes.data());
  if (bytes.size() < 8 || std::memcmp(b, k_signature, 8) != 0)
    return "it does not start with the PNG signature";
  std::size_t at = 8;
  for (int chunk = 1;; ++chunk) {
    if (bytes.size() - at < 12)
      return "it ends inside chunk " + std::to_string(chunk) + " (truncated)";
    const std::uint32_t length = big_endian_32(b + at);
    if (length > bytes.size() - at - 12)
      return "it ends inside chunk " + std::to_string(chunk) + " (truncated)";
    const std::string type = bytes.substr(at + 4, 4);
    const std::size_t crc_at = at + 8 + length;
    if (crc32(b + at + 4, length + 4) != big_endian_32(b + crc_at))
      return "chunk " + std::to_string(chunk) + " (" + excerpt(type) +
             ") has a wrong checksum (damaged)";
    at = crc_at + 4;
    if (type == "IEND") return "";
  }
}

}  // namespace

Image read_png(const std::string& path, PngEncoding encoding) {
  // read_file says what is wrong with a missing file, a folder, a device or a huge file.
  const std::string bytes = read_file(path, "picture");
  if (const std::string damage = png_damage(bytes); !damage.empty())
    throw io_error(path + ": is not a whole PNG file (" + damage + "); expected a PNG file, whole");
  const auto* begin = reinterpret_cast<const unsigned char*>(bytes.data());
  const int length = static_cast<int>(bytes.size());  // at most k_max_file_bytes
  const auto unreadable = [&path] {
    const char* reason = stbi_failure_reason();
    return io_error(path + ": cannot read as a picture (stb: " +
                    (reason && *reason ? reason : "no reason given") +
                    "); expected a PNG file, whole");
  };
  int width = 0, height = 0, channels = 0;
  // The size first: stb would allocate whatever a header claims (up to 2^24 x 2^24 pixels).
  if (!stbi_info_from_memory(begin, length, &width, &height, &channels)) throw unreadable();
  try {
    validate_image_size(width, height, "picture");
  } catch (const invalid_input& e) {
    throw io_error(path + ": " + e.what());
  }
  unsigned char* data = stbi_load_from_memory(begin, length, &width, &height, &channels, 3);
  if (!data) throw unreadable();
  Image image;
  try {
    image = Image(width, height);
  } catch (...) {
    stbi_image_free(data);
    throw;
  }
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      for (int channel = 0; channel < 3; ++channel) {
        const float v = data[(static_cast<std::size_t>(y) * width + x) * 3 + channel] / 255.0f;
        image.at(x, y)[channel] = encoding == PngEncoding::srgb ? srgb_decode(v) : v;
      }
  stbi_image_free(data);
  return image;
}

// --- Differences -------------------------------------------------------------------------
ImageDifference compare(const Image& a, const Image& b) {
  if (a.width() != b.width() || a.height() != b.height())
    throw invalid_input("compare: images are " + std::to_string(a.width()) + " x " +
                        std::to_string(a.height()) + " and " + std::to_string(b.width()) + " x " +
                        std::to_string(b.height()) + "; expected the same size");
  ImageDifference d;
  double sum_squares = 0;
  for (std::size_t i = 0; i < a.pixels().size(); ++i)
    for (int channel = 0; channel < 3; ++channel) {
      const double diff = std::abs(double(a.pixels()[i][channel]) - double(b.pixels()[i][channel]));
      d.max_abs = std::max(d.max_abs, diff);
      sum_squares += diff * diff;
      if (a.pixels()[i][channel] != b.pixels()[i][channel]) ++d.differing_values;
      ++d.total_values;
    }
  const double mse = d.total_values ? sum_squares / double(d.total_values) : 0.0;
  d.rmse = std::sqrt(mse);
  d.psnr = mse == 0 ? std::numeric_limits<double>::infinity() : 10.0 * std::log10(1.0 / mse);
  return d;
}

Image difference_image(const Image& a, const Image& b, float gain) {
  compare(a, b);  // throws on a size mismatch
  Image out(a.width(), a.height());
  for (std::size_t i = 0; i < a.pixels().size(); ++i)
    out.pixels()[i] = glm::abs(a.pixels()[i] - b.pixels()[i]) * gain;
  return out;
}

}  // namespace rt

namespace rt {

std::string prepare_output_path(const std::string& dir, const std::string& file_name) {
  namespace fs = std::filesystem;
  const fs::path folder = dir.empty() ? fs::path(".") : fs::path(dir);
  if (file_name.empty() || file_name == "." || file_name == "..")
    throw io_error((folder / file_name).string() +
                   ": names a folder; expected a file name such as picture.png");
  std::error_code error;
  fs::create_directories(folder, error);
  if (error || !fs::is_directory(folder))
    throw io_error(folder.string() + ": cannot create this output folder" +
                   (error ? " (" + error.message() + ")" : std::string()));
  // rename() would refuse to replace a folder, and must not replace a device: both said
  // now, before the render. A link is written through, so its target's folder is probed.
  const std::string target = (folder / file_name).string();
  const fs::path written(writable_target(target));
  if (written.filename().string().size() > k_max_file_name)
    throw io_error(target + ": the file name is " +
                   std::to_string(written.filename().string().size()) +
                   " bytes long; expected at most " + std::to_string(k_max_file_name));
  // Probed with a scratch file of its own name: a fixed probe name would truncate, or write
  // through a link, whatever file already had it.
  const fs::path written_folder = written.has_parent_path() ? written.parent_path() : fs::path(".");
  const std::string probe = create_scratch_file(written_folder.string());
  if (probe.empty())
    throw io_error(written_folder.string() + (fs::is_directory(written_folder)
                                                  ? ": output folder is not writable"
                                                  : ": output folder is missing"));
  fs::remove(probe, error);
  return target;
}

std::string prepare_output_path(const std::string& file_path) {
  const std::filesystem::path p(file_path);
  return prepare_output_path(p.parent_path().string(), p.filename().string());
}

}  // namespace rt
