#include "rt/cli.h"

#include <new>
#include <sstream>
#include <utility>

#include "rt/error.h"
#include "rt/todo.h"
#include "support/rt_test.h"

using namespace rt;

namespace {
// The message cli.parse throws for args (after the program's name), or "" when it accepts them.
std::string parse_error(CommandLine& cli, std::vector<const char*> args) {
  args.insert(args.begin(), "prog");
  try {
    cli.parse(int(args.size()), args.data());
  } catch (const usage_error& e) {
    return e.what();
  }
  return "";
}

std::string usage_message(std::vector<const char*> args) {
  std::string out = "out";
  int size = 10;
  bool stats = false;
  CommandLine cli("prog", "test");
  cli.option("--out", out, "DIR", "output");
  cli.option("--size", size, "N", "size", 1, 100);
  cli.flag("--stats", stats, "stats");
  return parse_error(cli, std::move(args));
}
}  // namespace

TEST_CASE("options and flags are read from the command line", "[common]") {
  std::string out = "x";
  int size = 1;
  bool stats = false;
  CommandLine cli("prog", "test");
  cli.option("--out", out, "DIR", "output");
  cli.option("--size", size, "N", "size", 1, 100);
  cli.flag("--stats", stats, "stats");
  const char* argv[] = {"prog", "--size", "42", "--stats", "--out", "dir"};
  REQUIRE(cli.parse(6, argv));
  CHECK(size == 42);
  CHECK(stats);
  CHECK(out == "dir");
}

TEST_CASE("a bad command line gets one line naming the option and what it expects", "[common]") {
  CHECK(usage_message({"--bogus"}) == "unknown option '--bogus' (see --help)");
  CHECK(usage_message({"--size"}) == "--size: missing value; expected N");
  CHECK(usage_message({"--size", "0"}) ==
        "--size: '0' is not valid; expected a whole number in 1..100");
  CHECK(usage_message({"--size", "12abc"}).find("not valid") != std::string::npos);
  CHECK(usage_message({"--size", "99999999999999999999"}).find("not valid") != std::string::npos);
  CHECK(usage_message({"stray"}) == "unexpected argument 'stray' (see --help)");
  CHECK(usage_message({"--size", "5", "--stats"}).empty());
}

TEST_CASE("the one positional argument may stand anywhere, and must be there", "[common]") {
  std::string scene, png;
  CommandLine cli("prog", "test");
  cli.positional(scene, "SCENE");
  cli.option("--png", png, "FILE", "output");
  const char* argv[] = {"prog", "--png", "x.png", "scene.h"};
  REQUIRE(cli.parse(4, argv));
  CHECK(scene == "scene.h");
  CHECK(png == "x.png");
  std::string again;
  CommandLine missing("prog", "test");
  missing.positional(again, "SCENE");
  const char* none[] = {"prog"};
  CHECK_THROWS_WITH(missing.parse(1, none), "missing SCENE (see --help)");
  const char* two[] = {"prog", "a.h", "b.h"};
  CHECK_THROWS_WITH(missing.parse(3, two), "unexpected argument 'b.h' (see --help)");
}

TEST_CASE("run_main turns errors into exit codes", "[common]") {
  CHECK(run_main("t", [] { return 0; }) == 0);
  CHECK(run_main("t", []() -> int { throw invalid_input("bad"); }) == k_exit_error);
  CHECK(run_main("t", []() -> int { throw not_implemented("01", "f", "s"); }) ==
        k_exit_not_implemented);
}

namespace {
// The message parse throws for args, with the options of every kind declared.
std::string refusal(std::vector<const char*> args) {
  std::string file = "f", mode = "a", first, second;
  int count = 1;
  double x = 0.5;
  CommandLine cli("prog", "test");
  cli.positional(first, "A");
  cli.positional(second, "B");
  cli.option("--file", file, "FILE", "a file");
  cli.option("--mode", mode, "MODE", "a mode", {"a", "b", "c"});
  cli.option("--count", count, "N", "a count", 1, 9);
  cli.option("--x", x, "X", "a number", 0.0, 1.0);
  return parse_error(cli, std::move(args));
}
}  // namespace

