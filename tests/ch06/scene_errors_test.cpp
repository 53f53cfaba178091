// Chapter 06: bad scene files get one clear line: the file, where, what was expected.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "06_minimal_tracer/contest_scene.h"
#include "06_minimal_tracer/minimal_tracer.h"
#include "06_minimal_tracer/tracer/scene.h"
#include "rt/error.h"
#include "rt/file.h"
#include "support/rt_test.h"

using namespace rt;

namespace {

std::string contest_error(const std::string& text) {
  try {
    parse_contest_scene(text, "bad.h");
  } catch (const invalid_input& e) {
    return e.what();
  }
  return "(no error)";
}

std::string json_error(const std::string& text) {
  try {
    parse_json_scene(text, "bad.json");
  } catch (const invalid_input& e) {
    return e.what();
  }
  return "(no error)";
}

const std::string k_good_header =
    "#define DEPTH 3\n#define SIZE 8\n#define AOV 25\n#define NSPHERE 1\nAMBIENT = {.1, .1, .1};\n"
    "SPHERE = { 0, 6, 0,  1, 1, 1,  1,  .5, .5, 0, 0, 1.5 };\n";

std::string replace(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  REQUIRE(at != std::string::npos);
  return text.replace(at, from.size(), to);
}

const std::string k_good_json = R"({
  "camera": { "eye": [0, 0, 5], "look_at": [0, 0, 0], "up": [0, 1, 0], "fov": 40, "width": 8, "height": 6 },
  "materials": { "red": { "colour": [1, 0, 0], "kd": 1 } },
  "objects": [ { "sphere": { "centre": [0, 0, 0], "radius": 1 }, "material": "red" },
               { "plane": { "normal": [0, 1, 0], "distance": -1 }, "material": "red" } ]
})";

}  // namespace

TEST_CASE("a good contest header reads, with comments and any white space", "[ch06]") {
  const ContestScene s =
      parse_contest_scene("/* a comment */\n" + replace(k_good_header, "#define AOV 25",
                                                        "#  define   AOV\t25 // degrees"),
                          "ok.h");
  CHECK(s.depth == 3);
  CHECK(s.size == 8);
  CHECK(s.aov == 25);
  REQUIRE(s.spheres.size() == 1);
  CHECK(s.spheres[0].ir == 1.5);
}

