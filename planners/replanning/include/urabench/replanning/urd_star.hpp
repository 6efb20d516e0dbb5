#pragma once
// `urdstar`: the paper's URD* (Algorithms 3 and 4). The initial tree is a URA*-style backward
// search over the robot's belief (ura_tree.hpp), its g-values seed D* Lite, and every change the
// sensor reports is repaired with D* Lite (dstar_lite_core.hpp) under the URD* heuristic
// (replan_heuristic.hpp). The authors' additions are parameters with their values as defaults:
//  - gamma starts at sqrt(2); every gamma_period replans it is divided by gamma_divisor when the
//    tree was reset since the last change of gamma, else increased by gamma_increment;
//  - the tree is reset (rebuilt from scratch from the robot's cell) when the robot stops making
//    progress: stall_steps consecutive moves without a cell not visited since the last reset, or
//    a two-cell oscillation A-B-A-B;
//  - entering a cell costs (1 - M(target)) + 1 straight / + 1.1 diagonal; sensed obstacles are
//    infinite.
// The URD* heuristic is inconsistent in general, so the repaired plan need not be optimal, and
// plain D* Lite would re-expand states many times per search; by default the core bounds that
// with AD*'s CLOSED / INCONS rule (dstar_lite_core.hpp, docs/deviations.md). Its keys keep D* Lite's
// k_m, which is exact only for heuristics obeying the triangle inequality (not URD*'s: u(s)
// depends on s_start); with an inconsistent heuristic the keys only order the search. With
// heuristic = euclidean and diagonal_step >= sqrt(2) (every move costs at least its length) the
// heuristic is consistent and D* Lite's guarantee holds; the tests use that setting.
#include <array>
#include <string>
#include <vector>

#include "urabench/replanning/dstar_lite_core.hpp"
#include "urabench/replanning/param_fields.hpp"
#include "urabench/replanning/replanner.hpp"
#include "urabench/replanning/ura_tree.hpp"

namespace urabench::replanning {

struct UrdStarParams {
  BeliefSpec belief{BeliefKind::probability, 0.5f};
  UraTreeParams tree{};
  double straight_step = 1.0;
  double diagonal_step = 1.1;
  ReplanHeuristic::Kind heuristic = ReplanHeuristic::Kind::urd_paper;
  double u_offset = 0.7;  // authors' u(s) variant only
  double gamma0 = core::kSqrt2;
  std::uint32_t gamma_period = 10;
  double gamma_divisor = 1.7;
  double gamma_increment = 1.2;
  std::uint32_t stall_steps = 4;  // 0 disables
  bool detect_oscillation = true;
  // heuristic_origin: "robot" (the paper: h and u(s) measured from the robot's cell) or "start"
  // (the authors' URD.py: from the original start, or the robot's cell at the last tree reset;
  // DStarLiteCore::set_fixed_origin).
  bool heuristic_from_start = false;
  // As D* Lite's switches of the same names (dstar_lite.hpp): the authors' URD.py shares their
  // D* Lite's rhs-to-infinity repair and their key arithmetic and move order.
  bool rhs_infinite_after_obstacle = false;  // rhs_after_obstacle: "best_successor" or "infinity"
  bool authors_ties = false;                 // tie_breaking: "urabench" or "authors"
  bool xy_queue_order = false;               // queue_order: "cell_index" or "xy"
  // tree_seed: "repaired" (the paper's Algorithm 3 line 5: D* Lite's first search starts from
  // the URA* tree's g and makes it consistent) or "as_built" (URD.py: rhs = g, nothing queued;
  // DStarLiteCore::seed_from_tree).
  bool tree_as_built = false;
  // repair_costs: "belief" (every search uses the tree's cost, (1 - M(target)) + step) or "steps"
  // (URD.py: its D* Lite part and the robot's choice of move cost a move straight_step or
  // diagonal_step and a sensed obstacle infinity; only the tree uses 1 - M).
  bool repair_step_costs = false;
  // reset_rule: "urabench" (stall_steps, and an A-B-A-B oscillation when detect_oscillation; a
  // reset counts towards gamma_period like any replan; k_m restarts at 0) or "authors" (URD.py:
  // reset when the robot is back on the cell it left two moves ago after an odd number of moves
  // since the start - their two-step counter -, besides stall_steps; a reset is counted as a
  // replan but gamma changes only at sensor replans; k_m is carried over).
  bool authors_reset_rule = false;
  // tree_schedule: "every_tree" (each tree, the first and every one rebuilt at a reset, runs the
  // passes from epsilon0 down) or "first_tree" (URD.py: its eps is an attribute that the first
  // Initialize counts down from 6.2 to 0.6 and nothing restores, so every later tree is a single
  // pass; docs/deviations.md, "URD* initial tree").
  bool schedule_first_tree_only = false;
  // tree.epsilon_in_priority, tree.expanded_only and tree.charge_reached_cell (ura_tree.hpp)
  // are read as tree_passes ("ara" / "authors"), tree_cells ("expanded" / "reached") and
  // tree_step_cost ("entered_cell" / "reached_cell").
  // AD*'s rule against re-expansions under the inconsistent URD* heuristic (dstar_lite_core.hpp);
  // false gives plain D* Lite, which re-expands states up to tens of times (docs/deviations.md).
  bool bounded_reexpansion = true;
  bool check_invariants = false;  // debug: D* Lite invariants after every search (keys only when consistent)

