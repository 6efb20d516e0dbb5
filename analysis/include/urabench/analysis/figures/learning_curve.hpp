#pragma once
// The learning-curve figure of issue 21: training loss and validation IoU per epoch, one line per
// ensemble member, from the learning_curve.csv that scripts/train-models.sh writes (and a
// model-map run directory carries). Plain data in, LinePlots out; no harness types.
#include <filesystem>
#include <string>
#include <vector>

#include "urabench/analysis/figures/plots.hpp"

namespace urabench::analysis::figures {

struct LearningCurvePoint {
  std::string member;  // "unet", "deeplabv3plus"
  int epoch = 0;
  double loss = 0, val_iou = 0;  // val_iou as a fraction
};

// Reads "member,epoch,loss,val_dice_loss,val_iou,seconds,learning_rate" rows. Throws
// core::InputError naming the file and line on another header, a short row or a non-number.
std::vector<LearningCurvePoint> read_learning_curve_csv(const std::filesystem::path& file);

// [0]: loss per epoch, [1]: validation IoU (%) per epoch; members in order of first appearance.
std::vector<LinePlot> learning_curve_plots(const std::vector<LearningCurvePoint>& points);

}  // namespace urabench::analysis::figures
