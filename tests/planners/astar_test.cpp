#include "urabench/planners/astar.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "support/oracles.hpp"
#include "urabench/analysis/map_structure.hpp"
#include "urabench/analysis/metrics.hpp"
#include "urabench/core/error.hpp"
#include "urabench/planners/registry.hpp"

namespace urabench::planners {
namespace {

using core::Cell;

using Case = testing::PlanningCase;

Case random_case(std::uint64_t seed, int w, int h) { return testing::random_planning_case(seed, w, h, seed); }

double oracle_cost(const Case& c, float threshold, bool corner_cutting) {
  const auto& m = c.map;
  auto passable = [&](int x, int y) { return m[{x, y}] >= threshold; };
  if (!passable(c.start.x, c.start.y) || !passable(c.goal.x, c.goal.y)) return std::numeric_limits<double>::infinity();
  const auto r = testing::dijkstra_oracle(
      m.width(), m.height(), c.start.x, c.start.y, passable,
      [](int x0, int y0, int x1, int y1) { return std::hypot(x1 - x0, y1 - y0); }, corner_cutting);
  return r.distance[static_cast<std::size_t>(m.index(c.goal))];
}

// Checks that a returned path is valid on the binary map and its length equals the reported cost.
void expect_valid_path(const PlanResult& r, const Case& c, float threshold, bool corner_cutting) {
  ASSERT_FALSE(r.path.empty());
  EXPECT_EQ(r.path.front(), c.start);
  EXPECT_EQ(r.path.back(), c.goal);
  EXPECT_TRUE(analysis::is_eight_connected(r.path));
  for (std::size_t i = 0; i < r.path.size(); ++i) {
    ASSERT_GE((c.map[r.path[i]]), threshold);
    if (i > 0 && !corner_cutting) {
      const Cell a = r.path[i - 1], b = r.path[i];
      if (a.x != b.x && a.y != b.y) {
        ASSERT_GE((c.map[{b.x, a.y}]), threshold);
        ASSERT_GE((c.map[{a.x, b.y}]), threshold);
      }
    }
  }
  EXPECT_NEAR(analysis::path_length(r.path), r.cost, 1e-9);
}

class AStarOracle : public ::testing::TestWithParam<bool> {};

TEST_P(AStarOracle, CostEqualsDijkstraOnRandomMaps) {
  const bool corner_cutting = GetParam();
  int solved = 0, unsolved = 0;
  for (std::uint64_t seed = 1; seed <= 300; ++seed) {
    const Case c = random_case(seed, 20 + static_cast<int>(seed % 23), 15 + static_cast<int>(seed % 17));
    const float threshold = seed % 2 ? 0.5f : 0.3f;
    AStarParams params{.threshold = threshold, .corner_cutting = corner_cutting};
    AStar astar("astar", params);
    AStar dijkstra("dijkstra", AStarParams{.threshold = threshold, .heuristic = search::HeuristicKind::zero,
                                           .corner_cutting = corner_cutting});
    const PlanningProblem p{&c.map, c.start, c.goal, 0};
    const PlanResult ra = astar.plan(p);
    const PlanResult rd = dijkstra.plan(p);
    const double expected = oracle_cost(c, threshold, corner_cutting);
    ASSERT_EQ(ra.reached_goal, std::isfinite(expected)) << "seed " << seed;
    ASSERT_EQ(rd.reached_goal, std::isfinite(expected)) << "seed " << seed;
    if (!std::isfinite(expected)) {
      ++unsolved;
      EXPECT_TRUE(ra.path.empty());
      EXPECT_FALSE(ra.failure.empty());
      continue;
    }
    ++solved;
    EXPECT_NEAR(ra.cost, expected, 1e-9) << "seed " << seed;
    EXPECT_NEAR(rd.cost, expected, 1e-9) << "seed " << seed;
    expect_valid_path(ra, c, threshold, corner_cutting);
    // An admissible, consistent heuristic never expands more than Dijkstra.
    EXPECT_LE(ra.stats.expanded, rd.stats.expanded) << "seed " << seed;
    AStar euclid("astar", AStarParams{.threshold = threshold, .heuristic = search::HeuristicKind::euclidean,
                                      .corner_cutting = corner_cutting});
    const PlanResult re = euclid.plan(p);
    EXPECT_NEAR(re.cost, expected, 1e-9);
    EXPECT_LE(re.stats.expanded, rd.stats.expanded);
    // Another order among equal f (every successor through the radix heap): still optimal.
    AStar through_heap("astar", AStarParams{.threshold = threshold, .corner_cutting = corner_cutting,
                                            .immediate_expansion = false});
    const PlanResult rh = through_heap.plan(p);
    EXPECT_NEAR(rh.cost, expected, 1e-9) << "seed " << seed;
    expect_valid_path(rh, c, threshold, corner_cutting);
    EXPECT_LE(rh.stats.expanded, rd.stats.expanded) << "seed " << seed;
  }
  EXPECT_GT(solved, 50);
  EXPECT_GT(unsolved, 5);
}
INSTANTIATE_TEST_SUITE_P(CornerRules, AStarOracle, ::testing::Values(true, false));

// The map statistic `solvable_at_*` (analysis/map_structure) claims to count exactly the problems
// that A* with corner cutting solves at 0.5 and A** at 0.3; the planners are its oracle here.
TEST(AStar, SolvesExactlyTheProblemsThatTheMapStructureCallsSolvable) {
  int solved = 0, refused_endpoint = 0;
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    const Case c = random_case(seed, 20 + static_cast<int>(seed % 23), 15 + static_cast<int>(seed % 17));
    const core::BinaryGrid unused_truth(c.map.width(), c.map.height());
    const auto s = analysis::measure_map_structure(c.map, unused_truth, {{c.start, c.goal}});
    const PlanningProblem p{&c.map, c.start, c.goal, 0};
    const bool at_05 = AStar("astar", AStarParams{.threshold = 0.5f, .corner_cutting = true}).plan(p).reached_goal;
    const bool at_03 = AStar("astar30", AStarParams{.threshold = 0.3f, .corner_cutting = true}).plan(p).reached_goal;
    EXPECT_EQ(s.solvable_at_05, at_05 ? 1u : 0u) << "seed " << seed;
    EXPECT_EQ(s.solvable_at_03, at_03 ? 1u : 0u) << "seed " << seed;
    EXPECT_LE(s.solvable_at_05, s.connected_at_05) << "seed " << seed;
    solved += at_05;
    refused_endpoint += s.connected_at_05 > s.solvable_at_05;
  }
  // Both outcomes occur, and so do problems joined only through a blocked start or goal.
  EXPECT_GT(solved, 10);
  EXPECT_LT(solved, 190);
  EXPECT_GT(refused_endpoint, 0);
}

TEST(AStar, WeightedAndAuthorsHeuristicsStayWithinExpectedBounds) {
  for (std::uint64_t seed = 1; seed <= 100; ++seed) {
    const Case c = random_case(seed, 30, 30);
    const double expected = oracle_cost(c, 0.5f, true);
    if (!std::isfinite(expected)) continue;
    const PlanningProblem p{&c.map, c.start, c.goal, 0};
    AStar weighted("wastar", AStarParams{.weight = 2.0});
    const PlanResult rw = weighted.plan(p);
    ASSERT_TRUE(rw.reached_goal);
    EXPECT_LE(rw.cost, 2.0 * expected + 1e-9);  // weighted A* is w-suboptimal
    EXPECT_GE(rw.cost, expected - 1e-9);
    AStar authors("astar", AStarParams{.heuristic = search::HeuristicKind::authors});
    const PlanResult ra = authors.plan(p);
    ASSERT_TRUE(ra.reached_goal);
    EXPECT_GE(ra.cost, expected - 1e-9);  // never better than optimal; valid path
    expect_valid_path(ra, c, 0.5f, true);
  }
}

TEST(AStar, BlockedStartIsAFailedPlanAndOutsideIsAnError) {
  core::ProbabilityGrid m(10, 10, 1.0f);
  m[{0, 0}] = 0.2f;
  AStar astar("astar", AStarParams{});
  const PlanResult r = astar.plan({&m, {0, 0}, {9, 9}, 0});
  EXPECT_FALSE(r.reached_goal);
  EXPECT_NE(r.failure.find("start"), std::string::npos);
  // 0.3 threshold (A**) accepts the 0.2 cell? no: 0.2 < 0.3; make it 0.35.
  m[{0, 0}] = 0.35f;
  EXPECT_FALSE(astar.plan({&m, {0, 0}, {9, 9}, 0}).reached_goal);
  AStar astar30("astar30", AStarParams{.threshold = 0.3f});
  EXPECT_TRUE(astar30.plan({&m, {0, 0}, {9, 9}, 0}).reached_goal);
  EXPECT_THROW(astar.plan({&m, {0, 0}, {10, 9}, 0}), core::InputError);
  EXPECT_THROW(astar.plan({&m, {-1, 0}, {9, 9}, 0}), core::InputError);
  EXPECT_THROW(astar.plan({nullptr, {0, 0}, {9, 9}, 0}), core::InputError);
}

TEST(AStar, StartEqualsGoal) {
  core::ProbabilityGrid m(5, 5, 1.0f);
  AStar astar("astar", AStarParams{});
  const PlanResult r = astar.plan({&m, {2, 2}, {2, 2}, 0});
  ASSERT_TRUE(r.reached_goal);
  EXPECT_EQ(r.path, (std::vector<Cell>{{2, 2}}));
  EXPECT_DOUBLE_EQ(r.cost, 0.0);
}

// After a large grid the workspace keeps its arrays for smaller grids of any width (their stale
// stamps must read as untouched): every plan still has the Dijkstra oracle's cost, and the same
// path and counts as a planner that never saw the large grid.
TEST(AStar, WorkspaceOfALargerGridServesSmallerOnes) {
  AStar reused("astar", AStarParams{.corner_cutting = false});
  const Case big = random_case(7, 90, 80);
  (void)reused.plan({&big.map, big.start, big.goal, 0});
  for (std::uint64_t seed = 1; seed <= 80; ++seed) {
    const Case c = random_case(seed, 10 + static_cast<int>(seed % 37), 8 + static_cast<int>(seed % 29));
    const PlanningProblem p{&c.map, c.start, c.goal, 0};
    const PlanResult r = reused.plan(p);
    const double expected = oracle_cost(c, 0.5f, false);
    ASSERT_EQ(r.reached_goal, std::isfinite(expected)) << "seed " << seed;
    if (std::isfinite(expected)) {
      EXPECT_NEAR(r.cost, expected, 1e-9) << "seed " << seed;
    }
    AStar fresh("astar", AStarParams{.corner_cutting = false});
    const PlanResult f = fresh.plan(p);
    EXPECT_EQ(r.path, f.path) << "seed " << seed;
    EXPECT_EQ(r.stats.expanded, f.stats.expanded) << "seed " << seed;
    EXPECT_EQ(r.stats.generated, f.stats.generated) << "seed " << seed;
  }
}

TEST(AStar, WorkspaceIsReusedAcrossPlansWithSameResults) {
  const Case c = random_case(42, 60, 60);
  AStar astar("astar", AStarParams{.threshold = 0.4f});
  const PlanningProblem p{&c.map, c.start, c.goal, 0};
  const PlanResult first = astar.plan(p);
  for (int i = 0; i < 5; ++i) {
    const Case other = random_case(100 + i, 60, 60);
    (void)astar.plan({&other.map, other.start, other.goal, 0});
  }
  const PlanResult again = astar.plan(p);
  EXPECT_EQ(first.path, again.path);
  EXPECT_EQ(first.stats.expanded, again.stats.expanded);
  EXPECT_LE(again.stats.workspace_bytes, 60u * 60u * 32u + 4096u);
}

// On an obstacle-free map octile A* with smaller-h tie breaking heads straight for the goal: it
// expands little more than the path (floating-point sums of sqrt(2) break a few f-ties).
TEST(AStar, OpenGridExpandsOnlyThePath) {
  core::ProbabilityGrid m(50, 50, 1.0f);
  AStar astar("astar", AStarParams{});
  const PlanResult r = astar.plan({&m, {0, 0}, {49, 20}, 0});
  ASSERT_TRUE(r.reached_goal);
  EXPECT_EQ(r.path.size(), 50u);
  EXPECT_GE(r.stats.expanded, 50u);
  EXPECT_LE(r.stats.expanded, 75u);
  EXPECT_NEAR(r.cost, 20 * core::kSqrt2 + 29, 1e-9);
}

// The option changes the order, not the optimal cost: on random maps both orders find the
// Dijkstra-checked cost, and on some of them they expand different counts (a
// test that the parameter reaches the search loop at all).
TEST(AStar, ImmediateExpansionOffChangesOnlyTheTieOrder) {
  int differed = 0;
  for (std::uint64_t seed = 1; seed <= 60; ++seed) {
    const Case c = random_case(seed, 40, 30);
    const PlanningProblem p{&c.map, c.start, c.goal, 0};
    AStar lifo("astar", AStarParams{.corner_cutting = false});
    AStar heap("astar", AStarParams{.corner_cutting = false, .immediate_expansion = false});
    const PlanResult a = lifo.plan(p), b = heap.plan(p);
    const double expected = oracle_cost(c, 0.5f, false);
    ASSERT_EQ(a.reached_goal, std::isfinite(expected));
    ASSERT_EQ(b.reached_goal, std::isfinite(expected));
    if (!std::isfinite(expected)) continue;
    EXPECT_NEAR(a.cost, expected, 1e-9);
    EXPECT_NEAR(b.cost, expected, 1e-9);
    differed += a.stats.expanded != b.stats.expanded;
  }
  EXPECT_GT(differed, 0);
}

}  // namespace
}  // namespace urabench::planners
