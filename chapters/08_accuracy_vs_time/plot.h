#pragma once
// Chapter 08: a log-log scatter plot as SVG, made by the project's own code (a few dozen
// lines of text; no library). One point per variant and precision, labelled.
#include <string>
#include <utility>
#include <vector>

namespace rt::study {

struct PlotPoint {
  std::string label;
  double x = 0, y = 0;  // both > 0 (log scales); a y of 0 is drawn at the bottom edge
  bool filled = true;   // double filled, float hollow
};

// The SVG text of the plot.
std::string log_log_plot(const std::string& title, const std::string& x_label,
                         const std::string& y_label, const std::vector<PlotPoint>& points);

// A curve of measured points (x, y > 0), drawn as a line through its points (in the order
// given) with the label in the legend: chapter 09's time per ray against triangles.
struct PlotSeries {
  std::string label;
  std::vector<std::pair<double, double>> points;
};
std::string log_log_lines(const std::string& title, const std::string& x_label,
                          const std::string& y_label, const std::vector<PlotSeries>& series);

}  // namespace rt::study
