#include "urabench/replanning/urd_star.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>


namespace urabench::replanning {


UrdStarParams UrdStarParams::with(const nlohmann::json& overrides, const std::string& planner) const {
  UrdStarParams p = planners::read_params(*this, overrides, planner);
  // The step model's straight move costs 1 (CostModel::Kind::length), as the authors' does.
  if (p.repair_step_costs && p.straight_step != 1.0) {
    throw core::InputError(planner + ": repair_costs = \"steps\" needs straight_step = 1");
  }
  planners::check_ara_passes(p.tree.epsilon0, p.tree.epsilon_step, planner);
  return p;
}

UrdStar::UrdStar(UrdStarParams params, std::string name) : name_(std::move(name)), params_(params) {
  model_ = CostModel{CostModel::Kind::uncertainty, params_.straight_step, params_.diagonal_step};
}

ReplanHeuristic UrdStar::heuristic() const {
  return ReplanHeuristic{.kind = params_.heuristic, .goal = goal_, .gamma = gamma_, .u_offset = params_.u_offset};
}

void UrdStar::initialise(const BeliefMap& belief, core::Cell start, core::Cell goal) {
  belief_ = &belief;
  goal_ = goal;
  gamma_ = params_.gamma0;
  reset_since_gamma_change_ = false;
  replans_ = resets_ = tree_expanded_ = 0;
  moves_ = 0;
  last_three_.fill(start);
  core_base_ = core_.expanded();
  costs_.build(belief, model_);
  if (params_.repair_step_costs) {
    CostModel steps{CostModel::Kind::length};
    steps.length_diagonal = params_.diagonal_step;
    step_costs_.build(belief, steps);
  }
  build_tree(start);
}

void UrdStar::build_tree(core::Cell from, double km) {
  robot_ = from;
  visited_.assign(belief_->size(), false);  // n / 8 bytes, once per reset (each rebuilds a tree, O(n))
  visited_[static_cast<std::size_t>(from.y) * static_cast<std::size_t>(belief_->width()) + static_cast<std::size_t>(from.x)] = true;
  moves_without_new_cell_ = 0;
  recent_count_ = 0;
  core_.set_fixed_origin(params_.heuristic_from_start);
  core_.set_rhs_infinite_after_increase(params_.rhs_infinite_after_obstacle);
  core_.set_authors_move_order(params_.authors_ties);
  core_.set_authors_keys(params_.authors_ties);
  core_.set_authors_queue_order(params_.xy_queue_order);
  core_.initialise(belief_->width(), belief_->height(), from, goal_, params_.repair_step_costs ? &step_costs_ : &costs_,
                   heuristic());
  core_.set_bounded_reexpansion(params_.bounded_reexpansion);
  UraTreeParams tree = params_.tree;
  // tree_schedule = "first_tree": the schedule ran to its end in the first tree, so a tree rebuilt
  // at a reset is one pass at the last eps, 1.
  if (params_.schedule_first_tree_only && resets_ > 0) tree.epsilon0 = 1.0;
  tree_expanded_ += ura_.build(*belief_, costs_, from, goal_, tree, core_.lend_tree_workspace());
  core_.seed_from_tree(params_.tree_as_built);
  core_.set_km(km);
  search();  // Algorithm 3 line 5: ComputeShortestPath from the URA* tree
}

void UrdStar::search() {
  core_.compute_shortest_path();
  if (params_.check_invariants) {
    using K = ReplanHeuristic::Kind;
    const bool consistent = params_.heuristic == K::zero ||
                            (params_.heuristic == K::euclidean && params_.diagonal_step >= core::kSqrt2);
    const std::string violation = core_.check_invariants(consistent);
    if (!violation.empty()) throw std::logic_error(name_ + ": D* Lite invariant violated: " + violation);
  }
}

void UrdStar::move_to(core::Cell robot) {
  const auto i = static_cast<std::size_t>(robot.y) * static_cast<std::size_t>(belief_->width()) + static_cast<std::size_t>(robot.x);
  if (!visited_[i]) {
    visited_[i] = true;
    moves_without_new_cell_ = 0;
  } else {
    ++moves_without_new_cell_;
  }
  for (std::size_t k = 3; k > 0; --k) recent_[k] = recent_[k - 1];
  recent_[0] = robot;
  recent_count_ = std::min<std::uint32_t>(recent_count_ + 1, 4);
  robot_ = robot;
  ++moves_;
  last_three_ = {robot, last_three_[0], last_three_[1]};
  core_.move_start(robot);
}

std::size_t UrdStar::workspace_bytes() const {
  return core_.bytes() + ura_.bytes() + costs_.bytes() + step_costs_.bytes() + visited_.capacity() / 8;
}

bool UrdStar::stalled() const {
  if (params_.stall_steps > 0 && moves_without_new_cell_ >= params_.stall_steps) return true;
  if (params_.authors_reset_rule) {
    return params_.detect_oscillation && moves_ >= 3 && moves_ % 2 == 1 && last_three_[0] == last_three_[2];
  }
  return params_.detect_oscillation && recent_count_ == 4 && recent_[0] == recent_[2] && recent_[1] == recent_[3] &&
         recent_[0] != recent_[1];
}

void UrdStar::count_replan(bool sensor) {
  ++replans_;
  if (params_.authors_reset_rule && !sensor) return;
  if (params_.gamma_period == 0 || replans_ % params_.gamma_period != 0) return;
  gamma_ = reset_since_gamma_change_ ? gamma_ / params_.gamma_divisor : gamma_ + params_.gamma_increment;
  reset_since_gamma_change_ = false;
  core_.set_heuristic(heuristic());
}

void UrdStar::update(std::span<const std::uint32_t> changed) {
  if (!changed.empty()) {
    core_.begin_cost_changes();
    for (const std::uint32_t v : changed) {
      const auto [old_straight, old_diagonal] = costs_.refresh(*belief_, v);
      if (params_.repair_step_costs) {
        const auto [old_step_straight, old_step_diagonal] = step_costs_.refresh(*belief_, v);
        core_.cost_changed(v, old_step_straight, old_step_diagonal);
      } else {
        core_.cost_changed(v, old_straight, old_diagonal);
      }
    }
    count_replan(true);
    search();
  }
  if (stalled()) {
    ++resets_;
    reset_since_gamma_change_ = true;
    count_replan(false);
    build_tree(robot_, params_.authors_reset_rule ? core_.km() : 0.0);
  }
}

}  // namespace urabench::replanning
