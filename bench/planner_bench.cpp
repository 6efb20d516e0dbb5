// Whole planner runs, with expansions per second as a counter:
//  BM_StaticPlanner    each static planner on one fixed 600x600 blob map;
//  BM_SamplingPlanner  rrtstar against OMPL's RRTstar on that map;
//  BM_ProblemSet       each static planner and each replanner on 8 fixed problems of a set
//                      (bench/problem_set.hpp): "mrd" (the MRD test split, or synthetic when the
//                      data is absent) and "synthetic" (always; the CI gate's set). Its counters
//                      expanded, generated, cost, replans are deterministic: scripts/perf-gate.sh
//                      compares them exactly against results/baselines/.
#include <benchmark/benchmark.h>

#include "bench_maps.hpp"
#include "problem_set.hpp"
#include "urabench/planners/registry.hpp"
#include "urabench/replanning/registry.hpp"
#include "urabench/replanning/simulate.hpp"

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
BENCHMARK_CAPTURE(BM_StaticPlanner, astar30, "astar30")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_StaticPlanner, dijkstra, "dijkstra")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_StaticPlanner, wastar, "wastar")->Unit(benchmark::kMillisecond);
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

constexpr std::size_t kSetSize = 8;

const bench::ProblemSet& problem_set(const std::string& set) {
  static const bench::ProblemSet mrd = bench::load_problem_set("mrd", kSetSize);
  static const bench::ProblemSet synthetic = bench::load_problem_set("synthetic", kSetSize);
  return set == "mrd" ? mrd : synthetic;
}

// Counters per pass over the set (deterministic ones are sums over the problems).
void BM_ProblemSet(benchmark::State& state, const char* set_name, const char* planner_name) {
  const bench::ProblemSet& set = problem_set(set_name);
  state.SetLabel(set.name);
  const bool replanner = !planners::is_static_planner(planner_name);
  auto static_planner = replanner ? nullptr : planners::make_static_planner(planner_name);
  auto dynamic_planner = replanner ? replanning::make_replanner(planner_name) : nullptr;
  double expanded = 0, generated = 0, cost = 0, replans = 0, reached = 0, seconds = 0;
  for (auto _ : state) {
    expanded = generated = cost = replans = reached = seconds = 0;
    for (const bench::BenchProblem& bp : set.problems) {
      if (replanner) {
        const auto r = replanning::simulate(bench::replanning_problem(bp), *dynamic_planner, {});
        expanded += static_cast<double>(r.initial_expanded + r.replan_expanded);
        replans += static_cast<double>(r.replans);
        cost += static_cast<double>(r.steps);
        reached += r.reached_goal ? 1 : 0;
        seconds += r.initial_seconds + r.replan_seconds;
      } else {
        const auto r = static_planner->plan(bench::planning_problem(bp));
        expanded += static_cast<double>(r.stats.expanded);
        generated += static_cast<double>(r.stats.generated);
        cost += r.reached_goal ? r.cost : 0.0;
        reached += r.reached_goal ? 1 : 0;
        seconds += r.stats.seconds;
      }
    }
  }
  state.counters["problems"] = static_cast<double>(set.problems.size());
  state.counters["expanded"] = expanded;
  state.counters["generated"] = generated;
  state.counters["cost"] = cost;  // replanners: steps of the traverse
  state.counters["replans"] = replans;
  state.counters["reached"] = reached;
  // Per CPU second of the whole loop (replanners: sensing included), and per second of the
  // planners' own clocks (wall time of the searches alone: inflated by a loaded machine).
  state.counters["expansions_per_s"] =
      benchmark::Counter(expanded * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["search_expansions_per_s"] =
      seconds > 0 ? expanded / seconds : 0.0;
}

#define URABENCH_SET_BENCH(set, id, name) \
  BENCHMARK_CAPTURE(BM_ProblemSet, set##_##id, #set, name)->Unit(benchmark::kMillisecond)
URABENCH_SET_BENCH(mrd, astar, "astar");
URABENCH_SET_BENCH(mrd, astar30, "astar30");
URABENCH_SET_BENCH(mrd, dijkstra, "dijkstra");
URABENCH_SET_BENCH(mrd, urastar, "urastar");
URABENCH_SET_BENCH(mrd, rrtstar, "rrtstar");
URABENCH_SET_BENCH(mrd, dstarlite, "dstarlite");
URABENCH_SET_BENCH(mrd, rrastar, "rrastar");
URABENCH_SET_BENCH(mrd, urdstar, "urdstar");
URABENCH_SET_BENCH(synthetic, astar, "astar");
URABENCH_SET_BENCH(synthetic, astar30, "astar30");
URABENCH_SET_BENCH(synthetic, dijkstra, "dijkstra");
URABENCH_SET_BENCH(synthetic, urastar, "urastar");
URABENCH_SET_BENCH(synthetic, rrtstar, "rrtstar");
URABENCH_SET_BENCH(synthetic, dstarlite, "dstarlite");
URABENCH_SET_BENCH(synthetic, rrastar, "rrastar");
URABENCH_SET_BENCH(synthetic, urdstar, "urdstar");

}  // namespace
