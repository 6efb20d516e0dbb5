#include "urabench/harness/case_runners.hpp"

#include <fmt/format.h>

#include <cmath>

#include "urabench/analysis/metrics.hpp"
#include "urabench/core/error.hpp"
#include "urabench/core/fnv1a.hpp"
#include "urabench/planners/registry.hpp"

namespace urabench::harness {

std::string hash_hex(const std::string& s) { return fmt::format("{:016x}", core::fnv1a(s, core::kRunHashBasis)); }

analysis::Record base_record(const CaseContext& c) {
  analysis::Record r;
  const auto& p = c.problem;
  r.dataset = p.dataset;
  r.split = p.split;
  r.image = p.image;
  r.problem = p.id;
  r.planner = c.blueprint.label;
  r.kind = c.blueprint.kind == PlannerKind::static_planner ? "static" : "dynamic";
  r.params_hash = c.blueprint.params_hash;
  r.source = c.maps ? c.maps->source : "";
  r.start_x = p.start.x;
  r.start_y = p.start.y;
  r.goal_x = p.goal.x;
  r.goal_y = p.goal.y;
  r.grid_width = p.grid_width;
  r.grid_height = p.grid_height;
  r.bucket = p.bucket;
  r.optimal_length = p.optimal_length;
  r.optimal_tolerance = p.optimal_length ? p.optimal_tolerance : 0.0;
  return r;
}

void check_maps(const CaseContext& c) {
  if (!c.maps) throw core::InputError(c.load_error.empty() ? "maps could not be loaded" : c.load_error);
  const auto& m = c.maps->probability;
  if (m.width() != c.problem.grid_width || m.height() != c.problem.grid_height) {
    throw core::InputError(fmt::format("problem {} of {} is defined on a {}x{} grid but the maps are {}x{}", c.problem.id,
                                       c.problem.image, c.problem.grid_width, c.problem.grid_height, m.width(), m.height()));
  }
}

void fill_metrics(analysis::Record& r, const std::vector<core::Cell>& path, bool reached, const CaseContext& c) {
  const auto m = analysis::measure_path(path, reached, c.problem.start, c.problem.goal, &c.maps->ground_truth);
  r.reached_goal = reached;
  r.path_length = m.path_length;
  r.normalized_length = m.normalized_length;
  r.path_accuracy = m.path_accuracy;
}

namespace {

CaseOutcome run_static(planners::StaticPlanner& planner, const CaseContext& c) {
  CaseOutcome out{base_record(c), {}};
  check_maps(c);
  const planners::PlanningProblem problem{&c.maps->probability, c.problem.start, c.problem.goal, c.seed};
  planners::PlanResult res = planner.plan(problem);
  fill_metrics(out.record, res.path, res.reached_goal, c);
  out.record.failure = res.failure;
  if (res.reached_goal) out.record.cost = res.cost;
  out.record.expanded = res.stats.expanded;
  out.record.generated = res.stats.generated;
  out.record.iterations = res.stats.iterations;
  out.record.tree_size = res.stats.tree_size;
  out.record.seconds = res.stats.seconds;
  if (c.blueprint.optimal && c.problem.optimal_length) {
    const double optimal = *c.problem.optimal_length;
    if (!res.reached_goal) {
      out.record.optimality_failure = fmt::format("no path found, but the optimal length is {}", optimal);
    } else if (std::abs(res.cost - optimal) > c.problem.optimal_tolerance) {
      out.record.optimality_failure = fmt::format("cost {:.9f} differs from the optimal length {} by {:.3g} (tolerance {:.3g})",
                                                  res.cost, optimal, res.cost - optimal, c.problem.optimal_tolerance);
    }
  }
  out.path = std::move(res.path);
  return out;
}

}  // namespace

nlohmann::json differing_parameters(const nlohmann::json& effective, const nlohmann::json& defaults) {
  nlohmann::json out = nlohmann::json::object();
  for (const auto& [key, value] : effective.items()) {
    if (!defaults.contains(key) || defaults.at(key) != value) out[key] = value;
  }
  return out;
}

std::vector<PlannerBlueprint> make_blueprints(const Experiment& e) {
  std::vector<PlannerBlueprint> out;
  for (const PlannerSpec& s : e.planners) {
    const auto planner = planners::make_static_planner(s.name, s.params);
    const nlohmann::json effective = planner->parameters();
    out.push_back({PlannerKind::static_planner, s.name, s.label, s.params, hash_hex(s.name + effective.dump()),
                   planner->optimal(), effective,
                   differing_parameters(effective, planners::make_static_planner(s.name, nlohmann::json::object())->parameters())});
  }
  append_replanner_blueprints(e, out);
  return out;
}

PlannerBlueprint follow_movement_rule(const PlannerBlueprint& b, bool corner_cutting, const std::string& dataset) {
  const auto refuse = [&](const std::string& why) {
    return core::InputError(fmt::format(
        "planner '{}' ({}) cannot follow the movement rule of dataset '{}' (8-connected, corner cutting {}): {}; "
        "leave it out of this experiment, or set corner_cutting = {} on the dataset",
        b.label, b.name, dataset, corner_cutting ? "allowed" : "forbidden", why, corner_cutting ? "false" : "true"));
  };
  if (b.kind != PlannerKind::static_planner) throw refuse("replanners have no corner_cutting parameter");
  PlannerBlueprint v = b;
  if (!v.params.contains("corner_cutting")) v.params["corner_cutting"] = corner_cutting;
  std::unique_ptr<planners::StaticPlanner> planner;
  try {
    planner = planners::make_static_planner(v.name, v.params);
  } catch (const core::InputError&) {
    throw refuse("it has no corner_cutting parameter");
  }
  v.effective = planner->parameters();
  v.params_hash = hash_hex(v.name + v.effective.dump());
  v.optimal = planner->optimal();
  v.non_default = differing_parameters(v.effective, planners::make_static_planner(v.name, nlohmann::json::object())->parameters());
  return v;
}

planners::StaticPlanner& PlannerSet::static_planner(std::size_t i) {
  if (!static_[i]) {
    const auto& b = (*blueprints_)[i];
    static_[i] = planners::make_static_planner(b.name, b.params);
  }
  return *static_[i];
}

CaseOutcome run_case(PlannerSet& planners, std::size_t planner_index, const CaseContext& c) {
  try {
    if (c.blueprint.kind == PlannerKind::static_planner) return run_static(planners.static_planner(planner_index), c);
    return run_replanner_case(planners, planner_index, c);
  } catch (const std::exception& ex) {
    CaseOutcome out{base_record(c), {}};
    out.record.error = ex.what();
    return out;
  }
}

}  // namespace urabench::harness
