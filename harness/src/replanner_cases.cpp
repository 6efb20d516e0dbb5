// Replanner cases (Table III): the shared move-sense-replan loop on the case's prediction and
// ground truth, one record per run.
#include <fmt/format.h>

#include <set>

#include "urabench/core/error.hpp"
#include "urabench/harness/case_runners.hpp"
#include "urabench/planners/params.hpp"
#include "urabench/replanning/registry.hpp"
#include "urabench/replanning/replanner.hpp"
#include "urabench/replanning/simulate.hpp"

namespace urabench::harness {

replanning::SimulationOptions simulation_options(const nlohmann::json& j) {
  replanning::SimulationOptions o;
  planners::ParamReader reader(j, "simulation");
  // Each bounds a loop: the cells a ray walks, the rays cast at every step, the robot's moves (0: the
  // default of 10 * (width + height)). 20000 is the largest grid side; the paper casts 500 rays.
  reader.read("sensor_radius", o.sensor_radius, core::closed(0, 20000))
      .read("sensor_rays", o.sensor_rays, core::closed(1, 100'000))
      .read("max_steps", o.max_steps, core::closed<std::uint64_t>(0, 100'000'000));
  std::string pattern = replanning::to_string(o.sensor_pattern);
  std::string counting = o.authors_counting ? "authors" : "urabench";
  std::string writes = o.sensor_obstacles_only ? "obstacles" : "all";
  reader.read("sensor_pattern", pattern).read("counting", counting).read("sensor_writes", writes);
  reader.finish();
  o.sensor_pattern = replanning::parse_ray_pattern(pattern);
  if (counting != "urabench" && counting != "authors") {
    throw core::InputError(fmt::format("simulation: counting must be \"urabench\" or \"authors\", got \"{}\"", counting));
  }
  o.authors_counting = counting == "authors";
  if (writes != "all" && writes != "obstacles") {
    throw core::InputError(fmt::format("simulation: sensor_writes must be \"all\" or \"obstacles\", got \"{}\"", writes));
  }
  o.sensor_obstacles_only = writes == "obstacles";
  return o;
}

nlohmann::json effective_simulation(const nlohmann::json& simulation) {
  const replanning::SimulationOptions o = simulation_options(simulation);
  // Every option that changes what a replanner sees or what its record counts, so that --resume with
  // another value is refused (the sensor's ray pattern and what it writes decide URD*'s runs).
  return {{"sensor_radius", o.sensor_radius},
          {"sensor_rays", o.sensor_rays},
          {"max_steps", o.max_steps},
          {"sensor_pattern", replanning::to_string(o.sensor_pattern)},
          {"sensor_writes", o.sensor_obstacles_only ? "obstacles" : "all"},
          {"counting", o.authors_counting ? "authors" : "urabench"}};
}

PlannerSet::PlannerSet(const std::vector<PlannerBlueprint>& blueprints) : blueprints_(&blueprints) {
  static_.resize(blueprints.size());
  dynamic_.resize(blueprints.size());
}
PlannerSet::PlannerSet(PlannerSet&&) noexcept = default;
PlannerSet::~PlannerSet() = default;

void append_replanner_blueprints(const Experiment& e, std::vector<PlannerBlueprint>& out) {
  if (e.replanners.empty()) return;
  (void)simulation_options(e.simulation);  // fail early on bad keys
  std::set<std::string> labels;
  for (const auto& b : out) labels.insert(b.label);
  for (const PlannerSpec& s : e.replanners) {
    if (!labels.insert(s.label).second) {
      throw core::InputError(fmt::format("{}: label '{}' is used by a planner and a replanner", e.file.string(), s.label));
    }
    const auto r = replanning::make_replanner(s.name, s.params);
    const nlohmann::json effective = r->parameters();
    out.push_back({PlannerKind::replanner, s.name, s.label, s.params,
                   hash_hex(s.name + effective.dump() + e.simulation.dump()), false, effective,
                   differing_parameters(effective, replanning::make_replanner(s.name, nlohmann::json::object())->parameters())});
  }
}

replanning::Replanner& PlannerSet::replanner(std::size_t i) {
  if (!dynamic_[i]) {
    const auto& b = (*blueprints_)[i];
    dynamic_[i] = replanning::make_replanner(b.name, b.params);
  }
  return *dynamic_[i];
}

CaseOutcome run_replanner_case(PlannerSet& planners, std::size_t planner_index, const CaseContext& c) {
  CaseOutcome out{base_record(c), {}};
  check_maps(c);
  const replanning::ReplanningProblem problem{&c.maps->probability, &c.maps->ground_truth, c.problem.start,
                                              c.problem.goal};
  replanning::ReplanningResult res =
      replanning::simulate(problem, planners.replanner(planner_index), simulation_options(c.experiment.simulation));
  fill_metrics(out.record, res.path, res.reached_goal, c);
  out.record.failure = res.failure;
  out.record.expanded = res.expanded;
  out.record.steps = res.steps;
  out.record.replans = res.replans;
  out.record.resets = res.tree_resets;
  out.record.initial_seconds = res.initial_seconds;
  out.record.replan_seconds = res.replan_seconds;
  out.record.worst_replan_seconds = res.max_replan_seconds;
  out.record.seconds = res.initial_seconds + res.replan_seconds;
  out.path = std::move(res.path);
  return out;
}

}  // namespace urabench::harness
