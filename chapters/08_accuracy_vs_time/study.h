#pragma once
// Chapter 08: the study. Seeded sets of cases with answers computed in __float128 from the
// same inputs, and the measurements the page reports: accuracy, wrong decisions, leaks,
// self-intersection, time. Every input is exactly representable in float, so that float and
// double answer the same question and the reference is exact for both.
#include <cstdint>
#include <ctime>  // clock_gettime, CLOCK_THREAD_CPUTIME_ID (POSIX)
#include <string>
#include <vector>

#include "08_accuracy_vs_time/variants.h"

namespace rt::study {

// The reference's scalar: 113 bits, in GCC and Clang on x86-64 (arithmetic in libgcc). Its
// square root needs no libquadmath: Newton's step from the double root doubles the digits,
// so two of them reach 113 bits.
using quad = __float128;
quad square_root(quad x);

// --- Case sets -------------------------------------------------------------------------------
struct SphereCase {
  SphereInput<double> in;
  bool hit = false;  // the reference: is there a root t > 0
  double t = 0;      // the reference's nearest root t > 0, rounded to double
};
struct PlaneCase {
  PlaneInput<double> in;
  bool hit = false;
  double t = 0;
};
struct TriangleCase {
  TriangleInput<double> in;
  bool hit = false;
  double t = 0;
};

// Spheres near the origin and rays from around them, half of them hitting: the ordinary case.
std::vector<SphereCase> sphere_regular_cases(int count, std::uint64_t seed);
// A sphere of radius 1 at distance 1e4 (float) or 1e7 (double: pass the distance), rays from
// near the origin passing the centre within 0.98 to 1.02 radii: the silhouette, where the
// textbook discriminant cancels. Rays within 1e-6 radii of the silhouette are left out.
std::vector<SphereCase> sphere_silhouette_cases(double distance, int count, std::uint64_t seed);
// Planes through points near the origin, rays at all angles, a tenth of them grazing (1e-4).
std::vector<PlaneCase> plane_cases(int count, std::uint64_t seed);
// Triangles of edge length about 1 near the origin, rays from 1 to 4 away. Regular: aimed
// anywhere around the triangle. Near edges: within 1e-3 of an edge's line, on either side,
// half of them also within 1e-3 of a corner, where the decision is hard.
std::vector<TriangleCase> triangle_cases(int count, std::uint64_t seed, bool near_edges);

// --- What a variant is ---------------------------------------------------------------------
enum class Primitive { sphere, plane, triangle };
const char* primitive_name(Primitive p);

// One implementation in one precision. Exactly one of the six tests is set. The study calls
// it through this pointer, as a tracer with several kinds of shape would; every variant pays
// the same call. The chapters' own solutions return a whole rt::Hit (point and normal too);
// the templates return t only.
struct Variant {
  std::string name;       // "textbook", "stable (chapter 02 solution)", ...
  std::string precision;  // "float" or "double"
  Primitive primitive = Primitive::sphere;
  Answer (*sphere_float)(const SphereInput<float>&, float) = nullptr;
  Answer (*sphere_double)(const SphereInput<double>&, double) = nullptr;
  Answer (*plane_float)(const PlaneInput<float>&, float) = nullptr;
  Answer (*plane_double)(const PlaneInput<double>&, double) = nullptr;
  Answer (*triangle_float)(const TriangleInput<float>&, float) = nullptr;
  Answer (*triangle_double)(const TriangleInput<double>&, double) = nullptr;
  // Counted by hand on the hit path: additions, subtractions and multiplications; divisions;
  // square roots (comparisons and branches are not counted).
  int flops = 0, divisions = 0, square_roots = 0;
};
std::vector<Variant> all_variants();

// The variant's answer on a case (its inputs converted to the variant's precision).
Answer answer(const Variant& v, const SphereInput<double>& in, double t_min);
Answer answer(const Variant& v, const PlaneInput<double>& in, double t_min);
Answer answer(const Variant& v, const TriangleInput<double>& in, double t_min);

// --- Measurements -------------------------------------------------------------------------------
struct Accuracy {
  int cases = 0, compared = 0, wrong_decisions = 0;
  double median_relative = 0, max_relative = 0;  // of t, where both hit
  double median_ulps = 0, max_ulps = 0;          // in the variant's precision
};
Accuracy measure_sphere(const Variant& v, const std::vector<SphereCase>& cases);
Accuracy measure_plane(const Variant& v, const std::vector<PlaneCase>& cases);
Accuracy measure_triangle(const Variant& v, const std::vector<TriangleCase>& cases);

// Rays from the centre of a closed icosphere (radius 1, 2 subdivisions) at `offset` from the
// world origin, aimed at its vertices and at points on its edges: how many hit no triangle.
struct Leaks {
  int rays = 0, leaked = 0;
};
Leaks measure_leaks(const Variant& v, double offset, std::uint64_t seed);

struct Timing {
  double median_ns = 0, low_ns = 0,
         high_ns = 0;   // per test: the median run, the fastest and slowest
  double checksum = 0;  // the sum of every t, so nothing is dropped
};
// Times the variant over the inputs of the first 2048 cases that hit (converted once,
// cache-resident), sorted by direction (coherent, as neighbouring pixels' rays) or shuffled
// (seeded), 64 passes per run, `runs` runs.
Timing measure_time(const Variant& v, const std::vector<SphereCase>& s,
                    const std::vector<PlaneCase>& p, const std::vector<TriangleCase>& t,
                    bool shuffled, int runs);

// This thread's CPU time since construction, which every time above is: not wall time, since
// on a shared machine the process is often waiting for a core (a load of 10 on 2 cores while
// others build), and a run of a few milliseconds that waits is not a slower test. What the
// others do to the caches and the branch predictors stays in.
class CpuTimer {
 public:
  double seconds() const { return now() - start_; }

 private:
  static double now() {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
  }
  double start_ = now();
};

// The machine's scalar rates in ns per operation, measured with independent chains: one
// addition or multiplication (of a multiply-add mix), one division, one square root.
struct MachineRates {
  double flop_ns = 0, div_ns = 0, sqrt_ns = 0;     // double
  double fflop_ns = 0, fdiv_ns = 0, fsqrt_ns = 0;  // float
};
MachineRates measure_machine(int runs);
// The fastest a variant could run on this core, scalar: the busier of its arithmetic (FLOPs
// at the FP ports' rate) and its divisions and square roots (at the divider's), each unit
// working without a pause. A variant at 0.5 of it leaves half the speed on the table.
double scalar_bound_ns(const Variant& v, const MachineRates& m);

// --- Self-intersection -----------------------------------------------------------------------
enum class Spawn { fixed_t_min, fixed_offset, error_bound };
const char* spawn_name(Spawn s);
struct SelfIntersection {
  int rays = 0, self_hits = 0;
  double median_offset = 0;  // how far the origin moved, relative to the scene scale
};
// A sphere of radius `scale` at `scale` (1, 2, -3) from the origin, hit by rays from an eye
// at 5 scale; from each hit point a ray leaves outward (grazing: at 1e-3 to 1e-2 radians to
// the tangent plane, else anywhere in the hemisphere). A convex sphere cannot be hit again,
// so every hit is a self-intersection. Computed in T with chapter 02's method.
template <class T>
SelfIntersection measure_self_intersection(double scale, Spawn spawn, bool grazing, int count,
                                           std::uint64_t seed);

// The error bound of a point put back on a sphere (centre + radius * unit normal), per
// coordinate: a few ulps of |centre| + radius.
template <class T>
V3<T> reprojected_point_error(const V3<T>& centre, T radius);

}  // namespace rt::study
