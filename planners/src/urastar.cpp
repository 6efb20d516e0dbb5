#include "urabench/planners/urastar.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <string_view>

#include "urabench/core/error.hpp"
#include "urabench/core/neighbourhood.hpp"
#include "urabench/planners/params.hpp"

namespace urabench::planners {
namespace {

using search::TotalFKey;

// The URA* cost model and heuristic on one probability map.
struct UraModel {
  const float* m;
  int width;
  int height;
  core::Cell goal;
  UraStarParams params;
  std::string_view planner;

  // Every M(s) the search reads is checked once, when s is first touched: a full scan of the map
  // up front cost about 0.3 ms a problem (BM_PerProblem/urastar, the map is read from memory),
  // more than the search itself on the median MRD problem. Cells never touched cannot change
  // the result.
  void check(std::uint32_t s) const {
    if (!(m[s] >= 0.0f && m[s] <= 1.0f)) [[unlikely]] fail_probability(s);  // also NaN
  }
  [[noreturn, gnu::cold]] void fail_probability(std::uint32_t s) const {
    const auto w = static_cast<std::uint32_t>(width);
    throw core::InputError(fmt::format("{}: M({}, {}) = {} is outside [0, 1]", planner, s % w, s / w, m[s]));
  }

  double cost(std::uint32_t to, double step_length) const {
    return params.w_p * (1.0 - static_cast<double>(m[to])) + params.w_d * step_length;
  }
  // h of cell s = (x, y); the search passes the coordinates it already has (a division by the
  // width on every key sat in the chain to the heap push).
  double heuristic(std::uint32_t s, int x, int y) const {
    const double dx = x - goal.x, dy = y - goal.y;
    return std::sqrt(dx * dx + dy * dy) - params.alpha * static_cast<double>(m[s]);
  }
  double heuristic(std::uint32_t s) const {
    const auto w = static_cast<std::uint32_t>(width);
    return heuristic(s, static_cast<int>(s % w), static_cast<int>(s / w));
  }
  TotalFKey key(double g, std::uint32_t s, int x, int y, double eps) const {
    const double h = heuristic(s, x, y);
    if (params.authors_ties) [[unlikely]] {
      // x * height + y < 2^32: the grid has at most 20000^2 cells.
      return TotalFKey::with_tie(g + eps * h, static_cast<std::uint32_t>(x) * static_cast<std::uint32_t>(height) +
                                                  static_cast<std::uint32_t>(y), s);
    }
    return TotalFKey::of(g + eps * h, static_cast<float>(h), s);
  }
  TotalFKey key(double g, std::uint32_t s, double eps) const {
    const auto w = static_cast<std::uint32_t>(width);
    return key(g, s, static_cast<int>(s % w), static_cast<int>(s / w), eps);
  }
};

// URA*'s search space for the ARA* core (ara_star.hpp): g, parent, CLOSED and INCONS in the
// AraWorkspace; every cell may be left and entered. The hooks are forced inline: the core calls
// them up to eight times an expansion, and GCC left touch() out of line.
struct UraSpace {
  search::AraWorkspace& ws;
  const UraModel& model;
  int grid_height;
  std::uint32_t goal;
  SearchStats& stats;

