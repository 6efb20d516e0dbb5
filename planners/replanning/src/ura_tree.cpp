#include "urabench/replanning/ura_tree.hpp"

#include <algorithm>
#include <cmath>

#include "urabench/core/neighbourhood.hpp"
#include "urabench/planners/search/ara_star.hpp"

namespace urabench::replanning {

using planners::search::TotalFKey;

namespace {
// The per-cell marks (one byte a cell, the core's CLOSED / INCONS marks on loan).
constexpr std::uint8_t kClosedInPass = 1;  // expanded in the current pass (ARA*'s CLOSED)
constexpr std::uint8_t kInIncons = 2;      // improved after its expansion in this pass
constexpr std::uint8_t kExpanded = 4;      // expanded in some pass: part of the tree

// The tree's search space for the ARA* core (ara_star.hpp): g and the marks are the D* Lite
// core's arrays on loan, the costs URD*'s; a backward search, so the cost of the move s -> t is
// that of entering s from t, and nothing leaves a blocked cell (nothing enters it). The hooks are
// forced inline, as URA*'s are.
struct TreeSpace {
  const BeliefMap& belief;
  const EdgeCosts& costs;
  core::Cell target;
  std::uint32_t target_i;
  double alpha;
  bool charge_reached_cell;  // UraTreeParams: a move into t costs t's cost, not s's
  std::vector<double>& g_;
  std::vector<std::uint8_t>& mark;
  std::vector<std::uint32_t>& incons;

  [[gnu::always_inline]] int width() const { return belief.width(); }
  [[gnu::always_inline]] int height() const { return belief.height(); }
  // The heuristic d(s, target) - alpha * M(s) (paper, Algorithm 1) of s = (x, y).
  [[gnu::always_inline]] double heuristic(std::uint32_t i, int x, int y) const {
    const double dx = x - target.x, dy = y - target.y;
    return std::sqrt(dx * dx + dy * dy) - alpha * belief.probability(i);
  }
  [[gnu::always_inline]] double goal_g() const { return g_[target_i]; }
  [[gnu::always_inline]] double goal_heuristic() const { return heuristic(target_i, target.x, target.y); }
  [[gnu::always_inline]] double g(std::uint32_t s) const { return g_[s]; }
  [[gnu::always_inline]] bool expandable(std::uint32_t s) const { return !costs.blocked(s); }
  [[gnu::always_inline]] bool closed(std::uint32_t s) const { return (mark[s] & kClosedInPass) != 0; }
  [[gnu::always_inline]] void close(std::uint32_t s) { mark[s] |= kClosedInPass | kExpanded; }
  [[gnu::always_inline]] void add_incons(std::uint32_t q) {
    if (mark[q] & kInIncons) return;
    mark[q] |= kInIncons;
    incons.push_back(q);
  }
  [[gnu::always_inline]] void touch(std::uint32_t) const {}  // every g is infinity on loan
  [[gnu::always_inline]] double cost(std::uint32_t s, std::uint32_t t, core::Step step) const {
    return costs.enter(charge_reached_cell ? t : s, step.diagonal());
  }
  [[gnu::always_inline]] void improve(std::uint32_t q, double gq, std::uint32_t) { g_[q] = gq; }
  [[gnu::always_inline]] TotalFKey key(std::uint32_t i, double gi, int x, int y, double eps) const {
    const double hv = heuristic(i, x, y);
    return TotalFKey::of(gi + eps * hv, static_cast<float>(hv), i);
  }
};
}  // namespace

std::uint64_t UraTreeSearch::build(const BeliefMap& belief, const EdgeCosts& costs, core::Cell target, core::Cell goal,
                                   const UraTreeParams& params, const DStarLiteCore::TreeWorkspace& ws) {
  const int w = belief.width();
  std::vector<double>& g = ws.g;
  std::vector<std::uint8_t>& mark = ws.marks;
  open_.bind(&ws.positions);
  open_.clear();
  incons_.clear();
  std::uint64_t expanded = 0;

  const auto goal_i = static_cast<std::uint32_t>(goal.y * w + goal.x);
  const auto target_i = static_cast<std::uint32_t>(target.y * w + target.x);
  TreeSpace space{belief, costs, target, target_i, params.alpha, params.charge_reached_cell, g, mark, incons_};
  planners::search::EpsilonSchedule schedule(params.epsilon0, params.epsilon_step,
                                             planners::search::EpsilonDecrement::repeated);
  // The eps that weights the heuristic in keys and in the stopping bound: the pass's, or 1 for
  // every pass when !epsilon_in_priority (the passes still run, as in the authors' code).
  const auto key_eps = [&] { return params.epsilon_in_priority ? schedule.epsilon() : 1.0; };
  const auto priority = [&](std::uint32_t i) {
    const auto uw = static_cast<std::uint32_t>(w);
    return space.key(i, g[i], static_cast<int>(i % uw), static_cast<int>(i / uw), key_eps());
  };
  g[goal_i] = 0.0;
  open_.push(goal_i, priority(goal_i));

  while (true) {
    // ImprovePath (ARA*): expand until the target has the smallest priority.
    expanded += planners::search::improve_path(open_, space, key_eps());
    if (!schedule.advance()) break;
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
