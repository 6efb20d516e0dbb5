#include "urabench/analysis/metrics.hpp"

#include <cmath>
#include <cstdlib>

#include "urabench/core/neighbourhood.hpp"

namespace urabench::analysis {

double path_length(const std::vector<Cell>& path) {
  double length = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) length += core::euclidean_distance(path[i - 1], path[i]);
  return length;
}

std::optional<double> normalized_length(double length, Cell start, Cell goal) {
  const double d = core::euclidean_distance(start, goal);
  if (d == 0.0) return length == 0.0 ? std::optional<double>(1.0) : std::nullopt;
  return length / d;
}

std::optional<double> path_accuracy(const std::vector<Cell>& path, const core::BinaryGrid& ground_truth) {
  if (path.empty()) return std::nullopt;
  std::size_t good = 0;
  for (const Cell& c : path) good += ground_truth.contains(c) && ground_truth[c] != 0 ? 1 : 0;
  return 100.0 * static_cast<double>(good) / static_cast<double>(path.size());
}

bool is_eight_connected(const std::vector<Cell>& path) {
  for (std::size_t i = 1; i < path.size(); ++i) {
    const int dx = std::abs(path[i].x - path[i - 1].x), dy = std::abs(path[i].y - path[i - 1].y);
    if (dx > 1 || dy > 1 || (dx == 0 && dy == 0)) return false;
  }
  return true;
}

PathMetrics measure_path(const std::vector<Cell>& path, bool reached_goal, Cell start, Cell goal,
                         const core::BinaryGrid* ground_truth) {
  PathMetrics m;
  m.reached_goal = reached_goal;
  m.path_length = path_length(path);
  if (reached_goal) m.normalized_length = normalized_length(m.path_length, start, goal);
  if (ground_truth != nullptr && reached_goal) m.path_accuracy = path_accuracy(path, *ground_truth);
  return m;
}

}  // namespace urabench::analysis
