#pragma once
// Chapter 05's localising diagnoses: when no model of a typical mistake reproduces an answer,
// these say precisely WHAT is wrong, in the page's notation (docs/05_triangle_barycentric.md):
// which weight is wrong and which are right, how a wrong weight relates to the right ones (a
// common factor, another weight, a sign), which of a hit's outputs are wrong, and which
// sub-set of the rays fails (from the front, from the back, beyond which edge). They could be
// shared with other chapters whose exercises return weights.
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "rt/hit.h"
#include "support/hit_outputs.h"
#include "support/rt_test.h"

namespace rt::test::ch05 {

// Two weights agree when they differ by this much (absolute: weights are of size about 1 in
// the tests that use this, and a correct code differs by a few ulps).
constexpr real k_weight_match = 1e-9;

inline bool weight_near(real x, real y) {
  return std::abs(x - y) <= k_weight_match * std::max(real(1), std::abs(y));
}

// How a set of weights is written in one exercise: the names of the three, each one's formula,
// and what a common factor or a sign on all three says there.
struct WeightNotation {
  std::array<std::string, 3> names;     // "alpha", "beta", "gamma"
  std::array<std::string, 3> formulas;  // "alpha = area(p, b, c) / area(a, b, c)"
  std::string negated;  // why all three come out negated (every cause giving those numbers)
  std::string scaled;   // why all three come out k times the right ones
  std::string see;      // "; see docs/...#..."
};

// "alpha", "alpha and beta", "alpha, beta and gamma".
inline std::string list_of(const std::vector<std::string>& names) {
  std::string text;
  for (std::size_t i = 0; i < names.size(); ++i)
    text += (i == 0 ? "" : i + 1 == names.size() ? " and " : ", ") + names[i];
  return text;
}

// "times |n| = 4.2" or "divided by |n| = 4.2" when got is right times or over one of inputs.
inline std::string factor_of(real got, real right, const std::vector<Quantity>& inputs) {
  for (const Quantity& q : inputs) {
    if (!(q.value != 0) || !std::isfinite(q.value) || weight_near(q.value, 1) || right == 0)
      continue;
    if (weight_near(got, right * q.value)) return "times " + q.name + " = " + num(q.value);
    if (weight_near(got, right / q.value)) return "divided by " + q.name + " = " + num(q.value);
  }
  return "";
}

// What relates wrong weights `got` to the right ones, as a hint ("hint: ..."), or "" when
// nothing simple fits. Tried in this order: the right weights in another order; all three
// times one factor (named when it is one of `inputs`); exactly one weight wrong (and what it
// equals instead: 1, another weight, 1 - beta + gamma); two wrong, one right.
inline std::string weights_relation(const vec3& got, const vec3& right, const WeightNotation& w,
                                    const std::vector<Quantity>& inputs = {}) {
  if (!is_finite(got) || !is_finite(right)) return "";
  const auto& names = w.names;
  // Another order: a swap of two, or a rotation of all three.
  const std::array<std::array<int, 3>, 5> orders = {
      {{1, 0, 2}, {2, 1, 0}, {0, 2, 1}, {1, 2, 0}, {2, 0, 1}}};
  const bool distinct = !weight_near(right[0], right[1]) && !weight_near(right[1], right[2]) &&
                        !weight_near(right[0], right[2]);
  for (std::size_t which = 0; which < orders.size(); ++which) {
    const auto& o = orders[which];
    // A swap needs only its two weights to differ, a rotation all three.
    const int i = o[0] != 0 ? 0 : 1;
    const bool differ = which >= 3 ? distinct : !weight_near(right[i], right[o[i]]);
    if (!differ || !(weight_near(got[0], right[o[0]]) && weight_near(got[1], right[o[1]]) &&
                     weight_near(got[2], right[o[2]])))
      continue;
    std::vector<std::string> moved;
    for (int i = 0; i < 3; ++i)
      if (o[i] != i) moved.push_back(names[i]);
    const std::string order = "(" + names[o[0]] + ", " + names[o[1]] + ", " + names[o[2]] + ")";
    return "hint: your weights are the right ones in the order " + order + ": your " +
           list_of(moved) + (moved.size() == 2 ? " are swapped" : " are in the wrong places") +
           "; return them in the order of the corners a, b, c" + w.see;
  }
  // One factor on all three (0 where the right weight is 0).
  int largest = 0;
  for (int i = 1; i < 3; ++i)
    if (std::abs(right[i]) > std::abs(right[largest])) largest = i;
  if (right[largest] != 0) {
    const real k = got[largest] / right[largest];
    bool common = !weight_near(k, 1) && k != 0;  // all 0: looks_like says "zero"
    for (int i = 0; i < 3; ++i) common = common && weight_near(got[i], k * right[i]);
    if (common && weight_near(k, -1))
      return "hint: your weights are all the right ones negated (they sum to -1): " + w.negated +
             w.see;
    if (common) {
      std::string named;
      for (const Quantity& q : inputs) {
        if (!(q.value != 0) || !std::isfinite(q.value)) continue;
        if (weight_near(k, q.value))
          named = " = " + q.name + ": the factor " + q.name + " is in them";
        else if (weight_near(k, 1 / q.value))
          named = " = 1 / " + q.name + ": they are divided by " + q.name + " once too often";
        if (!named.empty()) break;
      }
      return "hint: your weights are all " + num(k) + " times the right ones" + named +
             " (they sum to " + num(got[0] + got[1] + got[2]) + ", not 1): " + w.scaled + w.see;
    }
  }
  std::vector<std::string> wrong, right_names;
  std::vector<int> wrong_index;
  for (int i = 0; i < 3; ++i) {
    if (weight_near(got[i], right[i])) {
      right_names.push_back(names[i]);
    } else {
      wrong.push_back(names[i]);
      wrong_index.push_back(i);
    }
  }
  if (wrong.size() == 1) {
    const int i = wrong_index[0], j = (i + 1) % 3, k = (i + 2) % 3;
    const std::string only = "hint: only your " + names[i] + " is wrong (" + list_of(right_names) +
                             " are right): your " + names[i] + " is " + num(got[i]) +
                             ", the right one " + num(right[i]);
    std::string relation;
    // Another weight says which only where the three differ and none is 0.
    const bool telling = distinct && right[0] != 0 && right[1] != 0 && right[2] != 0;
    if (weight_near(got[i], -right[i]))
      relation = ", the right one negated: its area has its corners in the other order";
    else if (!factor_of(got[i], right[i], inputs).empty())
      relation = ", yours is the right one " + factor_of(got[i], right[i], inputs);
    else if (weight_near(got[i], 1))
      relation = ", yours is 1: its numerator is the whole triangle's (p left out of it?)";
    else if (telling && (weight_near(got[i], right[j]) || weight_near(got[i], right[k])))
      relation = ", yours is the right " + names[weight_near(got[i], right[j]) ? j : k] +
                 ": it is computed with another weight's corners";
    else if (telling && (weight_near(got[i], -right[j]) || weight_near(got[i], -right[k])))
      relation = ", yours is the right " + names[weight_near(got[i], -right[j]) ? j : k] +
                 " negated: it is computed with another weight's corners";
    else if (weight_near(got[i], 1 - right[j] + right[k]) ||
             weight_near(got[i], 1 + right[j] - right[k]))
      relation = ", yours is 1 - " + names[weight_near(got[i], 1 - right[j] + right[k]) ? j : k] +
                 " + " + names[weight_near(got[i], 1 - right[j] + right[k]) ? k : j] +
                 ": a sign in " + names[i] + " = 1 - " + names[j] + " - " + names[k];
    return only + relation + ". " + w.formulas[i] + w.see;
  }
  if (wrong.size() == 2)
    return "hint: your " + list_of(wrong) + " are wrong, your " + right_names[0] +
           " is right (and your weights sum to " + num(got[0] + got[1] + got[2]) +
           "): " + w.formulas[wrong_index[0]] + ", " + w.formulas[wrong_index[1]] + w.see;
  return "";
}

// Which outputs of a hit are wrong and which are right, the weights included: "only your
// weights are wrong (t, point, normal and front_face are right)"; "" when all are right.
inline std::string which_outputs_wrong(const Hit& got, const Hit& expected, real tolerance) {
  std::vector<std::string> wrong, right;
  const std::vector<Output> outputs = wrong_outputs(got, expected, tolerance);
  for (Output o : {Output::t, Output::point, Output::normal, Output::front_face})
    (std::find(outputs.begin(), outputs.end(), o) == outputs.end() ? right : wrong)
        .push_back(output_name(o));
  (relative_distance(got.barycentric, expected.barycentric) <= tolerance ? right : wrong)
      .push_back("weights");
  if (wrong.empty()) return "";
  // "only" says that the rest is right; a longer list says which.
  const std::string rights =
      right.empty() || wrong.size() == 1
          ? ""
          : " (" + list_of(right) + (right.size() == 1 ? " is" : " are") + " right)";
  const bool plural = wrong.size() > 1 || wrong[0] == "weights";
  return (wrong.size() == 1 ? "only your " : "your ") + list_of(wrong) +
         (plural ? " are wrong" : " is wrong") + rights;
}

}  // namespace rt::test::ch05
