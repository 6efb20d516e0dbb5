// The reference workload of the CI performance gate: `urabench compare` divides every benchmark's
// time by this one's from the same run, so a slower or busier machine does not fail the gate.
// std::sort of seeded integers: branchy and cache-bound like the searches, and no project code.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <random>
#include <vector>

namespace {

void BM_Reference(benchmark::State& state) {
  std::vector<std::uint32_t> keys(1 << 18);
  std::mt19937 rng(12345);
  for (auto& k : keys) k = static_cast<std::uint32_t>(rng());
  std::vector<std::uint32_t> work;
  for (auto _ : state) {
    work = keys;
    std::sort(work.begin(), work.end());
    benchmark::DoNotOptimize(work.data());
  }
}
BENCHMARK(BM_Reference)->Unit(benchmark::kMillisecond);

}  // namespace
