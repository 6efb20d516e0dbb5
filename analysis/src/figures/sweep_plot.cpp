// Perception sweep figure; see sweep_plot.hpp.
#include "urabench/analysis/figures/sweep_plot.hpp"

#include <fmt/format.h>

#include <map>

namespace urabench::analysis::figures {

LinePlot sweep_plot(const std::string& title, const std::string& metric, const std::vector<SweepCurve>& curves,
                    const std::vector<SweepMark>& marks, const std::string& mark_label) {
  LinePlot plot{title, {}, {}, {}, {}};
  std::map<std::string, Colour> colours;
  std::vector<double> xs, ys;
  for (const SweepCurve& c : curves) {
    const Colour colour = series_colour(plot.series.size());
    colours.emplace(c.planner, colour);
    plot.series.push_back({display_name(c.planner), c.iou, c.value, colour, true, true});
    xs.insert(xs.end(), c.iou.begin(), c.iou.end());
    ys.insert(ys.end(), c.value.begin(), c.value.end());
  }
  for (const SweepMark& m : marks) {
    auto [it, fresh] = colours.try_emplace(m.planner, series_colour(colours.size()));
    plot.series.push_back({"", {m.iou}, {m.value}, it->second, false, true});
    xs.push_back(m.iou);
    ys.push_back(m.value);
  }
  if (!marks.empty()) {
    plot.notes.push_back(fmt::format("lines: the sweep's maps; lone dots: {} (IoU {:.2f})",
                                     mark_label, marks.front().iou));
  }
  plot.x = fit_axis("IoU of the traversable class in the planning map (threshold 0.5)", xs);
  plot.y = fit_axis(metric, ys);
  return plot;
}

}  // namespace urabench::analysis::figures
