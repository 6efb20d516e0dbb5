#pragma once
// The run's plots, drawn on a PlotCanvas: line plots (URA*'s cost after each anytime pass against
// time; benchmark time and memory against grid cells on log-log axes with the fitted exponent) and
// box plots (per-planner distributions of normalized length and path accuracy).
#include <optional>
#include <string>
#include <vector>

#include "urabench/analysis/figures/canvas.hpp"
#include "urabench/analysis/figures/palette.hpp"

namespace urabench::analysis::figures {

struct Axis {
  std::string label;
  double min = 0.0, max = 1.0;
  bool log = false;  // base 10; min and max must then be > 0
};

// An axis that covers `values` with a little padding (decades on log axes); values <= 0 are ignored
// on log axes. Never an empty range.
Axis fit_axis(const std::string& label, const std::vector<double>& values, bool log = false);

// Ticks of an axis: "nice" 1-2-5 steps on linear axes, powers of ten (and 2, 5 within one decade) on log axes.
std::vector<double> axis_ticks(const Axis& axis);

// The plot area inside a canvas and its data-to-pixel mapping.
struct PlotFrame {
  Point top_left, bottom_right;
  Axis x, y;
  Point to_canvas(double xv, double yv) const;
};

// The frame a plot of this canvas size uses (margins for title, labels, ticks, and the note lines
// under the title beyond the first).
PlotFrame plot_frame(int width, int height, const Axis& x, const Axis& y, std::size_t note_lines = 0);

struct Series {
  std::string label;  // empty: not in the legend
  std::vector<double> x, y;
  Colour colour;
  bool line = true;
  bool markers = true;
};

struct LinePlot {
  std::string title;
  Axis x, y;
  std::vector<Series> series;
  std::vector<std::string> notes;  // lines printed under the title (e.g. fitted exponents)
};

void draw_line_plot(PlotCanvas& canvas, const LinePlot& plot);

// Tukey box statistics: quartiles by linear interpolation, whiskers at the furthest values within
// 1.5 IQR of the box, points beyond them as outliers.
struct BoxStats {
  std::size_t n = 0;
  double min = 0, q1 = 0, median = 0, q3 = 0, max = 0, mean = 0;
  double lower_whisker = 0, upper_whisker = 0;
  std::vector<double> outliers;
};
BoxStats box_stats(std::vector<double> values);  // n = 0 for an empty input

struct BoxGroup {
  std::string label;
  std::vector<double> values;
  Colour colour;
  std::string note;  // printed under the label, e.g. "n=4/6"
};

struct BoxPlot {
  std::string title;
  Axis y;
  std::vector<BoxGroup> groups;
};

void draw_box_plot(PlotCanvas& canvas, const BoxPlot& plot);

// Least-squares fit of log10(y) = log10(c) + k log10(x) over the points with x, y > 0.
struct PowerLawFit {
  double exponent = 0.0, coefficient = 0.0, r_squared = 0.0;
  std::size_t n = 0;
};
std::optional<PowerLawFit> fit_power_law(const std::vector<double>& x, const std::vector<double>& y);

}  // namespace urabench::analysis::figures
