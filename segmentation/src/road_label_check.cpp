// Road label check; see road_label_check.hpp.
#include "urabench/segmentation/road_label_check.hpp"

#include <fmt/format.h>

#include <opencv2/imgproc.hpp>

namespace urabench::segmentation {

LabelShape label_shape(const cv::Mat& label) {
  CV_Assert(label.type() == CV_8U);
  const cv::Mat on = label != 0;
  LabelShape s;
  cv::Mat pieces;
  s.components = cv::connectedComponents(on, pieces, 8, CV_32S) - 1;
  const int pixels = cv::countNonZero(on);
  if (pixels > 0) {
    cv::Mat core;
    cv::erode(on, core, cv::getStructuringElement(cv::MORPH_RECT, {9, 9}));
    s.thick_fraction = static_cast<double>(cv::countNonZero(core)) / pixels;
  }
  return s;
}

std::optional<std::string> road_label_problem(const cv::Mat& label) {
  const LabelShape s = label_shape(label);
  if (s.components <= kMaxRoadLabelComponents) return std::nullopt;
  return fmt::format("not a road map: {} separate pieces (a road network has a few; at most {} are accepted), {:.0f} % "
                     "of its pixels wider than 9 px; building footprints look like this",
                     s.components, kMaxRoadLabelComponents, 100 * s.thick_fraction);
}

}  // namespace urabench::segmentation