TEST_CASE("a malformed contest header is refused with its line and what was expected", "[ch06]") {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"", "bad.h:1: DEPTH is missing"},
      {replace(k_good_header, "#define SIZE 8", "#define SIZE 0"),
       "bad.h:2: SIZE is 0; expected a whole number of pixels from 1 to 8192"},
      {replace(k_good_header, "#define SIZE 8", "#define SIZE 1000000"),
       "bad.h:2: SIZE is 1000000"},
      {replace(k_good_header, "#define SIZE 8", "#define SIZE 8.5"), "bad.h:2: SIZE is 8.5"},
      {replace(k_good_header, "#define DEPTH 3", "#define DEPTH 99"), "bad.h:1: DEPTH is 99"},
      {replace(k_good_header, "#define AOV 25", "#define AOV 180"),
       "bad.h:3: AOV is 180; expected degrees in (0, 180)"},
      {replace(k_good_header, "#define NSPHERE 1", "#define NSPHERE 2"),
       "bad.h:6: SPHERE lists 1 spheres but NSPHERE is 2"},
      {replace(k_good_header, "1,  .5, .5", "-1,  .5, .5"),
       "bad.h:6: sphere 1 has radius -1; expected a radius > 0"},
      {replace(k_good_header, "0, 0, 1.5 }", "0, 0, 0 }"),
       "bad.h:6: sphere 1 has index of refraction 0"},
      {replace(k_good_header, "0, 0, 1.5 }", "0, 0, 1e-300 }"),
       "bad.h:6: sphere 1 has index of refraction 1e-300; expected a value from 0.001 to 1000"},
      // Numbers that would overflow a square (coordinates) or the ray tree's sum (weights).
      {replace(k_good_header, "0, 6, 0,", "0, 6e200, 0,"),
       "bad.h:6: sphere 1 has centre coordinate 6e+200; expected values within +-1e+150"},
      {replace(k_good_header, "1,  .5, .5", "1e300,  .5, .5"),
       "bad.h:6: sphere 1 has radius 1e+300; expected values within +-1e+150"},
      {replace(k_good_header, "1, 1, 1,", "1, -1e7, 1,"),
       "bad.h:6: sphere 1 has colour value -1e+07; expected a value from 0 to 1e+06"},
      {replace(k_good_header, "1, 1, 1,", "1, -0.5, 1,"),
       "bad.h:6: sphere 1 has colour value -0.5; expected a value from 0 to 1e+06"},
      {replace(k_good_header, "1,  .5, .5", "1,  .5, 1e300"),
       "bad.h:6: sphere 1 has ks 1e+300; expected a value from 0 to 1e+06"},
      {replace(k_good_header, ".1, .1, .1", ".1, 1e308, .1"),
       "bad.h:5: AMBIENT has 1e+308; expected values from 0 to 1e+06"},
      {replace(k_good_header, ".1, .1, .1", ".1, -.1, .1"),
       "bad.h:5: AMBIENT has -0.1; expected values from 0 to 1e+06"},
      {replace(k_good_header, "0, 0, 1.5 }", "0, 1.5 }"),
       "bad.h:6: SPHERE has 11 numbers, not a multiple of 12"},
      {replace(k_good_header, ".1, .1, .1", ".1, .1"),
       "bad.h:5: AMBIENT has 2 numbers; expected 3"},
      {replace(k_good_header, ".1, .1, .1", ".1, nan, .1"),
       "bad.h:5: expected a number or '}' in AMBIENT, found 'nan'"},
      {replace(k_good_header, ".1, .1, .1", ".1, 1e999, .1"), "bad.h:5: '1e999' is out of range"},
      {replace(k_good_header, ".1, .1, .1", ".1, 0x10, .1"), "bad.h:5: '0x10' is not a number"},
      {replace(k_good_header, "AMBIENT = {", "AMBIENT {"),
       "bad.h:5: expected '=' in AMBIENT, found '{'"},
      {replace(k_good_header, "1.5 };", "1.5 }"),
       "bad.h:7: expected ';' in SPHERE, found the end of the file"},
      {replace(k_good_header, "#define AOV", "#define AOB"),
       "bad.h:3: unknown #define AOB; expected DEPTH, SIZE, AOV or NSPHERE"},
      {k_good_header + "#define SIZE 9\n", "bad.h:7: SIZE is given twice"},
      {k_good_header + "/* not closed", "bad.h:7: comment is not closed"},
      {k_good_header + "int main() {}", "bad.h:7: unexpected 'int'"},
      // Input quoted in a message is cut and shown without control characters.
      {k_good_header + "\x1b[31m", "bad.h:7: unexpected '?'; expected #define"},
      {replace(k_good_header, "#define DEPTH 3", "#define DEPTH " + std::string(100000, 'x')),
       "bad.h:1: expected a number after '#define DEPTH', found '" + std::string(50, 'x') + "..." +
           std::string(30, 'x') + "'"},
      {std::string("\x7f\x45\x4c\x46\x02\x01\x01\0\0\0", 10), "bad.h: contains NUL bytes"},
  };
  for (const auto& [text, expected] : cases) {
    const std::string message = contest_error(text);
    INFO("header:\n" << text << "\nmessage: " << message);
    CHECK(message.rfind(expected, 0) == 0);
    CHECK(message.find('\n') == std::string::npos);
  }
}

TEST_CASE("a good JSON scene reads, with its camera, materials and objects", "[ch06]") {
  const Scene s = parse_json_scene(k_good_json, "ok.json");
  CHECK(s.count<Sphere>() == 1);
  CHECK(s.count<Plane>() == 1);
  CHECK(s.camera.width == 8);
  CHECK(s.depth == 3);
}

