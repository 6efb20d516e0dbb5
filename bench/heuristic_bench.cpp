// Heuristic evaluations in ns, over a realistic access pattern: 4096 seeded random cells of a
// 600x600 grid visited in order (so nothing folds to a constant), the goal fixed.
//  octile, euclidean  the A* family's heuristics (planners/search/heuristics.hpp);
//  urastar_priority   URA*'s f = g + eps * (d(s, goal) - alpha * M(s)) (urastar.hpp), reading M;
//  urdstar            URD*'s heuristic (paper, Algorithm 4; replanning/replan_heuristic.hpp).
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>

#include "bench_maps.hpp"
#include "urabench/planners/search/heuristics.hpp"
#include "urabench/replanning/replan_heuristic.hpp"

namespace {

using namespace urabench;

constexpr int kSide = 600;
const core::Cell kGoal{594, 590};

const std::vector<core::Cell>& cells() {
  static const std::vector<core::Cell> c = [] {
    std::mt19937 rng(4);
    std::uniform_int_distribution<int> u(0, kSide - 1);
    std::vector<core::Cell> v(4096);
    for (auto& x : v) x = {u(rng), u(rng)};
    return v;
  }();
  return c;
}

template <class H>
void run(benchmark::State& state, const H& h) {
  const auto& c = cells();
  for (auto _ : state) {
    double sum = 0.0;
    for (const core::Cell& s : c) sum += h(s);
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * c.size()));
}

void BM_HeuristicOctile(benchmark::State& state) {
  const planners::search::OctileHeuristic h{kGoal};
  run(state, [&](core::Cell s) { return h(s.x, s.y); });
}
BENCHMARK(BM_HeuristicOctile);

void BM_HeuristicEuclidean(benchmark::State& state) {
  const planners::search::EuclideanHeuristic h{kGoal};
  run(state, [&](core::Cell s) { return h(s.x, s.y); });
}
BENCHMARK(BM_HeuristicEuclidean);

void BM_HeuristicUraStarPriority(benchmark::State& state) {
  static const core::ProbabilityGrid m = bench::blob_map(kSide, 7);
  const double alpha = 1000.0, eps = 6.2, g = 123.0;  // the paper's alpha, the first pass's eps
  run(state, [&](core::Cell s) {
    const double dx = s.x - kGoal.x, dy = s.y - kGoal.y;
    return g + eps * (std::sqrt(dx * dx + dy * dy) - alpha * static_cast<double>(m[s]));
  });
}
BENCHMARK(BM_HeuristicUraStarPriority);

void BM_HeuristicUrdStar(benchmark::State& state) {
  const replanning::ReplanHeuristic h{replanning::ReplanHeuristic::Kind::urd_paper, kGoal};
  const core::Cell robot{5, 5};
  run(state, [&](core::Cell s) { return h(robot, s); });
}
BENCHMARK(BM_HeuristicUrdStar);

}  // namespace
