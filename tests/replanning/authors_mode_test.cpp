// The replanners' authors' modes against the authors' own runs (authors_reference.hpp): on the MRD
// problem 23429080_15 / 0 with the paper's sensor (radius 100, 500 rays), the same number of robot
// moves and the same traversed length within 1 %; where the match is not exact the reason is
// written next to the test (docs/deviations.md has the closest match reached).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <tuple>
#include <utility>
#include <vector>
#include <iomanip>
#include <iostream>

#include "authors_reference.hpp"
#include "urabench/analysis/metrics.hpp"
#include "urabench/core/error.hpp"
#include "urabench/replanning/dstar_lite_core.hpp"
#include "urabench/replanning/edge_costs.hpp"
#include "urabench/replanning/ray_cast_sensor.hpp"
#include "urabench/replanning/registry.hpp"
#include "urabench/replanning/simulate.hpp"

namespace urabench::replanning {
namespace {

using urabench::testing::kDynamicGoal;
using urabench::testing::kDynamicStart;

struct Traverse {
  ReplanningResult result;
  double length = 0.0;
  std::size_t first_difference = 0;  // first trajectory index where urabench and the authors differ
};

Traverse run(const urabench::testing::AuthorsProblem& p, const std::string& planner, const nlohmann::json& params,
             const std::vector<core::Cell>& authors_path, SimulationOptions options = {}) {
  auto replanner = make_replanner(planner, params);
  const ReplanningProblem problem{&p.probability, &p.truth, p.start, p.goal};
  Traverse t{simulate(problem, *replanner, options), 0.0, 0};
  t.length = analysis::measure_path(t.result.path, t.result.reached_goal, p.start, p.goal, &p.truth).path_length;
  const auto& ours = t.result.path;
  while (t.first_difference < std::min(ours.size(), authors_path.size()) &&
         ours[t.first_difference] == authors_path[t.first_difference]) {
    ++t.first_difference;
  }
  return t;
}

void report(const char* what, const Traverse& t, const nlohmann::json& ref, std::size_t authors_cells) {
  std::cout << std::setprecision(9) << what << ": urabench " << t.result.path.size() << " cells, length " << t.length << ", replans "
            << t.result.replans << ", expanded " << t.result.expanded << "; authors " << authors_cells
            << " cells, length " << ref.at("path_length").get<double>() << ", replans " << ref.at("replans")
            << "; same trajectory for the first " << t.first_difference << " cells\n";
}

// Where the two trajectories part: a few cells either side of the first difference, printed
// with the report so that a failing match shows where to look.
void show_divergence(const Traverse& t, const std::vector<core::Cell>& authors_path, const core::BinaryGrid& truth) {
  const std::size_t k = t.first_difference, from = k > 3 ? k - 3 : 0;
  for (std::size_t i = from; i < k + 8 && (i < t.result.path.size() || i < authors_path.size()); ++i) {
    const auto cell = [&](const std::vector<core::Cell>& path) {
      if (i >= path.size()) return std::string("-");
      return "(" + std::to_string(path[i].x) + ", " + std::to_string(path[i].y) + (truth[path[i]] ? ")" : ") obstacle");
    };
    std::cout << "  " << i << ": urabench " << cell(t.result.path) << ", authors " << cell(authors_path) << "\n";
  }
}

// The authors' D* Lite (DLITE.py): diagonal moves cost 2, rhs becomes infinity after an obstacle,
// Euclidean heuristic, ties between moves in their neighbour order, and a move costs infinity
// when either of its cells is a known obstacle (linkCostGrabber tests both).
const nlohmann::json kDStarLiteAuthors = {{"diagonal_cost", 2.0},
                                          {"rhs_after_obstacle", "infinity"},
                                          {"heuristic", "euclidean"},
                                          {"tie_breaking", "authors"},
                                          {"link_cost", "both_cells"}};

// The authors' D* Lite cast 300 rays (DLITE.py castRays), in their pattern.
SimulationOptions authors_sensor(int rays) {
  SimulationOptions o;
  o.sensor_rays = rays;
  o.sensor_pattern = RayPattern::authors;
  return o;
}

// Reached: their trajectory cell for cell (514 cells, length 518.385) and their 453 replans
// (moves at which the sensor revealed an obstacle, as urabench counts them).
TEST(AuthorsMode, DStarLiteMatchesTheAuthorsTraverse) {
  URABENCH_REQUIRE_AUTHORS(p, "23429080_15", kDynamicStart, kDynamicGoal);
  const auto ref = urabench::testing::load_authors_output("23429080_15", "dynamic", "DLITE");
  const auto ref_path = urabench::testing::load_authors_path("23429080_15", "dynamic", "DLITE");
  ASSERT_TRUE(ref && ref_path) << "DLITE_0.json missing beside probability.npy";
  ASSERT_TRUE(ref->at("success").get<bool>());

  const Traverse t = run(p, "dstarlite", kDStarLiteAuthors, *ref_path, authors_sensor(300));
  report("dstarlite authors", t, *ref, ref_path->size());
  show_divergence(t, *ref_path, p.truth);
  ASSERT_TRUE(t.result.reached_goal) << t.result.failure;
  // The authors' trajectory lists every cell the robot stood on, start included.
  ASSERT_EQ(ref_path->size(), ref->at("path_cells").get<std::size_t>());
  EXPECT_EQ(t.result.path, *ref_path);
  EXPECT_NEAR(t.length, ref->at("path_length").get<double>(), 1e-6);
  EXPECT_EQ(t.result.replans, ref->at("replans").get<std::uint64_t>());

  // Their heap's (x, y) order of equal keys changes nothing here.
  nlohmann::json xy = kDStarLiteAuthors;
  xy["queue_order"] = "xy";
  const Traverse t_xy = run(p, "dstarlite", xy, *ref_path, authors_sensor(300));
  EXPECT_EQ(t_xy.result.path, t.result.path);
  EXPECT_EQ(t_xy.result.expanded, t.result.expanded);
}

// The match needs link_cost = "both_cells" together with their rhs defect: without it the run
// parts at cell 258 (the closest match before, 520 cells), and with D* Lite's rhs the link cost
// changes no trajectory (nothing enters an obstacle either way), only the expansions.
TEST(AuthorsMode, DStarLiteMatchNeedsBothCellLinkCostsWithTheirRhsDefect) {
  URABENCH_REQUIRE_AUTHORS(p, "23429080_15", kDynamicStart, kDynamicGoal);
  const auto ref_path = urabench::testing::load_authors_path("23429080_15", "dynamic", "DLITE");
  ASSERT_TRUE(ref_path);
  nlohmann::json entered = kDStarLiteAuthors;
  entered["link_cost"] = "entered_cell";
  const Traverse t = run(p, "dstarlite", entered, *ref_path, authors_sensor(300));
  ASSERT_TRUE(t.result.reached_goal) << t.result.failure;
  EXPECT_NE(t.result.path, *ref_path);
  EXPECT_LT(t.first_difference, ref_path->size());

  nlohmann::json exact = kDStarLiteAuthors, exact_entered = entered;
  exact["rhs_after_obstacle"] = exact_entered["rhs_after_obstacle"] = "best_successor";
  const Traverse both = run(p, "dstarlite", exact, *ref_path, authors_sensor(300));
  const Traverse one = run(p, "dstarlite", exact_entered, *ref_path, authors_sensor(300));
  ASSERT_TRUE(both.result.reached_goal && one.result.reached_goal);
  EXPECT_EQ(both.result.path, one.result.path);
  EXPECT_NE(both.result.path, *ref_path);
}

// The paper's reading stays far from it: the check above can fail.
TEST(AuthorsMode, DStarLitePaperReadingDiffersFromTheAuthors) {
  URABENCH_REQUIRE_AUTHORS(p, "23429080_15", kDynamicStart, kDynamicGoal);
  const auto ref = urabench::testing::load_authors_output("23429080_15", "dynamic", "DLITE");
  const auto ref_path = urabench::testing::load_authors_path("23429080_15", "dynamic", "DLITE");
  ASSERT_TRUE(ref && ref_path);
  const Traverse t = run(p, "dstarlite", nlohmann::json::object(), *ref_path);
  report("dstarlite paper", t, *ref, ref_path->size());
  EXPECT_GT(std::abs(t.length - ref->at("path_length").get<double>()), 0.01 * ref->at("path_length").get<double>());
}

TEST(AuthorsMode, DStarLiteSwitchesAreCheckedAndRecorded) {
  EXPECT_THROW(make_replanner("dstarlite", {{"diagonal_cost", 0.5}}), core::InputError);
  EXPECT_THROW(make_replanner("dstarlite", {{"rhs_after_obstacle", "zero"}}), core::InputError);
  EXPECT_THROW(make_replanner("dstarlite", {{"tie_breaking", "random"}}), core::InputError);
  EXPECT_THROW(make_replanner("dstarlite", {{"queue_order", "yx"}}), core::InputError);
  EXPECT_THROW(make_replanner("dstarlite", {{"link_cost", "exit_cell"}}), core::InputError);
  EXPECT_THROW(make_replanner("urdstar", {{"queue_order", "yx"}}), core::InputError);
  EXPECT_EQ(make_replanner("dstarlite", {{"queue_order", "xy"}})->parameters().at("queue_order"), "xy");
  EXPECT_EQ(make_replanner("urdstar", {{"queue_order", "xy"}})->parameters().at("queue_order"), "xy");
  const auto params = make_replanner("dstarlite", kDStarLiteAuthors)->parameters();
  EXPECT_EQ(params.at("diagonal_cost").get<double>(), 2.0);
  EXPECT_EQ(params.at("rhs_after_obstacle"), "infinity");
  EXPECT_EQ(params.at("tie_breaking"), "authors");
  EXPECT_EQ(params.at("link_cost"), "both_cells");
  const auto defaults = make_replanner("dstarlite")->parameters();
  EXPECT_EQ(defaults.at("diagonal_cost").get<double>(), std::sqrt(2.0));
  EXPECT_EQ(defaults.at("rhs_after_obstacle"), "best_successor");
  EXPECT_EQ(defaults.at("queue_order"), "cell_index");
  EXPECT_EQ(defaults.at("link_cost"), "entered_cell");
}

// The authors' RRA* (RRA.py): diagonal moves cost 1 (linkCostGrabber), repairs only when the next
// cell of its path is a sensed obstacle, only f taken from a better parent, Euclidean keys.
const nlohmann::json kRraStarAuthors = {
    {"diagonal_cost", 1.0}, {"repair", "next_blocked"}, {"better_parent", "f_only"}, {"heuristic", "euclidean"},
    {"tie_breaking", "authors"}};

// Their trajectory lists the robot cell again after every repair (the cell it stood on when the
// next cell turned out blocked): its moves are the steps between different cells.
std::size_t moves_of(const std::vector<core::Cell>& trajectory) {
  std::size_t moves = 0;
  for (std::size_t i = 1; i < trajectory.size(); ++i) moves += trajectory[i] != trajectory[i - 1] ? 1 : 0;
  return moves;
}

std::vector<core::Cell> without_repeats(const std::vector<core::Cell>& trajectory) {
  std::vector<core::Cell> out;
  for (const core::Cell c : trajectory) {
    if (out.empty() || out.back() != c) out.push_back(c);
  }
  return out;
}

TEST(AuthorsMode, RraStarMatchesTheAuthorsTraverse) {
  URABENCH_REQUIRE_AUTHORS(p, "23429080_15", kDynamicStart, kDynamicGoal);
  const auto ref = urabench::testing::load_authors_output("23429080_15", "dynamic", "RRA");
  const auto ref_path = urabench::testing::load_authors_path("23429080_15", "dynamic", "RRA");
  ASSERT_TRUE(ref && ref_path) << "RRA_0.json missing beside probability.npy";
  ASSERT_TRUE(ref->at("success").get<bool>());
  ASSERT_EQ(ref_path->size(), ref->at("path_cells").get<std::size_t>());
  const std::vector<core::Cell> theirs = without_repeats(*ref_path);
  const double moves = static_cast<double>(moves_of(*ref_path)), length = ref->at("path_length").get<double>();
  // Every repeated cell is one repair: their replans.
  ASSERT_EQ(ref_path->size() - 1 - moves_of(*ref_path), ref->at("replans").get<std::size_t>());

  SimulationOptions o = authors_sensor(500);
  o.authors_counting = true;
  const Traverse t = run(p, "rrastar", kRraStarAuthors, theirs, o);
  report("rrastar authors", t, *ref, theirs.size());
  show_divergence(t, theirs, p.truth);
  ASSERT_TRUE(t.result.reached_goal) << t.result.failure;
  EXPECT_NEAR(static_cast<double>(t.result.steps), moves, 0.01 * moves);
  EXPECT_NEAR(t.length, length, 0.01 * length);
  // Reached: the same trajectory cell for cell, and their replan count as their repairs.
  EXPECT_EQ(t.first_difference, theirs.size());
  EXPECT_EQ(t.result.replans, ref->at("replans").get<std::uint64_t>());
  EXPECT_EQ(t.result.replans, t.result.repairs);
}

// Each switch on its own is not enough, and the paper's reading is far from their run: the check
// above can fail.
TEST(AuthorsMode, RraStarPaperReadingDiffersFromTheAuthors) {
  URABENCH_REQUIRE_AUTHORS(p, "23429080_15", kDynamicStart, kDynamicGoal);
  const auto ref = urabench::testing::load_authors_output("23429080_15", "dynamic", "RRA");
  const auto ref_path = urabench::testing::load_authors_path("23429080_15", "dynamic", "RRA");
  ASSERT_TRUE(ref && ref_path);
  const double length = ref->at("path_length").get<double>();
  for (const auto& params : {nlohmann::json::object(), nlohmann::json{{"diagonal_cost", 1.0}, {"heuristic", "euclidean"}},
                             nlohmann::json{{"repair", "next_blocked"}, {"heuristic", "euclidean"}}}) {
    const Traverse t = run(p, "rrastar", params, without_repeats(*ref_path), authors_sensor(500));
    report(("rrastar " + params.dump()).c_str(), t, *ref, without_repeats(*ref_path).size());
    EXPECT_GT(std::abs(t.length - length), 0.01 * length) << params.dump();
  }
  // Counted as urabench counts (moves at which the sensor changed a cell), their run makes 408
  // replans, not their 397 repairs.
  const Traverse t = run(p, "rrastar", kRraStarAuthors, without_repeats(*ref_path), authors_sensor(500));
  EXPECT_EQ(t.first_difference, without_repeats(*ref_path).size());
  EXPECT_NE(t.result.replans, ref->at("replans").get<std::uint64_t>());
}

TEST(AuthorsMode, RraStarSwitchesAreCheckedAndRecorded) {
  EXPECT_THROW(make_replanner("rrastar", {{"diagonal_cost", 0.5}}), core::InputError);
  EXPECT_THROW(make_replanner("rrastar", {{"repair", "never"}}), core::InputError);
  EXPECT_THROW(make_replanner("rrastar", {{"better_parent", "g_only"}}), core::InputError);
  const auto params = make_replanner("rrastar", kRraStarAuthors)->parameters();
  EXPECT_EQ(params.at("diagonal_cost").get<double>(), 1.0);
  EXPECT_EQ(params.at("repair"), "next_blocked");
  EXPECT_EQ(params.at("better_parent"), "f_only");
  const auto defaults = make_replanner("rrastar")->parameters();
  EXPECT_EQ(defaults.at("diagonal_cost").get<double>(), std::sqrt(2.0));
  EXPECT_EQ(defaults.at("repair"), "on_change");
  EXPECT_EQ(defaults.at("better_parent"), "g_and_parent");
  EXPECT_THROW(make_replanner("rrastar", {{"tie_breaking", "fifo"}}), core::InputError);
  EXPECT_EQ(make_replanner("rrastar", {{"tie_breaking", "authors"}})->parameters().at("tie_breaking"), "authors");
  EXPECT_EQ(defaults.at("tie_breaking"), "h");
}

// The authors' URD* (URD.py): their u(s) and gamma measured from the original start (or the last
// reset); their tree: eps never in the priority (8 passes from 6.2 in the first tree; their eps is
// never restored, so a tree rebuilt at a reset is one pass), every reached cell in the tree, a
// backward step charged with the robot-side cell's 1 - M; the tree taken as built (rhs = g,
// nothing queued); D* Lite repairs and the robot's moves on step costs only (1, 1.1, obstacles
// infinite), rhs to infinity after an obstacle, their keys and move order, no bound on
// re-expansions; resets on their two-step oscillation test only. Their sensor writes only
// obstacles, 500 rays.
const nlohmann::json kUrdStarAuthors = {
    {"heuristic", "authors"},          {"heuristic_origin", "start"},   {"stall_steps", 0},
    {"reset_rule", "authors"},         {"rhs_after_obstacle", "infinity"}, {"tie_breaking", "authors"},
    {"bounded_reexpansion", false},    {"tree_seed", "as_built"},       {"repair_costs", "steps"},
    {"tree_cells", "reached"},         {"tree_step_cost", "reached_cell"}, {"tree_passes", "authors"},
    {"tree_schedule", "first_tree"}};

SimulationOptions urd_authors_sensor() {
  SimulationOptions o = authors_sensor(500);
  o.sensor_obstacles_only = true;
  o.authors_counting = true;
  return o;
}

// Reached: their trajectory cell for cell (402 cells, length 461.061); 356 replans against their
// 355 (not explained; within 1 %).
TEST(AuthorsMode, UrdStarMatchesTheAuthorsTraverse) {
  URABENCH_REQUIRE_AUTHORS(p, "23429080_15", kDynamicStart, kDynamicGoal);
  const auto ref = urabench::testing::load_authors_output("23429080_15", "dynamic", "URD");
  const auto ref_path = urabench::testing::load_authors_path("23429080_15", "dynamic", "URD");
  ASSERT_TRUE(ref && ref_path) << "URD_0.json missing beside probability.npy";
  ASSERT_TRUE(ref->at("success").get<bool>());
  ASSERT_EQ(ref_path->size(), ref->at("path_cells").get<std::size_t>());
  const Traverse t = run(p, "urdstar", kUrdStarAuthors, *ref_path, urd_authors_sensor());
  report("urdstar authors", t, *ref, ref_path->size());
  show_divergence(t, *ref_path, p.truth);
  ASSERT_TRUE(t.result.reached_goal) << t.result.failure;
  EXPECT_EQ(t.result.path, *ref_path);
  EXPECT_NEAR(t.length, ref->at("path_length").get<double>(), 1e-6);
  const double replans = ref->at("replans").get<double>();
  EXPECT_NEAR(static_cast<double>(t.result.replans), replans, 0.01 * replans);
}

// Their pass schedule decides it: one pass in every tree (epsilon0 = 1, the closest match before)
// gives the same totals with 9 cells different; the 8 passes in every tree part after 197 cells.
TEST(AuthorsMode, UrdStarMatchNeedsTheirPassSchedule) {
  URABENCH_REQUIRE_AUTHORS(p, "23429080_15", kDynamicStart, kDynamicGoal);
  const auto ref = urabench::testing::load_authors_output("23429080_15", "dynamic", "URD");
  const auto ref_path = urabench::testing::load_authors_path("23429080_15", "dynamic", "URD");
  ASSERT_TRUE(ref && ref_path);
  nlohmann::json one_pass = kUrdStarAuthors, every_tree = kUrdStarAuthors;
  one_pass["tree_schedule"] = "every_tree";
  one_pass["epsilon0"] = 1.0;
  every_tree["tree_schedule"] = "every_tree";
  const Traverse one = run(p, "urdstar", one_pass, *ref_path, urd_authors_sensor());
  const Traverse eight = run(p, "urdstar", every_tree, *ref_path, urd_authors_sensor());
  report("urdstar one pass per tree", one, *ref, ref_path->size());
  report("urdstar 8 passes per tree", eight, *ref, ref_path->size());
  EXPECT_NE(one.result.path, *ref_path);
  EXPECT_NE(eight.result.path, *ref_path);
  EXPECT_LT(eight.first_difference, ref_path->size());
}

// The paper's reading, and the authors' mode with the paper's tree (real ARA* passes), stay far
// from their run: the check above can fail.
TEST(AuthorsMode, UrdStarPaperReadingDiffersFromTheAuthors) {
  URABENCH_REQUIRE_AUTHORS(p, "23429080_15", kDynamicStart, kDynamicGoal);
  const auto ref = urabench::testing::load_authors_output("23429080_15", "dynamic", "URD");
  const auto ref_path = urabench::testing::load_authors_path("23429080_15", "dynamic", "URD");
  ASSERT_TRUE(ref && ref_path);
  const double length = ref->at("path_length").get<double>();
  nlohmann::json ara_tree = kUrdStarAuthors;
  ara_tree["tree_passes"] = "ara";
  ara_tree["tree_schedule"] = "every_tree";
  for (const auto& [what, params, options] : {std::tuple{"paper", nlohmann::json::object(), SimulationOptions{}},
                                              std::tuple{"authors, ARA* tree", ara_tree, urd_authors_sensor()}}) {
    const Traverse t = run(p, "urdstar", params, *ref_path, options);
    report((std::string("urdstar ") + what).c_str(), t, *ref, ref_path->size());
    EXPECT_GT(std::abs(t.length - length), 0.01 * length) << what;
  }
}

TEST(AuthorsMode, UrdStarSwitchesAreCheckedAndRecorded) {
  for (const auto& [key, bad] : std::vector<std::pair<std::string, std::string>>{
           {"heuristic_origin", "goal"}, {"reset_rule", "never"}, {"tree_seed", "none"}, {"repair_costs", "free"},
           {"tree_passes", "many"}, {"tree_cells", "all"}, {"tree_step_cost", "both"}, {"rhs_after_obstacle", "zero"},
           {"tree_schedule", "once"}}) {
    EXPECT_THROW(make_replanner("urdstar", {{key, bad}}), core::InputError) << key;
  }
  EXPECT_THROW(make_replanner("urdstar", {{"repair_costs", "steps"}, {"straight_step", 2.0}}), core::InputError);
  const auto params = make_replanner("urdstar", kUrdStarAuthors)->parameters();
  for (const auto& [key, value] : kUrdStarAuthors.items()) EXPECT_EQ(params.at(key), value) << key;
  const auto defaults = make_replanner("urdstar")->parameters();
  EXPECT_EQ(defaults.at("heuristic_origin"), "robot");
  EXPECT_EQ(defaults.at("reset_rule"), "urabench");
  EXPECT_EQ(defaults.at("tree_seed"), "repaired");
  EXPECT_EQ(defaults.at("repair_costs"), "belief");
  EXPECT_EQ(defaults.at("tree_passes"), "ara");
  EXPECT_EQ(defaults.at("tree_schedule"), "every_tree");
  EXPECT_EQ(defaults.at("tree_cells"), "expanded");
  EXPECT_EQ(defaults.at("tree_step_cost"), "entered_cell");
}

// heuristic_origin = "start" (URD.py's kM update): k_m grows by h(origin, robot) at each batch of
// changes, where D* Lite adds h(last robot cell, robot). Euclidean distances 5 and 10 from (0, 0).
TEST(AuthorsMode, FixedHeuristicOriginAddsTheDistanceFromTheOriginToKm) {
  const core::ProbabilityGrid free_map(20, 20, 1.0f);
  const BeliefMap belief(free_map, {BeliefKind::free, 0.5f});
  EdgeCosts costs;
  costs.build(belief, CostModel{});
  for (const bool fixed : {false, true}) {
    DStarLiteCore core;
    core.set_fixed_origin(fixed);
    core.initialise(20, 20, {0, 0}, {19, 19}, &costs, ReplanHeuristic{.kind = ReplanHeuristic::Kind::euclidean, .goal = {19, 19}});
    core.compute_shortest_path();
    core.move_start({3, 4});
    core.begin_cost_changes();
    EXPECT_DOUBLE_EQ(core.km(), 5.0);
    core.move_start({6, 8});
    core.begin_cost_changes();
    EXPECT_DOUBLE_EQ(core.km(), fixed ? 15.0 : 10.0) << (fixed ? "fixed origin" : "robot");
  }
}

// sensor_writes = "obstacles": a free cell keeps its belief (and does not count as changed), an
// obstacle is written and blocked.
TEST(AuthorsMode, ObstaclesOnlySensorLeavesFreeCellsAlone) {
  const core::ProbabilityGrid half(11, 1, 0.5f);
  core::BinaryGrid truth(11, 1, 1);
  truth[core::Cell{8, 0}] = 0;
  BeliefMap belief(half, {BeliefKind::probability, 0.5f});
  std::vector<std::uint32_t> changed;
  RayCastSensor sensor(5, 1);
  sensor.set_obstacles_only(true);
  sensor.scan({5, 0}, truth, belief, changed);
  EXPECT_EQ(changed, std::vector<std::uint32_t>{8});
  EXPECT_TRUE(belief.blocked(8));
  EXPECT_EQ(belief.probability(6), 0.5f);
  EXPECT_EQ(belief.probability(7), 0.5f);
}

// The authors' ray pattern, worked by hand from their castRays/bresenham: 5 rays are numpy's
// linspace(0, 2 pi, 5) = 0, pi/2, pi, 3 pi/2, 2 pi. At 3 pi/2 the end x is int(5 + 3 cos(3 pi/2))
// = int(4.999999999999999) = 4, not 5, and at 2 pi the end y is int(5 + 3 sin(2 pi)) = 4: truncation,
// so those rays bend ((5, 4), (4, 3), (4, 2) and (6, 5), (7, 4), (8, 4)) where rounding keeps them straight.
TEST(AuthorsMode, AuthorsRayPatternCoversTheCellsTheirCodeCovers) {
  const core::ProbabilityGrid half(11, 11, 0.5f);
  const core::BinaryGrid free(11, 11, 1);
  BeliefMap belief(half, {BeliefKind::probability, 0.5f});
  std::vector<std::uint32_t> changed;
  const RayCastSensor sensor(3, 5, RayPattern::authors);
  sensor.scan({5, 5}, free, belief, changed);
  std::vector<core::Cell> seen;
  for (const std::uint32_t i : changed) seen.push_back({static_cast<int>(i % 11), static_cast<int>(i / 11)});
  std::sort(seen.begin(), seen.end(), [](core::Cell a, core::Cell b) { return std::pair{a.y, a.x} < std::pair{b.y, b.x}; });
  const std::vector<core::Cell> expected{{4, 2}, {4, 3}, {5, 4}, {7, 4}, {8, 4}, {2, 5}, {3, 5}, {4, 5},
                                         {5, 5}, {6, 5}, {7, 5}, {8, 5}, {5, 6}, {5, 7}, {5, 8}};
  EXPECT_EQ(seen, expected);
  EXPECT_EQ(parse_ray_pattern("authors"), RayPattern::authors);
  EXPECT_THROW(parse_ray_pattern("random"), core::InputError);
}

}  // namespace
}  // namespace urabench::replanning
