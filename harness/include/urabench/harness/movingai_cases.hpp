#pragma once
// MovingAI benchmarks in a run: each map with its scenarios becomes one "image" whose problems are
// the scenarios, planned at the map's native size on the map itself (it is its own ground truth).
#include <string>
#include <vector>

#include "urabench/datasets/dataset.hpp"
#include "urabench/datasets/movingai.hpp"
#include "urabench/datasets/probability_source.hpp"
#include "urabench/datasets/problems.hpp"
#include "urabench/harness/experiment.hpp"

namespace urabench::harness {

// The planner's maps of a MovingAI map: probability 1 on passable land cells and 0 elsewhere, and
// the same cells as ground truth.
datasets::SceneMaps movingai_scene_maps(const datasets::movingai::Map& map);

struct MovingAiMap {
  datasets::ImageRecord image;               // dataset d.name, split "scen", stem = map stem
  std::vector<datasets::Problem> problems;   // id = the scenario's index in its file (0-based)
  std::filesystem::path map_file, scenario_file;  // the files it was read from
  datasets::SceneMaps maps;
};

// Every map of a movingai dataset with its scenarios, filtered by bucket and limited as configured,
// each checked against its map (movingai::check_scenario). Sorted by map stem; throws
// core::InputError naming the file and line of the first bad input.
std::vector<MovingAiMap> list_movingai(const DatasetSpec& d);

}  // namespace urabench::harness
