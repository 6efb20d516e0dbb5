#include "urabench/analysis/tables.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <random>

#include "urabench/analysis/optimality_table.hpp"
#include "urabench/core/error.hpp"
#include "urabench/core/file_write.hpp"

namespace urabench::analysis {
namespace {

std::string problem_key(const Record& r) {
  return fmt::format("{}/{}/{}/{}/{}", r.kind, r.dataset, r.split, r.image, r.problem);
}

std::string paper_dataset_label(const std::string& d) {
  if (d == "mrd") return "MRD";
  if (d == "deepglobe") return "DeepGlobe";
  if (d == "aerial-offroad") return "aerial-offroad (CAVS stand-in)";
  return d;
}

std::string fmt_ci(const Estimate& e, int digits) {
  if (e.n == 0) return "-";
  return fmt::format("{:.{}f} [{:.{}f}, {:.{}f}]", e.mean, digits, e.low, digits, e.high, digits);
}

}  // namespace

FailurePenalty parse_failure_penalty(const std::string& name) {
  if (name == "2max") return FailurePenalty::twice_max;
  if (name == "max") return FailurePenalty::max;
  if (name == "exclude") return FailurePenalty::exclude;
  throw core::InputError(fmt::format("unknown failure penalty '{}' (known: 2max, max, exclude)", name));
}

std::string to_string(FailurePenalty p) {
  switch (p) {
    case FailurePenalty::max: return "max";
    case FailurePenalty::exclude: return "exclude";
    case FailurePenalty::twice_max: break;
  }
  return "2max";
}

Estimate estimate_mean(const std::vector<double>& values, std::uint64_t seed, int resamples) {
  Estimate e;
  e.n = values.size();
  if (values.empty()) return e;
  double sum = 0.0;
  for (double v : values) sum += v;
  e.mean = sum / static_cast<double>(values.size());
  if (values.size() == 1) {
    e.low = e.high = e.mean;
    return e;
  }
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<std::size_t> pick(0, values.size() - 1);
  std::vector<double> means(static_cast<std::size_t>(resamples));
  for (double& m : means) {
    double s = 0.0;
    for (std::size_t i = 0; i < values.size(); ++i) s += values[pick(rng)];
    m = s / static_cast<double>(values.size());
  }
  std::sort(means.begin(), means.end());
  e.low = means[static_cast<std::size_t>(0.025 * (resamples - 1))];
  e.high = means[static_cast<std::size_t>(0.975 * (resamples - 1))];
  return e;
}

std::vector<SummaryRow> summarize(const std::vector<Record>& unordered, FailurePenalty penalty, std::uint64_t seed) {
  const std::vector<Record> records = sorted_by_key(unordered);  // the tables must not depend on record order
  // The penalty for a failure depends on the other planners' results on the same problem.
  std::map<std::string, double> worst_success;
  for (const Record& r : records) {
    if (r.error.empty() && r.reached_goal && r.normalized_length) {
      double& w = worst_success[problem_key(r)];
      w = std::max(w, *r.normalized_length);
    }
  }
  struct Acc {
    SummaryRow row;
    std::vector<double> length, accuracy, expanded, seconds, replans;
  };
  std::map<std::tuple<std::string, std::string, std::string>, Acc> groups;
  for (const Record& r : records) {
    Acc& a = groups[{r.kind, r.dataset, r.planner}];
    a.row.kind = r.kind;
    a.row.dataset = r.dataset;
    a.row.planner = r.planner;
    if (!r.error.empty()) {
      ++a.row.errors;
      continue;
    }
    ++a.row.problems;
    a.expanded.push_back(static_cast<double>(r.expanded));
    a.seconds.push_back(r.seconds);
    if (r.kind == "dynamic") a.replans.push_back(static_cast<double>(r.replans));
    if (r.reached_goal) {
      ++a.row.successes;
      if (r.normalized_length) a.length.push_back(*r.normalized_length);
      if (r.path_accuracy) a.accuracy.push_back(*r.path_accuracy);
      continue;
    }
    if (penalty == FailurePenalty::exclude) continue;
    const auto w = worst_success.find(problem_key(r));
    if (w != worst_success.end()) a.length.push_back(penalty == FailurePenalty::twice_max ? 2.0 * w->second : w->second);
    a.accuracy.push_back(0.0);  // a failure has no feasible path
  }
  std::vector<SummaryRow> rows;
  for (auto& group : groups) {
    // Not a structured binding: a lambda may not capture one before C++20's P1091 (clang 14).
    const auto& key = group.first;
    Acc& a = group.second;
    const auto cell = [&](std::string_view metric) {
      return cell_seed(seed, std::get<0>(key), std::get<1>(key), std::get<2>(key), metric);
    };
    a.row.normalized_length = estimate_mean(a.length, cell("normalized_length"));
    a.row.path_accuracy = estimate_mean(a.accuracy, cell("path_accuracy"));
    a.row.expanded = estimate_mean(a.expanded, cell("expanded"));
    a.row.seconds = estimate_mean(a.seconds, cell("seconds"));
    a.row.replans = estimate_mean(a.replans, cell("replans"));
    a.row.success_rate = a.row.problems ? 100.0 * static_cast<double>(a.row.successes) / static_cast<double>(a.row.problems) : 0.0;
    rows.push_back(a.row);
  }
  return rows;
}

std::string table_markdown(const std::vector<SummaryRow>& rows, const std::string& kind, FailurePenalty penalty) {
  const bool dynamic = kind == "dynamic";
  std::string md = dynamic ? "### Table III: replanned path\n\n" : "### Table II: initial path\n\n";
  md += fmt::format("Means over problems with 95% bootstrap intervals; failures count as `{}` in the normalized "
                    "length and 0 % in path accuracy. Paper: the published value for the same dataset and "
                    "planner.\n\n", to_string(penalty));
  if (dynamic) {
    md += "| dataset | planner | N | success % | norm. length | path acc. % | expanded | replans | time s | paper norm. length | paper \"nodes expanded\" (= replans) |\n";
    md += "|---|---|---:|---:|---|---|---:|---:|---:|---:|---:|\n";
  } else {
    md += "| dataset | planner | N | success % | norm. length | path acc. % | expanded | time ms | paper length / acc. / success / expanded |\n";
    md += "|---|---|---:|---:|---|---|---:|---:|---|\n";
  }
  for (const SummaryRow& r : rows) {
    if (r.kind != kind) continue;
    const auto paper = paper_values(kind, r.dataset, r.planner);
    std::string n = std::to_string(r.problems) + (r.errors ? fmt::format(" (+{} errors)", r.errors) : "");
    if (dynamic) {
      md += fmt::format("| {} | {} | {} | {:.1f} | {} | {} | {:.0f} | {:.1f} | {:.3f} | {} | {} |\n",
                        paper_dataset_label(r.dataset), r.planner, n, r.success_rate, fmt_ci(r.normalized_length, 2),
                        fmt_ci(r.path_accuracy, 1), r.expanded.mean, r.replans.mean, r.seconds.mean,
                        paper ? fmt::format("{:.2f}", paper->normalized_length) : "-",
                        paper ? fmt::format("{:.0f}", paper->expanded) : "-");
    } else {
      md += fmt::format("| {} | {} | {} | {:.1f} | {} | {} | {:.0f} | {:.2f} | {} |\n", paper_dataset_label(r.dataset),
                        r.planner, n, r.success_rate, fmt_ci(r.normalized_length, 2), fmt_ci(r.path_accuracy, 1),
                        r.expanded.mean, 1000.0 * r.seconds.mean,
                        paper ? fmt::format("{:.2f} / {:.2f} / {:.2f} / {:.0f}", paper->normalized_length,
                                            *paper->path_accuracy, *paper->success_rate, paper->expanded)
                              : "-");
    }
  }
  return md;
}

std::string table_latex(const std::vector<SummaryRow>& rows, const std::string& kind) {
  const bool dynamic = kind == "dynamic";
  std::string tex = "\\begin{tabular}{llrrrrr}\n\\toprule\n";
  tex += dynamic ? "Dataset & Method & Norm.\\ Path Length & Path Acc.\\ (\\%) & Success (\\%) & Expanded & Replans \\\\\n"
                 : "Dataset & Method & Norm.\\ Path Length & Path Acc.\\ (\\%) & Success (\\%) & Avg.\\ Nodes Expanded & Time (ms) \\\\\n";
  tex += "\\midrule\n";
  std::string last;
  for (const SummaryRow& r : rows) {
    if (r.kind != kind) continue;
    if (!last.empty() && last != r.dataset) tex += "\\midrule\n";
    const std::string d = last == r.dataset ? "" : paper_dataset_label(r.dataset);
    last = r.dataset;
    tex += fmt::format("{} & {} & {:.2f} & {:.2f} & {:.2f} & {:.0f} & {} \\\\\n", d, r.planner, r.normalized_length.mean,
                       r.path_accuracy.mean, r.success_rate, r.expanded.mean,
                       dynamic ? fmt::format("{:.1f}", r.replans.mean) : fmt::format("{:.2f}", 1000.0 * r.seconds.mean));
  }
  tex += "\\bottomrule\n\\end{tabular}\n";
  return tex;
}

std::string table_csv(const std::vector<SummaryRow>& rows, const std::string& kind) {
  std::string csv =
      "kind,dataset,planner,problems,errors,success_rate,normalized_length,normalized_length_low,normalized_length_high,"
      "path_accuracy,path_accuracy_low,path_accuracy_high,expanded,seconds,replans\n";
  for (const SummaryRow& r : rows) {
    if (r.kind != kind) continue;
    csv += fmt::format("{},{},{},{},{},{:.4f},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g}\n", r.kind,
                       r.dataset, r.planner, r.problems, r.errors, r.success_rate, r.normalized_length.mean,
                       r.normalized_length.low, r.normalized_length.high, r.path_accuracy.mean, r.path_accuracy.low,
                       r.path_accuracy.high, r.expanded.mean, r.seconds.mean, r.replans.mean);
  }
  return csv;
}

void write_file_atomic(const std::filesystem::path& path, const std::string& text) {
  core::write_file_atomic(path, text);
}

std::string write_tables(const std::filesystem::path& dir, const std::vector<Record>& records, FailurePenalty penalty,
                         std::uint64_t seed, std::size_t missing_cases, const std::string& footer) {
  const std::string md_footer = footer.empty() ? "" : "\n" + footer + "\n";
  const std::string tex_footer = footer.empty() ? "" : "% " + footer + "\n";
  const auto rows = summarize(records, penalty, seed);
  const std::string partial =
      missing_cases == 0 ? ""
                         : fmt::format("PARTIAL: {} case(s) of the experiment are missing (merged with --allow-missing); "
                                       "the values below are over the cases present only.",
                                       missing_cases);
  std::string all;
  for (const std::string kind : {"static", "dynamic"}) {
    if (std::none_of(rows.begin(), rows.end(), [&](const SummaryRow& r) { return r.kind == kind; })) continue;
    const std::string md =
        (partial.empty() ? "" : "> **" + partial + "**\n\n") + table_markdown(rows, kind, penalty) + md_footer;
    write_file_atomic(dir / fmt::format("table_{}.md", kind), md);
    write_file_atomic(dir / fmt::format("table_{}.tex", kind),
                      (partial.empty() ? "" : "% " + partial + "\n") + table_latex(rows, kind) + tex_footer);
    write_file_atomic(dir / fmt::format("table_{}.csv", kind), table_csv(rows, kind));
    all += md + "\n";
  }
  if (const auto optima = summarize_optimality(records); !optima.empty()) {
    const std::string md = (partial.empty() ? "" : "> **" + partial + "**\n\n") + optimality_markdown(optima) + md_footer;
    write_file_atomic(dir / "table_optimality.md", md);
    write_file_atomic(dir / "table_optimality.tex",
                      (partial.empty() ? "" : "% " + partial + "\n") + optimality_latex(optima) + tex_footer);
    write_file_atomic(dir / "table_optimality.csv", optimality_csv(optima));
    all += md + "\n";
  }
  return all;
}

}  // namespace urabench::analysis
