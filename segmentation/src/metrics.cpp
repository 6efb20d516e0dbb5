// Table I scores; see metrics.hpp.
#include "urabench/segmentation/metrics.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>

#include "urabench/core/error.hpp"

namespace urabench::segmentation {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double ratio(double num, double den) { return den > 0 ? num / den : kNaN; }

struct MeanSd {
  double mean = kNaN, sd = kNaN;
};

MeanSd mean_sd(const std::vector<SegmentationScores>& v, double SegmentationScores::*field) {
  double sum = 0, sq = 0;
  std::size_t n = 0;
  for (const auto& s : v) {
    const double x = s.*field;
    if (std::isnan(x)) continue;
    sum += x;
    ++n;
  }
  MeanSd r;
  if (n == 0) return r;
  r.mean = sum / static_cast<double>(n);
  for (const auto& s : v) {
    if (!std::isnan(s.*field)) sq += (s.*field - r.mean) * (s.*field - r.mean);
  }
  r.sd = n > 1 ? std::sqrt(sq / static_cast<double>(n - 1)) : 0.0;
  return r;
}

}  // namespace

SegmentationScores score_prediction(const core::ProbabilityGrid& probability, const core::BinaryGrid& label,
                                    const core::BinaryGrid* valid) {
  if (probability.width() != label.width() || probability.height() != label.height()) {
    throw core::InputError(fmt::format("prediction is {}x{} but the label is {}x{}", probability.width(),
                                       probability.height(), label.width(), label.height()));
  }
  if (valid != nullptr && (valid->width() != label.width() || valid->height() != label.height())) {
    throw core::InputError("no-data mask and label differ in size");
  }
  double sum_pt = 0, sum_p = 0, sum_t = 0;
  std::size_t tp = 0, fp = 0, fn = 0, tn = 0, n = 0;
  for (std::size_t i = 0; i < label.size(); ++i) {
    if (valid != nullptr && valid->at(i) == 0) continue;
    const double p = probability.at(i);
    const bool t = label.at(i) != 0;
    const bool pred = probability.at(i) >= kDecisionThreshold;
    sum_p += p;
    if (t) {
      sum_t += 1;
      sum_pt += p;
    }
    tp += pred && t;
    fp += pred && !t;
    fn += !pred && t;
    tn += !pred && !t;
    ++n;
  }
  SegmentationScores s;
  s.dice_loss = 1.0 - (2.0 * sum_pt + kDiceSmooth) / (sum_p + sum_t + kDiceSmooth);
  s.iou_traversable = ratio(static_cast<double>(tp), static_cast<double>(tp + fp + fn));
  s.iou_background = ratio(static_cast<double>(tn), static_cast<double>(tn + fp + fn));
  s.recall = ratio(static_cast<double>(tp), static_cast<double>(tp + fn));
  s.pixels = n;
  return s;
}

ScoreSummary summarize(const std::vector<SegmentationScores>& per_image) {
  ScoreSummary r;
  r.images = per_image.size();
  const MeanSd dice = mean_sd(per_image, &SegmentationScores::dice_loss);
  r.dice_loss_mean = dice.mean;
  r.dice_loss_sd = dice.sd;
  r.iou_traversable = mean_sd(per_image, &SegmentationScores::iou_traversable).mean;
  r.iou_background = mean_sd(per_image, &SegmentationScores::iou_background).mean;
  r.mean_iou = (r.iou_traversable + r.iou_background) / 2.0;
  r.recall = mean_sd(per_image, &SegmentationScores::recall).mean;
  return r;
}

}  // namespace urabench::segmentation
