#include "08_accuracy_vs_time/plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace rt::study {
namespace {

std::string escaped(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '<')
      out += "&lt;";
    else if (c == '>')
      out += "&gt;";
    else if (c == '&')
      out += "&amp;";
    else
      out += c;
  }
  return out;
}

std::string number(double x) {
  char s[32];
  std::snprintf(s, sizeof s, "%.1f", x);
  return s;
}

constexpr double k_width = 640, k_height = 420, k_left = 70, k_right = 230, k_top = 40,
                 k_bottom = 50;
constexpr double k_plot_w = k_width - k_left - k_right, k_plot_h = k_height - k_top - k_bottom;
const char* const k_colours[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd",
                                 "#ff7f0e", "#8c564b", "#e377c2", "#17becf"};

// The axes of a log-log plot over whole decades that hold every point: where a point goes.
struct Axes {
  double x_lo = 1e300, x_hi = -1e300, y_lo = 1e300, y_hi = -1e300;
  // Widens the axes to hold (x, y); a y of 0 (exact) will sit on the lowest decade.
  void include(double x, double y) {
    x_lo = std::min(x_lo, std::log10(x)), x_hi = std::max(x_hi, std::log10(x));
    if (y > 0) y_lo = std::min(y_lo, std::log10(y)), y_hi = std::max(y_hi, std::log10(y));
  }
  // Rounds out to whole decades, with one more below for the zeros when there may be some.
  bool zeros = true;
  void finish(bool with_zeros) {
    zeros = with_zeros;
    if (y_lo > y_hi) y_lo = -17, y_hi = 0;
    x_lo = std::floor(x_lo), x_hi = std::max(std::ceil(x_hi), x_lo + 1);
    y_lo = std::floor(y_lo) - (zeros ? 1 : 0), y_hi = std::max(std::ceil(y_hi), y_lo + 1);
  }
  double px(double x) const { return k_left + (std::log10(x) - x_lo) / (x_hi - x_lo) * k_plot_w; }
  double py(double y) const {
    const double l = y > 0 ? std::log10(y) : y_lo;
    return k_top + (y_hi - l) / (y_hi - y_lo) * k_plot_h;
  }
};

std::string frame(const Axes& a, const std::string& title, const std::string& x_label,
                  const std::string& y_label) {
  const double x_lo = a.x_lo, x_hi = a.x_hi, y_lo = a.y_lo, y_hi = a.y_hi;
  const double plot_w = k_plot_w, plot_h = k_plot_h;
  std::string svg = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + number(k_width) +
                    "\" height=\"" + number(k_height) +
                    "\" font-family=\"sans-serif\" font-size=\"11\">\n";
  svg += "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  svg += "<text x=\"" + number(k_left) + "\" y=\"22\" font-size=\"14\">" + escaped(title) +
         "</text>\n";
  // Grid lines and labels at every decade.
  for (double d = x_lo; d <= x_hi + 1e-9; d += 1) {
    const double x = k_left + (d - x_lo) / (x_hi - x_lo) * plot_w;
    svg += "<line x1=\"" + number(x) + "\" y1=\"" + number(k_top) + "\" x2=\"" + number(x) +
           "\" y2=\"" + number(k_top + plot_h) + "\" stroke=\"#ddd\"/>\n";
    svg += "<text x=\"" + number(x) + "\" y=\"" + number(k_top + plot_h + 16) +
           "\" text-anchor=\"middle\">1e" + std::to_string(int(d)) + "</text>\n";
  }
  for (double d = y_lo; d <= y_hi + 1e-9; d += 1) {
    const double y = k_top + (y_hi - d) / (y_hi - y_lo) * plot_h;
    svg += "<line x1=\"" + number(k_left) + "\" y1=\"" + number(y) + "\" x2=\"" +
           number(k_left + plot_w) + "\" y2=\"" + number(y) + "\" stroke=\"#ddd\"/>\n";
    svg += "<text x=\"" + number(k_left - 6) + "\" y=\"" + number(y + 4) +
           "\" text-anchor=\"end\">" +
           (d == y_lo && a.zeros ? std::string("0 / 1e") : std::string("1e")) +
           std::to_string(int(d)) + "</text>\n";
  }
  svg += "<rect x=\"" + number(k_left) + "\" y=\"" + number(k_top) + "\" width=\"" +
         number(plot_w) + "\" height=\"" + number(plot_h) + "\" fill=\"none\" stroke=\"#444\"/>\n";
  svg += "<text x=\"" + number(k_left + plot_w / 2) + "\" y=\"" + number(k_height - 12) +
         "\" text-anchor=\"middle\">" + escaped(x_label) + "</text>\n";
  svg += "<text transform=\"translate(16," + number(k_top + plot_h / 2) +
         ") rotate(-90)\" text-anchor=\"middle\">" + escaped(y_label) + "</text>\n";
  return svg;
}

}  // namespace

