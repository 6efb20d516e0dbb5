// D* Lite's core driven directly: the invariant check itself, and repairs in both directions.
#include "urabench/replanning/dstar_lite_core.hpp"

#include <gtest/gtest.h>

#include "replan_support.hpp"

namespace urabench::replanning {
namespace {

using core::Cell;
using testing_support::OracleCost;

struct Fixture {
  core::ProbabilityGrid prediction{15, 11, 1.0f};
  BeliefMap belief{prediction, {BeliefKind::free, 0.5f}};
  CostModel model{};
  EdgeCosts costs;
  DStarLiteCore core;
  Cell start{1, 5}, goal{13, 5};

  Fixture() {
    costs.build(belief, model);
    core.initialise(belief.width(), belief.height(), start, goal, &costs, ReplanHeuristic{.goal = goal});
    core.compute_shortest_path();
  }
  void set(Cell c, bool traversable) {
    const auto i = static_cast<std::uint32_t>(belief.probability_grid().index(c));
    if (!belief.reveal(i, traversable)) return;
    const auto [s, d] = costs.refresh(belief, model, i);
    core.cost_changed(i, s, d);
  }
  double oracle() const { return testing_support::belief_distance(belief, OracleCost::length, core.start(), goal); }
};

TEST(DStarLiteCore, InvariantCheckHoldsAfterSearchAndCatchesAnUnreportedChange) {
  Fixture f;
  EXPECT_EQ(f.core.check_invariants(), "");
  EXPECT_NEAR(f.core.start_cost(), f.oracle(), 1e-9);
  // Change a cell on the plan without telling the search: rhs of its neighbours is now stale.
  const auto path = f.core.path();
  ASSERT_GT(path.size(), 3u);
  const auto i = static_cast<std::uint32_t>(f.belief.probability_grid().index(path[2]));
  f.belief.reveal(i, false);
  f.costs.refresh(f.belief, f.model, i);
  EXPECT_NE(f.core.check_invariants().find("rhs"), std::string::npos);
}

TEST(DStarLiteCore, WallAddedThenRemovedIsRepairedBothWays) {
  Fixture f;
  const double open_cost = f.core.start_cost();
  f.core.begin_cost_changes();
  for (int y = 0; y < 10; ++y) f.set({7, y}, false);  // a one-cell wall with a gap at the bottom
  f.core.compute_shortest_path();
  EXPECT_EQ(f.core.check_invariants(), "");
  EXPECT_NEAR(f.core.start_cost(), f.oracle(), 1e-9);
  EXPECT_GT(f.core.start_cost(), open_cost + 1.0);

  f.core.move_start({2, 6});
  f.core.begin_cost_changes();
  f.set({7, 10}, false);  // close the gap: no path
  f.core.compute_shortest_path();
  EXPECT_EQ(f.core.check_invariants(), "");
  EXPECT_FALSE(f.core.next_step().has_value());
  EXPECT_TRUE(f.core.path().empty());

  f.core.move_start({3, 6});
  f.core.begin_cost_changes();
  for (int y = 0; y <= 10; ++y) f.set({7, y}, true);  // the wall was a false alarm
  f.core.compute_shortest_path();
  EXPECT_EQ(f.core.check_invariants(), "");
  EXPECT_NEAR(f.core.start_cost(), f.oracle(), 1e-9);
  EXPECT_NEAR(f.core.start_cost(), core::octile_distance({3, 6}, f.goal), 1e-9);
}

TEST(DStarLiteCore, RhsAfterARiseTakesTheBestSuccessorNotInfinity) {
  // The authors' code set rhs to infinity when the edge it used got dearer; then a cell next to a
  // new obstacle looks unreachable although its other neighbours still lead to the goal.
  Fixture f;
  f.core.begin_cost_changes();
  f.set({12, 5}, false);  // the cell between (11, 5) and the goal
  f.core.compute_shortest_path();
  EXPECT_EQ(f.core.check_invariants(), "");
  EXPECT_NEAR(f.core.rhs(static_cast<std::uint32_t>(5 * 15 + 11)), 2.0 * core::kSqrt2, 1e-9);
  EXPECT_NEAR(f.core.start_cost(), f.oracle(), 1e-9);
}

}  // namespace
}  // namespace urabench::replanning
