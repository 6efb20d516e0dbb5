#pragma once
// The A* search core shared by dijkstra, astar, astar30 and wastar: best-first search on the
// 8-connected grid with f = g + w * h, decrease-key on an indexed heap and no re-opening
// (Hart, Nilsson & Raphael 1968; Pohl 1970 for the weight). The cost model decides which cells
// are passable and what entering a cell costs; the heuristic and the open list are template
// parameters so the hot loop is specialised per heuristic and per queue (Warthog's policy style).
#include <cmath>
#include <cstdint>
#include <vector>

#include "urabench/core/neighbourhood.hpp"
#include "urabench/planners/planner.hpp"
#include "urabench/planners/search/grid_workspace.hpp"
#include "urabench/planners/search/index_divider.hpp"
#include "urabench/planners/search/indexed_heap.hpp"
#include "urabench/planners/search/radix_heap.hpp"

namespace urabench::planners::search {

// Radix of an A* key for RadixHeap: the bits of f (f >= 0) above the low DropBits. Keys that share
// a radix pop LIFO, so f within 2^DropBits ulps counts as a tie. That is exact where rounding noise
// is below the quantum and distinct f values are further apart: with step costs 1 and sqrt(2) and
// the octile or zero heuristic every f is A + B*sqrt(2) (integers A, B), and distinct values differ
// by at least 1 / (2*sqrt(2)*|B|) (about 1e-4 on a 600^2 grid), while the quantum is 2^-32 * f
// (2e-7 at f = 1000) and the noise of a sum of n steps at most n ulps (1e-9 at n = f = 2000).
template <unsigned DropBits>
struct AStarRadix {
  std::uint64_t operator()(const FKey& k) const noexcept { return std::bit_cast<std::uint64_t>(k.f) >> DropBits; }
};
inline constexpr unsigned kAStarRadixDropBits = 20;  // 2^20 ulp = 2^-32 relative (docs/benchmarks.md)

// The open lists an A*-family planner keeps: a radix heap where f is monotone (weight 1 and a
// consistent heuristic: Dijkstra, octile, euclidean), the 4-ary indexed heap otherwise.
// bench/queue_bench.cpp (BM_AStarQueue) compares them and the other queues on the A* trace.
struct AStarOpenLists {
  RadixHeap<FKey, AStarRadix<kAStarRadixDropBits>> monotone;
  IndexedHeap<FKey, std::less<FKey>, 4> general;
};

struct BestFirstOptions {
  double weight = 1.0;
  core::CornerCutting corners = core::CornerCutting::allowed;
  // The heuristic is consistent (octile, euclidean, zero). With weight 1 this enables immediate
  // expansion: a successor whose f does not exceed the f being expanded is already a minimum of the
  // open list, so it is expanded next from a small LIFO instead of going through the heap (the
  // same set of states, in another order among equal f; Sun et al. 2009 call it "fast expansion").
  bool consistent_heuristic = true;
  // Use immediate expansion where the above allows it. Off, every successor goes through the open
  // list; with the radix heap, whose equal radixes pop LIFO, f-ties are then broken depth-first by
  // push time alone. That orders the ties differently: the LIFO expands the successors of exactly
  // equal f before those whose f is equal only within the radix's rounding tolerance.
  // docs/benchmarks.md ("Beside Warthog, 2026-12-18") has what each order expands where.
  bool immediate_expansion = true;
};

inline constexpr std::int32_t kInLifo = -3;  // heap position of a state waiting in the LIFO

// CostModel: bool passable(std::uint32_t cell) const; double cost(std::uint32_t to, double step_length) const.
template <class CostModel, class Heuristic, class OpenList>
PlanResult best_first_search(GridWorkspace& ws, OpenList& open, int width, int height,
                             core::Cell start, core::Cell goal, const CostModel& model,
                             const Heuristic& h, const BestFirstOptions& options) {
  PlanResult result;
  const auto n = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  open.bind(&ws.heap_pos);
  open.clear();  // before begin(): the queue's ids index the previous search's grid
  ws.begin(n);
  open.bind(&ws.heap_pos);
  const auto start_i = static_cast<std::uint32_t>(start.y * width + start.x);
  const auto goal_i = static_cast<std::uint32_t>(goal.y * width + goal.x);
  if (!model.passable(start_i) || !model.passable(goal_i)) {
    result.failure = !model.passable(start_i) ? "start cell is not traversable" : "goal cell is not traversable";
    return result;
  }
  ws.touch(start_i);
  ws.cell[start_i].g = 0.0;
  const double h0 = h(start.x, start.y);
  open.push(start_i, {options.weight * h0, static_cast<float>(h0)});
  ++result.stats.generated;

  // The per-cell arrays and the stamp in locals: the loop's stores through them would otherwise make
  // the compiler reload every workspace member after each one (they may alias).
  SearchCell* const cell = ws.cell.data();
  std::int32_t* const heap_pos = ws.heap_pos.data();
  const std::uint32_t generation = ws.generation;
  // A state just queued is often expanded soon (f-ties pop LIFO), and its expansion reads the
  // records, slots and (where the model offers prefetch_rows) the map cells of the rows above and
  // below it, which the current expansion has not touched: cache misses that stalled the loop on
  // large maps (docs/benchmarks.md, "the maze"). Asking for them here overlaps them with the rest of
  // this expansion. Hints only: an address off the grid is never dereferenced. Only where the
  // records, slots and map (24 bytes a cell with a float map) outgrow the level-2 cache: below that
  // the hints were pure cost (arena, 49x49: +10 % planner time; docs/benchmarks.md).
  const bool prefetch = n * (sizeof(SearchCell) + sizeof(std::int32_t) + sizeof(float)) > level2_cache_bytes();
  const auto prefetch_neighbourhood = [&](std::uint32_t t) __attribute__((always_inline)) {
    const auto rec = reinterpret_cast<std::uintptr_t>(cell) + std::uintptr_t{t} * sizeof(SearchCell);
    const auto row = static_cast<std::uintptr_t>(width) * sizeof(SearchCell);
    __builtin_prefetch(reinterpret_cast<const void*>(rec - row - sizeof(SearchCell)));
    __builtin_prefetch(reinterpret_cast<const void*>(rec - row + sizeof(SearchCell)));
    __builtin_prefetch(reinterpret_cast<const void*>(rec + row - sizeof(SearchCell)));
    __builtin_prefetch(reinterpret_cast<const void*>(rec + row + sizeof(SearchCell)));
    const auto pos = reinterpret_cast<std::uintptr_t>(heap_pos) + std::uintptr_t{t} * sizeof(std::int32_t);
    const auto prow = static_cast<std::uintptr_t>(width) * sizeof(std::int32_t);
    __builtin_prefetch(reinterpret_cast<const void*>(pos - prow));
    __builtin_prefetch(reinterpret_cast<const void*>(pos + prow));
    if constexpr (requires { model.prefetch_rows(t, width); }) model.prefetch_rows(t, width);
  };
  const IndexDivider columns(static_cast<std::uint32_t>(width));
  const bool fast_expansion = options.immediate_expansion && options.consistent_heuristic && options.weight == 1.0;
  std::vector<std::uint32_t>& lifo = ws.lifo;
  lifo.clear();
  double f_current = 0.0;
  while (true) {
    std::uint32_t s;
    if (!lifo.empty()) {
      s = lifo.back();
      lifo.pop_back();
    } else if (!open.empty()) {
      f_current = open.top_key().f;
      s = open.pop();
    } else {
      break;
    }
    cell[s].stamp = generation + 1;  // CLOSED (GridWorkspace)
    ++result.stats.expanded;
    if (s == goal_i) break;
    const int sx = static_cast<int>(columns.remainder(s));
    const int sy = static_cast<int>(columns.quotient(s));
    const double gs = cell[s].g;
    const auto relax = [&](std::uint32_t t, core::Step step) __attribute__((always_inline)) {
      SearchCell& c = cell[t];
      if (c.stamp == generation + 1) return;  // CLOSED
      GridWorkspace::touch(cell, heap_pos, generation, t);
      const double gt = gs + model.cost(t, step.length);
      if (gt < c.g) {
        c.g = gt;
        c.parent = static_cast<std::int32_t>(s);
        ++result.stats.generated;
        const std::int32_t pos = heap_pos[t];
        if (pos == kInLifo) return;  // already due for expansion; it will use the new g
        const double ht = h(sx + step.dx, sy + step.dy);
        const double ft = gt + options.weight * ht;
        if (fast_expansion && ft <= f_current) {
          if (pos >= 0) open.remove(t);
          heap_pos[t] = kInLifo;
          lifo.push_back(t);
        } else {
          open.push_or_update(t, {ft, static_cast<float>(ht)});
        }
        if (prefetch) prefetch_neighbourhood(t);
      }
    };
    const unsigned moves = core::legal_moves(s, sx, sy, width, height, options.corners,
                                             [&](std::uint32_t t) { return model.passable(t); });
    core::for_each_move(s, width, moves, relax);
  }
  if (ws.closed(goal_i)) {
    result.reached_goal = true;
    result.cost = ws.cell[goal_i].g;
    result.path = trace_path(ws, goal_i, width);
  } else {
    result.failure = "no path in the planner's map";
  }
  result.stats.workspace_bytes = ws.bytes() + open.capacity_bytes() + lifo.capacity() * sizeof(std::uint32_t);
  return result;
}

}  // namespace urabench::planners::search
