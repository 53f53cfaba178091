// Chapter 06: the minimal tracer and the course tracer on the contest's scene and on scenes
// the tests write themselves; the scene readers' error messages; effects only where needed.
#include "06_minimal_tracer/tracer/tracer.h"

#include <cmath>
#include <sstream>

#include "06_minimal_tracer/minimal_tracer.h"
#include "ch06/shading_models.h"
#include "rt/error.h"
#include "rt/file.h"
#include "support/pictures.h"
#include "support/rt_test.h"

using namespace rt;

namespace {

const std::string k_scenes = RT_CH06_SCENE_DIR;

AsciiPicture minimal_picture(const ContestScene& scene, RayCounts* counts = nullptr) {
  RayCounts local;
  return parse_ascii_picture(to_ascii_picture(render_minimal(scene, counts ? *counts : local)),
                             "minimal");
}

Render course_render(const Scene& scene, Effects effects, int threads = 2) {
  RenderOptions options;
  options.effects = effects;
  options.threads = threads;
  options.progress = false;
  return render(scene, options);
}

AsciiPicture course_picture(const ContestScene& contest) {
  const Scene scene = from_contest(contest);
  return parse_ascii_picture(
      to_ascii_picture(to_contest_picture(course_render(scene, effects_needed(scene)))), "course");
}

double largest_difference(const AsciiPicture& a, const AsciiPicture& b) {
  return difference(a, b).largest;
}

// When the exercises agree with the page's formulas, a difference between the tracers is theirs.
const std::string k_tracer_pointer =
    "hint: your four exercises answer as the page's formulas do here, so the difference is in the "
    "tracers themselves; see docs/06_minimal_tracer.md#comparing-the-two-tracers";

ContestScene test1() { return read_contest_scene(k_scenes + "/contest/test1.h"); }

// A contest header written by the test, with the spheres given as (centre, colour, radius, kd, ks,
// kt, kl, ir).
std::string header(int depth, int size, real aov, const std::string& spheres, int count,
                   const std::string& ambient = ".1, .1, .1") {
  std::ostringstream s;
  s << "/* written by tracer_test.cpp */\n#define DEPTH " << depth << "\n#define SIZE " << size
    << "\n#define AOV " << aov << "\n#define NSPHERE " << count << "\nAMBIENT = {" << ambient
    << "};\nSPHERE = {\n"
    << spheres << "};\n";
  return s.str();
}

const std::string k_glass_and_light =
    "0, 6, 0,  1, 1, 1,  1.5,  .1, .2, .7, 0, 1.5,\n"
    "-2, 9, 1, 1, .4, .3, 1,    .8, .2, 0, 0, 1,\n"
    "2, 9, 1,  .3, .4, 1, 1,    .8, .2, 0, 0, 1,\n"
    "0, 3, 10, 1, 1, 1, 2,     0, 0, 0, .9, 1,\n";

}  // namespace

// --- The contest's own picture ---------------------------------------------------------------

TEST_CASE("the minimal tracer draws test1 as the contest's reference pictures",
          "[exercise][ch06]") {
  const AsciiPicture ours = minimal_picture(test1());
  const AsciiPicture reference =
      parse_ascii_picture(read_file(k_scenes + "/contest/test1.double.ap"), "test1.double.ap");
  const AsciiPicture reference_1987 =
      parse_ascii_picture(read_file(k_scenes + "/contest/test1.ap"), "test1.ap");
  INFO(
      "hint: a hit returns kd S (AMBIENT + lights) + ks CS + kt CT + kl S; a miss returns AMBIENT; "
      "depth 0 is black");
  CHECK(largest_difference(ours, reference) <= 1);
  CHECK(largest_difference(ours, reference_1987) <= 10);  // the contest's own rule
#if RT_CH06_SOLVED
  // The reference solution does every operation in Heckbert's order: the same file, to the byte.
  const std::string differ = test::text_difference(
      to_ascii_picture(render_minimal(test1(), *std::make_unique<RayCounts>())),
      read_file(k_scenes + "/contest/test1.double.ap"));
  RT_EXPECT(differ.empty(), [&] {
    return "the minimal tracer's picture against test1.double.ap, byte for byte: " + differ;
  });
#endif
}

