// Centre-aligned nearest-neighbour resize; see label_resize.hpp.
#include "urabench/segmentation/label_resize.hpp"

#include <opencv2/imgproc.hpp>

namespace urabench::segmentation {

cv::Mat resize_label(const cv::Mat& label, cv::Size size) {
  if (label.size() == size) return label.clone();
  cv::Mat out;
  cv::resize(label, out, size, 0, 0, cv::INTER_NEAREST_EXACT);
  return out;
}

}  // namespace urabench::segmentation
