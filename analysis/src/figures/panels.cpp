#include "urabench/analysis/figures/panels.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "urabench/core/map_io.hpp"

namespace urabench::analysis::figures {
namespace {

cv::Mat resize_to(const cv::Mat& m, cv::Size size) {
  if (m.size() == size) return m.clone();
  cv::Mat out;
  // Enlarged cells stay sharp squares; shrunk maps are averaged so thin roads do not vanish.
  const int interpolation = size.width >= m.cols ? cv::INTER_NEAREST : cv::INTER_AREA;
  cv::resize(m, out, size, 0, 0, interpolation);
  return out;
}

cv::Mat colourise(const cv::Mat& grey8, ColourMap map) {
  cv::Mat bgr;
  if (map == ColourMap::viridis) {
    cv::applyColorMap(grey8, bgr, cv::COLORMAP_VIRIDIS);
  } else {
    cv::cvtColor(grey8, bgr, cv::COLOR_GRAY2BGR);
  }
  return bgr;
}

}  // namespace

cv::Size PanelScale::size(int grid_width, int grid_height) const {
  return {std::max(1, static_cast<int>(std::lround(grid_width * cell_px))),
          std::max(1, static_cast<int>(std::lround(grid_height * cell_px)))};
}

cv::Point PanelScale::centre(core::Cell c) const {
  return {static_cast<int>(std::floor((c.x + 0.5) * cell_px)), static_cast<int>(std::floor((c.y + 0.5) * cell_px))};
}

PanelScale scale_for_width(int grid_width, int side) {
  return {grid_width > 0 ? static_cast<double>(side) / grid_width : 1.0};
}

cv::Scalar to_bgr(Colour c) { return {static_cast<double>(c.b), static_cast<double>(c.g), static_cast<double>(c.r)}; }

Colour colour_at(ColourMap map, double v) {
  const auto level = static_cast<std::uint8_t>(std::lround(255.0 * std::clamp(v, 0.0, 1.0)));
  const cv::Mat bgr = colourise(cv::Mat(1, 1, CV_8U, cv::Scalar(level)), map);
  const auto px = bgr.at<cv::Vec3b>(0, 0);
  return {px[2], px[1], px[0]};
}

cv::Mat render_probability(const core::ProbabilityGrid& probability, ColourMap map, PanelScale scale) {
  cv::Mat grey;
  core::to_mat(probability).convertTo(grey, CV_8U, 255.0);
  return resize_to(colourise(grey, map), scale.size(probability.width(), probability.height()));
}

cv::Mat render_mask(const core::BinaryGrid& mask, PanelScale scale) {
  cv::Mat grey;
  core::to_mat(mask).convertTo(grey, CV_8U, 255.0);
  return resize_to(colourise(grey, ColourMap::grey), scale.size(mask.width(), mask.height()));
}

cv::Mat render_image(const cv::Mat& bgr, int grid_width, int grid_height, PanelScale scale) {
  return resize_to(bgr, scale.size(grid_width, grid_height));
}

void tint_cells(cv::Mat& panel, const core::BinaryGrid& cells, Colour colour, double alpha, PanelScale scale) {
  cv::Mat mask8;
  core::to_mat(cells).convertTo(mask8, CV_8U, 255.0);
  cv::Mat mask;
  cv::resize(mask8, mask, panel.size(), 0, 0, cv::INTER_NEAREST);
  (void)scale;  // the mask is fitted to the panel, which was drawn at this scale
  cv::Mat flat(panel.size(), panel.type(), to_bgr(colour));
  cv::Mat blended;
  cv::addWeighted(panel, 1.0 - alpha, flat, alpha, 0.0, blended);
  blended.copyTo(panel, mask);
}

void draw_path(cv::Mat& panel, const std::vector<core::Cell>& path, Colour colour, PanelScale scale, int thickness) {
  if (path.empty()) return;
  const int t = thickness > 0 ? thickness : std::max(2, static_cast<int>(std::lround(scale.cell_px)));
  if (path.size() == 1) {
    cv::circle(panel, scale.centre(path.front()), t, to_bgr(colour), cv::FILLED);
    return;
  }
  std::vector<cv::Point> points;
  points.reserve(path.size());
  for (const core::Cell& c : path) points.push_back(scale.centre(c));
  cv::polylines(panel, points, false, to_bgr(colour), t, cv::LINE_8);
}

void draw_endpoints(cv::Mat& panel, core::Cell start, core::Cell goal, PanelScale scale) {
  const int r = std::max(5, static_cast<int>(std::lround(3 * scale.cell_px)));
  const cv::Point s = scale.centre(start), g = scale.centre(goal);
  cv::circle(panel, s, r + 1, cv::Scalar(0, 0, 0), cv::FILLED, cv::LINE_AA);
  cv::circle(panel, s, r, to_bgr(kStartColour), cv::FILLED, cv::LINE_AA);
  cv::rectangle(panel, cv::Rect(g.x - r - 1, g.y - r - 1, 2 * r + 3, 2 * r + 3), cv::Scalar(0, 0, 0), cv::FILLED);
  cv::rectangle(panel, cv::Rect(g.x - r, g.y - r, 2 * r + 1, 2 * r + 1), to_bgr(kGoalColour), cv::FILLED);
}

void draw_failure_banner(cv::Mat& panel, const std::string& reason) {
  const int h = std::max(28, panel.rows / 7);
  const cv::Rect band(0, 0, panel.cols, std::min(h, panel.rows));
  cv::Mat roi = panel(band);
  cv::Mat red(roi.size(), roi.type(), to_bgr(kFailureColour));
  cv::addWeighted(roi, 0.25, red, 0.75, 0.0, roi);
  const double font = std::clamp(panel.cols / 600.0, 0.4, 1.0);
  cv::putText(panel, "FAILED", {6, static_cast<int>(band.height * 0.55)}, cv::FONT_HERSHEY_SIMPLEX, font,
              cv::Scalar(255, 255, 255), 2, cv::LINE_AA);
  if (!reason.empty()) {
    cv::putText(panel, reason.substr(0, 60), {6, band.height - 5}, cv::FONT_HERSHEY_SIMPLEX, 0.6 * font,
                cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
  }
}

cv::Mat placeholder_panel(cv::Size size, const std::string& message) {
  cv::Mat m(size, CV_8UC3, cv::Scalar(235, 235, 235));
  cv::putText(m, message.substr(0, 48), {8, size.height / 2}, cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(60, 60, 60), 1,
              cv::LINE_AA);
  return m;
}

cv::Mat colour_bar(ColourMap map, int height, const std::string& label) {
  const int bar_w = 18, width = 70, pad = 10;
  cv::Mat out(height, width, CV_8UC3, cv::Scalar(255, 255, 255));
  const int top = pad, bottom = height - pad;
  for (int y = top; y < bottom; ++y) {
    const double v = 1.0 - static_cast<double>(y - top) / std::max(1, bottom - top - 1);
    cv::line(out, {4, y}, {4 + bar_w, y}, to_bgr(colour_at(map, v)));
  }
  cv::rectangle(out, cv::Rect(4, top, bar_w + 1, bottom - top), cv::Scalar(0, 0, 0));
  for (int i = 0; i <= 4; ++i) {
    const double v = 1.0 - i / 4.0;
    const int y = top + static_cast<int>(std::lround((bottom - top - 1) * (1.0 - v)));
    cv::line(out, {4 + bar_w, y}, {8 + bar_w, y}, cv::Scalar(0, 0, 0));
    cv::putText(out, fmt::format("{:.2f}", v), {10 + bar_w, y + 4}, cv::FONT_HERSHEY_SIMPLEX, 0.35,
                cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  }
  // The label runs up the right edge (text drawn flat, then rotated).
  cv::Mat text(16, height, CV_8UC3, cv::Scalar(255, 255, 255));
  cv::putText(text, label.substr(0, 40), {pad, 12}, cv::FONT_HERSHEY_SIMPLEX, 0.4, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  cv::Mat rotated;
  cv::rotate(text, rotated, cv::ROTATE_90_COUNTERCLOCKWISE);
  rotated.copyTo(out(cv::Rect(width - 17, 0, 16, height)));
  return out;
}

}  // namespace urabench::analysis::figures
