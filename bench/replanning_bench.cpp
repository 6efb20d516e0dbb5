// Full traverses (move, sense, repair) of RRA*, D* Lite and URD* on a fixed 600x600 problem. The
// prediction is bench::blob_map(600, 7); the ground truth is that map thresholded at 0.5 with
// seeded blobs added (obstacles the prediction missed) and removed (false alarms), so the
// replanners meet surprises both ways. Counters: median single repair, expansions per second
// during repairs, and the run's own counters. Run with --benchmark_repetitions=5 for medians.
// The urdstar_* variants compare URD*'s heuristics and its bound on re-expansions.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <random>

#include "bench_maps.hpp"
#include "urabench/replanning/registry.hpp"
#include "urabench/replanning/simulate.hpp"

namespace {

using namespace urabench;

core::BinaryGrid ground_truth_for(const core::ProbabilityGrid& prediction, std::uint64_t seed) {
  core::BinaryGrid truth = core::threshold(prediction, 0.5f);
  const int side = truth.width();
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int b = 0; b < 120; ++b) {
    const bool add_obstacle = b % 3 != 0;
    const double cx = u(rng) * side, cy = u(rng) * side, r = 4.0 + u(rng) * 12.0;
    for (int y = std::max(0, static_cast<int>(cy - r)); y <= std::min(side - 1, static_cast<int>(cy + r)); ++y) {
      for (int x = std::max(0, static_cast<int>(cx - r)); x <= std::min(side - 1, static_cast<int>(cx + r)); ++x) {
        if ((x - cx) * (x - cx) + (y - cy) * (y - cy) <= r * r) truth[{x, y}] = add_obstacle ? 0 : 1;
      }
    }
  }
  for (int y = 0; y < 12; ++y) {  // the corners stay free, as in blob_map
    for (int x = 0; x < 12; ++x) truth[{x, y}] = truth[{side - 1 - x, side - 1 - y}] = 1;
  }
  return truth;
}

void BM_ReplannerTraverse(benchmark::State& state, const char* name, const char* overrides = "{}") {
  static const core::ProbabilityGrid prediction = bench::blob_map(600, 7);
  static const core::BinaryGrid truth = ground_truth_for(prediction, 11);
  auto planner = replanning::make_replanner(name, nlohmann::json::parse(overrides));
  const replanning::ReplanningProblem problem{&prediction, &truth, {5, 5}, {594, 590}};
  replanning::SimulationOptions options;
  options.keep_replan_times = true;
  replanning::ReplanningResult r;
  for (auto _ : state) {
    r = replanning::simulate(problem, *planner, options);
    benchmark::DoNotOptimize(r.steps);
  }
  std::vector<double> repairs = r.replan_seconds_each;
  double median = 0.0;
  if (!repairs.empty()) {
    std::nth_element(repairs.begin(), repairs.begin() + static_cast<std::ptrdiff_t>(repairs.size() / 2), repairs.end());
    median = repairs[repairs.size() / 2];
  }
  state.counters["reached_goal"] = r.reached_goal ? 1.0 : 0.0;
  state.counters["bytes_per_cell"] = static_cast<double>(planner->workspace_bytes()) / static_cast<double>(truth.size());
  state.counters["steps"] = static_cast<double>(r.steps);
  state.counters["replans"] = static_cast<double>(r.replans);
  state.counters["tree_resets"] = static_cast<double>(r.tree_resets);
  state.counters["initial_expanded"] = static_cast<double>(r.initial_expanded);
  state.counters["repair_expanded"] = static_cast<double>(r.replan_expanded);
  state.counters["initial_ms"] = 1e3 * r.initial_seconds;
  state.counters["repair_total_ms"] = 1e3 * r.replan_seconds;
  state.counters["repair_median_us"] = 1e6 * median;
  state.counters["repair_max_ms"] = 1e3 * r.max_replan_seconds;
  state.counters["repair_expansions_per_s"] =
      r.replan_seconds > 0.0 ? static_cast<double>(r.replan_expanded) / r.replan_seconds : 0.0;
}
BENCHMARK_CAPTURE(BM_ReplannerTraverse, dstarlite, "dstarlite")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ReplannerTraverse, rrastar, "rrastar")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ReplannerTraverse, urdstar, "urdstar")->Unit(benchmark::kMillisecond);
// URD* with the other heuristics, and with plain D* Lite re-expansions (before the AD* bound).
BENCHMARK_CAPTURE(BM_ReplannerTraverse, urdstar_authors, "urdstar", R"({"heuristic": "authors"})")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ReplannerTraverse, urdstar_euclidean, "urdstar", R"({"heuristic": "euclidean"})")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ReplannerTraverse, urdstar_unbounded, "urdstar", R"({"bounded_reexpansion": false})")->Unit(benchmark::kMillisecond);

}  // namespace
