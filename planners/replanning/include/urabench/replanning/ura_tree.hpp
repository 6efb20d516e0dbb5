#pragma once
// URD*'s initial search tree (paper, Algorithm 3 line 2 "Initialize Tree with URA*"): a URA*-style
// backward search from the goal towards the robot on the current belief. Priority
// f(s) = g(s) + eps * (d(s, target) - alpha * M(s)) (paper, Algorithm 1) with the ARA* pass
// structure of Algorithm 2 (Likhachev et al. 2003): eps starts at epsilon0 and falls by
// epsilon_step per pass down to 1, each pass reusing OPEN and INCONS. Set epsilon0 = 1 for a single
// pass. A pass ends when the target's own priority is the smallest (the ARA* test
// f(target) > min f(OPEN), with the same f for the target). Edge costs are URD*'s, from EdgeCosts,
// so the tree and every later D* Lite repair use one cost model.
#include <cstdint>
#include <vector>

#include "urabench/planners/search/grid_workspace.hpp"
#include "urabench/planners/search/indexed_heap.hpp"
#include "urabench/replanning/belief.hpp"
#include "urabench/replanning/edge_costs.hpp"

namespace urabench::replanning {

struct UraTreeParams {
  double alpha = 1000.0;     // the authors' constant
  double epsilon0 = 6.2;     // the authors' first epsilon
  double epsilon_step = 0.8; // the authors' decrease per pass
};

class UraTreeSearch {
 public:
  // Fills g_out (one value per cell): the cost to the goal of every cell the search expanded,
  // infinity elsewhere. Returns the number of expansions (over all passes).
  std::uint64_t build(const BeliefMap& belief, const EdgeCosts& costs, core::Cell target, core::Cell goal,
                      const UraTreeParams& params, std::vector<double>& g_out);

 private:
  planners::search::GridWorkspace ws_;
  // 4-ary, as URA*'s OPEN (planners::UraStar::OpenList).
  planners::search::IndexedHeap<planners::search::FKey, std::less<planners::search::FKey>, 4> open_;
  std::vector<std::uint32_t> closed_, incons_;
  std::vector<std::uint8_t> in_incons_, expanded_ever_;
};

}  // namespace urabench::replanning
