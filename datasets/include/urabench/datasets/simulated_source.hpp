#pragma once
// The `simulated` probability source: a seeded perception-error model applied to the ground truth,
// standing in for a segmentation network when none is trained. Errors, in the order applied:
//  1. misses: a share `thin_fraction` of the missed cells thins the traversable class from its edges
//     inwards (a network under-predicts road width but keeps most of the network connected), the rest
//     drops discs of it (roads cut, as in the paper's Fig. 1);
//  2. false positives: discs of the non-traversable class are added;
//  3. boundary blur: confidence |M - 0.5| ramps up over `boundary_blur` cells from each predicted edge;
//  4. noise: spatially correlated Gaussian noise, then clamping to [0, 1].
// The amounts of 1 and 2 are solved per map so that, thresholded at 0.5, the recall of the
// traversable class and the mean IoU hit the targets; a short fixed-point loop corrects for the
// flips that 3-4 cause. Default targets: the paper's ensembles (Table I: recall 0.50-0.62, IoU
// 61.9-74.5 %). The paper's IoU exceeds its recall, which is impossible for one class, so it is
// read as the mean of the traversable and background IoUs.
#include <cstdint>

#include <nlohmann/json.hpp>

#include "urabench/core/grid.hpp"

namespace urabench::datasets {

struct PerceptionErrorModel {
  double recall = 0.55;         // target recall of the traversable class at M >= 0.5
  // Standard deviation of each image's own recall target around `recall` (seeded per image,
  // clamped to [0.02, 1]): a network does well on some tiles and badly on others, and a map's
  // connectivity follows its own recall, not the mean (issue 21's calibration).
  double recall_spread = 0.0;
  double iou = 0.65;            // target mean IoU (traversable, background) at M >= 0.5
  double thin_fraction = 0.0;   // share of the missed cells taken from road edges rather than discs
  double miss_radius = 10.0;    // mean radius (cells) of a missed disc
  double false_radius = 6.0;    // mean radius (cells) of a false-positive disc
  double boundary_blur = 3.0;   // cells over which confidence ramps up from a predicted edge
  double confidence = 0.4;      // |M - 0.5| away from edges
  double noise = 0.08;          // standard deviation of the added noise
  double noise_scale = 3.0;     // correlation length of the noise (Gaussian sigma, cells)
  int calibration_passes = 3;   // fixed-point corrections of the targets
};

// Reads overrides (keys as the field names) and validates ranges; throws core::InputError.
PerceptionErrorModel perception_model_from_json(const nlohmann::json& config);
nlohmann::json to_json(const PerceptionErrorModel& model);

struct SegmentationScore {
  double recall = 0.0;           // of the traversable class
  double iou_traversable = 0.0;
  double iou_background = 0.0;
  double mean_iou = 0.0;
};
SegmentationScore score_prediction(const core::ProbabilityGrid& probability, const core::BinaryGrid& truth,
                                   float threshold = 0.5f);

// Deterministic for (truth, model, seed); no shared state, so safe to call concurrently.
core::ProbabilityGrid simulate_perception(const core::BinaryGrid& truth, const PerceptionErrorModel& model,
                                          std::uint64_t seed);

}  // namespace urabench::datasets
