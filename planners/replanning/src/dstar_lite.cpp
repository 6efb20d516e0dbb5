#include "urabench/replanning/dstar_lite.hpp"

#include <stdexcept>

#include "params_support.hpp"

namespace urabench::replanning {

nlohmann::json DStarLiteParams::to_json() const {
  return {{"belief", to_string(belief.kind)},
          {"belief_threshold", belief.threshold},
          {"heuristic", to_string(heuristic)},
          {"check_invariants", check_invariants}};
}

DStarLiteParams DStarLiteParams::with(const nlohmann::json& overrides, const std::string& planner) const {
  DStarLiteParams p = *this;
  std::string belief_name = to_string(p.belief.kind), heuristic_name = to_string(p.heuristic);
  planners::ParamReader reader(overrides, planner);
  reader.read("belief", belief_name).read("belief_threshold", p.belief.threshold, detail::kBeliefThresholdRange).read("heuristic", heuristic_name)
      .read("check_invariants", p.check_invariants);
  reader.finish();
  detail::finish_belief(planner, belief_name, p.belief);
  p.heuristic = detail::finish_heuristic(planner, heuristic_name);
  return p;
}

DStarLite::DStarLite(DStarLiteParams params, std::string name) : name_(std::move(name)), params_(params) {}

void DStarLite::initialise(const BeliefMap& belief, core::Cell start, core::Cell goal) {
  belief_ = &belief;
  costs_.build(belief, model_);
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
