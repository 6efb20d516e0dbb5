#pragma once
// A* on the thresholded map (Hart, Nilsson & Raphael 1968), as the paper's baselines use it:
// a cell is traversable iff M(s) >= threshold (0.5 for "A*", 0.3 for "A**"), a move costs its
// length (1 or sqrt(2)). Also Dijkstra (zero heuristic) and weighted A* (weight > 1).
#include <string>

#include "urabench/core/param_range.hpp"
#include "urabench/planners/params.hpp"
#include "urabench/planners/planner.hpp"
#include "urabench/planners/search/best_first.hpp"
#include "urabench/planners/search/heuristics.hpp"

namespace urabench::planners {

struct AStarParams {
  float threshold = 0.5f;
  search::HeuristicKind heuristic = search::HeuristicKind::octile;
  double weight = 1.0;
  bool corner_cutting = true;  // the authors' code cuts corners (only the target cell is tested)
  // Immediate expansion of successors of equal f (search/best_first.hpp). Off, f-ties are broken
  // depth-first by the radix heap alone, which on MovingAI's maps expands what Warthog's ties to
  // larger g expand (docs/benchmarks.md). On by default: the paper's runs and the perf gate's
  // counters use it.
  bool immediate_expansion = true;

  // Every parameter, declared once (planners/params.hpp).
  template <class V>
  void fields(V& v) {
    v.param("threshold", threshold, core::closed(0.0f, 1.0f), "a cell is traversable iff M(s) >= threshold");
    v.named("heuristic", heuristic, [](search::HeuristicKind k) { return search::to_string(k); },
            search::parse_heuristic, "octile, euclidean, zero (Dijkstra) or authors (euclidean + 2 Chebyshev, inadmissible)");
    v.param("weight", weight, core::closed(1.0, 1e9), "weighted A*: f = g + weight * h (1: optimal)");
    v.param("corner_cutting", corner_cutting, "a diagonal move may pass a blocked side cell (false: MovingAI's rule)");
    v.param("immediate_expansion", immediate_expansion, "expand a successor of equal f at once, past the open list (false: f-ties depth-first through the heap)");
  }
  nlohmann::json to_json() const { return write_params(*this); }
  // Applies overrides (keys as in fields) on top of *this; throws core::InputError.
  AStarParams with(const nlohmann::json& overrides, const std::string& planner) const {
    return read_params(*this, overrides, planner);
  }
};

class AStar final : public StaticPlanner {
 public:
  AStar(std::string name, AStarParams params);
  std::string_view name() const override { return name_; }
  nlohmann::json parameters() const override { return params_.to_json(); }
  PlanResult plan(const PlanningProblem& problem) override;
  bool optimal() const override { return params_.weight == 1.0 && params_.heuristic != search::HeuristicKind::authors; }
  const AStarParams& params() const { return params_; }

 private:
  std::string name_;
  AStarParams params_;
  search::GridWorkspace workspace_;
  search::AStarOpenLists open_;
};

}  // namespace urabench::planners
