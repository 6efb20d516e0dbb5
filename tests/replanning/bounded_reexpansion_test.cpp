// D* Lite with AD*'s bound on re-expansions (dstar_lite_core.hpp): it must change nothing under a
// consistent heuristic, bound the work under URD*'s inconsistent one, and keep URD*'s plans valid;
// and the heuristic dominance test that lets URD* skip re-keying the queue when gamma grows.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "replan_support.hpp"
#include "urabench/replanning/dstar_lite_core.hpp"
#include "urabench/replanning/registry.hpp"
#include "urabench/replanning/simulate.hpp"

namespace urabench::replanning {
namespace {

using core::Cell;
using testing_support::OracleCost;

// Two cores on the same belief and costs, one plain, one with the bound; the test drives both
// through the same moves and cost changes.
struct TwinCores {
  BeliefMap belief;
  CostModel model;
  EdgeCosts costs;
  DStarLiteCore plain, bounded;

  TwinCores(const core::ProbabilityGrid& prediction, CostModel m, Cell start, Cell goal, const ReplanHeuristic& h)
      : belief(prediction, {BeliefKind::probability, 0.5f}), model(m) {
    costs.build(belief, model);
    plain.initialise(belief.width(), belief.height(), start, goal, &costs, h);
    bounded.initialise(belief.width(), belief.height(), start, goal, &costs, h);
    bounded.set_bounded_reexpansion(true);
  }
  void move_and_block(Cell robot, const std::vector<std::uint32_t>& cells) {
    for (DStarLiteCore* c : {&plain, &bounded}) {
      c->move_start(robot);
      c->begin_cost_changes();
    }
    for (const std::uint32_t i : cells) {
      if (!belief.reveal(i, false)) continue;
      const auto [s, d] = costs.refresh(belief, i);
      plain.cost_changed(i, s, d);
      bounded.cost_changed(i, s, d);
    }
  }
};

// Cheapest cost from `from` to `goal` under URD*'s own costs, (1 - M) + 1 straight and + `diagonal`
// diagonal, written here from the belief (independent of EdgeCosts).
double urd_distance(const BeliefMap& b, Cell from, Cell goal, double diagonal) {
  const auto r = urabench::testing::dijkstra_oracle(
      b.width(), b.height(), from.x, from.y, [&](int x, int y) { return !b.blocked_grid()[{x, y}]; },
      [&](int x0, int y0, int x1, int y1) {
        return (1.0 - static_cast<double>(b.probability_grid()[{x1, y1}])) + ((x0 != x1 && y0 != y1) ? diagonal : 1.0);
      });
  return r.distance[static_cast<std::size_t>(goal.y) * static_cast<std::size_t>(b.width()) + static_cast<std::size_t>(goal.x)];
}

double urd_path_cost(const BeliefMap& b, const std::vector<Cell>& path, double diagonal) {
  double cost = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) {
    if (b.blocked_grid()[path[i]]) return std::numeric_limits<double>::infinity();
    const bool diag = path[i].x != path[i - 1].x && path[i].y != path[i - 1].y;
    cost += (1.0 - static_cast<double>(b.probability_grid()[path[i]])) + (diag ? diagonal : 1.0);
  }
  return cost;
}

std::vector<std::uint32_t> random_cells(std::mt19937_64& rng, int w, int h, int count) {
  std::uniform_int_distribution<int> ux(0, w - 1), uy(0, h - 1);
  std::vector<std::uint32_t> cells;
  for (int k = 0; k < count; ++k) cells.push_back(static_cast<std::uint32_t>(uy(rng) * w + ux(rng)));
  return cells;
}

TEST(BoundedReexpansion, ChangesNothingUnderAConsistentHeuristic) {
  // Every move costs at least its length (diagonal step sqrt 2), so the Euclidean heuristic is
  // consistent: a closed state never becomes overconsistent again and the two cores must agree
  // on every g, every rhs and the number of expansions.
  const CostModel model{CostModel::Kind::uncertainty, 1.0, core::kSqrt2};
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const int w = 20 + static_cast<int>(seed % 17), h = 18 + static_cast<int>(seed % 11);
    const auto prediction = urabench::testing::random_probability_map(w, h, seed, 2);
    const Cell start{1, 1}, goal{w - 2, h - 2};
    TwinCores t(prediction, model, start, goal, ReplanHeuristic{.kind = ReplanHeuristic::Kind::euclidean, .goal = goal});
    std::mt19937_64 rng(seed);
    for (int round = 0; round < 6; ++round) {
      if (round > 0) t.move_and_block({1 + round, 1}, random_cells(rng, w, h, 3 + round));
      t.plain.compute_shortest_path();
      t.bounded.compute_shortest_path();
      ASSERT_EQ(t.bounded.check_invariants(), "") << "seed " << seed << " round " << round;
      ASSERT_EQ(t.bounded.expanded(), t.plain.expanded()) << "seed " << seed << " round " << round;
      ASSERT_EQ(t.bounded.incons_size(), 0u);
      for (std::uint32_t i = 0; i < static_cast<std::uint32_t>(w * h); ++i) {
        ASSERT_EQ(t.bounded.g(i), t.plain.g(i)) << "seed " << seed << " cell " << i;
        ASSERT_EQ(t.bounded.rhs(i), t.plain.rhs(i)) << "seed " << seed << " cell " << i;
      }
    }
  }
}

