#include "tools/progress_report.h"

#include <algorithm>

namespace rt::progress {
namespace {

std::string decode_entities(const std::string& text) {
  static const std::pair<const char*, const char*> entities[] = {
      {"&lt;", "<"}, {"&gt;", ">"}, {"&quot;", "\""}, {"&apos;", "'"}, {"&amp;", "&"}};
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size();) {
    bool replaced = false;
    if (text[i] == '&')
      for (const auto& [entity, plain] : entities) {
        const std::string e(entity);
        if (text.compare(i, e.size(), e) == 0) {
          out += plain;
          i += e.size();
          replaced = true;
          break;
        }
      }
    if (!replaced) out += text[i++];
  }
  return out;
}

std::string attribute(const std::string& tag, const std::string& name) {
  const std::string key = " " + name + "=\"";
  const std::size_t start = tag.find(key);
  if (start == std::string::npos) return "";
  const std::size_t begin = start + key.size();
  const std::size_t end = tag.find('"', begin);
  return decode_entities(
      tag.substr(begin, end == std::string::npos ? std::string::npos : end - begin));
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos;
       at = text.find(what, at + what.size()))
    ++n;
  return n;
}

}  // namespace

std::vector<TestResult> parse_ctest_junit(const std::string& xml) {
  std::vector<TestResult> results;
  for (std::size_t at = xml.find("<testcase "); at != std::string::npos;
       at = xml.find("<testcase ", at + 1)) {
    const std::size_t tag_end = xml.find('>', at);
    if (tag_end == std::string::npos) break;
    const std::string tag = xml.substr(at, tag_end - at);
    TestResult r;
    r.name = attribute(tag, "name");
    r.passed = attribute(tag, "status") == "run";
    const std::size_t close = xml.find("</testcase>", tag_end);
    const std::string body =
        xml.substr(tag_end, close == std::string::npos ? std::string::npos : close - tag_end);
    const std::size_t out_start = body.find("<system-out>");
    if (out_start != std::string::npos) {
      const std::size_t begin = out_start + std::string("<system-out>").size();
      r.output = decode_entities(body.substr(begin, body.find("</system-out>", begin) - begin));
    }
    results.push_back(std::move(r));
  }
  return results;
}

std::vector<Unimplemented> find_not_implemented(const std::string& output) {
  // Scanned by hand, not with std::regex: libstdc++'s regex recurses once per character
  // matched, and a test printing one 50 kB line overflowed the stack.
  static const std::string k_marker = "[rt-progress] NOT IMPLEMENTED: chapter ",
                           k_docs = " -- the exercise is explained in ";
  std::vector<Unimplemented> found;
  for (std::size_t at = output.find(k_marker); at != std::string::npos;
       at = output.find(k_marker, at + 1)) {
    const std::size_t line_end = std::min(output.find_first_of("\r\n", at), output.size());
    const std::string line = output.substr(at + k_marker.size(), line_end - at - k_marker.size());
    std::size_t digits = 0;
    while (digits < line.size() && line[digits] >= '0' && line[digits] <= '9') ++digits;
    const std::size_t docs = line.rfind(k_docs);  // the last one, as a greedy (.+) would
    if (digits == 0 || line.compare(digits, 2, ", ") != 0 || docs == std::string::npos ||
        docs < digits + 3)
      continue;
    const std::string where = line.substr(docs + k_docs.size());
    const std::string page = where.substr(0, where.find(' '));
    if (page.empty()) continue;
    Unimplemented u{line.substr(0, digits), line.substr(digits + 2, docs - digits - 2), page};
    if (std::find(found.begin(), found.end(), u) == found.end()) found.push_back(u);
  }
  return found;
}

FailureCount count_failures(const std::string& output) {
  FailureCount c;
  // Catch2 v2 and v3 both open a failed assertion's report with "FAILED:" at the end of
  // its source location line.
  c.failed = int(count(output, ": FAILED:"));
  c.not_implemented = int(count(output, "[rt-progress] NOT IMPLEMENTED: chapter"));
  return c;
}

std::string chapter_of(const std::string& test_name) {
  const std::size_t colon = test_name.find(':');
  return colon == std::string::npos ? "" : test_name.substr(0, colon);
}

}  // namespace rt::progress
