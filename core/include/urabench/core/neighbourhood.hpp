#pragma once
// The 8-neighbourhood used by every grid planner: straight steps of length 1, diagonal steps of
// length sqrt(2), with an optional rule against cutting corners.
#include <array>
#include <cstddef>
#include <cstdint>
#include <numbers>
#include <type_traits>
#include <utility>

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

// The search loops' form: calls visit(t, step) for each in-bounds 8-neighbour t (a flat index) of
// the cell s = (x, y) of a width x height grid, in kEightNeighbours order. Unrolled over the eight
// steps, so that once inlined every offset, length and diagonality is a constant; interior cells
// (almost all of them) skip the bounds tests. Nothing is tested for passability. Give `visit`
// __attribute__((always_inline)): it is expanded eight times.
template <class Visit>
[[gnu::always_inline]] inline void for_each_neighbour_index(std::uint32_t s, int x, int y, int width,
                                                            int height, Visit&& visit) {
  const bool interior = x > 0 && y > 0 && x < width - 1 && y < height - 1;
  const auto one = [&]<std::size_t I>(std::integral_constant<std::size_t, I>) __attribute__((always_inline)) {
    constexpr Step step = kEightNeighbours[I];
    if (!interior) {
      const int nx = x + step.dx, ny = y + step.dy;
      if (nx < 0 || ny < 0 || nx >= width || ny >= height) return;
    }
    visit(static_cast<std::uint32_t>(static_cast<std::int64_t>(s) + step.dy * width + step.dx), step);
  };
  [&]<std::size_t... I>(std::index_sequence<I...>) {
    (one(std::integral_constant<std::size_t, I>{}), ...);
  }(std::make_index_sequence<kEightNeighbours.size()>{});
}

// Octile distance: the exact shortest 8-connected path length on an obstacle-free grid, for the
// absolute offsets dx, dy >= 0: (sqrt(2) - 1) * min + max. The one formula of the A* family's and
// the replanners' octile heuristics.
inline double octile_distance(double dx, double dy) {
  return dx < dy ? (kSqrt2 - 1.0) * dx + dy : (kSqrt2 - 1.0) * dy + dx;
}
inline double octile_distance(Cell a, Cell b) {
  return octile_distance(a.x > b.x ? a.x - b.x : b.x - a.x, a.y > b.y ? a.y - b.y : b.y - a.y);
}

double euclidean_distance(Cell a, Cell b);

}  // namespace urabench::core
