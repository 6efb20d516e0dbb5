// D* Lite's core driven directly: the invariant check itself, and repairs in both directions.
#include "urabench/replanning/dstar_lite_core.hpp"

#include <gtest/gtest.h>

#include "replan_support.hpp"
#include "urabench/replanning/dstar_lite.hpp"
#include "urabench/replanning/simulate.hpp"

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
    const auto [s, d] = costs.refresh(belief, i);
    core.cost_changed(i, s, d);
  }
  double oracle() const { return testing_support::belief_distance(belief, OracleCost::length, core.start(), goal); }
};

// EdgeCosts stores 4 bytes a cell and derives the costs from them: they must be bit for bit what
// CostModel::enter_costs computes from the belief (D* Lite's rhs bookkeeping compares them exactly),
// after build and after refreshes, for both models, with blocked cells and arbitrary M.
TEST(EdgeCosts, EqualCostModelBitForBitAfterBuildAndRefresh) {
  core::ProbabilityGrid prediction(37, 23);
  std::uint64_t state = 12345;
  const auto next = [&] {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    const float u = static_cast<float>(state >> 40) / static_cast<float>(1u << 24);
    return u * u * u;  // [0, 1), many below 0.5 with bits below 2^-24, where 1 - M is not a float
  };
  for (std::size_t i = 0; i < prediction.size(); ++i) prediction.at(i) = next();
  prediction.at(0) = 0.0f;
  prediction.at(1) = 1.0f;
  prediction.at(2) = 1e-30f;
  for (const CostModel model : {CostModel{}, CostModel{CostModel::Kind::uncertainty, 1.0, 1.1},
                                CostModel{CostModel::Kind::uncertainty, 0.3, 0.7}}) {
    for (const BeliefKind kind : {BeliefKind::probability, BeliefKind::threshold, BeliefKind::free}) {
      BeliefMap belief(prediction, {kind, 0.5f});
      EdgeCosts costs;
      costs.build(belief, model);
      const auto expect_exact = [&](const char* when) {
        for (std::size_t i = 0; i < belief.size(); ++i) {
          const auto [straight, diagonal] = model.enter_costs(belief, i);
          ASSERT_EQ(costs.straight(i), straight) << when << " cell " << i;
          ASSERT_EQ(costs.diagonal(i), diagonal) << when << " cell " << i;
          ASSERT_EQ(costs.enter(i, true), diagonal) << when << " cell " << i;
          ASSERT_EQ(costs.blocked(i), belief.blocked(i)) << when << " cell " << i;
        }
      };
      expect_exact("after build");
      for (std::size_t i = 0; i < belief.size(); i += 3) {
        const auto before = model.enter_costs(belief, i);
        belief.reveal(i, i % 2 == 0);
        EXPECT_EQ(costs.refresh(belief, i), before);
      }
      expect_exact("after refresh");
    }
  }
}

