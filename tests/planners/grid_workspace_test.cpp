// GridWorkspace's stamps (touched, CLOSED, untouched after a new search) and the A* core across the
// end of the stamp counter, where every stamp is swept once: the costs must still be the
// independent Dijkstra oracle's, and the expansions those of a fresh workspace.
#include "urabench/planners/search/grid_workspace.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "support/oracles.hpp"
#include "urabench/planners/search/best_first.hpp"
#include "urabench/planners/search/heuristics.hpp"

namespace urabench::planners::search {
namespace {

TEST(GridWorkspace, StampsTrackTouchedAndClosed) {
  GridWorkspace ws;
  ws.begin(10);
  EXPECT_FALSE(ws.touched(3));
  EXPECT_EQ(ws.g_of(3), std::numeric_limits<double>::infinity());
  ws.touch(3);
  EXPECT_TRUE(ws.touched(3));
  EXPECT_FALSE(ws.closed(3));
  EXPECT_EQ(ws.heap_pos[3], kNotQueued);
  ws.cell[3].g = 2.5;
  ws.close(3);
  EXPECT_TRUE(ws.touched(3));
  EXPECT_TRUE(ws.closed(3));
  ws.touch(3);  // touching a CLOSED cell keeps it
  EXPECT_TRUE(ws.closed(3));
  EXPECT_EQ(ws.g_of(3), 2.5);
  ws.begin(10);  // a new search: nothing touched, nothing CLOSED
  for (std::uint32_t i = 0; i < 10; ++i) {
    EXPECT_FALSE(ws.touched(i)) << i;
    EXPECT_FALSE(ws.closed(i)) << i;
  }
  ws.touch(3);
  EXPECT_EQ(ws.g_of(3), std::numeric_limits<double>::infinity());
}

TEST(GridWorkspace, CounterEndSweepsEveryStamp) {
  GridWorkspace ws;
  ws.begin(8);
  ws.touch(1);
  ws.touch(2);
  ws.close(2);
  EXPECT_TRUE(ws.touched(1));
  EXPECT_TRUE(ws.closed(2));
  // 2^31 searches later, none of which touched cells 1 and 2: their stamps are those the counter
  // starts again with, and the sweep at its end must clear them.
  ws.set_generation_for_testing(GridWorkspace::kLastGeneration);
  ws.begin(8);
  for (std::uint32_t i = 0; i < 8; ++i) {
    EXPECT_FALSE(ws.touched(i)) << i;
    EXPECT_FALSE(ws.closed(i)) << i;
  }
}

TEST(GridWorkspace, SearchesAcrossTheCounterEndMatchTheOracle) {
  struct Model {
    const float* p;
    bool passable(std::uint32_t i) const { return p[i] >= 0.4f; }
    double cost(std::uint32_t, double step_length) const { return step_length; }
  };
  GridWorkspace ws;
  RadixHeap<FKey, AStarRadix<kAStarRadixDropBits>> open;
  int solved = 0;
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    const int w = 20 + static_cast<int>(seed % 13), h = 15 + static_cast<int>(seed % 7);
    const core::ProbabilityGrid m = testing::random_probability_map(w, h, seed, 1);
    std::mt19937_64 rng(seed);
    const core::Cell start{static_cast<int>(rng() % static_cast<unsigned>(w)), static_cast<int>(rng() % static_cast<unsigned>(h))};
    const core::Cell goal{static_cast<int>(rng() % static_cast<unsigned>(w)), static_cast<int>(rng() % static_cast<unsigned>(h))};
    const auto passable = [&](int x, int y) { return m[{x, y}] >= 0.4f; };
    if (!passable(start.x, start.y) || !passable(goal.x, goal.y)) continue;
    const double expected =
        testing::dijkstra_oracle(w, h, start.x, start.y, passable,
                                 [](int x0, int y0, int x1, int y1) { return std::hypot(x1 - x0, y1 - y0); }, true)
            .distance[static_cast<std::size_t>(m.index(goal))];
    GridWorkspace fresh_ws;
    RadixHeap<FKey, AStarRadix<kAStarRadixDropBits>> fresh_open;
    const PlanResult fresh = best_first_search(fresh_ws, fresh_open, w, h, start, goal, Model{m.data()},
                                               OctileHeuristic{goal}, {});
    // Four searches in the same workspace: at the counter's current value, just below its end, at
    // it, and after the sweep (at the value the previous seed's last search used too).
    for (int k = 0; k < 4; ++k) {
      if (k == 1) ws.set_generation_for_testing(GridWorkspace::kLastGeneration - 4);
      const PlanResult r = best_first_search(ws, open, w, h, start, goal, Model{m.data()}, OctileHeuristic{goal}, {});
      ASSERT_EQ(r.reached_goal, std::isfinite(expected)) << "seed " << seed << " search " << k;
      EXPECT_EQ(r.stats.expanded, fresh.stats.expanded) << "seed " << seed << " search " << k;
      EXPECT_EQ(r.path, fresh.path) << "seed " << seed << " search " << k;
      if (r.reached_goal) {
        EXPECT_NEAR(r.cost, expected, 1e-9) << "seed " << seed;
      }
      solved += r.reached_goal ? 1 : 0;
    }
    EXPECT_LT(ws.generation, 16u) << "the counter was swept";
  }
  EXPECT_GT(solved, 40);
}

}  // namespace
}  // namespace urabench::planners::search
