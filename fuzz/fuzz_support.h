#pragma once
// fuzz_support.h: what every fuzz target checks of an error message, and of a scene it accepts. A
// parser may refuse its input only with the error type its header promises and one line of text
// naming the input; anything else (another exception, a crash, a leak, undefined behaviour, a hang)
// is a bug the fuzzer reports. Not part of the course: built only with -DRT_FUZZ=ON (the fuzz
// preset).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>

#include "06_minimal_tracer/tracer/tracer.h"
#include "rt/error.h"

namespace rt::fuzz {

// Aborts (libFuzzer then saves the input as a crash) with the reason on stderr.
[[noreturn]] inline void fail(const std::string& why) {
  std::fprintf(stderr, "fuzz: %s\n", why.c_str());
  std::abort();
}

inline void require(bool ok, const std::string& why) {
  if (!ok) fail(why);
}

// One non-empty line that starts with `prefix` (the name the parser was given).
inline void require_one_line(const std::string& message, const std::string& prefix) {
  require(!message.empty(), "empty error message");
  require(message.find('\n') == std::string::npos,
          "error message of more than one line: " + message);
  require(message.rfind(prefix, 0) == 0,
          "error message does not start with '" + prefix + "': " + message);
}

// What `parse()` returns, or nothing where it refused the input the one way a parser may:
// rt::invalid_input with one line that starts with `name` (any other exception gets out).
template <class Parse>
auto parsed_or_refused(const std::string& name, Parse parse) -> std::optional<decltype(parse())> {
  try {
    return parse();
  } catch (const invalid_input& e) {
    require_one_line(e.what(), name);
    return std::nullopt;
  }
}

// A scene the parser accepted must render: a few pixels, a shallow tree, on one thread, every
// value finite (a NaN or infinite picture is a bug, even where the printer would refuse it).
// Only for small scenes, so that an input takes milliseconds.
inline void require_renders(Scene scene) {
  if (scene.objects.size() + scene.triangle_count() > 300) return;
  if (scene.contest_size) scene.contest_size = std::min(scene.contest_size, 3);
  scene.camera.width = std::min(scene.camera.width, 3);
  scene.camera.height = std::min(scene.camera.height, 2);
  scene.depth = std::min(scene.depth, 4);
  RenderOptions options;
  options.effects = effects_needed(scene);
  options.threads = 1;
  options.progress = false;
  const Render picture = render(scene, options);
  for (const radiance& v : picture.pixels)
    require(is_finite(v), "an accepted scene renders a non-finite value");
}

}  // namespace rt::fuzz
