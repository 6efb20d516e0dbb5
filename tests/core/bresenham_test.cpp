#include "urabench/core/bresenham.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace urabench::core {
namespace {

TEST(Bresenham, HorizontalVerticalDiagonal) {
  EXPECT_EQ(bresenham_line({0, 0}, {3, 0}), (std::vector<Cell>{{0, 0}, {1, 0}, {2, 0}, {3, 0}}));
  EXPECT_EQ(bresenham_line({2, 2}, {2, 0}), (std::vector<Cell>{{2, 2}, {2, 1}, {2, 0}}));
  EXPECT_EQ(bresenham_line({0, 0}, {2, 2}), (std::vector<Cell>{{0, 0}, {1, 1}, {2, 2}}));
  EXPECT_EQ(bresenham_line({4, 4}, {4, 4}), (std::vector<Cell>{{4, 4}}));
}

// Properties checked on random segments: end points included, 8-connected steps, the number of
// cells is max(|dx|,|dy|)+1, and every cell is within half a cell of the ideal line.
TEST(Bresenham, RandomSegmentsAreThinConnectedAndClose) {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> u(-40, 40);
  for (int trial = 0; trial < 2000; ++trial) {
    const Cell a{u(rng), u(rng)}, b{u(rng), u(rng)};
    const auto line = bresenham_line(a, b);
    ASSERT_EQ(line.front(), a);
    ASSERT_EQ(line.back(), b);
    ASSERT_EQ(line.size(), static_cast<std::size_t>(std::max(std::abs(b.x - a.x), std::abs(b.y - a.y)) + 1));
    const double len = std::hypot(b.x - a.x, b.y - a.y);
    for (std::size_t i = 0; i < line.size(); ++i) {
      if (i > 0) {
        ASSERT_LE(std::abs(line[i].x - line[i - 1].x), 1);
        ASSERT_LE(std::abs(line[i].y - line[i - 1].y), 1);
      }
      if (len > 0) {
        // distance from the cell centre to the infinite line through a and b
        const double d = std::abs((b.x - a.x) * (a.y - line[i].y) - (a.x - line[i].x) * (b.y - a.y)) / len;
        ASSERT_LE(d, 0.7072) << "trial " << trial;
      }
    }
  }
}

TEST(Bresenham, StopsWhenVisitorReturnsFalse) {
  int visited = 0;
  const bool complete = bresenham({0, 0}, {10, 0}, [&](Cell c) {
    ++visited;
    return c.x < 4;
  });
  EXPECT_FALSE(complete);
  EXPECT_EQ(visited, 5);
}

}  // namespace
}  // namespace urabench::core
