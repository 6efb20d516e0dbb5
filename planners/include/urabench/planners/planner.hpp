#pragma once
// The interface every static planner implements, and what a plan returns.
#include <cstdint>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "urabench/core/cell.hpp"
#include "urabench/core/grid.hpp"

namespace urabench::planners {

using core::Cell;

// Counters every planner reports. An expansion is a state taken off the open list and expanded
// (never a stale entry thrown away); a generation is a successor whose g-value was set or improved.
struct SearchStats {
  std::uint64_t expanded = 0;
  std::uint64_t generated = 0;
  std::uint64_t iterations = 0;  // sampling planners: iterations run
  std::uint64_t tree_size = 0;   // sampling planners: vertices in the tree
  double seconds = 0.0;
  std::size_t workspace_bytes = 0;
};

// One pass of an anytime planner (URA*): the suboptimality bound it ran with and what it found.
struct AnytimePass {
  double epsilon = 1.0;
  double cost = std::numeric_limits<double>::infinity();
  std::uint64_t expanded = 0;
  double seconds = 0.0;  // since the start of the plan
};

struct PlanningProblem {
  const core::ProbabilityGrid* probability = nullptr;  // M(s), the predicted traversability
  Cell start;
  Cell goal;
  std::uint64_t seed = 0;  // for planners that sample
};

struct PlanResult {
  std::vector<Cell> path;  // start ... goal, 8-connected cells; empty when no path was found
  bool reached_goal = false;
  double cost = std::numeric_limits<double>::infinity();  // in the planner's own cost model
  std::string failure;  // why no path was returned, empty on success
  SearchStats stats;
  std::vector<AnytimePass> passes;  // anytime planners only
  std::vector<Cell> first_path;     // anytime planners: the path of the first pass
};

// What every planner in the catalogue (catalogue.hpp) is, static planner or replanner, as
// ompl::base::Planner is for OMPL's: a name and the parameters in effect.
class PlannerBase {
 public:
  virtual ~PlannerBase() = default;
  virtual std::string_view name() const = 0;
  // The parameters in effect, as recorded with every result (and hashed into params_hash).
  virtual nlohmann::json parameters() const = 0;
};

class StaticPlanner : public PlannerBase {
 public:
  // Plans one problem. Throws core::InputError for a malformed problem (no grid, start or goal
  // outside it); a problem without a solution is a failed PlanResult, not an error.
  virtual PlanResult plan(const PlanningProblem& problem) = 0;
  // True when, with the parameters in effect, every path returned is a minimum-cost path of the
  // planner's own map and movement rule (Dijkstra; A* with weight 1 and an admissible heuristic).
  // Benchmarks with known optima check such planners' costs against them.
  virtual bool optimal() const { return false; }
};

// Throws core::InputError unless the problem has a grid and both end points lie inside it.
void validate_problem(const PlanningProblem& problem);

}  // namespace urabench::planners
