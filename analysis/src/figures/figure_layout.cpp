#include "urabench/analysis/figures/figure_layout.hpp"

#include <algorithm>
#include <opencv2/imgproc.hpp>

namespace urabench::analysis::figures {
namespace {

constexpr int kColourBarWidth = 70;
constexpr double kLegendFont = 0.5;

int legend_entry_width(const LegendEntry& e) {
  int baseline = 0;
  const cv::Size t = cv::getTextSize(e.label, cv::FONT_HERSHEY_SIMPLEX, kLegendFont, 1, &baseline);
  return 34 + t.width + 18;  // mark, gap, text, spacing
}

// Entries flow left to right and wrap at `width`; returns the number of rows.
int legend_rows(const std::vector<LegendEntry>& legend, int width) {
  if (legend.empty()) return 0;
  int rows = 1, x = 0;
  for (const LegendEntry& e : legend) {
    const int w = legend_entry_width(e);
    if (x > 0 && x + w > width) {
      ++rows;
      x = 0;
    }
    x += w;
  }
  return rows;
}

void draw_mark(cv::Mat& m, cv::Point at, const LegendEntry& e) {
  const cv::Scalar c = to_bgr(e.colour);
  switch (e.mark) {
    case LegendMark::line: cv::line(m, {at.x, at.y}, {at.x + 26, at.y}, c, 3); break;
    case LegendMark::disc: cv::circle(m, {at.x + 13, at.y}, 6, c, cv::FILLED, cv::LINE_AA); break;
    case LegendMark::square: cv::rectangle(m, cv::Rect(at.x + 7, at.y - 6, 13, 13), c, cv::FILLED); break;
    case LegendMark::patch: cv::rectangle(m, cv::Rect(at.x, at.y - 7, 26, 15), c, cv::FILLED); break;
  }
  if (e.mark != LegendMark::line) {
    cv::rectangle(m, cv::Rect(at.x, at.y - 8, 27, 17), cv::Scalar(0, 0, 0), 1);
  }
}

}  // namespace

FigureLayout layout_figure(const FigureSpec& spec) {
  FigureLayout l;
  int x = kFigureMargin, tallest = 0;
  const int top = kFigureMargin + kTitleHeight + kCaptionHeight;
  for (const Panel& p : spec.panels) {
    l.panels.emplace_back(x, top, p.image.cols, p.image.rows);
    x += p.image.cols + kFigureGap;
    tallest = std::max(tallest, p.image.rows);
  }
  if (spec.panels.empty()) x += kFigureGap;
  if (spec.colour_bar) {
    l.colour_bar = cv::Rect(x, top, kColourBarWidth, std::max(tallest, 60));
    x += kColourBarWidth + kFigureGap;
  }
  const int width = std::max(x - kFigureGap + kFigureMargin, 320);
  int y = top + std::max(tallest, l.colour_bar.height) + kFigureGap;
  const int rows = legend_rows(spec.legend, width - 2 * kFigureMargin);
  if (rows > 0) {
    l.legend = cv::Rect(kFigureMargin, y, width - 2 * kFigureMargin, rows * kLegendRow);
    y += l.legend.height + kFigureGap / 2;
  }
  l.size = cv::Size(width, y + kFigureMargin - kFigureGap / 2);
  return l;
}

cv::Mat compose_figure(const FigureSpec& spec) {
  const FigureLayout l = layout_figure(spec);
  cv::Mat out(l.size, CV_8UC3, cv::Scalar(255, 255, 255));
  cv::putText(out, spec.title, {kFigureMargin, kFigureMargin + 22}, cv::FONT_HERSHEY_SIMPLEX, 0.7, cv::Scalar(0, 0, 0),
              2, cv::LINE_AA);
  for (std::size_t i = 0; i < spec.panels.size(); ++i) {
    const cv::Rect& r = l.panels[i];
    spec.panels[i].image.copyTo(out(r));
    cv::putText(out, spec.panels[i].caption, {r.x, r.y - 7}, cv::FONT_HERSHEY_SIMPLEX, 0.55, cv::Scalar(0, 0, 0), 1,
                cv::LINE_AA);
  }
  if (spec.colour_bar) {
    colour_bar(*spec.colour_bar, l.colour_bar.height, spec.colour_bar_label).copyTo(out(l.colour_bar));
  }
  int x = l.legend.x, y = l.legend.y + kLegendRow / 2;
  for (const LegendEntry& e : spec.legend) {
    const int w = legend_entry_width(e);
    if (x > l.legend.x && x + w > l.legend.x + l.legend.width) {
      x = l.legend.x;
      y += kLegendRow;
    }
    draw_mark(out, {x, y}, e);
    cv::putText(out, e.label, {x + 34, y + 5}, cv::FONT_HERSHEY_SIMPLEX, kLegendFont, cv::Scalar(0, 0, 0), 1,
                cv::LINE_AA);
    x += w;
  }
  return out;
}

}  // namespace urabench::analysis::figures
