#pragma once
// The robot's belief about the terrain: per cell the traversal probability M(s) it plans with and
// whether the cell is a known obstacle (an infinite-cost cell for every replanner). The sensor
// overwrites sensed cells with the ground truth (traversable -> M = 1, obstacle -> M = 0, blocked).
#include <cstdint>
#include <string>

#include "urabench/core/grid.hpp"

namespace urabench::replanning {

using core::Cell;

// How the belief starts (PAPER-FACTS.md section 3):
//  free        - every cell traversable, M = 1: how the authors ran RRA* and D* Lite;
//  threshold   - the prediction at a threshold: M >= t -> M = 1, else M = 0 and blocked;
//  probability - the prediction itself, nothing blocked (URD*).
enum class BeliefKind { free, threshold, probability };

BeliefKind parse_belief_kind(const std::string& name);  // throws core::InputError
std::string to_string(BeliefKind kind);

struct BeliefSpec {
  BeliefKind kind = BeliefKind::free;
  float threshold = 0.5f;  // only for BeliefKind::threshold
};

class BeliefMap {
 public:
  BeliefMap() = default;
  BeliefMap(const core::ProbabilityGrid& prediction, BeliefSpec spec);

  int width() const noexcept { return probability_.width(); }
  int height() const noexcept { return probability_.height(); }
  std::size_t size() const noexcept { return probability_.size(); }
  float probability(std::size_t i) const noexcept { return probability_.at(i); }
  bool blocked(std::size_t i) const noexcept { return blocked_.at(i) != 0; }
  const core::ProbabilityGrid& probability_grid() const noexcept { return probability_; }
  const core::BinaryGrid& blocked_grid() const noexcept { return blocked_; }

  // Sets cell i to its true state; returns true when the belief of the cell changed.
  bool reveal(std::size_t i, bool traversable) noexcept {
    const float m = traversable ? 1.0f : 0.0f;
    const std::uint8_t b = traversable ? 0 : 1;
    if (probability_.at(i) == m && blocked_.at(i) == b) return false;
    probability_.at(i) = m;
    blocked_.at(i) = b;
    return true;
  }

 private:
  core::ProbabilityGrid probability_;
  core::BinaryGrid blocked_;
};

}  // namespace urabench::replanning