  [[gnu::always_inline]] int width() const { return model.width; }
  [[gnu::always_inline]] int height() const { return grid_height; }
  [[gnu::always_inline]] double goal_g() const { return ws.g_of(goal); }
  [[gnu::always_inline]] double goal_heuristic() const { return model.heuristic(goal); }
  [[gnu::always_inline]] double g(std::uint32_t s) const { return ws.cells.cell[s].g; }
  [[gnu::always_inline]] bool expandable(std::uint32_t) const { return true; }
  [[gnu::always_inline]] bool closed(std::uint32_t s) const { return ws.closed(s); }
  [[gnu::always_inline]] void close(std::uint32_t s) { ws.close(s); }
  [[gnu::always_inline]] void add_incons(std::uint32_t s) { ws.add_incons(s); }
  [[gnu::always_inline]] void touch(std::uint32_t t) {
    if (ws.touch(t)) [[unlikely]] model.check(t);
  }
  [[gnu::always_inline]] double cost(std::uint32_t, std::uint32_t t, core::Step step) const { return model.cost(t, step.length); }
  [[gnu::always_inline]] void improve(std::uint32_t t, double g, std::uint32_t parent) {
    ws.cells.cell[t].g = g;
    ws.cells.cell[t].parent = static_cast<std::int32_t>(parent);
    ++stats.generated;
  }
  [[gnu::always_inline]] TotalFKey key(std::uint32_t t, double g, int x, int y, double eps) const { return model.key(g, t, x, y, eps); }
};

// Between passes: INCONS joins OPEN, every key is recomputed for the new eps, CLOSED empties.
// OPEN is the heap plus `cold`: the states whose key was at or above the goal's when the pass
// began. The goal's key only falls during a pass, so those cannot be expanded in it (the heap
// pops in the same order with or without them), and only the rest is heap-ordered: 3-4 % of
// URA*'s time (BM_PerProblem/urastar). A cold state improved during the pass is pushed again;
// its cold copy is then dropped here, as is that of a state expanded meanwhile.
void prepare_next_pass(search::AraWorkspace& ws, search::OpenList& open, std::vector<std::uint32_t>& cold,
                       const UraModel& model, std::uint32_t goal, double eps) {
  const auto queue_for_rebuild = [&](std::uint32_t s) { open.push_unordered(s, TotalFKey::of(0.0, 0.0f, s)); };
  for (const std::uint32_t s : ws.incons) queue_for_rebuild(s);
  for (const std::uint32_t s : cold) {
    if (!ws.closed(s) && !open.contains(s)) queue_for_rebuild(s);
  }
  cold.clear();
  const search::GridWorkspace& c = ws.cells;
  const std::uint64_t goal_bits = search::ordered_bits(ws.g_of(goal) + eps * model.heuristic(goal));
  open.rebuild_without([&](std::uint32_t s) { return model.key(c.cell[s].g, s, eps); },
                       [&](const TotalFKey& k) { return k.f_bits() >= goal_bits; }, cold);
  ws.begin_pass();
}

// Traces the parent chain into `path` and returns its cost in the URA* model, summed along the
// path (the chain can be cheaper than g(goal) when an ancestor improved later in the pass).
double trace_with_cost(const search::AraWorkspace& ws, const UraModel& model, std::uint32_t goal,
                       std::vector<Cell>& path) {
  path.clear();
  if (!ws.touched(goal) || !std::isfinite(ws.cells.cell[goal].g)) return std::numeric_limits<double>::infinity();
  path = search::trace_path(ws.cells, goal, model.width);
  double cost = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) {
    const bool diagonal = path[i].x != path[i - 1].x && path[i].y != path[i - 1].y;
    const auto t = static_cast<std::uint32_t>(path[i].y * model.width + path[i].x);
    cost += model.cost(t, diagonal ? core::kSqrt2 : 1.0);
  }
  return cost;
}

}  // namespace

UraStarParams UraStarParams::with(const nlohmann::json& overrides, const std::string& planner) const {
  UraStarParams p = read_params(*this, overrides, planner);
  check_ara_passes(p.epsilon0, p.epsilon_step, planner);
  return p;
}

std::vector<double> UraStarParams::epsilon_schedule() const { return schedule().all(); }

search::EpsilonSchedule UraStarParams::schedule() const {
  return {epsilon0, epsilon_step, search::EpsilonDecrement::from_start};
}

UraStar::UraStar(std::string name, UraStarParams params) : name_(std::move(name)), params_(params) {}

PlanResult UraStar::plan(const PlanningProblem& problem) {
  validate_problem(problem);
  const auto t0 = std::chrono::steady_clock::now();
  const auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  const core::ProbabilityGrid& m = *problem.probability;
  const UraModel model{m.data(), m.width(), m.height(), problem.goal, params_, name_};
  const auto start = static_cast<std::uint32_t>(m.index(problem.start));
  const auto goal = static_cast<std::uint32_t>(m.index(problem.goal));
  search::EpsilonSchedule schedule = params_.schedule();

  open_.clear();  // before begin(): the queue's ids index the previous search's grid
  cold_.clear();
  ws_.begin(m.size());
  open_.bind(&ws_.cells.heap_pos);
  ws_.begin_pass();
  model.check(start);  // the key reads M(start), the goal's key M(goal)
  model.check(goal);
  ws_.touch(start);
  ws_.cells.cell[start].g = 0.0;
  open_.push(start, model.key(0.0, start, schedule.epsilon()));

  PlanResult result;
  result.stats.generated = 1;
  UraSpace space{ws_, model, m.height(), goal, result.stats};
  search::StaleKeys stale;  // count_expanded = "heap_pops"; a pass's stale keys do not outlive it
  do {
    const double eps = schedule.epsilon();
    if (schedule.pass() > 0) prepare_next_pass(ws_, open_, cold_, model, goal, eps);
    stale = search::StaleKeys{};
    result.stats.expanded += search::improve_path(open_, space, eps, params_.count_heap_pops ? &stale : nullptr);
    // Publish the better of this pass's path and the best so far, so passes' costs never rise.
    const double cost = trace_with_cost(ws_, model, goal, pass_path_);
    if (cost < result.cost) {
      result.cost = cost;
      result.path = pass_path_;
    }
    if (schedule.pass() == 0) result.first_path = pass_path_;
    result.passes.push_back({eps, result.cost, result.stats.expanded, elapsed()});
    if (params_.time_budget_s > 0.0 && result.passes.back().seconds >= params_.time_budget_s) break;
  } while (schedule.advance());
  result.reached_goal = !result.path.empty();
  if (!result.reached_goal) result.failure = "goal not reached (empty grid?)";
  result.stats.seconds = elapsed();
  result.stats.workspace_bytes = ws_.bytes() + open_.capacity_bytes() + cold_.capacity() * sizeof(std::uint32_t);
  return result;
}

}  // namespace urabench::planners
