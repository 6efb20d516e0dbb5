#include "urabench/planners/rrtstar.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>

#include "urabench/core/bresenham.hpp"
#include "urabench/core/error.hpp"
#include "python_random.hpp"
#include "urabench/planners/params.hpp"

namespace urabench::planners {

using sampling::RrtTree;

RrtStarParams RrtStarParams::with(const nlohmann::json& overrides, const std::string& planner) const {
  RrtStarParams p = read_params(*this, overrides, planner);
  if (!(p.radius >= p.step_size)) throw core::InputError(planner + ": radius must be >= step_size");
  return p;
}

RrtStar::RrtStar(std::string name, RrtStarParams params) : name_(std::move(name)), params_(params) {}

bool RrtStar::traversable(Cell c) const { return (*map_)[c] >= params_.threshold; }

namespace {
// libtcod's line (TCOD_line_init / TCOD_line_step, which tcod.los.bresenham walks), from `from` to
// `to`, both included; stops early when visit returns false.
template <class Visit>
bool tcod_line(Cell from, Cell to, Visit&& visit) {
  if (!visit(from)) return false;
  const int sx = to.x > from.x ? 1 : (to.x < from.x ? -1 : 0), sy = to.y > from.y ? 1 : (to.y < from.y ? -1 : 0);
  const int adx = std::abs(to.x - from.x), ady = std::abs(to.y - from.y);
  Cell c = from;
  if (adx > ady) {
    int e = adx;
    while (c.x != to.x) {
      c.x += sx;
      e -= 2 * ady;
      if (e < 0) {
        c.y += sy;
        e += 2 * adx;
      }
      if (!visit(c)) return false;
    }
  } else {
    int e = ady;
    while (c.y != to.y) {
      c.y += sy;
      e -= 2 * adx;
      if (e < 0) {
        c.x += sx;
        e += 2 * ady;
      }
      if (!visit(c)) return false;
    }
  }
  return true;
}
}  // namespace

bool RrtStar::line_free(Cell from, Cell to) const {
  if (params_.tcod_line) return tcod_line(from, to, [&](Cell c) { return traversable(c); });
  return core::bresenham(from, to, [&](Cell c) { return traversable(c); });
}

// Moves from `from` towards `toward` by at most step_size, landing on a cell of the segment's
// end point, rounded or (steering = "truncate") truncated; either stays inside the box spanned by
// the two cells, hence inside the map.
Cell RrtStar::steer(Cell from, Cell toward) const {
  const double dx = toward.x - from.x, dy = toward.y - from.y;
  const double d = std::sqrt(dx * dx + dy * dy);
  if (d <= params_.step_size) return toward;
  const double s = params_.step_size / d;
  if (params_.steer_truncate) {  // int() of the absolute coordinates, which are >= 0
    return {static_cast<int>(from.x + dx * s), static_cast<int>(from.y + dy * s)};
  }
  return {from.x + static_cast<int>(std::lround(dx * s)), from.y + static_cast<int>(std::lround(dy * s))};
}

// The cheapest collision-free parent among the vertices within the radius of c. Candidates are
// tried in order of cost through them, so only those cheaper than the nearest vertex (already
// known to be collision-free) are checked, and the first free one wins. Leaves the neighbours in
// near_ for rewire().
std::int32_t RrtStar::choose_parent(Cell c, std::int32_t nearest) {
  near_.clear();
  index_.for_each_within(c, params_.radius, [&](std::int32_t id, double d2) {
    near_.emplace_back(tree_.cost(id) + std::sqrt(d2), id);
  });
  if (params_.oldest_parent) {  // the first visible vertex in insertion order
    std::sort(near_.begin(), near_.end(), [](const auto& a, const auto& b) { return a.second < b.second; });
    for (const auto& [through, id] : near_) {
      if (id == nearest || line_free(tree_.cell(id), c)) return id;
    }
    return nearest;
  }
  std::sort(near_.begin(), near_.end());
  std::int32_t best = nearest;
  const double via_nearest = tree_.cost(nearest) + RrtTree::distance(tree_.cell(nearest), c);
  for (const auto& [through, id] : near_) {
    if (!(through < via_nearest)) break;
    if (line_free(tree_.cell(id), c)) {
      best = id;
      break;
    }
  }
  return best;
}

// Hands every neighbour that becomes strictly cheaper through v over to v. Costs are read afresh:
// an earlier rewire in this loop may already have lowered a neighbour's cost.
void RrtStar::rewire(std::int32_t v) {
  const Cell c = tree_.cell(v);
  for (const auto& [through, id] : near_) {
    if (id == tree_.parent(v)) continue;
    const double via = tree_.cost(v) + RrtTree::distance(c, tree_.cell(id));
    if (via < tree_.cost(id) && line_free(c, tree_.cell(id))) tree_.reparent(id, v);
  }
}

// The vertex path root..last (then the goal) rasterised into 8-connected cells; cost is the sum
// of Euclidean distances between consecutive vertices.
std::vector<Cell> RrtStar::rasterise(std::int32_t last, Cell goal, double& cost) const {
  std::vector<Cell> vertices;
  for (std::int32_t v = last; v != RrtTree::kNone; v = tree_.parent(v)) vertices.push_back(tree_.cell(v));
  std::reverse(vertices.begin(), vertices.end());
  if (vertices.back() != goal) vertices.push_back(goal);
  std::vector<Cell> path{vertices.front()};
  cost = 0.0;
  for (std::size_t i = 1; i < vertices.size(); ++i) {
    cost += RrtTree::distance(vertices[i - 1], vertices[i]);
    core::bresenham(vertices[i - 1], vertices[i], [&](Cell c) {
      if (c != path.back()) path.push_back(c);
      return true;
    });
  }
  return path;
}

PlanResult RrtStar::plan(const PlanningProblem& problem) {
  validate_problem(problem);
  const auto t0 = std::chrono::steady_clock::now();
  const core::ProbabilityGrid& m = *problem.probability;
  // Forget the previous tree's cells (only those, not the whole grid) before switching maps.
  if (vertex_at_.size() != m.size() || vertex_at_width_ != m.width()) {
    vertex_at_.assign(m.size(), -1);
  } else {
    for (std::size_t v = 0; v < tree_.size(); ++v) vertex_at_[m.index(tree_.cell(static_cast<std::int32_t>(v)))] = -1;
  }
  map_ = &m;
  vertex_at_width_ = m.width();
  const Cell start = problem.start, goal = problem.goal;
  const std::size_t capacity = static_cast<std::size_t>(params_.iterations) + 1;
  tree_.reset(start, capacity);
  index_.reset(m.width(), m.height(), params_.radius, capacity);
  index_.insert(start);
  vertex_at_[m.index(start)] = 0;
  goal_candidates_.clear();
  PlanResult result;
  if (!traversable(start) || !traversable(goal)) {
    result.failure = !traversable(start) ? "start cell is not traversable" : "goal cell is not traversable";
    return result;
  }
  if (RrtTree::distance(start, goal) <= params_.radius && line_free(start, goal)) goal_candidates_.push_back(0);
  // sampling = "free_new": how many traversable cells are not yet a vertex (the start is one).
  std::size_t free_new_left = 0;
  if (params_.sample_free_new) {
    for (std::size_t i = 0; i < m.size(); ++i) free_new_left += m.at(i) >= params_.threshold ? 1 : 0;
    --free_new_left;
  }

  // Every iteration draws the same three numbers, so a run's first k iterations do not depend on
  // how many follow (more iterations never give a worse path for the same seed).
  std::mt19937_64 rng(problem.seed);
  PythonRandom python(params_.python_seed_zero() ? 0 : problem.seed);
  std::uniform_real_distribution<double> coin(0.0, 1.0);
  std::uniform_int_distribution<int> ux(0, m.width() - 1), uy(0, m.height() - 1);
  const auto draw_cell = [&]() -> Cell {
    if (!params_.python_stream()) return {ux(rng), uy(rng)};
    const int x = python.randint(0, m.width() - 1);  // the x of their tuple is drawn first
    return {x, python.randint(0, m.height() - 1)};
  };
  const auto draw_coin = [&] {
    if (!params_.python_stream()) return coin(rng);
    return params_.goal_bias > 0.0 ? python.next_uint32() / 4294967296.0 : 1.0;
  };
  for (std::uint32_t it = 0; it < params_.iterations; ++it) {
    const bool to_goal = draw_coin() < params_.goal_bias;
    Cell uniform = draw_cell();
    if (params_.sample_free_new && !to_goal) {
      if (free_new_left == 0) break;  // their loop would never end
      while (!traversable(uniform) || vertex_at_[m.index(uniform)] >= 0) uniform = draw_cell();
    }
    const Cell sample = to_goal ? goal : uniform;
    const std::int32_t nearest = index_.nearest(sample);
    const Cell from = tree_.cell(nearest);
    const Cell c = steer(from, sample);
    if (c == from || !traversable(c) || vertex_at_[m.index(c)] >= 0 || !line_free(from, c)) continue;
    const std::int32_t v = tree_.add(c, choose_parent(c, nearest));
    index_.insert(c);
    vertex_at_[m.index(c)] = v;
    rewire(v);
    if (free_new_left > 0) --free_new_left;
    if (!params_.goal_any_distance && RrtTree::distance(c, goal) <= params_.radius && line_free(c, goal)) {
      goal_candidates_.push_back(v);
    }
  }
  if (params_.goal_any_distance) {  // every vertex that sees the goal, at any distance
    goal_candidates_.clear();
    for (std::size_t v = 0; v < tree_.size(); ++v) {
      if (line_free(tree_.cell(static_cast<std::int32_t>(v)), goal)) goal_candidates_.push_back(static_cast<std::int32_t>(v));
    }
  }

  // Vertex costs only fall as the tree grows, so the goal connection is chosen once, at the end.
  std::int32_t best = RrtTree::kNone;
  double best_cost = std::numeric_limits<double>::infinity();
  for (const std::int32_t v : goal_candidates_) {
    const double through = tree_.cost(v) + RrtTree::distance(tree_.cell(v), goal);
    if (through < best_cost) {
      best_cost = through;
      best = v;
    }
  }
  // The paper reports RRT*'s "nodes expanded" as its iteration count (10 000 for every run).
  result.stats.iterations = params_.iterations;
  result.stats.expanded = params_.iterations;
  result.stats.tree_size = tree_.size();
  result.stats.generated = tree_.size() - 1;
  if (best == RrtTree::kNone) {
    result.failure = fmt::format("no tree vertex within {} cells sees the goal after {} iterations", params_.radius,
                                 params_.iterations);
  } else {
    result.path = rasterise(best, goal, result.cost);
    result.reached_goal = true;
  }
  result.stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  result.stats.workspace_bytes = tree_.bytes() + index_.bytes() + vertex_at_.capacity() * sizeof(std::int32_t) +
                                 near_.capacity() * sizeof(near_[0]) + goal_candidates_.capacity() * sizeof(std::int32_t);
  return result;
}

std::string RrtStar::check_tree() const {
  std::string why = tree_.check();
  if (!why.empty() || map_ == nullptr) return why;
  for (std::size_t v = 1; v < tree_.size(); ++v) {
    const auto id = static_cast<std::int32_t>(v);
    const Cell c = tree_.cell(id), p = tree_.cell(tree_.parent(id));
    if (!line_free(p, c)) return fmt::format("edge ({}, {}) -> ({}, {}) crosses an obstacle", p.x, p.y, c.x, c.y);
  }
  // The newest vertex still has the cheapest parent within the radius (only its own subtree changed
  // since it was inserted), and no neighbour it sees would be cheaper through it (rewiring ran).
  if (tree_.size() < 2) return {};
  const auto v = static_cast<std::int32_t>(tree_.size() - 1);
  const Cell c = tree_.cell(v);
  index_.for_each_within(c, params_.radius, [&](std::int32_t u, double d2) {
    if (u == v || !why.empty()) return;
    const double d = std::sqrt(d2);
    const Cell cu = tree_.cell(u);
    if (tree_.cost(u) + d < tree_.cost(v) - 1e-9 && line_free(cu, c)) {
      why = fmt::format("newest vertex ({}, {}) would be cheaper under ({}, {})", c.x, c.y, cu.x, cu.y);
    } else if (tree_.cost(v) + d < tree_.cost(u) - 1e-9 && line_free(c, cu)) {
      why = fmt::format("neighbour ({}, {}) of the newest vertex was not rewired", cu.x, cu.y);
    }
  });
  return why;
}

}  // namespace urabench::planners
