#pragma once
// Path metrics as the paper defines them (PAPER-FACTS.md section 4).
#include <optional>
#include <vector>

#include "urabench/core/cell.hpp"
#include "urabench/core/grid.hpp"

namespace urabench::analysis {

using core::Cell;

// Sum of Euclidean distances between consecutive path points.
double path_length(const std::vector<Cell>& path);

// Path length / d(start, goal). A zero-distance problem has normalized length 1 when the path has
// zero length, and is undefined (nullopt) otherwise.
std::optional<double> normalized_length(double length, Cell start, Cell goal);

// Percentage (0-100) of the path's cells that are traversable in the ground truth; nullopt for an
// empty path. Cells outside the mask count as not traversable.
std::optional<double> path_accuracy(const std::vector<Cell>& path, const core::BinaryGrid& ground_truth);

// True when consecutive cells are 8-neighbours (no jumps, no repeats).
bool is_eight_connected(const std::vector<Cell>& path);

struct PathMetrics {
  bool reached_goal = false;
  double path_length = 0.0;
  std::optional<double> normalized_length;
  std::optional<double> path_accuracy;
};

// Metrics of a path for a problem; accuracy only when a ground truth is given and the goal was
// reached (tables decide how failures count).
PathMetrics measure_path(const std::vector<Cell>& path, bool reached_goal, Cell start, Cell goal,
                         const core::BinaryGrid* ground_truth);

}  // namespace urabench::analysis