TEST(BoundedReexpansion, ExpandsEachStateAtMostThreeTimesPerSearchUnderTheUrdHeuristic) {
  // URD*'s costs (diagonal step 1.1) and the paper's heuristic, which is inconsistent: plain D*
  // Lite re-expands states many times; with the bound no search may exceed three expansions per
  // state, and the plan must still be a real path to the goal.
  const CostModel model{CostModel::Kind::uncertainty, 1.0, 1.1};
  std::uint64_t plain_total = 0, bounded_total = 0, searches_over_bound = 0;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    const int side = 90 + static_cast<int>(seed) * 5;
    const auto prediction = urabench::testing::random_probability_map(side, side, seed, 3);
    const Cell start{2, 3}, goal{side - 3, side - 4};
    TwinCores t(prediction, model, start, goal, ReplanHeuristic{.kind = ReplanHeuristic::Kind::urd_paper, .goal = goal});
    const auto n = static_cast<std::uint64_t>(side) * static_cast<std::uint64_t>(side);
    std::mt19937_64 rng(seed);
    for (int round = 0; round < 4; ++round) {
      if (round > 0) t.move_and_block({2 + round, 3 + round}, random_cells(rng, side, side, 40));
      const std::uint64_t p0 = t.plain.expanded(), b0 = t.bounded.expanded();
      t.plain.compute_shortest_path();
      t.bounded.compute_shortest_path();
      plain_total += t.plain.expanded() - p0;
      bounded_total += t.bounded.expanded() - b0;
      if (t.plain.expanded() - p0 > 3 * n) ++searches_over_bound;
      ASSERT_LE(t.bounded.expanded() - b0, 3 * n) << "seed " << seed << " round " << round;
      ASSERT_EQ(t.bounded.check_invariants(false), "") << "seed " << seed << " round " << round;
      const auto path = t.bounded.path();
      ASSERT_FALSE(path.empty()) << "seed " << seed << " round " << round;
      EXPECT_EQ(path.front(), t.bounded.start());
      EXPECT_EQ(path.back(), goal);
      EXPECT_TRUE(analysis::is_eight_connected(path));
      const double optimum = urd_distance(t.belief, t.bounded.start(), goal, 1.1);
      const double path_cost = urd_path_cost(t.belief, path, 1.1);
      ASSERT_TRUE(std::isfinite(optimum));
      EXPECT_TRUE(std::isfinite(path_cost));
      EXPECT_GE(path_cost + 1e-9, optimum);
      EXPECT_TRUE(std::isfinite(t.bounded.start_cost()));
    }
  }
  // The sample must show the problem the bound solves, or the test proves little.
  EXPECT_GT(searches_over_bound, 0u);
  EXPECT_LT(2 * bounded_total, plain_total);
}

