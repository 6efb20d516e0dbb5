#pragma once
// Raster panels of one planning grid, drawn with OpenCV, as in the paper's Figures 2 (segmentation)
// and 3 (planned paths): a map, an aerial image or a mask, with paths, start/goal markers, the
// cells a replanner's sensor revealed, and a banner for a failed run.
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "urabench/analysis/figures/palette.hpp"
#include "urabench/core/cell.hpp"
#include "urabench/core/grid.hpp"

namespace urabench::analysis::figures {

enum class ColourMap {
  grey,     // M = 0 black ... M = 1 white: coloured paths stay readable on it
  viridis,  // perceptually uniform, for probability maps without paths (Figure 2)
};

// Cell (x, y) covers pixels [x * cell_px, (x + 1) * cell_px); cell_px < 1 shrinks a large grid.
struct PanelScale {
  double cell_px = 1.0;
  cv::Size size(int grid_width, int grid_height) const;
  cv::Point centre(core::Cell c) const;  // the pixel at the cell's centre
};

// The scale that makes a grid `side` pixels wide.
PanelScale scale_for_width(int grid_width, int side);

cv::Scalar to_bgr(Colour c);
// The colour map's colour of a probability v in [0, 1] (clamped).
Colour colour_at(ColourMap map, double v);

cv::Mat render_probability(const core::ProbabilityGrid& probability, ColourMap map, PanelScale scale);
cv::Mat render_mask(const core::BinaryGrid& mask, PanelScale scale);  // traversable white
// An aerial image (BGR) fitted to the grid's panel size.
cv::Mat render_image(const cv::Mat& bgr, int grid_width, int grid_height, PanelScale scale);

// Blends `colour` over every cell set in `cells` (same size as the panel's grid).
void tint_cells(cv::Mat& panel, const core::BinaryGrid& cells, Colour colour, double alpha, PanelScale scale);
// Draws the path through its cells' centres; thickness 0 picks one that stays visible when shrunk.
void draw_path(cv::Mat& panel, const std::vector<core::Cell>& path, Colour colour, PanelScale scale, int thickness = 0);
// Start: green disc; goal: cyan square; both outlined in black.
void draw_endpoints(cv::Mat& panel, core::Cell start, core::Cell goal, PanelScale scale);
// A red banner across the top of the panel: "FAILED" and the reason.
void draw_failure_banner(cv::Mat& panel, const std::string& reason);
// A panel of the given size saying why it is empty (no image, no prediction).
cv::Mat placeholder_panel(cv::Size size, const std::string& message);

// A vertical colour scale from 1 (top) to 0 (bottom) with tick labels, `height` pixels tall.
cv::Mat colour_bar(ColourMap map, int height, const std::string& label);

}  // namespace urabench::analysis::figures
