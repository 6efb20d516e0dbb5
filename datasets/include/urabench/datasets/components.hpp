#pragma once
// 8-connected components of a traversability mask, and snapping a point to the nearest traversable
// cell: the two checks every fixed start/goal problem must pass.
#include <optional>

#include "urabench/core/cell.hpp"
#include "urabench/core/grid.hpp"

namespace urabench::datasets {

// Component label per cell: 0 for non-traversable cells, 1..count for traversable ones, numbered
// in row-major order of each component's first cell.
struct Components {
  core::Grid<int> label;
  int count = 0;
};
Components label_components(const core::BinaryGrid& mask);

struct Snap {
  core::Cell cell;
  double distance = 0.0;  // Euclidean, in cells
};
// The traversable cell nearest to `point` (ties: the first in row-major order); nullopt when the
// mask has no traversable cell. `point` may lie outside the grid.
std::optional<Snap> snap_to_traversable(const core::BinaryGrid& mask, core::Cell point);

}  // namespace urabench::datasets