TEST(UrdStar, DefaultSettingsKeepTheDStarLiteInvariantsAndValidPlans) {
  // The default URD* (paper heuristic, AD* bound) after every replan: rhs and queue invariants
  // hold (check_invariants throws from inside the run otherwise), and the plan is a real path
  // from the robot to the goal in the belief.
  const nlohmann::json overrides = {{"check_invariants", true}};
  std::uint64_t checks = 0;
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    const auto world = testing_support::random_world(seed, 24 + static_cast<int>(seed % 13), 20 + static_cast<int>(seed % 7));
    auto urd = make_replanner("urdstar", overrides);
    SimulationOptions o;
    o.sensor_radius = 3 + static_cast<int>(seed % 4);
    o.sensor_rays = 64;
    o.on_replan = [&](const ReplanEvent& e) {
      const auto path = e.replanner.current_path();
      const double optimum = testing_support::belief_distance(e.belief, OracleCost::length, e.robot, world.goal);
      if (!std::isfinite(optimum)) return;
      ++checks;
      ASSERT_FALSE(path.empty()) << "seed " << seed << " step " << e.step;
      ASSERT_EQ(path.front(), e.robot);
      ASSERT_EQ(path.back(), world.goal);
      ASSERT_TRUE(path.size() == 1 || analysis::is_eight_connected(path));
      const double urd_optimum = urd_distance(e.belief, e.robot, world.goal, 1.1);
      ASSERT_TRUE(std::isfinite(urd_path_cost(e.belief, path, 1.1)));
      ASSERT_GE(urd_path_cost(e.belief, path, 1.1) + 1e-9, urd_optimum);
      // Not checked: current_cost >= the optimum. The URD* heuristic can exceed the true cost
      // (a diagonal move costs 1.1 + (1 - M) < sqrt 2), so D* Lite, bounded or not, may stop with
      // an underconsistent cell on the plan whose g is still too low.
    };
    const auto r = simulate({&world.prediction, &world.truth, world.start, world.goal}, *urd, o);
    ASSERT_FALSE(::testing::Test::HasFatalFailure()) << "seed " << seed;
    for (const Cell c : r.path) ASSERT_EQ(world.truth[c], 1);
  }
  EXPECT_GT(checks, 300u);
}

// Worlds with large structures, like aerial maps: heavily smoothed noise stretched back to [0, 1]
// for the prediction, and the truth a threshold of it mixed with a second field.
testing_support::World blobby_world(std::uint64_t seed, int w, int h, float level) {
  const auto stretched = [](core::ProbabilityGrid g) {
    float lo = 1.0f, hi = 0.0f;
    for (const float v : g.values()) lo = std::min(lo, v), hi = std::max(hi, v);
    for (float& v : g.values()) v = (v - lo) / (hi - lo + 1e-6f);
    return g;
  };
  testing_support::World world{stretched(urabench::testing::random_probability_map(w, h, seed, 6)), core::BinaryGrid(w, h, 1), {}, {}};
  const auto noise = stretched(urabench::testing::random_probability_map(w, h, seed + 7777, 6));
  for (std::size_t i = 0; i < world.truth.size(); ++i) {
    world.truth.at(i) = 0.7f * world.prediction.at(i) + 0.3f * noise.at(i) >= level ? 1 : 0;
  }
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<int> ux(0, w - 1), uy(0, h - 1);
  do world.start = {ux(rng), uy(rng)};
  while (world.truth[world.start] == 0);
  do world.goal = {ux(rng), uy(rng)};
  while (world.truth[world.goal] == 0);
  return world;
}

