#include "urabench/analysis/optimality_table.hpp"

#include "urabench/analysis/table_order.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

namespace urabench::analysis {

std::vector<OptimalityRow> summarize_optimality(const std::vector<Record>& unordered) {
  const std::vector<Record> records = sorted_by_key(unordered);  // sums in one order, whatever the scheduling
  struct Acc {
    OptimalityRow row;
    double suboptimality_sum = 0.0, expanded_sum = 0.0;
    std::size_t suboptimality_n = 0;
  };
  std::map<std::tuple<std::string, std::string, std::string>, Acc> groups;
  for (const Record& r : records) {
    if (!r.optimal_length) continue;
    Acc& a = groups[{r.dataset, r.image, r.planner}];
    a.row.dataset = r.dataset;
    a.row.map = r.image;
    a.row.planner = r.planner;
    if (!r.error.empty()) {
      ++a.row.errors;
      continue;
    }
    ++a.row.problems;
    a.expanded_sum += static_cast<double>(r.expanded);
    if (!r.optimality_failure.empty()) ++a.row.check_failures;
    if (!r.reached_goal || !r.cost) continue;
    ++a.row.solved;
    const double optimal = *r.optimal_length;
    if (std::abs(*r.cost - optimal) <= r.optimal_tolerance) ++a.row.optimal;
    if (optimal > 0.0) {
      // Costs within the tolerance count as exactly optimal, so rounding in the file shows as 0.
      const double s = std::abs(*r.cost - optimal) <= r.optimal_tolerance ? 0.0 : *r.cost / optimal - 1.0;
      a.suboptimality_sum += s;
      a.row.max_suboptimality = a.suboptimality_n == 0 ? s : std::max(a.row.max_suboptimality, s);
      ++a.suboptimality_n;
    }
  }
  std::vector<OptimalityRow> rows;
  for (auto& [key, a] : groups) {
    if (a.suboptimality_n > 0) a.row.mean_suboptimality = a.suboptimality_sum / static_cast<double>(a.suboptimality_n);
    if (a.row.problems > 0) a.row.mean_expanded = a.expanded_sum / static_cast<double>(a.row.problems);
    rows.push_back(a.row);
  }
  return rows;
}

namespace {
double percent(std::size_t part, std::size_t whole) {
  return whole ? 100.0 * static_cast<double>(part) / static_cast<double>(whole) : 0.0;
}
}  // namespace

std::string optimality_markdown(const std::vector<OptimalityRow>& rows) {
  std::string md = "### Benchmarks with known optima (MovingAI)\n\n";
  md += "Suboptimality is cost / optimal length - 1 over the solved scenarios (a cost within the scenario's "
        "rounding tolerance counts as 0). \"optimal %\" is the share of scenarios solved at the optimal length; "
        "\"check failures\" counts results of optimal planners (dijkstra, astar) that missed it, which fail the "
        "run.\n\n";
  md += "| dataset | map | planner | N | solved % | optimal % | mean subopt. | max subopt. | expanded | check failures |\n";
  md += "|---|---|---|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const OptimalityRow& r : rows) {
    const std::string n = std::to_string(r.problems) + (r.errors ? fmt::format(" (+{} errors)", r.errors) : "");
    md += fmt::format("| {} | {} | {} | {} | {:.1f} | {:.1f} | {:.4g} | {:.4g} | {:.0f} | {} |\n", r.dataset, r.map,
                      r.planner, n, percent(r.solved, r.problems), percent(r.optimal, r.problems), r.mean_suboptimality,
                      r.max_suboptimality, r.mean_expanded, r.check_failures);
  }
  return md;
}

std::string optimality_latex(const std::vector<OptimalityRow>& rows) {
  std::string tex = "\\begin{tabular}{lllrrrrrr}\n\\toprule\n";
  tex += "Dataset & Map & Method & N & Solved (\\%) & Optimal (\\%) & Mean subopt. & Max subopt. & Check failures \\\\\n";
  tex += "\\midrule\n";
  for (const OptimalityRow& r : rows) {
    tex += fmt::format("{} & {} & {} & {} & {:.1f} & {:.1f} & {:.4g} & {:.4g} & {} \\\\\n", r.dataset, r.map, r.planner,
                       r.problems, percent(r.solved, r.problems), percent(r.optimal, r.problems), r.mean_suboptimality,
                       r.max_suboptimality, r.check_failures);
  }
  tex += "\\bottomrule\n\\end{tabular}\n";
  return tex;
}

std::string optimality_csv(const std::vector<OptimalityRow>& rows) {
  std::string csv = "dataset,map,planner,problems,errors,solved,optimal,check_failures,mean_suboptimality,"
                    "max_suboptimality,mean_expanded\n";
  for (const OptimalityRow& r : rows) {
    csv += fmt::format("{},{},{},{},{},{},{},{},{:.6g},{:.6g},{:.6g}\n", r.dataset, r.map, r.planner, r.problems,
                       r.errors, r.solved, r.optimal, r.check_failures, r.mean_suboptimality, r.max_suboptimality,
                       r.mean_expanded);
  }
  return csv;
}

}  // namespace urabench::analysis
