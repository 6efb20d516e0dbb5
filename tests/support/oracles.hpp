#pragma once
// Independent reference implementations for tests: deliberately simple (std::priority_queue with
// lazy deletion, no shared code with the planners), so that agreement means something.
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <random>
#include <vector>

#include "urabench/core/grid.hpp"

namespace urabench::testing {

struct OracleResult {
  std::vector<double> distance;  // per cell, infinity when unreachable
};

// Dijkstra from `source` over 8-connected moves. passable(x, y) decides which cells may be
// entered; edge_cost(x0, y0, x1, y1) is the cost of moving from (x0,y0) to (x1,y1).
// With corner_cutting false a diagonal move needs both adjacent straight cells passable.
inline OracleResult dijkstra_oracle(int width, int height, int sx, int sy,
                                    const std::function<bool(int, int)>& passable,
                                    const std::function<double(int, int, int, int)>& edge_cost,
                                    bool corner_cutting = true) {
  const double inf = std::numeric_limits<double>::infinity();
  OracleResult r;
  r.distance.assign(static_cast<std::size_t>(width) * height, inf);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> pq;
  r.distance[static_cast<std::size_t>(sy) * width + sx] = 0.0;
  pq.push({0.0, sy * width + sx});
  while (!pq.empty()) {
    auto [d, i] = pq.top();
    pq.pop();
    if (d > r.distance[static_cast<std::size_t>(i)]) continue;
    const int x = i % width, y = i / width;
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        if (dx == 0 && dy == 0) continue;
        const int nx = x + dx, ny = y + dy;
        if (nx < 0 || ny < 0 || nx >= width || ny >= height || !passable(nx, ny)) continue;
        if (dx != 0 && dy != 0 && !corner_cutting && (!passable(x + dx, y) || !passable(x, y + dy))) continue;
        const double nd = d + edge_cost(x, y, nx, ny);
        auto& slot = r.distance[static_cast<std::size_t>(ny) * width + nx];
        if (nd < slot) {
          slot = nd;
          pq.push({nd, ny * width + nx});
        }
      }
    }
  }
  return r;
}

// A random probability map: smoothed noise so that there are corridors and blobs, not salt and pepper.
inline core::ProbabilityGrid random_probability_map(int width, int height, std::uint64_t seed, int smooth = 1) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  core::ProbabilityGrid g(width, height);
  for (auto& v : g.values()) v = u(rng);
  for (int pass = 0; pass < smooth; ++pass) {
    core::ProbabilityGrid s(width, height);
    for (int y = 0; y < height; ++y) {
      for (int x = 0; x < width; ++x) {
        float sum = 0.0f;
        int n = 0;
        for (int dy = -1; dy <= 1; ++dy) {
          for (int dx = -1; dx <= 1; ++dx) {
            if (g.contains({x + dx, y + dy})) {
              sum += g[{x + dx, y + dy}];
              ++n;
            }
          }
        }
        s[{x, y}] = sum / static_cast<float>(n);
      }
    }
    g = std::move(s);
  }
  return g;
}

// A probability map with a start and a goal for planner tests.
struct PlanningCase {
  core::ProbabilityGrid map;
  core::Cell start, goal;
};

// random_probability_map(w, h, seed, 1) with start and goal drawn uniformly from `point_seed`.
inline PlanningCase random_planning_case(std::uint64_t seed, int width, int height, std::uint64_t point_seed) {
  std::mt19937_64 rng(point_seed);
  PlanningCase c{random_probability_map(width, height, seed, 1), {}, {}};
  std::uniform_int_distribution<int> ux(0, width - 1), uy(0, height - 1);
  c.start = {ux(rng), uy(rng)};
  c.goal = {ux(rng), uy(rng)};
  return c;
}

}  // namespace urabench::testing
