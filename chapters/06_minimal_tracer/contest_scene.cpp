#include "06_minimal_tracer/contest_scene.h"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <sstream>

#include "02_sphere/sphere.h"  // k_max_coordinate
#include "rt/camera.h"
#include "rt/error.h"
#include "rt/file.h"

namespace rt {
namespace {

struct Token {
  enum Kind { word, number, symbol, end } kind = end;
  std::string text;
  int line = 0;
};

// Splits the header into words, numbers and one-character symbols; skips comments.
class Lexer {
 public:
  Lexer(const std::string& text, const std::string& name) : text_(text), name_(name) {}

  Token next() {
    skip_space_and_comments();
    Token t;
    t.line = line_;
    if (at_ >= text_.size()) return t;
    const char c = text_[at_];
    if (std::isalpha(static_cast<unsigned char>(c)) || c == '_' || c == '#') {
      t.kind = Token::word;
      do t.text += text_[at_++];
      while (at_ < text_.size() &&
             (std::isalnum(static_cast<unsigned char>(text_[at_])) || text_[at_] == '_'));
    } else if (std::isdigit(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '+') {
      t.kind = Token::number;
      while (at_ < text_.size() &&
             (std::isalnum(static_cast<unsigned char>(text_[at_])) || text_[at_] == '.' ||
              ((text_[at_] == '-' || text_[at_] == '+') &&
               (t.text.empty() || t.text.back() == 'e' || t.text.back() == 'E'))))
        t.text += text_[at_++];
    } else {
      t.kind = Token::symbol;
      t.text = std::string(1, c);
      ++at_;
    }
    return t;
  }

  [[noreturn]] void fail(int line, const std::string& message) const {
    throw invalid_input(name_ + ":" + std::to_string(line) + ": " + message);
  }

 private:
  void skip_space_and_comments() {
    while (at_ < text_.size()) {
      if (text_[at_] == '\n') {
        ++line_;
        ++at_;
      } else if (std::isspace(static_cast<unsigned char>(text_[at_]))) {
        ++at_;
      } else if (text_.compare(at_, 2, "/*") == 0) {
        const int start = line_;
        const std::size_t close = text_.find("*/", at_ + 2);
        if (close == std::string::npos) fail(start, "comment is not closed; expected '*/'");
        for (std::size_t i = at_; i < close; ++i) line_ += text_[i] == '\n';
        at_ = close + 2;
      } else if (text_.compare(at_, 2, "//") == 0) {
        while (at_ < text_.size() && text_[at_] != '\n') ++at_;
      } else {
        return;
      }
    }
  }

  const std::string& text_;
  const std::string& name_;
  std::size_t at_ = 0;
  int line_ = 1;
};

std::string describe(const Token& t) {
  return t.kind == Token::end ? "the end of the file" : quoted(t.text);
}

class Parser {
 public:
  Parser(const std::string& text, const std::string& name) : lexer_(text, name) { advance(); }

  ContestScene parse() {
    while (current_.kind != Token::end) read_statement();
    check_complete();
    for (std::size_t i = 0; i < sphere_numbers_.size(); i += 12)
      scene_.spheres.push_back(
          make_sphere(&sphere_numbers_[i], "sphere " + std::to_string(i / 12 + 1)));
    return scene_;
  }

 private:
  // Which statements the header has given so far (each may be given once).
  struct Seen {
    bool depth = false, size = false, aov = false, count = false, ambient = false, spheres = false;
  };

  void once(bool& seen, const Token& t) {
    if (seen) lexer_.fail(t.line, t.text + " is given twice; expected it once");
    seen = true;
  }

