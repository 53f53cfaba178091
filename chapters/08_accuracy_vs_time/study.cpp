#if defined(__SSE2__)
#include <immintrin.h>
#endif

#include <algorithm>
#include <cmath>
#include <limits>

#include "02_sphere/sphere.h"
#include "03_plane/plane.h"
#include "04_triangle_implicit/triangle_cases.h"
#include "04_triangle_implicit/triangle_implicit.h"
#include "05_triangle_barycentric/moller_trumbore.h"
#include "05_triangle_barycentric/triangle_barycentric.h"
#include "08_accuracy_vs_time/spawn.h"
#include "08_accuracy_vs_time/study.h"
#include "rt/basis.h"
#include "rt/mesh.h"
#include "rt/random.h"

namespace rt::study {
namespace {

// Inputs exactly representable in float (and so in double and __float128). Out of line on
// purpose: inlined, GCC 12.2 at -O2 (its vectorizer) produced case sets whose stored inputs
// and references disagreed; -O0, -O1 and -O2 -fno-tree-vectorize agree with this version.
[[gnu::noinline]] double fl(double x) { return double(float(x)); }
vec3 fl(const vec3& v) { return {fl(v.x), fl(v.y), fl(v.z)}; }

// The cases' inputs in the scalar T: variants.h's as<T> for a vector, these for a whole input.
using study::as;
template <class T>
SphereInput<T> as(const SphereInput<double>& s) {
  return {as<T>(s.origin), as<T>(s.direction), as<T>(s.centre), T(s.radius)};
}
template <class T>
PlaneInput<T> as(const PlaneInput<double>& p) {
  return {as<T>(p.origin), as<T>(p.direction), as<T>(p.normal), T(p.distance)};
}
template <class T>
TriangleInput<T> as(const TriangleInput<double>& t) {
  return {as<T>(t.origin), as<T>(t.direction), as<T>(t.a), as<T>(t.b), as<T>(t.c)};
}

// --- The reference, in __float128 ------------------------------------------------------------
struct Q3 {
  quad x, y, z;
};
Q3 q3(const vec3& v) { return {v.x, v.y, v.z}; }
Q3 operator-(const Q3& a, const Q3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
quad dot(const Q3& a, const Q3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
Q3 cross(const Q3& a, const Q3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

void reference(SphereCase& c) {
  const Q3 f = q3(c.in.origin) - q3(c.in.centre), d = q3(c.in.direction);
  const quad a = dot(d, d), b = dot(f, d), r = c.in.radius, cc = dot(f, f) - r * r;
  const quad discriminant = b * b - a * cc;
  c.hit = false;
  if (discriminant < 0) return;
  const quad root = square_root(discriminant);
  const quad q = -(b + (b < 0 ? -root : root));
  quad t0 = q / a, t1 = q != 0 ? cc / q : t0;
  if (t0 > t1) std::swap(t0, t1);
  if (t0 > 0)
    c.hit = true, c.t = double(t0);
  else if (t1 > 0)
    c.hit = true, c.t = double(t1);
}

void reference(PlaneCase& c) {
  const Q3 n = q3(c.in.normal);
  const quad approach = dot(n, q3(c.in.direction));
  c.hit = false;
  if (approach == 0) return;
  const quad t = (quad(c.in.distance) - dot(n, q3(c.in.origin))) / approach;
  if (t > 0) c.hit = true, c.t = double(t);
}

void reference(TriangleCase& c) {
  const Q3 d = q3(c.in.direction), o = q3(c.in.origin);
  const Q3 a = q3(c.in.a) - o, b = q3(c.in.b) - o, cc = q3(c.in.c) - o;
  const quad wa = dot(d, cross(b, cc)), wb = dot(d, cross(cc, a)), wc = dot(d, cross(a, b));
  c.hit = false;
  if ((wa < 0 || wb < 0 || wc < 0) && (wa > 0 || wb > 0 || wc > 0)) return;
  const Q3 n = cross(q3(c.in.b) - q3(c.in.a), q3(c.in.c) - q3(c.in.a));
  const quad approach = dot(n, d);
  if (approach == 0) return;
  const quad t = dot(n, a) / approach;
  if (t > 0) c.hit = true, c.t = double(t);
}

// --- The chapters' own solutions, as variants ------------------------------------------------
constexpr Interval after(double t_min) { return {t_min, k_infinity, End::open, End::open}; }
Answer from(const HitResult& h) { return h ? Answer{true, h->t} : Answer{}; }

Answer chapter02(const SphereInput<double>& s, double t_min) {
  return from(intersect(Ray{s.origin, s.direction}, Sphere{s.centre, s.radius}, after(t_min)));
}
Answer chapter03(const PlaneInput<double>& p, double t_min) {
  return from(intersect(Ray{p.origin, p.direction}, Plane{p.normal, p.distance}, after(t_min)));
}
Answer chapter04(const TriangleInput<double>& t, double t_min) {
  return from(
      implicit::intersect(Ray{t.origin, t.direction}, Triangle{t.a, t.b, t.c}, after(t_min)));
}
Answer chapter05(const TriangleInput<double>& t, double t_min) {
  return from(intersect(Ray{t.origin, t.direction}, Triangle{t.a, t.b, t.c}, after(t_min)));
}
Answer chapter05_moller_trumbore(const TriangleInput<double>& t, double t_min) {
  return from(
      intersect_moller_trumbore(Ray{t.origin, t.direction}, Triangle{t.a, t.b, t.c}, after(t_min)));
}

double ulp(double x, bool is_float) {
  if (is_float) {
    const float f = float(std::abs(x));
    return double(std::nextafter(f, std::numeric_limits<float>::infinity()) - f);
  }
  const double a = std::abs(x);
  return std::nextafter(a, k_infinity) - a;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

template <class Case>
Accuracy measure(const Variant& v, const std::vector<Case>& cases) {
  Accuracy a;
  std::vector<double> relative, ulps;
  const bool is_float = v.precision == "float";
  for (const Case& c : cases) {
    ++a.cases;
    const Answer got = answer(v, c.in, 0.0);
    if (got.hit != c.hit) {
      ++a.wrong_decisions;
      continue;
    }
    if (!c.hit) continue;
    ++a.compared;
    const double error = std::abs(got.t - c.t);
    relative.push_back(c.t != 0 ? error / std::abs(c.t) : error);
    ulps.push_back(error / ulp(c.t, is_float));
  }
  a.median_relative = median(relative);
  a.median_ulps = median(ulps);
  a.max_relative = relative.empty() ? 0 : *std::max_element(relative.begin(), relative.end());
  a.max_ulps = ulps.empty() ? 0 : *std::max_element(ulps.begin(), ulps.end());
  return a;
}

}  // namespace

quad square_root(quad x) {
  if (!(x > 0)) return 0;
  quad y = std::sqrt(double(x));  // 53 bits (x is far inside the double range here)
  y = (y + x / y) / 2;            // 106
  y = (y + x / y) / 2;            // 113: quad's last bit
  return y;
}

// --- Case sets ---------------------------------------------------------------------------------
std::vector<SphereCase> sphere_regular_cases(int count, std::uint64_t seed) {
  Random random(seed);
  std::vector<SphereCase> cases;
  for (int i = 0; i < count; ++i) {
    SphereCase c;
    c.in.centre = fl(random.in_cube(2));
    c.in.radius = fl(random.uniform(0.5, 1.5));
    c.in.origin = fl(c.in.centre + random.uniform(2, 6) * random.unit_vector());
    const vec3 aim = c.in.centre + random.uniform(0, 1.5) * c.in.radius * random.unit_vector();
    c.in.direction = fl(glm::normalize(aim - c.in.origin));
    reference(c);
    cases.push_back(c);
  }
  return cases;
}

std::vector<SphereCase> sphere_silhouette_cases(double distance, int count, std::uint64_t seed) {
  constexpr double k_silhouette_band = 1e-6;  // closer, the answer hangs on the inputs' last bits
  Random random(seed);
  std::vector<SphereCase> cases;
  while (int(cases.size()) < count) {
    SphereCase c;
    c.in.centre = fl(distance * random.unit_vector());
    c.in.radius = 1;
    c.in.origin = fl(random.in_cube(1));
    const vec3 view = glm::normalize(c.in.centre - c.in.origin);
    const vec3 side = glm::normalize(glm::cross(view, random.unit_vector()));
    const vec3 aim = c.in.centre + random.uniform(0.98, 1.02) * side;
    c.in.direction = fl(glm::normalize(aim - c.in.origin));
    // The impact parameter of the rounded ray, in double-double's stead: quad.
    const Q3 f = q3(c.in.origin) - q3(c.in.centre), d = q3(c.in.direction);
    const quad b = dot(f, d), a = dot(d, d);
    const quad closest_squared = dot(f, f) - b * b / a;
    if (std::abs(double(square_root(closest_squared > 0 ? closest_squared : 0)) - 1) <
        k_silhouette_band)
      continue;
    reference(c);
    cases.push_back(c);
  }
  return cases;
}

std::vector<PlaneCase> plane_cases(int count, std::uint64_t seed) {
  Random random(seed);
  std::vector<PlaneCase> cases;
  for (int i = 0; i < count; ++i) {
    PlaneCase c;
    c.in.normal = fl(random.unit_vector());
    const vec3 point = random.in_cube(3);
    c.in.distance = fl(glm::dot(c.in.normal, point));
    c.in.origin = fl(point + random.uniform(1, 5) * random.unit_vector());
    vec3 d = random.unit_vector();
    if (i % 10 == 0) {  // grazing: 1e-4 radians from the plane
      const Basis b = orthonormal_basis(c.in.normal);
      d = glm::normalize(b.tangent +
                         1e-4 * (glm::dot(point - c.in.origin, c.in.normal) > 0 ? 1.0 : -1.0) *
                             c.in.normal);
    }
    c.in.direction = fl(d);
    reference(c);
    cases.push_back(c);
  }
  return cases;
}

std::vector<TriangleCase> triangle_cases(int count, std::uint64_t seed, bool near_edges) {
  Random random(seed);
  std::vector<TriangleCase> cases;
  for (int i = 0; i < count; ++i) {
    TriangleCase c;
    c.in.a = fl(random.in_cube(1));
    c.in.b = fl(c.in.a + random.unit_vector());
    c.in.c = fl(c.in.a + random.unit_vector());
    vec3 weights;
    if (!near_edges) {  // anywhere around the triangle: inside about a third of the time
      weights = {random.uniform(-0.5, 1.5), random.uniform(-0.5, 1.5), 0};
      weights.z = 1 - weights.x - weights.y;
    } else {  // within 1e-3 of an edge (on either side), every other one also near a corner
      const int k = int(random.uniform(0, 3)) % 3;
      weights[k] = random.uniform(-1e-3, 1e-3);
      const real along = i % 2 ? random.uniform(-1e-3, 1e-3) : random.uniform(0, 1);
      weights[(k + 1) % 3] = (1 - weights[k]) * along;
      weights[(k + 2) % 3] = 1 - weights[k] - weights[(k + 1) % 3];
    }
    const vec3 aim = weights.x * c.in.a + weights.y * c.in.b + weights.z * c.in.c;
    c.in.origin = fl(aim + random.uniform(1, 4) * random.unit_vector());
    c.in.direction = fl(glm::normalize(aim - c.in.origin));
    reference(c);
    cases.push_back(c);
  }
  return cases;
}

// --- Variants ----------------------------------------------------------------------------------
const char* primitive_name(Primitive p) {
  switch (p) {
    case Primitive::sphere:
      return "sphere";
    case Primitive::plane:
      return "plane";
    case Primitive::triangle:
      return "triangle";
  }
  return "?";
}

std::vector<Variant> all_variants() {
  std::vector<Variant> v;
  const auto add = [&](std::string name, std::string precision, Primitive p, int flops,
                       int divisions, int roots) -> Variant& {
    v.push_back({std::move(name), std::move(precision), p});
    v.back().flops = flops, v.back().divisions = divisions, v.back().square_roots = roots;
    return v.back();
  };
  using P = Primitive;
  add("textbook", "float", P::sphere, 28, 2, 1).sphere_float = sphere_textbook<float>;
  add("textbook", "double", P::sphere, 28, 2, 1).sphere_double = sphere_textbook<double>;
  add("geometric", "float", P::sphere, 23, 2, 1).sphere_float = sphere_geometric<float>;
  add("geometric", "double", P::sphere, 23, 2, 1).sphere_double = sphere_geometric<double>;
  add("stable (chapter 02's method)", "float", P::sphere, 38, 3, 2).sphere_float =
      sphere_stable<float>;
  add("stable (chapter 02 solution)", "double", P::sphere, 38, 3, 2).sphere_double = chapter02;
  add("stable (chapter 02's method)", "double", P::sphere, 38, 3, 2).sphere_double =
      sphere_stable<double>;
  add("stable, filtered", "float", P::sphere, 30, 1, 1).sphere_float = sphere_filtered<float>;
  add("stable, filtered", "double", P::sphere, 30, 1, 1).sphere_double = sphere_filtered<double>;
  add("plain division", "float", P::plane, 11, 1, 0).plane_float = plane_plain<float>;
  add("plain division", "double", P::plane, 11, 1, 0).plane_double = plane_plain<double>;
  add("guarded (chapter 03's method)", "float", P::plane, 11, 1, 0).plane_float =
      plane_guarded<float>;
  add("guarded (chapter 03 solution)", "double", P::plane, 11, 1, 0).plane_double = chapter03;
  add("implicit (chapter 04's method)", "float", P::triangle, 70, 1, 5).triangle_float =
      triangle_implicit<float>;
  add("implicit (chapter 04 solution)", "double", P::triangle, 70, 1, 5).triangle_double =
      chapter04;
  add("Cramer (chapter 05's method)", "float", P::triangle, 78, 1, 0).triangle_float =
      triangle_cramer<float>;
  add("Cramer (chapter 05 solution)", "double", P::triangle, 78, 1, 0).triangle_double = chapter05;
  add("Moller-Trumbore", "float", P::triangle, 57, 1, 0).triangle_float =
      triangle_moller_trumbore<float>;
  add("Moller-Trumbore (chapter 05)", "double", P::triangle, 57, 1, 0).triangle_double =
      chapter05_moller_trumbore;
  add("watertight (Woop et al.)", "float", P::triangle, 40, 4, 0).triangle_float =
      triangle_watertight<float>;
  add("watertight (Woop et al.)", "double", P::triangle, 40, 4, 0).triangle_double =
      triangle_watertight<double>;
  return v;
}

Answer answer(const Variant& v, const SphereInput<double>& in, double t_min) {
  return v.sphere_float ? v.sphere_float(as<float>(in), float(t_min)) : v.sphere_double(in, t_min);
}
Answer answer(const Variant& v, const PlaneInput<double>& in, double t_min) {
  return v.plane_float ? v.plane_float(as<float>(in), float(t_min)) : v.plane_double(in, t_min);
}
Answer answer(const Variant& v, const TriangleInput<double>& in, double t_min) {
  return v.triangle_float ? v.triangle_float(as<float>(in), float(t_min))
                          : v.triangle_double(in, t_min);
}

// --- Measurements ------------------------------------------------------------------------------
Accuracy measure_sphere(const Variant& v, const std::vector<SphereCase>& cases) {
  return measure(v, cases);
}
Accuracy measure_plane(const Variant& v, const std::vector<PlaneCase>& cases) {
  return measure(v, cases);
}
Accuracy measure_triangle(const Variant& v, const std::vector<TriangleCase>& cases) {
  return measure(v, cases);
}

Leaks measure_leaks(const Variant& v, double offset, std::uint64_t seed) {
  const vec3 centre = offset * glm::normalize(vec3(1, -1, 1));
  const Mesh mesh = icosphere(2, centre, 1);
  Leaks leaks;
  for (const Ray& ray : seam_rays(mesh, centre, 4, seed)) {
    ++leaks.rays;
    bool hit = false;
    for (std::size_t i = 0; i < mesh.triangles.size() && !hit; ++i) {
      const auto [a, b, c] = mesh.corners(i);
      hit = answer(v, TriangleInput<double>{ray.origin, ray.direction, a, b, c}, 0.0).hit;
    }
    leaks.leaked += !hit;
  }
  return leaks;
}

namespace {

// The timing set: the first k_timing_cases inputs that hit (in T, about 100 to 200 KB: in
// the L2 cache), each run going over them k_timing_passes times.
constexpr std::size_t k_timing_cases = 2048;
constexpr int k_timing_passes = 64;

template <class T, class Input, class Case>
Timing time_over(Answer (*test)(const Input&, T), const std::vector<Case>& cases, bool shuffled,
                 int runs) {
  std::vector<Input> inputs;
  // Only rays that hit: every variant then runs its whole hit path, the one its FLOPs count.
  for (std::size_t i = 0; i < cases.size() && inputs.size() < k_timing_cases; ++i)
    if (cases[i].hit) inputs.push_back(as<T>(cases[i].in));
  // In order: sorted by direction, so that neighbours take the same branches, as the rays of
  // neighbouring pixels do. Shuffled: a seeded random order of the same rays.
  std::sort(inputs.begin(), inputs.end(), [](const Input& a, const Input& b) {
    const auto key = [](const Input& in) {
      return std::pair{std::round(16 * double(in.direction.y)), double(in.direction.x)};
    };
    return key(a) < key(b);
  });
  if (shuffled) {
    Random random(0x0871);
    for (std::size_t i = inputs.size(); i > 1; --i)
      std::swap(inputs[i - 1], inputs[std::size_t(random.uniform(0, double(i))) % i]);
  }
  std::vector<double> ns;
  double checksum = 0;
  for (int run = 0; run < runs; ++run) {
    CpuTimer timer;
    double sum = 0;
    for (int pass = 0; pass < k_timing_passes; ++pass)
      for (const Input& in : inputs) sum += test(in, T(0)).t;
    ns.push_back(timer.seconds() * 1e9 / (double(inputs.size()) * k_timing_passes));
    checksum += sum;
  }
  std::sort(ns.begin(), ns.end());
  return {ns[ns.size() / 2], ns.front(), ns.back(), checksum};
}

}  // namespace

Timing measure_time(const Variant& v, const std::vector<SphereCase>& s,
                    const std::vector<PlaneCase>& p, const std::vector<TriangleCase>& t,
                    bool shuffled, int runs) {
  if (v.sphere_float) return time_over<float>(v.sphere_float, s, shuffled, runs);
  if (v.sphere_double) return time_over<double>(v.sphere_double, s, shuffled, runs);
  if (v.plane_float) return time_over<float>(v.plane_float, p, shuffled, runs);
  if (v.plane_double) return time_over<double>(v.plane_double, p, shuffled, runs);
  if (v.triangle_float) return time_over<float>(v.triangle_float, t, shuffled, runs);
  return time_over<double>(v.triangle_double, t, shuffled, runs);
}

namespace {

// Seconds for k_steps steps of 12 independent chains of `op`, so that throughput, not
// latency, counts. The chains are 12 named locals, not an array: GCC keeps an array that the
// loop walks in memory, and the store-to-load round trip of each step would be timed instead
// of `op`. The empty asm statement makes each chain's value opaque: the compiler cannot
// vectorize the chains (that would measure SIMD, not the scalar code the variants run), and it
// adds no instruction. Not inlined, so that no caller's values compete for the 16 registers.
constexpr int k_chains = 12, k_steps = 1 << 18;
template <class T, class Op>
[[gnu::noinline]] double chain_seconds(Op op) {
  const auto start = [](int k) { return T(1) + T(k) / T(64); };
  const auto step = [op](T& v) {
    v = op(v);
    asm volatile("" : "+x"(v));
  };
  T x0 = start(0), x1 = start(1), x2 = start(2), x3 = start(3), x4 = start(4), x5 = start(5);
  T x6 = start(6), x7 = start(7), x8 = start(8), x9 = start(9), x10 = start(10), x11 = start(11);
  CpuTimer timer;
  for (int i = 0; i < k_steps; ++i) {
    step(x0);
    step(x1);
    step(x2);
    step(x3);
    step(x4);
    step(x5);
    step(x6);
    step(x7);
    step(x8);
    step(x9);
    step(x10);
    step(x11);
  }
  return timer.seconds();
}

// The square root as the machine's instruction (x86-64: sqrtsd, sqrtss), without std::sqrt's
// errno check; elsewhere std::sqrt.
inline double sqrt_instruction(double x) {
#if defined(__SSE2__)
  return _mm_cvtsd_f64(_mm_sqrt_sd(_mm_setzero_pd(), _mm_set_sd(x)));
#else
  return std::sqrt(x);
#endif
}
inline float sqrt_instruction(float x) {
#if defined(__SSE2__)
  return _mm_cvtss_f32(_mm_sqrt_ss(_mm_set_ss(x)));
#else
  return std::sqrt(x);
#endif
}

// ns per operation, the median of `runs` runs of chain_seconds.
template <class T, class Op>
double rate(int runs, int operations_per_step, Op op) {
  std::vector<double> ns;
  for (int run = 0; run < runs; ++run)
    ns.push_back(chain_seconds<T>(op) * 1e9 / (double(k_chains) * k_steps * operations_per_step));
  std::sort(ns.begin(), ns.end());
  return ns[ns.size() / 2];
}

}  // namespace

MachineRates measure_machine(int runs) {
  MachineRates m;
  // Each chain stays bounded: a multiply-add that maps [1, 2) into itself (two operations,
  // as the variants mix them), a division and a square root that do the same. The square root
  // is the instruction itself (sqrt_instruction): std::sqrt keeps errno, and clang spills every
  // chain around the branch to its error call; the bound counts the instruction, not the check.
  m.flop_ns = rate<double>(runs, 2, [](double x) { return x * 0.75 + 0.5; });
  m.div_ns = rate<double>(runs, 1, [](double x) { return 2.9 / x; });
  m.sqrt_ns = rate<double>(runs, 1, [](double x) { return sqrt_instruction(x + 1.0); });
  m.fflop_ns = rate<float>(runs, 2, [](float x) { return x * 0.75f + 0.5f; });
  m.fdiv_ns = rate<float>(runs, 1, [](float x) { return 2.9f / x; });
  m.fsqrt_ns = rate<float>(runs, 1, [](float x) { return sqrt_instruction(x + 1.0f); });
  return m;
}

double scalar_bound_ns(const Variant& v, const MachineRates& m) {
  const bool f = v.precision == "float";
  // The adds and multiplies run on the FP ports, divisions and square roots on the divider:
  // the fastest a test could run is the busier of the two, each working without a pause.
  const double arithmetic = v.flops * (f ? m.fflop_ns : m.flop_ns);
  const double divider =
      v.divisions * (f ? m.fdiv_ns : m.div_ns) + v.square_roots * (f ? m.fsqrt_ns : m.sqrt_ns);
  return std::max(arithmetic, divider);
}

// --- Self-intersection -------------------------------------------------------------------------
const char* spawn_name(Spawn s) {
  switch (s) {
    case Spawn::fixed_t_min:
      return "fixed t_min 1e-4";
    case Spawn::fixed_offset:
      return "fixed offset 1e-4";
    case Spawn::error_bound:
      return "error-bound offset";
  }
  return "?";
}

template <class T>
V3<T> reprojected_point_error(const V3<T>& centre, T radius) {
  // centre + radius * n: n carries about 3 ulps (normalize), the product and the sum one each;
  // 8 ulps of |centre| + radius per coordinate covers them with a margin.
  constexpr T k_ulps = 8;
  return k_ulps * std::numeric_limits<T>::epsilon() * (glm::abs(centre) + V3<T>(radius));
}

template <class T>
SelfIntersection measure_self_intersection(double scale, Spawn spawn, bool grazing, int count,
                                           std::uint64_t seed) {
  Random random(seed);
  const V3<T> centre = as<T>(scale * vec3(1, 2, -3));
  const T radius = T(scale);
  const vec3 eye = scale * vec3(1, 2, -3) + 5 * scale * glm::normalize(vec3(1, 1, 1));
  SelfIntersection out;
  std::vector<double> offsets;
  while (out.rays < count) {
    // A primary ray at a random point of the sphere's visible side.
    const vec3 aim =
        scale * vec3(1, 2, -3) +
        0.9 * scale * glm::normalize(glm::normalize(vec3(1, 1, 1)) + 0.8 * random.unit_vector());
    const SphereInput<T> primary{as<T>(eye), as<T>(glm::normalize(aim - eye)), centre, radius};
    const Answer hit = sphere_stable<T>(primary, T(0));
    if (!hit.hit) continue;
    // The hit point, put back on the surface as chapter 02 does, and its normal.
    const V3<T> on_line = primary.origin + T(hit.t) * primary.direction;
    const V3<T> n = glm::normalize(on_line - centre);
    const V3<T> p = centre + radius * n;
    // Outward: in the hemisphere, or grazing at 1e-3 to 1e-2 radians to the tangent plane.
    const Basis b = orthonormal_basis(glm::dvec3(n));
    glm::dvec3 d;
    if (grazing) {
      const double angle = random.uniform(1e-3, 1e-2), around = random.uniform(0, 2 * k_pi);
      d = std::cos(angle) * (std::cos(around) * b.tangent + std::sin(around) * b.bitangent) +
          std::sin(angle) * glm::dvec3(n);
    } else {
      d = random.unit_vector();
      if (glm::dot(d, glm::dvec3(n)) < 0) d = -d;
    }
    const V3<T> dir = as<T>(d);
    V3<T> origin = p;
    T t_min = 0;
    if (spawn == Spawn::fixed_t_min) t_min = T(k_fixed_t_min);
    if (spawn == Spawn::fixed_offset) origin = p + T(k_fixed_offset) * n;
    if (spawn == Spawn::error_bound)
      origin = offset_ray_origin(p, reprojected_point_error(centre, radius), n, dir);
    ++out.rays;
    out.self_hits += sphere_stable<T>({origin, dir, centre, radius}, t_min).hit;
    offsets.push_back(double(glm::length(origin - p)) / scale +
                      (spawn == Spawn::fixed_t_min ? k_fixed_t_min / scale : 0));
  }
  out.median_offset = median(offsets);
  return out;
}

template SelfIntersection measure_self_intersection<float>(double, Spawn, bool, int, std::uint64_t);
template SelfIntersection measure_self_intersection<double>(double, Spawn, bool, int,
                                                            std::uint64_t);
template V3<float> reprojected_point_error(const V3<float>&, float);
template V3<double> reprojected_point_error(const V3<double>&, double);
template V3<long double> reprojected_point_error(const V3<long double>&, long double);

}  // namespace rt::study
