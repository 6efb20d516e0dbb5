#pragma once
// The replanners' cost model. Invariant every replanner relies on (D* Lite's rhs bookkeeping needs
// it): the cost of a move depends only on the belief of the cell entered and on whether the move
// is straight or diagonal, and it is derived from the belief by `enter_costs` alone - in the
// initial search and in every repair. A blocked cell (a sensed obstacle, or below the threshold of
// a `threshold` belief) costs infinity to enter.
#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "urabench/core/neighbourhood.hpp"
#include "urabench/replanning/belief.hpp"

namespace urabench::replanning {

inline constexpr double kInfinity = std::numeric_limits<double>::infinity();

struct CostModel {
  enum class Kind {
    length,       // D* Lite, RRA*: a move costs its length, 1 or sqrt(2)
    uncertainty,  // URD*: (1 - M(target)) + straight_step or diagonal_step
  };
  Kind kind = Kind::length;
  // URD* step terms; the authors' code adds 1 for straight and 1.1 for diagonal moves.
  double straight_step = 1.0;
  double diagonal_step = 1.1;
  // `length` model: the cost of a diagonal move. sqrt(2) is its length; the authors' D* Lite
  // (DLITE.py, linkCostGrabber) charged 2 and their RRA* (RRA.py) 1.
  double length_diagonal = core::kSqrt2;

  // The cost of entering cell i is base + step: base is what depends on the cell (infinity when it
  // is blocked, 1 - M(i) for `uncertainty`, 0 for `length`), step what depends on the move.
  double base_cost(const BeliefMap& belief, std::size_t i) const;
  double straight_term() const noexcept { return kind == Kind::length ? 1.0 : straight_step; }
  double diagonal_term() const noexcept { return kind == Kind::length ? length_diagonal : diagonal_step; }
  // {straight, diagonal} cost of entering cell i.
  std::pair<double, double> enter_costs(const BeliefMap& belief, std::size_t i) const {
    const double base = base_cost(belief, i);
    return {base + straight_term(), base + diagonal_term()};
  }
};

// Per-cell costs of entering a cell, kept as a flat array so that the search loops read them
// without recomputing, and so that a repair still knows the old cost of a cell whose belief just
// changed. Four bytes a cell: the float the base cost is derived from (0 or infinity for the length
// model; M, or -infinity when blocked, for the uncertainty model, whose base is 1 - M), so every
// cost is exactly enter_costs(): offset + scale * x with (offset, scale) = (0, 1) or (1, -1) is
// x or 1 - x without rounding, and the step terms are per model.
class EdgeCosts {
 public:
  void build(const BeliefMap& belief, const CostModel& model);
  // Recomputes cell i from the belief, in the model of the last build(); returns the old
  // {straight, diagonal} costs.
  std::pair<double, double> refresh(const BeliefMap& belief, std::size_t i);

  // CostModel::base_cost of cell i, as it was at the last build() or refresh().
  double base(std::size_t i) const noexcept { return offset_ + scale_ * static_cast<double>(encoded_[i]); }
  double straight(std::size_t i) const noexcept { return base(i) + straight_; }
  double diagonal(std::size_t i) const noexcept { return base(i) + diagonal_; }
  double enter(std::size_t i, bool diagonal_move) const noexcept {
    return base(i) + (diagonal_move ? diagonal_ : straight_);
  }
  // Nothing can enter cell i (its belief is an obstacle).
  bool blocked(std::size_t i) const noexcept { return base(i) == kInfinity; }
  std::size_t bytes() const noexcept { return encoded_.capacity() * sizeof(float); }

 private:
  float encode(const BeliefMap& belief, std::size_t i) const;

  std::vector<float> encoded_;
  CostModel::Kind kind_ = CostModel::Kind::length;
  double offset_ = 0.0, scale_ = 1.0;
  double straight_ = 1.0;
  double diagonal_ = core::kSqrt2;
};

}  // namespace urabench::replanning