TEST_CASE("the course tracer draws the contest's scenes as the minimal tracer does",
          "[exercise][ch06]") {
  const double on_test1 = largest_difference(course_picture(test1()), minimal_picture(test1()));
#if RT_CH06_SOLVED
  const double allowed_on_test1 = 0;
#else
  const double allowed_on_test1 = 1;
#endif
  // Random contest scenes, seeded: glass, mirrors, lights, spheres inside spheres' reach.
  Random rng(0x06ac);
  double largest = 0;
  for (int k = 0; k < 12; ++k) {
    std::ostringstream spheres;
    const int count = 3 + k % 4;
    for (int i = 0; i < count; ++i) {
      const bool light = i == 0;
      spheres << rng.uniform(-4, 4) << ", " << rng.uniform(5, 15) << ", " << rng.uniform(-3, 3)
              << ", " << rng.uniform(0.2, 1) << ", " << rng.uniform(0.2, 1) << ", "
              << rng.uniform(0.2, 1) << ", " << rng.uniform(0.3, 2) << ", "
              << (light ? 0 : rng.uniform(0, 0.8)) << ", " << (light ? 0 : rng.uniform(0, 0.5))
              << ", " << (light || i % 2 ? 0 : rng.uniform(0, 0.9)) << ", " << (light ? 0.8 : 0)
              << ", " << rng.uniform(1, 2) << ",\n";
    }
    const ContestScene scene =
        parse_contest_scene(header(1 + k % 5, 24 + k, 20 + 4 * k, spheres.str(), count), "random");
    largest = std::max(largest, largest_difference(course_picture(scene), minimal_picture(scene)));
  }
  RT_EXPECT(on_test1 <= allowed_on_test1 && largest <= 1, [&] {
    return "the course tracer's picture against the minimal tracer's: largest difference " +
           test::num(on_test1) + " on test1 (at most " + test::num(allowed_on_test1) + "), " +
           test::num(largest) + " over 12 random scenes (at most 1)\n" +
           ch06_test::which_exercise(k_tracer_pointer);
  });
}

TEST_CASE("the two tracers agree where spheres overlap, touch, nest, and hold the eye",
          "[exercise][ch06]") {
  // The eye inside a lamp (kl > 0) that a glass sphere overlaps. A point on the lamp's own
  // surface sees the lamp's far side first, so the glass between can shadow it: a shortcut for
  // shadow rays that tests only what lies before the light's near side would light it.
  const std::string lamp_holding_the_eye =
      "0.6486, -0.3454, 0.8843,  0.626, 0.826, 0.516,  1.5615,  0.726, 0.880, 0.932, 0.879,  2.4,\n"
      "3.6220, 0.3487, 4.9468,  0.601, 0.963, 0.143,  3.7277,  0, 0, 0.834, 0,  1.0,\n";
  const ContestScene regression =
      parse_contest_scene(header(3, 16, 114.675, lamp_holding_the_eye, 2), "lamp.h");
  double largest = largest_difference(course_picture(regression), minimal_picture(regression));
  INFO("the lamp holding the eye: largest difference " << largest);
  // Seeded scenes of the hard configurations: the eye inside a sphere, a sphere inside
  // another (same centre, other radius), two spheres touching, lamps, glass, deep trees.
  Random rng(0x06ad);
  for (int k = 0; k < 40; ++k) {
    std::ostringstream spheres;
    const int count = 2 + k % 5;
    real x = 0, y = 6, z = 0, radius = 1;
    for (int i = 0; i < count; ++i) {
      const real pick = rng.uniform(0, 1);
      if (pick < 0.25) {  // around the eye
        x = rng.uniform(-0.5, 0.5), y = rng.uniform(-0.5, 0.5), z = rng.uniform(-0.5, 0.5),
        radius = rng.uniform(1, 3);
      } else if (pick < 0.45 && i > 0) {  // nested in (or around) the previous one
        radius *= rng.uniform(0, 1) < 0.5 ? 0.5 : 1.5;
      } else if (pick < 0.6 && i > 0) {  // touching the previous one
        const real r = rng.uniform(0.2, 2);
        x += radius + r, radius = r;
      } else {
        x = rng.uniform(-4, 4), y = rng.uniform(-2, 14), z = rng.uniform(-4, 4),
        radius = rng.uniform(0.2, 3);
      }
      const auto some = [&rng] { return rng.uniform(0, 1) < 0.5 ? 0 : rng.uniform(0, 1.2); };
      spheres << x << ", " << y << ", " << z << ", " << rng.uniform(0, 1) << ", "
              << rng.uniform(0, 1) << ", " << rng.uniform(0, 1) << ", " << radius << ", " << some()
              << ", " << some() << ", " << some() << ", " << some() << ", " << rng.uniform(0.6, 2.5)
              << ",\n";
    }
    const ContestScene scene = parse_contest_scene(
        header(k % 7, 12, rng.uniform(20, 150), spheres.str(), count), "hard.h");
    largest = std::max(largest, largest_difference(course_picture(scene), minimal_picture(scene)));
  }
#if RT_CH06_SOLVED
  const double allowed = 0;
#else
  const double allowed = 1;
#endif
  RT_EXPECT(largest <= allowed, [&] {
    return "largest difference over the lamp holding the eye and 40 hard scenes: " +
           test::num(largest) + " (at most " + test::num(allowed) + ")\n" +
           ch06_test::which_exercise(k_tracer_pointer);
  });
}

