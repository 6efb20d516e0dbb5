// Per-problem times over the whole MRD test split with the authors' start/goal points (49 problems;
// the synthetic test set without ../shared), for comparing with the authors' Python, which is timed
// one problem at a time (docs/benchmarks.md has the table). Each problem's time is its fastest of
// the benchmark's iterations (noise on a shared machine only ever adds time); the counters are the
// median, 90th percentile (nearest rank), mean and maximum of those per-problem times, in
// milliseconds: where the work varies by orders of magnitude between problems (URA*: 84 to 270 k
// expansions), the mean is set by the few heaviest, and p90 shows how heavy the tail is. Replanners: a full
// traverse (initial plan, every sensing step and repair).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <limits>
#include <numeric>
#include <vector>

#include <nlohmann/json.hpp>

#include "problem_set.hpp"
#include "urabench/planners/registry.hpp"
#include "urabench/replanning/registry.hpp"
#include "urabench/replanning/simulate.hpp"

namespace {

using namespace urabench;

const bench::ProblemSet& whole_split() {
  static const bench::ProblemSet set = bench::load_problem_set("mrd", std::numeric_limits<std::size_t>::max());
  return set;
}

void BM_PerProblem(benchmark::State& state, const char* planner_name, const char* overrides = "{}") {
  const bench::ProblemSet& set = whole_split();
  state.SetLabel(set.name);
  const bool replanner = !planners::is_static_planner(planner_name);
  const auto params = nlohmann::json::parse(overrides);
  auto static_planner = replanner ? nullptr : planners::make_static_planner(planner_name, params);
  auto dynamic_planner = replanner ? replanning::make_replanner(planner_name, params) : nullptr;
  std::vector<double> fastest(set.problems.size(), std::numeric_limits<double>::infinity());
  for (auto _ : state) {
    for (std::size_t i = 0; i < set.problems.size(); ++i) {
      const bench::BenchProblem& bp = set.problems[i];
      const auto t0 = std::chrono::steady_clock::now();
      if (replanner) {
        benchmark::DoNotOptimize(replanning::simulate(bench::replanning_problem(bp), *dynamic_planner, {}).steps);
      } else {
        benchmark::DoNotOptimize(static_planner->plan(bench::planning_problem(bp)).cost);
      }
      const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
      fastest[i] = std::min(fastest[i], ms);
    }
  }
  std::vector<double> sorted = fastest;
  std::sort(sorted.begin(), sorted.end());
  const std::size_t n = sorted.size();
  state.counters["problems"] = static_cast<double>(n);
  if (n == 0) return;
  state.counters["median_ms"] = n % 2 == 1 ? sorted[n / 2] : 0.5 * (sorted[n / 2 - 1] + sorted[n / 2]);
  state.counters["p90_ms"] = sorted[(9 * n + 9) / 10 - 1];  // the ceil(0.9 n)-th smallest
  state.counters["mean_ms"] = std::accumulate(sorted.begin(), sorted.end(), 0.0) / static_cast<double>(n);
  state.counters["max_ms"] = sorted.back();
}

// Three passes over the split: enough for a stable per-problem minimum, short enough to run often.
#define URABENCH_PER_PROBLEM(id, ...) \
  BENCHMARK_CAPTURE(BM_PerProblem, id, __VA_ARGS__)->Iterations(3)->Unit(benchmark::kMillisecond)
URABENCH_PER_PROBLEM(astar, "astar");
URABENCH_PER_PROBLEM(rrtstar, "rrtstar");
URABENCH_PER_PROBLEM(urastar, "urastar");
// The work the authors' Python URA* does: one pass (their eps never enters the priority and
// their ARA* loop never runs a second pass, PAPER-FACTS.md section 5), i.e. eps = 1 throughout.
URABENCH_PER_PROBLEM(urastar_single_pass, "urastar", R"({"epsilon0": 1.0})");
URABENCH_PER_PROBLEM(dstarlite, "dstarlite");
URABENCH_PER_PROBLEM(rrastar, "rrastar");
URABENCH_PER_PROBLEM(urdstar, "urdstar");

}  // namespace
