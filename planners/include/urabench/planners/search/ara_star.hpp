#pragma once
// The ARA* core (Likhachev, Gordon & Thrun 2003) shared by URA* (planners/src/urastar.cpp) and
// URD*'s URA* tree (planners/replanning/src/ura_tree.cpp), as best_first_search is for the A*
// family: one ImprovePath on the 8-connected grid and one schedule of the passes' eps.
// What differs between the two searches (the cost model, where g, CLOSED and INCONS live, which
// cells may be left) is the AraSpace; what happens between passes (INCONS joins OPEN, every key is
// recomputed for the new eps, CLOSED empties) stays with each caller, since each keeps CLOSED in
// its own storage.
#include <algorithm>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <queue>
#include <vector>

#include "urabench/core/neighbourhood.hpp"
#include "urabench/planners/search/open_list.hpp"
#include "urabench/planners/search/ordered_key.hpp"

namespace urabench::planners::search {

// How each pass's eps follows from the previous pass's. Both give epsilon0 first and exactly 1 last,
// and differ in the last bits of the passes in between (6.2 - 4 * 0.8 = 3.0 but 6.2 - 0.8 - 0.8 -
// 0.8 - 0.8 = 3.000000000000001), which can reorder keys, so each caller keeps the arithmetic its
// results were produced with.
enum class EpsilonDecrement {
  // eps_k = epsilon0 - k * step while that is above 1 + 1e-12, then 1: no rounding accumulates,
  // and a pass within 1e-12 of 1 is not run twice (URA*).
  from_start,
  // eps_k = max(1, eps_{k-1} - step), from max(1, epsilon0): rounding accumulates, so a pass at
  // 1 + a few ulps can precede the pass at 1 (URD*'s tree; e.g. epsilon0 = 3.1, step 0.3).
  repeated,
};

// The eps of each ARA* pass, as a cursor that allocates nothing: epsilon() is the current pass's,
// advance() moves to the next and returns false after the pass at eps = 1. The pass count is the
// caller's to bound (check_ara_passes in params.hpp); epsilon_step must be > 0.
class EpsilonSchedule {
 public:
  static constexpr double kOneTolerance = 1e-12;  // from_start: eps within this of 1 is 1

  EpsilonSchedule(double epsilon0, double epsilon_step, EpsilonDecrement decrement) noexcept
      : epsilon0_(epsilon0), step_(epsilon_step), decrement_(decrement) {
    if (decrement_ == EpsilonDecrement::from_start) eps_ = epsilon0 <= 1.0 + kOneTolerance ? 1.0 : epsilon0;
    else eps_ = std::max(1.0, epsilon0);
  }

  double epsilon() const noexcept { return eps_; }
  std::size_t pass() const noexcept { return pass_; }  // 0 for the first
  bool last() const noexcept { return eps_ <= 1.0; }   // this pass runs with eps = 1

  bool advance() noexcept {
    if (last()) return false;
    ++pass_;
    if (decrement_ == EpsilonDecrement::from_start) {
      const double e = epsilon0_ - static_cast<double>(pass_) * step_;
      eps_ = e <= 1.0 + kOneTolerance ? 1.0 : e;
    } else {
      eps_ = std::max(1.0, eps_ - step_);
    }
    return true;
  }

  // Every pass's eps, from the first to the 1 of the last.
  std::vector<double> all() const {
    EpsilonSchedule s(epsilon0_, step_, decrement_);
    std::vector<double> out{s.epsilon()};
    while (s.advance()) out.push_back(s.epsilon());
    return out;
  }

