// `urabench figures DIR`: for a finished run, the paper's Figure 2 (segmentation side by side) and
// Figure 3 (planned paths side by side) for a few images per dataset, plots (URA*'s anytime passes,
// per-planner distributions, benchmark scaling) and DIR/report.{md,html}. Maps are redrawn from the
// run's manifest exactly as the run loaded them (same source, same per-image seed).
#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <set>

#include "urabench/analysis/figures/bench_scaling.hpp"
#include "urabench/analysis/figures/canvas.hpp"
#include "urabench/analysis/figures/figure_layout.hpp"
#include "urabench/analysis/figures/panels.hpp"
#include "urabench/analysis/figures/plots.hpp"
#include "urabench/analysis/figures/learning_curve.hpp"
#include "urabench/analysis/figures/run_report.hpp"
#include "urabench/analysis/record.hpp"
#include "urabench/analysis/tables.hpp"
#include "urabench/core/error.hpp"
#include "urabench/core/image_codecs.hpp"
#include "urabench/core/input_file.hpp"
#include "urabench/core/map_io.hpp"
#include "urabench/datasets/dataset.hpp"
#include "urabench/datasets/probability_source.hpp"
#include "urabench/datasets/scene.hpp"
#include "urabench/harness/run_directory.hpp"
#include "urabench/harness/commands.hpp"
#include "urabench/harness/planning_input.hpp"
#include "urabench/harness/runner.hpp"
#include "urabench/planners/registry.hpp"
#include "urabench/replanning/belief.hpp"
#include "urabench/replanning/ray_cast_sensor.hpp"
#include "urabench/replanning/simulate.hpp"

