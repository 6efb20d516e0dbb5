#pragma once
// The perception sweep's figure: one metric of every planner against the IoU of the maps it planned
// on, one line per planner, with the planners' results on another run's maps (the trained model's)
// as unconnected markers at that run's IoU. Plain data in, a LinePlot out; no harness types.
#include <string>
#include <vector>

#include "urabench/analysis/figures/plots.hpp"

namespace urabench::analysis::figures {

struct SweepCurve {
  std::string planner;
  std::vector<double> iou, value;  // one entry per sweep point, in the sweep's order
};

struct SweepMark {
  std::string planner;
  double iou = 0, value = 0;
};

// Series in the order of `curves`; a mark takes its planner's colour (a planner without a curve gets
// the next colour) and stays out of the legend; `mark_label` names the marked run in a note.
LinePlot sweep_plot(const std::string& title, const std::string& metric, const std::vector<SweepCurve>& curves,
                    const std::vector<SweepMark>& marks, const std::string& mark_label);

}  // namespace urabench::analysis::figures
