#pragma once
// Benchmark scaling curves from Google Benchmark's JSON output (`urabench_bench
// --benchmark_format=json`): every benchmark whose name carries a `cells:N` argument (ArgName
// "cells"), or that reports a `cells` counter (its trailing size argument is then dropped from the
// name), becomes one series of (grid cells, seconds, byte counters; `X_bytes_per_cell` counters are
// multiplied back to totals).
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace urabench::analysis::figures {

struct ScalingPoint {
  double cells = 0.0;
  double seconds = 0.0;                  // real time per iteration (median of repetitions when given)
  std::map<std::string, double> bytes;   // counters whose name contains "bytes" (workspace_bytes, max_bytes_used)
};

struct ScalingSeries {
  std::string family;  // the name without its cells argument, e.g. "BM_AStar/open"
  std::vector<ScalingPoint> points;  // sorted by cells
};

// Throws core::InputError when the document has no "benchmarks" array or an entry is malformed.
std::vector<ScalingSeries> scaling_series(const nlohmann::json& document);
std::vector<ScalingSeries> read_scaling_series(const std::filesystem::path& file);

}  // namespace urabench::analysis::figures