namespace urabench::harness {
namespace {

namespace fs = std::filesystem;
namespace fig = analysis::figures;
using analysis::Record;
using core::Cell;
using core::InputError;

struct FiguresOptions {
  fs::path dir;
  std::optional<fs::path> data_root;
  int images_per_dataset = 3;
  std::vector<std::string> images;  // "dataset/split/stem"; overrides the automatic choice
  int problems_per_image = 2;
  std::map<std::string, fs::path> predictions;  // model name -> folder of <stem>.npy/.png
  std::optional<fs::path> bench;
  int anytime_problems = 3;
  int panel_px = 300;
};

// What a finished run directory holds.
struct RunFiles {
  nlohmann::json manifest;
  std::vector<Record> records;
  std::map<std::string, std::vector<Cell>> paths;  // by record key
  bool has_paths = false;
};

struct PlannerStyle {
  std::string label, kind;
  fig::Colour colour;
};

struct Scene {
  datasets::ImageRecord record;
  datasets::SceneMaps maps;
  std::optional<cv::Mat> rgb;
};

// Everything the figure writers share.
struct Context {
  const FiguresOptions& options;
  RunFiles run;
  std::vector<PlannerStyle> planners;  // the experiment's order: static planners, then replanners
  std::unique_ptr<datasets::ProbabilitySource> source;
  std::optional<fs::path> root;
  std::vector<fig::FigureRef> figures;
  std::vector<std::string> notes;
};

nlohmann::json read_json_file(const fs::path& file) {
  std::ifstream in;
  try {
    in = core::open_input_file(file, std::ios::in);
  } catch (const InputError& e) {
    throw InputError(fmt::format("{} (is this a run directory?)", e.what()));
  }
  auto j = nlohmann::json::parse(in, nullptr, false);
  if (j.is_discarded()) throw InputError(fmt::format("{}: not JSON", file.string()));
  return j;
}

std::map<std::string, std::vector<Cell>> read_paths(const fs::path& file) {
  std::map<std::string, std::vector<Cell>> paths;
  std::ifstream in = core::open_input_file(file, std::ios::in);
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    if (line.empty()) continue;
    const auto j = nlohmann::json::parse(line, nullptr, false);
    if (j.is_discarded()) continue;  // a line cut short by a crash, as in records.jsonl
    try {
      std::vector<Cell> path;
      for (const auto& p : j.at("path")) path.push_back({p.at(0).get<int>(), p.at(1).get<int>()});
      paths[j.at("key").get<std::string>()] = std::move(path);
    } catch (const nlohmann::json::exception& e) {
      throw InputError(fmt::format("{}:{}: malformed path line: {}", file.string(), n, e.what()));
    }
  }
  return paths;
}

RunFiles read_run(const fs::path& dir) {
  RunFiles r;
  r.manifest = read_json_file(dir / "manifest.json");
  if (!r.manifest.contains("experiment") || !r.manifest.at("experiment").is_object()) {
    throw InputError(fmt::format("{}: manifest has no 'experiment'", (dir / "manifest.json").string()));
  }
  r.records = analysis::sorted_by_key(analysis::read_records_for_tables((dir / "records.jsonl").string()));
  r.has_paths = fs::exists(dir / "paths.jsonl");
  if (r.has_paths) r.paths = read_paths(dir / "paths.jsonl");
  return r;
}

// Planner labels in the experiment's order (then any others found in the records), one colour each.
std::vector<PlannerStyle> planner_styles(const RunFiles& run) {
  std::vector<PlannerStyle> out;
  std::set<std::string> seen;
  auto add = [&](const std::string& label, const std::string& kind) {
    if (seen.insert(label).second) out.push_back({label, kind, fig::series_colour(out.size())});
  };
  const auto& e = run.manifest.at("experiment");
  for (const char* key : {"planners", "replanners"}) {
    if (!e.contains(key) || !e.at(key).is_array()) continue;
    for (const auto& p : e.at(key)) {
      add(p.value("label", p.value("name", std::string())), key == std::string("planners") ? "static" : "dynamic");
    }
  }
  for (const Record& r : run.records) add(r.planner, r.kind);
  return out;
}

const PlannerStyle* style_of(const Context& c, const std::string& label) {
  for (const auto& p : c.planners) {
    if (p.label == label) return &p;
  }
  return nullptr;
}

// The run's cases, grouped by image: (dataset, split, stem) -> records.
using ImageKey = std::tuple<std::string, std::string, std::string>;
std::map<ImageKey, std::vector<const Record*>> records_by_image(const RunFiles& run) {
  std::map<ImageKey, std::vector<const Record*>> out;
  for (const Record& r : run.records) {
    if (r.error.empty()) out[{r.dataset, r.split, r.image}].push_back(&r);
  }
  return out;
}

// Per dataset, `k` images spread evenly over the sorted stems (first, last and between), so the
// choice is deterministic and not biased to the start of the list.
std::vector<ImageKey> select_images(const Context& c) {
  const auto by_image = records_by_image(c.run);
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

int json_int(const nlohmann::json& j, const char* key, int fallback) {
  return j.contains(key) && j.at(key).is_number_integer() ? j.at(key).get<int>() : fallback;
}

// The maps exactly as the run loaded them: same source, same per-image seed (runner.cpp).
Scene load_scene(Context& c, const ImageKey& key, int width, int height) {
  const auto& [dataset, split, stem] = key;
  datasets::ImageRecord record{dataset, split, stem, {}, {}};
  for (const auto& r : datasets::list_split(dataset, split, c.root.value_or(fs::path{}))) {
    if (r.stem == stem) record = r;
  }
  const auto& e = c.run.manifest.at("experiment");
  const auto seed = e.value("seed", std::uint64_t{1});
  Scene s{record, c.source->load(record, width, height, case_seed(seed, dataset, split, stem)), std::nullopt};
  try {
    s.rgb = datasets::load_image(record);
  } catch (const std::exception&) {
    // label-only records: the figure shows a placeholder instead
  }
  return s;
}

// Union of the sensor's scans from every cell the robot occupied: the cells it revealed (the
// sensor is deterministic, so replaying the traversed path reproduces the run's observations).
core::BinaryGrid revealed_cells(const Context& c, const std::vector<Cell>& traversed, const Scene& s) {
  const auto& sim = c.run.manifest.at("experiment").value("simulation", nlohmann::json::object());
  const replanning::SimulationOptions defaults;
  const replanning::RayCastSensor sensor(json_int(sim, "sensor_radius", defaults.sensor_radius),
                                         json_int(sim, "sensor_rays", defaults.sensor_rays));
  replanning::BeliefMap belief(s.maps.probability, {replanning::BeliefKind::free, 0.5f});
  std::vector<std::uint32_t> changed;
  std::vector<std::uint8_t> seen(s.maps.probability.size(), 0);
  std::uint64_t newly = 0;
  for (std::size_t i = 0; i < traversed.size(); ++i) {
    if (i > 0 && traversed[i] == traversed[i - 1]) continue;
    sensor.scan(traversed[i], s.maps.ground_truth, belief, changed, seen, newly);
    changed.clear();
  }
  core::BinaryGrid out(s.maps.probability.width(), s.maps.probability.height());
  std::copy(seen.begin(), seen.end(), out.values().begin());
  return out;
}

void write_png(const fs::path& file, const cv::Mat& image) {
  fs::create_directories(file.parent_path());
  if (!core::imwrite(file, image)) throw InputError(fmt::format("{}: cannot write PNG", file.string()));
}

std::string relative(const Context& c, const fs::path& p) { return fs::relative(p, c.options.dir).generic_string(); }

fig::Panel image_panel(const Scene& s, fig::PanelScale scale) {
  const auto& m = s.maps.probability;
  if (!s.rgb) return {fig::placeholder_panel(scale.size(m.width(), m.height()), "no aerial image"), "aerial image"};
  return {fig::render_image(*s.rgb, m.width(), m.height(), scale), "aerial image"};
}

std::string outcome_caption(const Record& r) {
  const std::string name = fig::display_name(r.planner);
  if (!r.reached_goal) return name + ": failed";
  return r.normalized_length && r.path_accuracy
             ? fmt::format("{}: {:.2f} x, {:.0f} % acc.", name, *r.normalized_length, *r.path_accuracy)
             : name;
}

// One planner's panel: its path on the prediction (replanners: over the revealed cells), and a
// banner when it failed.
fig::Panel planner_panel(const Context& c, const Scene& s, const Record& r, const std::vector<Cell>* path,
                         fig::PanelScale scale, bool& any_revealed) {
  cv::Mat panel = fig::render_probability(s.maps.probability, fig::ColourMap::grey, scale);
  const PlannerStyle* style = style_of(c, r.planner);
  const fig::Colour colour = style ? style->colour : fig::series_colour(0);
  if (r.kind == "dynamic" && path && !path->empty() && !s.maps.ground_truth.empty()) {
    fig::tint_cells(panel, revealed_cells(c, *path, s), fig::kRevealedColour, 0.35, scale);
    any_revealed = true;
  }
  if (path) fig::draw_path(panel, *path, colour, scale);
  if (!r.reached_goal) fig::draw_failure_banner(panel, r.failure.empty() ? "goal not reached" : r.failure);
  fig::draw_endpoints(panel, {r.start_x, r.start_y}, {r.goal_x, r.goal_y}, scale);  // on top of the banner
  return {panel, outcome_caption(r)};
}

// Figure 3 for one problem: image, prediction, one panel per planner, all paths on the ground truth.
void write_path_figure(Context& c, const Scene& s, const std::vector<const Record*>& records, const fs::path& file) {
  const auto scale = fig::scale_for_width(s.maps.probability.width(), c.options.panel_px);
  const Record& first = *records.front();
  fig::FigureSpec spec{fmt::format("{} / {} / {}  problem {}  start ({}, {})  goal ({}, {})", first.dataset, first.split,
                                   first.image, first.problem, first.start_x, first.start_y, first.goal_x, first.goal_y),
                       {}, {}, fig::ColourMap::grey, "prediction M(s): P(traversable)"};
  spec.panels.push_back(image_panel(s, scale));
  spec.panels.push_back({fig::render_probability(s.maps.probability, fig::ColourMap::grey, scale), "prediction M(s)"});
  cv::Mat all = s.maps.ground_truth.empty() ? fig::render_probability(s.maps.probability, fig::ColourMap::grey, scale)
                                            : fig::render_mask(s.maps.ground_truth, scale);
  bool any_revealed = false;
  for (const Record* r : records) {
    const auto it = c.run.paths.find(r->key());
    const std::vector<Cell>* path = it == c.run.paths.end() ? nullptr : &it->second;
    spec.panels.push_back(planner_panel(c, s, *r, path, scale, any_revealed));
    const PlannerStyle* style = style_of(c, r->planner);
    if (path) fig::draw_path(all, *path, style ? style->colour : fig::series_colour(0), scale);
    spec.legend.push_back({fig::display_name(r->planner) + (r->kind == "dynamic" ? " (traversed)" : "") +
                               (r->reached_goal ? "" : " - failed"),
                           style ? style->colour : fig::series_colour(0), fig::LegendMark::line});
  }
  fig::draw_endpoints(all, {first.start_x, first.start_y}, {first.goal_x, first.goal_y}, scale);
  spec.panels.push_back({all, s.maps.ground_truth.empty() ? "all paths" : "all paths on ground truth"});
  spec.legend.push_back({"start", fig::kStartColour, fig::LegendMark::disc});
  spec.legend.push_back({"goal", fig::kGoalColour, fig::LegendMark::square});
  if (any_revealed) spec.legend.push_back({"cells revealed by the sensor", fig::kRevealedColour, fig::LegendMark::patch});
  write_png(file, fig::compose_figure(spec));
  c.figures.push_back({first.dataset + ": planned paths (Figure 3)", relative(c, file),
                       fmt::format("{} problem {}: every planner's path, failures marked", first.image, first.problem)});
}

void write_path_figures(Context& c, const ImageKey& key, const Scene& s, const std::vector<const Record*>& records) {
  std::map<int, std::vector<const Record*>> by_problem;
  for (const Record* r : records) by_problem[r->problem].push_back(r);
  int written = 0;
  for (auto& [problem, rs] : by_problem) {
    if (written++ >= c.options.problems_per_image) break;
    auto order = [&](const Record* r) {
      const auto it = std::find_if(c.planners.begin(), c.planners.end(), [&](const auto& p) { return p.label == r->planner; });
      return it - c.planners.begin();
    };
    std::sort(rs.begin(), rs.end(), [&](const Record* a, const Record* b) { return order(a) < order(b); });
    write_path_figure(c, s, rs,
                      c.options.dir / "figures" / std::get<0>(key) / fmt::format("paths_{}_p{}.png", std::get<2>(key), problem));
  }
}

std::optional<fs::path> prediction_file(const fs::path& dir, const std::string& stem) {
  for (const char* ext : {".npy", ".png", ".tif", ".tiff"}) {
    if (fs::exists(dir / (stem + ext))) return dir / (stem + ext);
  }
  return std::nullopt;
}

// IoU (%) of the prediction thresholded at 0.5 against the ground truth, as Table I reports it.
double iou_percent(const core::ProbabilityGrid& p, const core::BinaryGrid& truth) {
  std::size_t inter = 0, uni = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const bool a = p.at(i) >= 0.5f, b = truth.at(i) != 0;
    inter += a && b;
    uni += a || b;
  }
  return uni ? 100.0 * static_cast<double>(inter) / static_cast<double>(uni) : 100.0;
}

// Figure 2 for one image: image, each model's probability map, ground truth.
void write_segmentation_figure(Context& c, const ImageKey& key, const Scene& s) {
  const auto& m = s.maps.probability;
  const auto scale = fig::scale_for_width(m.width(), c.options.panel_px);
  fig::FigureSpec spec{fmt::format("{} / {} / {}: segmentation", std::get<0>(key), std::get<1>(key), std::get<2>(key)),
                       {}, {}, fig::ColourMap::viridis, "P(traversable)"};
  spec.panels.push_back(image_panel(s, scale));
  for (const auto& [model, dir] : c.options.predictions) {
    const auto file = prediction_file(dir, std::get<2>(key));
    if (!file) {
      spec.panels.push_back({fig::placeholder_panel(scale.size(m.width(), m.height()), "no prediction file"), model});
      continue;
    }
    const auto p = core::resample_probability(core::load_probability_map(*file), m.width(), m.height());
    const std::string caption =
        s.maps.ground_truth.empty() ? model : fmt::format("{}: IoU {:.1f} %", model, iou_percent(p, s.maps.ground_truth));
    spec.panels.push_back({fig::render_probability(p, fig::ColourMap::viridis, scale), caption});
  }
  if (!s.maps.ground_truth.empty()) spec.panels.push_back({fig::render_mask(s.maps.ground_truth, scale), "ground truth"});
  const fs::path file = c.options.dir / "figures" / std::get<0>(key) / fmt::format("segmentation_{}.png", std::get<2>(key));
  write_png(file, fig::compose_figure(spec));
  c.figures.push_back({std::get<0>(key) + ": segmentation (Figure 2)", relative(c, file),
                       std::get<2>(key) + ": aerial image, each model's probability map, ground truth"});
}

void add_plot(Context& c, const std::string& section, const fs::path& stem, int w, int h, const std::string& caption,
              const std::function<void(fig::PlotCanvas&)>& draw) {
  fs::create_directories(stem.parent_path());
  const auto files = fig::write_plot(stem, w, h, draw);
  c.figures.push_back({section, relative(c, files[1]), caption + " (SVG: " + relative(c, files[0]) + ")"});
}

nlohmann::json urastar_params(const Context& c) {
  const auto& e = c.run.manifest.at("experiment");
  if (e.contains("planners") && e.at("planners").is_array()) {
    for (const auto& p : e.at("planners")) {
      if (p.value("name", std::string()) == "urastar") return p.value("params", nlohmann::json::object());
    }
  }
  return nlohmann::json::object();
}

// URA*'s cost after each anytime pass against time, from fresh plans of a few of the dataset's problems.
void write_anytime_plot(Context& c, const std::string& dataset, const std::vector<std::pair<const Scene*, const Record*>>& cases) {
  if (cases.empty()) return;
  auto planner = planners::make_static_planner("urastar", urastar_params(c));
  fig::LinePlot plot{fmt::format("{}: URA* cost after each anytime pass", dataset), {}, {}, {}, {}};
  std::vector<double> xs, ys;
  for (const auto& [scene, r] : cases) {
    const planners::PlanningProblem problem{&scene->maps.probability, {r->start_x, r->start_y}, {r->goal_x, r->goal_y}, 0};
    const auto result = planner->plan(problem);
    fig::Series s{fmt::format("{} p{}", r->image, r->problem), {}, {}, fig::series_colour(plot.series.size()), true, true};
    std::string eps;
    for (const auto& pass : result.passes) {
      s.x.push_back(1e3 * pass.seconds);
      s.y.push_back(pass.cost);
      eps += fmt::format("{}{:.1f}", eps.empty() ? "" : ", ", pass.epsilon);
    }
    xs.insert(xs.end(), s.x.begin(), s.x.end());
    ys.insert(ys.end(), s.y.begin(), s.y.end());
    if (plot.notes.empty()) plot.notes.push_back("epsilon per pass: " + eps + " (fresh plans)");
    plot.series.push_back(std::move(s));
  }
  plot.x = fig::fit_axis("time since the start of the plan (ms)", xs);
  plot.y = fig::fit_axis("path cost (URA* cost model)", ys);
  add_plot(c, dataset + ": plots", c.options.dir / "figures" / dataset / "anytime_urastar", 720, 460,
           "URA* cost after each anytime pass against time", [&](fig::PlotCanvas& canvas) { fig::draw_line_plot(canvas, plot); });
}

// Box plots per planner of normalized length and path accuracy (successful runs) per dataset and kind.
void write_distribution_plots(Context& c) {
  std::map<std::pair<std::string, std::string>, std::vector<const Record*>> groups;
  for (const Record& r : c.run.records) {
    if (r.error.empty()) groups[{r.dataset, r.kind}].push_back(&r);
  }
  for (const auto& [key, records] : groups) {
    const auto& [dataset, kind] = key;
    for (const bool length : {true, false}) {
      fig::BoxPlot plot{fmt::format("{} ({}): {}", dataset, kind == "dynamic" ? "replanned" : "initial path",
                                    length ? "normalized path length" : "path accuracy"),
                        {}, {}};
      std::vector<double> all;
      for (const PlannerStyle& p : c.planners) {
        fig::BoxGroup g{fig::display_name(p.label), {}, p.colour, {}};
        std::size_t total = 0;
        for (const Record* r : records) {
          if (r->planner != p.label) continue;
          ++total;
          const auto& v = length ? r->normalized_length : r->path_accuracy;
          if (r->reached_goal && v) g.values.push_back(*v);
        }
        if (total == 0) continue;
        g.note = fmt::format("n={}/{}", g.values.size(), total);
        all.insert(all.end(), g.values.begin(), g.values.end());
        plot.groups.push_back(std::move(g));
      }
      plot.y = fig::fit_axis(length ? "normalized path length" : "path accuracy (%)", all);
      const std::string name = fmt::format("{}_{}", kind, length ? "normalized_length" : "path_accuracy");
      add_plot(c, dataset + ": plots", c.options.dir / "figures" / dataset / name,
               std::max(620, 160 + 110 * static_cast<int>(plot.groups.size())),
               420, plot.title, [&](fig::PlotCanvas& canvas) { fig::draw_box_plot(canvas, plot); });
    }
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
  for (const bool memory : {false, true}) {
    fig::LinePlot plot{memory ? "memory against grid cells" : "time against grid cells", {}, {}, {}, {}};
    std::vector<double> xs, ys;
    for (const auto& s : series) {
      std::map<std::string, fig::Series> lines;  // one per measured quantity
      for (const auto& p : s.points) {
        auto add = [&](const std::string& quantity, double value) {
          lines[quantity].x.push_back(p.cells);
          lines[quantity].y.push_back(value);
        };
        if (!memory) add("time", p.seconds);
        for (const auto& [counter, bytes] : p.bytes) {
          if (memory) add(counter, bytes);
        }
      }
      for (auto& [quantity, line] : lines) {
        line.label = memory ? s.family + " " + quantity : s.family;
        line.colour = fig::series_colour(plot.series.size());
        if (const auto f = fig::fit_power_law(line.x, line.y)) {
          plot.notes.push_back(fmt::format("{}: ~ cells^{:.2f} (R^2 {:.3f}, {} sizes)", line.label, f->exponent, f->r_squared, f->n));
        }
        xs.insert(xs.end(), line.x.begin(), line.x.end());
        ys.insert(ys.end(), line.y.begin(), line.y.end());
        plot.series.push_back(std::move(line));
      }
    }
    if (plot.series.empty()) {
      if (memory) c.notes.push_back("Benchmark memory curve: skipped (no counter named *bytes* in the benchmark JSON).");
      continue;
    }
    plot.x = fig::fit_axis("grid cells", xs, true);
    plot.y = fig::fit_axis(memory ? "bytes" : "time per iteration (s)", ys, true);
    const int height = 460 + 14 * static_cast<int>(plot.notes.size());
    add_plot(c, "benchmarks: scaling", c.options.dir / "figures" / "bench" / (memory ? "scaling_memory" : "scaling_time"),
             760, height, plot.title, [&](fig::PlotCanvas& canvas) { fig::draw_line_plot(canvas, plot); });
  }
}

void write_image_figures(Context& c) {
  const auto by_image = records_by_image(c.run);
  if (!c.run.has_paths) c.notes.push_back("Planned-path figures: no paths.jsonl (rerun with --save-paths); panels show no paths.");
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
  for (std::size_t i = 0; i < plots.size(); ++i) {
    add_plot(c, "training", c.options.dir / "figures" / stems[i], 720, 420, plots[i].title,
             [&](fig::PlotCanvas& canvas) { fig::draw_line_plot(canvas, plots[i]); });
  }
}

struct FiguresSummary {
  std::size_t figures = 0;
  std::vector<std::string> notes;
};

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
  Context c{o, read_run(o.dir), {}, nullptr, std::nullopt, {}, {}};
  c.planners = planner_styles(c.run);
  const auto& e = c.run.manifest.at("experiment");
  c.source = datasets::make_probability_source(e.value("source", nlohmann::json{{"type", "simulated"}}));
  c.root = datasets::data_root(o.data_root ? o.data_root
                                           : e.contains("data_root") ? std::optional<fs::path>(e.at("data_root").get<std::string>())
                                                                     : std::nullopt);
  write_image_figures(c);
  write_distribution_plots(c);
  write_scaling_plots(c);
  write_learning_curve(c);

  const auto penalty = analysis::parse_failure_penalty(e.value("failure_penalty", std::string("2max")));
  fig::RunReportInput report{c.run.manifest, analysis::summarize(c.run.records, penalty, analysis::table_seed_from_manifest(c.run.manifest)), penalty, {}, c.figures, c.notes};
  for (const char* f : {"table_static.md", "table_static.csv", "table_static.tex", "table_dynamic.md",
                        "table_dynamic.csv", "table_dynamic.tex", "records.csv", "records.jsonl"}) {
    if (fs::exists(o.dir / f)) report.table_files.push_back(f);
  }
  fig::write_run_report(o.dir, fig::run_report(report));
  return {c.figures.size(), c.notes};
}

void print_summary(const FiguresSummary& s, const fs::path& dir) {
  for (const std::string& n : s.notes) fmt::print(stderr, "figures: {}\n", n);
  fmt::print(stderr, "figures: {} figure(s) under {}; report {} and {}\n", s.figures, (dir / "figures").string(),
             (dir / "report.md").string(), (dir / "report.html").string());
}

}  // namespace

