// legal_moves / for_each_move against for_each_neighbour, the test-as-you-go form the search loops
// used before: the same moves, in the same order, on every cell (borders included) of random grids
// under both corner rules; plus one case worked by hand.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "urabench/core/grid.hpp"
#include "urabench/core/neighbourhood.hpp"

namespace urabench::core {
namespace {

TEST(LegalMoves, WorkedByHand) {
  // 3x3, (2,1) blocked; from the centre. Bits: 0 +x, 1 +y, 2 -x, 3 -y, 4 (+1,+1), 5 (-1,+1),
  // 6 (-1,-1), 7 (+1,-1).
  BinaryGrid free(3, 3, 1);
  free[{2, 1}] = 0;
  const auto passable = [&](std::uint32_t i) { return free.values()[i] != 0; };
  EXPECT_EQ(legal_moves(4, 1, 1, 3, 3, CornerCutting::allowed, passable), 0b11111110u);
  EXPECT_EQ(legal_moves(4, 1, 1, 3, 3, CornerCutting::forbidden, passable), 0b01101110u);
  // A corner cell: only +x, +y and (+1,+1) stay on the grid.
  EXPECT_EQ(legal_moves(0, 0, 0, 3, 3, CornerCutting::forbidden, passable), 0b00010011u);
}

TEST(LegalMoves, SameMovesAndOrderAsForEachNeighbour) {
  std::mt19937 rng(17);
  for (const double density : {0.1, 0.5, 0.9}) {
    for (const CornerCutting corners : {CornerCutting::allowed, CornerCutting::forbidden}) {
      const int w = 9, h = 7;
      BinaryGrid free(w, h, 0);
      std::bernoulli_distribution open(density);
      for (auto& v : free.values()) v = open(rng) ? 1 : 0;
      const auto passable_cell = [&](Cell c) { return free[c] != 0; };
      const auto passable = [&](std::uint32_t i) { return free.values()[i] != 0; };
      for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
          std::vector<Cell> expected;
          for_each_neighbour({x, y}, w, h, corners, passable_cell, [&](Cell n, const Step&) { expected.push_back(n); });
          const auto s = static_cast<std::uint32_t>(y * w + x);
          std::vector<Cell> got;
          for_each_move(s, w, legal_moves(s, x, y, w, h, corners, passable), [&](std::uint32_t t, Step step) {
            EXPECT_EQ((Cell{static_cast<int>(t) % w, static_cast<int>(t) / w}), (Cell{x + step.dx, y + step.dy}));
            got.push_back({static_cast<int>(t) % w, static_cast<int>(t) / w});
          });
          EXPECT_EQ(got, expected) << "cell " << x << "," << y << " density " << density;
        }
      }
    }
  }
}

}  // namespace
}  // namespace urabench::core
