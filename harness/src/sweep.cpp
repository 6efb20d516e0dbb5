// Perception sweeps; see sweep.hpp.
#include "urabench/harness/sweep.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <set>

#include "urabench/analysis/figures/canvas.hpp"
#include "urabench/analysis/figures/sweep_plot.hpp"
#include "urabench/analysis/record.hpp"
#include "urabench/core/error.hpp"
#include "urabench/core/file_write.hpp"
#include "urabench/datasets/probability_source.hpp"
#include "urabench/harness/run_directory.hpp"

namespace urabench::harness {
namespace {

namespace fs = std::filesystem;
namespace fig = analysis::figures;
using core::InputError;

fs::path point_dir(const fs::path& out, std::size_t point) { return out / "points" / fmt::format("{:02}", point + 1); }

// The metrics drawn against IoU, with what each table calls them.
struct Metric {
  const char* key;
  const char* axis;
  double (*value)(const analysis::SummaryRow&);
};
constexpr Metric kMetrics[] = {
    {"success", "success rate (%)", [](const analysis::SummaryRow& r) { return r.success_rate; }},
    {"path_accuracy", "path accuracy (%)", [](const analysis::SummaryRow& r) { return r.path_accuracy.mean; }},
    {"normalized_length", "normalized path length", [](const analysis::SummaryRow& r) { return r.normalized_length.mean; }},
};

// The planners' results and maps' scores of a finished run directory.
struct RunResults {
  std::vector<analysis::SummaryRow> rows;
  std::vector<DatasetMapScore> maps;
};

RunResults results_of(const std::vector<analysis::Record>& records, const std::vector<MapScore>& scores,
                      analysis::FailurePenalty penalty, std::uint64_t seed) {
  return {analysis::summarize(records, penalty, seed), mean_by_dataset(scores)};
}

std::vector<analysis::Record> records_of(const fs::path& dir) {
  return analysis::read_records_for_tables(RunDirectory(dir).records().string());
}

const DatasetMapScore* maps_of(const RunResults& r, const std::string& dataset) {
  for (const auto& m : r.maps) {
    if (m.dataset == dataset) return &m;
  }
  return nullptr;
}

std::string sweep_markdown(const Experiment& s, const std::vector<SweepRow>& rows) {
  std::string out = fmt::format("# Perception sweep: {}\n", s.name);
  if (!s.description.empty()) out += "\n" + s.description + "\n";
  std::vector<std::pair<std::pair<std::string, std::string>, std::vector<const SweepRow*>>> tables;  // in row order
  for (const SweepRow& r : rows) {
    const std::pair<std::string, std::string> key{r.result.dataset, r.result.kind};
    if (tables.empty() || tables.back().first != key) tables.push_back({key, {}});
    tables.back().second.push_back(&r);
  }
  for (const auto& [key, table] : tables) {
    out += fmt::format("\n## {} ({})\n\n| point | source | map IoU (trav.) | map recall | planner | problems | success % "
                       "| path accuracy % | normalized length |\n|---|---|---|---|---|---|---|---|---|\n",
                       key.first, key.second == "static" ? "Table II, initial paths" : "Table III, replanned paths");
    for (const SweepRow* r : table) {
      out += fmt::format("| {} | {} | {:.3f} | {:.3f} | {} | {} | {:.1f} | {:.1f} | {:.3f} |\n", r->point + 1, r->label,
                         r->maps.iou_traversable, r->maps.recall, r->result.planner, r->result.problems,
                         r->result.success_rate, r->result.path_accuracy.mean, r->result.normalized_length.mean);
    }
  }
  out += "\nMap scores: the planning maps thresholded at 0.5 against the ground truth, mean over the dataset's images. "
         "Each point's run directory is points/NN.\n";
  return out;
}

std::vector<fs::path> write_figures(const Experiment& s, const fs::path& out, const std::vector<SweepRow>& rows,
                                    const std::optional<RunResults>& mark) {
  std::vector<fs::path> files;
  std::map<std::pair<std::string, std::string>, std::map<std::string, std::vector<const SweepRow*>>> by_table;
  for (const SweepRow& r : rows) by_table[{r.result.dataset, r.result.kind}][r.result.planner].push_back(&r);
  const std::string mark_label = s.sweep_mark ? s.sweep_mark->filename().string() : "";
  for (const auto& [key, planners] : by_table) {
    const auto& [dataset, kind] = key;
    for (const Metric& m : kMetrics) {
      std::vector<fig::SweepCurve> curves;
      for (const auto& [planner, points] : planners) {
        fig::SweepCurve c{planner, {}, {}};
        for (const SweepRow* r : points) {
          c.iou.push_back(r->maps.iou_traversable);
          c.value.push_back(m.value(r->result));
        }
        curves.push_back(std::move(c));
      }
      std::vector<fig::SweepMark> marks;
      if (mark) {
        if (const DatasetMapScore* maps = maps_of(*mark, dataset)) {
          for (const auto& row : mark->rows) {
            if (row.dataset == dataset && row.kind == kind) marks.push_back({row.planner, maps->iou_traversable, m.value(row)});
          }
        }
      }
      const fig::LinePlot plot = fig::sweep_plot(
          fmt::format("{}, {}: {}", dataset, kind == "static" ? "initial paths" : "replanned paths", m.axis),
          m.axis, curves, marks, mark_label);
      const auto written = fig::write_plot(out / "figures" / fmt::format("sweep_{}_{}_{}", dataset, kind, m.key), 760, 480,
                                           [&](fig::PlotCanvas& canvas) { fig::draw_line_plot(canvas, plot); });
      files.insert(files.end(), written.begin(), written.end());
    }
  }
  return files;
}

nlohmann::json sweep_document(const Experiment& s, const fs::path& out, const std::string& status) {
  nlohmann::json points = nlohmann::json::array();
  for (std::size_t k = 0; k < s.sweep.size(); ++k) {
    points.push_back({{"label", s.sweep[k].label},
                      {"source", s.sweep[k].source},
                      {"directory", fs::relative(point_dir(out, k), out).string()}});
  }
  nlohmann::json j{{"experiment", s.as_json}, {"points", points}, {"status", status}};
  if (s.sweep_mark) j["mark"] = s.sweep_mark->string();
  return j;
}

// Refuses a directory that holds another run or sweep, unless resuming or overwriting (then clears it).
void prepare_sweep_directory(const fs::path& out, const RunOptions& options) {
  const bool holds_run = fs::exists(out / "manifest.json");
  const bool holds_sweep = fs::exists(out / "sweep.json") || fs::exists(out / "points");
  if (holds_run && !options.overwrite) {
    throw InputError(fmt::format("{}: holds a run, not a sweep; replace it with --overwrite or choose another --out", out.string()));
  }
  if (options.resume || !(holds_run || holds_sweep)) return;
  if (!options.overwrite) {
    throw InputError(fmt::format("{}: already holds a sweep; finish it with --resume, replace it with --overwrite, or "
                                 "choose another --out",
                                 out.string()));
  }
  const RunDirectory run(out);
  if (holds_run) run.clear();
  fs::remove_all(out / "points");
  for (const char* f : {"sweep.json", "sweep.csv", "sweep.md"}) fs::remove(out / f);
  if (fs::is_directory(out / "figures")) {
    for (const auto& entry : fs::directory_iterator(out / "figures")) {
      if (entry.path().filename().string().rfind("sweep_", 0) == 0) fs::remove(entry.path());
    }
  }
}

}  // namespace

Experiment sweep_point_experiment(const Experiment& s, std::size_t point) {
  if (point >= s.sweep.size()) throw std::out_of_range("sweep point");
  Experiment e = s;
  e.sweep.clear();
  e.sweep_mark.reset();
  for (const auto& [key, value] : s.sweep[point].source.items()) e.source[key] = value;
  e.name = fmt::format("{} [{}]", s.name, s.sweep[point].label);
  e.as_json.erase("sweep");
  e.as_json["source"] = e.source;
  e.as_json["name"] = e.name;
  return e;
}

std::string sweep_csv(const std::vector<SweepRow>& rows) {
  std::string out =
      "point,label,dataset,split,kind,planner,images,map_recall,map_iou_traversable,map_mean_iou,"
      "map_mean_probability_traversable,map_mean_probability_blocked,problems,successes,success_rate,path_accuracy,"
      "normalized_length,expanded,replans\n";
  for (const SweepRow& r : rows) {
    out += fmt::format("{},\"{}\",{},{},{},{},{},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},{},{},{:.4f},{:.4f},{:.6f},{:.1f},{:.2f}\n",
                       r.point + 1, r.label, r.result.dataset, r.maps.split, r.result.kind, r.result.planner,
                       r.maps.images, r.maps.recall, r.maps.iou_traversable, r.maps.mean_iou,
                       r.maps.mean_probability_traversable, r.maps.mean_probability_blocked, r.result.problems,
                       r.result.successes, r.result.success_rate, r.result.path_accuracy.mean,
                       r.result.normalized_length.mean, r.result.expanded.mean, r.result.replans.mean);
  }
  return out;
}

SweepSummary run_sweep(const Experiment& s, const RunOptions& options) {
  if (s.sweep.empty()) throw InputError(fmt::format("{}: has no [sweep]", s.file.string()));
  // Every point's source is built once, before any work, so a bad value fails first; the runner and
  // the map scores use it (a model source loads its networks once per point, not three times).
  std::vector<std::shared_ptr<const datasets::ProbabilitySource>> sources;
  for (std::size_t k = 0; k < s.sweep.size(); ++k) {
    try {
      sources.push_back(datasets::make_probability_source(sweep_point_experiment(s, k).source));
    } catch (const InputError& e) {
      throw InputError(fmt::format("{}: sweep point {} ({}): {}", s.file.string(), k + 1, s.sweep[k].label, e.what()));
    }
  }
  const fs::path out = options.out;
  if (s.sweep_mark && !fs::exists(RunDirectory(*s.sweep_mark).records())) {
    throw InputError(fmt::format("sweep mark {}: no records.jsonl (it must be a finished run directory)", s.sweep_mark->string()));
  }
  const RunDirectoryLock lock(out);
  prepare_sweep_directory(out, options);
  core::write_file_atomic(out / "sweep.json", sweep_document(s, out, "running").dump(2) + "\n");

  const analysis::FailurePenalty penalty = analysis::parse_failure_penalty(s.failure_penalty);
  SweepSummary summary;
  for (std::size_t k = 0; k < s.sweep.size(); ++k) {
    RunOptions o = options;
    o.out = point_dir(out, k);
    o.overwrite = false;  // cleared above
    o.source = sources[k];
    if (options.progress) fmt::print(stderr, "sweep point {}/{}: {}\n", k + 1, s.sweep.size(), s.sweep[k].label);
    const Experiment e = sweep_point_experiment(s, k);
    summary.points.push_back(run_experiment(e, o));
    const RunSummary& r = summary.points.back();
    if (!r.write_error.empty() || r.not_run > 0) return summary;  // the caller reports; --resume finishes it
    const std::vector<analysis::Record> records = records_of(o.out);
    const std::vector<MapScore> scores =
        score_maps(*sources[k], e.seed, records, options.data_root ? options.data_root : e.data_root);
    core::write_file_atomic(o.out / "map_scores.csv", map_scores_csv(scores));
    const RunResults results = results_of(records, scores, penalty, e.seed);
    for (const auto& row : results.rows) {
      SweepRow sr;
      sr.point = k;
      sr.label = s.sweep[k].label;
      sr.result = row;
      if (const DatasetMapScore* m = maps_of(results, row.dataset)) sr.maps = *m;
      summary.rows.push_back(std::move(sr));
    }
  }
  std::optional<RunResults> mark;
  if (s.sweep_mark) {
    const fs::path scores_file = *s.sweep_mark / "map_scores.csv";
    const std::vector<MapScore> scores =
        fs::exists(scores_file) ? read_map_scores_csv(scores_file) : score_run_maps(*s.sweep_mark, options.data_root);
    const auto manifest = RunDirectory(*s.sweep_mark).read_manifest();
    const std::uint64_t seed = manifest ? analysis::table_seed_from_manifest(*manifest) : analysis::kDefaultTableSeed;
    mark = results_of(records_of(*s.sweep_mark), scores, penalty, seed);
  }
  // Datasets as the rows came, Table II before Table III, then planner and point.
  std::stable_sort(summary.rows.begin(), summary.rows.end(), [](const SweepRow& a, const SweepRow& b) {
    const bool a_static = a.result.kind == "static", b_static = b.result.kind == "static";
    return std::tie(a.result.dataset, b_static, a.result.planner, a.point) <
           std::tie(b.result.dataset, a_static, b.result.planner, b.point);
  });
  core::write_file_atomic(out / "sweep.csv", sweep_csv(summary.rows));
  summary.markdown = sweep_markdown(s, summary.rows);
  core::write_file_atomic(out / "sweep.md", summary.markdown);
  fs::create_directories(out / "figures");
  summary.figures = write_figures(s, out, summary.rows, mark);
  core::write_file_atomic(out / "sweep.json", sweep_document(s, out, "complete").dump(2) + "\n");
  return summary;
}

}  // namespace urabench::harness
