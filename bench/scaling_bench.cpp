// Cost growth with grid size: A*, URA* and D* Lite (its first plan) on the same scene at 150^2 ...
// 4800^2 cells, corner to corner: bench::blob_map(600, 7) resampled, so every size poses the same
// problem at another resolution (a fresh blob_map per size would change the maze). Counters: expansions, expansions
// per second and the planner's workspace bytes per cell (its peak memory: the workspaces are
// sized to the grid and reused). docs/benchmarks.md fits the exponent of time against cells.
#include <benchmark/benchmark.h>

#include <map>

#include "bench_maps.hpp"
#include "urabench/core/map_io.hpp"
#include "urabench/planners/registry.hpp"
#include "urabench/replanning/registry.hpp"

namespace {

using namespace urabench;

const core::ProbabilityGrid& scene(int side) {
  static std::map<int, core::ProbabilityGrid> maps;
  auto it = maps.find(side);
  if (it == maps.end()) {
    core::ProbabilityGrid m = core::resample_probability(bench::blob_map(600, 7), side, side);
    for (int y = 0; y < 12; ++y) {  // the corners stay free at every size, as in blob_map
      for (int x = 0; x < 12; ++x) m[{x, y}] = m[{side - 1 - x, side - 1 - y}] = 0.9f;
    }
    it = maps.emplace(side, std::move(m)).first;
  }
  return it->second;
}

void BM_ScalingStatic(benchmark::State& state, const char* name) {
  const int side = static_cast<int>(state.range(0));
  const core::ProbabilityGrid& m = scene(side);
  auto planner = planners::make_static_planner(name);
  const planners::PlanningProblem problem{&m, {5, 5}, {side - 6, side - 10}, 1};
  planners::PlanResult r;
  std::uint64_t expanded = 0;
  for (auto _ : state) {
    r = planner->plan(problem);
    expanded += r.stats.expanded;
    benchmark::DoNotOptimize(r.cost);
  }
  const double cells = static_cast<double>(side) * side;
  state.counters["cells"] = cells;
  state.counters["expanded"] = static_cast<double>(r.stats.expanded);
  state.counters["expansions_per_s"] = benchmark::Counter(static_cast<double>(expanded), benchmark::Counter::kIsRate);
  state.counters["bytes_per_cell"] = static_cast<double>(r.stats.workspace_bytes) / cells;
}

void BM_ScalingDStarLite(benchmark::State& state) {
  const int side = static_cast<int>(state.range(0));
  const core::ProbabilityGrid& m = scene(side);
  auto planner = replanning::make_replanner("dstarlite");
  // The belief D* Lite would search after sensing everything: the scene thresholded at 0.5.
  const replanning::BeliefMap belief(m, {replanning::BeliefKind::threshold, 0.5f});
  for (auto _ : state) {
    planner->initialise(belief, {5, 5}, {side - 6, side - 10});
    benchmark::DoNotOptimize(planner->current_cost());
  }
  state.counters["cells"] = static_cast<double>(side) * side;
  state.counters["bytes_per_cell"] = static_cast<double>(planner->workspace_bytes()) / (static_cast<double>(side) * side);
  state.counters["expanded"] = static_cast<double>(planner->expansions());
  state.counters["expansions_per_s"] = benchmark::Counter(
      static_cast<double>(planner->expansions()) * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void sizes(benchmark::internal::Benchmark* b) {
  for (const int side : {150, 300, 600, 1200, 2400, 4800}) b->Arg(side);
  b->Unit(benchmark::kMillisecond);
}
BENCHMARK_CAPTURE(BM_ScalingStatic, astar, "astar")->Apply(sizes);
BENCHMARK_CAPTURE(BM_ScalingStatic, urastar, "urastar")->Apply(sizes);
BENCHMARK(BM_ScalingDStarLite)->Apply(sizes);

}  // namespace
