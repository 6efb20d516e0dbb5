#pragma once
// `rrastar`: Rapidly Replanning A* (Ganganath, Cheng & Tse 2016). A* searches backward from the
// goal towards the robot; when sensing changes cells, the part of the search tree that depended on
// a cell that became more expensive (its subtree) is removed, the closed cells bordering the
// removed region and every cell that became cheaper are reopened, the open list is re-keyed for
// the robot's new position, and the search resumes instead of restarting. A better parent updates
// both g and the parent (the authors' code updated only f, a defect). With a consistent heuristic
// the resumed search stops when min f over OPEN >= g(robot), and then the parent chain from the
// robot is a shortest path in the belief.
#include <string>
#include <vector>

#include "urabench/planners/search/grid_workspace.hpp"
#include "urabench/planners/search/open_list.hpp"
#include "urabench/replanning/edge_costs.hpp"
#include "urabench/replanning/param_fields.hpp"
#include "urabench/replanning/replan_heuristic.hpp"
#include "urabench/replanning/replanner.hpp"
#include "urabench/replanning/search_tree.hpp"

namespace urabench::replanning {

struct RraStarParams {
  BeliefSpec belief{BeliefKind::free, 0.5f};  // the authors ran RRA* on an all-free belief
  ReplanHeuristic::Kind heuristic = ReplanHeuristic::Kind::octile;
  // The authors' RRA* (RRA.py), each switch on its own; the defaults are the paper's reading.
  // diagonal_cost: a diagonal move's cost, in [1, 2]; sqrt(2) is its length, the authors' 1
  // (their linkCostGrabber returns 1 for every free cell).
  double diagonal_cost = core::kSqrt2;
  // repair: "on_change" repairs the tree whenever the sensor changes a cell; "next_blocked" (the
  // authors') takes every sensed cost at once for later expansions but keeps following the
  // current path, and cuts the tree only below the next cell of the path when that cell is a
  // sensed obstacle (again, without moving, while the new path's next cell is one).
  bool repair_when_next_blocked = false;
  // better_parent: "g_and_parent" (the paper); "f_only" (the authors'): a cell already on OPEN
  // that finds a better parent takes the parent and the better f as its key, but keeps its g, so
  // its descendants are costed from the old g. The resumed search then stops when the robot cell
  // is taken off OPEN, as theirs does.
  bool f_only_better_parent = false;
  // tie_breaking: among equal f, "h" (the smaller h, then the cell index y * width + x) or
  // "authors" (RRA.py's heapq entries (f, (x, y)): the smaller x, then the smaller y).
  bool authors_ties = false;

  // Every parameter, declared once (planners/params.hpp).
  template <class V>
  void fields(V& v) {
    belief_fields(v, belief);
    heuristic_field(v, heuristic);
    v.param("diagonal_cost", diagonal_cost, core::closed(1.0, 2.0), "a diagonal move's cost (the authors': 1)");
    v.choice("repair", repair_when_next_blocked, {{"on_change", false}, {"next_blocked", true}},
             "repair the tree on every sensed change, or (the authors') when the next cell is blocked");
    v.choice("better_parent", f_only_better_parent, {{"g_and_parent", false}, {"f_only", true}},
             "a better parent updates g and the parent, or (the authors') only f");
    v.choice("tie_breaking", authors_ties, {{"h", false}, {"authors", true}},
             "among equal f: the smaller h, or the authors' smaller x then y");
  }
  nlohmann::json to_json() const { return planners::write_params(*this); }
  RraStarParams with(const nlohmann::json& overrides, const std::string& planner) const {
    return planners::read_params(*this, overrides, planner);
  }
};

class RraStar final : public Replanner {
 public:
  explicit RraStar(RraStarParams params = {}, std::string name = "rrastar");

  std::string_view name() const override { return name_; }
  nlohmann::json parameters() const override { return params_.to_json(); }
  BeliefSpec belief_spec() const override { return params_.belief; }
  void initialise(const BeliefMap& belief, core::Cell start, core::Cell goal) override;
  void move_to(core::Cell robot) override { robot_ = robot; }
  void update(std::span<const std::uint32_t> changed) override;
  std::optional<core::Cell> next_step() const override;
  std::vector<core::Cell> current_path() const override;
  double current_cost() const override { return g_[index(robot_)]; }
  std::uint64_t expansions() const override { return expanded_; }
  // Repairs of the tree since initialise (the authors' RRA* counts these as its replans).
  std::uint64_t repairs() const override { return repairs_; }
  std::uint64_t authors_replans(std::uint64_t, std::uint64_t) const override { return repairs_; }
  std::size_t workspace_bytes() const override;

 private:
  // The queue key of cell s = (x, y) with cost-to-come g and heuristic h, as tie_breaking says.
  planners::search::TotalFKey key_of(double g, double h, std::uint32_t s, int x, int y) const;
  std::uint32_t index(core::Cell c) const { return static_cast<std::uint32_t>(c.y * width_ + c.x); }
  planners::search::TotalFKey key(std::uint32_t s) const;
  void search();
  void reopen(std::uint32_t s);
  void cut_below(std::uint32_t v);
  // Reopens the closed cells around removed_, re-keys OPEN for the robot and searches; one repair.
  void resume();
  bool next_cell_blocked() const;

  std::string name_;
  RraStarParams params_;
  CostModel model_{};
  const BeliefMap* belief_ = nullptr;
  EdgeCosts costs_;
  int width_ = 0, height_ = 0;
  core::Cell robot_{}, goal_{};
  ReplanHeuristic h_{};
  std::vector<double> g_;
  planners::search::PositionArray heap_pos_;  // >= 0 open, kNotQueued unvisited, kClosed closed
  SearchTree tree_;                     // parent = next cell towards the goal
  // URA*'s queue (open_list.hpp): keys (f, h, cell id), so equal (f, h) pop by cell id, not by
  // the heap's layout (docs/benchmarks.md, "Design notes of the search headers").
  planners::search::OpenList open_;
  std::vector<std::uint32_t> removed_;  // reused buffer
  std::uint64_t expanded_ = 0;
  std::uint64_t repairs_ = 0;
};

}  // namespace urabench::replanning