TEST_CASE("a bad JSON scene is refused with the file, where in it, and what was expected",
          "[ch06]") {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"", "bad.json:1:1: not valid JSON"},
      {"{ \"camera\": ", "bad.json:1:13: not valid JSON"},
      {replace(k_good_json, "\"radius\": 1", "\"radius\": NaN"), "bad.json:4:"},
      {replace(k_good_json, "\"radius\": 1", "\"radius\": -1"),
       "bad.json: objects[0].sphere.radius: -1 is out of range; expected a radius > 0"},
      {replace(k_good_json, "\"radius\": 1", "\"radius\": \"big\""),
       "bad.json: objects[0].sphere.radius: expected a number, found a string"},
      {replace(k_good_json, "\"radius\": 1", "\"radius\": 1, \"radius\": 2"),
       "bad.json: the key 'radius' appears twice"},
      {replace(k_good_json, "\"radius\": 1", "\"radius\": 1, \"raduis\": 2"),
       "bad.json: objects[0].sphere: unknown key 'raduis'; expected centre or radius"},
      // The other spelling of a key is named with the project's: centre and colour.
      {replace(k_good_json, "\"centre\"", "\"center\""),
       "bad.json: objects[0].sphere: 'center' is spelled 'centre' here; expected 'centre'"},
      {replace(k_good_json, "\"colour\"", "\"color\""),
       "bad.json: materials.red: 'color' is spelled 'colour' here; expected 'colour'"},
      {replace(k_good_json, "\"radius\": 1", "\"radius\": 1, \"color\": [1, 1, 1]"),
       "bad.json: objects[0].sphere: unknown key 'color'; this project spells it 'colour'; "
       "expected centre or radius"},
      {replace(k_good_json, "\"normal\": [0, 1, 0]", "\"normal\": [0, 0, 0]"),
       "bad.json: objects[1].plane.normal: has length 0"},
      {replace(k_good_json, "\"normal\": [0, 1, 0]", "\"normal\": [0, 1]"),
       "bad.json: objects[1].plane.normal: expected three numbers"},
      {replace(k_good_json, "\"look_at\": [0, 0, 0]", "\"look_at\": [0, 0, 5]"),
       "bad.json: scene.camera: eye and look_at are both"},
      {replace(k_good_json, "\"fov\": 40", "\"fov\": 0"),
       "bad.json: scene.camera.fov: 0 degrees is out of range; expected degrees in (0, 180)"},
      // Beyond int's range: the message prints the number as read, never cast to int (undefined
      // beyond 2^31).
      {replace(k_good_json, "\"fov\": 40", "\"fov\": 4.22222e86"),
       "bad.json: scene.camera.fov: 4.22222e+86 degrees is out of range; expected degrees in (0, "
       "180)"},
      {replace(k_good_json, "\"fov\": 40", "\"fov\": -1e300"),
       "bad.json: scene.camera.fov: -1e+300 degrees is out of range"},
      {replace(k_good_json, "\"fov\": 40", "\"fov\": 180"),
       "bad.json: scene.camera.fov: 180 degrees is out of range"},
      {replace(k_good_json, "\"width\": 8", "\"width\": 1000000"),
       "bad.json: scene.camera.width: 1000000 is out of range"},
      {replace(k_good_json, "\"material\": \"red\" },", "\"material\": \"blue\" },"),
       "bad.json: objects[0].material: 'blue' is not one of the materials"},
      {replace(k_good_json, "\"kd\": 1", "\"kd\": -1"),
       "bad.json: materials.red.kd: -1 is out of range"},
      {replace(k_good_json, "\"kd\": 1", "\"kd\": 1e300"),
       "bad.json: materials.red.kd: 1e+300 is out of range; expected a number from 0 to 1e+06"},
      {replace(k_good_json, "[1, 0, 0]", "[1, 0, 1e7]"),
       "bad.json: materials.red.colour: 1e+07 is out of range; expected three numbers from 0 to "
       "1e+06"},
      {replace(k_good_json, "\"objects\"", "\"ambient\": [0.1, -0.1, 0], \"objects\""),
       "bad.json: scene.ambient: -0.1 is out of range; expected three numbers from 0 to 1e+06"},
      {replace(k_good_json, "\"kd\": 1", "\"kd\": 1, \"ir\": 1e-9"),
       "bad.json: materials.red.ir: 1e-09 is out of range; expected a number from 0.001 to 1000"},
      {replace(k_good_json, "\"objects\"", "\"object\""), "bad.json: scene: 'objects' is missing"},
      {"[1, 2, 3]", "bad.json: scene: expected an object {...}, found an array"},
      {replace(k_good_json, "\"radius\": 1", "\"radius\": 1, \"ra\\ndius\": 2"),
       "bad.json: objects[0].sphere: unknown key 'ra?dius'; expected"},
      {replace(k_good_json, "\"material\": \"red\" },",
               "\"material\": \"" + std::string(1000, 'r') + "\" },"),
       "bad.json: objects[0].material: '" + std::string(50, 'r') + "..." + std::string(30, 'r') +
           "' is not one of the materials"},
      {replace(k_good_json, "{ \"sphere\":",
               "{ \"plane\": { \"normal\": [0, 1, 0], \"distance\": 0 }, \"sphere\":"),
       "bad.json: objects[0]: expected exactly one of"},
  };
  for (const auto& [text, expected] : cases) {
    const std::string message = json_error(text);
    INFO("scene:\n" << text << "\nmessage: " << message);
    CHECK(message.rfind(expected, 0) == 0);
    CHECK(message.find('\n') == std::string::npos);
  }
}