TEST(DStarLiteCore, InvariantCheckHoldsAfterSearchAndCatchesAnUnreportedChange) {
  Fixture f;
  EXPECT_EQ(f.core.check_invariants(), "");
  EXPECT_NEAR(f.core.start_cost(), f.oracle(), 1e-9);
  // Change a cell on the plan without telling the search: rhs of its neighbours is now stale.
  const auto path = f.core.path();
  ASSERT_GT(path.size(), 3u);
  const auto i = static_cast<std::uint32_t>(f.belief.probability_grid().index(path[2]));
  f.belief.reveal(i, false);
  f.costs.refresh(f.belief, i);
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

// The authors' heap order of equal keys, (x, y): the queue numbers cells x * height + y (on a
// grid that is not square, so that a transposition error shows); the searches stay correct and
// consistent. (What the order changes is measured against the authors' run, authors_mode_test.cpp.)
TEST(DStarLiteCore, XyQueueOrderKeepsTheInvariants) {
  for (const bool xy : {false, true}) {
    core::ProbabilityGrid prediction(15, 11, 1.0f);
    BeliefMap belief{prediction, {BeliefKind::free, 0.5f}};
    EdgeCosts costs;
    costs.build(belief, CostModel{});
    DStarLiteCore core;
    core.set_authors_queue_order(xy);
    const Cell start{1, 5}, goal{13, 5};
    core.initialise(belief.width(), belief.height(), start, goal, &costs, ReplanHeuristic{.goal = goal});
    core.compute_shortest_path();
    EXPECT_EQ(core.check_invariants(), "") << xy;
    core.move_start({2, 6});
    core.begin_cost_changes();
    for (int y = 0; y < 10; ++y) {
      const auto i = static_cast<std::uint32_t>(belief.probability_grid().index({7, y}));
      ASSERT_TRUE(belief.reveal(i, false));
      const auto [s, d] = costs.refresh(belief, i);
      core.cost_changed(i, s, d);
    }
    core.compute_shortest_path();
    EXPECT_EQ(core.check_invariants(), "") << xy;
    EXPECT_NEAR(core.start_cost(), testing_support::belief_distance(belief, OracleCost::length, core.start(), goal), 1e-9) << xy;
  }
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

// `tie_breaking = "authors"` includes the authors' exact stop test (search while TopKey <
// CalculateKey(s_start), no allowance for rounding) and their k1 sum (min(g, rhs) + k_m) + h. On
// an all-free belief the octile heuristic is exact, so keys that are equal in exact arithmetic are
// common, and rounding can put an underconsistent cell on the robot's path one ulp above the
// start's key: the search stops, the cell keeps a stale, too low g, the robot moves onto it, the
// sensor sees nothing new (no search), and the stale g sends it back: a 2-cycle for ever. This
// pins that property of the rule (DLITE.py computes the same doubles; docs/deviations.md, "D* Lite
// with the authors' tie rule") and that the default rule (tolerant stop test) reaches the goal.
// World: 8 x 8, wall x = 3, y = 2..5; start (0, 4), goal (7, 3); sensor radius 3, 64 rays.
TEST(DStarLite, AuthorsStopTestLeavesAStaleCellAndTheRobotOscillates) {
  core::ProbabilityGrid prediction(8, 8, 1.0f);
  core::BinaryGrid truth(8, 8, 1);
  for (int y = 2; y <= 5; ++y) truth[{3, y}] = 0;
  const Cell start{0, 4}, goal{7, 3}, a{1, 4}, b{2, 3};
  const ReplanningProblem problem{&prediction, &truth, start, goal};
  SimulationOptions options;
  options.sensor_radius = 3;
  options.sensor_rays = 64;
  options.max_steps = 41;

  DStarLite paper;  // the defaults: the paper's reading
  const auto ours = simulate(problem, paper, options);
  EXPECT_TRUE(ours.reached_goal) << ours.failure;
  EXPECT_EQ(ours.steps, 7u);

  DStarLiteParams params;
  params.authors_ties = true;
  DStarLite authors(params);
  const auto theirs = simulate(problem, authors, options);
  EXPECT_FALSE(theirs.reached_goal);
  EXPECT_NE(theirs.failure.find("step limit"), std::string::npos) << theirs.failure;
  ASSERT_EQ(theirs.path.size(), 42u);
  EXPECT_EQ(theirs.replans, 1u);  // the only search after the first: at (1, 4), the wall seen
  for (std::size_t i = 1; i < theirs.path.size(); ++i) EXPECT_EQ(theirs.path[i], i % 2 == 1 ? a : b) << i;

  // The state it is stuck in (robot at a = (1, 4) after 41 moves): b is underconsistent with g
  // 3 + 2 sqrt 2 (through the wall) and rhs 3 + 4 sqrt 2, and in exact arithmetic its k1,
  // g(b) + k_m + h(b, a), equals the start's, g(a) + k_m, while its k2 = g(b) is smaller: D* Lite
  // must expand it. In doubles their sum puts it one ulp above the start's key; ours ties it.
  const auto& core = authors.core();
  const auto ia = static_cast<std::uint32_t>(truth.index(a)), ib = static_cast<std::uint32_t>(truth.index(b));
  EXPECT_EQ(core.start(), a);
  EXPECT_EQ(core.g(ia), core.rhs(ia));
  EXPECT_NEAR(core.g(ib), 3.0 + 2.0 * core::kSqrt2, 1e-12);
  EXPECT_NEAR(core.rhs(ib), 3.0 + 4.0 * core::kSqrt2, 1e-12);
  EXPECT_EQ(core.km(), 1.0);
  const double start_k1 = (core.g(ia) + core.km()) + 0.0;
  const double their_k1 = (core.g(ib) + core.km()) + core::kSqrt2;
  const double our_k1 = (core.g(ib) + core::kSqrt2) + core.km();
  EXPECT_GT(their_k1, start_k1);
  EXPECT_EQ(our_k1, start_k1);
  EXPECT_LT(core.g(ib), core.g(ia));  // k2: b before the start once k1 ties
  // The stale g is what the moves follow: from a, b looks cheapest (sqrt 2 + g(b) = g(a)).
  EXPECT_EQ(core.next_step(), std::optional<Cell>(b));
}

}  // namespace
}  // namespace urabench::replanning
