// URA* (ARA* on the continuous map) against the independent Dijkstra oracle with the same step
// costs: suboptimality bound per pass, optimality of the last pass, and the paper's claim that a
// path always exists.
#include "urabench/planners/urastar.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "support/oracles.hpp"
#include "urabench/analysis/metrics.hpp"
#include "urabench/core/error.hpp"
#include "urabench/planners/registry.hpp"

namespace urabench::planners {
namespace {

using core::Cell;

using Case = testing::PlanningCase;

Case random_case(std::uint64_t seed, int w, int h) { return testing::random_planning_case(seed, w, h, seed * 7919); }

// The URA* step cost, written out again from the definition (not taken from the planner).
double step_cost(const core::ProbabilityGrid& m, const UraStarParams& p, Cell from, Cell to) {
  return p.w_p * (1.0 - static_cast<double>(m[to])) + p.w_d * std::hypot(to.x - from.x, to.y - from.y);
}

double oracle_optimum(const Case& c, const UraStarParams& p) {
  const auto r = testing::dijkstra_oracle(
      c.map.width(), c.map.height(), c.start.x, c.start.y, [](int, int) { return true; },
      [&](int x0, int y0, int x1, int y1) { return step_cost(c.map, p, {x0, y0}, {x1, y1}); });
  return r.distance[c.map.index(c.goal)];
}

double recomputed_cost(const std::vector<Cell>& path, const core::ProbabilityGrid& m, const UraStarParams& p) {
  double cost = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) cost += step_cost(m, p, path[i - 1], path[i]);
  return cost;
}

void expect_valid_path(const std::vector<Cell>& path, const Case& c, double cost, const UraStarParams& p) {
  ASSERT_FALSE(path.empty());
  EXPECT_EQ(path.front(), c.start);
  EXPECT_EQ(path.back(), c.goal);
  EXPECT_TRUE(analysis::is_eight_connected(path));
  EXPECT_NEAR(recomputed_cost(path, c.map, p), cost, 1e-9);
}

// With alpha = 0 and w_d >= 1 the Euclidean heuristic is admissible and consistent, so ARA*'s
// guarantee applies: each pass is eps-suboptimal and the eps = 1 pass is optimal.
TEST(UraStar, EveryPassIsWithinEpsilonOfTheOracleAndTheLastIsOptimal) {
  int multi_pass_improvements = 0;
  for (std::uint64_t seed = 1; seed <= 300; ++seed) {
    const Case c = random_case(seed, 12 + static_cast<int>(seed % 29), 10 + static_cast<int>(seed % 19));
    const UraStarParams p{.alpha = 0.0, .w_d = 1.0 + static_cast<double>(seed % 3) * 0.5};
    UraStar planner("urastar", p);
    const PlanResult r = planner.plan({&c.map, c.start, c.goal, 0});
    const double optimum = oracle_optimum(c, p);
    ASSERT_TRUE(r.reached_goal) << "seed " << seed;
    ASSERT_EQ(r.passes.size(), p.epsilon_schedule().size());
    for (std::size_t k = 0; k < r.passes.size(); ++k) {
      EXPECT_LE(r.passes[k].cost, r.passes[k].epsilon * optimum + 1e-9) << "seed " << seed << " pass " << k;
      EXPECT_GE(r.passes[k].cost, optimum - 1e-9) << "seed " << seed << " pass " << k;
      if (k > 0) {
        EXPECT_LE(r.passes[k].cost, r.passes[k - 1].cost) << "seed " << seed;
        EXPECT_GE(r.passes[k].expanded, r.passes[k - 1].expanded);
        EXPECT_LT(r.passes[k].epsilon, r.passes[k - 1].epsilon);
      }
    }
    multi_pass_improvements += r.passes.back().cost < r.passes.front().cost - 1e-9;
    EXPECT_DOUBLE_EQ(r.passes.back().epsilon, 1.0);
    EXPECT_NEAR(r.cost, optimum, 1e-9) << "seed " << seed;
    EXPECT_EQ(r.stats.expanded, r.passes.back().expanded);
    expect_valid_path(r.path, c, r.cost, p);
    expect_valid_path(r.first_path, c, recomputed_cost(r.first_path, c.map, p), p);
    EXPECT_LE(recomputed_cost(r.first_path, c.map, p), p.epsilon0 * optimum + 1e-9);
  }
  // Otherwise the bound test would be vacuous: the early passes must really be suboptimal.
  EXPECT_GT(multi_pass_improvements, 20);
}

TEST(UraStar, ThePaperDefaultsGiveValidPathsNoCheaperThanTheOracle) {
  const UraStarParams p{};
  UraStar planner("urastar", p);
  for (std::uint64_t seed = 1; seed <= 60; ++seed) {
    const Case c = random_case(1000 + seed, 40, 30);
    const PlanResult r = planner.plan({&c.map, c.start, c.goal, 0});
    ASSERT_TRUE(r.reached_goal);
    expect_valid_path(r.path, c, r.cost, p);
    EXPECT_GE(r.cost, oracle_optimum(c, p) - 1e-9);
    for (std::size_t k = 1; k < r.passes.size(); ++k) EXPECT_LE(r.passes[k].cost, r.passes[k - 1].cost);
    EXPECT_GE(r.stats.generated, r.stats.expanded);
    EXPECT_GE(r.passes.front().expanded + 1, r.first_path.size());
  }
}

// The paper's point: a band of M = 0 cells across the map leaves no path under any threshold,
// yet URA* still returns one.
TEST(UraStar, CrossesAWallThatBlocksEveryThresholdedPlanner) {
  Case c{core::ProbabilityGrid(40, 30, 0.9f), {2, 15}, {37, 15}};
  for (int y = 0; y < 30; ++y) c.map[{20, y}] = 0.0f;
  for (const char* name : {"astar", "astar30"}) {
    const PlanResult r = make_static_planner(name)->plan({&c.map, c.start, c.goal, 0});
    EXPECT_FALSE(r.reached_goal) << name;
  }
  UraStar planner("urastar", UraStarParams{});
  const PlanResult r = planner.plan({&c.map, c.start, c.goal, 0});
  ASSERT_TRUE(r.reached_goal) << r.failure;
  expect_valid_path(r.path, c, r.cost, UraStarParams{});
  const auto crossings = std::count_if(r.path.begin(), r.path.end(), [](Cell s) { return s.x == 20; });
  EXPECT_EQ(crossings, 1);
}

TEST(UraStar, ParametersOverrideAndUnknownKeysAreRejected) {
  auto p = make_static_planner("urastar", {{"alpha", 0.0}, {"w_d", 1.0}, {"epsilon0", 3.0}});
  EXPECT_EQ(p->name(), "urastar");
  EXPECT_DOUBLE_EQ(p->parameters().at("alpha").get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(p->parameters().at("w_d").get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(p->parameters().at("epsilon0").get<double>(), 3.0);
  const auto defaults = make_static_planner("urastar")->parameters();
  EXPECT_DOUBLE_EQ(defaults.at("alpha").get<double>(), 1000.0);
  EXPECT_DOUBLE_EQ(defaults.at("epsilon0").get<double>(), 6.2);
  EXPECT_DOUBLE_EQ(defaults.at("epsilon_step").get<double>(), 0.8);
  // On the continuous map every cell may be entered, so a corner rule would never remove a move:
  // URA* has no such parameter (it was read and hashed but never consulted).
  EXPECT_FALSE(defaults.contains("corner_cutting"));
  EXPECT_THROW(make_static_planner("urastar", {{"corner_cutting", false}}), core::InputError);
  EXPECT_THROW(make_static_planner("urastar", {{"alpah", 1.0}}), core::InputError);
  EXPECT_THROW(make_static_planner("urastar", {{"alpha", "big"}}), core::InputError);
  EXPECT_THROW(make_static_planner("urastar", {{"epsilon0", 0.5}}), core::InputError);
  EXPECT_THROW(make_static_planner("urastar", {{"epsilon_step", 0.0}}), core::InputError);
  EXPECT_THROW(make_static_planner("urastar", {{"w_d", -1.0}}), core::InputError);
  EXPECT_THROW(make_static_planner("urastar", {{"time_budget_s", -1.0}}), core::InputError);
}

TEST(UraStar, EpsilonScheduleFallsByTheStepAndEndsAtExactlyOne) {
  const auto eps = UraStarParams{}.epsilon_schedule();
  ASSERT_EQ(eps.size(), 8u);  // 6.2 5.4 4.6 3.8 3.0 2.2 1.4 and 0.6 clamped to 1
  EXPECT_DOUBLE_EQ(eps.front(), 6.2);
  for (std::size_t k = 1; k + 1 < eps.size(); ++k) EXPECT_NEAR(eps[k - 1] - eps[k], 0.8, 1e-12);
  EXPECT_EQ(eps.back(), 1.0);
  EXPECT_EQ((UraStarParams{.epsilon0 = 1.0}.epsilon_schedule()), std::vector<double>{1.0});
  EXPECT_EQ((UraStarParams{.epsilon0 = 3.0, .epsilon_step = 1.0}.epsilon_schedule()), (std::vector<double>{3.0, 2.0, 1.0}));
}

TEST(UraStar, TimeBudgetStopsAfterThePassInWhichItRanOut) {
  const Case c = random_case(5, 60, 60);
  UraStar planner("urastar", UraStarParams{.time_budget_s = 1e-12});
  const PlanResult r = planner.plan({&c.map, c.start, c.goal, 0});
  ASSERT_EQ(r.passes.size(), 1u);
  ASSERT_TRUE(r.reached_goal);
  EXPECT_EQ(r.path, r.first_path);
  EXPECT_DOUBLE_EQ(r.passes.front().epsilon, 6.2);
}

TEST(UraStar, StartEqualsGoal) {
  core::ProbabilityGrid m(6, 6, 0.3f);
  UraStar planner("urastar", UraStarParams{});
  const PlanResult r = planner.plan({&m, {2, 3}, {2, 3}, 0});
  ASSERT_TRUE(r.reached_goal);
  EXPECT_EQ(r.path, (std::vector<Cell>{{2, 3}}));
  EXPECT_DOUBLE_EQ(r.cost, 0.0);
}

TEST(UraStar, BadInputIsAnError) {
  core::ProbabilityGrid m(6, 6, 0.5f);
  UraStar planner("urastar", UraStarParams{});
  EXPECT_THROW(planner.plan({&m, {0, 0}, {6, 0}, 0}), core::InputError);
  EXPECT_THROW(planner.plan({nullptr, {0, 0}, {1, 1}, 0}), core::InputError);
  m[{3, 4}] = 1.5f;
  try {
    planner.plan({&m, {0, 0}, {5, 5}, 0});
    FAIL() << "expected an InputError";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("M(3, 4)"), std::string::npos) << e.what();
  }
  m[{3, 4}] = std::nanf("");
  EXPECT_THROW(planner.plan({&m, {0, 0}, {5, 5}, 0}), core::InputError);
  m[{3, 4}] = 0.5f;
  // Probabilities are checked as the search reads them: the start's and the goal's (read by the
  // keys even when the search never expands past them) and every other cell it touches.
  for (const Cell bad : {Cell{0, 0}, Cell{5, 5}, Cell{1, 0}, Cell{2, 2}}) {
    m[bad] = -0.25f;
    EXPECT_THROW(planner.plan({&m, {0, 0}, {5, 5}, 0}), core::InputError) << bad.x << "," << bad.y;
    m[bad] = 0.5f;
  }
  EXPECT_TRUE(planner.plan({&m, {0, 0}, {5, 5}, 0}).reached_goal);  // the failed plans left it usable
}

// Per cell: g (8 bytes), parent, heap position and the stamp that also holds CLOSED / INCONS (4
// each); OPEN's entries come on top but stay few next to the grid.
TEST(UraStar, WorkspaceStaysWithin32BytesPerCell) {
  const Case c = random_case(77, 120, 100);
  UraStar planner("urastar", UraStarParams{});
  const PlanResult r = planner.plan({&c.map, c.start, c.goal, 0});
  ASSERT_TRUE(r.reached_goal);
  EXPECT_GE(r.stats.workspace_bytes, 20u * c.map.size());
  EXPECT_LE(r.stats.workspace_bytes, 32u * c.map.size());
}

TEST(UraStar, WorkspaceIsReusedAcrossPlansWithSameResults) {
  const Case c = random_case(42, 50, 40);
  UraStar planner("urastar", UraStarParams{});
  const PlanningProblem p{&c.map, c.start, c.goal, 0};
  const PlanResult first = planner.plan(p);
  for (int i = 0; i < 4; ++i) {
    const Case other = random_case(200 + i, 30 + 10 * i, 40);
    (void)planner.plan({&other.map, other.start, other.goal, 0});
  }
  const PlanResult again = planner.plan(p);
  EXPECT_EQ(first.path, again.path);
  EXPECT_EQ(first.stats.expanded, again.stats.expanded);
  EXPECT_EQ(first.stats.generated, again.stats.generated);
  ASSERT_EQ(first.passes.size(), again.passes.size());
  for (std::size_t k = 0; k < first.passes.size(); ++k) EXPECT_EQ(first.passes[k].cost, again.passes[k].cost);
}

}  // namespace
}  // namespace urabench::planners
