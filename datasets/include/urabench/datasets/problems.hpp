#pragma once
// Fixed start/goal problems: small CSV files committed under datasets/problems/.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "urabench/core/cell.hpp"

namespace urabench::datasets {

struct Problem {
  std::string dataset;
  std::string split;
  std::string image;  // ImageRecord::stem
  int id = 0;         // unique within (dataset, split, image)
  core::Cell start;
  core::Cell goal;
  int grid_width = 600;
  int grid_height = 600;
  double snap_distance = 0.0;  // cells moved to reach a traversable cell (imported points)
  // Benchmarks with known optima (MovingAI scenarios; not part of the CSV): the scenario's bucket,
  // its optimal length, and how far a reproduced length may lie from it (movingai.hpp).
  std::optional<int> bucket = std::nullopt;
  std::optional<double> optimal_length = std::nullopt;
  double optimal_tolerance = 0.0;
};

// CSV header: dataset,split,image,problem,start_x,start_y,goal_x,goal_y,grid_width,grid_height,snap_distance
// Throws core::InputError naming the file, line and field for missing columns, non-numbers,
// points outside the grid, and duplicate (dataset, split, image, problem) keys.
std::vector<Problem> read_problems_csv(const std::filesystem::path& path);
void write_problems_csv(const std::filesystem::path& path, const std::vector<Problem>& problems);
// The file's text, header included; `what` names the destination in errors (names with commas).
std::string problems_csv_text(const std::vector<Problem>& problems, const std::string& what = "problems");

}  // namespace urabench::datasets