  // Every parameter, declared once (planners/params.hpp): the tree's as alpha, epsilon0,
  // epsilon_step, tree_passes, tree_cells, tree_step_cost. Ranges as URA*'s; positive step terms
  // keep every move's cost positive, which D* Lite needs.
  template <class V>
  void fields(V& v) {
    belief_fields(v, belief);
    v.param("alpha", tree.alpha, core::closed(-1e9, 1e9), "the tree's URA* alpha: weight of M(s) in its heuristic");
    v.param("epsilon0", tree.epsilon0, core::closed(1.0, 1e9), "the tree's first ARA* inflation");
    v.param("epsilon_step", tree.epsilon_step, core::above(0.0, 1e9), "the tree's decrease of eps per pass");
    v.param("straight_step", straight_step, core::above(0.0, 1e9), "step term of a straight move");
    v.param("diagonal_step", diagonal_step, core::above(0.0, 1e9), "step term of a diagonal move");
    heuristic_field(v, heuristic);
    v.param("u_offset", u_offset, core::above(0.0, 1e9), "offset of u(s) (heuristic = authors only)");
    v.param("gamma0", gamma0, core::closed(0.0, 1e9), "initial gamma of the URD* heuristic");
    v.param("gamma_period", gamma_period, "gamma changes every this many replans (0: never)");
    v.param("gamma_divisor", gamma_divisor, core::above(0.0, 1e9), "gamma is divided by this after a reset");
    v.param("gamma_increment", gamma_increment, core::closed(-1e9, 1e9), "else gamma grows by this");
    v.param("stall_steps", stall_steps, "reset the tree after this many moves without a new cell (0: never)");
    v.param("detect_oscillation", detect_oscillation, "reset the tree on an A-B-A-B oscillation");
    v.param("bounded_reexpansion", bounded_reexpansion, "AD*'s CLOSED / INCONS rule (false: plain D* Lite)");
    v.param("check_invariants", check_invariants, "debug: D* Lite's invariants after every search (slow)");
    v.choice("heuristic_origin", heuristic_from_start, {{"robot", false}, {"start", true}},
             "h and u(s) from the robot's cell, or (the authors') from the start / last reset");
    v.choice("rhs_after_obstacle", rhs_infinite_after_obstacle, {{"best_successor", false}, {"infinity", true}},
             "rhs next to a new obstacle: D* Lite's, or the authors' infinity");
    v.choice("tie_breaking", authors_ties, {{"urabench", false}, {"authors", true}},
             "ties between equally cheap moves: ours, or the authors' neighbour order");
    v.choice("queue_order", xy_queue_order, {{"cell_index", false}, {"xy", true}},
             "equal keys leave the queue by cell index, or by (x, y) as the authors' heapq");
    v.choice("reset_rule", authors_reset_rule, {{"urabench", false}, {"authors", true}},
             "when the tree is reset: stalls and oscillations, or URD.py's two-step counter");
    v.choice("tree_seed", tree_as_built, {{"repaired", false}, {"as_built", true}},
             "D* Lite starts from the tree made consistent, or (URD.py) as built");
    v.choice("repair_costs", repair_step_costs, {{"belief", false}, {"steps", true}},
             "repairs cost moves by the belief, or (URD.py) by steps only (needs straight_step = 1)");
    v.choice("tree_passes", tree.epsilon_in_priority, {{"ara", true}, {"authors", false}},
             "the tree's passes as ARA*, or the authors' passes without eps in the key");
    v.choice("tree_schedule", schedule_first_tree_only, {{"every_tree", false}, {"first_tree", true}},
             "every tree runs the eps passes, or (the authors') only the first, later trees one pass");
    v.choice("tree_cells", tree.expanded_only, {{"expanded", true}, {"reached", false}},
             "the tree keeps expanded cells, or every cell reached");
    v.choice("tree_step_cost", tree.charge_reached_cell, {{"entered_cell", false}, {"reached_cell", true}},
             "a tree move costs the cell entered, or the cell reached (the authors')");
  }
  nlohmann::json to_json() const { return planners::write_params(*this); }
  // Applies overrides on top of *this; throws core::InputError.
  UrdStarParams with(const nlohmann::json& overrides, const std::string& planner) const;
};

class UrdStar final : public Replanner {
 public:
  explicit UrdStar(UrdStarParams params = {}, std::string name = "urdstar");