// --- Properties of pictures of scenes the test writes ---------------------------------------

TEST_CASE("depth 0 is black, and depth 1 is what no reflection and no refraction give",
          "[exercise][ch06]") {
  const ContestScene zero = parse_contest_scene(header(0, 16, 30, k_glass_and_light, 4), "depth0");
  for (long v : minimal_picture(zero).values) CHECK(v == 0);
  const ContestScene one = parse_contest_scene(header(1, 16, 30, k_glass_and_light, 4), "depth1");
  ContestScene flat = parse_contest_scene(header(3, 16, 30, k_glass_and_light, 4), "flat");
  for (ContestSphere& s : flat.spheres) s.ks = s.kt = 0;
  RayCounts counts;
  const AsciiPicture at_one = minimal_picture(one, &counts), without = minimal_picture(flat);
  const std::string differ =
      test::values_difference(at_one.values, without.values, at_one.width, 3);
  RT_EXPECT(differ.empty(), [&] {
    return "depth 1 against depth 3 with ks = kt = 0: " + differ +
           "\nhint: at depth 1 the recursive colours CS and CT are black";
  });
  INFO("hint: at depth 1 no reflected or refracted ray is traced");
  CHECK(counts.reflection == 0);
  CHECK(counts.refraction == 0);
}

TEST_CASE(
    "an odd SIZE puts the centre column on the axis: a symmetric scene gives a symmetric picture",
    "[exercise][ch06]") {
  const std::string symmetric =
      "-1.5, 8, 0, 1, .5, .5, 1, .7, .3, 0, 0, 1,\n 1.5, 8, 0, 1, .5, .5, 1, .7, .3, 0, 0, 1,\n"
      "0, 6, 0.5, 1, 1, 1, .8, .1, .2, .7, 0, 1.4,\n 0, 2, 8, 1, 1, 1, 1, 0, 0, 0, .9, 1,\n";
  const AsciiPicture p =
      minimal_picture(parse_contest_scene(header(4, 33, 40, symmetric, 4), "odd"));
  REQUIRE(p.width == 33);
  for (int y = 0; y < 33; ++y)
    for (int x = 0; x < 33; ++x)
      for (int c = 0; c < 3; ++c)
        CHECK(p.values[std::size_t(3 * (33 * y + x) + c)] ==
              p.values[std::size_t(3 * (33 * y + 32 - x) + c)]);
}

