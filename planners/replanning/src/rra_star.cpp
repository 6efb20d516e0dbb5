#include "urabench/replanning/rra_star.hpp"

#include "urabench/core/neighbourhood.hpp"

namespace urabench::replanning {

using planners::search::kClosed;
using planners::search::kNotQueued;



RraStar::RraStar(RraStarParams params, std::string name) : name_(std::move(name)), params_(params) {}

planners::search::TotalFKey RraStar::key(std::uint32_t s) const {
  const core::Cell c{static_cast<int>(s % static_cast<std::uint32_t>(width_)), static_cast<int>(s / static_cast<std::uint32_t>(width_))};
  return key_of(g_[s], h_(robot_, c), s, c.x, c.y);
}

planners::search::TotalFKey RraStar::key_of(double g, double h, std::uint32_t s, int x, int y) const {
  if (params_.authors_ties) {
    // x * height + y < 2^32: the grid has at most 20000^2 cells.
    return planners::search::TotalFKey::with_tie(
        g + h, static_cast<std::uint32_t>(x) * static_cast<std::uint32_t>(height_) + static_cast<std::uint32_t>(y), s);
  }
  return planners::search::TotalFKey::of(g + h, static_cast<float>(h), s);
}

void RraStar::initialise(const BeliefMap& belief, core::Cell start, core::Cell goal) {
  belief_ = &belief;
  width_ = belief.width();
  height_ = belief.height();
  robot_ = start;
  goal_ = goal;
  h_ = ReplanHeuristic{.kind = params_.heuristic, .goal = goal};
  expanded_ = 0;
  repairs_ = 0;
  model_.length_diagonal = params_.diagonal_cost;
  costs_.build(belief, model_);
  open_.clear();  // before the resize: the queue's ids index the previous grid
  g_.assign(belief.size(), kInfinity);
  heap_pos_.assign(belief.size(), kNotQueued);
  tree_.reset(width_, height_);
  open_.bind(&heap_pos_);
  const std::uint32_t goal_i = index(goal);
  g_[goal_i] = 0.0;
  open_.push(goal_i, key(goal_i));
  search();
}

void RraStar::search() {
  const std::uint32_t r = index(robot_);
  while (!open_.empty() && open_.top_key().f_value() < g_[r]) {
    const std::uint32_t p = open_.pop();
    heap_pos_[p] = kClosed;
    ++expanded_;
    // With f-only parents g(robot) may stay above the best f found for it: the authors stop when
    // the robot cell comes off OPEN.
    if (params_.f_only_better_parent && p == r) break;  // the heap repairs its root on its next use
    if (costs_.blocked(p)) continue;  // nothing enters p
    const int px = static_cast<int>(p % static_cast<std::uint32_t>(width_));
    const int py = static_cast<int>(p / static_cast<std::uint32_t>(width_));
    for (const core::Step& step : core::kEightNeighbours) {
      const int nx = px + step.dx, ny = py + step.dy;
      if (nx < 0 || ny < 0 || nx >= width_ || ny >= height_) continue;
      const auto s = static_cast<std::uint32_t>(ny * width_ + nx);
      const double gs = g_[p] + costs_.enter(p, step.diagonal());  // s -> p enters p
      if (params_.f_only_better_parent && heap_pos_[s] >= 0) {
        // The authors' rule for a cell on OPEN: compare f with its key, keep g.
        const double hs = h_(robot_, core::Cell{nx, ny});
        if (gs + hs < open_.key_of(s).f_value()) {
          tree_.set_parent(s, p);
          open_.push_or_update(s, key_of(gs, hs, s, nx, ny));
        }
        continue;
      }
      if (gs < g_[s]) {
        g_[s] = gs;
        tree_.set_parent(s, p);
        if (heap_pos_[s] == kClosed) heap_pos_[s] = kNotQueued;  // reopened
        open_.push_or_update(s, key(s));
      }
    }
  }
}

void RraStar::reopen(std::uint32_t s) {
  if (heap_pos_[s] != kClosed) return;
  heap_pos_[s] = kNotQueued;
  open_.push(s, key(s));
}

void RraStar::cut_below(std::uint32_t v) {
  const std::size_t begin = removed_.size();
  tree_.descendants(v, removed_);
  for (std::size_t k = begin; k < removed_.size(); ++k) {
    const std::uint32_t s = removed_[k];
    open_.remove(s);
    heap_pos_[s] = kNotQueued;
    g_[s] = kInfinity;
  }
  for (std::size_t k = begin; k < removed_.size(); ++k) tree_.detach(removed_[k]);
}

bool RraStar::next_cell_blocked() const {
  const std::int32_t next = tree_.parent(index(robot_));
  return next != SearchTree::kNone && belief_->blocked(static_cast<std::size_t>(next));
}

void RraStar::update(std::span<const std::uint32_t> changed) {
  if (!params_.repair_when_next_blocked) {
    if (changed.empty()) return;
    removed_.clear();
    for (const std::uint32_t v : changed) {
      const auto [old_straight, old_diagonal] = costs_.refresh(*belief_, v);
      const double new_straight = costs_.straight(v), new_diagonal = costs_.diagonal(v);
      // Paths entering v got dearer: everything below v in the tree is no longer justified.
      if (new_straight > old_straight || new_diagonal > old_diagonal) cut_below(v);
      // Entering v got cheaper: v's expansion is out of date.
      if (new_straight < old_straight || new_diagonal < old_diagonal) reopen(v);
    }
    resume();
    return;
  }
  // The authors' rule: what was sensed costs what it costs now for every later expansion, but
  // the tree is cut only below the next cell of the path, and only when that cell is blocked;
  // the new path may run into another sensed obstacle at once, and is then repaired again.
  for (const std::uint32_t v : changed) costs_.refresh(*belief_, v);
  while (next_cell_blocked()) {
    removed_.clear();
    cut_below(static_cast<std::uint32_t>(tree_.parent(index(robot_))));
    resume();
  }
}

void RraStar::resume() {
  ++repairs_;
  // Closed cells next to the removed region expand again, so that the region is searched anew.
  for (const std::uint32_t s : removed_) {
    const int sx = static_cast<int>(s % static_cast<std::uint32_t>(width_));
    const int sy = static_cast<int>(s / static_cast<std::uint32_t>(width_));
    for (const core::Step& step : core::kEightNeighbours) {
      const int nx = sx + step.dx, ny = sy + step.dy;
      if (nx < 0 || ny < 0 || nx >= width_ || ny >= height_) continue;
      reopen(static_cast<std::uint32_t>(ny * width_ + nx));
    }
  }
  open_.rebuild([&](std::uint32_t s) { return key(s); });  // the robot moved: new heuristic target
  search();
}

std::size_t RraStar::workspace_bytes() const {
  return costs_.bytes() + g_.capacity() * sizeof(double) + heap_pos_.capacity() * sizeof(std::int32_t) + tree_.bytes() +
         open_.capacity_bytes() + removed_.capacity() * sizeof(std::uint32_t);
}

std::optional<core::Cell> RraStar::next_step() const {
  const std::uint32_t r = index(robot_);
  if (g_[r] == kInfinity || tree_.parent(r) == SearchTree::kNone) return std::nullopt;
  const auto p = static_cast<std::uint32_t>(tree_.parent(r));
  return core::Cell{static_cast<int>(p % static_cast<std::uint32_t>(width_)), static_cast<int>(p / static_cast<std::uint32_t>(width_))};
}

std::vector<core::Cell> RraStar::current_path() const {
  std::vector<core::Cell> cells;
  if (g_[index(robot_)] == kInfinity) return cells;
  for (std::int32_t i = static_cast<std::int32_t>(index(robot_)); i != SearchTree::kNone; i = tree_.parent(static_cast<std::uint32_t>(i))) {
    cells.push_back({i % width_, i / width_});
    if (cells.size() > g_.size()) return {};
  }
  return cells;
}

}  // namespace urabench::replanning
