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

  // {straight, diagonal} cost of entering cell i.
  std::pair<double, double> enter_costs(const BeliefMap& belief, std::size_t i) const;
};

// Per-cell costs of entering a cell by a straight and by a diagonal move, kept as flat arrays so
// that the search loops read them without recomputing, and so that a repair still knows the old
// cost of a cell whose belief just changed.
class EdgeCosts {
 public:
  void build(const BeliefMap& belief, const CostModel& model);
  // Recomputes cell i from the belief; returns the old {straight, diagonal} costs.
  std::pair<double, double> refresh(const BeliefMap& belief, const CostModel& model, std::size_t i);

  double straight(std::size_t i) const noexcept { return straight_[i]; }
  double diagonal(std::size_t i) const noexcept { return diagonal_[i]; }
  double enter(std::size_t i, bool diagonal_move) const noexcept {
    return diagonal_move ? diagonal_[i] : straight_[i];
  }
  std::size_t bytes() const noexcept { return (straight_.capacity() + diagonal_.capacity()) * sizeof(double); }

 private:
  std::vector<double> straight_;
  std::vector<double> diagonal_;
};

}  // namespace urabench::replanning