TEST_CASE("a scene file that cannot be read says so", "[ch06]") {
  CHECK_THROWS_AS(read_scene("/nonexistent/scene.json"), io_error);
  CHECK_THROWS_AS(read_scene("/nonexistent/scene.h"), io_error);
}

TEST_CASE("more bad numbers and counts in a header: NaN, infinity, huge counts, the pixel budget",
          "[ch06]") {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {replace(k_good_header, "#define SIZE 8", "#define SIZE 8193"),
       "bad.h:2: SIZE is 8193; expected a whole number of pixels from 1 to 8192"},
      {replace(k_good_header, "#define NSPHERE 1", "#define NSPHERE 100001"),
       "bad.h:4: NSPHERE is 100001; expected a whole number of spheres from 0 to 100000"},
      {replace(k_good_header, "#define NSPHERE 1", "#define NSPHERE 1e300"),
       "bad.h:4: NSPHERE is 1e300"},
      {replace(k_good_header, "#define AOV 25", "#define AOV inf"),
       "bad.h:3: expected a number after '#define AOV', found 'inf'"},
      {replace(k_good_header, "1,  .5, .5", "-inf,  .5, .5"), "bad.h:6: '-inf' is not a number"},
      {replace(k_good_header, "1,  .5, .5", "1e-400,  .5, .5"),
       "bad.h:6: '1e-400' is out of range"},
      {replace(k_good_header, "#define DEPTH 3", "#define DEPTH 3\n#define DEPTH 3"),
       "bad.h:2: DEPTH is given twice"},
      {k_good_header + "AMBIENT = {.1, .1, .1};\n", "bad.h:7: AMBIENT is given twice"},
  };
  for (const auto& [text, expected] : cases) {
    const std::string message = contest_error(text);
    INFO("header:\n" << text << "\nmessage: " << message);
    CHECK(message.rfind(expected, 0) == 0);
    CHECK(message.find('\n') == std::string::npos);
  }
}

TEST_CASE(
    "more bad numbers and counts in a JSON scene: overflow, infinity, huge coordinates and meshes",
    "[ch06]") {
  const std::string icosphere7 =
      R"({ "mesh": { "icosphere": { "subdivisions": 7, "centre": [0, 0, 0], "radius": 1 } }, "material": "red" })";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {replace(k_good_json, "\"radius\": 1", "\"radius\": 1e999"),
       "bad.json: not valid JSON (number overflow parsing '1e999'); expected finite numbers"},
      {replace(k_good_json, "\"radius\": 1", "\"radius\": Infinity"),
       "bad.json:4:61: not valid JSON (syntax error while parsing value - invalid literal; last "
       "read: '\"radius\": I')"},
      {replace(k_good_json, "\"centre\": [0, 0, 0]", "\"centre\": [0, 1e200, 0]"),
       "bad.json: objects[0].sphere.centre: 1e+200 is out of range; expected numbers within "
       "+-1e+150"},
      {replace(k_good_json, "\"distance\": -1", "\"distance\": -1e300"),
       "bad.json: objects[1].plane.distance: -1e+300 is out of range"},
      {replace(k_good_json, "\"width\": 8, \"height\": 6", "\"width\": 16384, \"height\": 16384"),
       "bad.json: scene.camera: image size 16384 x 16384 has more than 67108864 pixels"},
      {replace(k_good_json, "\"normal\": [0, 1, 0]", "\"normal\": [0, 1e-200, 0]"),
       "bad.json: objects[1].plane.normal: is too short (largest component 1e-200); expected a "
       "normal vector at least 1e-150 long"},
      {replace(k_good_json, "\"width\": 8", "\"width\": 8.5"),
       "bad.json: scene.camera.width: 8.5 is not a whole number; expected one from 1 to 16384"},
      {replace(k_good_json, "\"width\": 8", "\"width\": 99999999999999999999"),
       "bad.json: scene.camera.width: 1e+20 is out of range; expected 1 to 16384"},
      // Beyond long long: shown as written, not wrapped around to -1.
      {replace(k_good_json, "\"width\": 8", "\"width\": 18446744073709551615"),
       "bad.json: scene.camera.width: 18446744073709551615 is out of range; expected 1 to 16384"},
      {replace(k_good_json, "\"width\": 8", "\"width\": 9223372036854775808"),
       "bad.json: scene.camera.width: 9223372036854775808 is out of range; expected 1 to 16384"},
      {replace(k_good_json, "\"width\": 8", "\"width\": -9223372036854775808"),
       "bad.json: scene.camera.width: -9223372036854775808 is out of range; expected 1 to 16384"},
      {replace(k_good_json, "\"width\": 8", "\"width\": \"8\""),
       "bad.json: scene.camera.width: expected a whole number, found a string"},
      {replace(k_good_json, "\"objects\": [ {",
               "\"objects\": [ " + icosphere7 + ", " + icosphere7 + ", " + icosphere7 + ", " +
                   icosphere7 + ", {"),
       "bad.json: objects[3].mesh.icosphere: the scene would have 1310720 triangles; expected at "
       "most 1048576"},
      {replace(k_good_json, "\"materials\"", "\"depth\": 3, \"depth\": 4, \"materials\""),
       "bad.json: the key 'depth' appears twice in one object"},
  };
  for (const auto& [text, expected] : cases) {
    const std::string message = json_error(text);
    INFO("scene:\n" << text << "\nmessage: " << message);
    CHECK(message.rfind(expected, 0) == 0);
    CHECK(message.find('\n') == std::string::npos);
  }
}

