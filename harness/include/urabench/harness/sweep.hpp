#pragma once
// A perception sweep (issue 21 part 4): one experiment run once per point of its [sweep], each point
// overriding parameters of the probability source (e.g. the simulated source's target IoU and
// recall), so that every planner's results can be read against the quality of the maps it planned on.
//
// Layout of the output directory:
//   points/NN/       a complete run directory per point (manifest, records, tables; map_scores.csv)
//   sweep.json       the points, their labels and directories
//   sweep.csv        per point, dataset, kind and planner: the maps' measured scores and the results
//   sweep.md         the same as Markdown tables
//   figures/sweep_<dataset>_<kind>_<metric>.{svg,png}  each metric against the maps' measured IoU
// Each point is an ordinary run: --resume finishes an interrupted sweep point by point, with each
// point's identity checked as `run` checks it.
#include <filesystem>
#include <string>
#include <vector>

#include "urabench/analysis/tables.hpp"
#include "urabench/harness/experiment.hpp"
#include "urabench/harness/map_scores.hpp"
#include "urabench/harness/runner.hpp"

namespace urabench::harness {

// The experiment of one point: the source with the point's overrides, no sweep, the name labelled.
Experiment sweep_point_experiment(const Experiment& sweep, std::size_t point);

struct SweepRow {
  std::size_t point = 0;  // 0-based
  std::string label;      // the point's overrides
  DatasetMapScore maps;   // the point's maps on this dataset
  analysis::SummaryRow result;
};

struct SweepSummary {
  std::vector<RunSummary> points;
  std::vector<SweepRow> rows;
  std::vector<std::filesystem::path> figures;
  std::string markdown;
};

// Runs every point (options.out is the sweep's directory), then writes sweep.{json,csv,md} and the
// figures. Throws core::InputError before any work when a point's source is invalid or the
// directory holds something else (without --overwrite). A point that stops (write error, time
// budget) stops the sweep after it; the summary says so through that point's RunSummary.
SweepSummary run_sweep(const Experiment& sweep, const RunOptions& options);

std::string sweep_csv(const std::vector<SweepRow>& rows);

}  // namespace urabench::harness