  std::string_view name() const override { return name_; }
  nlohmann::json parameters() const override { return params_.to_json(); }
  BeliefSpec belief_spec() const override { return params_.belief; }
  void initialise(const BeliefMap& belief, core::Cell start, core::Cell goal) override;
  void move_to(core::Cell robot) override;
  void update(std::span<const std::uint32_t> changed) override;
  std::optional<core::Cell> next_step() const override { return core_.next_step(); }
  std::vector<core::Cell> current_path() const override { return core_.path(); }
  double current_cost() const override { return core_.start_cost(); }
  std::uint64_t expansions() const override { return tree_expanded_ + core_.expanded() - core_base_; }
  std::uint64_t tree_resets() const override { return resets_; }
  // D* Lite's arrays (the tree borrows them), the tree's OPEN, the edge costs, the visited bits.
  std::size_t workspace_bytes() const override;

  double gamma() const noexcept { return gamma_; }
  const DStarLiteCore& core() const noexcept { return core_; }

 private:
  ReplanHeuristic heuristic() const;
  void build_tree(core::Cell from, double km = 0.0);  // km: D* Lite's k_m after the rebuild
  void search();
  bool stalled() const;
  void count_replan(bool sensor);  // sensor: a sensor replan, not a reset

  std::string name_;
  UrdStarParams params_;
  CostModel model_{};
  const BeliefMap* belief_ = nullptr;
  EdgeCosts costs_;
  EdgeCosts step_costs_;  // repair_costs = "steps" only: what the D* Lite core costs with
  UraTreeSearch ura_;  // runs in core_'s arrays
  DStarLiteCore core_;
  core::Cell goal_{}, robot_{};
  double gamma_ = core::kSqrt2;
  bool reset_since_gamma_change_ = false;
  std::uint64_t replans_ = 0, resets_ = 0, tree_expanded_ = 0, core_base_ = 0;
  // Progress detection: cells visited since the last reset (one bit a cell), the last four cells.
  std::vector<bool> visited_;
  std::uint32_t moves_without_new_cell_ = 0;
  std::array<core::Cell, 4> recent_{};
  std::uint32_t recent_count_ = 0;
  // reset_rule = "authors": moves since initialise and the cell two moves back (not cleared by resets).
  std::uint64_t moves_ = 0;
  std::array<core::Cell, 3> last_three_{};
};

}  // namespace urabench::replanning
