#include "urabench/analysis/figures/plots.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace urabench::analysis::figures {
namespace {

constexpr Colour kBlack{0, 0, 0}, kGrid{225, 225, 225}, kText{40, 40, 40};
constexpr int kLeft = 78, kRight = 24, kTop = 64, kBottom = 62;

double to_axis_units(const Axis& a, double v) { return a.log ? std::log10(v) : v; }

std::string tick_label(const Axis& a, double v) {
  if (a.log) {
    const double e = std::log10(v);
    if (std::abs(e - std::round(e)) < 1e-9 && (e >= 4 || e <= -3)) return fmt::format("1e{}", std::lround(e));
  }
  return fmt::format("{:.4g}", v);
}

void draw_axes(PlotCanvas& c, const PlotFrame& f, const std::string& title, const std::vector<std::string>& notes) {
  for (double t : axis_ticks(f.x)) {
    const Point p = f.to_canvas(t, f.y.min);
    c.line({p.x, f.top_left.y}, {p.x, f.bottom_right.y}, kGrid, 1);
    c.line({p.x, f.bottom_right.y}, {p.x, f.bottom_right.y + 5}, kBlack, 1);
    c.text({p.x, f.bottom_right.y + 19}, tick_label(f.x, t), 12, Anchor::middle, kText);
  }
  for (double t : axis_ticks(f.y)) {
    const Point p = f.to_canvas(f.x.min, t);
    c.line({f.top_left.x, p.y}, {f.bottom_right.x, p.y}, kGrid, 1);
    c.line({f.top_left.x - 5, p.y}, {f.top_left.x, p.y}, kBlack, 1);
    c.text({f.top_left.x - 8, p.y + 4}, tick_label(f.y, t), 12, Anchor::end, kText);
  }
  c.rect(f.top_left, f.bottom_right, kBlack, std::nullopt);
  c.text({(f.top_left.x + f.bottom_right.x) / 2, f.bottom_right.y + 42}, f.x.label, 14, Anchor::middle, kBlack);
  c.text({18, (f.top_left.y + f.bottom_right.y) / 2}, f.y.label, 14, Anchor::middle, kBlack, true);
  c.text({f.top_left.x, 22}, title, 16, Anchor::start, kBlack);
  double y = 40;
  for (const std::string& n : notes) {
    c.text({f.top_left.x, y}, n, 12, Anchor::start, kText);
    y += 14;
  }
}

double quantile(const std::vector<double>& sorted, double q) {
  const double pos = q * static_cast<double>(sorted.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(pos));
  const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (pos - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
}

}  // namespace

Axis fit_axis(const std::string& label, const std::vector<double>& values, bool log) {
  Axis a{label, 0.0, 1.0, log};
  double lo = INFINITY, hi = -INFINITY;
  for (double v : values) {
    if (!std::isfinite(v) || (log && v <= 0)) continue;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  if (!std::isfinite(lo)) {
    if (log) a = Axis{label, 1.0, 10.0, true};
    return a;
  }
  if (log) {
    a.min = std::pow(10.0, std::floor(std::log10(lo)));
    a.max = std::pow(10.0, std::ceil(std::log10(hi)));
    if (a.max <= a.min) a.max = a.min * 10.0;
    return a;
  }
  const double span = hi > lo ? hi - lo : std::max(std::abs(hi), 1.0);
  a.min = lo - 0.06 * span;
  a.max = hi + 0.06 * span;
  if (lo >= 0 && a.min < 0) a.min = 0;  // do not invent negative lengths or costs
  return a;
}

std::vector<double> axis_ticks(const Axis& a) {
  std::vector<double> ticks;
  if (a.log) {
    const int e0 = static_cast<int>(std::floor(std::log10(a.min) + 1e-9));
    const int e1 = static_cast<int>(std::ceil(std::log10(a.max) - 1e-9));
    const bool fine = e1 - e0 <= 1;
    for (int e = e0; e <= e1; ++e) {
      for (double m : fine ? std::vector<double>{1, 2, 5} : std::vector<double>{1}) {
        const double v = m * std::pow(10.0, e);
        if (v >= a.min * (1 - 1e-9) && v <= a.max * (1 + 1e-9)) ticks.push_back(v);
      }
    }
    return ticks;
  }
  const double span = a.max - a.min;
  const double raw = span / 6.0;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double step = raw / mag < 1.5 ? mag : raw / mag < 3.5 ? 2 * mag : raw / mag < 7.5 ? 5 * mag : 10 * mag;
  for (double v = std::ceil(a.min / step - 1e-9) * step; v <= a.max + 1e-9 * span; v += step) {
    ticks.push_back(std::abs(v) < 1e-12 * span ? 0.0 : v);
  }
  return ticks;
}

Point PlotFrame::to_canvas(double xv, double yv) const {
  const double fx = (to_axis_units(x, xv) - to_axis_units(x, x.min)) / (to_axis_units(x, x.max) - to_axis_units(x, x.min));
  const double fy = (to_axis_units(y, yv) - to_axis_units(y, y.min)) / (to_axis_units(y, y.max) - to_axis_units(y, y.min));
  return {top_left.x + fx * (bottom_right.x - top_left.x), bottom_right.y - fy * (bottom_right.y - top_left.y)};
}

PlotFrame plot_frame(int width, int height, const Axis& x, const Axis& y, std::size_t note_lines) {
  const double top = kTop + 14.0 * static_cast<double>(note_lines > 1 ? note_lines - 1 : 0);
  return {{static_cast<double>(kLeft), top},
          {static_cast<double>(width - kRight), static_cast<double>(height - kBottom)}, x, y};
}

void draw_line_plot(PlotCanvas& c, const LinePlot& plot) {
  const PlotFrame f = plot_frame(c.width(), c.height(), plot.x, plot.y, plot.notes.size());
  draw_axes(c, f, plot.title, plot.notes);
  for (const Series& s : plot.series) {
    std::vector<Point> pts;
    for (std::size_t i = 0; i < std::min(s.x.size(), s.y.size()); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
      if ((plot.x.log && s.x[i] <= 0) || (plot.y.log && s.y[i] <= 0)) continue;
      pts.push_back(f.to_canvas(s.x[i], s.y[i]));
    }
    if (s.line && pts.size() > 1) c.polyline(pts, s.colour, 2);
    if (s.markers) {
      for (const Point& p : pts) c.circle(p, 3.5, s.colour);
    }
  }
  // Legend inside the frame, top right, one line per series.
  double y = f.top_left.y + 16;
  for (const Series& s : plot.series) {
    if (s.label.empty()) continue;  // unlabelled series (e.g. a sweep's marks) stay out of the legend
    const double x = f.bottom_right.x - 190;
    c.line({x, y - 4}, {x + 22, y - 4}, s.colour, 3);
    c.text({x + 28, y}, s.label, 12, Anchor::start, kBlack);
    y += 16;
  }
}

BoxStats box_stats(std::vector<double> v) {
  BoxStats b;
  v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return !std::isfinite(x); }), v.end());
  b.n = v.size();
  if (v.empty()) return b;
  std::sort(v.begin(), v.end());
  b.min = v.front();
  b.max = v.back();
  b.q1 = quantile(v, 0.25);
  b.median = quantile(v, 0.5);
  b.q3 = quantile(v, 0.75);
  double sum = 0;
  for (double x : v) sum += x;
  b.mean = sum / static_cast<double>(v.size());
  const double iqr = b.q3 - b.q1, lo = b.q1 - 1.5 * iqr, hi = b.q3 + 1.5 * iqr;
  b.lower_whisker = b.q1;
  b.upper_whisker = b.q3;
  for (double x : v) {
    if (x < lo || x > hi) {
      b.outliers.push_back(x);
    } else {
      b.lower_whisker = std::min(b.lower_whisker, x);
      b.upper_whisker = std::max(b.upper_whisker, x);
    }
  }
  return b;
}

