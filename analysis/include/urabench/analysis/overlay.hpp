#pragma once
// Drawing a planned path over its probability map (grey = M(s), white = surely traversable).
#include <opencv2/core.hpp>
#include <vector>

#include "urabench/core/cell.hpp"
#include "urabench/core/grid.hpp"

namespace urabench::analysis {

struct OverlayStyle {
  int scale = 1;                          // output pixels per grid cell
  cv::Scalar path_colour{0, 0, 255};      // BGR red
  cv::Scalar start_colour{0, 200, 0};     // green
  cv::Scalar goal_colour{255, 0, 0};      // blue
};

// A BGR image of the map with the path's cells painted and start/goal marked with discs.
cv::Mat draw_path_overlay(const core::ProbabilityGrid& probability, const std::vector<core::Cell>& path,
                          core::Cell start, core::Cell goal, const OverlayStyle& style = {});

}  // namespace urabench::analysis
