#pragma once
// A* on the thresholded map (Hart, Nilsson & Raphael 1968), as the paper's baselines use it:
// a cell is traversable iff M(s) >= threshold (0.5 for "A*", 0.3 for "A**"), a move costs its
// length (1 or sqrt(2)). Also Dijkstra (zero heuristic) and weighted A* (weight > 1).
#include <string>

#include "urabench/planners/planner.hpp"
#include "urabench/planners/search/best_first.hpp"
#include "urabench/planners/search/heuristics.hpp"

namespace urabench::planners {

struct AStarParams {
  float threshold = 0.5f;
  search::HeuristicKind heuristic = search::HeuristicKind::octile;
  double weight = 1.0;
  bool corner_cutting = true;  // the authors' code cuts corners (only the target cell is tested)

  nlohmann::json to_json() const;
  // Applies overrides (keys: threshold, heuristic, weight, corner_cutting) on top of *this.
  AStarParams with(const nlohmann::json& overrides, const std::string& planner) const;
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
