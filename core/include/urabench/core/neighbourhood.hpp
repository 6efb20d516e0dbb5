#pragma once
// The 8-neighbourhood used by every grid planner: straight steps of length 1, diagonal steps of
// length sqrt(2), with an optional rule against cutting corners.
#include <array>
#include <cstddef>
#include <numbers>

#include "urabench/core/cell.hpp"

namespace urabench::core {

inline constexpr double kSqrt2 = std::numbers::sqrt2;

struct Step {
  int dx;
  int dy;
  double length;
  constexpr bool diagonal() const { return dx != 0 && dy != 0; }
};

// Straight moves first, then diagonals; every planner iterates in this order so that ties are
// broken the same way everywhere.
inline constexpr std::array<Step, 8> kEightNeighbours{{
    {1, 0, 1.0}, {0, 1, 1.0}, {-1, 0, 1.0}, {0, -1, 1.0},
    {1, 1, kSqrt2}, {-1, 1, kSqrt2}, {-1, -1, kSqrt2}, {1, -1, kSqrt2},
}};

enum class CornerCutting {
  allowed,    // a diagonal move only needs its target cell to be passable (the authors' code)
  forbidden,  // a diagonal move also needs both cells it brushes past to be passable
};

// Calls visit(neighbour, step) for each in-bounds neighbour of c that is passable and allowed by the
// corner rule. passable(Cell) -> bool.
template <class Passable, class Visit>
inline void for_each_neighbour(Cell c, int width, int height, CornerCutting corners,
                               Passable&& passable, Visit&& visit) {
  for (const Step& s : kEightNeighbours) {
    const Cell n{c.x + s.dx, c.y + s.dy};
    if (n.x < 0 || n.y < 0 || n.x >= width || n.y >= height || !passable(n)) continue;
    if (s.diagonal() && corners == CornerCutting::forbidden &&
        (!passable(Cell{c.x + s.dx, c.y}) || !passable(Cell{c.x, c.y + s.dy}))) {
      continue;
    }
    visit(n, s);
  }
}

// Octile distance: the exact shortest 8-connected path length on an obstacle-free grid.
inline double octile_distance(Cell a, Cell b) {
  const int dx = a.x > b.x ? a.x - b.x : b.x - a.x;
  const int dy = a.y > b.y ? a.y - b.y : b.y - a.y;
  const int lo = dx < dy ? dx : dy;
  const int hi = dx < dy ? dy : dx;
  return (kSqrt2 - 1.0) * lo + hi;
}

double euclidean_distance(Cell a, Cell b);

}  // namespace urabench::core
