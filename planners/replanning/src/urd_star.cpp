#include "urabench/replanning/urd_star.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "params_support.hpp"

namespace urabench::replanning {

nlohmann::json UrdStarParams::to_json() const {
  return {{"belief", to_string(belief.kind)},
          {"belief_threshold", belief.threshold},
          {"alpha", tree.alpha},
          {"epsilon0", tree.epsilon0},
          {"epsilon_step", tree.epsilon_step},
          {"straight_step", straight_step},
          {"diagonal_step", diagonal_step},
          {"heuristic", to_string(heuristic)},
          {"u_offset", u_offset},
          {"gamma0", gamma0},
          {"gamma_period", gamma_period},
          {"gamma_divisor", gamma_divisor},
          {"gamma_increment", gamma_increment},
          {"stall_steps", stall_steps},
          {"detect_oscillation", detect_oscillation},
          {"bounded_reexpansion", bounded_reexpansion},
          {"check_invariants", check_invariants}};
}

UrdStarParams UrdStarParams::with(const nlohmann::json& overrides, const std::string& planner) const {
  UrdStarParams p = *this;
  std::string belief_name = to_string(p.belief.kind), heuristic_name = to_string(p.heuristic);
  planners::ParamReader reader(overrides, planner);
  reader.read("belief", belief_name).read("belief_threshold", p.belief.threshold, detail::kBeliefThresholdRange)
      // As URA*'s; positive step terms keep every move's cost positive, which D* Lite needs.
      .read("alpha", p.tree.alpha, core::closed(-1e9, 1e9))
      .read("epsilon0", p.tree.epsilon0, core::closed(1.0, 1e9))
      .read("epsilon_step", p.tree.epsilon_step, core::above(0.0, 1e9))
      .read("straight_step", p.straight_step, core::above(0.0, 1e9))
      .read("diagonal_step", p.diagonal_step, core::above(0.0, 1e9))
      .read("heuristic", heuristic_name)
      .read("u_offset", p.u_offset, core::above(0.0, 1e9))
      .read("gamma0", p.gamma0, core::closed(0.0, 1e9))
      .read("gamma_period", p.gamma_period)  // any count: 0 never resets, n every n replans
      .read("gamma_divisor", p.gamma_divisor, core::above(0.0, 1e9))
      .read("gamma_increment", p.gamma_increment, core::closed(-1e9, 1e9))
      .read("stall_steps", p.stall_steps)  // any count: 0 disables
      .read("detect_oscillation", p.detect_oscillation).read("bounded_reexpansion", p.bounded_reexpansion)
      .read("check_invariants", p.check_invariants);
  reader.finish();
  detail::finish_belief(planner, belief_name, p.belief);
  p.heuristic = detail::finish_heuristic(planner, heuristic_name);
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
  core_base_ = core_.expanded();
  costs_.build(belief, model_);
  build_tree(start);
}

void UrdStar::build_tree(core::Cell from) {
  robot_ = from;
  visited_.assign(belief_->size(), false);  // n / 8 bytes, once per reset (each rebuilds a tree, O(n))
  visited_[static_cast<std::size_t>(from.y) * static_cast<std::size_t>(belief_->width()) + static_cast<std::size_t>(from.x)] = true;
  moves_without_new_cell_ = 0;
  recent_count_ = 0;
  core_.initialise(belief_->width(), belief_->height(), from, goal_, &costs_, heuristic());
  core_.set_bounded_reexpansion(params_.bounded_reexpansion);
  tree_expanded_ += ura_.build(*belief_, costs_, from, goal_, params_.tree, core_.lend_tree_workspace());
  core_.seed_from_tree();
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
  core_.move_start(robot);
}

std::size_t UrdStar::workspace_bytes() const {
  return core_.bytes() + ura_.bytes() + costs_.bytes() + visited_.capacity() / 8;
}

bool UrdStar::stalled() const {
  if (params_.stall_steps > 0 && moves_without_new_cell_ >= params_.stall_steps) return true;
  return params_.detect_oscillation && recent_count_ == 4 && recent_[0] == recent_[2] && recent_[1] == recent_[3] &&
         recent_[0] != recent_[1];
}

void UrdStar::count_replan() {
  ++replans_;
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
      core_.cost_changed(v, old_straight, old_diagonal);
    }
    count_replan();
    search();
  }
  if (stalled()) {
    ++resets_;
    reset_since_gamma_change_ = true;
    count_replan();
    build_tree(robot_);
  }
}

}  // namespace urabench::replanning
