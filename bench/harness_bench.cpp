// Harness throughput: the whole of experiments/paper-mrd.toml (Tables II and III on the MRD test
// split: map loading, every planner and replanner on the authors' 49 problems, records, tables) at
// 1 and 2 threads in the same iteration, so the speed-up is a ratio of measurements taken back to
// back on the same machine. Without the MRD data it runs the synthetic test set instead
// (same planners), which needs nothing on disk.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <limits>
#include <stdexcept>
#include <string>

#include "urabench/datasets/dataset.hpp"
#include "urabench/harness/experiment.hpp"
#include "urabench/harness/runner.hpp"

namespace {

namespace fs = std::filesystem;
using urabench::harness::Experiment;

Experiment harness_experiment() {
  Experiment e = urabench::harness::load_experiment(fs::path(URABENCH_SOURCE_DIR) / "experiments" / "paper-mrd.toml");
  const auto root = urabench::datasets::data_root();
  if (!root || !urabench::datasets::dataset_present("mrd", *root)) {
    e.datasets.front().name = "synthetic";
    e.datasets.front().problems = fs::path(URABENCH_SOURCE_DIR) / "datasets" / "problems" / "synthetic-test.csv";
  }
  return e;
}

double run_seconds(const Experiment& e, int threads, const fs::path& out, std::size_t& cases) {
  urabench::harness::RunOptions options;
  options.out = out;
  options.threads = threads;
  options.progress = false;
  fs::remove_all(out);
  const auto t0 = std::chrono::steady_clock::now();
  const auto summary = urabench::harness::run_experiment(e, options);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (summary.errors > 0 || summary.ran == 0) throw std::runtime_error("harness benchmark: the run had errors");
  cases = summary.ran;
  return seconds;
}

void BM_HarnessThroughput(benchmark::State& state) {
  const Experiment e = harness_experiment();
  const fs::path out = fs::temp_directory_path() / "urabench-harness-bench";
  double one = 0, two = 0;
  std::size_t cases = 0;
  for (auto _ : state) {
    // Two rounds of (1 thread, 2 threads), keeping each count's faster run: the machine's noise
    // only ever adds time, so the minimum is the steadiest estimate of each.
    one = two = std::numeric_limits<double>::infinity();
    for (int round = 0; round < 2; ++round) {
      one = std::min(one, run_seconds(e, 1, out / "t1", cases));
      two = std::min(two, run_seconds(e, 2, out / "t2", cases));
    }
    state.SetIterationTime(one + two);
  }
  fs::remove_all(out);
  state.counters["cases"] = static_cast<double>(cases);
  state.counters["seconds_1_thread"] = one;
  state.counters["seconds_2_threads"] = two;
  state.counters["cases_per_s_1_thread"] = static_cast<double>(cases) / one;
  state.counters["cases_per_s_2_threads"] = static_cast<double>(cases) / two;
  state.counters["speedup_2_threads"] = one / two;
  state.SetLabel(e.datasets.front().name);
}
BENCHMARK(BM_HarnessThroughput)->UseManualTime()->Iterations(1)->Unit(benchmark::kSecond);

}  // namespace