std::string log_log_plot(const std::string& title, const std::string& x_label,
                         const std::string& y_label, const std::vector<PlotPoint>& points) {
  Axes axes;
  for (const PlotPoint& p : points) axes.include(p.x, p.y);
  axes.finish(true);
  const auto px = [&](double x) { return axes.px(x); };
  const auto py = [&](double y) { return axes.py(y); };
  std::string svg = frame(axes, title, x_label, y_label);
  // The points, and a legend on the right with the same numbers.
  for (std::size_t i = 0; i < points.size(); ++i) {
    const PlotPoint& p = points[i];
    const std::string colour = k_colours[(i / 2) % 8];
    svg += "<circle cx=\"" + number(px(p.x)) + "\" cy=\"" + number(py(p.y)) +
           "\" r=\"5\" stroke=\"" + colour + "\" fill=\"" + (p.filled ? colour : "white") +
           "\" stroke-width=\"2\"/>\n";
    svg += "<text x=\"" + number(px(p.x) + 7) + "\" y=\"" + number(py(p.y) - 6) + "\" fill=\"" +
           colour + "\">" + std::to_string(i + 1) + "</text>\n";
    const double ly = k_top + 14 * double(i);
    svg += "<text x=\"" + number(k_width - k_right + 12) + "\" y=\"" + number(ly + 4) +
           "\" fill=\"" + colour + "\">" + std::to_string(i + 1) + ". " + escaped(p.label) +
           "</text>\n";
  }
  svg += "</svg>\n";
  return svg;
}

std::string log_log_lines(const std::string& title, const std::string& x_label,
                          const std::string& y_label, const std::vector<PlotSeries>& series) {
  Axes axes;
  for (const PlotSeries& s : series)
    for (const auto& [x, y] : s.points) axes.include(x, y);
  axes.finish(false);
  std::string svg = frame(axes, title, x_label, y_label);
  for (std::size_t i = 0; i < series.size(); ++i) {
    const std::string colour = k_colours[i % 8];
    std::string path;
    for (const auto& [x, y] : series[i].points) {
      path += (path.empty() ? "" : " ") + number(axes.px(x)) + "," + number(axes.py(y));
      svg += "<circle cx=\"" + number(axes.px(x)) + "\" cy=\"" + number(axes.py(y)) +
             "\" r=\"3.5\" fill=\"" + colour + "\"/>\n";
    }
    svg += "<polyline points=\"" + path + "\" fill=\"none\" stroke=\"" + colour +
           "\" stroke-width=\"2\"/>\n";
    const double ly = k_top + 16 * double(i);
    svg += "<line x1=\"" + number(k_width - k_right + 12) + "\" y1=\"" + number(ly) + "\" x2=\"" +
           number(k_width - k_right + 30) + "\" y2=\"" + number(ly) + "\" stroke=\"" + colour +
           "\" stroke-width=\"2\"/>\n";
    svg += "<text x=\"" + number(k_width - k_right + 36) + "\" y=\"" + number(ly + 4) +
           "\" fill=\"" + colour + "\">" + escaped(series[i].label) + "</text>\n";
  }
  svg += "</svg>\n";
  return svg;
}

}  // namespace rt::study
