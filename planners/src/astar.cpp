#include "urabench/planners/astar.hpp"

#include <chrono>

#include "urabench/core/error.hpp"
#include "urabench/planners/params.hpp"

namespace urabench::planners {
namespace {

// Binary map: traversable iff M(s) >= threshold; entering a cell costs the step length.
struct ThresholdCost {
  const float* probability;
  float threshold;
  bool passable(std::uint32_t i) const { return probability[i] >= threshold; }
  double cost(std::uint32_t, double step_length) const { return step_length; }
  // best_first_search's hint: the map cells above and below t, which t's expansion will test.
  void prefetch_rows(std::uint32_t t, int width) const {
    const auto at = reinterpret_cast<std::uintptr_t>(probability) + std::uintptr_t{t} * sizeof(float);
    const auto row = static_cast<std::uintptr_t>(width) * sizeof(float);
    __builtin_prefetch(reinterpret_cast<const void*>(at - row));
    __builtin_prefetch(reinterpret_cast<const void*>(at + row));
  }
};

}  // namespace

AStar::AStar(std::string name, AStarParams params) : name_(std::move(name)), params_(params) {}

PlanResult AStar::plan(const PlanningProblem& problem) {
  validate_problem(problem);
  const auto t0 = std::chrono::steady_clock::now();
  const core::ProbabilityGrid& m = *problem.probability;
  const ThresholdCost model{m.data(), params_.threshold};
  const search::BestFirstOptions options{
      params_.weight, params_.corner_cutting ? core::CornerCutting::allowed : core::CornerCutting::forbidden,
      params_.heuristic != search::HeuristicKind::authors, params_.immediate_expansion};
  // f is monotone only with weight 1 and a consistent heuristic; the radix heap needs that.
  const bool monotone = options.consistent_heuristic && options.weight == 1.0;
  PlanResult result = search::with_heuristic(params_.heuristic, problem.goal, [&](const auto& h) {
    return monotone ? search::best_first_search(workspace_, open_.monotone, m.width(), m.height(), problem.start,
                                                problem.goal, model, h, options)
                    : search::best_first_search(workspace_, open_.general, m.width(), m.height(), problem.start,
                                                problem.goal, model, h, options);
  });
  result.stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

}  // namespace urabench::planners