void draw_box_plot(PlotCanvas& c, const BoxPlot& plot) {
  const double n = static_cast<double>(std::max<std::size_t>(plot.groups.size(), 1));
  const Axis x{"", 0.0, n, false};
  PlotFrame f = plot_frame(c.width(), c.height(), x, plot.y);
  // Category axis: no numeric ticks, group labels instead.
  for (double t : axis_ticks(f.y)) {
    const Point p = f.to_canvas(0, t);
    c.line({f.top_left.x, p.y}, {f.bottom_right.x, p.y}, kGrid, 1);
    c.text({f.top_left.x - 8, p.y + 4}, tick_label(f.y, t), 12, Anchor::end, kText);
  }
  c.rect(f.top_left, f.bottom_right, kBlack, std::nullopt);
  c.text({18, (f.top_left.y + f.bottom_right.y) / 2}, f.y.label, 14, Anchor::middle, kBlack, true);
  c.text({f.top_left.x, 22}, plot.title, 16, Anchor::start, kBlack);
  c.text({f.top_left.x, 40}, "successful runs; box: quartiles, whiskers: 1.5 IQR, dot: mean, n: successes/problems", 12, Anchor::start,
         kText);
  const double slot = (f.bottom_right.x - f.top_left.x) / n, half = std::min(30.0, slot * 0.3);
  for (std::size_t i = 0; i < plot.groups.size(); ++i) {
    const BoxGroup& g = plot.groups[i];
    const double cx = f.to_canvas(static_cast<double>(i) + 0.5, plot.y.min).x;
    c.text({cx, f.bottom_right.y + 19}, g.label, 13, Anchor::middle, kBlack);
    c.text({cx, f.bottom_right.y + 36}, g.note, 12, Anchor::middle, kText);
    const BoxStats b = box_stats(g.values);
    if (b.n == 0) {
      c.text({cx, (f.top_left.y + f.bottom_right.y) / 2}, "no data", 12, Anchor::middle, kText);
      continue;
    }
    auto yp = [&](double v) { return f.to_canvas(0, v).y; };
    c.line({cx, yp(b.lower_whisker)}, {cx, yp(b.q1)}, g.colour, 1.5);
    c.line({cx, yp(b.q3)}, {cx, yp(b.upper_whisker)}, g.colour, 1.5);
    c.line({cx - half / 2, yp(b.lower_whisker)}, {cx + half / 2, yp(b.lower_whisker)}, g.colour, 1.5);
    c.line({cx - half / 2, yp(b.upper_whisker)}, {cx + half / 2, yp(b.upper_whisker)}, g.colour, 1.5);
    const Colour light{static_cast<std::uint8_t>(255 - (255 - g.colour.r) / 3),
                       static_cast<std::uint8_t>(255 - (255 - g.colour.g) / 3),
                       static_cast<std::uint8_t>(255 - (255 - g.colour.b) / 3)};
    c.rect({cx - half, yp(b.q3)}, {cx + half, yp(b.q1)}, g.colour, light);
    c.line({cx - half, yp(b.median)}, {cx + half, yp(b.median)}, g.colour, 3);
    c.circle({cx, yp(b.mean)}, 3.5, kBlack);
    for (double o : b.outliers) c.circle({cx, yp(o)}, 2.5, g.colour);
  }
}

std::optional<PowerLawFit> fit_power_law(const std::vector<double>& x, const std::vector<double>& y) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0, syy = 0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < std::min(x.size(), y.size()); ++i) {
    if (!(x[i] > 0) || !(y[i] > 0) || !std::isfinite(x[i]) || !std::isfinite(y[i])) continue;
    const double lx = std::log10(x[i]), ly = std::log10(y[i]);
    sx += lx, sy += ly, sxx += lx * lx, sxy += lx * ly, syy += ly * ly;
    ++n;
  }
  const double dn = static_cast<double>(n);
  const double vx = sxx - sx * sx / dn;
  if (n < 2 || vx <= 1e-12) return std::nullopt;
  PowerLawFit fit;
  fit.n = n;
  fit.exponent = (sxy - sx * sy / dn) / vx;
  fit.coefficient = std::pow(10.0, (sy - fit.exponent * sx) / dn);
  const double vy = syy - sy * sy / dn;
  fit.r_squared = vy > 1e-300 ? fit.exponent * fit.exponent * vx / vy : 1.0;
  return fit;
}

}  // namespace urabench::analysis::figures
