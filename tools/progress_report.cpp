#include "tools/progress_report.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "rt/error.h"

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

std::string shell_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string trimmed(const std::string& s) {
  const std::size_t begin = s.find_first_not_of(" \t\r");
  if (begin == std::string::npos) return "";
  return s.substr(begin, s.find_last_not_of(" \t\r") - begin + 1);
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

std::string first_hint(const std::string& output) {
  const std::size_t at = output.find("hint:");
  if (at == std::string::npos) return "";
  // The hint runs on over Catch2's wrapped lines, up to a blank line, a ruler (---, ===),
  // the next source location ("file.cpp:12: ...") or the next hint.
  std::string hint;
  std::size_t line_start = at;
  while (line_start < output.size()) {
    const std::size_t line_end = std::min(output.find('\n', line_start), output.size());
    const std::string line = trimmed(output.substr(line_start, line_end - line_start));
    const bool first = line_start == at;
    if (!first && (line.empty() || line.rfind("---", 0) == 0 || line.rfind("===", 0) == 0 ||
                   line.rfind("hint:", 0) == 0 || line.find(".cpp:") != std::string::npos))
      break;
    std::string piece = line;
    // A line of the failed expression's own output stays out ("with expansion:", "...").
    if (!first && !piece.empty() && piece.back() == ':' && piece.find(' ') == std::string::npos)
      break;
    if (!hint.empty() && hint.back() != '-') hint += ' ';
    hint += piece;
    line_start = line_end + 1;
  }
  return hint;
}

std::vector<TestResult> run_ctest(const std::string& ctest_command, const std::string& build_dir,
                                  const std::string& label) {
  const std::string junit = build_dir + "/Testing/rt_progress_" + label + ".xml";
  std::remove(junit.c_str());
  const std::string command = shell_quote(ctest_command) + " --test-dir " + shell_quote(build_dir) +
                              " -L " + label + " -j 2 --output-junit " + shell_quote(junit) +
                              " > /dev/null 2>&1";
  const int status = std::system(command.c_str());
  (void)status;  // failing tests are the point; a missing report is the error
  std::ifstream in(junit);
  if (!in)
    throw rt::io_error(build_dir +
                       ": ctest wrote no report; is this a configured and built build folder?");
  std::stringstream text;
  text << in.rdbuf();
  return parse_ctest_junit(text.str());
}

std::vector<Unimplemented> ChapterProgress::own_missing(const std::string& chapter) const {
  std::vector<Unimplemented> own;
  for (const Unimplemented& u : missing)
    if ("ch" + u.chapter == chapter) own.push_back(u);
  return own;
}

std::map<std::string, ChapterProgress> by_chapter(const std::vector<TestResult>& exercises) {
  std::map<std::string, ChapterProgress> chapters;
  for (const TestResult& t : exercises) {
    ChapterProgress& c = chapters[chapter_of(t.name)];
    ++c.tests;
    if (t.passed) {
      ++c.passed;
      continue;
    }
    const FailureCount counts = count_failures(t.output);
    for (const Unimplemented& u : find_not_implemented(t.output))
      if (std::find(c.missing.begin(), c.missing.end(), u) == c.missing.end())
        c.missing.push_back(u);
    // A test stops at the first NOT IMPLEMENTED (tests/support/test_support.cpp); a failed
    // check before it, or a failure without one, is a wrong result.
    if (counts.not_implemented == 0 || counts.failed > 0) {
      c.wrong.push_back(t.name);
      c.hints.push_back(first_hint(t.output));
    }
  }
  return chapters;
}

std::string status_of(const std::string& chapter, const ChapterProgress& progress) {
  if (progress.tests == 0) return "no tests";
  if (!progress.wrong.empty()) return "failing";
  if (progress.passed == progress.tests) return "done";
  if (!progress.own_missing(chapter).empty()) return "not implemented";
  return "waiting";
}

}  // namespace rt::progress
