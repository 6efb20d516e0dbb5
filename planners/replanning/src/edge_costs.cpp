#include "urabench/replanning/edge_costs.hpp"

#include "urabench/core/neighbourhood.hpp"

namespace urabench::replanning {

std::pair<double, double> CostModel::enter_costs(const BeliefMap& belief, std::size_t i) const {
  if (belief.blocked(i)) return {kInfinity, kInfinity};
  if (kind == Kind::length) return {1.0, core::kSqrt2};
  const double risk = 1.0 - static_cast<double>(belief.probability(i));
  return {risk + straight_step, risk + diagonal_step};
}

void EdgeCosts::build(const BeliefMap& belief, const CostModel& model) {
  straight_.resize(belief.size());
  diagonal_.resize(belief.size());
  for (std::size_t i = 0; i < belief.size(); ++i) {
    const auto [s, d] = model.enter_costs(belief, i);
    straight_[i] = s;
    diagonal_[i] = d;
  }
}

std::pair<double, double> EdgeCosts::refresh(const BeliefMap& belief, const CostModel& model, std::size_t i) {
  const std::pair<double, double> old{straight_[i], diagonal_[i]};
  const auto [s, d] = model.enter_costs(belief, i);
  straight_[i] = s;
  diagonal_[i] = d;
  return old;
}

}  // namespace urabench::replanning
