#include "rt/image.h"

#include <sys/stat.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include "rt/error.h"
#include "rt/file.h"
#include "support/rt_test.h"

using namespace rt;
namespace fs = std::filesystem;

namespace {
fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / "rt_image_test";
  fs::create_directories(dir);
  return dir / name;
}
}  // namespace

TEST_CASE("a PNG written and read back keeps every pixel within one 8-bit step", "[common]") {
  Image image(7, 5);
  for (int y = 0; y < 5; ++y)
    for (int x = 0; x < 7; ++x) image.at(x, y) = colour(x / 6.0f, y / 4.0f, 0.25f);
  for (PngEncoding encoding : {PngEncoding::srgb, PngEncoding::linear}) {
    const std::string path = scratch("roundtrip.png").string();
    write_png(path, image, encoding);
    const Image back = read_png(path, encoding);
    REQUIRE(back.width() == 7);
    REQUIRE(back.height() == 5);
    const ImageDifference d = compare(image, back);
    // Linear: half a step of 1/255. sRGB stores dark values finer and bright ones coarser;
    // one 8-bit step at the top of the curve is about 1/255 / 0.42 in linear terms.
    CHECK(d.max_abs <= (encoding == PngEncoding::linear ? 0.5 / 255 : 1.2 / 255) + 1e-6);
    CHECK(back.at(6, 0).r == 1.0f);  // the ends of the range survive exactly
    CHECK(back.at(0, 0).r == 0.0f);
  }
}

TEST_CASE("the sRGB curve is inverted by its decode", "[common]") {
  for (float v = 0; v <= 1.0f; v += 1.0f / 64)
    CHECK(std::abs(srgb_decode(srgb_encode(v)) - v) < 1e-5f);
  CHECK(srgb_encode(0.5f) > 0.5f);  // mid-grey light is encoded brighter
}

TEST_CASE("a picture with a NaN pixel is refused, and no file appears", "[common]") {
  Image image(4, 4, colour(0.5f));
  image.at(2, 3).g = std::nanf("");
  const fs::path path = scratch("nan.png");
  fs::remove(path);
  try {
    write_png(path.string(), image);
    FAIL("a NaN picture was written");
  } catch (const invalid_input& e) {
    CHECK(std::string(e.what()).find("pixel (2, 3)") != std::string::npos);
  }
  CHECK_FALSE(fs::exists(path));
}

TEST_CASE("writing leaves no temporary file behind and replaces an old picture whole", "[common]") {
  const fs::path dir = scratch("atomic");
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path path = dir / "picture.png";
  write_png(path.string(), Image(3, 3, colour(1, 0, 0)));
  write_png(path.string(), Image(5, 2, colour(0, 1, 0)));
  int files = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    ++files;
    CHECK(entry.path().filename() == "picture.png");
  }
  CHECK(files == 1);
  CHECK(read_png(path.string()).width() == 5);
}

TEST_CASE("a picture that cannot be written or read gets an error naming the file", "[common]") {
  CHECK_THROWS_AS(write_png("/nonexistent-folder/x.png", Image(2, 2)), io_error);
  CHECK_THROWS_AS(read_png("/nonexistent-folder/x.png"), io_error);
  const fs::path garbage = scratch("garbage.png");
  { std::ofstream(garbage) << "this is not a png"; }
  CHECK_THROWS_AS(read_png(garbage.string()), io_error);
  CHECK_THROWS_AS(prepare_output_path("/proc/forbidden", "x.png"), io_error);
}

TEST_CASE("a file that is not a whole PNG is refused, whatever stb would make of it", "[common]") {
  const fs::path good = scratch("whole.png"), bad = scratch("damaged.png");
  write_png(good.string(), Image(3, 2, colour(0.25f)));
  const std::string bytes = read_file(good.string());
  const auto refused_with = [&](const std::string& damaged, const std::string& why) {
    write_file(bad.string(), damaged);
    CHECK_THROWS_WITH(read_png(bad.string()), bad.string() + ": is not a whole PNG file (" + why +
                                                  "); expected a PNG file, whole");
  };
  refused_with("P6\n3 2\n255\n" + std::string(18, '\x40'),
               "it does not start with the PNG signature");  // a PPM
  refused_with(bytes.substr(0, bytes.size() - 12),
               "it ends inside chunk 3 (truncated)");  // IHDR, IDAT, and no IEND
  refused_with(bytes.substr(0, 20), "it ends inside chunk 1 (truncated)");
  std::string flipped = bytes;
  flipped[20] = char(flipped[20] ^ 1);  // a bit of the IHDR's data
  refused_with(flipped, "chunk 1 (IHDR) has a wrong checksum (damaged)");
  CHECK(read_png(good.string()).width() == 3);
}

