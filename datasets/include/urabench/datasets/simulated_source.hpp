#pragma once
// The `simulated` probability source: a seeded perception-error model applied to the ground truth,
// standing in for a segmentation network when none is trained. Errors, in the order applied:
//  1. misses: a share `thin_fraction` of the missed cells thins the traversable class from its edges
//     inwards (a network under-predicts road width but keeps most of the network connected), a share
//     `pinhole_misses` is taken one cell at a time (dashed roads), the rest drops discs of it (roads
//     cut, as in the paper's Fig. 1), centred away from the through roads with `central_roads`;
//  2. false positives: discs of the non-traversable class are added, a share `fringe_positives` of
//     them centred beside the roads (roads predicted wider than their labels);
//  3. boundary blur: confidence |M - 0.5| ramps up over `boundary_blur` cells from each predicted edge;
//  4. noise: spatially correlated Gaussian noise, then clamping to [0, 1].
// The amounts of 1 and 2 are solved per map so that, thresholded at 0.5, the recall of the
// traversable class and the mean IoU hit the targets; a short fixed-point loop corrects for the
// flips that 3-4 cause. This struct's defaults are the preset "paper": the paper's ensembles
// (Table I: recall 0.50-0.62, IoU 61.9-74.5 %; the paper's IoU exceeds its recall, which is
// impossible for one class, so it is read as the mean of the traversable and background IoUs).
// The source's default is the preset "cpu-ensemble-3" (cpu_ensemble_3_perception()): maps whose
// connectivity, gaps and blobs are a real network's, which decide the planners' results more than
// recall and IoU do (results/simulated-calibration.md).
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
  // Share of the missed cells taken one at a time (anywhere on the roads) rather than in discs: a
  // network's roads come out dashed. An isolated missed cell cuts no road two or more cells wide
  // (8-connected, the road's other cells go round it) but breaks its centre line into short gaps.
  double pinhole_misses = 0.0;
  double miss_radius = 10.0;    // mean radius (cells) of a missed disc
  double false_radius = 6.0;    // mean radius (cells) of a false-positive disc
  // Missed discs are shallow as often as deep: each one's |M - 0.5| is `confidence` times a factor
  // drawn from U(1 - shallow_misses, 1), at least 0.1, so with 1 many misses lie between 0.3 and
  // 0.5 (a network that is unsure, not wrong; A** at 0.3 recovers them), and above 1 a share of
  // them lies just below 0.5. 0: every miss as deep as the rest.
  double shallow_misses = 0.0;
  // 0: disc radii are the mean radius times U(0.5, 1.5). Above 0: times a log-normal factor of
  // this sigma (median 1), so that most blobs and gaps are small and a few are large, as a
  // network's are.
  double radius_spread = 0.0;
  // The same for the false-positive discs alone; below 0 (the default) they follow
  // `radius_spread`. A network's false positives are mostly small and few are large, with a
  // shorter tail than its gaps along the roads.
  double false_radius_spread = -1.0;
  // Above 0: missed discs avoid the through roads. Each road cell's use is the share of sampled
  // shortest paths along the roads (between random road cells) that pass within a cell of it,
  // scaled to 1 at the most used; a disc centre is kept with probability exp(-central_roads * use).
  // A network misses the faint side roads and keeps the main ones, which the problems' paths
  // take (results/simulated-calibration.md); 0: centres anywhere on the roads.
  double central_roads = 0.0;
  // Share of the false-positive cells in discs centred beside the roads (background cells next to
  // a road cell): a network's roads come out wider than their labels. 0: centres anywhere.
  double fringe_positives = 0.0;
  double boundary_blur = 3.0;   // cells over which confidence ramps up from a predicted edge
  double confidence = 0.4;      // |M - 0.5| away from edges
  // Above 0: |M - 0.5| of the cells predicted traversable instead (a network is surer of what is
  // not a road than of what is); 0: `confidence` for both classes.
  double positive_confidence = 0.0;
  double noise = 0.08;          // standard deviation of the added noise
  double noise_scale = 3.0;     // correlation length of the noise (Gaussian sigma, cells)
  int calibration_passes = 3;   // fixed-point corrections of the targets
};

// The preset "cpu-ensemble": the parameters at which the simulated maps of the authors' 49 MRD
// problems reproduce the statistics of urabench's first CPU-trained ensemble's maps of them (recall,
// IoU, connectivity at 0.5 and 0.3, gaps, false-positive blobs, mean M on and off roads;
// results/simulated-calibration.md, scripts/simulated-calibration.sh).
PerceptionErrorModel cpu_ensemble_perception();

// The preset "cpu-ensemble-3": the same for the third CPU recipe's ensemble (test IoU 0.55;
// results/mrd-model-third-recipe), whose maps are far better connected: misses that avoid the
// through roads and come partly one cell at a time, false positives mostly beside the roads. 17 of
// 19 statistics within 10 %, and A* solves 61.2 % of the problems on these maps against 58.3 % on
// the ensemble's (results/simulated-calibration.md).
PerceptionErrorModel cpu_ensemble_3_perception();

// Reads overrides (keys as the field names) and validates ranges; throws core::InputError.
// `preset` picks the values the overrides start from: "cpu-ensemble-3" (the default:
// cpu_ensemble_3_perception()), "cpu-ensemble" (cpu_ensemble_perception(), the first recipe's) or
// "paper" (this struct's defaults: the paper's Table I targets).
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
