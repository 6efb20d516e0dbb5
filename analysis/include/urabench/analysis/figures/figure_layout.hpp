#pragma once
// Panels side by side under a title, each with a caption, then a legend row and an optional colour
// scale: the shape of the paper's Figures 2 and 3. The layout is computed separately from drawing so
// that callers (and tests) know where each panel landed.
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "urabench/analysis/figures/palette.hpp"
#include "urabench/analysis/figures/panels.hpp"

namespace urabench::analysis::figures {

struct Panel {
  cv::Mat image;  // CV_8UC3
  std::string caption;
};

enum class LegendMark { line, disc, square, patch };
struct LegendEntry {
  std::string label;
  Colour colour;
  LegendMark mark = LegendMark::line;
};

struct FigureSpec {
  std::string title;
  std::vector<Panel> panels;
  std::vector<LegendEntry> legend;
  std::optional<ColourMap> colour_bar;  // drawn right of the panels, as tall as the tallest one
  std::string colour_bar_label = "M(s): P(traversable)";
};

struct FigureLayout {
  cv::Size size;
  std::vector<cv::Rect> panels;  // where each panel's image is copied
  cv::Rect colour_bar;           // empty when there is none
  cv::Rect legend;               // empty when there is none
};

inline constexpr int kFigureMargin = 12, kFigureGap = 12, kTitleHeight = 34, kCaptionHeight = 24, kLegendRow = 26;

FigureLayout layout_figure(const FigureSpec& spec);
cv::Mat compose_figure(const FigureSpec& spec);

}  // namespace urabench::analysis::figures
