#include "urabench/core/grid.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "urabench/core/neighbourhood.hpp"

namespace urabench::core {
namespace {

TEST(Grid, RowMajorIndexRoundTrips) {
  Grid<int> g(7, 5, 0);
  EXPECT_EQ(g.size(), 35u);
  for (int y = 0; y < 5; ++y) {
    for (int x = 0; x < 7; ++x) {
      const std::size_t i = g.index({x, y});
      EXPECT_EQ(i, static_cast<std::size_t>(y * 7 + x));
      EXPECT_EQ(g.cell(i), (Cell{x, y}));
    }
  }
  g[{3, 2}] = 9;
  EXPECT_EQ(g.at(2 * 7 + 3), 9);
}

TEST(Grid, ContainsChecksAllFourSides) {
  Grid<int> g(3, 2);
  EXPECT_TRUE(g.contains({0, 0}));
  EXPECT_TRUE(g.contains({2, 1}));
  EXPECT_FALSE(g.contains({3, 0}));
  EXPECT_FALSE(g.contains({0, 2}));
  EXPECT_FALSE(g.contains({-1, 0}));
  EXPECT_FALSE(g.contains({0, -1}));
}

TEST(Grid, ThresholdIsInclusive) {
  ProbabilityGrid p(3, 1);
  p[{0, 0}] = 0.29f;
  p[{1, 0}] = 0.3f;
  p[{2, 0}] = 0.5f;
  const BinaryGrid b = threshold(p, 0.3f);
  EXPECT_EQ((b[{0, 0}]), 0);
  EXPECT_EQ((b[{1, 0}]), 1);
  EXPECT_EQ((b[{2, 0}]), 1);
  EXPECT_EQ((threshold(p, 0.5f)[{1, 0}]), 0);
}

TEST(Neighbourhood, EightStepsWithCorrectLengths) {
  int diagonals = 0;
  for (const Step& s : kEightNeighbours) {
    EXPECT_DOUBLE_EQ(s.length, std::hypot(s.dx, s.dy));
    diagonals += s.diagonal();
  }
  EXPECT_EQ(diagonals, 4);
}

TEST(Neighbourhood, CornerCuttingRuleNeedsBothSideCells) {
  // 3x3 free grid with the centre's right neighbour blocked: from (1,1), the diagonal moves to
  // (2,0) and (2,2) brush past the blocked (2,1).
  BinaryGrid free(3, 3, 1);
  free[{2, 1}] = 0;
  auto passable = [&](Cell c) { return free[c] != 0; };
  int allowed = 0, forbidden = 0;
  bool saw_up_right_allowed = false, saw_up_right_forbidden = false;
  for_each_neighbour({1, 1}, 3, 3, CornerCutting::allowed, passable, [&](Cell n, const Step&) {
    ++allowed;
    saw_up_right_allowed |= n == Cell{2, 0};
  });
  for_each_neighbour({1, 1}, 3, 3, CornerCutting::forbidden, passable, [&](Cell n, const Step&) {
    ++forbidden;
    saw_up_right_forbidden |= n == Cell{2, 0};
  });
  EXPECT_EQ(allowed, 7);
  EXPECT_EQ(forbidden, 5);  // (2,0) and (2,2) both brush the blocked (2,1)
  EXPECT_TRUE(saw_up_right_allowed);
  EXPECT_FALSE(saw_up_right_forbidden);
}

TEST(Neighbourhood, OctileDistanceIsShortestFreePath) {
  EXPECT_DOUBLE_EQ(octile_distance({0, 0}, {3, 0}), 3.0);
  EXPECT_DOUBLE_EQ(octile_distance({0, 0}, {3, 3}), 3.0 * kSqrt2);
  EXPECT_NEAR(octile_distance({5, 1}, {0, 3}), 3.0 + 2.0 * kSqrt2, 1e-12);
}

}  // namespace
}  // namespace urabench::core
