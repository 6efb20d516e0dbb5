#pragma once
// Runs an experiment: every planner on every fixed problem of every dataset, in parallel with TBB,
// appending one record per case, then writes the tables.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "urabench/harness/experiment.hpp"

namespace urabench::harness {

struct RunOptions {
  std::filesystem::path out = "runs/latest";
  int threads = 0;  // 0 = all hardware threads
  int shard_index = 0;
  int shard_count = 1;
  bool resume = false;
  bool save_paths = false;
  bool progress = true;
  std::optional<std::filesystem::path> data_root;  // overrides the experiment's and $URABENCH_DATA
};

struct RunSummary {
  std::size_t cases = 0;      // in this shard
  std::size_t ran = 0;        // run now
  std::size_t resumed = 0;    // already in the records
  std::size_t errors = 0;     // error records among all records
  std::vector<std::string> skipped;  // datasets not present, with the reason
  std::string tables_markdown;
  double seconds = 0.0;
};

// "i/N" -> (i, N); throws core::InputError.
std::pair<int, int> parse_shard(const std::string& text);

// Stable 64-bit seed for a case from its parts (does not depend on threads or order).
std::uint64_t case_seed(std::uint64_t run_seed, const std::string& a, const std::string& b = "",
                        const std::string& c = "", const std::string& d = "");

RunSummary run_experiment(const Experiment& experiment, const RunOptions& options);

}  // namespace urabench::harness