TEST_CASE("rays that start inside glass, and deep ray trees, stay finite and non-negative",
          "[exercise][ch06]") {
  // The eye inside a glass sphere of radius 20, off its centre: every primary ray starts in
  // glass and meets its surface at an angle, beyond the critical one near the picture's edges.
  const std::string inside =
      "0, 18, 0, 1, 1, 1, 20, 0, .1, .9, 0, 1.5,\n 0, 8, 0, .9, .5, .2, 2, .8, .2, 0, 0, 1,\n"
      "0, 60, 30, 1, 1, 1, 10, 0, 0, 0, 1, 1,\n";
  for (int depth : {2, 10}) {
    RayCounts counts;
    const ContestScene scene = parse_contest_scene(header(depth, 12, 120, inside, 3), "inside");
    const ContestPicture p = render_minimal(scene, counts);
    std::size_t bad = 0;  // values NaN, infinite or negative
    for (const vec3& v : p.values) bad += !(is_finite(v) && v.x >= 0 && v.y >= 0 && v.z >= 0);
    const Scene course = from_contest(scene);
    const Render r = course_render(course, Effects::all());
    // Total internal reflection happens in there: fewer refracted rays than reflected ones; with
    // every effect on the course tracer traces the same rays as the minimal tracer.
    const bool ok = bad == 0 && counts.refraction > 0 && counts.refraction < counts.reflection &&
                    r.counts.total() == counts.total();
    RT_EXPECT(ok, [&] {
      return "the eye inside glass, depth " + std::to_string(depth) + ": " + std::to_string(bad) +
             " of " + std::to_string(p.values.size()) +
             " values NaN, infinite or negative (none expected); the minimal "
             "tracer's " +
             ray_statistics(counts) + " (refraction > 0 and < reflection expected)" +
             ", the course tracer's total " + std::to_string(r.counts.total()) +
             " (the same expected)\n" + ch06_test::which_exercise(k_tracer_pointer);
    });
    if (!ok) break;  // one message: the deeper tree would say the same again
  }
}

// --- Effects only where the scene calls for them ---------------------------------------------

TEST_CASE(
    "a scene without glass traces no refraction rays, without mirrors no reflection, without "
    "lights no shadows",
    "[exercise][ch06]") {
  const Render matte = course_render(read_scene(k_scenes + "/matte.json"),
                                     effects_needed(read_scene(k_scenes + "/matte.json")));
  CHECK(matte.counts.refraction == 0);
  CHECK(matte.counts.reflection == 0);
  CHECK(matte.counts.shadow > 0);
  const Scene mirrors = read_scene(k_scenes + "/mirrors_no_lights.json");
  const Render m = course_render(mirrors, effects_needed(mirrors));
  CHECK(m.counts.shadow == 0);
  CHECK(m.counts.refraction == 0);
  CHECK(m.counts.reflection > 0);
  const Effects e = effects_needed(mirrors);
  CHECK_FALSE(e.shadows);
  CHECK(e.reflection);
  CHECK_FALSE(e.refraction);
}

TEST_CASE("the specialised picture is bit for bit the picture with every effect on",
          "[exercise][ch06]") {
  // One property over five scenes: one message, the scene with the largest share of pixels
  // differing, and which exercise the difference comes from.
  test::Failures failures(
      "effects_needed's picture is bit for bit Effects::all()'s, with no more rays");
  for (const char* name : {"contest/test1.h", "showcase.json", "matte.json",
                           "mirrors_no_lights.json", "preview.json"}) {
    Scene scene = read_scene(k_scenes + "/" + name);
    if (!scene.contest_size)
      scene.camera.width /= 4, scene.camera.height /= 4;  // a quarter is enough here
    const Render automatic = course_render(scene, effects_needed(scene)),
                 all = course_render(scene, Effects::all());
    const std::string differ =
        test::picture_difference(automatic.pixels, all.pixels, automatic.width);
    std::size_t differing = 0;
    for (std::size_t i = 0; i < automatic.pixels.size() && i < all.pixels.size(); ++i)
      differing += automatic.pixels[i] != all.pixels[i];
    const bool ok = differ.empty() && automatic.counts.total() <= all.counts.total();
    failures.record(ok, real(differing + 1) / real(all.pixels.size() + 1), [&] {
      return "  " + std::string(name) + ": " + (differ.empty() ? "the same picture" : differ) +
             "\n  rays with effects_needed: " + ray_statistics(automatic.counts) +
             "\n  with Effects::all():      " + ray_statistics(all.counts) + "\n";
    });
  }
  RT_EXPECT(failures.none(), [&] {
    // The specialised tracer traces no ray for a term whose coefficient is 0 and passes black
    // for it: the same picture only if shade() gives that term its own coefficient.
    return failures.report() +
           ch06_test::which_exercise(
               "hint: your four exercises answer as the page's formulas do here, so the "
               "difference is in the course tracer (tracer/tracer.cpp): a ray left out where its "
               "coefficient is 0 must change nothing; see "
               "docs/06_minimal_tracer.md#effects-only-where-the-scene-calls-for-them");
  });
}

