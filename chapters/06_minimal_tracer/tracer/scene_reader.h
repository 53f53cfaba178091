#pragma once
// scene_reader.h: reading one object of a JSON scene file, for the scene parser and for the
// kinds of object later chapters add (chapter 07's cylinder, cone and torus).
//
// A SceneReader remembers where it is ("objects[2].sphere") for its messages, and which keys
// were read, so that any other key is reported as a typo. Every error is rt::invalid_input
// with one line "FILE: where: what is wrong; what was expected".
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <utility>

#include "02_sphere/sphere.h"                 // k_max_coordinate
#include "06_minimal_tracer/contest_scene.h"  // k_max_weight
#include "rt/error.h"
#include "rt/real.h"

namespace rt {

class SceneReader {
 public:
  using json = nlohmann::json;
  SceneReader(const json& value, std::string where, const std::string& file)
      : value_(value), where_(std::move(where)), file_(file) {
    if (!value_.is_object()) fail("expected an object {...}, found " + kind(value_));
  }

  [[noreturn]] void fail(const std::string& message) const {
    throw invalid_input(file_ + ": " + where_ + ": " + message);
  }

  bool has(const char* key) const { return value_.contains(key); }

  const json& raw(const char* key) const {
    read_.insert(key);
    if (!value_.contains(key)) {
      for (const auto& item : value_.items())
        if (item.key() != key && project_spelling(item.key()) == key)
          fail(quoted(item.key()) + " is spelled " + quoted(key) + " here; expected " +
               quoted(key));
      fail(std::string("'") + key + "' is missing");
    }
    return value_.at(key);
  }
  SceneReader object(const char* key) const {
    return SceneReader(raw(key), where_ + "." + key, file_);
  }

  real number(const char* key, real lo = -k_infinity, real hi = k_infinity,
              const char* expected = nullptr) const {
    const json& v = raw(key);
    if (!v.is_number()) at(key).fail("expected a number, found " + kind(v));
    const real x = v.get<real>();
    if (!std::isfinite(x)) at(key).fail("expected a finite number");
    if (!(x >= lo && x <= hi))
      at(key).fail(number_text(x) + " is out of range; expected " +
                   (expected ? std::string(expected) : range(lo, hi)));
    return x;
  }
  real number_or(const char* key, real fallback, real lo, real hi,
                 const char* expected = nullptr) const {
    return has(key) ? number(key, lo, hi, expected) : fallback;
  }
  // A whole number in [lo, hi]: written as one (8), or as a number that is one (8.0, 8e0, as
  // a contest header may). Read as what the JSON holds, so that 2^64 - 1 is not shown as -1.
  int whole(const char* key, int lo, int hi) const {
    const json& v = raw(key);
    if (!v.is_number()) at(key).fail("expected a whole number, found " + kind(v));
    const auto out_of_range = [&](const std::string& x) {
      at(key).fail(x + " is out of range; expected " + std::to_string(lo) + " to " +
                   std::to_string(hi));
    };
    if (v.is_number_unsigned()) {
      const unsigned long long x = v.get<unsigned long long>();
      if (x > static_cast<unsigned long long>(hi) || static_cast<long long>(x) < lo)
        out_of_range(std::to_string(x));
      return int(x);
    }
    if (v.is_number_integer()) {
      const long long x = v.get<long long>();
      if (x < lo || x > hi) out_of_range(std::to_string(x));
      return int(x);
    }
    const double x = v.get<double>();
    if (x != std::floor(x))
      at(key).fail(number_text(x) + " is not a whole number; expected one from " +
                   std::to_string(lo) + " to " + std::to_string(hi));
    if (x < lo || x > hi) out_of_range(number_text(x));
    return int(x);
  }
  // A direction (a normal, an axis): not zero, and not so short that its square leaves the
  // normal doubles (below 1e-150 it underflows, and normalizing it gives NaN).
  vec3 direction(const char* key, const char* what) const {
    const vec3 v = vector(key);
    if (v == vec3(0)) at(key).fail(std::string("has length 0; expected ") + what);
    if (!(glm::length(v) >= k_min_length))
      at(key).fail("is too short (largest component " + number_text(largest_coordinate(v)) +
                   "); expected " + what + " at least " + number_text(k_min_length) + " long");
    return v;
  }
  // Two points that span an object (a cylinder's base and top): apart, by k_min_length or more.
  void require_apart(const vec3& a, const vec3& b, const char* a_name, const char* b_name,
                     const char* what) const {
    if (a == b)
      fail(std::string(a_name) + " and " + b_name + " are the same point; expected " + what);
    if (!(glm::length(b - a) >= k_min_length))
      fail(std::string(a_name) + " and " + b_name + " are too close (" +
           number_text(largest_coordinate(b - a)) + " apart); expected " + what + " of at least " +
           number_text(k_min_length));
  }
  vec3 vector(const char* key) const {
    const json& v = raw(key);
    if (!v.is_array() || v.size() != 3)
      at(key).fail("expected three numbers [x, y, z], found " + kind(v));
    vec3 out;
    for (int i = 0; i < 3; ++i) {
      if (!v[i].is_number())
        at(key).fail("expected three numbers [x, y, z], found " + kind(v[i]) + " in it");
      out[i] = v[i].get<real>();
      if (!std::isfinite(out[i])) at(key).fail("expected finite numbers");
      // Beyond it a square or a dot product overflows (chapter 02's bound for every shape).
      if (!(std::abs(out[i]) <= k_max_coordinate))
        at(key).fail(number_text(out[i]) + " is out of range; expected numbers within +-" +
                     number_text(k_max_coordinate));
    }
    return out;
  }
  // A colour: three numbers from 0 to k_max_weight (contest_scene.h says why there is a bound).
  vec3 weights(const char* key) const {
    const vec3 v = vector(key);
    for (int i = 0; i < 3; ++i)
      if (!is_valid_weight(v[i]))
        at(key).fail(number_text(v[i]) + " is out of range; expected three numbers " +
                     valid_weight_range());
    return v;
  }
  // A coefficient (kd, ks, kt, kl): one weight, 0 when the key is absent.
  real weight_or_zero(const char* key) const { return number_or(key, 0, 0, k_max_weight); }
  bool boolean_or(const char* key, bool fallback) const {
    if (!has(key)) return fallback;
    const json& v = raw(key);
    if (!v.is_boolean()) at(key).fail("expected true or false, found " + kind(v));
    return v.get<bool>();
  }
  std::string text(const char* key) const {
    const json& v = raw(key);
    if (!v.is_string()) at(key).fail("expected a string, found " + kind(v));
    return v.get<std::string>();
  }

