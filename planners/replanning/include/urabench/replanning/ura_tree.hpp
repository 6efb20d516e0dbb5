#pragma once
// URD*'s initial search tree (paper, Algorithm 3 line 2 "Initialize Tree with URA*"): a URA*-style
// backward search from the goal towards the robot on the current belief. Priority
// f(s) = g(s) + eps * (d(s, target) - alpha * M(s)) (paper, Algorithm 1) with the ARA* pass
// structure of Algorithm 2 (Likhachev et al. 2003) on the ARA* core (planners/search/ara_star.hpp):
// eps starts at epsilon0 and falls by epsilon_step per pass down to 1, by repeated subtraction
// (EpsilonDecrement::repeated, unlike URA*), each pass reusing OPEN and INCONS. Set epsilon0 = 1
// for a single pass. A pass ends when the target's own priority is the smallest (the ARA* test
// f(target) > min f(OPEN), with the same f for the target). Edge costs are URD*'s, from EdgeCosts,
// so the tree and every later D* Lite repair use one cost model.
//
// The search runs in the D* Lite core's per-cell arrays (DStarLiteCore::lend_tree_workspace): its
// g is the core's g, its queue index the core's, its CLOSED / INCONS / expanded flags the core's
// per-cell marks. Only OPEN and the INCONS list are the tree's own.
#include <cstdint>
#include <vector>

#include "urabench/planners/search/open_list.hpp"
#include "urabench/replanning/belief.hpp"
#include "urabench/replanning/dstar_lite_core.hpp"
#include "urabench/replanning/edge_costs.hpp"

namespace urabench::replanning {

struct UraTreeParams {
  double alpha = 1000.0;     // the authors' constant
  double epsilon0 = 6.2;     // the authors' first epsilon
  double epsilon_step = 0.8; // the authors' decrease per pass
  // The authors' URD.py Initialize, two switches (both true: the paper's reading):
  // epsilon_in_priority = false: eps only counts the passes down (8 from 6.2 by 0.8, as theirs),
  // every pass keys with eps = 1: g + d(s, target) - alpha M(s);
  bool epsilon_in_priority = true;
  // expanded_only = false: every cell the search reached keeps its g (the OPEN frontier too),
  // as their tree writes g and rhs when a cell is reached; true: only expanded cells.
  bool expanded_only = true;
  // charge_reached_cell = true (URD.py ImprovePath): a backward step from s to its neighbour q
  // costs (1 - M(q)) + step, the robot-side cell's, where the paper's cost is the cell entered
  // going forward, (1 - M(s)) + step. g(s) then includes s's own cost and not the goal's.
  bool charge_reached_cell = false;
};

class UraTreeSearch {
 public:
  // Leaves in ws.g the cost to the goal of every cell the search expanded, infinity elsewhere.
  // Returns the number of expansions (over all passes).
  std::uint64_t build(const BeliefMap& belief, const EdgeCosts& costs, core::Cell target, core::Cell goal,
                      const UraTreeParams& params, const DStarLiteCore::TreeWorkspace& ws);
  std::size_t bytes() const noexcept { return open_.capacity_bytes() + incons_.capacity() * sizeof(std::uint32_t); }

 private:
  planners::search::OpenList open_;
  std::vector<std::uint32_t> incons_;
};

}  // namespace urabench::replanning
