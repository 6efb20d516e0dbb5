// Labels resized beside their images must stay on them: the contract of resize_label.
#include "urabench/segmentation/label_resize.hpp"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

namespace urabench::segmentation {
namespace {

// Column centroid of a 0/1 mask, in pixel indices.
double column_centroid(const cv::Mat& mask) {
  const cv::Moments m = cv::moments(mask, true);
  return m.m10 / m.m00;
}

// A 5 px wide vertical road at 100 positions of a 1500 px label, resized to 600 px (an MRD tile at
// the planning scale) and to 1024 px (a test image): the road's centre must land where the scale puts
// it, (c + 0.5) * dst / src - 0.5, with no bias. OpenCV's INTER_NEAREST puts it 0.33-0.49 px
// towards the origin on average at these sizes; one position alone can be off by up to half a pixel
// either way.
TEST(LabelResize, KeepsRoadsCentredOnTheImageGrid) {
  for (const int dst : {600, 1024, 2000}) {
    double bias = 0, worst = 0;
    for (int left = 700; left < 800; ++left) {
      cv::Mat label = cv::Mat::zeros(1500, 1500, CV_8U);
      label.colRange(left, left + 5).setTo(1);
      const cv::Mat small = resize_label(label, {dst, dst});
      ASSERT_EQ(small.size(), cv::Size(dst, dst));
      ASSERT_EQ(small.type(), CV_8U);
      const double expected = (left + 2 + 0.5) * dst / 1500.0 - 0.5;
      const double error = column_centroid(small) - expected;
      bias += error / 100;
      worst = std::max(worst, std::abs(error));
    }
    EXPECT_LT(std::abs(bias), 0.05) << "to " << dst << " px";
    EXPECT_LE(worst, 0.5 + 1e-9) << "to " << dst << " px";
  }
}

TEST(LabelResize, KeepsValuesAndSameSizeIsACopy) {
  cv::Mat label(7, 5, CV_8U);
  cv::randu(label, 0, 2);
  const cv::Mat same = resize_label(label, label.size());
  EXPECT_EQ(cv::countNonZero(same != label), 0);
  EXPECT_NE(same.data, label.data);
  const cv::Mat big = resize_label(label, {50, 70});
  double lo = 0, hi = 0;
  cv::minMaxLoc(big, &lo, &hi);
  EXPECT_GE(lo, 0);
  EXPECT_LE(hi, 1);
  // A 10x integer upscale repeats every pixel 10 times.
  for (int y = 0; y < 70; ++y)
    for (int x = 0; x < 50; ++x) ASSERT_EQ(big.at<std::uint8_t>(y, x), label.at<std::uint8_t>(y / 10, x / 10));
}

}  // namespace
}  // namespace urabench::segmentation
