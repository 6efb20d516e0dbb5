#pragma once
// Table I scores of the URA* paper for one predicted map against its label, on the traversable class:
// soft Dice loss (the training loss), IoU and recall of the map thresholded at 0.5. Pixels with
// valid == 0 (MRD no-data) are left out of every count.
#include <cstddef>
#include <vector>

#include "urabench/core/grid.hpp"

namespace urabench::segmentation {

// Additive smoothing of the Dice ratio, in the loss and in the score alike.
inline constexpr double kDiceSmooth = 1.0;
inline constexpr float kDecisionThreshold = 0.5f;

struct SegmentationScores {
  double dice_loss = 0;        // 1 - (2 sum(p t) + s) / (sum p + sum t + s), p soft
  double iou_traversable = 0;  // TP / (TP + FP + FN); NaN when the union is empty
  double iou_background = 0;   // TN / (TN + FP + FN); NaN when that union is empty
  double recall = 0;           // TP / (TP + FN); NaN when the label has no traversable pixel
  std::size_t pixels = 0;      // valid pixels counted
};

// InputError when sizes differ. `valid` may be null (all pixels count).
SegmentationScores score_prediction(const core::ProbabilityGrid& probability, const core::BinaryGrid& label,
                                    const core::BinaryGrid* valid);

// Mean and sample SD over images, NaN entries skipped.
struct ScoreSummary {
  std::size_t images = 0;
  double dice_loss_mean = 0, dice_loss_sd = 0;
  double iou_traversable = 0, iou_background = 0, mean_iou = 0;  // fractions, not %
  double recall = 0;
};
ScoreSummary summarize(const std::vector<SegmentationScores>& per_image);

}  // namespace urabench::segmentation