TEST_CASE("image comparison measures max difference, RMSE, PSNR and differing values", "[common]") {
  Image a(10, 10, colour(0.5f));
  Image b = a;
  ImageDifference same = compare(a, b);
  CHECK(same.max_abs == 0);
  CHECK(same.differing_values == 0);
  CHECK(std::isinf(same.psnr));
  b.at(3, 4).r = 0.6f;  // one of 300 values off by 0.1
  const ImageDifference d = compare(a, b);
  CHECK(std::abs(d.max_abs - 0.1) < 1e-6);
  CHECK(d.differing_values == 1);
  CHECK(d.total_values == 300);
  CHECK(std::abs(d.rmse - std::sqrt(0.01 / 300)) < 1e-7);
  CHECK(std::abs(d.psnr - 10 * std::log10(300 / 0.01)) < 1e-3);
  const Image diff = difference_image(a, b, 10);
  CHECK(std::abs(diff.at(3, 4).r - 1.0f) < 1e-5f);
  CHECK(diff.at(0, 0).r == 0);
  CHECK_THROWS_AS(compare(a, Image(10, 9)), invalid_input);
}

TEST_CASE("an image size the course cannot sensibly allocate is refused before allocating",
          "[common]") {
  CHECK_THROWS_AS(Image(1'000'000, 1'000'000), invalid_input);
  CHECK_THROWS_AS(Image(0, 10), invalid_input);
  CHECK_THROWS_AS(Image(-5, 10), invalid_input);
}

TEST_CASE("a PNG whose header claims a huge size is refused before its pixels are decoded",
          "[common]") {
  // The signature, an IHDR chunk of 16385 x 16000 RGB pixels and IEND, each with its CRC (from
  // Python's zlib.crc32), and no pixel data. stb refuses more than 2^30 bytes itself, but this
  // is 786 MB it would decode, over the budget of camera.h: the size is read first and refused.
  const unsigned char header[] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n', 0,    0, 0,    13,
                                  'I',  'H', 'D', 'R', 0,    0,    0x40, 0x01, 0,    0, 0x3e, 0x80,
                                  8,    2,   0,   0,   0,    0x6b, 0x8f, 0x53, 0x43, 0, 0,    0,
                                  0,    'I', 'E', 'N', 'D',  0xae, 0x42, 0x60, 0x82};
  const fs::path path = scratch("huge_header.png");
  {
    std::ofstream out(path, std::ios::binary);
    out.write(reinterpret_cast<const char*>(header), sizeof header);
  }
  CHECK_THROWS_WITH(
      read_png(path.string()),
      path.string() + ": picture: image size 16385 x 16000; expected each side in 1..16384");
}

TEST_CASE("an output path that names a folder is refused before anything is rendered", "[common]") {
  const fs::path dir = scratch("folder_target");
  fs::create_directories(dir);
  CHECK_THROWS_WITH(prepare_output_path(dir.string()),
                    dir.string() + ": is a folder; expected a file name such as picture.png");
  CHECK_THROWS_WITH(prepare_output_path(dir.string() + "/"),
                    dir.string() + "/: names a folder; expected a file name such as picture.png");
  CHECK_THROWS_AS(read_png(dir.string()), io_error);
}

TEST_CASE("an output path that is a device is refused, and the device stays one", "[common]") {
  // As root, renaming a finished picture over /dev/null would replace the device.
  CHECK_THROWS_WITH(prepare_output_path("/dev/null"),
                    "/dev/null: is not a regular file; expected a file name such as picture.png");
  CHECK_THROWS_WITH(write_file("/dev/null", "x"),
                    "/dev/null: is not a regular file; expected a file name such as picture.png");
  CHECK(fs::is_character_file("/dev/null"));
  const fs::path fifo = scratch("a_fifo");
  fs::remove(fifo);
  REQUIRE(std::system(("mkfifo " + fifo.string()).c_str()) == 0);
  CHECK_THROWS_WITH(
      prepare_output_path(fifo.string()),
      fifo.string() + ": is not a regular file; expected a file name such as picture.png");
  CHECK(fs::is_fifo(fifo));
  fs::remove(fifo);
}

