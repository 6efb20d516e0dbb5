#pragma once
// The paper's Tables II (initial path) and III (replanned path), computed from records only.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "urabench/analysis/record.hpp"
#include "urabench/analysis/table_order.hpp"

namespace urabench::analysis {

// How a failed run enters the mean normalized length (PAPER-FACTS.md section 4).
enum class FailurePenalty {
  twice_max,  // "2max": 2 x the largest finite normalized length among the planners on that problem (the authors' code)
  max,        // "max": the largest finite normalized length among the planners on that problem (the paper's text)
  exclude,    // "exclude": failures are left out of length and accuracy means
};
FailurePenalty parse_failure_penalty(const std::string& name);
std::string to_string(FailurePenalty p);

// A mean with its 95% percentile-bootstrap confidence interval.
struct Estimate {
  double mean = 0.0, low = 0.0, high = 0.0;
  std::size_t n = 0;
};
Estimate estimate_mean(const std::vector<double>& values, std::uint64_t seed, int resamples = 1000);

struct SummaryRow {
  std::string kind, dataset, planner;
  std::size_t problems = 0, successes = 0, errors = 0;
  Estimate normalized_length, path_accuracy, expanded, seconds, replans;
  double success_rate = 0.0;  // percent
};

// One row per (kind, dataset, planner), sorted; error records are counted, not averaged. The result
// depends on the set of records, not their order (table_order.hpp): they are sorted by key first, and
// each interval's bootstrap is seeded by cell_seed(seed, kind, dataset, planner, metric), where seed
// is the experiment's.
std::vector<SummaryRow> summarize(const std::vector<Record>& records, FailurePenalty penalty,
                                  std::uint64_t seed = kDefaultTableSeed);

// The published values of the paper for a dataset/planner, when there are any.
struct PaperValues {
  double normalized_length;
  std::optional<double> path_accuracy, success_rate;
  double expanded;  // Table III: the authors' code counted replans here
};
std::optional<PaperValues> paper_values(const std::string& kind, const std::string& dataset, const std::string& planner);

std::string table_markdown(const std::vector<SummaryRow>& rows, const std::string& kind, FailurePenalty penalty);
std::string table_latex(const std::vector<SummaryRow>& rows, const std::string& kind);
std::string table_csv(const std::vector<SummaryRow>& rows, const std::string& kind);

// Writes table_static.{md,tex,csv} and table_dynamic.{md,tex,csv} (for the kinds present), and
// table_optimality.{md,tex,csv} when records carry known optima (optimality_table.hpp), into dir,
// each through a temporary file and a rename. Returns the Markdown of every table written. `seed` is
// the experiment's (see summarize); missing_cases > 0 (a partial merge) is stated above each table;
// a footer (one line: which planner parameters differ from the defaults) goes below each Markdown and
// LaTeX table (as a `%` comment there).
std::string write_tables(const std::filesystem::path& dir, const std::vector<Record>& records, FailurePenalty penalty,
                         std::uint64_t seed = kDefaultTableSeed, std::size_t missing_cases = 0,
                         const std::string& footer = "");

// Writes text to path atomically (core::write_file_atomic: temporary file in the same folder, every
// write checked, then rename; the temporary file is removed on failure).
void write_file_atomic(const std::filesystem::path& path, const std::string& text);

}  // namespace urabench::analysis
