#include "urabench/replanning/ura_tree.hpp"

#include <algorithm>
#include <cmath>

#include "urabench/core/neighbourhood.hpp"

namespace urabench::replanning {

using planners::search::FKey;
using planners::search::kClosed;
using planners::search::kNotQueued;

std::uint64_t UraTreeSearch::build(const BeliefMap& belief, const EdgeCosts& costs, core::Cell target, core::Cell goal,
                                   const UraTreeParams& params, std::vector<double>& g_out) {
  const int w = belief.width(), h = belief.height();
  const std::size_t n = belief.size();
  ws_.begin(n);
  open_.bind(&ws_.heap_pos);
  open_.clear();
  closed_.clear();
  incons_.clear();
  in_incons_.assign(n, 0);
  expanded_ever_.assign(n, 0);
  std::uint64_t expanded = 0;

  double eps = std::max(1.0, params.epsilon0);
  const auto priority = [&](std::uint32_t i) {
    const double dx = static_cast<int>(i % static_cast<std::uint32_t>(w)) - target.x;
    const double dy = static_cast<int>(i / static_cast<std::uint32_t>(w)) - target.y;
    const double hv = std::sqrt(dx * dx + dy * dy) - params.alpha * belief.probability(i);
    return FKey{ws_.cell[i].g + eps * hv, static_cast<float>(hv)};
  };
  const auto goal_i = static_cast<std::uint32_t>(goal.y * w + goal.x);
  const auto target_i = static_cast<std::uint32_t>(target.y * w + target.x);
  ws_.touch(goal_i);
  ws_.touch(target_i);
  ws_.cell[goal_i].g = 0.0;
  open_.push(goal_i, priority(goal_i));

  while (true) {
    // ImprovePath (ARA*): expand until the target has the smallest priority.
    while (!open_.empty() && priority(target_i).f > open_.top_key().f) {
      const std::uint32_t s = open_.pop();
      ws_.heap_pos[s] = kClosed;
      closed_.push_back(s);
      expanded_ever_[s] = 1;
      ++expanded;
      if (costs.blocked(s)) continue;  // nothing enters s
      const int sx = static_cast<int>(s % static_cast<std::uint32_t>(w));
      const int sy = static_cast<int>(s / static_cast<std::uint32_t>(w));
      for (const core::Step& step : core::kEightNeighbours) {
        const int nx = sx + step.dx, ny = sy + step.dy;
        if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
        const auto q = static_cast<std::uint32_t>(ny * w + nx);
        ws_.touch(q);
        const double gq = ws_.cell[s].g + costs.enter(s, step.diagonal());
        if (!(gq < ws_.cell[q].g)) continue;
        ws_.cell[q].g = gq;
        ws_.cell[q].parent = static_cast<std::int32_t>(s);
        if (ws_.heap_pos[q] != kClosed) {
          open_.push_or_update(q, priority(q));
        } else if (!in_incons_[q]) {
          in_incons_[q] = 1;
          incons_.push_back(q);
        }
      }
    }
    if (eps <= 1.0) break;
    eps = std::max(1.0, eps - params.epsilon_step);
    // Next pass: CLOSED = {}, OPEN = OPEN u INCONS, every priority recomputed for the new eps.
    for (const std::uint32_t s : closed_) ws_.heap_pos[s] = kNotQueued;
    closed_.clear();
    for (const std::uint32_t q : incons_) {
      in_incons_[q] = 0;
      if (!open_.contains(q)) open_.push(q, priority(q));
    }
    incons_.clear();
    open_.rebuild(priority);
  }

  g_out.assign(n, kInfinity);
  for (std::size_t i = 0; i < n; ++i) {
    if (expanded_ever_[i]) g_out[i] = ws_.cell[i].g;
  }
  return expanded;
}

}  // namespace urabench::replanning
