#include "rt/camera.h"
#include "rt/error.h"
#include "support/rt_test.h"

using namespace rt;

namespace {
std::string rejection(const CameraSpec& spec) {
  try {
    validate(spec);
  } catch (const invalid_input& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST_CASE("a sensible camera description is valid", "[common]") {
  CHECK_NOTHROW(validate(CameraSpec{}));
  CameraSpec spec;
  spec.up = {0, 1, -0.9};  // not perpendicular to the view: that is allowed
  CHECK_NOTHROW(validate(spec));
}

TEST_CASE("each invalid camera field gets a one-line message naming it", "[common]") {
  CameraSpec s;
  s.look_at = s.eye;
  CHECK(rejection(s).find("eye and look_at") != std::string::npos);
  s = {};
  s.up = {0, 0, 2};
  CHECK(rejection(s).find("parallel") != std::string::npos);
  s.up = {0, 0, 0};
  CHECK(rejection(s).find("non-zero") != std::string::npos);
  s = {};
  s.vertical_fov_degrees = 180;
  CHECK(rejection(s).find("(0, 180)") != std::string::npos);
  s = {};
  s.width = 0;
  CHECK(rejection(s).find("image size 0 x 480") != std::string::npos);
  s = {};
  s.width = s.height = k_max_image_side;
  CHECK(rejection(s).find("pixels") != std::string::npos);
  s = {};
  s.eye.y = std::nan("");
  CHECK(rejection(s).find("camera: eye") != std::string::npos);
  for (const std::string& message : {rejection(s)}) CHECK(message.find('\n') == std::string::npos);
}

TEST_CASE(
    "a camera whose view or up vector is too short to normalize says so, not that the points are "
    "equal",
    "[common]") {
  CameraSpec s;
  s.look_at = s.eye + vec3(0, 0, -1e-300);  // different points, but the distance squared underflows
  CHECK(rejection(s).find("are too close; expected them at least 1e-150 apart") !=
        std::string::npos);
  CHECK(rejection(s).find("are both") == std::string::npos);
  s = {};
  s.up = {0, 1e-300, 0};
  CHECK(rejection(s).find("is too short or too long; expected a length from 1e-150") !=
        std::string::npos);
  s = {};
  s.look_at = s.eye + vec3(0, 0, -1e-140);  // tiny but fine
  CHECK_NOTHROW(validate(s));
}
