#pragma once
// Running one case (one problem, one planner) into one record. Static planners and replanners
// share the record; each kind has its own runner.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "urabench/analysis/record.hpp"
#include "urabench/datasets/probability_source.hpp"
#include "urabench/datasets/problems.hpp"
#include "urabench/harness/experiment.hpp"
#include "urabench/planners/planner.hpp"

namespace urabench::replanning {
class Replanner;
struct SimulationOptions;
}

namespace urabench::harness {

enum class PlannerKind { static_planner, replanner };

// What a planner in the experiment is, checked once before the run.
struct PlannerBlueprint {
  PlannerKind kind;
  std::string name, label;
  nlohmann::json params;  // overrides as written in the experiment
  std::string params_hash;  // of the parameters in effect
  bool optimal = false;     // returns minimum-cost paths (StaticPlanner::optimal), checked against known optima
  nlohmann::json effective = nlohmann::json::object();    // the parameters in effect (defaults + overrides)
  nlohmann::json non_default = nlohmann::json::object();  // those of `effective` that differ from the defaults
};
// The keys of `effective` whose values differ from `defaults` (a key the defaults lack counts as differing).
nlohmann::json differing_parameters(const nlohmann::json& effective, const nlohmann::json& defaults);
std::vector<PlannerBlueprint> make_blueprints(const Experiment& e);
// `b` made to follow a dataset's movement rule: its overrides with corner_cutting set, unless the
// experiment set it for this planner. Throws core::InputError for a planner without that parameter.
PlannerBlueprint follow_movement_rule(const PlannerBlueprint& b, bool corner_cutting, const std::string& dataset);

// One thread's planner instances (their workspaces are reused from case to case).
class PlannerSet {
 public:
  explicit PlannerSet(const std::vector<PlannerBlueprint>& blueprints);
  PlannerSet(PlannerSet&&) noexcept;
  ~PlannerSet();
  planners::StaticPlanner& static_planner(std::size_t i);
  replanning::Replanner& replanner(std::size_t i);

 private:
  const std::vector<PlannerBlueprint>* blueprints_;
  std::vector<std::unique_ptr<planners::StaticPlanner>> static_;
  std::vector<std::unique_ptr<replanning::Replanner>> dynamic_;
};

struct CaseContext {
  const Experiment& experiment;
  const datasets::Problem& problem;
  const datasets::SceneMaps* maps;  // null when loading failed
  const std::string& load_error;
  const PlannerBlueprint& blueprint;
  std::uint64_t seed;
};

struct CaseOutcome {
  analysis::Record record;
  std::vector<core::Cell> path;  // planned (static) or traversed (replanners)
};

// The replanner half lives in replanner_cases.cpp, next to the replanning library.
void append_replanner_blueprints(const Experiment& e, std::vector<PlannerBlueprint>& out);
// The robot and sensor options of an experiment's [simulation] table (defaults for the keys it
// lacks); throws core::InputError naming the key on an unknown key or a value out of range.
replanning::SimulationOptions simulation_options(const nlohmann::json& simulation);
// The robot and sensor options in effect (defaults + the experiment's [simulation]), as JSON.
nlohmann::json effective_simulation(const nlohmann::json& simulation);
CaseOutcome run_replanner_case(PlannerSet& planners, std::size_t planner_index, const CaseContext& context);

// Shared pieces of the case runners.
std::string hash_hex(const std::string& s);
analysis::Record base_record(const CaseContext& c);
void check_maps(const CaseContext& c);  // throws core::InputError when the maps are missing or mismatched
void fill_metrics(analysis::Record& r, const std::vector<core::Cell>& path, bool reached, const CaseContext& c);

// Never throws: a case that cannot run becomes a record with `error` set.
CaseOutcome run_case(PlannerSet& planners, std::size_t planner_index, const CaseContext& context);

}  // namespace urabench::harness
