// Whole planner runs on fixed 600x600 problems, with expansions per second as a counter.
#include <benchmark/benchmark.h>

#include "bench_maps.hpp"
#include "urabench/planners/registry.hpp"

namespace {

using namespace urabench;

void BM_StaticPlanner(benchmark::State& state, const char* name) {
  static const core::ProbabilityGrid map = bench::blob_map(600, 7);
  auto planner = planners::make_static_planner(name);
  const planners::PlanningProblem problem{&map, {5, 5}, {594, 590}, 1};
  std::uint64_t expanded = 0;
  for (auto _ : state) {
    const auto r = planner->plan(problem);
    expanded += r.stats.expanded;
    benchmark::DoNotOptimize(r.cost);
  }
  state.counters["expansions_per_s"] = benchmark::Counter(static_cast<double>(expanded), benchmark::Counter::kIsRate);
  state.counters["expanded"] = static_cast<double>(expanded) / static_cast<double>(state.iterations());
}
BENCHMARK_CAPTURE(BM_StaticPlanner, astar, "astar")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_StaticPlanner, dijkstra, "dijkstra")->Unit(benchmark::kMillisecond);

}  // namespace
