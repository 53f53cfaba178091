#pragma once
// pictures.h: two pictures (or two texts) compared in a few lines, for checks whose values are
// too large to print: a failing check says how many pixels (lines) differ and shows the first.
#include <algorithm>
#include <cstddef>
#include <sstream>
#include <string>
#include <vector>

#include "rt/real.h"
#include "support/rt_test.h"

namespace rt::test {

// How many elements of two equally long lists differ, and the index of the first (a.size()
// when none does).
struct Differences {
  std::size_t count = 0, first = 0;
};
template <class T>
Differences differences(const std::vector<T>& a, const std::vector<T>& b) {
  Differences d{0, a.size()};
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i] != b[i]) {
      ++d.count;
      d.first = std::min(d.first, i);
    }
  return d;
}

// "" when a and b are equal; else how many of their pixels differ and the first one, with its
// (x, y) in a picture `width` wide (row-major, y down), or that the sizes differ.
inline std::string picture_difference(const std::vector<vec3>& a, const std::vector<vec3>& b,
                                      int width) {
  if (a.size() != b.size())
    return "the pictures have " + std::to_string(a.size()) + " and " + std::to_string(b.size()) +
           " pixels";
  const auto [differ, first] = differences(a, b);
  if (differ == 0) return "";
  const std::size_t w = width > 0 ? std::size_t(width) : a.size();
  return std::to_string(differ) + " of " + std::to_string(a.size()) +
         " pixels differ; the first, at (" + std::to_string(first % w) + ", " +
         std::to_string(first / w) + "): " + str(a[first]) + " against " + str(b[first]);
}

// "" when a and b are equal; else how many of their values differ and the first one, with its
// pixel (x, y) in a picture `width` wide of `per_pixel` values each (an AsciiPicture: 3).
inline std::string values_difference(const std::vector<double>& a, const std::vector<double>& b,
                                     int width, int per_pixel) {
  if (a.size() != b.size())
    return "the pictures have " + std::to_string(a.size()) + " and " + std::to_string(b.size()) +
           " values";
  const auto [differ, first] = differences(a, b);
  if (differ == 0) return "";
  const std::size_t each = per_pixel > 0 ? std::size_t(per_pixel) : 1;
  const std::size_t pixel = first / each, w = width > 0 ? std::size_t(width) : a.size();
  return std::to_string(differ) + " of " + std::to_string(a.size()) +
         " values differ; the first, value " + std::to_string(first % each) + " of the pixel (" +
         std::to_string(pixel % w) + ", " + std::to_string(pixel / w) + "): " + num(a[first]) +
         " against " + num(b[first]);
}

// "" when the texts are equal; else how many of their lines differ and the first of them.
inline std::string text_difference(const std::string& a, const std::string& b) {
  if (a == b) return "";
  const auto lines = [](const std::string& text) {
    std::vector<std::string> out;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) out.push_back(line);
    return out;
  };
  const std::vector<std::string> x = lines(a), y = lines(b);
  const std::size_t n = std::max(x.size(), y.size());
  std::size_t differ = 0, first = n;
  for (std::size_t i = 0; i < n; ++i) {
    const bool same = i < x.size() && i < y.size() && x[i] == y[i];
    if (!same) {
      ++differ;
      first = std::min(first, i);
    }
  }
  if (differ == 0) return "the texts differ only in their line ends";
  // A line of a picture can be long: its start is enough to see the difference.
  constexpr std::size_t k_shown = 60;
  const auto at = [&](const std::vector<std::string>& t) {
    return first < t.size()
               ? "\"" + t[first].substr(0, k_shown) + (t[first].size() > k_shown ? "...\"" : "\"")
               : std::string("(no such line)");
  };
  return std::to_string(differ) + " of " + std::to_string(n) + " lines differ; the first, line " +
         std::to_string(first + 1) + ": " + at(x) + " against " + at(y);
}

}  // namespace rt::test
