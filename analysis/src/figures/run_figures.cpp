// The figures of a finished run from plain data; see run_figures.hpp.
#include "urabench/analysis/figures/run_figures.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <set>

#include "urabench/analysis/figures/panels.hpp"

namespace urabench::analysis::figures {
namespace {

using core::Cell;

const PlannerStyle* style_of(const std::vector<PlannerStyle>& styles, const std::string& label) {
  for (const auto& p : styles) {
    if (p.label == label) return &p;
  }
  return nullptr;
}

Colour colour_of(const std::vector<PlannerStyle>& styles, const std::string& label) {
  const PlannerStyle* style = style_of(styles, label);
  return style ? style->colour : series_colour(0);
}

Panel image_panel(const SceneView& s, PanelScale scale) {
  const auto& m = s.probability;
  if (!s.rgb) return {placeholder_panel(scale.size(m.width(), m.height()), "no aerial image"), "aerial image"};
  return {render_image(*s.rgb, m.width(), m.height(), scale), "aerial image"};
}

std::string outcome_caption(const Record& r) {
  const std::string name = display_name(r.planner);
  if (!r.reached_goal) return name + ": failed";
  return r.normalized_length && r.path_accuracy
             ? fmt::format("{}: {:.2f} x, {:.0f} % acc.", name, *r.normalized_length, *r.path_accuracy)
             : name;
}

// One planner's panel: its path on the prediction (replanners: over the revealed cells), and a
// banner when it failed.
Panel planner_panel(const SceneView& s, const PlannedCase& c, const std::vector<PlannerStyle>& styles, PanelScale scale) {
  const Record& r = *c.record;
  cv::Mat panel = render_probability(s.probability, ColourMap::grey, scale);
  if (c.revealed) tint_cells(panel, *c.revealed, kRevealedColour, 0.35, scale);
  if (c.path) draw_path(panel, *c.path, colour_of(styles, r.planner), scale);
  if (!r.reached_goal) draw_failure_banner(panel, r.failure.empty() ? "goal not reached" : r.failure);
  draw_endpoints(panel, {r.start_x, r.start_y}, {r.goal_x, r.goal_y}, scale);  // on top of the banner
  return {panel, outcome_caption(r)};
}

}  // namespace

std::vector<PlannerStyle> planner_styles(const nlohmann::json& manifest, const std::vector<Record>& records) {
  std::vector<PlannerStyle> out;
  std::set<std::string> seen;
  auto add = [&](const std::string& label, const std::string& kind) {
    if (seen.insert(label).second) out.push_back({label, kind, series_colour(out.size())});
  };
  const auto& e = manifest.at("experiment");
  for (const char* key : {"planners", "replanners"}) {
    if (!e.contains(key) || !e.at(key).is_array()) continue;
    for (const auto& p : e.at(key)) {
      add(p.value("label", p.value("name", std::string())), key == std::string("planners") ? "static" : "dynamic");
    }
  }
  for (const Record& r : records) add(r.planner, r.kind);
  return out;
}

FigureSpec path_figure(const SceneView& s, const std::vector<PlannedCase>& cases, const std::vector<PlannerStyle>& styles,
                       int panel_px) {
  const auto scale = scale_for_width(s.probability.width(), panel_px);
  const Record& first = *cases.front().record;
  FigureSpec spec{fmt::format("{} / {} / {}  problem {}  start ({}, {})  goal ({}, {})", first.dataset, first.split,
                              first.image, first.problem, first.start_x, first.start_y, first.goal_x, first.goal_y),
                  {}, {}, ColourMap::grey, "prediction M(s): P(traversable)"};
  spec.panels.push_back(image_panel(s, scale));
  spec.panels.push_back({render_probability(s.probability, ColourMap::grey, scale), "prediction M(s)"});
  cv::Mat all = s.ground_truth.empty() ? render_probability(s.probability, ColourMap::grey, scale)
                                       : render_mask(s.ground_truth, scale);
  bool any_revealed = false;
  for (const PlannedCase& c : cases) {
    const Record& r = *c.record;
    spec.panels.push_back(planner_panel(s, c, styles, scale));
    any_revealed = any_revealed || c.revealed.has_value();
    if (c.path) draw_path(all, *c.path, colour_of(styles, r.planner), scale);
    spec.legend.push_back({display_name(r.planner) + (r.kind == "dynamic" ? " (traversed)" : "") +
                               (r.reached_goal ? "" : " - failed"),
                           colour_of(styles, r.planner), LegendMark::line});
  }
  draw_endpoints(all, {first.start_x, first.start_y}, {first.goal_x, first.goal_y}, scale);
  spec.panels.push_back({all, s.ground_truth.empty() ? "all paths" : "all paths on ground truth"});
  spec.legend.push_back({"start", kStartColour, LegendMark::disc});
  spec.legend.push_back({"goal", kGoalColour, LegendMark::square});
  if (any_revealed) spec.legend.push_back({"cells revealed by the sensor", kRevealedColour, LegendMark::patch});
  return spec;
}

FigureSpec segmentation_figure(const std::string& title, const SceneView& s, const std::vector<ModelMap>& models,
                               int panel_px) {
  const auto& m = s.probability;
  const auto scale = scale_for_width(m.width(), panel_px);
  FigureSpec spec{title, {}, {}, ColourMap::viridis, "P(traversable)"};
  spec.panels.push_back(image_panel(s, scale));
  for (const ModelMap& map : models) {
    if (!map.probability) {
      spec.panels.push_back({placeholder_panel(scale.size(m.width(), m.height()), "no prediction file"), map.model});
      continue;
    }
    const std::string caption = map.iou_percent ? fmt::format("{}: IoU {:.1f} %", map.model, *map.iou_percent) : map.model;
    spec.panels.push_back({render_probability(*map.probability, ColourMap::viridis, scale), caption});
  }
  if (!s.ground_truth.empty()) spec.panels.push_back({render_mask(s.ground_truth, scale), "ground truth"});
  return spec;
}

LinePlot anytime_plot(const std::string& dataset, const std::vector<AnytimeRun>& runs) {
  LinePlot plot{fmt::format("{}: URA* cost after each anytime pass", dataset), {}, {}, {}, {}};
  std::vector<double> xs, ys;
  for (const AnytimeRun& run : runs) {
    Series s{run.name, {}, {}, series_colour(plot.series.size()), true, true};
    std::string eps;
    for (const auto& pass : run.passes) {
      s.x.push_back(1e3 * pass.seconds);
      s.y.push_back(pass.cost);
      eps += fmt::format("{}{:.1f}", eps.empty() ? "" : ", ", pass.epsilon);
    }
    xs.insert(xs.end(), s.x.begin(), s.x.end());
    ys.insert(ys.end(), s.y.begin(), s.y.end());
    if (plot.notes.empty()) plot.notes.push_back("epsilon per pass: " + eps + " (fresh plans)");
    plot.series.push_back(std::move(s));
  }
  plot.x = fit_axis("time since the start of the plan (ms)", xs);
  plot.y = fit_axis("path cost (URA* cost model)", ys);
  return plot;
}

std::vector<DistributionPlot> distribution_plots(const std::vector<Record>& records, const std::vector<PlannerStyle>& styles) {
  std::map<std::pair<std::string, std::string>, std::vector<const Record*>> groups;
  for (const Record& r : records) {
    if (r.error.empty()) groups[{r.dataset, r.kind}].push_back(&r);
  }
  std::vector<DistributionPlot> out;
  for (const auto& [key, members] : groups) {
    const auto& [dataset, kind] = key;
    for (const bool length : {true, false}) {
      BoxPlot plot{fmt::format("{} ({}): {}", dataset, kind == "dynamic" ? "replanned" : "initial path",
                               length ? "normalized path length" : "path accuracy"),
                   {}, {}};
      std::vector<double> all;
      for (const PlannerStyle& p : styles) {
        BoxGroup g{display_name(p.label), {}, p.colour, {}};
        std::size_t total = 0;
        for (const Record* r : members) {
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
      plot.y = fit_axis(length ? "normalized path length" : "path accuracy (%)", all);
      out.push_back({dataset, kind, length ? "normalized_length" : "path_accuracy", std::move(plot)});
    }
  }
  return out;
}

std::vector<LinePlot> scaling_plots(const std::vector<ScalingSeries>& series) {
  std::vector<LinePlot> out;
  for (const bool memory : {false, true}) {
    LinePlot plot{memory ? "memory against grid cells" : "time against grid cells", {}, {}, {}, {}};
    std::vector<double> xs, ys;
    for (const auto& s : series) {
      std::map<std::string, Series> lines;  // one per measured quantity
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
        line.colour = series_colour(plot.series.size());
        if (const auto f = fit_power_law(line.x, line.y)) {
          plot.notes.push_back(fmt::format("{}: ~ cells^{:.2f} (R^2 {:.3f}, {} sizes)", line.label, f->exponent, f->r_squared, f->n));
        }
        xs.insert(xs.end(), line.x.begin(), line.x.end());
        ys.insert(ys.end(), line.y.begin(), line.y.end());
        plot.series.push_back(std::move(line));
      }
    }
    if (!plot.series.empty()) {
      plot.x = fit_axis("grid cells", xs, true);
      plot.y = fit_axis(memory ? "bytes" : "time per iteration (s)", ys, true);
    }
    out.push_back(std::move(plot));
  }
  return out;
}

}  // namespace urabench::analysis::figures
