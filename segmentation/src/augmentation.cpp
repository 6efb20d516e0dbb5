// Augmentation; see augmentation.hpp. Labels and no-data masks use nearest-neighbour sampling so
// they stay 0/1.
#include "urabench/segmentation/augmentation.hpp"

#include <algorithm>
#include <opencv2/imgproc.hpp>

#include "urabench/segmentation/label_resize.hpp"

namespace urabench::segmentation {
namespace {

bool chance(double p, std::mt19937_64& rng) { return std::uniform_real_distribution<double>(0, 1)(rng) < p; }

int uniform_int(int lo, int hi, std::mt19937_64& rng) { return std::uniform_int_distribution<int>(lo, hi)(rng); }

void resize_all(TrainingSample& s, int size) {
  if (s.rgb.cols == size && s.rgb.rows == size) return;
  cv::resize(s.rgb, s.rgb, {size, size}, 0, 0, cv::INTER_LINEAR);
  s.label = resize_label(s.label, {size, size});
  s.valid = resize_label(s.valid, {size, size});
}

}  // namespace

TrainingSample augment(const TrainingSample& sample, int input_size, const AugmentationConfig& config,
                       std::mt19937_64& rng) {
  // The window: input_size at a random place, or a smaller random window (the random crop) that is
  // then resized up to input_size.
  int side = input_size;
  if (chance(config.crop, rng)) {
    side = std::max(8, static_cast<int>(input_size * std::uniform_real_distribution<double>(config.crop_min_scale, 1.0)(rng)));
  }
  const int w = sample.rgb.cols, h = sample.rgb.rows;
  const int cw = std::min(side, w), ch = std::min(side, h);
  auto draw = [&] { return cv::Rect(uniform_int(0, w - cw, rng), uniform_int(0, h - ch, rng), cw, ch); };
  cv::Rect window = draw();
  if (config.min_valid_fraction > 0) {
    const double area = static_cast<double>(cw) * ch;
    double best = cv::countNonZero(sample.valid(window)) / area;
    for (int i = 1; i < AugmentationConfig::kWindowDraws && best < config.min_valid_fraction; ++i) {
      const cv::Rect candidate = draw();
      const double valid = cv::countNonZero(sample.valid(candidate)) / area;
      if (valid > best) best = valid, window = candidate;
    }
  }
  TrainingSample out{sample.rgb(window).clone(), sample.label(window).clone(), sample.valid(window).clone()};
  resize_all(out, input_size);

  if (chance(config.horizontal_flip, rng)) {
    for (cv::Mat* m : {&out.rgb, &out.label, &out.valid}) cv::flip(*m, *m, 1);
  }
  if (chance(config.vertical_flip, rng)) {
    for (cv::Mat* m : {&out.rgb, &out.label, &out.valid}) cv::flip(*m, *m, 0);
  }
  if (chance(config.right_angle_rotation, rng)) {
    constexpr cv::RotateFlags kTurns[] = {cv::ROTATE_90_CLOCKWISE, cv::ROTATE_180, cv::ROTATE_90_COUNTERCLOCKWISE};
    const cv::RotateFlags turn = kTurns[uniform_int(0, 2, rng)];
    for (cv::Mat* m : {&out.rgb, &out.label, &out.valid}) cv::rotate(*m, *m, turn);
  }
  if (chance(config.rotation, rng)) {
    const double angle = std::uniform_real_distribution<double>(-180.0, 180.0)(rng);
    const cv::Point2f centre(input_size / 2.0f, input_size / 2.0f);
    const cv::Mat rot = cv::getRotationMatrix2D(centre, angle, 1.0);
    const cv::Size size(input_size, input_size);
    cv::warpAffine(out.rgb, out.rgb, rot, size, cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar(255, 255, 255));
    cv::warpAffine(out.label, out.label, rot, size, cv::INTER_NEAREST, cv::BORDER_CONSTANT, cv::Scalar(0));
    cv::warpAffine(out.valid, out.valid, rot, size, cv::INTER_NEAREST, cv::BORDER_CONSTANT, cv::Scalar(0));
    // Keep the convention that no-data is pure white, also where linear sampling blended the edge.
    out.rgb.setTo(cv::Scalar(255, 255, 255), out.valid == 0);
  }
  return out;
}

}  // namespace urabench::segmentation
