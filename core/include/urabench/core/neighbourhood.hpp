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

// The legal moves of the cell s = (x, y) of a width x height grid as a bit set: bit I is set iff the
// move kEightNeighbours[I] stays on the grid, enters a passable cell and, with corners forbidden,
// has both side cells passable (the same predicate as for_each_neighbour). passable(flat index) ->
// bool. The eight tests of an interior cell are combined without a branch each: on maps where which
// neighbours are open is unpredictable (1-cell mazes) the branches of the test-as-you-go loop were
// mispredicted, and the side cells of a diagonal are the straight neighbours already tested.
template <class Passable>
[[gnu::always_inline]] inline unsigned legal_moves(std::uint32_t s, int x, int y, int width, int height,
                                                   CornerCutting corners, Passable&& passable) {
  const bool interior = x > 0 && y > 0 && x < width - 1 && y < height - 1;
  unsigned open = 0;
  const auto one = [&]<std::size_t I>(std::integral_constant<std::size_t, I>) __attribute__((always_inline)) {
    constexpr Step step = kEightNeighbours[I];
    if (!interior) {
      const int nx = x + step.dx, ny = y + step.dy;
      if (nx < 0 || ny < 0 || nx >= width || ny >= height) return;
    }
    const auto t = static_cast<std::uint32_t>(static_cast<std::int64_t>(s) + step.dy * width + step.dx);
    open |= static_cast<unsigned>(static_cast<bool>(passable(t))) << I;
  };
  [&]<std::size_t... I>(std::index_sequence<I...>) {
    (one(std::integral_constant<std::size_t, I>{}), ...);
  }(std::make_index_sequence<kEightNeighbours.size()>{});
  static_assert(kEightNeighbours[4].dx == 1 && kEightNeighbours[4].dy == 1 && kEightNeighbours[5].dx == -1 &&
                kEightNeighbours[6].dy == -1 && kEightNeighbours[7].dx == 1 && kEightNeighbours[7].dy == -1);
  if (corners == CornerCutting::forbidden) {
    // Straight bits: 0 = +x, 1 = +y, 2 = -x, 3 = -y; diagonal 4 + k needs straights k and k + 1 mod 4.
    const unsigned straight = open & 0x0Fu;
    const unsigned sides = straight & (straight >> 1 | straight << 3);  // bit k: straights k, k + 1 mod 4
    open &= 0x0Fu | (sides & 0x0Fu) << 4;
  }
  return open;
}

// Calls visit(t, step) for each move of the bit set `moves` (legal_moves) from the cell s of a grid
// `width` wide, in kEightNeighbours order. Give `visit` __attribute__((always_inline)).
template <class Visit>
[[gnu::always_inline]] inline void for_each_move(std::uint32_t s, int width, unsigned moves, Visit&& visit) {
  const auto one = [&]<std::size_t I>(std::integral_constant<std::size_t, I>) __attribute__((always_inline)) {
    constexpr Step step = kEightNeighbours[I];
    if (moves & (1u << I)) {
      visit(static_cast<std::uint32_t>(static_cast<std::int64_t>(s) + step.dy * width + step.dx), step);
    }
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
