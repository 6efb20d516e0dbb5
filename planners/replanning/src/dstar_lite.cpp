#include "urabench/replanning/dstar_lite.hpp"

#include <stdexcept>

#include "params_support.hpp"

namespace urabench::replanning {

nlohmann::json DStarLiteParams::to_json() const {
  return {{"belief", to_string(belief.kind)},
          {"belief_threshold", belief.threshold},
          {"heuristic", to_string(heuristic)},
          {"check_invariants", check_invariants},
          {"diagonal_cost", diagonal_cost},
          {"rhs_after_obstacle", rhs_infinite_after_obstacle ? "infinity" : "best_successor"},
          {"tie_breaking", authors_ties ? "authors" : "urabench"},
          {"queue_order", xy_queue_order ? "xy" : "cell_index"}};
}

DStarLiteParams DStarLiteParams::with(const nlohmann::json& overrides, const std::string& planner) const {
  DStarLiteParams p = *this;
  std::string belief_name = to_string(p.belief.kind), heuristic_name = to_string(p.heuristic);
  planners::ParamReader reader(overrides, planner);
  reader.read("belief", belief_name).read("belief_threshold", p.belief.threshold, detail::kBeliefThresholdRange).read("heuristic", heuristic_name)
      .read("check_invariants", p.check_invariants);
  std::string rhs_rule = p.rhs_infinite_after_obstacle ? "infinity" : "best_successor";
  std::string ties = p.authors_ties ? "authors" : "urabench";
  std::string queue_order = p.xy_queue_order ? "xy" : "cell_index";
  // A diagonal's cost: sqrt(2) is its length; the authors' D* Lite used 2 and their RRA* 1.
  reader.read("diagonal_cost", p.diagonal_cost, core::closed(1.0, 2.0))
      .read("rhs_after_obstacle", rhs_rule)
      .read("tie_breaking", ties)
      .read("queue_order", queue_order);
  reader.finish();
  p.rhs_infinite_after_obstacle = detail::finish_choice(planner, "rhs_after_obstacle", rhs_rule, "best_successor", "infinity");
  p.authors_ties = detail::finish_choice(planner, "tie_breaking", ties, "urabench", "authors");
  p.xy_queue_order = detail::finish_choice(planner, "queue_order", queue_order, "cell_index", "xy");
  detail::finish_belief(planner, belief_name, p.belief);
  p.heuristic = detail::finish_heuristic(planner, heuristic_name);
  return p;
}

DStarLite::DStarLite(DStarLiteParams params, std::string name) : name_(std::move(name)), params_(params) {}

void DStarLite::initialise(const BeliefMap& belief, core::Cell start, core::Cell goal) {
  belief_ = &belief;
  model_.length_diagonal = params_.diagonal_cost;
  costs_.build(belief, model_);
  core_.set_rhs_infinite_after_increase(params_.rhs_infinite_after_obstacle);
  core_.set_authors_move_order(params_.authors_ties);
  core_.set_authors_keys(params_.authors_ties);
  core_.set_authors_queue_order(params_.xy_queue_order);
  expanded_before_ = core_.expanded();
  core_.initialise(belief.width(), belief.height(), start, goal, &costs_, ReplanHeuristic{.kind = params_.heuristic, .goal = goal});
  search();
}

void DStarLite::update(std::span<const std::uint32_t> changed) {
  if (changed.empty()) return;
  core_.begin_cost_changes();
  for (const std::uint32_t v : changed) {
    const auto [old_straight, old_diagonal] = costs_.refresh(*belief_, v);
    core_.cost_changed(v, old_straight, old_diagonal);
  }
  search();
}

void DStarLite::search() {
  core_.compute_shortest_path();
  if (params_.check_invariants) {
    const std::string violation = core_.check_invariants();
    if (!violation.empty()) throw std::logic_error(name_ + ": D* Lite invariant violated: " + violation);
  }
}

}  // namespace urabench::replanning
