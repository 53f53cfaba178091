// ch06_benchmark [--size N] [--runs N]: test1 by the minimal tracer and by the course tracer,
// on one thread and on all, at 1024 x 1024 unless told otherwise. A benchmark, not a test: it
// prints what it measured, the median of several runs, and never fails on a time.
#include <cstdio>
#include <thread>

#include "06_minimal_tracer/command_lines.h"
#include "06_minimal_tracer/minimal_tracer.h"
#include "06_minimal_tracer/tracer/tracer.h"
#include "rt/cli.h"
#include "rt/machine.h"
#include "rt/timer.h"

int main(int argc, char** argv) {
  return rt::run_main("ch06_benchmark", [&] {
    rt::BenchmarkArgs args;
    rt::CommandLine cli = rt::benchmark_command_line(args);
    if (!cli.parse(argc, argv)) return 0;
    const int size = args.size, runs = args.runs;
    rt::ContestScene contest =
        rt::read_contest_scene(std::string(RT_CH06_SCENE_DIR) + "/contest/test1.h");
    contest.size = size;
    const rt::Scene scene = rt::from_contest(contest);
    const int hardware = int(std::max(1u, std::thread::hardware_concurrency()));

    rt::RayCounts minimal_counts;
    const double minimal = rt::median_seconds(runs, [&] {
      minimal_counts = {};
      rt::render_minimal(contest, minimal_counts);
    });
    const auto course = [&](int threads, rt::RayCounts& counts) {
      rt::RenderOptions options;
      options.effects = rt::effects_needed(scene);
      options.threads = threads;
      options.progress = false;
      return rt::median_seconds(runs, [&] { counts = rt::render(scene, options).counts; });
    };
    rt::RayCounts one_counts, all_counts;
    const double one = course(1, one_counts), all = course(hardware, all_counts);
    const double pixels = double(size) * size;
    const auto line = [&](const char* name, double seconds, const rt::RayCounts& c, int threads) {
      std::printf(
          "  %-16s %2d thread%s %8.3f s  %7.1f ns per primary ray  %6.1f ns per ray  (%llu rays)\n",
          name, threads, threads == 1 ? " " : "s", seconds, seconds * 1e9 / pixels,
          seconds * 1e9 / double(c.total()), (unsigned long long)c.total());
    };
    std::printf("ch06_benchmark: test1 at %d x %d, median of %d runs; on %s\n", size, size, runs,
                rt::machine_description().c_str());
    line("minimal tracer", minimal, minimal_counts, 1);
    line("course tracer", one, one_counts, 1);
    line("course tracer", all, all_counts, hardware);
    std::printf(
        "  course / minimal, one thread: %.2fx faster; all threads over one: %.2fx; course on all "
        "threads / minimal: %.2fx\n",
        minimal / one, one / all, minimal / all);
    return 0;
  });
}
