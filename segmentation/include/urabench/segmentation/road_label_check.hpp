#pragma once
// Is a label a road map? MRD labels are road networks drawn as lines of a few pixels' width: a
// handful of connected pieces per tile (the 49 test labels have at most 14). Seventeen of the 56
// training labels in the data root are building footprints instead (Massachusetts Buildings tiles
// of the same names: 131-3215 separate blobs, many wider than any road line); trained on, they
// teach the network that roofs are traversable. `segment train` leaves such pairs out and says so.
#include <optional>
#include <string>

#include <opencv2/core.hpp>

namespace urabench::segmentation {

struct LabelShape {
  int components = 0;           // 8-connected pieces of the labelled class
  double thick_fraction = 0.0;  // of its pixels, those that survive an erosion by a 9 x 9 square
};

// label: CV_8U, nonzero = labelled class, at the label file's own resolution.
LabelShape label_shape(const cv::Mat& label);

// Above this many pieces a label is not a road map: roads form connected networks.
inline constexpr int kMaxRoadLabelComponents = 60;

// nullopt when `label` looks like a road map, else why not (for a message naming the file).
std::optional<std::string> road_label_problem(const cv::Mat& label);

}  // namespace urabench::segmentation
