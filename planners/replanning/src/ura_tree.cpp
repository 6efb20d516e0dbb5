#include "urabench/replanning/ura_tree.hpp"

#include <algorithm>
#include <cmath>

#include "urabench/core/neighbourhood.hpp"

namespace urabench::replanning {

using planners::search::TotalFKey;

namespace {
// The per-cell marks (one byte a cell, the core's CLOSED / INCONS marks on loan).
constexpr std::uint8_t kClosedInPass = 1;  // expanded in the current pass (ARA*'s CLOSED)
constexpr std::uint8_t kInIncons = 2;      // improved after its expansion in this pass
constexpr std::uint8_t kExpanded = 4;      // expanded in some pass: part of the tree
}  // namespace

std::uint64_t UraTreeSearch::build(const BeliefMap& belief, const EdgeCosts& costs, core::Cell target, core::Cell goal,
                                   const UraTreeParams& params, const DStarLiteCore::TreeWorkspace& ws) {
  const int w = belief.width(), h = belief.height();
  std::vector<double>& g = ws.g;
  std::vector<std::uint8_t>& mark = ws.marks;
  open_.bind(&ws.positions);
  open_.clear();
  incons_.clear();
  std::uint64_t expanded = 0;

  double eps = std::max(1.0, params.epsilon0);
  // The coordinates come from the caller where it has them (no division by the width).
  const auto priority_at = [&](std::uint32_t i, int x, int y) {
    const double dx = x - target.x, dy = y - target.y;
    const double hv = std::sqrt(dx * dx + dy * dy) - params.alpha * belief.probability(i);
    return TotalFKey::of(g[i] + (params.epsilon_in_priority ? eps : 1.0) * hv, static_cast<float>(hv), i);
  };
  const auto priority = [&](std::uint32_t i) {
    const auto uw = static_cast<std::uint32_t>(w);
    return priority_at(i, static_cast<int>(i % uw), static_cast<int>(i / uw));
  };
  const auto goal_i = static_cast<std::uint32_t>(goal.y * w + goal.x);
  const auto target_i = static_cast<std::uint32_t>(target.y * w + target.x);
  g[goal_i] = 0.0;
  open_.push(goal_i, priority(goal_i));

  while (true) {
    // ImprovePath (ARA*): expand until the target has the smallest priority.
    while (!open_.empty() && priority(target_i).f_bits() > open_.top_key().f_bits()) {
      const std::uint32_t s = open_.pop_leaving_hole();  // the first successor inserted fills it
      mark[s] |= kClosedInPass | kExpanded;
      ++expanded;
      if (costs.blocked(s)) continue;  // nothing enters s
      const int sx = static_cast<int>(s % static_cast<std::uint32_t>(w));
      const int sy = static_cast<int>(s / static_cast<std::uint32_t>(w));
      const double gs = g[s];
      core::for_each_neighbour_index(s, sx, sy, w, h, [&](std::uint32_t q, core::Step step) __attribute__((always_inline)) {
        const double gq = gs + costs.enter(params.charge_reached_cell ? q : s, step.diagonal());
        if (!(gq < g[q])) return;
        g[q] = gq;
        if (!(mark[q] & kClosedInPass)) {
          open_.push_or_update(q, priority_at(q, sx + step.dx, sy + step.dy));
        } else if (!(mark[q] & kInIncons)) {
          mark[q] |= kInIncons;
          incons_.push_back(q);
        }
      });
    }
    if (eps <= 1.0) break;
    eps = std::max(1.0, eps - params.epsilon_step);
    // Next pass: CLOSED = {}, OPEN = OPEN u INCONS, every priority recomputed for the new eps.
    // One sweep over the marks empties CLOSED (a list of this pass's closed cells would cost up
    // to 4 bytes a cell).
    for (std::uint8_t& m : mark) m &= static_cast<std::uint8_t>(~kClosedInPass);
    for (const std::uint32_t q : incons_) {
      mark[q] &= static_cast<std::uint8_t>(~kInIncons);
      if (!open_.contains(q)) open_.push_unordered(q, TotalFKey::of(0.0, 0.0f, q));  // rebuild sets the key
    }
    incons_.clear();
    open_.rebuild(priority);
  }
  for (std::size_t i = 0; i < g.size() && params.expanded_only; ++i) {
    if (!(mark[i] & kExpanded)) g[i] = kInfinity;
  }
  open_.clear();
  return expanded;
}

}  // namespace urabench::replanning
