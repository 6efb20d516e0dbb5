// Hand-made worlds every replanner must handle, the run loop's contract, determinism, and URD*'s
// own machinery (gamma schedule, tree reset).
#include <gtest/gtest.h>

#include <cmath>

#include "replan_support.hpp"
#include "urabench/analysis/metrics.hpp"
#include "urabench/core/error.hpp"
#include "urabench/replanning/registry.hpp"
#include "urabench/replanning/simulate.hpp"
#include "urabench/replanning/urd_star.hpp"

namespace urabench::replanning {
namespace {

using core::Cell;

struct Named {
  const char* label;
  const char* planner;
  nlohmann::json overrides;
};
void PrintTo(const Named& n, std::ostream* os) { *os << n.label; }

class EveryReplanner : public ::testing::TestWithParam<Named> {
 protected:
  std::unique_ptr<Replanner> make() const { return make_replanner(GetParam().planner, GetParam().overrides); }
};

struct Map {
  core::ProbabilityGrid prediction;
  core::BinaryGrid truth;
};
Map open_map(int w, int h) { return {core::ProbabilityGrid(w, h, 0.8f), core::BinaryGrid(w, h, 1)}; }

void expect_valid_run(const ReplanningResult& r, const Map& m, Cell start) {
  ASSERT_FALSE(r.path.empty());
  EXPECT_EQ(r.path.front(), start);
  EXPECT_TRUE(r.path.size() == 1 || analysis::is_eight_connected(r.path));
  for (const Cell c : r.path) EXPECT_EQ(m.truth[c], 1);
  EXPECT_EQ(r.replans, r.sensor_replans + r.tree_resets);
  EXPECT_EQ(r.expanded, r.initial_expanded + r.replan_expanded);
}

TEST_P(EveryReplanner, GoesAroundAOneCellWall) {
  Map m = open_map(30, 20);
  for (int y = 0; y < 19; ++y) m.truth[{15, y}] = 0;  // gap only at the bottom row
  const Cell start{2, 2}, goal{27, 2};
  auto planner = make();
  SimulationOptions o;
  o.sensor_radius = 4;
  o.sensor_rays = 64;
  const auto r = simulate({&m.prediction, &m.truth, start, goal}, *planner, o);
  expect_valid_run(r, m, start);
  EXPECT_TRUE(r.reached_goal) << r.failure;
  EXPECT_EQ(r.path.back(), goal);
  EXPECT_GT(r.sensor_replans, 0u);
  EXPECT_GT(analysis::path_length(r.path), 2.0 * 17.0);  // it had to go down to the gap and back
}

TEST_P(EveryReplanner, EnclosedGoalFailsCleanly) {
  Map m = open_map(25, 25);
  const Cell start{2, 2}, goal{18, 18};
  for (int d = -2; d <= 2; ++d) {
    for (const Cell c : {Cell{goal.x + d, goal.y - 2}, Cell{goal.x + d, goal.y + 2}, Cell{goal.x - 2, goal.y + d}, Cell{goal.x + 2, goal.y + d}}) {
      m.truth[c] = 0;
    }
  }
  auto planner = make();
  SimulationOptions o;
  o.sensor_radius = 3;
  o.sensor_rays = 64;
  const auto r = simulate({&m.prediction, &m.truth, start, goal}, *planner, o);
  expect_valid_run(r, m, start);
  EXPECT_FALSE(r.reached_goal);
  EXPECT_EQ(r.failure, "no path to the goal in the robot's belief");
  EXPECT_LT(r.steps, 10u * 50u);
}

TEST_P(EveryReplanner, StartEqualsGoal) {
  Map m = open_map(6, 6);
  auto planner = make();
  const auto r = simulate({&m.prediction, &m.truth, {3, 3}, {3, 3}}, *planner);
  EXPECT_TRUE(r.reached_goal);
  EXPECT_EQ(r.steps, 0u);
  EXPECT_EQ(r.path, (std::vector<Cell>{{3, 3}}));
}

TEST_P(EveryReplanner, StartsNextToAnObstacle) {
  Map m = open_map(12, 12);
  for (const Cell c : {Cell{1, 0}, Cell{1, 1}, Cell{1, 2}}) m.truth[c] = 0;  // a wall right beside the start
  auto planner = make();
  const auto r = simulate({&m.prediction, &m.truth, {0, 0}, {10, 10}}, *planner);
  expect_valid_run(r, m, {0, 0});
  EXPECT_TRUE(r.reached_goal) << r.failure;
}

TEST_P(EveryReplanner, SensorRadiusZeroBumpsIntoObstaclesAndStillArrives) {
  Map m = open_map(20, 12);
  for (int y = 0; y < 11; ++y) m.truth[{10, y}] = 0;
  auto planner = make();
  SimulationOptions o;
  o.sensor_radius = 0;
  const auto r = simulate({&m.prediction, &m.truth, {1, 5}, {18, 5}}, *planner, o);
  expect_valid_run(r, m, {1, 5});
  EXPECT_TRUE(r.reached_goal) << r.failure;
  EXPECT_GT(r.steps + 1, r.path.size()) << "bumps are steps that do not move the robot";
}

TEST_P(EveryReplanner, StepLimitIsAFailureNotAHang) {
  Map m = open_map(40, 40);
  auto planner = make();
  SimulationOptions o;
  o.max_steps = 5;
  const auto r = simulate({&m.prediction, &m.truth, {1, 1}, {38, 38}}, *planner, o);
  EXPECT_FALSE(r.reached_goal);
  EXPECT_EQ(r.steps, 5u);
  EXPECT_NE(r.failure.find("step limit"), std::string::npos);
}

TEST_P(EveryReplanner, DeterministicAndReusable) {
  const auto world = testing_support::random_world(99, 40, 30);
  const ReplanningProblem p{&world.prediction, &world.truth, world.start, world.goal};
  SimulationOptions o;
  o.sensor_radius = 5;
  o.sensor_rays = 90;
  auto a = make();
  auto b = make();
  const auto ra = simulate(p, *a, o);
  const auto other = testing_support::random_world(5, 40, 30);  // reuse must not leak state
  simulate({&other.prediction, &other.truth, other.start, other.goal}, *a, o);
  const auto ra2 = simulate(p, *a, o);
  const auto rb = simulate(p, *b, o);
  for (const auto* r : {&ra2, &rb}) {
    EXPECT_EQ(r->path, ra.path);
    EXPECT_EQ(r->steps, ra.steps);
    EXPECT_EQ(r->replans, ra.replans);
    EXPECT_EQ(r->tree_resets, ra.tree_resets);
    EXPECT_EQ(r->expanded, ra.expanded);
    EXPECT_EQ(r->cells_revealed, ra.cells_revealed);
    EXPECT_EQ(r->failure, ra.failure);
  }
}

// The memory budget of issue 6: at most 32 bytes a cell over a whole traverse (the peak: buffers
// only grow). The lower bound keeps the count honest: every replanner holds at least one double
// of cost-to-goal and one of edge cost per cell.
TEST_P(EveryReplanner, WorkspaceWithin32BytesPerCell) {
  const auto world = testing_support::random_world(7, 150, 120);
  SimulationOptions o;
  o.sensor_radius = 10;
  o.sensor_rays = 180;
  auto planner = make();
  simulate({&world.prediction, &world.truth, world.start, world.goal}, *planner, o);
  const double per_cell = static_cast<double>(planner->workspace_bytes()) / static_cast<double>(world.truth.size());
  EXPECT_LE(per_cell, 32.0);
  EXPECT_GE(per_cell, 16.0);
}

TEST_P(EveryReplanner, BadProblemsAreInputErrors) {
  Map m = open_map(8, 8);
  core::BinaryGrid small(4, 4, 1);
  auto planner = make();
  EXPECT_THROW(simulate({nullptr, &m.truth, {0, 0}, {1, 1}}, *planner), core::InputError);
  EXPECT_THROW(simulate({&m.prediction, &small, {0, 0}, {1, 1}}, *planner), core::InputError);
  EXPECT_THROW(simulate({&m.prediction, &m.truth, {0, 8}, {1, 1}}, *planner), core::InputError);
  EXPECT_THROW(simulate({&m.prediction, &m.truth, {0, 0}, {-1, 1}}, *planner), core::InputError);
  m.truth[{0, 0}] = 0;
  EXPECT_THROW(simulate({&m.prediction, &m.truth, {0, 0}, {5, 5}}, *planner), core::InputError);
  SimulationOptions o;
  o.sensor_rays = 0;
  EXPECT_THROW(simulate({&m.prediction, &m.truth, {1, 1}, {5, 5}}, *planner, o), core::InputError);
}

INSTANTIATE_TEST_SUITE_P(
    Replanners, EveryReplanner,
    ::testing::Values(Named{"dstarlite", "dstarlite", {{"check_invariants", true}}},
                      Named{"dstarlite_threshold", "dstarlite", {{"belief", "threshold"}}},
                      Named{"dstarlite_both_cells", "dstarlite", {{"link_cost", "both_cells"}, {"check_invariants", true}}},
                      Named{"rrastar", "rrastar", nlohmann::json::object()},
                      Named{"urdstar", "urdstar", nlohmann::json::object()},
                      Named{"urdstar_authors", "urdstar", {{"heuristic", "authors"}}},
                      Named{"urdstar_admissible", "urdstar",
                            {{"heuristic", "euclidean"}, {"diagonal_step", std::sqrt(2.0)}, {"check_invariants", true}}}),
    [](const ::testing::TestParamInfo<Named>& info) { return std::string(info.param.label); });

// Every replanner driven by hand: obstacles revealed, then revealed to be free again.
TEST_P(EveryReplanner, ObstaclesAddedThenRemovedMatchTheOracle) {
  const bool urd = std::string(GetParam().planner) == "urdstar";
  // URD*'s own heuristics are inconsistent: its plan must be valid, but need not be optimal.
  const bool exact = !urd || GetParam().overrides.value("heuristic", "") == "euclidean";
  const auto kind = urd ? testing_support::OracleCost::urd_admissible : testing_support::OracleCost::length;
  core::ProbabilityGrid pred(20, 14, 1.0f);
  BeliefMap belief(pred, {BeliefKind::free, 0.5f});
  auto planner = make();
  const Cell start{1, 7}, goal{18, 7};
  planner->initialise(belief, start, goal);
  const auto check = [&](Cell robot) {
    const auto path = planner->current_path();
    ASSERT_FALSE(path.empty());
    EXPECT_EQ(path.front(), robot);
    EXPECT_EQ(path.back(), goal);
    EXPECT_TRUE(std::isfinite(testing_support::belief_path_cost(belief, kind, path)));
    if (!exact) return;
    const double expected = testing_support::belief_distance(belief, kind, robot, goal);
    EXPECT_NEAR(planner->current_cost(), expected, 1e-9);
    EXPECT_NEAR(testing_support::belief_path_cost(belief, kind, path), expected, 1e-9);
  };
  check(start);
  std::vector<std::uint32_t> changed;
  for (int y = 2; y < 14; ++y) {
    changed.push_back(static_cast<std::uint32_t>(y * 20 + 9));
    belief.reveal(changed.back(), false);
  }
  planner->move_to({2, 7});
  planner->update(changed);
  check({2, 7});
  for (const auto i : changed) belief.reveal(i, true);
  planner->move_to({3, 7});
  planner->update(changed);
  check({3, 7});
}

TEST(UrdStar, GammaGrowsEveryTenReplansWithoutResetAndTheTreeResetsOnOscillation) {
  core::ProbabilityGrid pred(30, 30, 0.7f);
  BeliefMap belief(pred, {BeliefKind::probability, 0.5f});
  UrdStar urd;
  urd.initialise(belief, {2, 2}, {27, 27});
  EXPECT_DOUBLE_EQ(urd.gamma(), std::sqrt(2.0));
  std::vector<std::uint32_t> changed(1);
  for (int k = 0; k < 10; ++k) {
    changed[0] = static_cast<std::uint32_t>(29 * 30 + k);  // far corner cells
    belief.reveal(changed[0], true);
    urd.update(changed);
  }
  EXPECT_DOUBLE_EQ(urd.gamma(), std::sqrt(2.0) + 1.2);
  EXPECT_EQ(urd.tree_resets(), 0u);
  // A-B-A-B: the robot is oscillating; the next update resets the tree.
  for (const Cell c : {Cell{3, 3}, Cell{4, 4}, Cell{3, 3}, Cell{4, 4}}) {
    urd.move_to(c);
    urd.update({});
  }
  EXPECT_EQ(urd.tree_resets(), 1u);
  // Nine more replans make 20: gamma falls, because the tree was reset since it last changed.
  for (int k = 10; k < 19; ++k) {
    changed[0] = static_cast<std::uint32_t>(29 * 30 + k);
    belief.reveal(changed[0], true);
    urd.update(changed);
  }
  EXPECT_DOUBLE_EQ(urd.gamma(), (std::sqrt(2.0) + 1.2) / 1.7);
  ASSERT_TRUE(urd.next_step().has_value());
  EXPECT_EQ(urd.current_path().back(), Cell({27, 27}));
}

TEST(UrdStar, DefaultSettingsReachTheGoalOnSolvableRandomWorlds) {
  int solvable = 0, reached = 0;
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    const auto world = testing_support::random_world(seed, 40, 30);
    if (!testing_support::truth_reachable(world)) continue;
    ++solvable;
    auto urd = make_replanner("urdstar");
    SimulationOptions o;
    o.sensor_radius = 6;
    o.sensor_rays = 100;
    const auto r = simulate({&world.prediction, &world.truth, world.start, world.goal}, *urd, o);
    if (r.reached_goal) ++reached;
    else ADD_FAILURE() << "seed " << seed << ": " << r.failure << " after " << r.steps << " steps, " << r.tree_resets << " resets";
  }
  EXPECT_GT(solvable, 10);
  EXPECT_EQ(reached, solvable);
}

}  // namespace
}  // namespace urabench::replanning
