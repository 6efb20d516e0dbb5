#pragma once
// Test support for the replanners: random worlds (a prediction and a ground truth that disagrees
// with it in places) and the cost of the best path in a belief, computed by the independent
// Dijkstra oracle with costs written here from the belief, not taken from the planners.
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "support/oracles.hpp"
#include "urabench/analysis/metrics.hpp"
#include "urabench/core/grid.hpp"
#include "urabench/replanning/belief.hpp"

namespace urabench::replanning::testing_support {

using core::Cell;

struct World {
  core::ProbabilityGrid prediction;
  core::BinaryGrid truth;
  Cell start, goal;
};

// The prediction is smoothed noise; the truth thresholds a second noise field mixed with it, so
// the prediction is right in most places and wrong in some, both ways.
inline World random_world(std::uint64_t seed, int w, int h, float obstacle_level = 0.42f) {
  World world{urabench::testing::random_probability_map(w, h, seed, 2), core::BinaryGrid(w, h, 1), {}, {}};
  const auto noise = urabench::testing::random_probability_map(w, h, seed + 7777, 2);
  for (std::size_t i = 0; i < world.truth.size(); ++i) {
    const float mix = 0.7f * world.prediction.at(i) + 0.3f * noise.at(i);
    world.truth.at(i) = mix >= obstacle_level ? 1 : 0;
  }
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<int> ux(0, w - 1), uy(0, h - 1);
  do {
    world.start = {ux(rng), uy(rng)};
  } while (world.truth[world.start] == 0);
  world.goal = {ux(rng), uy(rng)};
  return world;
}

enum class OracleCost { length, urd_admissible };

// Cost of entering (x1, y1) from (x0, y0) in a belief, written independently of the planners:
// length -> 1 or sqrt(2); urd_admissible -> (1 - M) + (1 or sqrt(2)); blocked cells cannot be entered.
inline double oracle_step_cost(const BeliefMap& b, OracleCost kind, int x0, int y0, int x1, int y1) {
  const double len = (x0 != x1 && y0 != y1) ? std::sqrt(2.0) : 1.0;
  if (kind == OracleCost::length) return len;
  const float m = b.probability_grid()[{x1, y1}];
  return (1.0 - static_cast<double>(m)) + len;
}

// Cheapest cost from `from` to `goal` in the belief.
inline double belief_distance(const BeliefMap& b, OracleCost kind, Cell from, Cell goal) {
  const auto r = urabench::testing::dijkstra_oracle(
      b.width(), b.height(), from.x, from.y, [&](int x, int y) { return !b.blocked_grid()[{x, y}]; },
      [&](int x0, int y0, int x1, int y1) { return oracle_step_cost(b, kind, x0, y0, x1, y1); }, true);
  return r.distance[static_cast<std::size_t>(goal.y) * static_cast<std::size_t>(b.width()) + static_cast<std::size_t>(goal.x)];
}

// Cost of a given path in the belief (infinity when it enters a blocked cell).
inline double belief_path_cost(const BeliefMap& b, OracleCost kind, const std::vector<Cell>& path) {
  double cost = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) {
    if (b.blocked_grid()[path[i]]) return std::numeric_limits<double>::infinity();
    cost += oracle_step_cost(b, kind, path[i - 1].x, path[i - 1].y, path[i].x, path[i].y);
  }
  return cost;
}

// Whether the goal can be reached at all in the ground truth.
inline bool truth_reachable(const World& w) {
  const auto r = urabench::testing::dijkstra_oracle(
      w.truth.width(), w.truth.height(), w.start.x, w.start.y, [&](int x, int y) { return w.truth[{x, y}] != 0; },
      [](int, int, int, int) { return 1.0; }, true);
  return std::isfinite(r.distance[w.truth.index(w.goal)]);
}

}  // namespace urabench::replanning::testing_support
