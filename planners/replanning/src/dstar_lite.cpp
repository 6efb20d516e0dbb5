#include "urabench/replanning/dstar_lite.hpp"

#include <stdexcept>
#include <utility>
#include <vector>


namespace urabench::replanning {



DStarLite::DStarLite(DStarLiteParams params, std::string name) : name_(std::move(name)), params_(params) {}

void DStarLite::initialise(const BeliefMap& belief, core::Cell start, core::Cell goal) {
  belief_ = &belief;
  model_.length_diagonal = params_.diagonal_cost;
  costs_.build(belief, model_);
  core_.set_rhs_infinite_after_increase(params_.rhs_infinite_after_obstacle);
  core_.set_authors_move_order(params_.authors_ties);
  core_.set_authors_keys(params_.authors_ties);
  core_.set_authors_queue_order(params_.xy_queue_order);
  core_.set_authors_link_costs(params_.authors_link_costs);
  expanded_before_ = core_.expanded();
  core_.initialise(belief.width(), belief.height(), start, goal, &costs_, ReplanHeuristic{.kind = params_.heuristic, .goal = goal});
  search();
}

void DStarLite::update(std::span<const std::uint32_t> changed) {
  if (changed.empty()) return;
  core_.begin_cost_changes();
  if (params_.authors_link_costs) {
    // The authors' scan writes the whole belief before their cost-change loop, so each change
    // already sees the other cells of its batch as obstacles (DStarLiteCore::set_authors_link_costs).
    old_costs_.clear();
    for (const std::uint32_t v : changed) old_costs_.push_back(costs_.refresh(*belief_, v));
    for (std::size_t k = 0; k < changed.size(); ++k) core_.cost_changed(changed[k], old_costs_[k].first, old_costs_[k].second);
    search();
    return;
  }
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