TEST_CASE("the picture does not depend on the number of threads", "[exercise][ch06]") {
  Scene scene = read_scene(k_scenes + "/showcase.json");
  scene.camera.width = 97, scene.camera.height = 61;
  const Render one = course_render(scene, effects_needed(scene), 1);
  for (int threads : {2, 3, 8}) {
    const Render many = course_render(scene, effects_needed(scene), threads);
    const std::string differ = test::picture_difference(many.pixels, one.pixels, one.width);
    RT_EXPECT(differ.empty(), [&] {
      return "the picture on " + std::to_string(threads) + " threads against 1: " + differ;
    });
    CHECK(many.counts.total() == one.counts.total());
  }
}

namespace {
// chapters/06's matte scene (a floor, a sphere, a box, one lamp: shadows only), moved by
// `offset` along every axis.
Scene matte_scene_moved(double offset) {
  const auto at = [offset](double x, double y, double z) {
    std::ostringstream s;
    s.precision(17);
    s << "[" << x + offset << ", " << y + offset << ", " << z + offset << "]";
    return s.str();
  };
  const std::string text =
      R"({ "camera": { "eye": )" + at(0, 2, 7) + R"(, "look_at": )" + at(0, 0, 0) +
      R"(, "up": [0, 1, 0], "fov": 35, "width": 160, "height": 120 },
      "ambient": [0.04, 0.04, 0.04],
      "materials": { "clay": { "colour": [0.85, 0.55, 0.4], "kd": 0.9 }, "lamp": { "colour": [1, 1, 1], "kl": 0.9 } },
      "objects": [
        { "plane": { "normal": [0, 1, 0], "point": )" +
      at(0, -1, 0) + R"( }, "material": "clay" },
        { "sphere": { "centre": )" +
      at(-1.2, 0, 0) + R"(, "radius": 1 }, "material": "clay" },
        { "mesh": { "box": { "min": )" +
      at(0.4, -1, -0.6) + R"(, "max": )" + at(1.8, 0.4, 0.8) + R"( } }, "material": "clay" },
        { "sphere": { "centre": )" +
      at(3, 6, 4) + R"(, "radius": 1 }, "material": "lamp" } ] })";
  return parse_json_scene(text, "matte_moved.json");
}
// A pixel darker than at home by more than this (|colour|) is a visible speckle of acne; moving
// the scene by 1e9 changes a right pixel by rounding only, far less.
constexpr double k_visibly_darker = 0.02;
}  // namespace

TEST_CASE("a JSON scene moved 1e9 from the origin renders as at the origin: no shadow acne",
          "[exercise][ch06]") {
  // With the contest's fixed tolerance (1e-7) a shadow ray leaving a point 1e9 from the origin,
  // whose rounding error is about 1e-7, hits its own sphere again: dark speckles on the lit side.
  const Render home = course_render(matte_scene_moved(0), effects_needed(matte_scene_moved(0)));
  for (double offset : {1e3, 1e6, 1e9}) {
    const Scene moved = matte_scene_moved(offset);
    const Render away = course_render(moved, effects_needed(moved));
    REQUIRE(away.pixels.size() == home.pixels.size());
    int darker = 0;  // pixels visibly darker than at home (a speckle of acne)
    for (std::size_t i = 0; i < home.pixels.size(); ++i)
      darker += glm::length(home.pixels[i]) - glm::length(away.pixels[i]) > k_visibly_darker;
    INFO("offset " << offset << ": " << darker << " pixels darker than at the origin");
    CHECK(darker == 0);
    CHECK(away.counts.shadow == home.counts.shadow);
  }
}
