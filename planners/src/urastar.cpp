#include "urabench/planners/urastar.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <queue>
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

// count_expanded = "heap_pops": the keys a queue without decrease-key (the authors' heapq) would
// still hold for states whose key fell while queued. Their code pops such a stale entry when it
// is the smallest and counts it as an expansion; re-expanding it changes nothing (the state's g
// has not changed since its real expansion, which came first: its key was smaller).
struct LaterKey {  // a min-heap by TotalFKey's operator<
  bool operator()(const TotalFKey& a, const TotalFKey& b) const noexcept { return b < a; }
};
using StaleKeys = std::priority_queue<TotalFKey, std::vector<TotalFKey>, LaterKey>;

// ARA*'s ImprovePath: expands states in key order until key(goal) <= min key in OPEN. A state
// improved after its expansion in this pass goes to INCONS instead of OPEN. With `stale`, the
// stale entries are popped (and counted in stats.expanded) where the authors' queue pops them.
void improve_path(search::AraWorkspace& ws, UraStar::OpenList& open, const UraModel& model, int height,
                  std::uint32_t goal, double eps, SearchStats& stats, StaleKeys* stale = nullptr) {
  search::GridWorkspace& c = ws.cells;
  const double goal_h = model.heuristic(goal);
  const auto width = static_cast<std::uint32_t>(model.width);
  while (!open.empty() || (stale && !stale->empty())) {
    const double goal_key = ws.g_of(goal) + eps * goal_h;  // infinite until the goal is reached
    if (stale && !stale->empty() && (open.empty() || stale->top() < open.top_key())) {
      if (!(stale->top().f_bits() < search::ordered_bits(goal_key))) break;
      stale->pop();
      ++stats.expanded;
      continue;
    }
    if (open.empty()) break;
    if (!(open.top_key().f_bits() < search::ordered_bits(goal_key))) break;
    const std::uint32_t s = open.pop_leaving_hole();  // the first successor inserted fills it
    ws.close(s);
    ++stats.expanded;
    const int sx = static_cast<int>(s % width), sy = static_cast<int>(s / width);
    const double gs = c.cell[s].g;
    const auto relax = [&](std::uint32_t t, core::Step step) __attribute__((always_inline)) {
      if (ws.touch(t)) [[unlikely]] model.check(t);
      const double gt = gs + model.cost(t, step.length);
      if (!(gt < c.cell[t].g)) return;
      c.cell[t].g = gt;
      c.cell[t].parent = static_cast<std::int32_t>(s);
      ++stats.generated;
      if (ws.closed(t)) {
        ws.add_incons(t);
      } else {
        if (stale && open.contains(t)) stale->push(open.key_of(t));
        open.push_or_update(t, model.key(gt, t, sx + step.dx, sy + step.dy, eps));
      }
    };
    core::for_each_neighbour_index(s, sx, sy, model.width, height, relax);
  }
}

