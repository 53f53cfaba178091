// accuracy_vs_time [--quick] [--out DIR] [--runs N]: chapter 08's study. Every variant of
// every primitive, in float and double, side by side in one run: accuracy against __float128,
// wrong decisions, leaks, self-intersection, time, and a whole render. Prints Markdown tables
// and writes CSV files, SVG plots and PNG pictures into DIR.
#include <cstdarg>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "08_accuracy_vs_time/plot.h"
#include "08_accuracy_vs_time/study.h"
#include "08_accuracy_vs_time/whole_render.h"
#include "rt/cli.h"
#include "rt/file.h"
#include "rt/image.h"
#include "rt/machine.h"
#include "rt/timer.h"

using namespace rt;
using namespace rt::study;

namespace {

// Everything the study prints also goes into OUT/08_accuracy_vs_time.md, so that the page
// can quote the run that made its plots.
class Report {
 public:
  [[gnu::format(printf, 2, 3)]] void operator()(const char* pattern, ...) {
    char line[2048];
    va_list args;
    va_start(args, pattern);
    std::vsnprintf(line, sizeof line, pattern, args);
    va_end(args);
    std::fputs(line, stdout);
    text_ += line;
  }
  const std::string& text() const { return text_; }

 private:
  std::string text_;
};

struct Row {
  const Variant* variant;
  Accuracy regular, hard_near, hard_far;
  Timing coherent, shuffled;
  double bound_ns = 0;
  Leaks leaks[4];
};

// --- The steps --------------------------------------------------------------------------------

struct Settings {
  std::string out_dir = rt::k_default_image_dir;
  bool quick = false;
  int runs = 0;
  int cases = 0, spawns = 0;  // cases per set; spawned rays per self-intersection cell
};

std::optional<Settings> parse_settings(int argc, char** argv) {
  Settings s;
  CommandLine cli("accuracy_vs_time", "Chapter 08: what accuracy costs in time, measured.");
  cli.option("--out", s.out_dir, "DIR",
             "where the CSV files, plots and pictures go (default: " + s.out_dir + ")");
  cli.flag("--quick", s.quick,
           "smaller sets and fewer runs: under 30 seconds (the tour runs this)");
  cli.option("--runs", s.runs, "N",
             "timing runs per variant, the median is reported (default 7, quick 3)", 1, 101);
  if (!cli.parse(argc, argv)) return std::nullopt;
  if (s.runs == 0) s.runs = s.quick ? 3 : 7;
  s.cases = s.quick ? 2048 : 50000;
  s.spawns = s.quick ? 300 : 5000;
  return s;
}

constexpr Primitive k_primitives[] = {Primitive::sphere, Primitive::plane, Primitive::triangle};
constexpr const char* k_pictures[] = {"08_render_float_fixed_t_min_1e4.png",
                                      "08_render_float_error_bound_1e4.png",
                                      "08_render_long_double_1e4.png"};

std::string plot_name(Primitive p) { return std::string("08_") + primitive_name(p) + ".svg"; }

// Every output checked before any work: a bad name found after the tables would leave half of
// the files written.
void check_outputs(const std::string& out_dir) {
  for (const char* name : {"08_accuracy_vs_time.csv", "08_accuracy_vs_time.md"})
    prepare_output_path(out_dir, name);
  for (Primitive p : k_primitives) prepare_output_path(out_dir, plot_name(p));
  for (const char* name : k_pictures) prepare_output_path(out_dir, name);
}

void report_setup(Report& report, const Settings& s, const MachineRates& m) {
  report(
      "# accuracy_vs_time%s: %d cases per set, %d timing runs (median, with the fastest and "
      "slowest run)\n\n",
      s.quick ? " --quick" : "", s.cases, s.runs);
  report("Built with %s; every target has -ffp-contract=off and no -ffast-math. Machine: %s.\n\n",
         RT_BUILD_FLAGS, rt::machine_description().c_str());
  report(
      "Scalar rates measured here (ns per operation, 12 independent chains, median of %d runs): "
      "double add or "
      "multiply %.3f, divide %.3f, square root %.3f; float add or multiply %.3f, divide %.3f, "
      "square root %.3f\n\n",
      s.runs, m.flop_ns, m.div_ns, m.sqrt_ns, m.fflop_ns, m.fdiv_ns, m.fsqrt_ns);
}

// Every variant on the same seeded sets: accuracy, hard cases, leaks and time.
std::vector<Row> measure_variants(const std::vector<Variant>& variants, const Settings& s,
                                  const MachineRates& m) {
  const auto sphere_regular = sphere_regular_cases(s.cases, 0x0801);
  const auto sphere_near = sphere_silhouette_cases(1e3, s.cases, 0x0802);
  const auto sphere_far = sphere_silhouette_cases(1e7, s.cases, 0x0803);
  const auto planes = plane_cases(s.cases, 0x0804);
  const auto triangles = triangle_cases(s.cases, 0x0805, false);
  const auto triangle_edges = triangle_cases(s.cases, 0x0808, true);
  const double offsets[4] = {1, 1e2, 1e4, 1e6};
  std::vector<Row> rows;
  for (const Variant& v : variants) {
    Row row{&v, {}, {}, {}, {}, {}, scalar_bound_ns(v, m), {}};
    if (v.primitive == Primitive::sphere) {
      row.regular = measure_sphere(v, sphere_regular);
      row.hard_near = measure_sphere(v, sphere_near);
      row.hard_far = measure_sphere(v, sphere_far);
    } else if (v.primitive == Primitive::plane) {
      row.regular = measure_plane(v, planes);
    } else {
      row.regular = measure_triangle(v, triangles);
      row.hard_near = measure_triangle(v, triangle_edges);
      for (int k = 0; k < 4; ++k) row.leaks[k] = measure_leaks(v, offsets[k], 0x0806);
    }
    row.coherent = measure_time(v, sphere_regular, planes, triangles, false, s.runs);
    row.shuffled = measure_time(v, sphere_regular, planes, triangles, true, s.runs);
    rows.push_back(row);
  }
  return rows;
}

std::string hard_cases_text(const Row& r) {
  const Variant& v = *r.variant;
  if (v.primitive == Primitive::sphere)
    return std::to_string(r.hard_near.wrong_decisions) + " at 1e3, " +
           std::to_string(r.hard_far.wrong_decisions) + " at 1e7 (of " +
           std::to_string(r.hard_near.cases) + ")";
  if (v.primitive == Primitive::triangle)
    return std::to_string(r.hard_near.wrong_decisions) + " near edges; leaks " +
           std::to_string(r.leaks[0].leaked) + " / " + std::to_string(r.leaks[1].leaked) + " / " +
           std::to_string(r.leaks[2].leaked) + " / " + std::to_string(r.leaks[3].leaked) + " of " +
           std::to_string(r.leaks[0].rays);
  return "-";
}

void report_table(Report& report, const std::vector<Row>& rows) {
  report("## Accuracy and time per test\n\n");
  report(
      "| primitive | variant | precision | median rel. error of t | max rel. error | median ulps | "
      "max ulps | "
      "wrong hit/miss (regular) | wrong (hard) | ns/test, coherent [fastest, slowest] | ns/test, "
      "shuffled | "
      "FLOPs, div, sqrt | scalar bound ns | measured / bound |\n");
  report("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const Row& r : rows) {
    const Variant& v = *r.variant;
    report(
        "| %s | %s | %s | %.2e | %.2e | %.2f | %.3g | %d of %d | %s | %.1f [%.1f, %.1f] | %.1f | "
        "%d, %d, %d | %.1f "
        "| %.2f |\n",
        primitive_name(v.primitive), v.name.c_str(), v.precision.c_str(), r.regular.median_relative,
        r.regular.max_relative, r.regular.median_ulps, r.regular.max_ulps,
        r.regular.wrong_decisions, r.regular.cases, hard_cases_text(r).c_str(),
        r.coherent.median_ns, r.coherent.low_ns, r.coherent.high_ns, r.shuffled.median_ns, v.flops,
        v.divisions, v.square_roots, r.bound_ns, r.coherent.median_ns / r.bound_ns);
  }
  report(
      "\nTimes are per test, in the thread's CPU time (time spent waiting for a core left out), "
      "over 2048 rays that hit (the whole hit path, which the FLOPs count), cache-resident, "
      "sorted by direction (coherent) and shuffled. A measured / bound below 1 means the test did "
      "less than its count on most hits (the textbook formula divides for its far root only when "
      "the near one is behind t_min), or the compiler packed vector arithmetic into SIMD "
      "instructions (SLP). The chapters' solutions build a whole rt::Hit (point, normal), the "
      "study's templates only t.\n");
  report(
      "\nHard sets: spheres of radius 1 at distance 1e3 and 1e7 with rays within 2%% of the "
      "silhouette; "
      "triangles: rays within 1e-3 of an edge, and leaks of rays from inside a closed icosphere "
      "(320 triangles) at "
      "offsets 1 / 1e2 / 1e4 / 1e6, aimed at its vertices and edges. Checksums: ");
  double checksum = 0;
  for (const Row& r : rows) checksum += r.coherent.checksum + r.shuffled.checksum;
  report("%.6g\n\n", checksum);
}

// The tests the course tracer runs (chapters 02, 03 and 05 through scene_intersect.h) and the
// filtered sphere offered to it: how far each is from the scalar bound.
void report_tracer_kernels(Report& report, const std::vector<Row>& rows) {
  report("## The course tracer's tests against the scalar bound\n\n");
  report(
      "| test | variant | ns/test, coherent [fastest, slowest] | ns/test, shuffled | FLOPs, div, "
      "sqrt | scalar bound ns | measured / bound |\n|---|---|---|---|---|---|---|\n");
  for (const char* name : {"stable (chapter 02 solution)", "stable, filtered",
                           "guarded (chapter 03 solution)", "Cramer (chapter 05 solution)"})
    for (const Row& r : rows) {
      const Variant& v = *r.variant;
      if (v.name != name || v.precision != "double") continue;
      report("| %s | %s | %.1f [%.1f, %.1f] | %.1f | %d, %d, %d | %.1f | %.2f |\n",
             primitive_name(v.primitive), name, r.coherent.median_ns, r.coherent.low_ns,
             r.coherent.high_ns, r.shuffled.median_ns, v.flops, v.divisions, v.square_roots,
             r.bound_ns, r.coherent.median_ns / r.bound_ns);
    }
  report("\nIn double, the rows of the table above.\n\n");
}

// The filtered sphere in this run: its time against the textbook's and the stable
// template's (medians of the same run), and how many hits the plain path answered.
void report_filtered_sphere(Report& report, const std::vector<Row>& rows, const Settings& s) {
  const auto median_ns = [&](const std::string& name, const std::string& precision) {
    for (const Row& r : rows)
      if (r.variant->name == name && r.variant->precision == precision) return r.coherent.median_ns;
    return 0.0;
  };
  // How many of the cases (of the hits only, for the regular set) the plain path answered.
  const auto plain_share = [](const std::vector<SphereCase>& cases, bool hits_only, bool in_float) {
    int counted = 0, plain = 0;
    for (const SphereCase& c : cases) {
      if (hits_only && !c.hit) continue;
      FilterPath path = FilterPath::careful;
      if (in_float)
        sphere_filtered<float>({as<float>(c.in.origin), as<float>(c.in.direction),
                                as<float>(c.in.centre), float(c.in.radius)},
                               0, &path);
      else
        sphere_filtered<double>(c.in, 0, &path);
      ++counted;
      plain += path == FilterPath::plain;
    }
    return std::to_string(plain) + " of " + std::to_string(counted);
  };
  const auto regular = sphere_regular_cases(s.cases, 0x0801);
  const auto near = sphere_silhouette_cases(1e3, s.cases, 0x0802);
  const auto far = sphere_silhouette_cases(1e7, s.cases, 0x0803);
  report("## The filtered sphere\n\n");
  for (const char* precision : {"float", "double"}) {
    const double filtered = median_ns("stable, filtered", precision);
    const double textbook = median_ns("textbook", precision);
    const double stable = median_ns("stable (chapter 02's method)", precision);
    const bool in_float = std::string(precision) == "float";
    report(
        "- %s: %.1f ns per test against the textbook's %.1f (%.2f times) and the stable "
        "template's %.1f (%.2f times). The plain path answered %s of the regular set's hits, "
        "%s of the silhouette cases at 1e3 and %s at 1e7 (proven misses among them).\n",
        precision, filtered, textbook, filtered / textbook, stable, filtered / stable,
        plain_share(regular, true, in_float).c_str(), plain_share(near, false, in_float).c_str(),
        plain_share(far, false, in_float).c_str());
  }
  report(
      "\nTimes: medians of the coherent order in this run (%d timing runs each), so that each "
      "ratio compares two medians of the same process, seconds apart.\n\n",
      s.runs);
}

void write_csv(const std::vector<Row>& rows, const std::string& path) {
  std::string csv =
      "primitive,variant,precision,median_relative_error,max_relative_error,median_ulps,max_ulps,"
      "wrong_regular,"
      "cases,wrong_hard_1e3_or_edges,wrong_hard_1e7,leaks_1,leaks_1e2,leaks_1e4,leaks_1e6,leak_"
      "rays,ns_coherent,"
      "ns_coherent_fastest,ns_coherent_slowest,ns_shuffled,flops,divisions,square_roots,scalar_"
      "bound_ns\n";
  for (const Row& r : rows) {
    const Variant& v = *r.variant;
    char line[512];
    std::snprintf(line, sizeof line,
                  "%s,\"%s\",%s,%.6e,%.6e,%.4f,%.4g,%d,%d,%d,%d,%d,%d,%d,%d,%d,%.3f,%.3f,%.3f,%.3f,"
                  "%d,%d,%d,%.3f\n",
                  primitive_name(v.primitive), v.name.c_str(), v.precision.c_str(),
                  r.regular.median_relative, r.regular.max_relative, r.regular.median_ulps,
                  r.regular.max_ulps, r.regular.wrong_decisions, r.regular.cases,
                  r.hard_near.wrong_decisions, r.hard_far.wrong_decisions, r.leaks[0].leaked,
                  r.leaks[1].leaked, r.leaks[2].leaked, r.leaks[3].leaked, r.leaks[0].rays,
                  r.coherent.median_ns, r.coherent.low_ns, r.coherent.high_ns, r.shuffled.median_ns,
                  v.flops, v.divisions, v.square_roots, r.bound_ns);
    csv += line;
  }
  write_file(path, csv);
}

// One log-log plot per primitive: largest error of t against time per test.
void write_plots(const std::vector<Row>& rows, const std::string& out_dir) {
  for (Primitive p : k_primitives) {
    std::vector<PlotPoint> points;
    for (const Row& r : rows)
      if (r.variant->primitive == p)
        points.push_back({r.variant->name + ", " + r.variant->precision, r.coherent.median_ns,
                          r.regular.max_relative, r.variant->precision == "double"});
    write_file(
        prepare_output_path(out_dir, plot_name(p)),
        log_log_plot(
            std::string(primitive_name(p)) + ": largest relative error of t against time per test",
            "ns per test (coherent order, median)", "largest relative error of t", points));
  }
}

void report_self_intersection(Report& report, int spawns) {
  report("## Self-intersection: spawned rays that hit the sphere they leave\n\n");
  report(
      "| precision | spawn | directions | scale 1 | 1e2 | 1e4 | 1e5 | origin moved / scale (at "
      "1e4) |\n"
      "|---|---|---|---|---|---|---|---|\n");
  for (int precision = 0; precision < 2; ++precision)
    for (Spawn s : {Spawn::fixed_t_min, Spawn::fixed_offset, Spawn::error_bound})
      for (bool grazing : {false, true}) {
        report("| %s | %s | %s |", precision ? "double" : "float", spawn_name(s),
               grazing ? "grazing" : "hemisphere");
        double moved = 0;
        for (double scale : {1.0, 1e2, 1e4, 1e5}) {
          const SelfIntersection r =
              precision ? measure_self_intersection<double>(scale, s, grazing, spawns, 0x0807)
                        : measure_self_intersection<float>(scale, s, grazing, spawns, 0x0807);
          report(" %.1f%% |", 100.0 * r.self_hits / r.rays);
          if (scale == 1e4) moved = r.median_offset;
        }
        report(" %.2g |\n", moved);
      }
  report(
      "\n(For a fixed t_min the origin does not move; the last column is then t_min / scale, the "
      "length lost "
      "along the ray: what it costs in contact shadows.)\n\n");
}

void report_whole_render(Report& report, bool quick) {
  report("## One scene, rendered: three spheres on a plane, one light, hard shadows\n\n");
  report(
      "| scale | precision | spawn | seconds | RMSE vs long double | pixels visibly different |\n"
      "|---|---|---|---|---|---|\n");
  RenderSetup setup;
  setup.width = quick ? 80 : 320;
  setup.height = quick ? 50 : 200;
  for (double scale : {1.0, 1e4}) {
    setup.scale = scale;
    setup.spawn = Spawn::error_bound;
    const Image reference = render_scene<long double>(setup);
    for (int precision = 0; precision < 2; ++precision)
      for (Spawn s : {Spawn::fixed_t_min, Spawn::fixed_offset, Spawn::error_bound}) {
        setup.spawn = s;
        Image image;
        const double seconds = median_seconds(quick ? 1 : 3, [&] {
          image = precision ? render_scene<double>(setup) : render_scene<float>(setup);
        });
        const RenderScore score = score_render(image, reference, seconds);
        report("| %g | %s | %s | %.4f | %.4f | %d of %d |\n", scale, precision ? "double" : "float",
               spawn_name(s), score.seconds, score.rmse, score.visibly_different,
               setup.width * setup.height);
      }
  }
}

// The pictures for the page: always at the same size, so that quick and full runs agree.
void write_pictures(const std::string& out_dir) {
  RenderSetup setup;
  setup.width = 320, setup.height = 200, setup.scale = 1e4;
  setup.spawn = Spawn::fixed_t_min;
  write_png(prepare_output_path(out_dir, k_pictures[0]), render_scene<float>(setup));
  setup.spawn = Spawn::error_bound;
  write_png(prepare_output_path(out_dir, k_pictures[1]), render_scene<float>(setup));
  write_png(prepare_output_path(out_dir, k_pictures[2]), render_scene<long double>(setup));
}

}  // namespace

