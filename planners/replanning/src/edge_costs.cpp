#include "urabench/replanning/edge_costs.hpp"

namespace urabench::replanning {

double CostModel::base_cost(const BeliefMap& belief, std::size_t i) const {
  if (belief.blocked(i)) return kInfinity;
  if (kind == Kind::length) return 0.0;
  return 1.0 - static_cast<double>(belief.probability(i));
}

void EdgeCosts::build(const BeliefMap& belief, const CostModel& model) {
  straight_ = model.straight_term();
  diagonal_ = model.diagonal_term();
  base_.resize(belief.size());
  for (std::size_t i = 0; i < belief.size(); ++i) base_[i] = model.base_cost(belief, i);
}

std::pair<double, double> EdgeCosts::refresh(const BeliefMap& belief, const CostModel& model, std::size_t i) {
  const std::pair<double, double> old{straight(i), diagonal(i)};
  base_[i] = model.base_cost(belief, i);
  return old;
}

}  // namespace urabench::replanning
