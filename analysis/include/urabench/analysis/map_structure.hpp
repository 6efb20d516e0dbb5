#pragma once
// The structure of a probability map that decides what planners do on it, beyond recall and IoU:
// whether each problem's start and goal are connected once the map is thresholded, how long the
// gaps are that cut the ground truth's roads, and how large the false-positive blobs are. Issue 21
// compares network maps with simulated ones on these; `urabench maps` writes them.
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "urabench/core/grid.hpp"

namespace urabench::analysis {

// One image's map against its ground truth.
struct MapStructure {
  // Problems whose start and goal lie in one 8-connected component of {M >= threshold}, start and
  // goal counted passable (whether the roads between them are joined), at the planners' thresholds
  // 0.5 and 0.3.
  std::size_t problems = 0, connected_at_05 = 0, connected_at_03 = 0;
  // The same with start and goal themselves at M >= threshold: the problems that A* with corner
  // cutting (threshold 0.5) and A** (0.3) solve, since both refuse a blocked start or goal. On a
  // network's maps the endpoints are rarely blocked; on simulated maps often (issue 21).
  std::size_t solvable_at_05 = 0, solvable_at_03 = 0;
  // The problems' routes: for each problem, the cells on a shortest 8-connected path (in steps)
  // through the ground truth from start to goal (start and goal counted passable; none where they
  // are not joined), and how many of them have M < 0.5; beside them every ground-truth cell and
  // its misses. A network misses the routes of the authors' problems far less often than the rest
  // of the roads (issue 21); a map that misses both alike cuts more of the problems.
  std::size_t route_cells = 0, route_missed = 0, road_cells = 0, road_missed = 0;
  // The ground truth's centre lines (its one-cell-wide skeleton, Zhang-Suen thinning) and, along
  // them, the gaps: 8-connected runs of centre-line cells with M < 0.5, as lengths in cells.
  std::size_t centre_line_cells = 0;
  std::vector<int> gap_lengths;
  // False positives: 8-connected components of cells with M >= 0.5 off the ground truth, as sizes
  // in cells, and the number of ground-truth background cells they could occupy.
  std::size_t background_cells = 0;
  std::vector<int> false_positive_sizes;
};

// Throws core::InputError when the grids' sizes differ or a problem's cell is outside them.
MapStructure measure_map_structure(const core::ProbabilityGrid& probability, const core::BinaryGrid& truth,
                                   const std::vector<std::pair<core::Cell, core::Cell>>& problems);

// One-cell-wide skeleton of `mask` (Zhang and Suen 1984), 8-connected, same size.
core::BinaryGrid thin_to_centre_lines(const core::BinaryGrid& mask);

// Many images pooled (the gaps and blobs of all images form one distribution).
struct MapStructureSummary {
  std::size_t images = 0, problems = 0;
  double connected_at_05 = 0, connected_at_03 = 0;  // fractions of the problems
  double solvable_at_05 = 0, solvable_at_03 = 0;    // fractions of the problems
  double route_miss_rate = 0, road_miss_rate = 0;   // shares of the route and of all road cells at M < 0.5
  double gaps_per_1000_cells = 0;                   // gaps per 1000 centre-line cells
  double gap_median = 0, gap_mean = 0, gap_p90 = 0;  // cells
  double false_positives_per_100k = 0;              // blobs per 100 000 background cells
  double false_positive_median = 0, false_positive_mean = 0, false_positive_p90 = 0;  // cells
};
MapStructureSummary summarise(const std::vector<MapStructure>& images);
nlohmann::json to_json(const MapStructureSummary& s);

}  // namespace urabench::analysis
