// The figures and report of a finished run; see run_figures.hpp.
#include "urabench/harness/run_figures.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <functional>
#include <memory>
#include <tuple>

#include "urabench/analysis/figures/canvas.hpp"
#include "urabench/analysis/figures/learning_curve.hpp"
#include "urabench/analysis/figures/run_figures.hpp"
#include "urabench/analysis/figures/run_report.hpp"
#include "urabench/analysis/tables.hpp"
#include "urabench/analysis/table_order.hpp"
#include "urabench/core/error.hpp"
#include "urabench/core/image_codecs.hpp"
#include "urabench/core/map_io.hpp"
#include "urabench/datasets/scene.hpp"
#include "urabench/datasets/simulated_source.hpp"
#include "urabench/harness/case_replay.hpp"
#include "urabench/harness/run_directory.hpp"

namespace urabench::harness {
namespace {

namespace fs = std::filesystem;
namespace fig = analysis::figures;
using analysis::Record;
using core::Cell;
using core::InputError;

struct Scene {
  datasets::SceneMaps maps;
  std::optional<cv::Mat> rgb;
  fig::SceneView view() const { return {maps.probability, maps.ground_truth, rgb ? &*rgb : nullptr}; }
};

// Everything the figure writers share.
struct Context {
  const FiguresOptions& options;
  nlohmann::json manifest;
  std::vector<Record> records;
  std::optional<std::map<std::string, std::vector<Cell>>> paths;  // by record key; nullopt: not saved
  std::vector<fig::PlannerStyle> planners;  // the experiment's order: static planners, then replanners
  std::unique_ptr<CaseReplay> replay;
  std::vector<fig::FigureRef> figures;
  std::vector<std::string> notes;
};

// The run's cases, grouped by image: (dataset, split, stem) -> records.
using ImageKey = std::tuple<std::string, std::string, std::string>;
std::map<ImageKey, std::vector<const Record*>> records_by_image(const std::vector<Record>& records) {
  std::map<ImageKey, std::vector<const Record*>> out;
  for (const Record& r : records) {
    if (r.error.empty()) out[{r.dataset, r.split, r.image}].push_back(&r);
  }
  return out;
}

// Per dataset, `k` images spread evenly over the sorted stems (first, last and between), so the
// choice is deterministic and not biased to the start of the list.
std::vector<ImageKey> select_images(const Context& c) {
  const auto by_image = records_by_image(c.records);
  std::vector<ImageKey> out;
  if (!c.options.images.empty()) {
    for (const std::string& s : c.options.images) {
      const auto a = s.find('/'), b = s.rfind('/');
      if (a == std::string::npos || a == b) throw InputError(fmt::format("--image '{}': expected dataset/split/stem", s));
      ImageKey key{s.substr(0, a), s.substr(a + 1, b - a - 1), s.substr(b + 1)};
      if (!by_image.contains(key)) throw InputError(fmt::format("--image '{}': no records for this image in the run", s));
      out.push_back(key);
    }
    return out;
  }
  std::map<std::string, std::vector<ImageKey>> per_dataset;
  for (const auto& [key, records] : by_image) per_dataset[std::get<0>(key)].push_back(key);
  const auto k = static_cast<std::size_t>(std::max(0, c.options.images_per_dataset));
  for (const auto& [dataset, keys] : per_dataset) {
    const std::size_t n = keys.size(), take = std::min(k, n);
    for (std::size_t i = 0; i < take; ++i) out.push_back(keys[take == 1 ? 0 : i * (n - 1) / (take - 1)]);
  }
  return out;
}

Scene load_scene(const Context& c, const ImageKey& key, int width, int height) {
  const datasets::ImageRecord record = c.replay->image(std::get<0>(key), std::get<1>(key), std::get<2>(key));
  Scene s{c.replay->load_maps(record, width, height), std::nullopt};
  try {
    s.rgb = datasets::load_image(record);
  } catch (const std::exception&) {
    // label-only records: the figure shows a placeholder instead
  }
  return s;
}

void write_png(const fs::path& file, const cv::Mat& image) {
  fs::create_directories(file.parent_path());
  if (!core::imwrite(file, image)) throw InputError(fmt::format("{}: cannot write PNG", file.string()));
}

std::string relative(const Context& c, const fs::path& p) { return fs::relative(p, c.options.dir).generic_string(); }

std::ptrdiff_t planner_order(const Context& c, const std::string& label) {
  const auto it = std::find_if(c.planners.begin(), c.planners.end(), [&](const auto& p) { return p.label == label; });
  return it - c.planners.begin();
}

// Figure 3 for the first problems of one image: one panel per planner, in the experiment's order.
void write_path_figures(Context& c, const ImageKey& key, const Scene& s, const std::vector<const Record*>& records) {
  std::map<int, std::vector<const Record*>> by_problem;
  for (const Record* r : records) by_problem[r->problem].push_back(r);
  int written = 0;
  for (auto& [problem, rs] : by_problem) {
    if (written++ >= c.options.problems_per_image) break;
    std::sort(rs.begin(), rs.end(),
              [&](const Record* a, const Record* b) { return planner_order(c, a->planner) < planner_order(c, b->planner); });
    std::vector<fig::PlannedCase> cases;
    for (const Record* r : rs) {
      fig::PlannedCase pc{r, nullptr, std::nullopt};
      if (c.paths) {
        const auto it = c.paths->find(r->key());
        if (it != c.paths->end()) pc.path = &it->second;
      }
      if (r->kind == "dynamic" && pc.path && !pc.path->empty() && !s.maps.ground_truth.empty()) {
        pc.revealed = c.replay->revealed_cells(*pc.path, s.maps);
      }
      cases.push_back(std::move(pc));
    }
    const Record& first = *rs.front();
    const fs::path file = c.options.dir / "figures" / std::get<0>(key) / fmt::format("paths_{}_p{}.png", std::get<2>(key), problem);
    write_png(file, fig::compose_figure(fig::path_figure(s.view(), cases, c.planners, c.options.panel_px)));
    c.figures.push_back({first.dataset + ": planned paths (Figure 3)", relative(c, file),
                         fmt::format("{} problem {}: every planner's path, failures marked", first.image, first.problem)});
  }
}

std::optional<fs::path> prediction_file(const fs::path& dir, const std::string& stem) {
  for (const char* ext : {".npy", ".png", ".tif", ".tiff"}) {
    if (fs::exists(dir / (stem + ext))) return dir / (stem + ext);
  }
  return std::nullopt;
}

// Figure 2 for one image: image, each model's probability map with its IoU, ground truth.
void write_segmentation_figure(Context& c, const ImageKey& key, const Scene& s) {
  const auto& m = s.maps.probability;
  std::vector<fig::ModelMap> models;
  for (const auto& [model, dir] : c.options.predictions) {
    fig::ModelMap map{model, std::nullopt, std::nullopt};
    if (const auto file = prediction_file(dir, std::get<2>(key))) {
      map.probability = core::resample_probability(core::load_probability_map(*file), m.width(), m.height());
      if (!s.maps.ground_truth.empty()) {
        map.iou_percent = 100.0 * datasets::score_prediction(*map.probability, s.maps.ground_truth).iou_traversable;
      }
    }
    models.push_back(std::move(map));
  }
  const std::string title = fmt::format("{} / {} / {}: segmentation", std::get<0>(key), std::get<1>(key), std::get<2>(key));
  const fs::path file = c.options.dir / "figures" / std::get<0>(key) / fmt::format("segmentation_{}.png", std::get<2>(key));
  write_png(file, fig::compose_figure(fig::segmentation_figure(title, s.view(), models, c.options.panel_px)));
  c.figures.push_back({std::get<0>(key) + ": segmentation (Figure 2)", relative(c, file),
                       std::get<2>(key) + ": aerial image, each model's probability map, ground truth"});
}

void add_plot(Context& c, const std::string& section, const fs::path& stem, int w, int h, const std::string& caption,
              const std::function<void(fig::PlotCanvas&)>& draw) {
  fs::create_directories(stem.parent_path());
  const auto files = fig::write_plot(stem, w, h, draw);
  c.figures.push_back({section, relative(c, files[1]), caption + " (SVG: " + relative(c, files[0]) + ")"});
}

void add_line_plot(Context& c, const std::string& section, const fs::path& stem, int w, int h, const fig::LinePlot& plot) {
  add_plot(c, section, stem, w, h, plot.title, [&](fig::PlotCanvas& canvas) { fig::draw_line_plot(canvas, plot); });
}

// URA*'s cost after each anytime pass against time, from fresh plans of a few of the dataset's problems.
void write_anytime_plot(Context& c, const std::string& dataset, const std::vector<std::pair<const Scene*, const Record*>>& cases) {
  if (cases.empty()) return;
  const auto label = c.replay->first_static_label("urastar");
  if (!label) {
    c.notes.push_back(fmt::format("{}: URA* anytime plot: skipped (the run has no URA* planner).", dataset));
    return;
  }
  std::vector<fig::AnytimeRun> runs;
  for (const auto& [scene, r] : cases) {
    fig::AnytimeRun run{fmt::format("{} p{}", r->image, r->problem), {}};
    for (const auto& pass : c.replay->plan(*label, *r, scene->maps.probability).passes) {
      run.passes.push_back({pass.epsilon, pass.cost, pass.seconds});
    }
    runs.push_back(std::move(run));
  }
  const fig::LinePlot plot = fig::anytime_plot(dataset, runs);
  add_plot(c, dataset + ": plots", c.options.dir / "figures" / dataset / "anytime_urastar", 720, 460,
           "URA* cost after each anytime pass against time", [&](fig::PlotCanvas& canvas) { fig::draw_line_plot(canvas, plot); });
}

void write_distribution_plots(Context& c) {
  for (const fig::DistributionPlot& d : fig::distribution_plots(c.records, c.planners)) {
    add_plot(c, d.dataset + ": plots", c.options.dir / "figures" / d.dataset / (d.kind + "_" + d.metric),
             std::max(620, 160 + 110 * static_cast<int>(d.plot.groups.size())), 420, d.plot.title,
             [&](fig::PlotCanvas& canvas) { fig::draw_box_plot(canvas, d.plot); });
  }
}

// Time and memory against grid cells (log-log) with the fitted exponent of each benchmark family.
void write_scaling_plots(Context& c) {
  if (!c.options.bench) {
    c.notes.push_back("Benchmark scaling curves: skipped (no --bench FILE; write one with "
                      "`urabench_bench --benchmark_format=json > bench.json`).");
    return;
  }
  const auto series = fig::read_scaling_series(*c.options.bench);
  if (series.empty()) {
    c.notes.push_back(fmt::format("Benchmark scaling curves: skipped ({} has no benchmark with a cells:N argument).",
                                  c.options.bench->string()));
    return;
  }
  const auto plots = fig::scaling_plots(series);
  for (std::size_t i = 0; i < plots.size(); ++i) {
    const bool memory = i == 1;
    if (plots[i].series.empty()) {
      if (memory) c.notes.push_back("Benchmark memory curve: skipped (no counter named *bytes* in the benchmark JSON).");
      continue;
    }
    const int height = 460 + 14 * static_cast<int>(plots[i].notes.size());
    add_line_plot(c, "benchmarks: scaling", c.options.dir / "figures" / "bench" / (memory ? "scaling_memory" : "scaling_time"),
                  760, height, plots[i]);
  }
}

void write_image_figures(Context& c) {
  const auto by_image = records_by_image(c.records);
  if (!c.paths) c.notes.push_back("Planned-path figures: no paths.jsonl (rerun with --save-paths); panels show no paths.");
  if (c.options.predictions.empty()) {
    c.notes.push_back("Segmentation figures (Figure 2): skipped (no --pred MODEL=DIR given).");
  }
  std::map<std::string, std::vector<std::pair<std::unique_ptr<Scene>, const Record*>>> anytime;
  for (const ImageKey& key : select_images(c)) {
    const auto& records = by_image.at(key);
    std::unique_ptr<Scene> scene;
    try {
      scene = std::make_unique<Scene>(load_scene(c, key, records.front()->grid_width, records.front()->grid_height));
    } catch (const std::exception& e) {
      c.notes.push_back(fmt::format("{}/{}/{}: maps could not be loaded: {}", std::get<0>(key), std::get<1>(key),
                                    std::get<2>(key), e.what()));
      continue;
    }
    write_path_figures(c, key, *scene, records);
    if (!c.options.predictions.empty()) write_segmentation_figure(c, key, *scene);
    auto& cases = anytime[std::get<0>(key)];
    if (static_cast<int>(cases.size()) < c.options.anytime_problems) cases.emplace_back(std::move(scene), records.front());
  }
  for (const auto& [dataset, cases] : anytime) {
    std::vector<std::pair<const Scene*, const Record*>> plain;
    for (const auto& [scene, record] : cases) plain.emplace_back(scene.get(), record);
    write_anytime_plot(c, dataset, plain);
  }
}

// Loss and validation IoU per epoch of the ensemble's members, when the run directory carries the
// learning_curve.csv of its models (a model-map run; scripts/train-models.sh writes it).
void write_learning_curve(Context& c) {
  const fs::path file = c.options.dir / "learning_curve.csv";
  if (!fs::exists(file)) return;
  const auto plots = fig::learning_curve_plots(fig::read_learning_curve_csv(file));
  const char* stems[] = {"learning_curve_loss", "learning_curve_val_iou"};
  for (std::size_t i = 0; i < plots.size(); ++i) add_line_plot(c, "training", c.options.dir / "figures" / stems[i], 720, 420, plots[i]);
}

}  // namespace

FiguresSummary write_figures(const FiguresOptions& o) {
  if (o.panel_px < 64 || o.panel_px > 2000) throw InputError(fmt::format("--panel {}: expected 64..2000 pixels", o.panel_px));
  if (o.problems_per_image < 0 || o.images_per_dataset < 0 || o.anytime_problems < 0) {
    throw InputError("--images-per-dataset, --problems and --anytime must be 0 or more");
  }
  for (const auto& [model, dir] : o.predictions) {
    if (!fs::is_directory(dir)) throw InputError(fmt::format("--pred {}={}: not a directory", model, dir.string()));
  }
  std::optional<RunDirectoryLock> lock;  // figures and report are written into the run directory
  if (fs::is_directory(o.dir)) lock.emplace(o.dir);
  const RunDirectory run(o.dir);
  Context c{o, run.read_run_manifest(), {}, {}, {}, nullptr, {}, {}};
  c.records = analysis::sorted_by_key(analysis::read_records_for_tables(run.records().string()));
  c.paths = run.read_paths();
  c.planners = fig::planner_styles(c.manifest, c.records);
  c.replay = std::make_unique<CaseReplay>(c.manifest, run.manifest(), o.data_root);
  write_image_figures(c);
  write_distribution_plots(c);
  write_scaling_plots(c);
  write_learning_curve(c);

  const auto& e = c.manifest.at("experiment");
  const auto penalty = analysis::parse_failure_penalty(e.value("failure_penalty", std::string("2max")));
  fig::RunReportInput report{c.manifest, analysis::summarize(c.records, penalty, analysis::table_seed_from_manifest(c.manifest)),
                             penalty, {}, c.figures, c.notes};
  for (const char* f : {"table_static.md", "table_static.csv", "table_static.tex", "table_dynamic.md",
                        "table_dynamic.csv", "table_dynamic.tex", "records.csv", "records.jsonl"}) {
    if (fs::exists(o.dir / f)) report.table_files.push_back(f);
  }
  fig::write_run_report(o.dir, fig::run_report(report));
  return {c.figures.size(), c.notes};
}

}  // namespace urabench::harness