int main(int argc, char** argv) {
  return run_main("accuracy_vs_time", [&] {
    const std::optional<Settings> settings = parse_settings(argc, argv);
    if (!settings) return 0;
    const Settings& s = *settings;
    check_outputs(s.out_dir);
    Report report;
    Timer total;
    const MachineRates machine = measure_machine(s.runs);
    report_setup(report, s, machine);
    const std::vector<Variant> variants = all_variants();
    const std::vector<Row> rows = measure_variants(variants, s, machine);
    report_table(report, rows);
    report_tracer_kernels(report, rows);
    report_filtered_sphere(report, rows, s);
    const std::string csv_path = prepare_output_path(s.out_dir, "08_accuracy_vs_time.csv");
    write_csv(rows, csv_path);
    write_plots(rows, s.out_dir);
    report_self_intersection(report, s.spawns);
    report_whole_render(report, s.quick);
    write_pictures(s.out_dir);
    const std::string report_path = prepare_output_path(s.out_dir, "08_accuracy_vs_time.md");
    write_file(report_path, report.text());
    std::printf(
        "\naccuracy_vs_time: %zu variants, tables above; wrote %s, %s, 08_sphere.svg, "
        "08_plane.svg, "
        "08_triangle.svg and three pictures into %s in %.1f s\n",
        variants.size(), report_path.c_str(), csv_path.c_str(), s.out_dir.c_str(), total.seconds());
    return 0;
  });
}
