// ch06_benchmark [--size N] [--runs N]: what a user waits for. test1 by the minimal tracer
// and by the course tracer at 1024 x 1024 unless told otherwise: the render alone, in this
// process, on one thread and on all; then the whole run as a user makes it, the programs
// minimal_tracer and tracer found beside this one (the six command lines: read the
// scene, render, print or write the picture, process start included); then the showcase JSON
// scene at 1920 x 1080, depth 5, by tracer (its BVH, chapter 09). A benchmark, not a test: it
// prints what it measured, the median of several runs, the ratios measured in this same run,
// the machine, its load and the command, and never fails on a time. On a shared machine the
// ratios and the CPU time beside each time say more than the times.
#include <stdlib.h>  // mkdtemp
#include <sys/resource.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "06_minimal_tracer/command_lines.h"
#include "06_minimal_tracer/minimal_tracer.h"
#include "06_minimal_tracer/tracer/tracer.h"
#include "rt/cli.h"
#include "rt/error.h"
#include "rt/file.h"
#include "rt/image.h"
#include "rt/machine.h"
#include "rt/timer.h"

namespace {

// The median wall time of one run and the process's CPU time in that run (all threads).
struct Measured {
  double seconds = 0, cpu = 0;
};

template <class Work>
Measured measure(int runs, Work&& work) {
  std::vector<double> cpu;
  const double seconds = rt::median_seconds(runs, [&] {
    const std::clock_t start = std::clock();
    work();
    cpu.push_back(double(std::clock() - start) / CLOCKS_PER_SEC);
  });
  std::sort(cpu.begin(), cpu.end());
  return {seconds, cpu[cpu.size() / 2]};
}

// The text as `program > file` leaves it: written to the file, closed.
void print_into(const std::string& path, const std::string& text) {
  std::FILE* out = std::fopen(path.c_str(), "wb");
  if (!out || std::fwrite(text.data(), 1, text.size(), out) != text.size() || std::fclose(out))
    throw rt::io_error(path + ": cannot write the picture");
}

// CPU time of the children that ended so far (user + system), seconds.
double children_cpu() {
  rusage usage{};
  getrusage(RUSAGE_CHILDREN, &usage);
  return double(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
         1e-6 * double(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
}

// A shell word: the text in single quotes.
std::string quoted(const std::string& text) {
  std::string q = "'";
  for (char c : text) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// A program run as a user runs it: its median wall time and its CPU time (children's), and
// the render time it printed ("rendered ... in X s"), 0 when it printed none.
struct Run {
  Measured measured;
  double render_seconds = 0;
};

Run run_program(int runs, const std::string& command_line, const std::string& output) {
  std::vector<double> renders;
  double cpu_total = 0;
  const double seconds = rt::median_seconds(runs, [&] {
    const double before = children_cpu();
    if (std::system((command_line + " > " + quoted(output)).c_str()) != 0)
      throw rt::io_error("'" + command_line + "' failed");
    cpu_total += children_cpu() - before;
    const std::string text = rt::read_file(output, "output");
    const std::size_t in = text.rfind(" in ");
    if (text.rfind("rendered ", 0) == 0 && in != std::string::npos)
      renders.push_back(std::atof(text.c_str() + in + 4));
  });
  std::sort(renders.begin(), renders.end());
  return {{seconds, cpu_total / runs}, renders.empty() ? 0 : renders[renders.size() / 2]};
}

// A folder of this run's own in the temporary folder (mkdtemp: no other run shares it), and
// everything in it removed at the end, also when a measurement throws.
struct ScratchFolder {
  std::filesystem::path path;
  ScratchFolder() {
    std::string name = (std::filesystem::temp_directory_path() / "ch06_benchmark.XXXXXX").string();
    if (!mkdtemp(name.data())) throw rt::io_error(name + ": cannot make a scratch folder");
    path = name;
  }
  ~ScratchFolder() {
    std::error_code ignored;
    std::filesystem::remove_all(path, ignored);
  }
  ScratchFolder(const ScratchFolder&) = delete;
  ScratchFolder& operator=(const ScratchFolder&) = delete;
};

// The first line of /proc/loadavg: how busy the machine was (others' work included).
std::string load_average() {
  std::ifstream in("/proc/loadavg");
  std::string a, b, c;
  if (!(in >> a >> b >> c)) return "unknown";
  return a + " " + b + " " + c;
}

}  // namespace

int main(int argc, char** argv) {
  return rt::run_main("ch06_benchmark", [&] {
    rt::BenchmarkArgs args;
    rt::CommandLine cli = rt::benchmark_command_line(args);
    if (!cli.parse(argc, argv)) return 0;
    const int size = args.size, runs = args.runs;
    std::string command = "ch06_benchmark";
    for (int i = 1; i < argc; ++i) command += std::string(" ") + argv[i];
    const std::string scenes = RT_CH06_SCENE_DIR;
    const std::string test1_path = scenes + "/contest/test1.h";
    const std::string showcase_path = scenes + "/showcase.json";
    const int hardware = int(std::max(1u, std::thread::hardware_concurrency()));
    const ScratchFolder folder;
    const std::filesystem::path& scratch = folder.path;
    const std::string ascii_path = (scratch / "test1.ap").string();
    const std::string png_path = (scratch / "showcase.png").string();

    std::printf("%s: median of %d runs; on %s; load average before: %s\n", command.c_str(), runs,
                rt::machine_description().c_str(), load_average().c_str());

    // --- test1: the render alone ---
    rt::ContestScene contest = rt::read_contest_scene(test1_path);
    contest.size = size;
    rt::Scene scene = rt::from_contest(contest);
    const auto options_for = [](const rt::Scene& s, int threads) {
      rt::RenderOptions options;
      options.effects = rt::effects_needed(s);
      options.threads = threads;
      options.progress = false;
      return options;
    };
    rt::RayCounts minimal_counts, course_counts;
    const Measured minimal = measure(runs, [&] {
      minimal_counts = {};
      rt::render_minimal(contest, minimal_counts);
    });
    const Measured one =
        measure(runs, [&] { course_counts = rt::render(scene, options_for(scene, 1)).counts; });
    const Measured all = measure(runs, [&] { rt::render(scene, options_for(scene, hardware)); });

    // Writing alone: the ASCII picture of one render, formatted and printed into a file.
    const rt::Render rendered = rt::render(scene, options_for(scene, hardware));
    const Measured ascii = measure(runs, [&] {
      print_into(ascii_path, rt::to_ascii_picture(rt::to_contest_picture(rendered)));
    });

    // --- the whole run, by the programs beside this one ---
    const std::filesystem::path bin = std::filesystem::absolute(argv[0]).parent_path();
    const std::string minimal_exe = (bin / "minimal_tracer").string(),
                      tracer_exe = (bin / "tracer").string();
    const bool programs =
        std::filesystem::exists(minimal_exe) && std::filesystem::exists(tracer_exe);
    const std::string sz = " --size " + std::to_string(size);
    const std::string t1 = " --threads 1", tn = " --threads " + std::to_string(hardware);
    const std::string test1 = quoted(test1_path), png = quoted(png_path);
    const std::string text_path = (scratch / "stdout.txt").string();
    Run minimal_whole, ap_one, ap_all, only_all, png_all, only_one;
    Run show_png_one, show_png_all, show_only_one, show_only_all;
    if (programs) {
      minimal_whole = run_program(runs, quoted(minimal_exe) + " " + test1 + sz, ascii_path);
      const std::string tracer = quoted(tracer_exe) + " " + test1 + sz;
      ap_one = run_program(runs, tracer + " --ap" + t1, ascii_path);
      ap_all = run_program(runs, tracer + " --ap" + tn, ascii_path);
      only_all = run_program(runs, tracer + tn, text_path);
      png_all = run_program(runs, tracer + " --png " + png + tn, text_path);
      only_one = run_program(runs, tracer + t1, text_path);
    }
    const double pixels = double(size) * size;
    const auto line = [&](const char* name, const Measured& m, int threads, double rays) {
      std::printf("  %-34s %2d thread%s %8.3f s (cpu %6.3f s)", name, threads,
                  threads == 1 ? " " : "s", m.seconds, m.cpu);
      if (rays > 0)
        std::printf("  %6.1f ns per pixel  %6.1f ns per ray (%.0f rays)", m.seconds * 1e9 / pixels,
                    m.seconds * 1e9 / rays, rays);
      std::printf("\n");
    };
    const auto program = [&](const char* name, const Run& r, int threads) {
      line(name, r.measured, threads, 0);
      if (r.render_seconds > 0)
        std::printf("%47s(it says: rendered in %.3f s)\n", "", r.render_seconds);
    };
    std::printf("test1 at %d x %d, the render alone:\n", size, size);
    line("minimal tracer", minimal, 1, double(minimal_counts.total()));
    line("course tracer", one, 1, double(course_counts.total()));
    line("course tracer", all, hardware, double(course_counts.total()));
    line("ASCII picture printed into a file", ascii, 1, 0);
    if (programs) {
      std::printf("test1 at %d x %d, the whole run (process start, read, render, write):\n", size,
                  size);
      program("minimal_tracer test1.h > F", minimal_whole, 1);
      program("tracer test1.h --ap > F", ap_one, 1);
      program("tracer test1.h --ap > F", ap_all, hardware);
      program("tracer test1.h (render only)", only_all, hardware);
      program("tracer test1.h --png F", png_all, hardware);
      program("tracer test1.h (render only)", only_one, 1);
    } else {
      std::printf("(minimal_tracer and tracer are not beside %s: the whole runs are skipped)\n",
                  argv[0]);
    }

    // --- the showcase at 1920 x 1080, depth 5, by tracer (its BVH), as a PNG ---
    if (programs) {
      nlohmann::json showcase = nlohmann::json::parse(rt::read_file(showcase_path, "scene file"));
      showcase["camera"]["width"] = 1920;
      showcase["camera"]["height"] = 1080;
      showcase["depth"] = 5;
      const std::string showcase_big = (scratch / "showcase.json").string();
      rt::write_file(showcase_big, showcase.dump(2));
      const std::string tracer = quoted(tracer_exe) + " " + quoted(showcase_big) + " --png " + png;
      show_png_one = run_program(runs, tracer + t1, text_path);
      show_png_all = run_program(runs, tracer + tn, text_path);
      const std::string render_only = quoted(tracer_exe) + " " + quoted(showcase_big);
      show_only_one = run_program(runs, render_only + t1, text_path);
      show_only_all = run_program(runs, render_only + tn, text_path);
      std::printf("showcase.json at 1920 x 1080, depth 5, the whole run:\n");
      program("tracer showcase.json --png F", show_png_one, 1);
      program("tracer showcase.json --png F", show_png_all, hardware);
      program("tracer showcase.json (render only)", show_only_one, 1);
      program("tracer showcase.json (render only)", show_only_all, hardware);
    }

    std::printf("ratios, measured in this run:\n");
    std::printf("  render, one thread: course / minimal %.2fx faster (target 1.5x)\n",
                minimal.seconds / one.seconds);
    std::printf("  render, %d threads over one: test1 %.2fx (target 1.8x)\n", hardware,
                one.seconds / all.seconds);
    if (programs) {
      std::printf(
          "  whole run: tracer --ap on %d threads %.3f s, %.2fx faster than minimal_tracer "
          "(target about 0.25 s, 4x); on one thread %.2fx\n",
          hardware, ap_all.measured.seconds,
          minimal_whole.measured.seconds / ap_all.measured.seconds,
          minimal_whole.measured.seconds / ap_one.measured.seconds);
      std::printf(
          "  showcase, %d threads over one: whole run %.2fx, render (as tracer says) %.2fx\n",
          hardware, show_png_one.measured.seconds / show_png_all.measured.seconds,
          show_only_one.render_seconds / show_only_all.render_seconds);
      std::printf("  tracer test1.h, %d threads over one, render (as tracer says): %.2fx\n",
                  hardware, only_one.render_seconds / only_all.render_seconds);
    }
    std::printf("load average after: %s\n", load_average().c_str());
    return 0;
  });
}