TEST_CASE("every kind of bad value gets its one line", "[common]") {
  const std::vector<std::pair<std::vector<const char*>, std::string>> cases = {
      {{"a", "b", "--file", ""}, "--file: the value is empty; expected FILE"},
      {{"a", "b", "--file", "--mode"},
       "--file: missing value; expected FILE, found the option '--mode'"},
      {{"a", "b", "--count", "2", "--count", "3"}, "--count: given twice; expected it once"},
      {{"a", "b", "--mode", "d"}, "--mode: 'd' is not valid; expected a, b or c"},
      {{"a", "b", "--count", "+3"}, "--count: '+3' is not valid; expected a whole number in 1..9"},
      {{"a", "b", "--count", " 3"}, "--count: ' 3' is not valid; expected a whole number in 1..9"},
      {{"a", "b", "--x", "nan"}, "--x: 'nan' is not valid; expected a number from 0 to 1"},
      {{"a", "b", "--x", "inf"}, "--x: 'inf' is not valid; expected a number from 0 to 1"},
      {{"a", "b", "--x", "1e999"}, "--x: '1e999' is not valid; expected a number from 0 to 1"},
      {{"a", "b", "--x", "0x1p-1"}, "--x: '0x1p-1' is not valid; expected a number from 0 to 1"},
      {{"a", "b", "--x", "1.5"}, "--x: '1.5' is not valid; expected a number from 0 to 1"},
      {{"a", "b", "--x", "0.5\n"},
       "--x: '0.5?' is not valid; expected a number from 0 to 1"},  // still one line
      {{"a"}, "missing B (see --help)"},
      {{"a", ""}, "B is empty; expected a file name"},
      {{"a", "b", "c"}, "unexpected argument 'c' (see --help)"},
      {{"a", "b", "-c"}, "unknown option '-c' (see --help)"},
      {{"a", "b", "--x", "0.25", "--mode", "b", "--count", "9", "--file", "g"}, ""},
      {{"-", "b"}, ""},  // "-" is an argument (standard input, by convention), not an option
  };
  for (const auto& [args, expected] : cases) {
    std::string line;
    for (const char* a : args) line += std::string(" [") + a + "]";
    INFO("arguments:" << line);
    CHECK(refusal(args) == expected);
  }
}

TEST_CASE("positional arguments are taken in order, wherever they stand", "[common]") {
  std::string a, b, file;
  CommandLine cli("prog", "test");
  cli.positional(a, "A");
  cli.positional(b, "B");
  cli.option("--file", file, "FILE", "a file");
  const char* argv[] = {"prog", "first", "--file", "f", "second"};
  REQUIRE(cli.parse(5, argv));
  CHECK(a == "first");
  CHECK(b == "second");
  CHECK(file == "f");
}

TEST_CASE("the picture size is checked against the pixel budget when parsed", "[common]") {
  std::string out = "images";
  int width = 10, height = 10;
  CommandLine cli("prog", "test");
  cli.picture_options(out, width, height);
  const char* argv[] = {"prog", "--width", "16384", "--height", "16384"};
  CHECK_THROWS_WITH(cli.parse(5, argv),
                    "--width x --height: image size 16384 x 16384 has more than 67108864 pixels");
  std::string out2 = "images";
  int w2 = 10, h2 = 10;
  CommandLine fits("prog", "test");
  fits.picture_options(out2, w2, h2);
  const char* square[] = {"prog", "--width", "8192", "--height", "8192"};
  CHECK(fits.parse(5, square));
}

TEST_CASE("--help goes to the stream parse is given and stops the parse", "[common]") {
  int count = 1;
  CommandLine cli("prog", "test summary");
  cli.option("--count", count, "N", "a count", 1, 9);
  std::ostringstream help;
  const char* argv[] = {"prog", "--count", "3", "--help", "--bogus"};
  CHECK_FALSE(cli.parse(5, argv, help));
  CHECK(help.str().rfind("usage: prog [options]\ntest summary\n", 0) == 0);
  CHECK(help.str().find("--count N") != std::string::npos);
}

TEST_CASE("run_main turns any exception into exit code 1, also one that is no std::exception",
          "[common]") {
  CHECK(run_main("t", []() -> int { throw std::bad_alloc(); }) == k_exit_error);
  CHECK(run_main("t", []() -> int { throw 42; }) == k_exit_error);
  CHECK(run_main("t", []() -> int { throw io_error("a\nb: cannot open"); }) == k_exit_error);
}

TEST_CASE("input quoted in a message is cut and shown without control characters", "[common]") {
  CHECK(quoted("radius") == "'radius'");
  CHECK(quoted("a\nb\x1b[31m\x7f") == "'a?b?[31m?'");
  CHECK(quoted(std::string(1000, 'x')) == "'" + std::string(k_max_excerpt - k_excerpt_tail, 'x') +
                                              "..." + std::string(k_excerpt_tail, 'x') + "'");
  CHECK(excerpt(std::string(k_max_excerpt, 'y')) ==
        std::string(k_max_excerpt, 'y'));  // exactly the limit: whole
  // A long path keeps its file name, however deep the folder it is in (CI checks out elsewhere).
  const std::string deep = std::string(500, 'd') + "/scenes/contest/test1.h";
  CHECK(excerpt(deep).size() == k_max_excerpt + 3);
  CHECK(excerpt(deep).rfind("/scenes/contest/test1.h") == excerpt(deep).size() - 23);
  CHECK(excerpt("a\n" + std::string(200, 'z') + "\x1b").find('\x1b') == std::string::npos);
}
