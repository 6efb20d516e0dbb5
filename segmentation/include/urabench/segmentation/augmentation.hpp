#pragma once
// Training-time augmentation of the URA* paper (Section III-A): random crop, horizontal flip,
// vertical flip and random rotation, each applied with probability 0.75.
#include <random>

#include <opencv2/core.hpp>

namespace urabench::segmentation {

struct AugmentationConfig {
  double crop = 0.75, horizontal_flip = 0.75, vertical_flip = 0.75, rotation = 0.75;
  // A random crop takes a window of side in [crop_min_scale, 1] x input_size and resizes it up.
  double crop_min_scale = 0.75;
  // Probability of a rotation by 90, 180 or 270 degrees (exact: no resampling, no uncovered corners).
  double right_angle_rotation = 0;
  // The least fraction of a window's pixels that must have imagery (valid). A window below it is
  // drawn again, up to kWindowDraws times, keeping the best. MRD training tiles are 25-83 % no-data
  // (pure white), the test tiles none: uniform windows would spend half of every batch on blank
  // paper. 0 draws once, anywhere.
  double min_valid_fraction = 0;
  static constexpr int kWindowDraws = 16;
  static AugmentationConfig none() { return {0, 0, 0, 0, 1, 0, 0}; }
};

// One training example: 8-bit RGB, label 0/1 (CV_8U), valid 0/1 (CV_8U, 0 on no-data).
struct TrainingSample {
  cv::Mat rgb, label, valid;
};

// Cuts an input_size x input_size example out of `sample` (at a random place when it is larger) and
// augments it (crop, flips, right-angle rotation, rotation, in that order). Rotation fills the uncovered corners as no-data (valid = 0).
TrainingSample augment(const TrainingSample& sample, int input_size, const AugmentationConfig& config,
                       std::mt19937_64& rng);

}  // namespace urabench::segmentation