void write_run_figures(const std::string& dir, const std::string& data_root) {
  FiguresOptions o;
  o.dir = dir;
  if (!data_root.empty()) o.data_root = data_root;
  print_summary(write_figures(o), o.dir);
}

void add_figures_command(CLI::App& app, int& exit_code) {
  struct Cli {
    std::string dir, data, bench;
    std::vector<std::string> images, preds;
    FiguresOptions options;
  };
  auto o = std::make_shared<Cli>();
  CLI::App* cmd = app.add_subcommand("figures", "Figures (paper Figures 2 and 3), plots and report.md/html of a run directory");
  cmd->add_option("dir", o->dir, "run directory (records.jsonl, manifest.json; paths.jsonl from --save-paths)")->required();
  cmd->add_option("--data", o->data, "data root (default: the run's, else $URABENCH_DATA, else ../shared/datasets)");
  cmd->add_option("--images-per-dataset", o->options.images_per_dataset, "images per dataset, spread over the sorted stems")
      ->default_val(3);
  cmd->add_option("--image", o->images, "draw this image instead (dataset/split/stem; repeatable)");
  cmd->add_option("--problems", o->options.problems_per_image, "path figures per image (its first problems)")->default_val(2);
  cmd->add_option("--pred", o->preds, "MODEL=DIR of <stem>.npy/.png probability maps for Figure 2 (repeatable)");
  cmd->add_option("--bench", o->bench, "Google Benchmark JSON (urabench_bench --benchmark_format=json) for scaling curves");
  cmd->add_option("--anytime", o->options.anytime_problems, "problems per dataset re-planned for the URA* anytime plot")
      ->default_val(3);
  cmd->add_option("--panel", o->options.panel_px, "panel width in pixels")->default_val(300);
  (void)exit_code;  // errors are thrown as core::InputError; main() turns them into exit status 2
  cmd->callback([o] {
    FiguresOptions options = o->options;
    options.dir = o->dir;
    if (!o->data.empty()) options.data_root = o->data;
    if (!o->bench.empty()) options.bench = o->bench;
    options.images = o->images;
    for (const std::string& p : o->preds) {
      const auto eq = p.find('=');
      if (eq == std::string::npos || eq == 0 || eq + 1 == p.size()) {
        throw InputError(fmt::format("--pred '{}': expected MODEL=DIR (e.g. unet=runs/seg/unet/pred)", p));
      }
      options.predictions[p.substr(0, eq)] = p.substr(eq + 1);
    }
    print_summary(write_figures(options), options.dir);
  });
}

}  // namespace urabench::harness
