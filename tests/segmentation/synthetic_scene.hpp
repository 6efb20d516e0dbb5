#pragma once
// Tiny synthetic aerial scenes drawn with OpenCV: a grey road (the traversable class) across a
// textured green field, seeded, with the matching 0/1 label.
#include <opencv2/imgproc.hpp>
#include <random>

#include "urabench/segmentation/training.hpp"

namespace urabench::test {

inline segmentation::LabelledImage synthetic_scene(int width, int height, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<int> noise(-20, 20), px(0, width - 1), py(0, height - 1);
  cv::Mat rgb(height, width, CV_8UC3), label = cv::Mat::zeros(height, width, CV_8U);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      rgb.at<cv::Vec3b>(y, x) = cv::Vec3b(static_cast<uchar>(60 + noise(rng)), static_cast<uchar>(140 + noise(rng)),
                                          static_cast<uchar>(50 + noise(rng)));
    }
  }
  const int thickness = std::max(4, width / 10);
  for (int r = 0; r < 2; ++r) {
    const cv::Point a(px(rng), 0), b(px(rng), height - 1), c(0, py(rng)), d(width - 1, py(rng));
    const cv::Point from = r == 0 ? a : c, to = r == 0 ? b : d;
    cv::line(rgb, from, to, cv::Scalar(170, 170, 165), thickness);
    cv::line(label, from, to, cv::Scalar(1), thickness);
  }
  return {"synthetic_" + std::to_string(seed), rgb, label};
}

}  // namespace urabench::test