TEST_CASE("every truncation of a good scene is refused with one line, never anything else",
          "[ch06]") {
  // A file cut off anywhere (an interrupted copy, a full disk) must not crash the parser nor
  // throw anything but the one-line invalid_input.
  // Up to the last ';' of the header and the last '}' of the scene, every prefix is incomplete.
  for (std::size_t n = 0; n <= k_good_header.rfind(';'); ++n) {
    const std::string message = contest_error(k_good_header.substr(0, n));
    INFO("header cut after " << n << " bytes: " << message);
    CHECK(message.rfind("bad.h", 0) == 0);
    CHECK(message.find('\n') == std::string::npos);
  }
  for (std::size_t n = 0; n <= k_good_json.rfind('}'); ++n) {
    const std::string message = json_error(k_good_json.substr(0, n));
    INFO("scene cut after " << n << " bytes: " << message);
    CHECK(message.rfind("bad.json", 0) == 0);
    CHECK(message.find('\n') == std::string::npos);
  }
}

TEST_CASE("a scene file that is missing, a folder, a device or too long says which", "[ch06]") {
  const auto io_message = [](const auto& read) -> std::string {
    try {
      read();
    } catch (const io_error& e) {
      return e.what();
    }
    return "(no error)";
  };
  CHECK(io_message([] { read_scene("/nonexistent/scene.json"); }) ==
        "/nonexistent/scene.json: cannot open the scene file (No such file or directory)");
  CHECK(io_message([] { read_scene(RT_CH06_SCENE_DIR); }) ==
        std::string(RT_CH06_SCENE_DIR) + ": is a folder; expected the scene file");
  CHECK(io_message([] { read_scene("/dev/zero"); }) ==
        "/dev/zero: is not a regular file; expected the scene file");
  const std::string test1 = std::string(RT_CH06_SCENE_DIR) + "/contest/test1.h";
  const std::size_t size = std::filesystem::file_size(test1);
  CHECK(read_file(test1, "scene file", size).size() == size);  // exactly the limit is allowed
  CHECK(io_message([&] { read_file(test1, "scene file", size - 1); }) ==
        test1 + ": holds more than " + std::to_string(size - 1) +
            " bytes; expected the scene file to be smaller");
}

TEST_CASE("a picture with a value that is not finite is never printed", "[ch06]") {
  ContestPicture picture{2, std::vector<vec3>(4, vec3(5))};
  CHECK(to_ascii_picture(picture) == "2 2\n5 5 5\n5 5 5\n5 5 5\n5 5 5\n");
  picture.values[3].y = std::numeric_limits<real>::quiet_NaN();
  CHECK_THROWS_WITH(to_ascii_picture(picture),
                    "pixel (1, 1) is not a finite colour; refusing to print a broken picture");
  picture.values[3].y = k_infinity;
  CHECK_THROWS_AS(to_ascii_picture(picture), invalid_input);
}

