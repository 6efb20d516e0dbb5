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
BENCHMARK_CAPTURE(BM_StaticPlanner, urastar, "urastar")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_StaticPlanner, rrtstar, "rrtstar")->Unit(benchmark::kMillisecond);

// rrtstar against OMPL's RRTstar on the same 600x600 problem. Seed 8, because with seed 1 (above)
// our tree stays trapped in the start corner (7 vertices) and the time says nothing; with seed 8
// both planners reach the goal, so the counters compare whole runs.
void BM_SamplingPlanner(benchmark::State& state, const char* name) {
  static const core::ProbabilityGrid map = bench::blob_map(600, 7);
  auto planner = planners::make_static_planner(name);
  const planners::PlanningProblem problem{&map, {5, 5}, {594, 590}, 8};
  planners::PlanResult r;
  for (auto _ : state) {
    r = planner->plan(problem);
    benchmark::DoNotOptimize(r);  // the whole result: the "+m,r" form for a lone double garbles it (GCC)
  }
  state.counters["reached"] = r.reached_goal;
  state.counters["cost"] = r.cost;
  state.counters["tree_size"] = static_cast<double>(r.stats.tree_size);
}
BENCHMARK_CAPTURE(BM_SamplingPlanner, rrtstar, "rrtstar")->Unit(benchmark::kMillisecond);
#ifdef URABENCH_HAVE_OMPL
BENCHMARK_CAPTURE(BM_StaticPlanner, ompl_rrtstar, "ompl-rrtstar")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_SamplingPlanner, ompl_rrtstar, "ompl-rrtstar")->Unit(benchmark::kMillisecond);
#endif

}  // namespace
