// Table I scores against a hand-computed example, and the no-data exclusion.
#include <gtest/gtest.h>

#include <cmath>

#include "urabench/core/error.hpp"
#include "urabench/segmentation/metrics.hpp"

namespace {

using urabench::core::BinaryGrid;
using urabench::core::ProbabilityGrid;
using namespace urabench::segmentation;

// 2x3 example. label:   1 1 0 / 0 1 0
//              p:       .9 .4 .6 / .2 .8 .1   -> thresholded 1 0 1 / 0 1 0
// TP = 2 (0,0),(1,1); FN = 1 (1,0); FP = 1 (2,0); TN = 2.
// sum(p t) = .9 + .4 + .8 = 2.1; sum p = 3.0; sum t = 3.
struct Example {
  ProbabilityGrid p{3, 2};
  BinaryGrid t{3, 2};
  Example() {
    const float pv[] = {0.9f, 0.4f, 0.6f, 0.2f, 0.8f, 0.1f};
    const std::uint8_t tv[] = {1, 1, 0, 0, 1, 0};
    for (int i = 0; i < 6; ++i) {
      p.at(static_cast<std::size_t>(i)) = pv[i];
      t.at(static_cast<std::size_t>(i)) = tv[i];
    }
  }
};

TEST(SegmentationScores, MatchHandComputedExample) {
  const Example e;
  const SegmentationScores s = score_prediction(e.p, e.t, nullptr);
  EXPECT_NEAR(s.dice_loss, 1.0 - (2 * 2.1 + 1.0) / (3.0 + 3.0 + 1.0), 1e-6);
  EXPECT_DOUBLE_EQ(s.iou_traversable, 2.0 / 4.0);  // TP / (TP + FP + FN)
  EXPECT_DOUBLE_EQ(s.iou_background, 2.0 / 4.0);   // TN / (TN + FP + FN)
  EXPECT_DOUBLE_EQ(s.recall, 2.0 / 3.0);
  EXPECT_EQ(s.pixels, 6u);
}

TEST(SegmentationScores, NoDataPixelsAreLeftOut) {
  const Example e;
  BinaryGrid valid(3, 2, 1);
  valid.at(2) = 0;  // drop the false positive
  valid.at(1) = 0;  // and the false negative
  const SegmentationScores s = score_prediction(e.p, e.t, &valid);
  EXPECT_EQ(s.pixels, 4u);
  EXPECT_DOUBLE_EQ(s.iou_traversable, 1.0);
  EXPECT_DOUBLE_EQ(s.recall, 1.0);
  // sum(p t) = .9 + .8, sum p = .9 + .2 + .8 + .1, sum t = 2
  EXPECT_NEAR(s.dice_loss, 1.0 - (2 * 1.7 + 1.0) / (2.0 + 2.0 + 1.0), 1e-6);
}

TEST(SegmentationScores, UndefinedRatiosAreNaNAndSkippedInTheSummary) {
  const ProbabilityGrid p(2, 2, 0.1f);
  const BinaryGrid t(2, 2, 0);
  const SegmentationScores empty = score_prediction(p, t, nullptr);
  EXPECT_TRUE(std::isnan(empty.recall));
  EXPECT_TRUE(std::isnan(empty.iou_traversable));
  const Example e;
  const SegmentationScores full = score_prediction(e.p, e.t, nullptr);
  const ScoreSummary sum = summarize({empty, full});
  EXPECT_EQ(sum.images, 2u);
  EXPECT_DOUBLE_EQ(sum.recall, full.recall);
  EXPECT_DOUBLE_EQ(sum.dice_loss_mean, (empty.dice_loss + full.dice_loss) / 2);
  // Sample SD of two values a, b is |a - b| / sqrt(2).
  EXPECT_NEAR(sum.dice_loss_sd, std::abs(empty.dice_loss - full.dice_loss) / std::sqrt(2.0), 1e-12);
  EXPECT_DOUBLE_EQ(sum.mean_iou, (sum.iou_traversable + sum.iou_background) / 2);
}

TEST(SegmentationScores, SizeMismatchIsAnInputError) {
  EXPECT_THROW(score_prediction(ProbabilityGrid(3, 2), BinaryGrid(2, 3), nullptr), urabench::core::InputError);
}

}  // namespace