TEST_CASE("the ASCII picture prints each value as printf's %.0f does, to the byte", "[ch06]") {
  // Ties round to even, the sign of a negative that rounds to 0 stays ("-0"), and values
  // beyond 2^53 or huge take the general path; then seeded random values of every size.
  std::vector<double> values = {0.0,        -0.0,         0.5,        1.5,
                                2.5,        -0.5,         -1.5,       0.49999999999999994,
                                254.5,      255.49999999, 255.5,      1e-300,
                                -1e-300,    0x1p52 + 0.5, 0x1p53 - 1, 0x1p53,
                                0x1p53 + 2, -0x1p60,      1e30,       1.7e308};
  Random rng(20261224);
  for (int i = 0; i < 3000; ++i) {
    const double magnitude = std::ldexp(1.0, int(rng.uniform(-20, 70)));
    values.push_back(rng.uniform(-1, 1) * magnitude);
  }
  while (values.size() % 3) values.push_back(1);
  ContestPicture picture{1, {}};
  std::string expected;
  for (std::size_t i = 0; i < values.size(); i += 3) {
    picture.values.emplace_back(values[i], values[i + 1], values[i + 2]);
    char line[1024];
    std::snprintf(line, sizeof line, "%.0f %.0f %.0f\n", values[i], values[i + 1], values[i + 2]);
    expected += line;
  }
  const std::string text = to_ascii_picture(picture);
  CHECK(text.substr(text.find('\n') + 1) == expected);
}

TEST_CASE("the largest values a header may give still print in full and read back",
          "[exercise][ch06]") {
  // Every weight at k_max_weight, depth 20: the values are huge, finite, and printed whole.
  std::string header =
      "#define DEPTH 20\n#define SIZE 4\n#define AOV 60\n#define NSPHERE 2\nAMBIENT = {1e6, 1e6, "
      "1e6};\n"
      "SPHERE = { 0, 6, 0,  1e6, 1e6, 1e6,  1,  1e6, 1e6, 1e6, 1e6, 1.5,\n"
      "           0, -6, 0,  1e6, 1e6, 1e6,  2,  1e6, 1e6, 1e6, 1e6, 1000 };\n";
  const ContestScene scene = parse_contest_scene(header, "big.h");
  RayCounts counts;
  const std::string text = to_ascii_picture(render_minimal(scene, counts));
  const AsciiPicture read = parse_ascii_picture(text, "big.ap");
  double largest = 0;
  for (double v : read.values) {
    CHECK(std::isfinite(v));
    largest = std::max(largest, v);
  }
  constexpr double k_beyond_long = 1e30;  // far beyond a long (9.2e18), and still read back
  CHECK(largest > k_beyond_long);
}

TEST_CASE("a whole number may be written as 8.0 or 8e0 in a JSON scene, as in a contest header",
          "[ch06]") {
  CHECK(parse_json_scene(replace(k_good_json, "\"width\": 8", "\"width\": 8.0"), "ok.json")
            .camera.width == 8);
  CHECK(parse_json_scene(replace(k_good_json, "\"width\": 8", "\"width\": 8e0"), "ok.json")
            .camera.width == 8);
}

TEST_CASE("a scene of 20,000 materials and objects reads, each object with its own material",
          "[ch06]") {
  // Large enough that a quadratic reader shows (nlohmann's parse callback rescanning the parent
  // at every object's end, or materials searched by name: seconds here). Only the result is
  // asserted: a test never asserts time.
  constexpr int k_count = 20000;
  std::string materials, objects;
  for (int i = 0; i < k_count; ++i) {
    const std::string name = "m" + std::to_string(i);
    materials += (i ? ", \"" : "\"") + name +
                 "\": { \"colour\": [1, 1, 1], \"kd\": " + std::to_string(i) + " }";
    objects += std::string(i ? ", " : "") + "{ \"sphere\": { \"centre\": [" + std::to_string(i) +
               ", 0, -10], \"radius\": 0.5 }, \"material\": \"" + name + "\" }";
  }
  const Scene s =
      parse_json_scene(replace(replace(k_good_json, R"("red": { "colour": [1, 0, 0], "kd": 1 })",
                                       materials + R"(, "red": { "colour": [1, 0, 0], "kd": 1 })"),
                               R"("objects": [ )", R"("objects": [ )" + objects + ", "),
                       "many.json");
  REQUIRE(s.materials.size() == std::size_t(k_count) + 1);
  REQUIRE(s.count<Sphere>() == std::size_t(k_count) + 1);  // and, last, the good scene's own sphere
  for (int i = 0; i < k_count; i += 997)
    CHECK(s.materials[s.objects[std::size_t(i)].material].kd == i);
  // A duplicate deep inside is still found.
  CHECK_THROWS_WITH(
      parse_json_scene(replace(k_good_json, "\"radius\": 1", "\"radius\": 1, \"radius\": 2"),
                       "dup.json"),
      "dup.json: the key 'radius' appears twice in one object; expected it once");
}