 private:
  double epsilon0_, step_;
  EpsilonDecrement decrement_;
  double eps_ = 1.0;
  std::size_t pass_ = 0;
};

// What improve_path needs of a search: the grid, the cost model and heuristic, and the per-cell
// g, CLOSED and INCONS of the current pass. State ids are cell indices y * width + x.
template <class S>
concept AraSpace = requires(S& s, const S& cs, std::uint32_t i, core::Step step, double g, int x, double eps) {
  { cs.width() } -> std::convertible_to<int>;
  { cs.height() } -> std::convertible_to<int>;
  { cs.goal_g() } -> std::convertible_to<double>;          // infinity until the goal is reached
  { cs.goal_heuristic() } -> std::convertible_to<double>;  // h(goal), as in the goal's key
  { cs.g(i) } -> std::convertible_to<double>;
  { cs.expandable(i) } -> std::convertible_to<bool>;  // false: no successor is generated from i
  { cs.closed(i) } -> std::convertible_to<bool>;      // expanded in the current pass
  s.close(i);
  s.add_incons(i);  // a CLOSED state whose g improved; the space keeps each once per pass
  s.touch(i);       // before the first read of i's g or cost in this search (may check inputs)
  { cs.cost(i, i, step) } -> std::convertible_to<double>;  // c(s, t) for the move `step` from s to t
  s.improve(i, g, i);                                      // g(t) = g, reached from s (improve(t, g, s))
  { cs.key(i, g, x, x, eps) } -> std::same_as<TotalFKey>;  // the key of t = (x, y) with g(t) = g
};

// The authors' counting of expansions (URA* count_expanded = "heap_pops"): the keys that a queue
// without decrease-key (their heapq) would still hold for states whose key fell while queued. Their
// code pops such a stale entry when it is the smallest and counts it as an expansion; re-expanding
// it changes nothing (the state's g has not changed since its real expansion, which came first).
struct LaterKey {  // a min-heap by TotalFKey's operator<
  bool operator()(const TotalFKey& a, const TotalFKey& b) const noexcept { return b < a; }
};
using StaleKeys = std::priority_queue<TotalFKey, std::vector<TotalFKey>, LaterKey>;

// ARA*'s ImprovePath: expands states in key order while the smallest key in OPEN is below the
// goal's f = g(goal) + eps * h(goal) (compared on f alone); a state improved after its expansion in
// this pass goes to INCONS instead of OPEN. Returns the number of expansions; with `stale`, the
// stale entries are also popped, and counted, where the authors' queue pops them.
template <AraSpace Space>
std::uint64_t improve_path(OpenList& open, Space& space, double eps, StaleKeys* stale = nullptr) {
  const double goal_h = space.goal_heuristic();
  const int width = space.width(), height = space.height();
  const auto w = static_cast<std::uint32_t>(width);
  std::uint64_t expanded = 0;
  while (!open.empty() || (stale && !stale->empty())) {
    const auto goal_bits = ordered_bits(space.goal_g() + eps * goal_h);
    if (stale && !stale->empty() && (open.empty() || stale->top() < open.top_key())) [[unlikely]] {
      if (!(stale->top().f_bits() < goal_bits)) break;
      stale->pop();
      ++expanded;
      continue;
    }
    if (open.empty()) break;
    if (!(open.top_key().f_bits() < goal_bits)) break;
    const std::uint32_t s = open.pop();
    space.close(s);
    ++expanded;
    if (!space.expandable(s)) continue;
    const int sx = static_cast<int>(s % w), sy = static_cast<int>(s / w);
    const double gs = space.g(s);
    const auto relax = [&](std::uint32_t t, core::Step step) __attribute__((always_inline)) {
      space.touch(t);
      const double gt = gs + space.cost(s, t, step);
      if (!(gt < space.g(t))) return;
      space.improve(t, gt, s);
      if (space.closed(t)) {
        space.add_incons(t);
      } else {
        if (stale && open.contains(t)) [[unlikely]] stale->push(open.key_of(t));
        open.push_or_update(t, space.key(t, gt, sx + step.dx, sy + step.dy, eps));
      }
    };
    core::for_each_neighbour_index(s, sx, sy, width, height, relax);
  }
  return expanded;
}

}  // namespace urabench::planners::search