  // Every key of the object must have been read: anything else is a typo.
  // A key in the other spelling ("center", "color") is told the project's ("centre", "colour").
  void no_other_keys(const std::string& expected) const {
    for (const auto& item : value_.items()) {
      if (read_.count(item.key())) continue;
      const std::string ours = project_spelling(item.key());
      if (ours != item.key())
        fail("unknown key " + quoted(item.key()) + "; this project spells it " + quoted(ours) +
             "; expected " + expected);
      fail("unknown key " + quoted(item.key()) + "; expected " + expected);
    }
  }

  SceneReader at(const char* key) const {
    return SceneReader(json::object(), where_ + "." + key, file_);
  }
  const std::string& where() const { return where_; }
  const std::string& file() const { return file_; }

 private:
  // Keys are spelled "centre" and "colour", as in the contest's headers and the pages.
  static std::string project_spelling(std::string key) {
    const std::pair<std::string, std::string> spellings[] = {{"center", "centre"},
                                                             {"color", "colour"}};
    for (const auto& spelling : spellings)
      for (std::size_t at = key.find(spelling.first); at != std::string::npos;
           at = key.find(spelling.first, at + 1))
        key.replace(at, spelling.first.size(), spelling.second);
    return key;
  }
  static std::string kind(const json& v) {
    if (v.is_null()) return "null";
    if (v.is_boolean()) return "true/false";
    if (v.is_number()) return "a number";
    if (v.is_string()) return "a string";
    if (v.is_array()) return "an array";
    return "an object";
  }
  static std::string range(real lo, real hi) {
    if (std::isinf(hi)) return "a number >= " + number_text(lo);
    return "a number from " + number_text(lo) + " to " + number_text(hi);
  }

  const json& value_;
  std::string where_;
  const std::string& file_;
  mutable std::set<std::string> read_;
};

}  // namespace rt
