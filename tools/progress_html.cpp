#include "tools/progress_html.h"

#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "rt/error.h"
#include "rt/image.h"

namespace rt::progress {
namespace {

namespace fs = std::filesystem;

// The difference picture is |yours - reference| x this, as rt_image_diff --diff draws it, so
// that a fringe of one or two values is visible.
constexpr float k_difference_gain = 10.0f;

std::string shell_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string html(const std::string& text) {
  std::string out;
  for (char c : text) switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  return out;
}

std::vector<std::string> split(const std::string& line, char separator) {
  std::vector<std::string> fields;
  std::size_t start = 0;
  while (true) {
    const std::size_t end = line.find(separator, start);
    fields.push_back(
        line.substr(start, end == std::string::npos ? std::string::npos : end - start));
    if (end == std::string::npos) return fields;
    start = end + 1;
  }
}

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// The first line a command prints; empty when it fails.
std::string first_line_of(const std::string& command) {
  std::string out;
  if (FILE* pipe = popen(command.c_str(), "r")) {
    char buffer[256];
    if (std::fgets(buffer, sizeof buffer, pipe)) out = buffer;
    pclose(pipe);
  }
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  return out;
}

// A link from the page (in out_dir) to a file of the sources, relative so that the folder
// still works when the tree is moved.
std::string link_to(const fs::path& target, const fs::path& out_dir) {
  return fs::relative(target, out_dir).generic_string();
}

// Text with each "docs/NN_page.md#section" in it a link to that page of the sources.
std::string linked(const std::string& text, const fs::path& source, const fs::path& out) {
  std::string result;
  std::size_t done = 0;
  for (std::size_t at = text.find("docs/"); at != std::string::npos;
       at = text.find("docs/", at + 1)) {
    if (at < done || (at > 0 && text[at - 1] != ' ' && text[at - 1] != '(')) continue;
    std::size_t end = text.find_first_of(" ),;", at);
    if (end == std::string::npos) end = text.size();
    while (end > at && text[end - 1] == '.') --end;  // a sentence's full stop is no part of it
    const std::string target = text.substr(at, end - at);
    if (target.find(".md") == std::string::npos) continue;
    result += html(text.substr(done, at - done)) + "<a href=\"" +
              html(link_to(source, out) + "/" + target) + "\">" + html(target) + "</a>";
    done = end;
  }
  return result + html(text.substr(done));
}

// How a chapter's run went.
struct Run {
  int exit_code = 0;
  std::vector<Unimplemented> stopped_at;  // the exercise it stopped at (exit 3)
  std::string last_error;                 // its last line on stderr
};

Run run_chapter(const ReportChapter& chapter, const fs::path& out) {
  fs::create_directories(out);
  std::string command = shell_quote(chapter.executable) + " --out " + shell_quote(out.string());
  for (const std::string& a : chapter.args) command += " " + shell_quote(a);
  const fs::path log = out / "output.txt", errors = out / "errors.txt";
  command += " > " + shell_quote(log.string()) + " 2> " + shell_quote(errors.string());
  const int status = std::system(command.c_str());
  Run run;
  run.exit_code = status != -1 && WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  const std::string err = read_text(errors);
  // rt::run_main prints the exercise's one line, "program: NOT IMPLEMENTED: chapter ...":
  // read by the same parser as the tests' "[rt-progress] NOT IMPLEMENTED: ..." lines.
  const std::size_t at = err.find("NOT IMPLEMENTED: chapter ");
  if (at != std::string::npos)
    run.stopped_at = find_not_implemented("[rt-progress] " + err.substr(at));
  std::size_t end = err.find_last_not_of("\r\n");
  if (end != std::string::npos) {
    const std::size_t begin = err.rfind('\n', end);
    run.last_error = err.substr(begin == std::string::npos ? 0 : begin + 1,
                                end - (begin == std::string::npos ? 0 : begin + 1) + 1);
  }
  return run;
}

// One picture of a chapter: the reference's, the student's, how far apart.
struct Picture {
  std::string name;
  bool reference = false, yours = false, compared = false, plot = false;
  std::size_t differing = 0, pixels = 0;  // pixels with any channel different
  int largest = 0;                        // largest difference of one channel, of 255
  std::string note;                       // why it was not compared
};

Picture compare_picture(const std::string& name, const fs::path& reference, const fs::path& yours,
                        const fs::path& difference) {
  Picture p;
  p.name = name;
  p.reference = fs::exists(reference);
  p.yours = fs::exists(yours);
  p.plot = fs::path(name).extension() == ".svg";
  if (!p.reference || !p.yours) return p;
  if (p.plot) {  // a plot is compared by eye; the page says whether the file is the same
    // The chapters' plots show measured times, which change from run to run.
    p.note = read_text(reference) == read_text(yours)
                 ? "a plot, the same file as the reference"
                 : "a plot of measured numbers (times change from run to run): compare it by eye";
    return p;
  }
  try {
    // Counted on the 8-bit values in the files, so that "largest difference" is in the units
    // an image viewer shows.
    const Image a = read_png(reference.string(), PngEncoding::linear);
    const Image b = read_png(yours.string(), PngEncoding::linear);
    if (a.width() != b.width() || a.height() != b.height()) {
      p.note = "yours is " + std::to_string(b.width()) + " x " + std::to_string(b.height()) +
               ", the reference " + std::to_string(a.width()) + " x " + std::to_string(a.height());
      return p;
    }
    const ImageDifference d = compare(a, b);
    p.largest = int(std::lround(d.max_abs * 255));
    p.pixels = a.pixels().size();
    for (std::size_t i = 0; i < a.pixels().size(); ++i)
      p.differing += a.pixels()[i] != b.pixels()[i];
    p.compared = true;
    if (p.differing > 0)
      write_png(difference.string(), difference_image(read_png(reference.string()),
                                                      read_png(yours.string()), k_difference_gain));
  } catch (const std::exception& e) {
    p.note = e.what();
  }
  return p;
}

std::string status_label(const std::string& status) {
  std::string upper = status;
  std::transform(upper.begin(), upper.end(), upper.begin(),
                 [](unsigned char c) { return char(std::toupper(c)); });
  return upper;
}

const char* k_style = R"(
:root { font-family: system-ui, sans-serif; line-height: 1.4; color: #111; background: #fff; }
body { margin: 0 auto; max-width: 72rem; padding: 0.5rem 1rem 2rem; }
h1 { font-size: 1.5rem; } h2 { font-size: 1.25rem; margin: 0 0 0.5rem; }
a { color: #0645ad; }
.status { font-weight: bold; padding: 0 0.3rem; border: 2px solid; border-radius: 0.3rem; white-space: nowrap; }
.done .status { color: #136f13; } .failing .status { color: #b00020; }
.not-implemented .status, .waiting .status { color: #6b5300; }
section.chapter { border: 1px solid #999; border-left-width: 0.6rem; border-radius: 0.3rem; margin: 1rem 0; padding: 0.6rem 0.8rem; }
section.done { border-left-color: #2e9d2e; } section.failing { border-left-color: #d22; }
section.not-implemented, section.waiting, section.no-tests { border-left-color: #d9a400; }
.hint { background: #f4f4f4; border-left: 3px solid #666; padding: 0.3rem 0.6rem; }
.picture { margin: 0.8rem 0; } .picture h3 { font-size: 1rem; margin: 0.3rem 0; }
.trio { display: grid; grid-template-columns: repeat(3, minmax(0, 1fr)); gap: 0.5rem; }
.trio figure { margin: 0; } .trio img { width: 100%; height: auto; image-rendering: pixelated; border: 1px solid #ccc; }
.trio figcaption { font-size: 0.9rem; }
.missing { border: 1px dashed #999; padding: 0.5rem; font-size: 0.9rem; }
code { font-size: 0.9em; overflow-wrap: anywhere; }
table { border-collapse: collapse; } td, th { padding: 0.1rem 0.5rem; text-align: left; border-bottom: 1px solid #ddd; }
@media (max-width: 40rem) {
  body { padding: 0.3rem 0.5rem; }
  .trio { grid-template-columns: 1fr; }
  td, th { display: block; padding: 0; border: 0; } tr { display: block; margin-bottom: 0.4rem; }
}
)";

std::string now_utc() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buffer[64];
  std::strftime(buffer, sizeof buffer, "%Y-%m-%d %H:%M UTC", &tm);
  return buffer;
}

}  // namespace

ReportSetup read_report_setup(const std::string& path) {
  std::ifstream in(path);
  if (!in)
    throw io_error(path + ": cannot be read; expected the file the build writes (configure again)");
  ReportSetup setup;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (line.empty()) continue;
    const std::vector<std::string> f = split(line, '\t');
    const std::string& key = f[0];
    if (key == "source" && f.size() == 2) {
      setup.source_dir = f[1];
    } else if (key == "build_dir" && f.size() == 2) {
      setup.build_dir = f[1];
    } else if (key == "build" && f.size() == 2) {
      setup.build = f[1];
    } else if (key == "compiler" && f.size() == 2) {
      setup.compiler = f[1];
    } else if (key == "chapter" && f.size() == 5) {
      ReportChapter c{f[1], f[2], f[3], {}};
      if (!f[4].empty()) c.args = split(f[4], '|');
      setup.chapters.push_back(c);
    } else {
      throw invalid_input(path + ":" + std::to_string(number) + ": '" + excerpt(line) +
                          "'; expected source, build_dir, build, compiler or chapter and its "
                          "values, separated by tabs");
    }
  }
  if (setup.source_dir.empty() || setup.chapters.empty())
    throw invalid_input(path + ": names no source folder or no chapter; expected both");
  return setup;
}

namespace {

// Where the page is written and what it shows and links to.
struct Places {
  fs::path out;          // the page's folder
  fs::path source;       // the sources, which its links point into
  fs::path docs_images;  // the reference pictures
};

// Totals over the chapters, for the summary at the top.
struct Totals {
  int tests = 0, passed = 0;            // exercise tests
  int pictures = 0, pictures_same = 0;  // pictures compared pixel by pixel (plots aside)
};

// Only what this page made before is removed: the folder may hold the student's own files.
void clear_made_folders(const fs::path& out) {
  for (const char* made : {"yours", "reference", "difference"}) fs::remove_all(out / made);
  fs::create_directories(out / "reference");
  fs::create_directories(out / "difference");
}

// The short commit of the sources, "... with local changes" when tracked files differ.
std::string source_commit(const fs::path& source) {
  std::string commit = first_line_of("git -C " + shell_quote(source.string()) +
                                     " rev-parse --short=12 HEAD 2>/dev/null");
  if (commit.empty()) return "unknown (not a git checkout)";
  if (!first_line_of("git -C " + shell_quote(source.string()) +
                     " status --porcelain --untracked-files=no 2>/dev/null")
           .empty())
    commit += " with local changes";
  return commit;
}

// A link to a section of the sources' pages ("docs/NN_page.md#section").
std::string section_link(const std::string& section, const Places& at) {
  return "<a href=\"" + html(link_to(at.source, at.out) + "/" + section) + "\">" + html(section) +
         "</a>";
}

// Many tests of one mistake print the same hint: each hint once, with its tests, in the order
// the hints first appear.
std::vector<std::pair<std::string, std::vector<std::string>>> tests_by_hint(
    const ChapterProgress& progress) {
  std::vector<std::pair<std::string, std::vector<std::string>>> by_hint;
  for (std::size_t i = 0; i < progress.wrong.size(); ++i) {
    auto same = std::find_if(by_hint.begin(), by_hint.end(),
                             [&](const auto& h) { return h.first == progress.hints[i]; });
    if (same == by_hint.end()) same = by_hint.insert(by_hint.end(), {progress.hints[i], {}});
    same->second.push_back(progress.wrong[i]);
  }
  return by_hint;
}

void write_failing_tests(std::ostream& body, const std::string& id, const ChapterProgress& progress,
                         const std::string& build_dir, const Places& at) {
  body << "<p>" << progress.wrong.size()
       << " tests fail on results; the first hint each printed:</p>\n";
  for (const auto& [hint, tests] : tests_by_hint(progress)) {
    body << "<div class=\"failing\">";
    if (!hint.empty())
      body << "<p class=\"hint\">" << linked(hint, at.source, at.out) << "</p>";
    else
      body << "<p class=\"hint\">(no hint printed)</p>";
    body << "<p>FAILING with this hint (" << tests.size() << "):</p><ul>";
    for (const std::string& t : tests) body << "<li>" << html(t) << "</li>";
    body << "</ul></div>\n";
  }
  body << "<p>See all they print: <code>ctest --test-dir " << html(build_dir) << " -L " << id
       << " --output-on-failure</code></p>\n";
}

void write_unfinished_exercises(std::ostream& body, const std::string& id,
                                const std::vector<Unimplemented>& missing, const Places& at) {
  body << "<ul class=\"exercises\">\n";
  for (const Unimplemented& u : missing) {
    if ("ch" + u.chapter == id)
      body << "<li>NOT IMPLEMENTED: <code>" << html(u.function) << "</code>; read "
           << section_link(u.section, at) << "</li>\n";
    else
      body << "<li>Waiting for <code>" << html(u.function) << "</code> (chapter " << html(u.chapter)
           << "'s exercise)</li>\n";
  }
  body << "</ul>\n";
}

// The chapter's exercise tests: how many pass, the failing ones by hint, the unwritten
// exercises.
void write_tests(std::ostream& body, const std::string& id, const ChapterProgress& progress,
                 const std::string& build_dir, const Places& at) {
  body << "<p class=\"tests\">" << progress.passed << " of " << progress.tests
       << " exercise tests pass.</p>\n";
  if (!progress.wrong.empty()) write_failing_tests(body, id, progress, build_dir, at);
  if (!progress.missing.empty()) write_unfinished_exercises(body, id, progress.missing, at);
}

bool is_picture_file(const fs::path& path) {
  const std::string ext = path.extension().string();
  return ext == ".png" || ext == ".svg";
}

// The chapter's reference pictures (docs/images/NN_*) and whatever else it rendered, sorted.
std::vector<std::string> picture_names(const std::string& number, const fs::path& docs_images,
                                       const fs::path& yours_dir) {
  std::vector<std::string> names;
  if (fs::is_directory(docs_images))
    for (const auto& entry : fs::directory_iterator(docs_images)) {
      const std::string name = entry.path().filename().string();
      if (name.rfind(number + "_", 0) == 0 && is_picture_file(entry.path())) names.push_back(name);
    }
  for (const auto& entry : fs::directory_iterator(yours_dir)) {
    const std::string name = entry.path().filename().string();
    if (is_picture_file(entry.path()) && std::find(names.begin(), names.end(), name) == names.end())
      names.push_back(name);
  }
  std::sort(names.begin(), names.end());
  return names;
}

// Each picture beside its reference, which is copied next to the page.
std::vector<Picture> compare_pictures(const std::vector<std::string>& names,
                                      const fs::path& yours_dir, const Places& at) {
  std::vector<Picture> pictures;
  for (const std::string& name : names) {
    pictures.push_back(compare_picture(name, at.docs_images / name, yours_dir / name,
                                       at.out / "difference" / name));
    if (pictures.back().reference)
      fs::copy_file(at.docs_images / name, at.out / "reference" / name);
  }
  return pictures;
}

// Why the chapter's pictures are missing: once for the chapter (empty when it ran), briefly
// for each picture.
struct WhyNotRendered {
  std::string picture = "not rendered: the chapter's program ran but did not write it.";
  std::string chapter;
};

WhyNotRendered why_not_rendered(const Run& run, const std::string& number, const Places& at) {
  WhyNotRendered why;
  if (!run.stopped_at.empty()) {
    const Unimplemented& u = run.stopped_at.front();
    why.picture = "not rendered: waits for <code>" + html(u.function) + "</code> (chapter " +
                  html(u.chapter) + "'s exercise).";
    why.chapter = "Not rendered yet: the chapter's program stops at <code>" + html(u.function) +
                  "</code>, chapter " + html(u.chapter) + "'s exercise (read " +
                  section_link(u.section, at) + "); its pictures appear once that is written.";
  } else if (run.exit_code != 0) {
    why.picture = "not rendered: the chapter's program failed.";
    why.chapter = "The chapter's program failed (exit code " + std::to_string(run.exit_code) +
                  "): <code>" + html(run.last_error) +
                  "</code>; all it printed is in <code>yours/" + number + "/</code>.";
  }
  return why;
}

// "N pictures, R rendered, S the same as the reference ...", and why they are not rendered.
void write_pictures_summary(std::ostream& body, const std::vector<Picture>& pictures,
                            const std::string& chapter_note) {
  int rendered = 0, same = 0, plots = 0;
  for (const Picture& p : pictures) {
    rendered += p.yours;
    same += p.compared && p.differing == 0;
    plots += p.plot;
  }
  body << "<p class=\"run\">" << pictures.size()
       << (pictures.size() == 1 ? " picture" : " pictures");
  if (!pictures.empty()) {
    body << ", " << rendered << " rendered, " << same << " the same as the reference";
    if (plots) body << " (and " << plots << " plots, compared by eye)";
  }
  body << ".";
  if (!chapter_note.empty()) body << " " << chapter_note;
  body << "</p>\n";
}

// One line on a picture: missing and why, or how far it is from the reference.
std::string verdict_of(const Picture& p, const Run& run, const std::string& why_not) {
  if (!p.yours && p.plot && run.exit_code == 0)
    return "a plot the chapter's program does not write: a benchmark of the chapter "
           "makes it, which the page does not run (it measures times).";
  if (!p.yours) return why_not;
  if (!p.reference) return "no reference picture of this name in docs/images.";
  if (p.compared && p.differing == 0)
    return "the same as the reference: 0 of " + std::to_string(p.pixels) + " pixels differ.";
  if (p.compared)
    return std::to_string(p.differing) + " of " + std::to_string(p.pixels) +
           " pixels differ; the largest difference is " + std::to_string(p.largest) + " of 255.";
  return html(p.note) + ".";
}

// One of the three pictures side by side, or what stands in its place.
void write_figure(std::ostream& body, const std::string& name, bool present, const std::string& src,
                  const std::string& caption, const std::string& absent) {
  body << "<figure>";
  if (present)
    body << "<img src=\"" << html(src) << "\" alt=\"" << html(caption + ": " + name) << "\">";
  else
    body << "<div class=\"missing\">" << absent << "</div>";
  body << "<figcaption>" << caption << "</figcaption></figure>\n";
}

// A picture: its name and verdict, then yours, the reference and their difference.
void write_picture(std::ostream& body, const Picture& p, const std::string& number,
                   const std::string& verdict) {
  const std::string& name = p.name;
  body << "<div class=\"picture\" data-name=\"" << html(name) << "\" data-rendered=\""
       << (p.yours ? "yes" : "no") << "\" data-differing=\""
       << (p.compared ? std::to_string(p.differing) : std::string("-")) << "\">\n<h3>" << html(name)
       << "</h3>\n<p class=\"verdict\">" << verdict << "</p>\n";
  body << "<div class=\"trio\">\n";
  write_figure(body, name, p.yours, "yours/" + number + "/" + name, "yours", "not rendered");
  write_figure(body, name, p.reference, "reference/" + name, "reference (docs/images)",
               "no reference");
  if (p.plot)
    write_figure(body, name, false, "", "difference", "a plot: compare it by eye");
  else
    write_figure(body, name, p.compared && p.differing > 0, "difference/" + name,
                 "difference, |yours - reference| x 10",
                 p.compared ? "none: the pictures are the same" : "not compared");
  body << "</div>\n</div>\n";
}

// The pictures: the chapter run into yours/NN, each beside the reference of its name.
void write_pictures(std::ostream& body, const ReportChapter& chapter, const Places& at,
                    Totals& totals) {
  const fs::path yours_dir = at.out / "yours" / chapter.number;
  const Run run = run_chapter(chapter, yours_dir);
  const std::vector<Picture> pictures =
      compare_pictures(picture_names(chapter.number, at.docs_images, yours_dir), yours_dir, at);
  for (const Picture& p : pictures) {
    totals.pictures += !p.plot;
    totals.pictures_same += p.compared && p.differing == 0;
  }
  const WhyNotRendered why = why_not_rendered(run, chapter.number, at);
  write_pictures_summary(body, pictures, why.chapter);
  for (const Picture& p : pictures)
    write_picture(body, p, chapter.number, verdict_of(p, run, why.picture));
}

// A chapter: its line in the contents, and its section (heading, tests, pictures).
void write_chapter(std::ostream& nav, std::ostream& body, const ReportChapter& chapter,
                   const ChapterProgress& progress, const std::string& build_dir, const Places& at,
                   Totals& totals) {
  const std::string id = "ch" + chapter.number;
  const std::string status = status_of(id, progress);
  std::string status_class = status;
  std::replace(status_class.begin(), status_class.end(), ' ', '-');
  totals.tests += progress.tests;
  totals.passed += progress.passed;
  const fs::path page = at.source / "docs" / (chapter.folder + ".md");
  const std::string title =
      "Chapter " + chapter.number + ": " + chapter.folder.substr(chapter.folder.find('_') + 1);

  nav << "<li><a href=\"#" << id << "\">" << html(title) << "</a>: " << status_label(status) << ", "
      << progress.passed << " of " << progress.tests << " tests pass</li>\n";
  body << "<section class=\"chapter " << status_class << "\" id=\"" << id << "\" data-status=\""
       << status << "\" data-tests=\"" << progress.tests << "\" data-passed=\"" << progress.passed
       << "\">\n<h2><a href=\"" << html(link_to(page, at.out)) << "\">" << html(title)
       << "</a> <span class=\"status\">" << status_label(status) << "</span></h2>\n";
  write_tests(body, id, progress, build_dir, at);
  write_pictures(body, chapter, at, totals);
  body << "</section>\n";
}

// The page's head and header: when and from what it was made, the totals.
void write_header(std::ostream& page, const ReportSetup& setup, const std::string& commit,
                  const Totals& totals) {
  page << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
       << "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
       << "<title>intersect: your progress and pictures</title>\n<style>" << k_style
       << "</style>\n</head>\n<body>\n<header>\n"
       << "<h1>intersect: your progress, your pictures beside the reference</h1>\n"
       << "<p class=\"made\">Made " << now_utc() << " from commit " << html(commit)
       << ", build <code>" << html(setup.build_dir) << "</code> (" << html(setup.build)
       << "), compiler " << html(setup.compiler) << ".</p>\n"
       << "<p class=\"summary\">" << totals.passed << " of " << totals.tests
       << " exercise tests pass; " << totals.pictures_same << " of " << totals.pictures
       << " pictures are the same as the reference (plots aside).</p>\n";
}

// Listed first: they are not the student's.
void write_framework_failures(std::ostream& page, const std::vector<TestResult>& framework) {
  int failed = 0;
  for (const TestResult& t : framework) failed += !t.passed;
  if (!failed) return;
  page << "<p class=\"framework\"><strong>" << failed
       << " framework tests fail</strong> (not your exercise; please report it):</p>\n<ul>\n";
  for (const TestResult& t : framework)
    if (!t.passed) page << "<li>" << html(t.name) << "</li>\n";
  page << "</ul>\n";
}

// Whole or not at all: a reader never sees half a page.
void write_file_atomically(const fs::path& path, const std::string& text) {
  fs::path partial = path;
  partial += ".partial";
  {
    std::ofstream file(partial, std::ios::binary);
    file << text;
    if (!file.flush()) throw io_error(partial.string() + ": cannot be written");
  }
  fs::rename(partial, path);
}

}  // namespace

std::string write_report(const ReportSetup& setup,
                         const std::map<std::string, ChapterProgress>& chapters,
                         const std::vector<TestResult>& framework, const std::string& out_dir) {
  Places at;
  at.out = fs::absolute(out_dir).lexically_normal();
  at.source = fs::absolute(setup.source_dir).lexically_normal();
  at.docs_images = at.source / "docs" / "images";
  clear_made_folders(at.out);
  const std::string commit = source_commit(at.source);

  std::ostringstream nav, body;
  Totals totals;
  for (const ReportChapter& chapter : setup.chapters) {
    const auto found = chapters.find("ch" + chapter.number);
    write_chapter(nav, body, chapter, found == chapters.end() ? ChapterProgress{} : found->second,
                  setup.build_dir, at, totals);
  }

  std::ostringstream page;
  write_header(page, setup, commit, totals);
  write_framework_failures(page, framework);
  page << "<nav><ul>\n"
       << nav.str() << "</ul></nav>\n</header>\n<main>\n"
       << body.str() << "</main>\n</body>\n</html>\n";
  const fs::path index = at.out / "index.html";
  write_file_atomically(index, page.str());
  return index.string();
}

}  // namespace rt::progress