  // One statement: #define NAME n, AMBIENT = {...};, or SPHERE = {...};
  void read_statement() {
    const Token t = current_;
    if (t.text == "#") {  // "# define" with a space
      advance();
      if (current_.text != "define")
        lexer_.fail(current_.line, "expected 'define' after '#', found " + describe(current_));
      read_define(t.line);
    } else if (t.text == "#define") {
      read_define(t.line);
    } else if (t.text == "AMBIENT") {
      once(seen_.ambient, t);
      advance();
      const std::vector<real> v = read_list("AMBIENT");
      if (v.size() != 3)
        lexer_.fail(t.line,
                    "AMBIENT has " + std::to_string(v.size()) + " numbers; expected 3 (r, g, b)");
      for (real x : v)
        if (!is_valid_weight(x))
          lexer_.fail(t.line, "AMBIENT has " + number_text(x) + "; expected values " +
                                  valid_weight_range());
      scene_.ambient = {v[0], v[1], v[2]};
    } else if (t.text == "SPHERE") {
      once(seen_.spheres, t);
      spheres_line_ = t.line;
      advance();
      sphere_numbers_ = read_list("SPHERE");
    } else {
      lexer_.fail(t.line, "unexpected " + describe(t) +
                              "; expected #define, AMBIENT = {...}; or SPHERE = {...};");
    }
  }

  // Every statement given, and the sphere list as long as NSPHERE says.
  void check_complete() {
    const int last = current_.line;
    if (!seen_.depth) lexer_.fail(last, "DEPTH is missing; expected #define DEPTH n");
    if (!seen_.size) lexer_.fail(last, "SIZE is missing; expected #define SIZE n");
    if (!seen_.aov) lexer_.fail(last, "AOV is missing; expected #define AOV degrees");
    if (!seen_.count) lexer_.fail(last, "NSPHERE is missing; expected #define NSPHERE n");
    if (!seen_.ambient) lexer_.fail(last, "AMBIENT is missing; expected AMBIENT = {r, g, b};");
    if (!seen_.spheres && count_ > 0)
      lexer_.fail(last, "SPHERE is missing; expected SPHERE = {...}; with NSPHERE entries");
    if (sphere_numbers_.size() % 12 != 0)
      lexer_.fail(
          spheres_line_,
          "SPHERE has " + std::to_string(sphere_numbers_.size()) +
              " numbers, not a multiple of 12; expected x y z r g b rad kd ks kt kl ir per sphere");
    if (int(sphere_numbers_.size() / 12) != count_)
      lexer_.fail(spheres_line_, "SPHERE lists " + std::to_string(sphere_numbers_.size() / 12) +
                                     " spheres but NSPHERE is " + std::to_string(count_) +
                                     "; expected them to match");
  }

  // x y z r g b rad kd ks kt kl ir, each in its range.
  ContestSphere make_sphere(const real* n, const std::string& which) {
    ContestSphere s{{n[0], n[1], n[2]}, {n[3], n[4], n[5]}, n[6], n[7], n[8], n[9], n[10], n[11]};
    if (!(s.radius > 0))
      lexer_.fail(spheres_line_,
                  which + " has radius " + number_text(s.radius) + "; expected a radius > 0");
    const auto bounded = [&](const char* what, real x, real limit) {
      if (!(std::abs(x) <= limit))
        lexer_.fail(spheres_line_, which + " has " + what + " " + number_text(x) +
                                       "; expected values within +-" + number_text(limit));
    };
    // Beyond chapter 02's bound a square or a dot product overflows.
    for (int k = 0; k < 3; ++k) bounded("centre coordinate", s.centre[k], k_max_coordinate);
    bounded("radius", s.radius, k_max_coordinate);
    const auto weight = [&](const char* what, real x) {
      if (!is_valid_weight(x))
        lexer_.fail(spheres_line_, which + " has " + what + " " + number_text(x) +
                                       "; expected a value " + valid_weight_range());
    };
    for (int k = 0; k < 3; ++k) weight("colour value", s.colour[k]);
    weight("kd", s.kd);
    weight("ks", s.ks);
    weight("kt", s.kt);
    weight("kl", s.kl);
    if (!(s.ir >= k_min_index_of_refraction && s.ir <= k_max_index_of_refraction))
      lexer_.fail(spheres_line_, which + " has index of refraction " + number_text(s.ir) +
                                     "; expected a value from " +
                                     number_text(k_min_index_of_refraction) + " to " +
                                     number_text(k_max_index_of_refraction));
    return s;
  }