// Between passes: INCONS joins OPEN, every key is recomputed for the new eps, CLOSED empties.
// OPEN is the heap plus `cold`: the states whose key was at or above the goal's when the pass
// began. The goal's key only falls during a pass, so those cannot be expanded in it (the heap
// pops in the same order with or without them), and only the rest is heap-ordered: 3-4 % of
// URA*'s time (BM_PerProblem/urastar). A cold state improved during the pass is pushed again;
// its cold copy is then dropped here, as is that of a state expanded meanwhile.
void prepare_next_pass(search::AraWorkspace& ws, UraStar::OpenList& open, std::vector<std::uint32_t>& cold,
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

nlohmann::json UraStarParams::to_json() const {
  return {{"alpha", alpha},   {"epsilon0", epsilon0},       {"epsilon_step", epsilon_step},
          {"w_p", w_p},       {"w_d", w_d},
          {"time_budget_s", time_budget_s}, {"count_expanded", count_heap_pops ? "heap_pops" : "states"},
          {"tie_breaking", authors_ties ? "authors" : "h"}};
}

UraStarParams UraStarParams::with(const nlohmann::json& overrides, const std::string& planner) const {
  UraStarParams p = *this;
  ParamReader reader(overrides, planner);
  // Ranges: weights >= 0 keep step costs non-negative; 1e9 keeps eps * h and the costs far from
  // overflow; the pass count is bounded below (check_ara_passes).
  reader.read("alpha", p.alpha, core::closed(-1e9, 1e9))
      .read("epsilon0", p.epsilon0, core::closed(1.0, 1e9))
      .read("epsilon_step", p.epsilon_step, core::above(0.0, 1e9))
      .read("w_p", p.w_p, core::closed(0.0, 1e9))
      .read("w_d", p.w_d, core::closed(0.0, 1e9))
      .read("time_budget_s", p.time_budget_s, core::closed(0.0, 1e9));
  std::string counting = p.count_heap_pops ? "heap_pops" : "states";
  std::string ties = p.authors_ties ? "authors" : "h";
  reader.read("count_expanded", counting).read("tie_breaking", ties);
  reader.finish();
  if (ties != "h" && ties != "authors") {
    throw core::InputError(planner + ": tie_breaking must be \"h\" or \"authors\", got \"" + ties + "\"");
  }
  p.authors_ties = ties == "authors";
  if (counting != "states" && counting != "heap_pops") {
    throw core::InputError(planner + ": count_expanded must be \"states\" or \"heap_pops\", got \"" + counting + "\"");
  }
  p.count_heap_pops = counting == "heap_pops";
  check_ara_passes(p.epsilon0, p.epsilon_step, planner);
  return p;
}

std::vector<double> UraStarParams::epsilon_schedule() const {
  std::vector<double> eps;
  // eps0 - k * step rather than repeated subtraction, so 6.2 - 7 * 0.8 does not drift.
  for (int k = 0;; ++k) {
    const double e = epsilon0 - k * epsilon_step;
    if (e <= 1.0 + 1e-12) break;
    eps.push_back(e);
  }
  eps.push_back(1.0);
  return eps;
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
  const std::vector<double> schedule = params_.epsilon_schedule();

  open_.clear();  // before begin(): the queue's ids index the previous search's grid
  cold_.clear();
  ws_.begin(m.size());
  open_.bind(&ws_.cells.heap_pos);
  ws_.begin_pass();
  model.check(start);  // the key reads M(start), the goal's key M(goal)
  model.check(goal);
  ws_.touch(start);
  ws_.cells.cell[start].g = 0.0;
  open_.push(start, model.key(0.0, start, schedule.front()));

  PlanResult result;
  result.stats.generated = 1;
  StaleKeys stale;  // count_expanded = "heap_pops"; a pass's stale keys do not outlive it
  for (std::size_t k = 0; k < schedule.size(); ++k) {
    if (k > 0) prepare_next_pass(ws_, open_, cold_, model, goal, schedule[k]);
    stale = StaleKeys{};
    improve_path(ws_, open_, model, m.height(), goal, schedule[k], result.stats, params_.count_heap_pops ? &stale : nullptr);
    // Publish the better of this pass's path and the best so far, so passes' costs never rise.
    const double cost = trace_with_cost(ws_, model, goal, pass_path_);
    if (cost < result.cost) {
      result.cost = cost;
      result.path = pass_path_;
    }
    if (k == 0) result.first_path = pass_path_;
    result.passes.push_back({schedule[k], result.cost, result.stats.expanded, elapsed()});
    if (params_.time_budget_s > 0.0 && result.passes.back().seconds >= params_.time_budget_s) break;
  }
  result.reached_goal = !result.path.empty();
  if (!result.reached_goal) result.failure = "goal not reached (empty grid?)";
  result.stats.seconds = elapsed();
  result.stats.workspace_bytes = ws_.bytes() + open_.capacity_bytes() + cold_.capacity() * sizeof(std::uint32_t);
  return result;
}

}  // namespace urabench::planners
