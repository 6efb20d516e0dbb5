#include "urabench/analysis/overlay.hpp"

#include <opencv2/imgproc.hpp>

#include "urabench/core/map_io.hpp"

namespace urabench::analysis {

cv::Mat draw_path_overlay(const core::ProbabilityGrid& probability, const std::vector<core::Cell>& path,
                          core::Cell start, core::Cell goal, const OverlayStyle& style) {
  cv::Mat grey, bgr;
  core::to_mat(probability).convertTo(grey, CV_8U, 255.0);
  cv::cvtColor(grey, bgr, cv::COLOR_GRAY2BGR);
  if (style.scale > 1) cv::resize(bgr, bgr, {}, style.scale, style.scale, cv::INTER_NEAREST);
  const int s = style.scale;
  for (const core::Cell& c : path) {
    cv::rectangle(bgr, cv::Rect(c.x * s, c.y * s, s, s), style.path_colour, cv::FILLED);
  }
  const int radius = std::max(3, 3 * s);
  cv::circle(bgr, {start.x * s + s / 2, start.y * s + s / 2}, radius, style.start_colour, cv::FILLED);
  cv::circle(bgr, {goal.x * s + s / 2, goal.y * s + s / 2}, radius, style.goal_colour, cv::FILLED);
  return bgr;
}

}  // namespace urabench::analysis