TEST(UrdStar, DeferredImprovementsAreUsedBeforeGivingUp) {
  // When OPEN runs dry with no plan for the robot, the states waiting in INCONS must join OPEN
  // before the search reports "no path": on these worlds deferring them for good strands the
  // robot in about a quarter of the runs although the ground truth has a path.
  int solvable = 0, reached = 0;
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    const auto world = blobby_world(seed, 100, 100, 0.45f);
    if (!testing_support::truth_reachable(world)) continue;
    ++solvable;
    auto urd = make_replanner("urdstar");
    SimulationOptions o;
    o.sensor_radius = 15;
    o.sensor_rays = 184;
    const auto r = simulate({&world.prediction, &world.truth, world.start, world.goal}, *urd, o);
    if (r.reached_goal) ++reached;
    else ADD_FAILURE() << "seed " << seed << ": " << r.failure << " after " << r.steps << " steps";
  }
  EXPECT_GT(solvable, 15);
  EXPECT_EQ(reached, solvable);
}

TEST(UrdStar, BoundedReexpansionIsAParameterAndOffGivesPlainDStarLite) {
  EXPECT_EQ(make_replanner("urdstar")->parameters().at("bounded_reexpansion"), true);
  EXPECT_EQ(make_replanner("urdstar", {{"bounded_reexpansion", false}})->parameters().at("bounded_reexpansion"), false);
  // In the consistent setting both variants must make the same run.
  const auto world = testing_support::random_world(17, 40, 30);
  SimulationOptions o;
  o.sensor_radius = 5;
  o.sensor_rays = 90;
  const nlohmann::json consistent = {{"heuristic", "euclidean"}, {"diagonal_step", std::sqrt(2.0)}};
  nlohmann::json plain = consistent;
  plain["bounded_reexpansion"] = false;
  auto a = make_replanner("urdstar", consistent);
  auto b = make_replanner("urdstar", plain);
  const ReplanningProblem p{&world.prediction, &world.truth, world.start, world.goal};
  const auto ra = simulate(p, *a, o);
  const auto rb = simulate(p, *b, o);
  EXPECT_EQ(ra.path, rb.path);
  EXPECT_EQ(ra.expanded, rb.expanded);
  EXPECT_GT(ra.sensor_replans, 0u);
}

TEST(ReplanHeuristic, DominatesMeansNowhereSmaller) {
  using K = ReplanHeuristic::Kind;
  std::mt19937_64 rng(3);
  std::uniform_int_distribution<int> u(0, 80);
  const Cell goal{70, 60};
  int smaller_somewhere = 0;
  for (const K kind : {K::urd_paper, K::urd_authors}) {
    const ReplanHeuristic low{.kind = kind, .goal = goal, .gamma = 1.0};
    const ReplanHeuristic high{.kind = kind, .goal = goal, .gamma = 2.5};
    ASSERT_TRUE(high.dominates(low));
    ASSERT_FALSE(low.dominates(high));
    ASSERT_FALSE(high.dominates(ReplanHeuristic{.kind = kind, .goal = {1, 1}, .gamma = 1.0}));
    for (int k = 0; k < 5000; ++k) {
      const Cell from{u(rng), u(rng)}, s{u(rng), u(rng)};
      ASSERT_GE(high(from, s), low(from, s)) << from.x << "," << from.y << " -> " << s.x << "," << s.y;
      ASSERT_EQ(high.evaluate(from, s, high.goal_distance(from)), high(from, s));
      if (low(from, s) < high(from, s)) ++smaller_somewhere;
    }
  }
  EXPECT_GT(smaller_somewhere, 100);  // so "not dominates" for a smaller gamma is right to re-key
  EXPECT_FALSE((ReplanHeuristic{.kind = K::octile, .goal = goal}).dominates(ReplanHeuristic{.kind = K::euclidean, .goal = goal}));
  EXPECT_TRUE((ReplanHeuristic{.kind = K::octile, .goal = goal}).dominates(ReplanHeuristic{.kind = K::octile, .goal = goal}));
}

}  // namespace
}  // namespace urabench::replanning
