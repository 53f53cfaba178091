#pragma once
// shading_models.h: chapter 06's typical mistakes, each a small model of an exercise.
//
// A failing check runs every model that could explain it on the same cases as your code; the
// first model that gives your answers on ALL of them names your mistake (its hint). The models
// are the formulas of docs/06_minimal_tracer.md with one slip each, in plain double.
#include <algorithm>
#include <cmath>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "06_minimal_tracer/shading.h"
#include "support/rt_test.h"

namespace rt::ch06_test {

using rt::test::num;
using rt::test::str;

enum class Slip {
  none,
  // reflect
  reflect_sign,         // d + 2 (d.n) n
  reflect_half,         // d - (d.n) n: the factor 2 lost
  reflect_reversed,     // 2 (d.n) n - d
  reflect_n_forgotten,  // d - 2 (d.n): glm subtracts the scalar from every component
  reflect_normalized,   // normalize(d - 2 (d.n) n)
  reflect_abs,          // d + 2 |d.n| n: n assumed to face against d
  reflect_minus_abs,    // d - 2 |d.n| n: the abs taken, the sign of the formula kept
  reflect_dot_dd,       // d - 2 (d.d) n: the wrong vector in the dot product
  reflect_d_n_swapped,  // n - 2 (d.n) d
  reflect_along_d,      // d - 2 (d.n) d: the normal part taken along d
  reflect_unit_d_dot,   // d - 2 (normalize(d).n) n
  // refract
  eta_inverted,          // 1 / eta, n2 / n1
  cos_sign,              // c = d.n instead of -d.n
  root_sign,             // + sqrt(...): the same as n taken the other way round
  eta_c_missing,         // (c - sqrt(...)) n: the eta of eta c lost
  root_of_cos,           // 1 - eta^2 c^2 under the root: cos where sin belongs
  root_eta_not_squared,  // 1 - eta (1 - c^2)
  tir_returns_d,         // d under total internal reflection
  tir_returns_nan,       // no check: the root of a negative number, NaN
  tir_returns_mirror,    // reflect(d, n) under total internal reflection
  tir_returns_zero,      // (0, 0, 0) under total internal reflection, as glm::refract returns
  tir_inverted,          // std::nullopt when 1 - eta^2 (1 - c^2) > 0, the test the wrong way
  root_c_not_squared,    // 1 - eta^2 (1 - c) under the root
  root_plus,             // 1 + eta^2 (1 - c^2) under the root
  root_of_sin_squared,   // eta^2 (1 - c^2) under the root: sin^2(theta2), the 1 - left out
  root_not_taken,        // (eta c - (1 - eta^2 (1 - c^2))) n: the sqrt left out
  eta_d_missing,         // ... n + d: the eta of eta d lost
  d_sign,                // ... n - eta d
  n_d_swapped,           // (eta c - sqrt(...)) d + eta n: the two vectors in each other's place
  sin_sign,              // 1 - eta^2 (1 + c^2) under the root: sin^2 = 1 + c^2, a sign
  // lit
  shadow_not_unit,       // {point, light_centre - point}
  shadow_reversed,       // {point, normalize(point - light_centre)}
  shadow_from_origin,    // {point, normalize(light_centre)}: aimed as seen from (0, 0, 0)
  shadow_from_light,     // {light_centre, normalize(point - light_centre)}
  lit_when_nothing_hit,  // !hit || *hit == light
  lit_when_any_hit,      // hit.has_value()
  lit_inverted,          // !(hit && *hit == light)
  lit_not_light,         // hit && *hit != light
  lit_only_nothing,      // !hit
  shadow_at_light,       // {light_centre, normalize(light_centre - point)}
  shadow_sum,            // {point, normalize(light_centre + point)}: + where - belongs
  // shade
  kl_missing,      // no kl S
  kl_untinted,     // kl instead of kl S
  kd_untinted,     // kd incoming instead of kd S incoming
  kd_no_incoming,  // kd S: the light arriving ignored
  kd_added,        // kd (S + incoming)
  ks_missing,      // no ks CS
  kt_missing,      // no kt CT
  ks_tinted,       // ks S CS
  kt_tinted,       // kt S CT
  cs_ct_swapped,   // ks CT + kt CS
  kt_with_ks,      // ks CT instead of kt CT
  ks_as_kd,        // kd CS instead of ks CS
  kt_as_kd,        // kd CT instead of kt CT
  kd_as_ks,        // ks S incoming instead of kd S incoming
  kl_as_kd,        // kd S instead of kl S
  kl_lit,          // kl S incoming instead of kl S
  kd_s_squared,    // kd S S incoming
};

inline std::string hint_of(Slip s) {
  const std::string reflection = "see docs/06_minimal_tracer.md#exercise-1-reflection";
  const std::string refraction = "see docs/06_minimal_tracer.md#exercise-2-refraction";
  const std::string shadow = "see docs/06_minimal_tracer.md#exercise-3-the-shadow-test";
  const std::string shading = "see docs/06_minimal_tracer.md#exercise-4-the-shading-formula";
  switch (s) {
    case Slip::none:
      return "";
    case Slip::reflect_sign:
      return "hint: your r is d + 2 (d.n) n: the sign of the normal part is wrong. The mirror "
             "keeps d's part along the surface and turns the part along n round, "
             "r = d - 2 (d.n) n; " +
             reflection;
    case Slip::reflect_half:
      return "hint: your r is d - (d.n) n, the part of d along the surface only: the factor 2 is "
             "lost. Taking (d.n) n away once leaves d_s; taking it away twice turns it round, "
             "r = d - 2 (d.n) n; " +
             reflection;
    case Slip::reflect_reversed:
      return "hint: your r is 2 (d.n) n - d, the mirror direction turned round (the form "
             "2 (n.l) n - l is for l pointing away from the surface, l = -d): r = d - 2 (d.n) n; " +
             reflection;
    case Slip::reflect_n_forgotten:
      return "hint: your r is d - 2 (d.n) without the n: glm subtracts a number from every "
             "component of a vector; the normal part is a vector, r = d - 2 (d.n) n; " +
             reflection;
    case Slip::reflect_normalized:
      return "hint: your r has unit length where d does not: reflection keeps the length, "
             "|r| = |d|; do not normalize r = d - 2 (d.n) n; " +
             reflection;
    case Slip::reflect_minus_abs:
      return "hint: your r is d - 2 |d.n| n: right only when n faces along d (d.n > 0), the "
             "normal part's sign wrong when d arrives against n. r = d - 2 (d.n) n as it stands "
             "works whichever way n faces; no abs and no flip; " +
             reflection;
    case Slip::reflect_abs:
      return "hint: your r is d + 2 |d.n| n: right only when n faces against d. "
             "r = d - 2 (d.n) n works whichever way n faces, (d.(-n))(-n) = (d.n) n; no abs and "
             "no flip; " +
             reflection;
    case Slip::eta_inverted:
      return "hint: your t is what 1 / eta gives: eta = n1 / n2 is already the index on d's side "
             "over the other, so use it as it is, t = eta d + (eta c - sqrt(1 - eta^2 (1 - c^2))) "
             "n (into glass from air eta < 1, the ray bends towards the normal); " +
             refraction;
    case Slip::cos_sign:
      return "hint: your t is what c = d.n gives: n faces against d, so d.n <= 0 and the cosine "
             "of the angle of incidence is c = -d.n >= 0; then t = eta d + (eta c - sqrt(1 - "
             "eta^2 (1 - c^2))) n; " +
             refraction;
    case Slip::root_sign:
      return "hint: your t is eta d + (eta c + sqrt(1 - eta^2 (1 - c^2))) n: the root enters with "
             "a minus, the refracted ray goes on through the surface, along -n (the same answer "
             "comes from n turned round: n already faces against d, do not flip it); " +
             refraction;
    case Slip::eta_c_missing:
      return "hint: your t is eta d + (c - sqrt(1 - eta^2 (1 - c^2))) n: the part along the "
             "surface scales by eta, t_s = eta (d + c n), so the factor is (eta c - sqrt(...)); " +
             refraction;
    case Slip::root_of_cos:
      return "hint: your root is sqrt(1 - eta^2 c^2): Snell's law scales the sine, "
             "sin^2(theta2) = eta^2 sin^2(theta1) = eta^2 (1 - c^2), so cos(theta2) = sqrt(1 - "
             "eta^2 (1 - c^2)); " +
             refraction;
    case Slip::root_eta_not_squared:
      return "hint: your root is sqrt(1 - eta (1 - c^2)): sin^2(theta2) = eta^2 sin^2(theta1), "
             "eta squared, so cos(theta2) = sqrt(1 - eta^2 (1 - c^2)); " +
             refraction;
    case Slip::tir_returns_d:
      return "hint: beyond the critical angle you return d: under total internal reflection, "
             "1 - eta^2 (1 - c^2) < 0, there is no refracted ray; return std::nullopt; " +
             refraction;
    case Slip::tir_returns_nan:
      return "hint: beyond the critical angle your t is NaN, the root of a negative number: test "
             "1 - eta^2 (1 - c^2) > 0 first and return std::nullopt when it fails (total internal "
             "reflection); " +
             refraction;
    case Slip::tir_returns_mirror:
      return "hint: beyond the critical angle you return the mirror direction: the tracer sends "
             "the reflected ray itself; refract returns std::nullopt there (no refracted ray, "
             "1 - eta^2 (1 - c^2) < 0); " +
             refraction;
    case Slip::tir_returns_zero:
      return "hint: beyond the critical angle your t is (0, 0, 0), what glm::refract returns "
             "there: under total internal reflection, 1 - eta^2 (1 - c^2) < 0, return "
             "std::nullopt; " +
             refraction;
    case Slip::shadow_not_unit:
      return "hint: your shadow ray's direction is light_centre - point, not unit: the ray is "
             "{point, normalize(light_centre - point)} (the contest's sphere test assumes |d| = 1, "
             "and TOL is then a distance); " +
             shadow;
    case Slip::shadow_reversed:
      return "hint: your shadow ray points away from the light, point - light_centre: it must "
             "head for the light, {point, normalize(light_centre - point)}; " +
             shadow;
    case Slip::shadow_from_origin:
      return "hint: your shadow ray heads along normalize(light_centre), the light as seen from "
             "the world's origin: from the point it is normalize(light_centre - point); " +
             shadow;
    case Slip::shadow_from_light:
      return "hint: your shadow ray starts at the light's centre: it starts at the point and "
             "heads for the light, {point, normalize(light_centre - point)}; " +
             shadow;
    case Slip::lit_when_nothing_hit:
      return "hint: you count a ray that hits nothing as lit: the ray is aimed at the light, so "
             "hitting nothing means it missed the light; lit is true only when first_hit answers "
             "the index `light`; " +
             shadow;
    case Slip::lit_when_any_hit:
      return "hint: you count any hit as lit: an object that is not the light, hit first, is in "
             "the way; lit is true only when first_hit answers the index `light`; " +
             shadow;
    case Slip::lit_inverted:
      return "hint: your answer is the opposite: lit is TRUE when the first hit is the light "
             "(nothing in the way), false otherwise; " +
             shadow;
    case Slip::kl_missing:
      return "hint: your C lacks the luminous term kl S, the light a surface sends by itself: "
             "C = kd S incoming + ks CS + kt CT + kl S; " +
             shading;
    case Slip::kl_untinted:
      return "hint: your luminous term is kl on every channel: a light sends its own colour, "
             "kl S (S = surface.colour); C = kd S incoming + ks CS + kt CT + kl S; " +
             shading;
    case Slip::kd_untinted:
      return "hint: your diffuse term is kd incoming, without the surface's colour: a surface "
             "reflects the light arriving in its own colour, kd S incoming (per channel); " +
             shading;
    case Slip::kd_no_incoming:
      return "hint: your diffuse term is kd S, without the light arriving at the point: it is "
             "kd S incoming, incoming = AMBIENT + sum_j lit(j) kl_j S_j max(0, N.L_j) (per "
             "channel); " +
             shading;
    case Slip::kd_added:
      return "hint: your diffuse term is kd (S + incoming): colours of light and surface "
             "multiply, per channel, kd S incoming; " +
             shading;
    case Slip::ks_missing:
      return "hint: your C lacks the mirror term ks CS, the colour the reflected ray brings back: "
             "C = kd S incoming + ks CS + kt CT + kl S; " +
             shading;
    case Slip::kt_missing:
      return "hint: your C lacks the glass term kt CT, the colour the refracted ray brings back: "
             "C = kd S incoming + ks CS + kt CT + kl S; " +
             shading;
    case Slip::ks_tinted:
      return "hint: your mirror term is ks S CS: in the contest's formula a mirror does not tint, "
             "it is ks CS; C = kd S incoming + ks CS + kt CT + kl S; " +
             shading;
    case Slip::kt_tinted:
      return "hint: your glass term is kt S CT: in the contest's formula glass does not tint, it "
             "is kt CT; C = kd S incoming + ks CS + kt CT + kl S; " +
             shading;
    case Slip::cs_ct_swapped:
      return "hint: your C has ks CT + kt CS, reflected and transmitted swapped: CS = "
             "`reflected` goes with ks, CT = `transmitted` with kt; " +
             shading;
    case Slip::reflect_dot_dd:
      return "hint: your r is d - 2 (d.d) n, d.d where d.n belongs: the normal part of d is "
             "(d.n) n, r = d - 2 (d.n) n; " +
             reflection;
    case Slip::reflect_d_n_swapped:
      return "hint: your r is n - 2 (d.n) d, d and n swapped: the part of d along n turns "
             "round, r = d - 2 (d.n) n; " +
             reflection;
    case Slip::reflect_along_d:
      return "hint: your r is d - 2 (d.n) d, the normal part taken along d: it is along n, "
             "r = d - 2 (d.n) n; " +
             reflection;
    case Slip::reflect_unit_d_dot:
      return "hint: your r is d - 2 (normalize(d).n) n, d normalized in the dot product only: for "
             "|d| != 1 the normal part is (d.n) n with d as it is, r = d - 2 (d.n) n; " +
             reflection;
    case Slip::tir_inverted:
      return "hint: your refract returns std::nullopt where 1 - eta^2 (1 - c^2) > 0 (and NaN "
             "beyond the critical angle): the test of total internal reflection is the wrong way "
             "round, std::nullopt only when 1 - eta^2 (1 - c^2) < 0; " +
             refraction;
    case Slip::root_c_not_squared:
      return "hint: your root is sqrt(1 - eta^2 (1 - c)), c not squared: sin^2(theta1) = 1 - c^2, "
             "so cos(theta2) = sqrt(1 - eta^2 (1 - c^2)); " +
             refraction;
    case Slip::root_plus:
      return "hint: your root is sqrt(1 + eta^2 (1 - c^2)), a sign: cos^2(theta2) = 1 - "
             "sin^2(theta2) = 1 - eta^2 (1 - c^2); " +
             refraction;
    case Slip::root_of_sin_squared:
      return "hint: your root is sqrt(eta^2 (1 - c^2)) = sin(theta2), the 1 - left out: "
             "cos(theta2) = sqrt(1 - eta^2 (1 - c^2)); " +
             refraction;
    case Slip::root_not_taken:
      return "hint: your t is eta d + (eta c - (1 - eta^2 (1 - c^2))) n, the sqrt left out: "
             "(1 - eta^2 (1 - c^2)) is cos^2(theta2), t = eta d + (eta c - sqrt(1 - eta^2 (1 - "
             "c^2))) n; " +
             refraction;
    case Slip::eta_d_missing:
      return "hint: your t is d + (eta c - sqrt(1 - eta^2 (1 - c^2))) n, the eta of eta d lost: "
             "the part along the surface scales by eta, t = eta d + (eta c - sqrt(...)) n; " +
             refraction;
    case Slip::d_sign:
      return "hint: your t is -eta d + (eta c - sqrt(1 - eta^2 (1 - c^2))) n, a sign: t = eta d + "
             "(eta c - sqrt(1 - eta^2 (1 - c^2))) n; " +
             refraction;
    case Slip::n_d_swapped:
      return "hint: your t is (eta c - sqrt(1 - eta^2 (1 - c^2))) d + eta n, d and n in each "
             "other's place: t = eta d + (eta c - sqrt(1 - eta^2 (1 - c^2))) n, eta scales d (the "
             "part along the surface), the bracket multiplies n; " +
             refraction;
    case Slip::sin_sign:
      return "hint: your root is sqrt(1 - eta^2 (1 + c^2)), a sign in sin^2(theta1): sin^2 = 1 - "
             "c^2, so cos(theta2) = sqrt(1 - eta^2 (1 - c^2)); with + you see total internal "
             "reflection where there is none; " +
             refraction;
    case Slip::shadow_sum:
      return "hint: your shadow ray heads along normalize(light_centre + point): the way from "
             "the point to the light is the difference, normalize(light_centre - point); " +
             shadow;
    case Slip::lit_not_light:
      return "hint: you count a hit of another object as lit and the light itself as a shadow "
             "(!= for ==): lit is true only when first_hit answers the index `light`; " +
             shadow;
    case Slip::lit_only_nothing:
      return "hint: you count only a ray that hits nothing as lit: the ray is aimed at the light, "
             "so it hits the light when nothing is in the way; lit is true when first_hit answers "
             "the index `light`; " +
             shadow;
    case Slip::shadow_at_light:
      return "hint: your shadow ray starts at light_centre (its direction is right): it starts at "
             "the point, {point, normalize(light_centre - point)}; " +
             shadow;
    case Slip::ks_as_kd:
      return "hint: your mirror term is kd CS, kd where ks belongs: each term has its own "
             "coefficient, C = kd S incoming + ks CS + kt CT + kl S; " +
             shading;
    case Slip::kt_as_kd:
      return "hint: your glass term is kd CT, kd where kt belongs: each term has its own "
             "coefficient, C = kd S incoming + ks CS + kt CT + kl S; " +
             shading;
    case Slip::kd_as_ks:
      return "hint: your diffuse term is ks S incoming, ks where kd belongs: each term has its "
             "own coefficient, C = kd S incoming + ks CS + kt CT + kl S; " +
             shading;
    case Slip::kl_as_kd:
      return "hint: your luminous term is kd S, kd where kl belongs: each term has its own "
             "coefficient, C = kd S incoming + ks CS + kt CT + kl S; " +
             shading;
    case Slip::kl_lit:
      return "hint: your luminous term is kl S incoming: a light shines by itself, whatever "
             "arrives at it, kl S; C = kd S incoming + ks CS + kt CT + kl S; " +
             shading;
    case Slip::kd_s_squared:
      return "hint: your diffuse term is kd S S incoming, S twice: kd S incoming; C = kd S "
             "incoming + ks CS + kt CT + kl S; " +
             shading;
    case Slip::kt_with_ks:
      return "hint: your glass term is ks CT: its coefficient is kt (transmitted), "
             "C = kd S incoming + ks CS + kt CT + kl S; " +
             shading;
  }
  return "";
}

// --- Exercise 1 ------------------------------------------------------------------------------
inline vec3 model_reflect(const vec3& d, const vec3& n, Slip s) {
  const real dn = glm::dot(d, n);
  switch (s) {
    case Slip::reflect_sign:
      return d + (2 * dn) * n;
    case Slip::reflect_half:
      return d - dn * n;
    case Slip::reflect_reversed:
      return (2 * dn) * n - d;
    case Slip::reflect_n_forgotten:
      return d - vec3(2 * dn);
    case Slip::reflect_normalized:
      return glm::normalize(d - (2 * dn) * n);
    case Slip::reflect_abs:
      return d + (2 * std::abs(dn)) * n;
    case Slip::reflect_minus_abs:
      return d - (2 * std::abs(dn)) * n;
    case Slip::reflect_dot_dd:
      return d - (2 * glm::dot(d, d)) * n;
    case Slip::reflect_d_n_swapped:
      return n - (2 * dn) * d;
    case Slip::reflect_along_d:
      return d - (2 * dn) * d;
    case Slip::reflect_unit_d_dot:
      return d - (2 * glm::dot(glm::normalize(d), n)) * n;
    default:
      return d - (2 * dn) * n;
  }
}
inline const std::vector<Slip> k_reflect_slips = {
    Slip::reflect_sign,        Slip::reflect_half,       Slip::reflect_reversed,
    Slip::reflect_n_forgotten, Slip::reflect_normalized, Slip::reflect_abs,
    Slip::reflect_minus_abs,   Slip::reflect_dot_dd,     Slip::reflect_d_n_swapped,
    Slip::reflect_along_d,     Slip::reflect_unit_d_dot};

// --- Exercise 2 ------------------------------------------------------------------------------
inline std::optional<vec3> model_refract(const vec3& d, const vec3& n, real eta, Slip s) {
  if (s == Slip::eta_inverted) eta = 1 / eta;
  const real c = s == Slip::cos_sign ? glm::dot(d, n) : -glm::dot(d, n);
  const real sin_in_squared = 1 - c * c;
  real k = 1 - eta * eta * sin_in_squared;
  if (s == Slip::root_of_cos) k = 1 - eta * eta * c * c;
  if (s == Slip::root_eta_not_squared) k = 1 - eta * sin_in_squared;
  if (s == Slip::root_c_not_squared) k = 1 - eta * eta * (1 - c);
  if (s == Slip::root_plus) k = 1 + eta * eta * sin_in_squared;
  if (s == Slip::sin_sign) k = 1 - eta * eta * (1 + c * c);
  if (s == Slip::root_of_sin_squared) k = eta * eta * sin_in_squared;
  if (s == Slip::tir_inverted) {
    if (k > 0) return std::nullopt;
    return (eta * c - std::sqrt(k)) * n + eta * d;  // the root of a negative number: NaN
  }
  if (!(k > 0)) {
    if (s == Slip::tir_returns_d) return d;
    if (s == Slip::tir_returns_mirror) return d - (2 * glm::dot(d, n)) * n;
    if (s == Slip::tir_returns_zero) return vec3(0);
    if (s != Slip::tir_returns_nan) return std::nullopt;
  }
  const real root = std::sqrt(k);
  if (s == Slip::root_sign) return (eta * c + root) * n + eta * d;
  if (s == Slip::eta_c_missing) return (c - root) * n + eta * d;
  if (s == Slip::root_not_taken) return (eta * c - k) * n + eta * d;
  if (s == Slip::eta_d_missing) return (eta * c - root) * n + d;
  if (s == Slip::d_sign) return (eta * c - root) * n - eta * d;
  if (s == Slip::n_d_swapped) return (eta * c - root) * d + eta * n;
  return (eta * c - root) * n + eta * d;
}
inline const std::vector<Slip> k_refract_slips = {
    Slip::eta_inverted,     Slip::cos_sign,
    Slip::root_sign,        Slip::eta_c_missing,
    Slip::root_of_cos,      Slip::root_eta_not_squared,
    Slip::tir_returns_d,    Slip::tir_returns_mirror,
    Slip::tir_returns_zero, Slip::tir_returns_nan,
    Slip::tir_inverted,     Slip::root_c_not_squared,
    Slip::root_plus,        Slip::root_of_sin_squared,
    Slip::root_not_taken,   Slip::eta_d_missing,
    Slip::d_sign,           Slip::n_d_swapped,
    Slip::sin_sign};

// --- Exercise 3 ------------------------------------------------------------------------------
inline bool model_lit(const vec3& point, const vec3& centre, std::size_t light,
                      const FirstHit& first_hit, Slip s) {
  Ray ray{point, glm::normalize(centre - point)};
  if (s == Slip::shadow_not_unit) ray.direction = centre - point;
  if (s == Slip::shadow_reversed) ray.direction = glm::normalize(point - centre);
  if (s == Slip::shadow_from_origin) ray.direction = glm::normalize(centre);
  if (s == Slip::shadow_from_light) ray = {centre, glm::normalize(point - centre)};
  if (s == Slip::shadow_at_light) ray.origin = centre;
  if (s == Slip::shadow_sum) ray.direction = glm::normalize(centre + point);
  const std::optional<std::size_t> hit = first_hit(ray);
  if (s == Slip::lit_when_nothing_hit) return !hit || *hit == light;
  if (s == Slip::lit_when_any_hit) return hit.has_value();
  if (s == Slip::lit_inverted) return !(hit && *hit == light);
  if (s == Slip::lit_not_light) return hit && *hit != light;
  if (s == Slip::lit_only_nothing) return !hit;
  return hit && *hit == light;
}
// The answer's logic first: a model of the ray alone reproduces a wrong answer only where the
// ray changes it, and from inside the light (shadow_from_light) every ray hits the light.
inline const std::vector<Slip> k_lit_slips = {Slip::lit_inverted,      Slip::lit_when_nothing_hit,
                                              Slip::lit_when_any_hit,  Slip::lit_not_light,
                                              Slip::lit_only_nothing,  Slip::shadow_not_unit,
                                              Slip::shadow_reversed,   Slip::shadow_from_origin,
                                              Slip::shadow_from_light, Slip::shadow_at_light,
                                              Slip::shadow_sum};

// --- Exercise 4 ------------------------------------------------------------------------------
inline radiance model_shade(const Surface& surface, const radiance& incoming,
                            const radiance& reflected, const radiance& transmitted, Slip s) {
  const radiance& colour = surface.colour;
  radiance luminous = surface.kl * colour;
  radiance diffuse = surface.kd * (incoming * colour);
  radiance specular = surface.ks * reflected;
  radiance glass = surface.kt * transmitted;
  switch (s) {
    case Slip::kl_missing:
      luminous = radiance(0);
      break;
    case Slip::kl_untinted:
      luminous = radiance(surface.kl);
      break;
    case Slip::kd_untinted:
      diffuse = surface.kd * incoming;
      break;
    case Slip::kd_no_incoming:
      diffuse = surface.kd * colour;
      break;
    case Slip::kd_added:
      diffuse = surface.kd * (incoming + colour);
      break;
    case Slip::ks_missing:
      specular = radiance(0);
      break;
    case Slip::kt_missing:
      glass = radiance(0);
      break;
    case Slip::ks_tinted:
      specular = surface.ks * (reflected * colour);
      break;
    case Slip::kt_tinted:
      glass = surface.kt * (transmitted * colour);
      break;
    case Slip::cs_ct_swapped:
      specular = surface.ks * transmitted;
      glass = surface.kt * reflected;
      break;
    case Slip::kt_with_ks:
      glass = surface.ks * transmitted;
      break;
    case Slip::ks_as_kd:
      specular = surface.kd * reflected;
      break;
    case Slip::kt_as_kd:
      glass = surface.kd * transmitted;
      break;
    case Slip::kd_as_ks:
      diffuse = surface.ks * (incoming * colour);
      break;
    case Slip::kl_as_kd:
      luminous = surface.kd * colour;
      break;
    case Slip::kl_lit:
      luminous = surface.kl * (incoming * colour);
      break;
    case Slip::kd_s_squared:
      diffuse = surface.kd * (incoming * colour * colour);
      break;
    default:
      break;
  }
  return luminous + diffuse + specular + glass;
}
inline const std::vector<Slip> k_shade_slips = {
    Slip::kl_missing,  Slip::kl_untinted,   Slip::kd_untinted, Slip::kd_no_incoming,
    Slip::kd_added,    Slip::ks_missing,    Slip::kt_missing,  Slip::ks_tinted,
    Slip::kt_tinted,   Slip::cs_ct_swapped, Slip::kt_with_ks,  Slip::ks_as_kd,
    Slip::kt_as_kd,    Slip::kd_as_ks,      Slip::kl_as_kd,    Slip::kl_lit,
    Slip::kd_s_squared};

// --- Diagnosis -------------------------------------------------------------------------------
// The hint of the first slip for which `reproduces(slip)` holds (it gives your answers on all
// of a test's cases), else `otherwise`.
inline std::string explain(const std::vector<Slip>& slips,
                           const std::function<bool(Slip)>& reproduces,
                           const std::string& otherwise) {
  std::vector<rt::test::Mistake<bool>> mistakes;
  for (const Slip s : slips)
    mistakes.push_back({"", [&reproduces, s] { return reproduces(s); }, hint_of(s)});
  return rt::test::diagnose<bool>([](bool yes) { return yes; }, mistakes, otherwise);
}

// A model "reproduces" an answer when they agree to this, relative: loose against the order of
// operations (a few ulps), tight against the other mistakes (which differ by 1e-3 or more on
// the tests' general values).
constexpr real k_model_tolerance = 1e-9;

inline bool same(const vec3& a, const vec3& b) {
  const bool a_nan = std::isnan(a.x + a.y + a.z), b_nan = std::isnan(b.x + b.y + b.z);
  if (a_nan || b_nan) return a_nan && b_nan;
  return rt::test::relative_distance(a, b) <= k_model_tolerance;
}
inline bool same(const std::optional<vec3>& a, const std::optional<vec3>& b) {
  if (a.has_value() != b.has_value()) return false;
  return !a || same(*a, *b);
}

// --- What a wrong answer is made of, when no model reproduces it ----------------------------
// (a could be shared: a vector written in a basis of the inputs, and a linear fit of named terms)

// v = a x + b y in the plane of x and y (least squares); nullopt when x and y are (nearly)
// parallel or v leaves their plane.
struct InPlane {
  real a, b;
};
// x and y count as parallel when sin^2 of their angle (det / (x.x y.y)) is below this: the
// fit's 1 / det would amplify rounding past k_model_tolerance.
constexpr real k_parallel_sin2 = 1e-6;
inline std::optional<InPlane> in_plane(const vec3& v, const vec3& x, const vec3& y) {
  const real xx = glm::dot(x, x), xy = glm::dot(x, y), yy = glm::dot(y, y);
  const real det = xx * yy - xy * xy;
  if (!(det > k_parallel_sin2 * xx * yy) || std::isnan(v.x + v.y + v.z)) return std::nullopt;
  const InPlane p{(yy * glm::dot(x, v) - xy * glm::dot(y, v)) / det,
                  (xx * glm::dot(y, v) - xy * glm::dot(x, v)) / det};
  if (rt::test::relative_distance(p.a * x + p.b * y, v) > k_model_tolerance) return std::nullopt;
  return p;
}
inline bool near_value(real a, real b) {
  return std::abs(a - b) <= k_model_tolerance * std::max(real(1), std::abs(b));
}

// A wrong r = a d + b n against a = 1, b = -2 (d.n): which part is wrong, and b in units of d.n.
inline std::string reflect_shape(const vec3& d, const vec3& n, const vec3& got) {
  const real dn = glm::dot(d, n);
  const std::optional<InPlane> p = in_plane(got, d, n);
  if (!p)
    return "your r is not in the plane of d and n (r.(d x n) = " +
           num(glm::dot(got, glm::cross(d, n))) + "): r = d - 2 (d.n) n is a sum of d and n; ";
  std::string says = "your r = a d + b n with a = " + num(p->a) + ", b = " + num(p->b) + " = " +
                     num(p->b / dn) + " (d.n), where r = d - 2 (d.n) n has a = 1, b = -2 (d.n)";
  if (near_value(p->a, 1))
    says += ": the part along d is right, the part along n is not";
  else if (near_value(p->b, -2 * dn))
    says += ": the part along n is right, the part along d is not";
  return says + "; ";
}

// A wrong t = a d + b n against a = eta, b = eta c - cos(theta2): which part is wrong, and the
// cos(theta2) your b implies.
inline std::string refract_shape(const vec3& d, const vec3& n, real eta,
                                 const std::optional<vec3>& got) {
  const real c = -glm::dot(d, n), k = 1 - eta * eta * (1 - c * c);
  if (!got)
    return k > 0 ? "you return std::nullopt where 1 - eta^2 (1 - c^2) = " + num(k) +
                       " > 0: there is a refracted ray; "
                 : "";
  const std::optional<InPlane> p = in_plane(*got, d, n);
  if (!p) return "";
  std::string says = "your t = a d + b n with a = " + num(p->a) + ", b = " + num(p->b) +
                     ", where t has a = eta = " + num(eta) +
                     ", b = eta c - cos(theta2) = " + num(eta * c - std::sqrt(k));
  if (near_value(p->a, eta))
    says += ": the part along d is right; your b means cos(theta2) = eta c - b = " +
            num(eta * c - p->b) + " where sqrt(1 - eta^2 (1 - c^2)) = " + num(std::sqrt(k));
  else if (near_value(p->b, eta * c - std::sqrt(k)))
    says += ": the part along n is right, the part along d is not";
  return says + "; ";
}

// A colour C fitted, over many cases and the three channels, as a sum of named terms
// (coefficient times product of colours): what your C is made of against the formula's terms.
struct ShadeInputs {
  Surface surface;
  radiance incoming, cs, ct;
};
// A pivot of the normal equations below this is taken for a singular system (terms that are
// not independent over the cases): their entries are of unit size, sums of many products.
constexpr real k_singular_pivot = 1e-12;
// A fitted coefficient below this is a term left out: far above the fit's rounding on an
// absent term, far below the formula's coefficients (the surfaces' k's are 0.05 or more).
constexpr real k_absent_coefficient = 1e-7;
inline std::string shade_terms(const std::vector<ShadeInputs>& in,
                               const std::vector<radiance>& got) {
  struct Factor {
    const char* name;
    std::function<real(const ShadeInputs&)> k;
  };
  struct Colour {
    const char* name;
    std::function<radiance(const ShadeInputs&)> c;
  };
  const std::vector<Factor> ks = {{"", [](const ShadeInputs&) { return real(1); }},
                                  {"kd", [](const ShadeInputs& i) { return i.surface.kd; }},
                                  {"ks", [](const ShadeInputs& i) { return i.surface.ks; }},
                                  {"kt", [](const ShadeInputs& i) { return i.surface.kt; }},
                                  {"kl", [](const ShadeInputs& i) { return i.surface.kl; }}};
  const std::vector<Colour> cs = {
      {"1", [](const ShadeInputs&) { return radiance(1); }},
      {"S", [](const ShadeInputs& i) { return i.surface.colour; }},
      {"incoming", [](const ShadeInputs& i) { return i.incoming; }},
      {"CS", [](const ShadeInputs& i) { return i.cs; }},
      {"CT", [](const ShadeInputs& i) { return i.ct; }},
      {"S incoming", [](const ShadeInputs& i) { return i.surface.colour * i.incoming; }},
      {"S CS", [](const ShadeInputs& i) { return i.surface.colour * i.cs; }},
      {"S CT", [](const ShadeInputs& i) { return i.surface.colour * i.ct; }},
      {"S S incoming",
       [](const ShadeInputs& i) { return i.surface.colour * i.surface.colour * i.incoming; }}};
  std::vector<std::string> names;
  std::vector<std::vector<real>> columns;  // one per term: its value on every case and channel
  for (const Factor& k : ks)
    for (const Colour& c : cs) {
      names.push_back(std::string(k.name) + (k.name[0] && c.name[0] != '1' ? " " : "") +
                      (c.name[0] == '1' && k.name[0] ? "" : c.name));
      std::vector<real> column;
      for (const ShadeInputs& i : in)
        for (int ch = 0; ch < 3; ++ch) column.push_back(k.k(i) * c.c(i)[ch]);
      columns.push_back(column);
    }
  const std::size_t m = columns.size(), rows = in.size() * 3;
  if (rows < 2 * m) return "";
  // Normal equations, solved by Gaussian elimination with partial pivoting.
  std::vector<std::vector<real>> a(m, std::vector<real>(m + 1, 0));
  for (std::size_t p = 0; p < m; ++p) {
    for (std::size_t q = 0; q < m; ++q)
      for (std::size_t r = 0; r < rows; ++r) a[p][q] += columns[p][r] * columns[q][r];
    for (std::size_t r = 0; r < rows; ++r) a[p][m] += columns[p][r] * got[r / 3][int(r % 3)];
  }
  for (std::size_t p = 0; p < m; ++p) {
    std::size_t best = p;
    for (std::size_t q = p + 1; q < m; ++q)
      if (std::abs(a[q][p]) > std::abs(a[best][p])) best = q;
    std::swap(a[p], a[best]);
    if (!(std::abs(a[p][p]) > k_singular_pivot)) return "";
    for (std::size_t q = 0; q < m; ++q)
      if (q != p) {
        const real f = a[q][p] / a[p][p];
        for (std::size_t r = p; r <= m; ++r) a[q][r] -= f * a[p][r];
      }
  }
  std::vector<real> coefficient(m);
  for (std::size_t p = 0; p < m; ++p) coefficient[p] = a[p][m] / a[p][p];
  for (std::size_t r = 0; r < rows; ++r) {
    real fitted = 0;
    for (std::size_t p = 0; p < m; ++p) fitted += coefficient[p] * columns[p][r];
    if (!near_value(fitted, got[r / 3][int(r % 3)])) return "";  // not a sum of these terms
  }
  const std::vector<std::string> formula = {"kd S incoming", "ks CS", "kt CT", "kl S"};
  std::string yours, missing, extra;
  for (std::size_t p = 0; p < m; ++p) {
    const real k = std::abs(coefficient[p]) < k_absent_coefficient ? 0 : coefficient[p];
    const bool in_formula = std::find(formula.begin(), formula.end(), names[p]) != formula.end();
    if (k != 0) {
      const std::string term = (near_value(k, 1) ? "" : num(k) + " ") + names[p];
      yours += (yours.empty() ? "" : " + ") + term;
      if (!in_formula || !near_value(k, 1)) extra += (extra.empty() ? "" : ", ") + term;
    }
    if (in_formula && !near_value(k, 1) && k == 0)
      missing += (missing.empty() ? "" : ", ") + names[p];
  }
  return "your C is " + (yours.empty() ? std::string("0") : yours) + " on every case" +
         (missing.empty() ? "" : "; missing: " + missing) +
         (extra.empty() ? "" : "; not in the formula: " + extra) + "; ";
}

inline std::string show(const std::optional<vec3>& t) {
  return t ? str(*t) + " (|t| = " + num(glm::length(*t)) + ")" : std::string("std::nullopt");
}
inline std::string show(const std::optional<std::size_t>& hit) {
  return hit ? "object " + std::to_string(*hit) : std::string("nothing");
}
inline std::string show(const Surface& s) {
  return "S = " + str(s.colour) + ", kd = " + num(s.kd) + ", ks = " + num(s.ks) +
         ", kt = " + num(s.kt) + ", kl = " + num(s.kl);
}

// --- Which exercise a picture comes from -----------------------------------------------------
// The tracers' pictures follow from the four exercises. A test of whole pictures that fails
// asks each exercise's function, on a few general cases, for what the page's formula gives
// (the models above without a slip), and names the first that answers otherwise, with the
// hint its cases show; when all four agree, `otherwise` (the property the tracer fails).
inline std::string which_exercise(const std::string& otherwise) {
  const auto from = [](const std::string& function, const std::string& hint) {
    const std::string tag = "hint: ";
    return tag + "this picture follows from your " + function +
           ", which answers otherwise than the page's formula (its own tests say more):\n  " +
           (hint.rfind(tag, 0) == 0 ? hint.substr(tag.size()) : hint);
  };
  // Exercise 1: d against n and along it.
  const vec3 n = glm::normalize(vec3(0.36, -0.48, 0.8));
  const vec3 d = glm::normalize(vec3(0.3, 0.5, -0.9));  // d.n < 0
  const std::vector<std::pair<vec3, vec3>> reflections = {{d, n}, {-d, n}, {1.7 * d, -n}};
  const auto reflect_is = [&](Slip s) {
    for (const auto& [dd, nn] : reflections)
      if (!same(reflect(dd, nn), model_reflect(dd, nn, s))) return false;
    return true;
  };
  if (!reflect_is(Slip::none))
    return from("reflect() (exercise 1)",
                explain(k_reflect_slips, reflect_is,
                        "hint: r = d - 2 (d.n) n; see "
                        "docs/06_minimal_tracer.md#exercise-1-reflection"));
  // Exercise 2: into glass, out of it, and beyond the critical angle.
  const vec3 grazing = glm::normalize(glm::normalize(glm::cross(n, d)) - 0.2 * n);
  const std::vector<std::pair<vec3, real>> refractions = {
      {d, 1 / 1.37}, {d, 1.37}, {grazing, 1.37}};
  const auto refract_is = [&](Slip s) {
    for (const auto& [dd, eta] : refractions)
      if (!same(refract(dd, n, eta), model_refract(dd, n, eta, s))) return false;
    return true;
  };
  if (!refract_is(Slip::none))
    return from("refract() (exercise 2)",
                explain(k_refract_slips, refract_is,
                        "hint: t = eta d + (eta c - sqrt(1 - eta^2 (1 - c^2))) n, c = -d.n; see "
                        "docs/06_minimal_tracer.md#exercise-2-refraction"));
  // Exercise 3: the ray lit() asks first_hit for, and its answer for each thing hit first.
  const vec3 point(0.25, -1.5, 2), centre(3, 4.5, -1);
  const std::size_t light = 2;
  for (const std::optional<std::size_t>& first :
       {std::optional<std::size_t>(light), std::optional<std::size_t>(0),
        std::optional<std::size_t>()}) {
    std::optional<Ray> asked;
    const FirstHit first_hit = [&](const Ray& ray) {
      asked = ray;
      return first;
    };
    const bool got = lit(point, centre, light, first_hit);
    const bool right_ray = asked && same(asked->origin, point) &&
                           same(asked->direction, glm::normalize(centre - point));
    if (got != (first == light) || !right_ray) {
      const auto lit_is = [&](Slip s) {
        std::optional<Ray> model_asked;
        const FirstHit model_hit = [&](const Ray& ray) {
          model_asked = ray;
          return first;
        };
        const bool model = model_lit(point, centre, light, model_hit, s);
        return model == got && model_asked.has_value() == asked.has_value() &&
               (!asked || (same(model_asked->origin, asked->origin) &&
                           same(model_asked->direction, asked->direction)));
      };
      return from("lit() (exercise 3)",
                  explain(k_lit_slips, lit_is,
                          "hint: lit asks first_hit for {point, normalize(light_centre - "
                          "point)} and is true when it answers `light`; see "
                          "docs/06_minimal_tracer.md#exercise-3-the-shadow-test"));
    }
  }
  // Exercise 4: a general surface, and surfaces with one coefficient 0, whose term the
  // specialised tracer leaves out (it traces no ray for it and passes black).
  const radiance incoming(0.7, 0.45, 0.3), reflected(0.2, 0.55, 0.35), transmitted(0.6, 0.1, 0.4);
  const radiance colour(0.9, 0.6, 0.25);
  const std::vector<Surface> surfaces = {{colour, 0.5, 0.3, 0.15, 0.05},
                                         {colour, 0.6, 0.3, 0, 0},
                                         {colour, 0.7, 0, 0.2, 0},
                                         {colour, 0, 0.4, 0.5, 0.1}};
  const auto shade_is = [&](Slip s) {
    for (const Surface& surface : surfaces)
      if (!same(shade(surface, incoming, reflected, transmitted),
                model_shade(surface, incoming, reflected, transmitted, s)))
        return false;
    return true;
  };
  if (!shade_is(Slip::none))
    return from("shade() (exercise 4)",
                explain(k_shade_slips, shade_is,
                        "hint: C = kd S incoming + ks CS + kt CT + kl S; see "
                        "docs/06_minimal_tracer.md#exercise-4-the-shading-formula"));
  return otherwise;
}

}  // namespace rt::ch06_test
