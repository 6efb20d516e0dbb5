#pragma once
// The figures of a finished run, drawn from plain data: Figure 3 (every planner's path on one
// problem), Figure 2 (each model's probability map beside the ground truth), URA*'s anytime passes,
// the per-planner distributions and the benchmark scaling curves. Records, grids and paths in;
// figure specs and plots out. Reading the run and replaying its cases is the harness's
// (harness/case_replay.hpp); writing files is the caller's.
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include "urabench/analysis/figures/bench_scaling.hpp"
#include "urabench/analysis/figures/figure_layout.hpp"
#include "urabench/analysis/figures/palette.hpp"
#include "urabench/analysis/figures/plots.hpp"
#include "urabench/analysis/record.hpp"
#include "urabench/core/grid.hpp"

namespace urabench::analysis::figures {

// A planner as the figures show it: its label, its kind ("static", "dynamic") and one colour.
struct PlannerStyle {
  std::string label, kind;
  Colour colour;
};
// Labels in the experiment's order (manifest "experiment": planners, then replanners), then any
// other label of the records; series colours in that order.
std::vector<PlannerStyle> planner_styles(const nlohmann::json& manifest, const std::vector<Record>& records);

// One image's maps as the run planned on them.
struct SceneView {
  const core::ProbabilityGrid& probability;
  const core::BinaryGrid& ground_truth;  // empty when the dataset has none
  const cv::Mat* rgb = nullptr;          // the aerial image; null: a placeholder panel
};

// One planner's case of a problem: its record, its path (null when the run saved none) and, for a
// replanner, the cells its sensor revealed along the path.
struct PlannedCase {
  const Record* record = nullptr;
  const std::vector<core::Cell>* path = nullptr;
  std::optional<core::BinaryGrid> revealed;
};

// Figure 3 for one problem: aerial image, prediction, one panel per case (in the order given), all
// paths on the ground truth, with the legend.
FigureSpec path_figure(const SceneView& scene, const std::vector<PlannedCase>& cases,
                       const std::vector<PlannerStyle>& styles, int panel_px);

// One model's probability map of an image (nullopt: no file for this image) and its IoU (%) of the
// traversable class against the ground truth (nullopt: no ground truth), as Table I reports it.
struct ModelMap {
  std::string model;
  std::optional<core::ProbabilityGrid> probability;
  std::optional<double> iou_percent;
};
// Figure 2 for one image: aerial image, each model's probability map, then the ground truth.
FigureSpec segmentation_figure(const std::string& title, const SceneView& scene, const std::vector<ModelMap>& models,
                               int panel_px);

// URA*'s cost after each anytime pass against time: one series per fresh plan ("image pN").
struct AnytimePass {
  double epsilon = 1.0, cost = 0.0, seconds = 0.0;  // seconds since the start of the plan
};
struct AnytimeRun {
  std::string name;
  std::vector<AnytimePass> passes;
};
LinePlot anytime_plot(const std::string& dataset, const std::vector<AnytimeRun>& runs);

// Box plots per planner of normalized length and path accuracy (successful cases), per dataset and
// kind, in that order (metric: "normalized_length", then "path_accuracy").
struct DistributionPlot {
  std::string dataset, kind, metric;
  BoxPlot plot;
};
std::vector<DistributionPlot> distribution_plots(const std::vector<Record>& records, const std::vector<PlannerStyle>& styles);

// Time (and memory, when a counter names bytes) against grid cells with fitted exponents; an empty
// plot's series are empty. [0]: time, [1]: memory.
std::vector<LinePlot> scaling_plots(const std::vector<ScalingSeries>& series);

}  // namespace urabench::analysis::figures
