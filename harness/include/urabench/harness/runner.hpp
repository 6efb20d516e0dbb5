#pragma once
// Runs an experiment: every planner on every fixed problem of every dataset, in parallel with TBB,
// appending one record per case, then writes the tables.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "urabench/harness/experiment.hpp"

namespace urabench::datasets {
class ProbabilitySource;
}

namespace urabench::harness {

struct RunOptions {
  std::filesystem::path out = "runs/latest";
  int threads = 0;  // 0 = all hardware threads
  int shard_index = 0;
  int shard_count = 1;
  // Without resume, a directory that already holds a run is refused, or with overwrite cleared first
  // (RunDirectory::clear); a run never mixes its files with another's. With resume, the directory's
  // manifest must hold this experiment's identity and shard (experiment_identity.hpp).
  bool resume = false;
  bool overwrite = false;
  bool save_paths = false;
  bool progress = true;
  std::optional<std::filesystem::path> data_root;  // overrides the experiment's and $URABENCH_DATA
  double time_budget_seconds = 0.0;  // > 0: no new case starts once this much wall time is spent
  // Only enumerate: fill RunSummary::case_keys and return; nothing is run or written.
  bool list_only = false;
  // The experiment's [source], already built by the caller from exactly that table (a sweep builds
  // each point's once, so a model source loads its networks once); null: the runner builds it.
  std::shared_ptr<const datasets::ProbabilitySource> source;
};

struct RunSummary {
  std::size_t cases = 0;      // in this shard
  std::size_t ran = 0;        // run now
  std::size_t resumed = 0;    // already in the records
  std::size_t errors = 0;     // error records among all records
  std::size_t not_run = 0;    // left unscheduled because the time budget was spent or a write failed
  std::size_t recorded = 0;   // records in records.jsonl at the end
  // Non-empty when a write failed: the run stopped scheduling, the tables were not written, and
  // --resume finishes the rest once the cause (e.g. a full disk) is gone.
  std::string write_error;
  // Records of optimal planners whose cost missed a known optimum (MovingAI), with their keys and reasons.
  std::vector<std::string> optimality_failures;
  std::optional<double> not_run_seconds;  // estimated wall time they need (from the cases that ran)
  std::vector<std::string> skipped;  // datasets not present, with the reason
  std::string tables_markdown;
  double seconds = 0.0;
  // With list_only: the key of every case of the experiment (all shards) in the runner's fixed order;
  // case i belongs to shard i % shard_count.
  std::vector<std::string> case_keys;
};

// "i/N" -> (i, N); throws core::InputError.
std::pair<int, int> parse_shard(const std::string& text);

// Stable 64-bit seed for a case from its parts (does not depend on threads or order).
std::uint64_t case_seed(std::uint64_t run_seed, const std::string& a, const std::string& b = "",
                        const std::string& c = "", const std::string& d = "");
// The two seeds a run derives, named once so that every reader of a run (map scores, figures)
// derives them as the runner does: an image's maps, and a planner's plan of one problem.
inline std::uint64_t image_seed(std::uint64_t run_seed, const std::string& dataset, const std::string& split,
                                const std::string& stem) {
  return case_seed(run_seed, dataset, split, stem);
}
inline std::uint64_t planning_seed(std::uint64_t run_seed, const std::string& dataset, const std::string& image,
                                   int problem, const std::string& planner_label) {
  return case_seed(run_seed, dataset, image, std::to_string(problem), planner_label);
}

// Peak memory of a run, estimated before it starts: every worker holds one workspace per planner
// (g, parent, heap position, stamp and heap entry: ~32 bytes per cell) and one image's maps
// (float probability + byte mask: 5 bytes per cell).
inline constexpr std::uint64_t kWorkspaceBytesPerCell = 32;
inline constexpr std::uint64_t kMapBytesPerCell = 5;
std::uint64_t estimate_run_bytes(std::uint64_t cells, std::size_t planners, int threads);
// Memory the system can give this process now (MemAvailable, else sysconf(_SC_AVPHYS_PAGES)).
std::uint64_t available_memory_bytes();
// Throws core::InputError with the estimate when it exceeds `available` bytes.
void check_run_memory(int grid_width, int grid_height, std::size_t planners, int threads, std::uint64_t available);

RunSummary run_experiment(const Experiment& experiment, const RunOptions& options);

}  // namespace urabench::harness
