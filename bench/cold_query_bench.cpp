// BM_ColdQuery: the first query of a fresh planner against the same query on a warm one, on open
// maps 600, 1024 and 4800 cells wide. The query is a short one (goal one diagonal step away, a few
// expansions), so any O(cells) set-up (workspace allocation, clearing, per-cell conversion) shows
// as cold_ms far above warm_ms. Counters: cold_ms and warm_ms (means per iteration), expanded.
#include <benchmark/benchmark.h>

#include <chrono>
#include <map>

#include "urabench/planners/registry.hpp"

namespace {

using namespace urabench;

const core::ProbabilityGrid& open_map(int side) {
  static std::map<int, core::ProbabilityGrid> maps;
  auto [it, fresh] = maps.try_emplace(side);
  if (fresh) it->second = core::ProbabilityGrid(side, side, 0.9f);
  return it->second;
}

void BM_ColdQuery(benchmark::State& state, const char* name) {
  const int side = static_cast<int>(state.range(0));
  const core::ProbabilityGrid& map = open_map(side);
  const planners::PlanningProblem problem{&map, {side / 2, side / 2}, {side / 2 + 1, side / 2 + 1}, 1};
  using clock = std::chrono::steady_clock;
  double cold = 0.0, warm = 0.0;
  std::uint64_t expanded = 0;
  for (auto _ : state) {
    const auto t0 = clock::now();
    auto planner = planners::make_static_planner(name);
    const auto first = planner->plan(problem);
    const auto t1 = clock::now();
    const auto again = planner->plan(problem);
    const auto t2 = clock::now();
    benchmark::DoNotOptimize(first.cost);
    benchmark::DoNotOptimize(again.cost);
    cold += std::chrono::duration<double, std::milli>(t1 - t0).count();
    warm += std::chrono::duration<double, std::milli>(t2 - t1).count();
    expanded = first.stats.expanded;
  }
  const auto n = static_cast<double>(state.iterations());
  state.counters["cold_ms"] = cold / n;
  state.counters["warm_ms"] = warm / n;
  state.counters["expanded"] = static_cast<double>(expanded);
}
BENCHMARK_CAPTURE(BM_ColdQuery, astar, "astar")->Arg(600)->Arg(1024)->Arg(4800)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ColdQuery, dijkstra, "dijkstra")->Arg(600)->Arg(1024)->Arg(4800)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ColdQuery, wastar, "wastar")->Arg(600)->Arg(1024)->Arg(4800)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ColdQuery, urastar, "urastar")->Arg(600)->Arg(1024)->Arg(4800)->Unit(benchmark::kMillisecond);

}  // namespace