  // "#define NAME n" (the # already read), NAME one of DEPTH, SIZE, AOV, NSPHERE.
  void read_define(int line) {
    advance();
    const Token name = current_;
    if (name.kind != Token::word)
      lexer_.fail(line, "expected a name after #define, found " + describe(name));
    advance();
    if (current_.kind != Token::number || current_.line != name.line)
      lexer_.fail(name.line, "expected a number after '#define " + excerpt(name.text) +
                                 "', found " + describe(current_));
    const Token value = current_;
    const real x = number(value);
    advance();
    const auto whole = [&](int lo, int hi, const char* what) {
      if (!(x == std::floor(x)) || x < lo || x > hi)
        lexer_.fail(value.line, name.text + " is " + excerpt(value.text) + "; expected " + what +
                                    " from " + std::to_string(lo) + " to " + std::to_string(hi));
      return int(x);
    };
    if (name.text == "DEPTH") {
      once(seen_.depth, name);
      scene_.depth = whole(0, k_max_contest_depth, "a whole number");
    } else if (name.text == "SIZE") {
      once(seen_.size, name);
      scene_.size = whole(1, k_max_square_side, "a whole number of pixels");
    } else if (name.text == "AOV") {
      once(seen_.aov, name);
      if (!(x > 0 && x < 180))
        lexer_.fail(value.line, "AOV is " + excerpt(value.text) + "; expected degrees in (0, 180)");
      scene_.aov = x;
    } else if (name.text == "NSPHERE") {
      once(seen_.count, name);
      count_ = whole(0, 100000, "a whole number of spheres");
    } else {
      lexer_.fail(name.line, "unknown #define " + excerpt(name.text) +
                                 "; expected DEPTH, SIZE, AOV or NSPHERE");
    }
  }

  // "= { n, n, ..., n [,] } ;"
  std::vector<real> read_list(const char* what) {
    expect("=", what);
    expect("{", what);
    std::vector<real> numbers;
    while (current_.text != "}") {
      if (current_.kind != Token::number)
        lexer_.fail(current_.line, std::string("expected a number or '}' in ") + what + ", found " +
                                       describe(current_));
      numbers.push_back(number(current_));
      advance();
      if (current_.text == ",")
        advance();
      else if (current_.text != "}")
        lexer_.fail(current_.line, std::string("expected ',' or '}' in ") + what + ", found " +
                                       describe(current_));
    }
    advance();
    expect(";", what);
    return numbers;
  }

  void expect(const char* symbol, const char* what) {
    if (current_.text != symbol)
      lexer_.fail(current_.line, std::string("expected '") + symbol + "' in " + what + ", found " +
                                     describe(current_));
    advance();
  }

  real number(const Token& t) {
    // Only C's decimal literals: strtod would also take "nan", "inf" and hexadecimal.
    bool digits = false;
    for (char c : t.text) digits |= std::isdigit(static_cast<unsigned char>(c)) != 0;
    for (char c : t.text)
      if (!(std::isdigit(static_cast<unsigned char>(c)) || c == '.' || c == 'e' || c == 'E' ||
            c == '+' || c == '-'))
        digits = false;
    errno = 0;
    char* end = nullptr;
    const real x = std::strtod(t.text.c_str(), &end);
    if (!digits || end != t.text.c_str() + t.text.size())
      lexer_.fail(t.line, quoted(t.text) +
                              " is not a number; expected a decimal number such as 0.5 or -1e3");
    if (!std::isfinite(x) || errno == ERANGE)
      lexer_.fail(t.line,
                  quoted(t.text) + " is out of range; expected a finite number of sensible size");
    return x;
  }

  void advance() { current_ = lexer_.next(); }