TEST_CASE("writing through a link replaces the file it leads to, not the link", "[common]") {
  const fs::path dir = scratch("links");
  fs::remove_all(dir);
  fs::create_directories(dir / "real");
  const fs::path link = dir / "picture.png", other_link = dir / "second.png";
  fs::create_symlink("real/picture.png", link);  // relative, and dangling until written
  write_file(prepare_output_path(link.string()), "first");
  CHECK(fs::is_symlink(link));
  CHECK(read_file((dir / "real" / "picture.png").string()) == "first");
  fs::create_symlink(link, other_link);  // a chain of two
  write_file(other_link.string(), "second");
  CHECK(fs::is_symlink(link));
  CHECK(fs::is_symlink(other_link));
  CHECK(read_file((dir / "real" / "picture.png").string()) == "second");
  fs::create_symlink("nowhere/picture.png",
                     dir / "lost.png");  // a link into a folder that is not there
  CHECK_THROWS_WITH(prepare_output_path((dir / "lost.png").string()),
                    (dir / "nowhere").string() + ": output folder is missing");
  fs::create_symlink("loop_b", dir / "loop_a");
  fs::create_symlink("loop_a", dir / "loop_b");
  CHECK_THROWS_AS(write_file((dir / "loop_a").string(), "x"), io_error);
}

namespace {
std::set<std::string> names_in(const fs::path& dir) {
  std::set<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir))
    names.insert(entry.path().filename().string());
  return names;
}
}  // namespace

TEST_CASE("probing an output folder touches no file in it, whatever their names, links included",
          "[common]") {
  const fs::path dir = scratch("probe");
  fs::remove_all(dir);
  fs::create_directories(dir);
  // The names an earlier probe used, one a link to a file that must keep its bytes.
  write_file((dir / ".write_test_out.png").string(), "precious");
  write_file((dir / "victim.txt").string(), "precious too");
  fs::create_symlink("victim.txt", dir / ".write_test_x.png");
  const std::set<std::string> before = names_in(dir);
  CHECK(prepare_output_path(dir.string(), "out.png") == (dir / "out.png").string());
  CHECK(prepare_output_path(dir.string(), "x.png") == (dir / "x.png").string());
  CHECK(names_in(dir) == before);
  CHECK(read_file((dir / ".write_test_out.png").string()) == "precious");
  CHECK(read_file((dir / "victim.txt").string()) == "precious too");
}

TEST_CASE("a file name of 255 bytes is written; one longer is refused before anything is done",
          "[common]") {
  const fs::path dir = scratch("long_names");
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string longest = std::string(k_max_file_name - 4, 'x') + ".png";
  write_file(prepare_output_path(dir.string(), longest),
             "fits");  // its scratch file's name is short
  CHECK(read_file((dir / longest).string()) == "fits");
  CHECK_THROWS_WITH(
      prepare_output_path(dir.string(), "y" + longest),
      (dir / ("y" + longest)).string() + ": the file name is 256 bytes long; expected at most 255");
  CHECK(names_in(dir) == std::set<std::string>{longest});
}

TEST_CASE("a replaced file keeps its permissions; a new one gets the usual ones", "[common]") {
  const fs::path dir = scratch("modes");
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path secret = dir / "private.png", fresh = dir / "new.png";
  write_file(secret.string(), "old");
  fs::permissions(secret, fs::perms::owner_read | fs::perms::owner_write);
  write_file(secret.string(), "new");
  CHECK(read_file(secret.string()) == "new");
  CHECK(fs::status(secret).permissions() == (fs::perms::owner_read | fs::perms::owner_write));
  const mode_t old_mask = ::umask(022);
  write_file(fresh.string(), "x");
  ::umask(old_mask);
  CHECK(fs::status(fresh).permissions() == (fs::perms::owner_read | fs::perms::owner_write |
                                            fs::perms::group_read | fs::perms::others_read));
}

TEST_CASE(
    "an output that is also an input, or another output, is refused, however the path is spelt",
    "[common]") {
  const fs::path dir = scratch("distinct");
  fs::remove_all(dir);
  fs::create_directories(dir / "sub");
  const std::string scene = (dir / "scene.h").string();
  write_file(scene, "the scene");
  fs::create_symlink("scene.h", dir / "link.h");
  for (const std::string& same :
       {scene, (dir / "sub" / ".." / "scene.h").string(), (dir / "link.h").string()})
    CHECK_THROWS_WITH(require_distinct_files({{scene, "the scene file"}}, {{same, "--png"}}),
                      same + ": is also the scene file; expected a different file for --png");
  const std::string picture = (dir / "sub" / "p.png").string();  // not written yet
  CHECK_THROWS_WITH(
      require_distinct_files({{scene, "the scene file"}},
                             {{picture, "--png"}, {(dir / "sub/./p.png").string(), "--diff"}}),
      (dir / "sub/./p.png").string() + ": is also --png; expected a different file for --diff");
  CHECK_NOTHROW(
      require_distinct_files({{scene, "the scene file"}}, {{picture, "--png"}, {"", "--diff"}}));
  CHECK(read_file(scene) == "the scene");
}
