#pragma once
// Turning files into a planning problem: load the probability map (and optionally the ground
// truth), check they agree, and resample both to the planning grid.
#include <filesystem>
#include <optional>

#include <nlohmann/json.hpp>

#include "urabench/core/grid.hpp"

namespace urabench::harness {

// The grid for an image of width x height when the planning grid is `side` cells wide: the
// height keeps the aspect ratio (side x side for square images, as in the paper).
std::pair<int, int> grid_size_for(int width, int height, int side);

struct PlanningMaps {
  core::ProbabilityGrid probability;
  std::optional<core::BinaryGrid> ground_truth;
  int native_width = 0, native_height = 0;  // the probability map's own size, before resampling
};

// Throws InputError before allocating the grids when `run`'s memory estimate (check_run_memory)
// for one planner on one thread exceeds the memory available.
PlanningMaps load_planning_maps(const std::filesystem::path& probability_file,
                                const std::optional<std::filesystem::path>& ground_truth_file, int grid_side);

// "key=value" -> {"key": value}, where value is parsed as JSON (numbers, true/false) or kept as a string.
nlohmann::json parse_key_values(const std::vector<std::string>& pairs, const std::string& option);

}  // namespace urabench::harness
