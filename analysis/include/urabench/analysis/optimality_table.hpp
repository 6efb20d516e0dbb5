#pragma once
// The table of benchmarks with known optima (MovingAI scenarios): per map and planner, how often
// the planner solved a scenario, how far its costs lie above the optimal lengths, and how many
// results of an optimal planner failed the optimality check. Computed from records only.
#include <string>
#include <vector>

#include "urabench/analysis/record.hpp"

namespace urabench::analysis {

struct OptimalityRow {
  std::string dataset, map, planner;
  std::size_t problems = 0;  // records with an optimal length (errors excluded)
  std::size_t solved = 0;    // reached the goal
  std::size_t optimal = 0;   // solved with |cost - optimal length| <= the scenario's tolerance
  std::size_t check_failures = 0;  // records with an optimality_failure
  std::size_t errors = 0;
  // cost / optimal length - 1 over the solved scenarios with a positive optimal length
  double mean_suboptimality = 0.0, max_suboptimality = 0.0;
  double mean_expanded = 0.0;
};

// One row per (dataset, map, planner) over the records that carry an optimal length, sorted.
std::vector<OptimalityRow> summarize_optimality(const std::vector<Record>& records);

std::string optimality_markdown(const std::vector<OptimalityRow>& rows);
std::string optimality_latex(const std::vector<OptimalityRow>& rows);
std::string optimality_csv(const std::vector<OptimalityRow>& rows);

}  // namespace urabench::analysis
