// Open-list queues at 1e3 .. 1e6 elements: the indexed binary heap, the 4-ary indexed heap,
// std::priority_queue with lazy deletion, and the indexed radix heap (monotone keys).
//  Push+Pop       push n random keys, pop all;
//  DecreaseKey    n queued ids, each iteration lowers a random id's key;
//  Trace          an A*-like trace: pop the minimum, then push or lower three ids to the popped
//                 key plus a step of 1 or sqrt(2) plus a random heuristic change (monotone keys);
//  AStarQueue     the real A* core with each queue on the 600x600 blob map (expansions per second).
#include <benchmark/benchmark.h>

#include <random>

#include "bench_maps.hpp"
#include "support/lazy_queue.hpp"  // tests/support: the reference queue, not a library one
#include "urabench/planners/search/best_first.hpp"
#include "urabench/planners/search/heuristics.hpp"
#include "urabench/planners/search/indexed_heap.hpp"
#include "urabench/planners/search/radix_heap.hpp"

namespace {

namespace search = urabench::planners::search;
using search::kNotQueued;

using Binary = search::IndexedHeap<double>;
using FourAry = search::IndexedHeap<double, std::less<double>, 4>;
using Lazy = urabench::testing::LazyQueue<double>;
using Radix = search::RadixHeap<double>;

std::vector<double> random_keys(std::size_t n, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1e6);
  std::vector<double> keys(n);
  for (auto& k : keys) k = u(rng);
  return keys;
}

template <class Q>
void BM_QueuePushPop(benchmark::State& state) {
  const auto n = static_cast<std::uint32_t>(state.range(0));
  urabench::planners::search::PositionArray pos(n, kNotQueued);
  Q queue(&pos);
  const std::vector<double> keys = random_keys(n, 1);
  for (auto _ : state) {
    queue.clear();  // the radix heap's floor returns to 0
    for (std::uint32_t i = 0; i < n; ++i) queue.push(i, keys[i]);
    while (!queue.empty()) benchmark::DoNotOptimize(queue.pop());
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * n);
}

template <class Q>
void BM_QueueDecreaseKey(benchmark::State& state) {
  const auto n = static_cast<std::uint32_t>(state.range(0));
  urabench::planners::search::PositionArray pos(n, kNotQueued);
  Q queue(&pos);
  for (std::uint32_t i = 0; i < n; ++i) queue.push(i, 1e12 + i);
  std::mt19937 rng(2);
  std::uniform_int_distribution<std::uint32_t> id(0, n - 1);
  double key = 1e12;
  for (auto _ : state) {
    key -= 1.0;  // stays far above the floor (0): valid for the radix heap too
    queue.push_or_update(id(rng), key);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}

template <class Q>
void BM_QueueTrace(benchmark::State& state) {
  const auto n = static_cast<std::uint32_t>(state.range(0));
  urabench::planners::search::PositionArray pos(n, kNotQueued);
  Q queue(&pos);
  std::vector<double> current(n);
  std::mt19937 rng(3);
  std::uniform_int_distribution<std::uint32_t> id(0, n - 1);
  std::uniform_real_distribution<double> dh(0.0, 0.8);
  std::int64_t ops = 0;
  for (auto _ : state) {
    queue.clear();
    for (std::uint32_t i = 0; i < n; i += 2) queue.push(i, current[i] = 10.0 * dh(rng));
    for (std::uint32_t round = 0; round < n && !queue.empty(); ++round) {
      const double f = queue.top_key();
      queue.pop();
      for (int c = 0; c < 3; ++c) {
        const std::uint32_t t = id(rng);
        const double k = f + (c == 2 ? 1.4142135623730951 : 1.0) * dh(rng);
        if (!queue.contains(t) || k < current[t]) {
          queue.push_or_update(t, k);
          current[t] = k;
        }
      }
      ops += 4;
    }
  }
  state.SetItemsProcessed(ops);
}

#define URABENCH_QUEUE_BENCH(fn)                                                         \
  BENCHMARK_TEMPLATE(fn, Binary)->RangeMultiplier(10)->Range(1000, 1000000);             \
  BENCHMARK_TEMPLATE(fn, FourAry)->RangeMultiplier(10)->Range(1000, 1000000);            \
  BENCHMARK_TEMPLATE(fn, Lazy)->RangeMultiplier(10)->Range(1000, 1000000);               \
  BENCHMARK_TEMPLATE(fn, Radix)->RangeMultiplier(10)->Range(1000, 1000000)
URABENCH_QUEUE_BENCH(BM_QueuePushPop);
URABENCH_QUEUE_BENCH(BM_QueueDecreaseKey);
URABENCH_QUEUE_BENCH(BM_QueueTrace);

// The A* core itself with each open list, on the problem the speed target is stated for.
template <class Q>
void BM_AStarQueue(benchmark::State& state) {
  static const urabench::core::ProbabilityGrid map = urabench::bench::blob_map(600, 7);
  struct Model {
    const float* p;
    bool passable(std::uint32_t i) const { return p[i] >= 0.5f; }
    double cost(std::uint32_t, double step_length) const { return step_length; }
  };
  search::GridWorkspace ws;
  Q open;
  const urabench::core::Cell start{5, 5}, goal{594, 590};
  std::uint64_t expanded = 0;
  for (auto _ : state) {
    const auto r = search::best_first_search(ws, open, 600, 600, start, goal, Model{map.data()},
                                             search::OctileHeuristic{goal}, {});
    expanded += r.stats.expanded;
    benchmark::DoNotOptimize(r.cost);
  }
  state.counters["expansions_per_s"] = benchmark::Counter(static_cast<double>(expanded), benchmark::Counter::kIsRate);
}
using AStarBinary = search::IndexedHeap<search::FKey>;
using AStarFourAry = search::IndexedHeap<search::FKey, std::less<search::FKey>, 4>;
using AStarLazy = urabench::testing::LazyQueue<search::FKey>;
using AStarRadixExact = search::RadixHeap<search::FKey, search::AStarRadix<0>>;
using AStarRadixDefault = search::RadixHeap<search::FKey, search::AStarRadix<search::kAStarRadixDropBits>>;
BENCHMARK_TEMPLATE(BM_AStarQueue, AStarBinary)->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_AStarQueue, AStarFourAry)->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_AStarQueue, AStarLazy)->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_AStarQueue, AStarRadixExact)->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_AStarQueue, AStarRadixDefault)->Unit(benchmark::kMillisecond);

}  // namespace
