#pragma once
// `dstarlite`: D* Lite (Koenig & Likhachev 2002, optimised version, Fig. 4) as the paper's
// replanning baseline: backward search from the goal, 8-connected, a move costs its length
// (1 or sqrt(2); the authors' code used 2 for diagonals, a defect), blocked cells infinite. The
// belief starts all free, as the authors ran it.
#include <string>
#include <utility>
#include <vector>

#include "urabench/replanning/dstar_lite_core.hpp"
#include "urabench/replanning/param_fields.hpp"
#include "urabench/replanning/replanner.hpp"

namespace urabench::replanning {

struct DStarLiteParams {
  BeliefSpec belief{BeliefKind::free, 0.5f};
  ReplanHeuristic::Kind heuristic = ReplanHeuristic::Kind::octile;
  bool check_invariants = false;  // debug: verify the D* Lite invariants after every search (slow)
  // The authors' D* Lite, switchable (docs/deviations.md); each default is the paper's reading.
  // diagonal_cost: a diagonal move's cost, in [1, 2]; the authors' 2 (DLITE.py linkCostGrabber).
  double diagonal_cost = core::kSqrt2;
  // rhs_after_obstacle: "best_successor" (D* Lite) or "infinity" (the authors' defect,
  // DStarLiteCore::set_rhs_infinite_after_increase).
  bool rhs_infinite_after_obstacle = false;
  // tie_breaking: "urabench" or "authors" (ties between equally cheap robot moves in their
  // neighbour order, DStarLiteCore::set_authors_move_order).
  bool authors_ties = false;
  // queue_order: "cell_index" (equal keys leave the queue by cell index y * width + x) or "xy"
  // (the authors' heapq of ((k1, k2), (x, y)): the smaller x, then y;
  // DStarLiteCore::set_authors_queue_order). Not part of tie_breaking = "authors" (measured in
  // docs/deviations.md).
  bool xy_queue_order = false;
  // link_cost: "entered_cell" (a move costs what the cell entered costs; infinity into an
  // obstacle) or "both_cells" (the authors' linkCostGrabber: infinity also out of an obstacle;
  // DStarLiteCore::set_authors_link_costs). With rhs_after_obstacle = "infinity" it decides the
  // authors' trajectory; with D* Lite's rhs it changes only the expansions (docs/deviations.md).
  bool authors_link_costs = false;

  // Every parameter, declared once (planners/params.hpp).
  template <class V>
  void fields(V& v) {
    belief_fields(v, belief);
    heuristic_field(v, heuristic);
    v.param("check_invariants", check_invariants, "debug: verify D* Lite's invariants after every search (slow)");
    // sqrt(2) is a diagonal's length; the authors' D* Lite used 2 and their RRA* 1.
    v.param("diagonal_cost", diagonal_cost, core::closed(1.0, 2.0), "a diagonal move's cost (the authors': 2)");
    v.choice("rhs_after_obstacle", rhs_infinite_after_obstacle, {{"best_successor", false}, {"infinity", true}},
             "rhs of a cell next to a new obstacle: D* Lite's, or the authors' infinity");
    v.choice("tie_breaking", authors_ties, {{"urabench", false}, {"authors", true}},
             "ties between equally cheap moves: ours, or the authors' neighbour order");
    v.choice("queue_order", xy_queue_order, {{"cell_index", false}, {"xy", true}},
             "equal keys leave the queue by cell index, or by (x, y) as the authors' heapq");
    v.choice("link_cost", authors_link_costs, {{"entered_cell", false}, {"both_cells", true}},
             "a move costs what the entered cell costs, or infinity also out of an obstacle (the authors')");
  }
  nlohmann::json to_json() const { return planners::write_params(*this); }
  DStarLiteParams with(const nlohmann::json& overrides, const std::string& planner) const {
    return planners::read_params(*this, overrides, planner);
  }
};

class DStarLite final : public Replanner {
 public:
  explicit DStarLite(DStarLiteParams params = {}, std::string name = "dstarlite");

  std::string_view name() const override { return name_; }
  nlohmann::json parameters() const override { return params_.to_json(); }
  BeliefSpec belief_spec() const override { return params_.belief; }
  void initialise(const BeliefMap& belief, core::Cell start, core::Cell goal) override;
  void move_to(core::Cell robot) override { core_.move_start(robot); }
  void update(std::span<const std::uint32_t> changed) override;
  std::optional<core::Cell> next_step() const override { return core_.next_step(); }
  std::vector<core::Cell> current_path() const override { return core_.path(); }
  double current_cost() const override { return core_.start_cost(); }
  std::uint64_t expansions() const override { return core_.expanded() - expanded_before_; }

  const DStarLiteCore& core() const noexcept { return core_; }
  // g, rhs, queue, CLOSED/INCONS and the per-cell edge costs.
  std::size_t workspace_bytes() const override { return core_.bytes() + costs_.bytes(); }

 private:
  void search();

  std::string name_;
  DStarLiteParams params_;
  CostModel model_{};
  const BeliefMap* belief_ = nullptr;
  EdgeCosts costs_;
  DStarLiteCore core_;
  std::uint64_t expanded_before_ = 0;
  std::vector<std::pair<double, double>> old_costs_;  // update(), link_cost = "both_cells": one batch
};

}  // namespace urabench::replanning
