// Indexed binary heap: push, pop, decrease-key at several sizes.
#include <benchmark/benchmark.h>

#include <random>

#include "urabench/planners/search/indexed_heap.hpp"

namespace {

using urabench::planners::search::IndexedHeap;
using urabench::planners::search::kNotQueued;

void BM_HeapPushPop(benchmark::State& state) {
  const auto n = static_cast<std::uint32_t>(state.range(0));
  std::vector<std::int32_t> pos(n, kNotQueued);
  IndexedHeap<double> heap(&pos);
  heap.reserve(n);
  std::mt19937 rng(1);
  std::vector<double> keys(n);
  for (auto& k : keys) k = std::uniform_real_distribution<double>(0, 1e6)(rng);
  for (auto _ : state) {
    for (std::uint32_t i = 0; i < n; ++i) heap.push(i, keys[i]);
    while (!heap.empty()) benchmark::DoNotOptimize(heap.pop());
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * n);
}
BENCHMARK(BM_HeapPushPop)->RangeMultiplier(10)->Range(1000, 1000000);

void BM_HeapDecreaseKey(benchmark::State& state) {
  const auto n = static_cast<std::uint32_t>(state.range(0));
  std::vector<std::int32_t> pos(n, kNotQueued);
  IndexedHeap<double> heap(&pos);
  std::mt19937 rng(2);
  for (std::uint32_t i = 0; i < n; ++i) heap.push(i, 1e9 + i);
  std::uniform_int_distribution<std::uint32_t> id(0, n - 1);
  double key = 1e9;
  for (auto _ : state) {
    key -= 1.0;
    heap.push_or_update(id(rng), key);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}
BENCHMARK(BM_HeapDecreaseKey)->RangeMultiplier(10)->Range(1000, 1000000);

}  // namespace
