#pragma once
// DIR/report.md and DIR/report.html of a run: the manifest (config, versions, machine, commit), the
// tables with the paper's values beside ours, the figures, and a generated paragraph of where the
// run differs from the paper (Tables II and III) and by how much.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "urabench/analysis/figures/report_document.hpp"
#include "urabench/analysis/tables.hpp"

namespace urabench::analysis::figures {

// One (kind, dataset, planner) row that the paper also reports.
struct PaperComparison {
  std::string kind, dataset, planner;
  std::size_t problems = 0;
  double ours_length = 0, paper_length = 0;
  std::optional<double> ours_accuracy, paper_accuracy, ours_success, paper_success;  // static only
  // Static: nodes expanded. Dynamic: our replans against the paper's column, which counted replans.
  double ours_count = 0, paper_count = 0;
};

std::vector<PaperComparison> compare_with_paper(const std::vector<SummaryRow>& rows);

// Relative difference in percent, (ours - paper) / paper.
double relative_difference(double ours, double paper);

// The generated "where we differ" paragraph(s); `rows` names the datasets without paper values.
std::vector<std::string> difference_paragraphs(const std::vector<PaperComparison>& comparisons,
                                               const std::vector<SummaryRow>& rows);

struct FigureRef {
  std::string section;  // e.g. "synthetic: planned paths"
  std::string path;     // relative to the run directory
  std::string caption;
};

struct RunReportInput {
  nlohmann::json manifest;
  std::vector<SummaryRow> rows;
  FailurePenalty penalty = FailurePenalty::twice_max;
  std::vector<std::string> table_files;  // relative names present in the run directory
  std::vector<FigureRef> figures;
  std::vector<std::string> notes;  // what was skipped, and why
};

ReportDocument run_report(const RunReportInput& input);
// Writes report.md and report.html into dir (atomically).
void write_run_report(const std::filesystem::path& dir, const ReportDocument& report);

}  // namespace urabench::analysis::figures
