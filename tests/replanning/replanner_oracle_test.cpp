// After every replan, the replanner's plan from the robot to the goal costs exactly what a fresh
// Dijkstra (tests/support/oracles.hpp) finds on the current belief, with the costs written in the
// test. URD* is checked in its admissible setting: heuristic = euclidean and diagonal_step =
// sqrt(2), where every move costs at least its length, so the heuristic is consistent.
#include <gtest/gtest.h>

#include <cmath>

#include "replan_support.hpp"
#include "urabench/replanning/registry.hpp"
#include "urabench/replanning/simulate.hpp"

namespace urabench::replanning {
namespace {

using core::Cell;
using testing_support::OracleCost;

struct OracleCase {
  const char* label;
  const char* planner;
  nlohmann::json overrides;
  OracleCost cost;
};

void PrintTo(const OracleCase& c, std::ostream* os) { *os << c.label; }

class ReplannerOracle : public ::testing::TestWithParam<OracleCase> {};

TEST_P(ReplannerOracle, PlanCostEqualsDijkstraOnTheBeliefAfterEveryReplan) {
  const OracleCase& param = GetParam();
  std::uint64_t checks = 0, reached = 0, failed = 0, changed_plans = 0;
  for (std::uint64_t seed = 1; seed <= 150; ++seed) {
    const int w = 12 + static_cast<int>(seed % 19), h = 10 + static_cast<int>(seed % 13);
    const auto world = testing_support::random_world(seed, w, h);
    auto planner = make_replanner(param.planner, param.overrides);
    const ReplanningProblem problem{&world.prediction, &world.truth, world.start, world.goal};
    SimulationOptions options;
    options.sensor_radius = 2 + static_cast<int>(seed % 5);
    options.sensor_rays = 48;
    options.keep_final_belief = true;
    double last_cost = -1.0;
    options.on_replan = [&](const ReplanEvent& e) {
      const double expected = testing_support::belief_distance(e.belief, param.cost, e.robot, world.goal);
      const double cost = e.replanner.current_cost();
      const auto path = e.replanner.current_path();
      ++checks;
      if (cost != last_cost) ++changed_plans;
      last_cost = cost;
      if (!std::isfinite(expected)) {
        ASSERT_FALSE(std::isfinite(cost)) << "seed " << seed << " step " << e.step;
        ASSERT_TRUE(path.empty());
        ASSERT_FALSE(e.replanner.next_step().has_value());
        return;
      }
      ASSERT_NEAR(cost, expected, 1e-7 * (1.0 + expected)) << "seed " << seed << " step " << e.step << " path cost "
          << testing_support::belief_path_cost(e.belief, param.cost, path) << " robot " << e.robot.x << "," << e.robot.y
          << " goal " << world.goal.x << "," << world.goal.y << " len " << path.size();
      ASSERT_FALSE(path.empty()) << "seed " << seed << " step " << e.step;
      ASSERT_EQ(path.front(), e.robot);
      ASSERT_EQ(path.back(), world.goal);
      ASSERT_TRUE(path.size() == 1 || analysis::is_eight_connected(path));
      ASSERT_NEAR(testing_support::belief_path_cost(e.belief, param.cost, path), expected, 1e-7 * (1.0 + expected))
          << "seed " << seed << " step " << e.step;
    };
    const ReplanningResult r = simulate(problem, *planner, options);
    ASSERT_FALSE(::testing::Test::HasFatalFailure()) << "seed " << seed;
    ASSERT_EQ(r.path.front(), world.start);
    ASSERT_TRUE(r.path.size() == 1 || analysis::is_eight_connected(r.path));
    for (const Cell c : r.path) ASSERT_EQ(world.truth[c], 1) << "the robot drove into an obstacle";
    if (r.reached_goal) {
      ++reached;
      ASSERT_EQ(r.path.back(), world.goal);
    } else {
      ++failed;
      ASSERT_TRUE(r.final_belief.has_value());
      // The run gave up only because its belief had no path left.
      ASSERT_FALSE(std::isfinite(testing_support::belief_distance(*r.final_belief, param.cost, r.path.back(), world.goal)))
          << "seed " << seed << ": " << r.failure;
    }
    // With an all-free start, belief obstacles are true obstacles, so failing means no path exists.
    if (r.belief.kind == BeliefKind::free) {
      ASSERT_EQ(r.reached_goal, testing_support::truth_reachable(world)) << "seed " << seed;
    }
  }
  // The sample must exercise both outcomes and real repairs, or the test proves little.
  EXPECT_GT(reached, 10u);
  EXPECT_GT(failed, 2u);
  EXPECT_GT(changed_plans, 100u);
  EXPECT_GT(checks, 300u);
}

const nlohmann::json kUrdAdmissible = {{"heuristic", "euclidean"}, {"diagonal_step", std::sqrt(2.0)}, {"check_invariants", true}};

INSTANTIATE_TEST_SUITE_P(
    Replanners, ReplannerOracle,
    ::testing::Values(
        OracleCase{"dstarlite_free", "dstarlite", {{"check_invariants", true}}, OracleCost::length},
        OracleCase{"dstarlite_threshold", "dstarlite", {{"belief", "threshold"}, {"check_invariants", true}}, OracleCost::length},
        OracleCase{"dstarlite_euclidean", "dstarlite", {{"heuristic", "euclidean"}, {"check_invariants", true}}, OracleCost::length},
        // The authors' link costs (infinity also out of an obstacle) with D* Lite's rhs: the same
        // distances between free cells, so the same oracle; the threshold belief frees cells too.
        OracleCase{"dstarlite_both_cells", "dstarlite", {{"link_cost", "both_cells"}, {"check_invariants", true}}, OracleCost::length},
        OracleCase{"dstarlite_both_cells_threshold", "dstarlite",
                   {{"link_cost", "both_cells"}, {"belief", "threshold"}, {"check_invariants", true}}, OracleCost::length},
        OracleCase{"rrastar_free", "rrastar", nlohmann::json::object(), OracleCost::length},
        OracleCase{"rrastar_threshold", "rrastar", {{"belief", "threshold"}}, OracleCost::length},
        OracleCase{"urdstar_admissible_probability", "urdstar", kUrdAdmissible, OracleCost::urd_admissible},
        OracleCase{"urdstar_admissible_threshold", "urdstar",
                   {{"heuristic", "euclidean"}, {"diagonal_step", std::sqrt(2.0)}, {"check_invariants", true}, {"belief", "threshold"}},
                   OracleCost::urd_admissible},
        OracleCase{"urdstar_admissible_single_pass", "urdstar",
                   {{"heuristic", "euclidean"}, {"diagonal_step", std::sqrt(2.0)}, {"epsilon0", 1.0}, {"check_invariants", true}},
                   OracleCost::urd_admissible}),
    [](const ::testing::TestParamInfo<OracleCase>& info) { return std::string(info.param.label); });

}  // namespace
}  // namespace urabench::replanning
