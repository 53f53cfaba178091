#pragma once
// hit_outputs.h: the outputs of a hit (rt::Hit) as the tests name and print them, for the models
// of typical mistakes of every chapter whose exercise returns an rt::HitResult.
#include <algorithm>
#include <string>
#include <vector>

#include "rt/hit.h"
#include "rt/interval.h"
#include "support/rt_test.h"

namespace rt::test {

// The outputs of a hit, in the order a diagnosis examines them.
enum class Output { hit_or_miss, t, point, normal, front_face };

inline const char* output_name(Output o) {
  switch (o) {
    case Output::hit_or_miss:
      return "hit or miss";
    case Output::t:
      return "t";
    case Output::point:
      return "point";
    case Output::normal:
      return "normal";
    case Output::front_face:
      return "front_face";
  }
  return "";
}

// "a miss", or every output in full precision.
inline std::string show(const HitResult& h) {
  if (!h) return "a miss";
  return "t = " + num(h->t) + ", p = " + str(h->point) + ", n = " + str(h->normal) +
         (h->front_face ? ", front_face" : ", not front_face");
}

// Only t and the output `o` in question, so that a message stays short.
inline std::string show(const HitResult& h, Output o) {
  if (!h) return "a miss";
  std::string text = "t = " + num(h->t);
  if (o == Output::point) text += ", p = " + str(h->point);
  if (o == Output::normal)
    text += ", n = " + str(h->normal) + " (|n| = " + num(glm::length(h->normal)) + ")";
  if (o == Output::front_face) text += h->front_face ? ", front_face true" : ", front_face false";
  return text;
}

// Which outputs of a hit are wrong and which are right, so that a hint can say "only your
// point is wrong" when no model explains it: t and the point to `tolerance` relative
// (rt::test::relative_distance), the normal to `tolerance` absolute (it is a unit vector),
// front_face exactly. Empty when every output is right.
inline std::vector<Output> wrong_outputs(const Hit& got, const Hit& expected, real tolerance) {
  std::vector<Output> wrong;
  if (!(relative_distance(got.t, expected.t) <= tolerance)) wrong.push_back(Output::t);
  if (!(relative_distance(got.point, expected.point) <= tolerance)) wrong.push_back(Output::point);
  if (!(glm::length(got.normal - expected.normal) <= tolerance)) wrong.push_back(Output::normal);
  if (got.front_face != expected.front_face) wrong.push_back(Output::front_face);
  return wrong;
}

// "only your point is wrong (t, normal and front_face are right)", "your t and point are
// wrong (normal and front_face are right)"; empty when every output is right.
inline std::string which_wrong(const Hit& got, const Hit& expected, real tolerance) {
  const std::vector<Output> wrong = wrong_outputs(got, expected, tolerance);
  if (wrong.empty()) return "";
  const auto list = [](const std::vector<Output>& outputs) {
    std::string text;
    for (std::size_t i = 0; i < outputs.size(); ++i)
      text += (i == 0                    ? ""
               : i + 1 == outputs.size() ? " and "
                                         : ", ") +
              std::string(output_name(outputs[i]));
    return text;
  };
  std::vector<Output> right;
  for (Output o : {Output::t, Output::point, Output::normal, Output::front_face})
    if (std::find(wrong.begin(), wrong.end(), o) == wrong.end()) right.push_back(o);
  const std::string rights =
      right.empty() ? "" : " (" + list(right) + (right.size() == 1 ? " is" : " are") + " right)";
  return (wrong.size() == 1 ? "only your " + list(wrong) + " is wrong"
                            : "your " + list(wrong) + " are wrong") +
         rights;
}

// "[0, 10)": the interval with its ends as they are.
inline std::string show(const Interval& i) {
  return (i.min_end == End::closed ? "[" : "(") + num(i.min) + ", " + num(i.max) +
         (i.max_end == End::closed ? "]" : ")");
}

}  // namespace rt::test
