#pragma once
// How good the maps of a run were: each image's probability map, as the planners saw it (the same
// source, seed and grid as the runner's), scored against its ground truth. The perception axis of a
// sweep (sweep.hpp) and of `urabench maps`; issue 21 compares simulated and model maps with it.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "urabench/analysis/map_structure.hpp"
#include "urabench/analysis/record.hpp"

namespace urabench::datasets {
class ProbabilitySource;
}

namespace urabench::harness {

struct MapScore {
  std::string dataset, split, image;
  int grid_width = 0, grid_height = 0;
  double recall = 0;           // of the traversable class at M >= 0.5
  double iou_traversable = 0;  // at M >= 0.5: what Table I's "IoU (trav.)" reports
  double mean_iou = 0;         // of the traversable and background classes
  double mean_probability_traversable = 0, mean_probability_blocked = 0;  // mean M on and off the ground truth
  // Connectivity of the image's problems (those of the records), gaps and false-positive blobs;
  // not part of map_scores.csv (map_structure.json pools them per dataset).
  analysis::MapStructure structure;
};

// Scores every image that a record of `records` planned on (records with an error are skipped),
// loading its maps from `source` (an experiment's [source] table) with the runner's seed for the
// image (case_seed(run_seed, dataset, split, image)), in parallel. Sorted by dataset, split, image.
// Throws core::InputError when a map cannot be loaded or has no ground truth.
std::vector<MapScore> score_maps(const nlohmann::json& source, std::uint64_t run_seed,
                                 const std::vector<analysis::Record>& records,
                                 const std::optional<std::filesystem::path>& data_root);
// The same with the source already built (from the run's [source] table).
std::vector<MapScore> score_maps(const datasets::ProbabilitySource& source, std::uint64_t run_seed,
                                 const std::vector<analysis::Record>& records,
                                 const std::optional<std::filesystem::path>& data_root);

// The same for a finished run directory, from its manifest.json (source and seed) and records.jsonl.
std::vector<MapScore> score_run_maps(const std::filesystem::path& run_dir,
                                     const std::optional<std::filesystem::path>& data_root);
// As score_run_maps, with the maps of `source` (another [source] table) on the run's images,
// problems and seed: what that source would have given the same cases.
std::vector<MapScore> score_run_maps(const std::filesystem::path& run_dir, const nlohmann::json& source,
                                     const std::optional<std::filesystem::path>& data_root);

// Per dataset: the mean of each score over its images.
struct DatasetMapScore {
  std::string dataset, split;
  std::size_t images = 0;
  double recall = 0, iou_traversable = 0, mean_iou = 0, mean_probability_traversable = 0, mean_probability_blocked = 0;
};
std::vector<DatasetMapScore> mean_by_dataset(const std::vector<MapScore>& scores);

// Per dataset and split: the pooled map structure, as {"<dataset>/<split>": {mean scores...,
// structure summary...}} (map_structure.json).
nlohmann::json map_structure_json(const std::vector<MapScore>& scores);

std::string map_scores_csv(const std::vector<MapScore>& scores);
// Reads what map_scores_csv wrote; throws core::InputError naming the file and line.
std::vector<MapScore> read_map_scores_csv(const std::filesystem::path& file);

}  // namespace urabench::harness
