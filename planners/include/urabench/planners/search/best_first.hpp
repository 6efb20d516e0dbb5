#pragma once
// The A* search core shared by dijkstra, astar, astar30 and wastar: best-first search on the
// 8-connected grid with f = g + w * h, decrease-key on an indexed heap and no re-opening
// (Hart, Nilsson & Raphael 1968; Pohl 1970 for the weight). The cost model decides which cells
// are passable and what entering a cell costs; the heuristic is a template parameter so the hot
// loop is specialised per heuristic.
#include <cmath>
#include <cstdint>

#include "urabench/core/neighbourhood.hpp"
#include "urabench/planners/planner.hpp"
#include "urabench/planners/search/grid_workspace.hpp"
#include "urabench/planners/search/indexed_heap.hpp"

namespace urabench::planners::search {

struct BestFirstOptions {
  double weight = 1.0;
  core::CornerCutting corners = core::CornerCutting::allowed;
};

// CostModel: bool passable(std::uint32_t cell) const; double cost(std::uint32_t to, double step_length) const.
template <class CostModel, class Heuristic>
PlanResult best_first_search(GridWorkspace& ws, IndexedHeap<FKey>& open, int width, int height,
                             core::Cell start, core::Cell goal, const CostModel& model,
                             const Heuristic& h, const BestFirstOptions& options) {
  PlanResult result;
  const auto n = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  ws.begin(n);
  open.bind(&ws.heap_pos);
  open.clear();
  const auto start_i = static_cast<std::uint32_t>(start.y * width + start.x);
  const auto goal_i = static_cast<std::uint32_t>(goal.y * width + goal.x);
  if (!model.passable(start_i) || !model.passable(goal_i)) {
    result.failure = !model.passable(start_i) ? "start cell is not traversable" : "goal cell is not traversable";
    return result;
  }
  ws.touch(start_i);
  ws.g[start_i] = 0.0;
  const double h0 = h(start.x, start.y);
  open.push(start_i, {options.weight * h0, h0});
  ++result.stats.generated;

  const auto passable_xy = [&](int x, int y) { return model.passable(static_cast<std::uint32_t>(y * width + x)); };
  while (!open.empty()) {
    const std::uint32_t s = open.pop();
    ws.heap_pos[s] = kClosed;
    ++result.stats.expanded;
    if (s == goal_i) break;
    const int sx = static_cast<int>(s % static_cast<std::uint32_t>(width));
    const int sy = static_cast<int>(s / static_cast<std::uint32_t>(width));
    const double gs = ws.g[s];
    for (const core::Step& step : core::kEightNeighbours) {
      const int nx = sx + step.dx, ny = sy + step.dy;
      if (nx < 0 || ny < 0 || nx >= width || ny >= height) continue;
      const auto t = static_cast<std::uint32_t>(ny * width + nx);
      if (!model.passable(t)) continue;
      if (step.diagonal() && options.corners == core::CornerCutting::forbidden &&
          (!passable_xy(nx, sy) || !passable_xy(sx, ny))) {
        continue;
      }
      ws.touch(t);
      if (ws.heap_pos[t] == kClosed) continue;
      const double gt = gs + model.cost(t, step.length);
      if (gt < ws.g[t]) {
        ws.g[t] = gt;
        ws.parent[t] = static_cast<std::int32_t>(s);
        const double ht = h(nx, ny);
        open.push_or_update(t, {gt + options.weight * ht, ht});
        ++result.stats.generated;
      }
    }
  }
  if (ws.touched(goal_i) && ws.heap_pos[goal_i] == kClosed) {
    result.reached_goal = true;
    result.cost = ws.g[goal_i];
    result.path = trace_path(ws, goal_i, width);
  } else {
    result.failure = "no path in the planner's map";
  }
  result.stats.workspace_bytes = ws.bytes() + open.capacity_bytes();
  return result;
}

}  // namespace urabench::planners::search