  Lexer lexer_;
  Token current_;
  ContestScene scene_;
  Seen seen_;
  int count_ = 0;         // NSPHERE
  int spheres_line_ = 0;  // where SPHERE = { begins
  std::vector<real> sphere_numbers_;
};

}  // namespace

std::string valid_weight_range() { return "from 0 to " + number_text(k_max_weight); }

ContestScene parse_contest_scene(const std::string& text, const std::string& name) {
  if (text.find('\0') != std::string::npos)
    throw invalid_input(name + ": contains NUL bytes; expected a text file");
  return Parser(text, name).parse();
}

ContestScene read_contest_scene(const std::string& path) {
  return parse_contest_scene(read_file(path, "scene file"), path);
}

}  // namespace rt

namespace rt {

ContestCamera::ContestCamera(int size, real aov) : half_(size / 2) {  // C's integer division
  constexpr real k_heckbert_360_over_pi = 114.5915590261;
  depth_ = half_ / std::tan(aov / k_heckbert_360_over_pi);
}

vec3 contest_primary_direction(int size, real aov, int x, int y) {
  return ContestCamera(size, aov).direction(x, y);
}

namespace {

// Below 2^53 every double's fraction is exact, so std::nearbyint (the default rounding mode,
// to nearest, ties to even) rounds the value itself as printf's "%.0f" and std::to_chars do.
constexpr double k_exact_integers = 0x1p53;

// v as "%.0f" prints it, into [first, last): a minus sign whenever v's sign bit is set ("-0"
// for -0.3), then the integer. The generic std::to_chars with a precision costs hundreds of
// instructions a value; a picture's values are small integers after rounding.
char* fixed_0(char* first, char* last, double v) {
  if (!(std::abs(v) < k_exact_integers))
    return std::to_chars(first, last, v, std::chars_format::fixed, 0).ptr;
  if (std::signbit(v)) *first++ = '-';
  return std::to_chars(first, last, static_cast<std::uint64_t>(std::abs(std::nearbyint(v)))).ptr;
}

}  // namespace

std::string to_ascii_picture(const ContestPicture& picture) {
  std::string out = std::to_string(picture.size) + " " + std::to_string(picture.size) + "\n";
  // Each value as printf's "%.0f" formats it, to the byte (fixed_0), without printf's per-call
  // parsing and locale: one buffer for the whole picture.
  out.reserve(out.size() + picture.values.size() * 12);  // "255 255 255\n" is 12 bytes
  char line[1024];  // room for three values up to DBL_MAX (309 digits each)
  for (std::size_t i = 0; i < picture.values.size(); ++i) {
    const vec3& v = picture.values[i];
    if (!is_finite(v)) {
      const std::size_t size = std::size_t(std::max(picture.size, 1));
      throw invalid_input("pixel (" + std::to_string(i % size) + ", " + std::to_string(i / size) +
                          ") is not a finite colour; refusing to print a broken picture");
    }
    char* end = line;
    for (int c = 0; c < 3; ++c) {
      end = fixed_0(end, line + sizeof line, v[c]);
      *end++ = c < 2 ? ' ' : '\n';
    }
    out.append(line, std::size_t(end - line));
  }
  return out;
}

AsciiDifference difference(const AsciiPicture& a, const AsciiPicture& b) {
  if (a.width != b.width || a.height != b.height)
    throw invalid_input("pictures of " + std::to_string(a.width) + " x " +
                        std::to_string(a.height) + " and " + std::to_string(b.width) + " x " +
                        std::to_string(b.height) + "; expected the same size");
  AsciiDifference d;
  for (std::size_t i = 0; i < a.values.size(); ++i) {
    d.largest = std::max(d.largest, std::abs(a.values[i] - b.values[i]));
    d.differing += a.values[i] != b.values[i];
  }
  return d;
}

AsciiPicture parse_ascii_picture(const std::string& text, const std::string& name) {
  std::istringstream in(text);
  AsciiPicture p;
  if (!(in >> p.width >> p.height))
    throw invalid_input(name + ":1: expected the picture size 'xsize ysize'");
  validate_image_size(p.width, p.height, (name + ":1").c_str());
  const std::size_t count = std::size_t(p.width) * std::size_t(p.height) * 3;
  // Not more than the text can hold (two characters a value): a header alone must not
  // make it reserve gigabytes.
  p.values.reserve(std::min(count, text.size() / 2));
  double v = 0;
  while (p.values.size() < count && in >> v && std::isfinite(v) && v == std::floor(v))
    p.values.push_back(v);
  if (p.values.size() != count)
    throw invalid_input(name + ":" + std::to_string(p.values.size() / 3 + 2) + ": expected " +
                        std::to_string(count / 3) + " lines of 'r g b', found " +
                        std::to_string(p.values.size() / 3));
  return p;
}

}  // namespace rt
