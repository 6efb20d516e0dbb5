#pragma once
// Bresenham line rasterisation (Bresenham 1965), used by RRT* collision checks, path rasterisation,
// and the ray-cast sensor. The line includes both end points and is symmetric in the sense that it
// always starts at `from`.
#include <cstdlib>
#include <vector>

#include "urabench/core/cell.hpp"

namespace urabench::core {

// Calls visit(Cell) for each cell from `from` to `to` in order; stops early when visit returns false.
// Returns true when the whole line was visited.
template <class Visit>
inline bool bresenham(Cell from, Cell to, Visit&& visit) {
  const int dx = std::abs(to.x - from.x);
  const int dy = -std::abs(to.y - from.y);
  const int sx = from.x < to.x ? 1 : -1;
  const int sy = from.y < to.y ? 1 : -1;
  int err = dx + dy;
  Cell c = from;
  while (true) {
    if (!visit(c)) return false;
    if (c == to) return true;
    const int e2 = 2 * err;
    if (e2 >= dy) {
      err += dy;
      c.x += sx;
    }
    if (e2 <= dx) {
      err += dx;
      c.y += sy;
    }
  }
}

std::vector<Cell> bresenham_line(Cell from, Cell to);

}  // namespace urabench::core
