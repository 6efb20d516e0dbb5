#pragma once
// Distance heuristics for 8-connected grids.
#include <cmath>
#include <cstdlib>
#include <string>

#include "urabench/core/cell.hpp"
#include "urabench/core/neighbourhood.hpp"

namespace urabench::planners::search {

enum class HeuristicKind {
  zero,       // Dijkstra
  octile,     // exact on an empty 8-connected grid: admissible and consistent
  euclidean,  // admissible and consistent, weaker than octile
  authors,    // euclidean + 2 * Chebyshev: the authors' inflated, inadmissible heuristic
};

HeuristicKind parse_heuristic(const std::string& name);
std::string to_string(HeuristicKind kind);

struct OctileHeuristic {
  core::Cell goal;
  double operator()(int x, int y) const {
    return core::octile_distance(std::abs(x - goal.x), std::abs(y - goal.y));
  }
};
struct EuclideanHeuristic {
  core::Cell goal;
  double operator()(int x, int y) const {
    const double dx = x - goal.x, dy = y - goal.y;
    return std::sqrt(dx * dx + dy * dy);
  }
};
struct AuthorsHeuristic {
  core::Cell goal;
  double operator()(int x, int y) const {
    const double dx = std::abs(x - goal.x), dy = std::abs(y - goal.y);
    return std::sqrt(dx * dx + dy * dy) + 2.0 * (dx > dy ? dx : dy);
  }
};
struct ZeroHeuristic {
  core::Cell goal;
  double operator()(int, int) const { return 0.0; }
};

// Calls f with the functor for `kind`, so search loops are instantiated per heuristic and do not
// branch on the kind per node.
template <class F>
decltype(auto) with_heuristic(HeuristicKind kind, core::Cell goal, F&& f) {
  switch (kind) {
    case HeuristicKind::zero: return f(ZeroHeuristic{goal});
    case HeuristicKind::euclidean: return f(EuclideanHeuristic{goal});
    case HeuristicKind::authors: return f(AuthorsHeuristic{goal});
    case HeuristicKind::octile: break;
  }
  return f(OctileHeuristic{goal});
}

}  // namespace urabench::planners::search
