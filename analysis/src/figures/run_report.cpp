#include "urabench/analysis/figures/run_report.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "urabench/analysis/figures/palette.hpp"

namespace urabench::analysis::figures {
namespace {

std::string dataset_label(const std::string& d) {
  if (d == "mrd") return "MRD";
  if (d == "deepglobe") return "DeepGlobe";
  if (d == "aerial-offroad") return "aerial-offroad (CAVS stand-in)";
  return d;
}

std::string kind_label(const std::string& kind) {
  return kind == "dynamic" ? "replanned path, Table III" : "initial path, Table II";
}

std::string json_text(const nlohmann::json& j, const nlohmann::json::json_pointer& at) {
  if (!j.contains(at)) return "-";
  const auto& v = j.at(at);
  return v.is_string() ? v.get<std::string>() : v.dump();
}

std::string signed_percent(double v) { return fmt::format("{:+.1f} %", v); }

// The planners of a group sorted by a value, as "A* < URA*" (ties keep the given order).
std::string ranking(std::vector<std::pair<std::string, double>> v) {
  std::stable_sort(v.begin(), v.end(), [](const auto& a, const auto& b) { return a.second < b.second; });
  std::string s;
  for (const auto& [name, value] : v) s += (s.empty() ? "" : " < ") + display_name(name);
  return s;
}

void add_manifest(ReportDocument& doc, const nlohmann::json& m) {
  using P = nlohmann::json::json_pointer;
  doc.heading(2, "Run");
  std::vector<std::vector<std::string>> rows = {
      {"experiment", json_text(m, P("/experiment/name"))},
      {"description", json_text(m, P("/experiment/description"))},
      {"seed", json_text(m, P("/experiment/seed"))},
      {"grid", json_text(m, P("/experiment/grid"))},
      {"probability source", json_text(m, P("/source/name")) + " " + json_text(m, P("/source/parameters"))},
      {"failure penalty", json_text(m, P("/experiment/failure_penalty"))},
      {"started", json_text(m, P("/started"))},
      {"status", json_text(m, P("/status"))},
      {"seconds", json_text(m, P("/seconds"))},
      {"shard", json_text(m, P("/shard"))},
      {"commit", json_text(m, P("/git/commit")) + (m.value(P("/git/dirty"), false) ? " (uncommitted changes)" : "")},
      {"machine", json_text(m, P("/machine/cpu")) + ", " + json_text(m, P("/machine/threads_used")) + " of " +
                      json_text(m, P("/machine/hardware_threads")) + " threads, host " +
                      json_text(m, P("/machine/hostname"))},
  };
  if (m.contains("versions") && m.at("versions").is_object()) {
    for (const auto& [k, v] : m.at("versions").items()) rows.push_back({"version: " + k, v.is_string() ? v.get<std::string>() : v.dump()});
  }
  doc.table({"field", "value"}, rows);
  doc.link("manifest.json", "manifest.json (the complete manifest)");
  if (m.contains("experiment")) doc.preformatted(m.at("experiment").dump(2));
}

void add_comparison_table(ReportDocument& doc, const std::vector<PaperComparison>& cs) {
  doc.heading(2, "Paper values beside ours");
  if (cs.empty()) {
    doc.paragraph("The paper publishes no values for the datasets of this run.");
    return;
  }
  std::vector<std::vector<std::string>> rows;
  for (const PaperComparison& c : cs) {
    const bool dynamic = c.kind == "dynamic";
    rows.push_back({kind_label(c.kind), dataset_label(c.dataset), display_name(c.planner), std::to_string(c.problems),
                    fmt::format("{:.2f}", c.ours_length), fmt::format("{:.2f}", c.paper_length),
                    signed_percent(relative_difference(c.ours_length, c.paper_length)),
                    c.ours_accuracy ? fmt::format("{:.1f}", *c.ours_accuracy) : "-",
                    c.paper_accuracy ? fmt::format("{:.2f}", *c.paper_accuracy) : "-",
                    c.ours_success ? fmt::format("{:.1f}", *c.ours_success) : "-",
                    c.paper_success ? fmt::format("{:.2f}", *c.paper_success) : "-",
                    fmt::format("{:.0f}{}", c.ours_count, dynamic ? " replans" : ""), fmt::format("{:.0f}", c.paper_count)});
  }
  doc.table({"table", "dataset", "planner", "N", "norm. length", "paper", "diff.", "path acc. %", "paper", "success %",
             "paper", "expanded (Table III: replans)", "paper"},
            rows);
}

}  // namespace

double relative_difference(double ours, double paper) { return paper != 0.0 ? 100.0 * (ours - paper) / paper : 0.0; }

std::vector<PaperComparison> compare_with_paper(const std::vector<SummaryRow>& rows) {
  std::vector<PaperComparison> out;
  for (const SummaryRow& r : rows) {
    const auto p = paper_values(r.kind, r.dataset, r.planner);
    if (!p || r.normalized_length.n == 0) continue;
    PaperComparison c{r.kind, r.dataset, r.planner, r.problems, r.normalized_length.mean, p->normalized_length,
                      {}, p->path_accuracy, {}, p->success_rate, 0.0, p->expanded};
    if (r.kind == "dynamic") {
      c.ours_count = r.replans.mean;
    } else {
      c.ours_count = r.expanded.mean;
      if (r.path_accuracy.n) c.ours_accuracy = r.path_accuracy.mean;
      c.ours_success = r.success_rate;
    }
    out.push_back(c);
  }
  return out;
}

std::vector<std::string> difference_paragraphs(const std::vector<PaperComparison>& cs, const std::vector<SummaryRow>& rows) {
  std::vector<std::string> out;
  std::map<std::string, bool> compared;
  for (const SummaryRow& r : rows) compared[r.dataset] = compared[r.dataset];
  for (const PaperComparison& c : cs) compared[c.dataset] = true;
  std::string without;
  for (const auto& [d, yes] : compared) {
    if (!yes) without += (without.empty() ? "" : ", ") + dataset_label(d);
  }
  if (cs.empty()) {
    out.push_back(fmt::format("No dataset of this run ({}) has published values in the paper, so the tables stand "
                              "alone; run an experiment on MRD or DeepGlobe to compare with Tables II and III.",
                              without.empty() ? "none" : without));
    return out;
  }
  std::map<std::pair<std::string, std::string>, std::vector<const PaperComparison*>> groups;
  for (const PaperComparison& c : cs) groups[{c.kind, c.dataset}].push_back(&c);
  const PaperComparison* largest = nullptr;
  std::vector<std::pair<std::pair<std::string, std::string>, std::vector<const PaperComparison*>>> ordered(groups.begin(),
                                                                                                           groups.end());
  // Table II before Table III, as in the paper.
  std::stable_sort(ordered.begin(), ordered.end(), [](const auto& a, const auto& b) {
    return (a.first.first == "static") > (b.first.first == "static");
  });
  for (const auto& [key, group] : ordered) {
    std::string s = fmt::format("On {} ({}, {} problems), the mean normalized length differs from the paper's by ",
                                dataset_label(key.second), kind_label(key.first), group.front()->problems);
    std::vector<std::pair<std::string, double>> ours, paper;
    for (std::size_t i = 0; i < group.size(); ++i) {
      const PaperComparison& c = *group[i];
      s += fmt::format("{}{} for {} ({:.2f} against {:.2f})", i == 0 ? "" : (i + 1 == group.size() ? " and " : ", "),
                       signed_percent(relative_difference(c.ours_length, c.paper_length)), display_name(c.planner),
                       c.ours_length, c.paper_length);
      ours.emplace_back(c.planner, c.ours_length);
      paper.emplace_back(c.planner, c.paper_length);
      if (!largest || std::abs(relative_difference(c.ours_length, c.paper_length)) >
                          std::abs(relative_difference(largest->ours_length, largest->paper_length))) {
        largest = &c;
      }
    }
    s += ". ";
    std::string successes;
    for (const PaperComparison* c : group) {
      if (!c->ours_success || !c->paper_success) continue;
      const double d = *c->ours_success - *c->paper_success;
      if (std::abs(d) >= 5.0) {
        successes += fmt::format("{}{} {:.1f} % against {:.1f} %", successes.empty() ? "" : ", ", display_name(c->planner),
                                 *c->ours_success, *c->paper_success);
      }
    }
    if (!successes.empty()) s += "Success rates differ by 5 points or more: " + successes + ". ";
    const std::string ro = ranking(ours), rp = ranking(paper);
    if (group.size() > 1) {
      s += ro == rp ? fmt::format("The paper's ordering by length ({}) is reproduced.", rp)
                    : fmt::format("The ordering by length differs: ours {}, the paper's {}.", ro, rp);
    }
    if (key.first == "dynamic") s += " The paper's Table III count is compared with our replans, which is what the authors' code counted.";
    out.push_back(s);
  }
  std::string close = fmt::format("The largest difference in normalized length is {} for {} on {} ({}).",
                                  signed_percent(relative_difference(largest->ours_length, largest->paper_length)),
                                  display_name(largest->planner), dataset_label(largest->dataset), kind_label(largest->kind));
  if (!without.empty()) close += fmt::format(" {} has no published values and is not compared.", without);
  out.push_back(close);
  return out;
}

ReportDocument run_report(const RunReportInput& in) {
  const std::string name = in.manifest.value(nlohmann::json::json_pointer("/experiment/name"), std::string("run"));
  ReportDocument doc(fmt::format("urabench run report: {}", name));
  doc.paragraph("Generated by `urabench figures` from the run's records, paths and manifest; every number below is "
                "recomputed from records.jsonl.");
  const auto comparisons = compare_with_paper(in.rows);
  doc.heading(2, "Where this run differs from the paper");
  for (const std::string& p : difference_paragraphs(comparisons, in.rows)) doc.paragraph(p);
  add_comparison_table(doc, comparisons);
  doc.heading(2, "Tables");
  doc.paragraph(fmt::format("Failures count as `{}` in the mean normalized length and 0 % in path accuracy.",
                            to_string(in.penalty)));
  for (const std::string& kind : {std::string("static"), std::string("dynamic")}) {
    if (std::none_of(in.rows.begin(), in.rows.end(), [&](const SummaryRow& r) { return r.kind == kind; })) continue;
    doc.heading(3, kind == "dynamic" ? "Table III: replanned path" : "Table II: initial path");
    std::vector<std::vector<std::string>> rows;
    for (const SummaryRow& r : in.rows) {
      if (r.kind != kind) continue;
      rows.push_back({dataset_label(r.dataset), display_name(r.planner), std::to_string(r.problems),
                      fmt::format("{:.1f}", r.success_rate),
                      fmt::format("{:.2f} [{:.2f}, {:.2f}]", r.normalized_length.mean, r.normalized_length.low, r.normalized_length.high),
                      fmt::format("{:.1f} [{:.1f}, {:.1f}]", r.path_accuracy.mean, r.path_accuracy.low, r.path_accuracy.high),
                      fmt::format("{:.0f}", r.expanded.mean),
                      kind == "dynamic" ? fmt::format("{:.1f}", r.replans.mean) : fmt::format("{:.2f}", 1e3 * r.seconds.mean)});
    }
    doc.table({"dataset", "planner", "N", "success %", "norm. length [95% CI]", "path acc. % [95% CI]", "expanded",
               kind == "dynamic" ? "replans" : "time ms"},
              rows);
  }
  for (const std::string& f : in.table_files) doc.link(f, f);
  doc.heading(2, "Figures");
  std::string section;
  for (const FigureRef& f : in.figures) {
    if (f.section != section) {
      section = f.section;
      doc.heading(3, section);
    }
    doc.image(f.path, f.caption);
  }
  if (in.figures.empty()) doc.paragraph("No figures were produced.");
  if (!in.notes.empty()) {
    doc.heading(3, "Skipped");
    for (const std::string& n : in.notes) doc.paragraph(n);
  }
  add_manifest(doc, in.manifest);
  return doc;
}

void write_run_report(const std::filesystem::path& dir, const ReportDocument& report) {
  write_file_atomic(dir / "report.md", report.markdown());
  write_file_atomic(dir / "report.html", report.html());
}

}  // namespace urabench::analysis::figures
