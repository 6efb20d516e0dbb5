#include "urabench/replanning/edge_costs.hpp"

#include <limits>

namespace urabench::replanning {

double CostModel::base_cost(const BeliefMap& belief, std::size_t i) const {
  if (belief.blocked(i)) return kInfinity;
  if (kind == Kind::length) return 0.0;
  return 1.0 - static_cast<double>(belief.probability(i));
}

float EdgeCosts::encode(const BeliefMap& belief, std::size_t i) const {
  constexpr float inf = std::numeric_limits<float>::infinity();
  if (kind_ == CostModel::Kind::length) return belief.blocked(i) ? inf : 0.0f;
  return belief.blocked(i) ? -inf : belief.probability(i);  // base = 1 - x
}

void EdgeCosts::build(const BeliefMap& belief, const CostModel& model) {
  kind_ = model.kind;
  offset_ = kind_ == CostModel::Kind::length ? 0.0 : 1.0;
  scale_ = kind_ == CostModel::Kind::length ? 1.0 : -1.0;
  straight_ = model.straight_term();
  diagonal_ = model.diagonal_term();
  encoded_.resize(belief.size());
  for (std::size_t i = 0; i < belief.size(); ++i) encoded_[i] = encode(belief, i);
}

std::pair<double, double> EdgeCosts::refresh(const BeliefMap& belief, std::size_t i) {
  const std::pair<double, double> old{straight(i), diagonal(i)};
  encoded_[i] = encode(belief, i);
  return old;
}

}  // namespace urabench::replanning
