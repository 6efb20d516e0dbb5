#include "urabench/replanning/dstar_lite_core.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>

#include "urabench/core/neighbourhood.hpp"

namespace urabench::replanning {

using core::Cell;
using core::kEightNeighbours;

void DStarLiteCore::initialise(int width, int height, Cell start, Cell goal, const EdgeCosts* costs,
                               const ReplanHeuristic& heuristic) {
  width_ = width;
  height_ = height;
  start_ = last_ = origin_ = start;
  goal_ = goal;
  goal_i_ = index(goal);
  costs_ = costs;
  h_ = heuristic;
  start_goal_distance_ = h_.goal_distance(start);
  km_ = 0.0;
  const auto n = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  open_.clear();  // before the resize: the queue's ids index the previous grid
  g_.assign(n, kInfinity);
  rhs_.assign(n, kInfinity);
  heap_pos_.assign(n, planners::search::kNotQueued);
  open_.bind(&heap_pos_);
  marks_.assign(n, 0);
  search_ = 1;
  incons_.clear();
  merge_pending_ = false;
  rhs_[goal_i_] = 0.0;
  open_.push(qid(goal_i_), key(goal_i_));
}

DStarLiteCore::TreeWorkspace DStarLiteCore::lend_tree_workspace() {
  open_.clear();  // the goal initialise() queued; seed_from_tree() queues what it needs
  return {g_, heap_pos_, marks_};
}

void DStarLiteCore::seed_from_tree(bool as_built) {
  // The borrowed positions and marks are D* Lite's queue index, CLOSED and INCONS again.
  std::fill(heap_pos_.begin(), heap_pos_.end(), planners::search::kNotQueued);
  std::fill(marks_.begin(), marks_.end(), 0);
  search_ = 1;
  open_.clear();
  incons_.clear();
  merge_pending_ = false;
  km_ = 0.0;
  last_ = start_;
  if (as_built) {
    std::copy(g_.begin(), g_.end(), rhs_.begin());
    rhs_[goal_i_] = g_[goal_i_] = 0.0;
    return;
  }
  for (std::uint32_t i = 0; i < g_.size(); ++i) {
    rhs_[i] = i == goal_i_ ? 0.0 : best_successor(i);
    if (g_[i] != rhs_[i]) open_.push(qid(i), key(i));
  }
}

template <class F>
void DStarLiteCore::for_each_neighbour(std::uint32_t s, F&& f) const {
  const int x = static_cast<int>(s % static_cast<std::uint32_t>(width_));
  const int y = static_cast<int>(s / static_cast<std::uint32_t>(width_));
  const auto visit = [&](std::uint32_t t, core::Step step) __attribute__((always_inline)) {
    f(t, step.diagonal());
  };
  core::for_each_neighbour_index(s, x, y, width_, height_, visit);
}

DStarKey DStarLiteCore::key(std::uint32_t s) const {
  const double m = std::min(g_[s], rhs_[s]);
  if (m == kInfinity) return DStarKey::of(kInfinity, std::numeric_limits<float>::infinity(), qid(s));
  const Cell c{static_cast<int>(s % static_cast<std::uint32_t>(width_)), static_cast<int>(s / static_cast<std::uint32_t>(width_))};
  const double h = h_.evaluate(h_from(), c, start_goal_distance_);
  return DStarKey::of(authors_keys_ ? (m + km_) + h : (m + h) + km_, static_cast<float>(m), qid(s));
}

DStarKey DStarLiteCore::start_key() const {
  const std::uint32_t s = index(start_);
  const double m = std::min(g_[s], rhs_[s]);
  if (m == kInfinity) return DStarKey::of(kInfinity, std::numeric_limits<float>::infinity(), qid(s));
  // The same sum as key(s) with h = 0 (in either order), or h(origin, start).
  const double h = fixed_origin_ ? h_.evaluate(origin_, start_, start_goal_distance_) : 0.0;
  return DStarKey::of(authors_keys_ ? (m + km_) + h : (m + h) + km_, static_cast<float>(m), qid(s));
}

double DStarLiteCore::best_successor(std::uint32_t s) const {
  double best = kInfinity;
  for_each_neighbour(s, [&](std::uint32_t t, bool diagonal) { best = std::min(best, costs_->enter(t, diagonal) + g_[t]); });
  return best;
}

void DStarLiteCore::update_vertex(std::uint32_t s) {
  if (g_[s] == rhs_[s]) {
    open_.remove(qid(s));
  } else if (bounded_ && g_[s] > rhs_[s] && closed(s) && s != index(start_)) {
    // AD*: a closed state that became overconsistent waits for the next search. The robot's own
    // state is exempt, or the search could not end with it consistent.
    open_.remove(qid(s));
    if (!in_incons(s)) {
      marks_[s] |= kInIncons;
      incons_.push_back(s);
    }
  } else {
    open_.push_or_update(qid(s), key(s));
  }
}

void DStarLiteCore::merge_incons() {
  if (!merge_pending_) return;
  merge_pending_ = false;
  for (const std::uint32_t s : incons_) {
    marks_[s] &= kStampMask;
    if (g_[s] != rhs_[s] && !open_.contains(qid(s))) open_.push(qid(s), key(s));
  }
  incons_.clear();
}

namespace {

// The loop test TopKey < CalculateKey(s_start), made robust to rounding. Keys whose first
// components are equal in exact arithmetic (2.41 + 4.24 against 6.65, both 4 sqrt 2 + 1) can differ
// in the last bit, and then the heap can order a cell with a larger second component before an
// underconsistent one that D* Lite must still expand; stopping there leaves a stale, too low g on
// the robot's path. So the search goes on while the top key's first component is within rounding
// of the start's. In exact arithmetic any queued cell with k1 = k1(s_start) has k2 <= k2(s_start)
// (h >= 0), so this expands nothing the exact test would not; expanding more is always safe.
bool before_start(const DStarKey& top, const DStarKey& start) {
  if (top < start) return true;
  const double top_k1 = top.f_value(), start_k1 = start.f_value();
  return std::isfinite(start_k1) && top_k1 <= start_k1 + 1e-9 * (1.0 + std::abs(start_k1));
}

}  // namespace

void DStarLiteCore::compute_shortest_path() {
  merge_incons();
  expand_until_start_consistent();
  // OPEN ran dry with no plan for the robot while improvements wait in INCONS: they may be what
  // connects it, so they join OPEN now, with a new CLOSED.
  while (g_[index(start_)] == kInfinity && !incons_.empty()) {
    next_closed();
    merge_pending_ = true;
    merge_incons();
    expand_until_start_consistent();
  }
  next_closed();
}

void DStarLiteCore::next_closed() {
  if (++search_ > kStampMask) {  // wrapped: forget every stamp once every 127 searches (a cheap sweep)
    for (std::uint8_t& m : marks_) m &= kInIncons;
    search_ = 1;
  }
}

void DStarLiteCore::expand_until_start_consistent() {
  const std::uint32_t start_i = index(start_);
  const auto go_on = [&] {
    if (authors_keys_) {  // (k1, k2) < (k1, k2) of the start, exactly
      const DStarKey top = open_.top_key(), start = start_key();
      return top.f_bits() < start.f_bits() || (top.f_bits() == start.f_bits() && top.h_value() < start.h_value());
    }
    return before_start(open_.top_key(), start_key());
  };
  while (!open_.empty() && (go_on() || rhs_[start_i] > g_[start_i])) {
    const std::uint32_t u = cell_of(open_.top_id());
    const DStarKey k_old = open_.top_key();
    const DStarKey k_new = key(u);
    if (k_old < k_new) {
      open_.push_or_update(qid(u), k_new);
      continue;
    }
    ++expanded_;
    if (authors_links_) {
      expand_authors(u);
      continue;
    }
    // Nothing can enter a blocked u, so no predecessor's rhs depends on g(u).
    const bool enterable = !costs_->blocked(u);
    if (g_[u] > rhs_[u]) {
      g_[u] = rhs_[u];
      open_.pop();  // u is the top
      marks_[u] = static_cast<std::uint8_t>((marks_[u] & kInIncons) | search_);
      if (!enterable) continue;
      // c(s, u) + g(u) for a straight and a diagonal move into u, the same sums as enter() + g.
      const double via_straight = costs_->straight(u) + g_[u], via_diagonal = costs_->diagonal(u) + g_[u];
      for_each_neighbour(u, [&](std::uint32_t s, bool diagonal) __attribute__((always_inline)) {
        if (s == goal_i_) return;
        const double via = diagonal ? via_diagonal : via_straight;
        if (via < rhs_[s]) {
          rhs_[s] = via;
          update_vertex(s);
        }
      });
    } else {
      const double g_old = g_[u];
      g_[u] = kInfinity;
      if (enterable) {
        const double via_straight = costs_->straight(u) + g_old, via_diagonal = costs_->diagonal(u) + g_old;
        for_each_neighbour(u, [&](std::uint32_t s, bool diagonal) {
          if (s == goal_i_ || rhs_[s] != (diagonal ? via_diagonal : via_straight)) return;
          rhs_[s] = best_successor(s);
          update_vertex(s);
        });
      }
      update_vertex(u);
    }
  }
}

void DStarLiteCore::expand_authors(std::uint32_t u) {
  const bool u_blocked = costs_->blocked(u);
  // c(s, u) of the authors: infinity when s or u is a known obstacle.
  const auto link = [&](std::uint32_t s, bool diagonal) {
    return (u_blocked || costs_->blocked(s)) ? kInfinity : costs_->enter(u, diagonal);
  };
  open_.pop();  // u is the top
  if (g_[u] > rhs_[u]) {
    g_[u] = rhs_[u];
    for_each_neighbour(u, [&](std::uint32_t s, bool diagonal) {
      if (s != goal_i_) rhs_[s] = std::min(rhs_[s], link(s, diagonal) + g_[u]);
      update_vertex(s);
    });
    return;
  }
  const double g_old = g_[u];
  g_[u] = kInfinity;
  // For s in Pred(u) and u itself: rhs(s) == c(s, u) + g_old, in doubles (inf == inf + g_old).
  const auto recompute = [&](std::uint32_t s, double c) {
    if (s != goal_i_ && rhs_[s] == c + g_old) rhs_[s] = costs_->blocked(s) ? kInfinity : best_successor(s);
    update_vertex(s);
  };
  for_each_neighbour(u, [&](std::uint32_t s, bool diagonal) { recompute(s, link(s, diagonal)); });
  recompute(u, u_blocked ? kInfinity : costs_->straight(u));
}

void DStarLiteCore::begin_cost_changes() {
  km_ += fixed_origin_ ? h_.evaluate(origin_, start_, start_goal_distance_) : h_(last_, start_);
  last_ = start_;
}

void DStarLiteCore::cost_changed(std::uint32_t v, double old_straight, double old_diagonal) {
  if (authors_links_ && old_straight == kInfinity && !costs_->blocked(v) && v != goal_i_) {
    // An obstacle became free (never in the authors' runs, whose sensor writes only obstacles):
    // its moves out are finite again.
    rhs_[v] = best_successor(v);
    update_vertex(v);
  }
  const int vx = static_cast<int>(v % static_cast<std::uint32_t>(width_));
  const int vy = static_cast<int>(v / static_cast<std::uint32_t>(width_));
  for (const core::Step& step : kEightNeighbours) {
    const int nx = vx - step.dx, ny = vy - step.dy;  // u with u + step = v: the edge u -> v
    if (nx < 0 || ny < 0 || nx >= width_ || ny >= height_) continue;
    const auto u = static_cast<std::uint32_t>(ny * width_ + nx);
    if (u == goal_i_) continue;
    if (authors_links_) {
      // Their cost-change loop: a u that is a known obstacle (sensed in this batch or before) has
      // c_old = c_new = infinity, so its rhs stays; UpdateVertex(u) either way.
      if (!costs_->blocked(u)) {
        const double c_old = step.diagonal() ? old_diagonal : old_straight;
        const double c_new = costs_->enter(v, step.diagonal());
        if (c_old > c_new) {
          rhs_[u] = std::min(rhs_[u], c_new + g_[v]);
        } else if (rhs_[u] == c_old + g_[v]) {
          rhs_[u] = rhs_infinite_after_increase_ ? kInfinity : best_successor(u);
        }
      }
      update_vertex(u);
      continue;
    }
    const double c_old = step.diagonal() ? old_diagonal : old_straight;
    const double c_new = costs_->enter(v, step.diagonal());
    if (c_old == c_new) continue;
    if (c_old > c_new) {
      rhs_[u] = std::min(rhs_[u], c_new + g_[v]);
    } else if (rhs_[u] == c_old + g_[v]) {
      rhs_[u] = rhs_infinite_after_increase_ ? kInfinity : best_successor(u);
    }
    update_vertex(u);
  }
}

void DStarLiteCore::set_heuristic(const ReplanHeuristic& heuristic) {
  // A heuristic that is nowhere smaller leaves every queued key a lower bound, which the search
  // loop corrects when it pops the cell (k_old < k_new): no need to re-key the whole queue.
  const bool keys_stay_lower_bounds = heuristic.dominates(h_);
  h_ = heuristic;
  start_goal_distance_ = h_.goal_distance(h_from());
  merge_pending_ = true;
  if (!keys_stay_lower_bounds) open_.rebuild([&](std::uint32_t q) { return key(cell_of(q)); });
}

double DStarLiteCore::start_cost() const {
  const std::uint32_t s = index(start_);
  if (s == goal_i_) return 0.0;
  return best_successor(s);
}

namespace {

// The authors' neighbour order (DLITE.py, RRA.py get_neighbors), for their tie-breaking of moves.
constexpr std::array<core::Step, 8> kAuthorsNeighbours{{
    {-1, 0, 1.0}, {1, 0, 1.0}, {0, -1, 1.0}, {0, 1, 1.0},
    {-1, 1, core::kSqrt2}, {1, 1, core::kSqrt2}, {-1, -1, core::kSqrt2}, {1, -1, core::kSqrt2},
}};

}  // namespace

std::optional<Cell> DStarLiteCore::best_move(Cell from) const {
  double best = kInfinity;
  std::optional<Cell> next;
  for (const core::Step& step : authors_move_order_ ? kAuthorsNeighbours : kEightNeighbours) {
    const Cell n{from.x + step.dx, from.y + step.dy};
    if (n.x < 0 || n.y < 0 || n.x >= width_ || n.y >= height_) continue;
    const std::uint32_t t = index(n);
    const double c = costs_->enter(t, step.diagonal()) + g_[t];
    if (c < best) {
      best = c;
      next = n;
    }
  }
  return next;
}

std::vector<Cell> DStarLiteCore::path() const {
  std::vector<Cell> cells{start_};
  while (cells.back() != goal_) {
    const auto next = best_move(cells.back());
    if (!next || cells.size() > g_.size()) return {};
    cells.push_back(*next);
  }
  return cells;
}

std::size_t DStarLiteCore::bytes() const noexcept {
  return (g_.capacity() + rhs_.capacity()) * sizeof(double) + heap_pos_.capacity() * sizeof(std::int32_t) +
         open_.capacity_bytes() + marks_.capacity() + incons_.capacity() * sizeof(std::uint32_t);
}

std::string DStarLiteCore::check_invariants(bool check_keys) const {
  // IndexedHeap::valid reads positions through its own pointer, which is ours.
  if (!open_.valid()) return "queue: heap order or position index broken";
  for (std::uint32_t i = 0; i < g_.size(); ++i) {
    const double expected = i == goal_i_ ? 0.0 : best_successor(i);
    // With the authors' link costs nothing reads the rhs of an obstacle cell, and their code
    // leaves it as it was when the cell was sensed.
    const bool rhs_unused = authors_links_ && costs_->blocked(i);
    if (!rhs_unused && rhs_[i] != expected) {
      return fmt::format("cell {}: rhs {} but min over successors of c + g is {}", i, rhs_[i], expected);
    }
    const bool queued = heap_pos_[qid(i)] >= 0;
    // A consistent cell may keep a stale INCONS flag; merge_incons skips it.
    const bool waiting = !queued && in_incons(i) && g_[i] != rhs_[i];
    if ((queued || waiting) != (g_[i] != rhs_[i])) {
      return fmt::format("cell {}: g {} rhs {} but {}", i, g_[i], rhs_[i], queued ? "queued" : "not queued");
    }
    if (waiting && !(g_[i] > rhs_[i])) {
      return fmt::format("cell {}: g {} rhs {} is underconsistent but waits in INCONS", i, g_[i], rhs_[i]);
    }
    // Keys are sums in a different order from when they were stored: allow rounding.
    const auto below = [](double now, double stored) { return now < stored - 1e-9 * (1.0 + std::abs(stored)); };
    const auto close = [&](double now, double stored) { return !below(now, stored) && !below(stored, now); };
    if (queued && check_keys &&
        (below(key(i).f_value(), open_.key_of(qid(i)).f_value()) || (close(key(i).f_value(), open_.key_of(qid(i)).f_value()) && below(key(i).h_value(), open_.key_of(qid(i)).h_value())))) {
      const DStarKey k = open_.key_of(qid(i)), now = key(i);
      return fmt::format("cell {}: queued key ({}, {}) above its current key ({}, {})", i, k.f_value(), k.h_value(), now.f_value(), now.h_value());
    }
  }
  return {};
}

}  // namespace urabench::replanning
