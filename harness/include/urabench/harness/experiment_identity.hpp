#pragma once
// What a run ran, in the manifest: the planners with their effective parameters, and the identity
// of the experiment (everything that decides its records, nothing about where or how fast it ran).
// `--resume` and `merge` compare identities and name each component that differs.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "urabench/harness/case_runners.hpp"
#include "urabench/harness/experiment.hpp"

namespace urabench::harness {

// manifest "planners": one entry per blueprint, [{label, name, kind, params, params_hash,
// non_default}]; params are the effective parameters. A planner that follows a MovingAI dataset's
// movement rule has a second entry with the same label and its own params_hash, so that every
// record's (planner, params_hash) resolves to exactly one entry.
nlohmann::json planner_entries(const std::vector<PlannerBlueprint>& blueprints);

// The identity's components, each compared on its own:
//   seed, grid; source {name, parameters} (effective); simulation (effective, with replanners);
//   planners {label: {name, kind, params}} (effective, as configured); datasets
//   {"name/split": {the dataset's settings, files: content hash of its problem files}}.
struct DatasetFiles {
  std::string key;         // "name/split"
  nlohmann::json settings;  // the DatasetSpec fields that select cases (no resolved paths)
  std::string files_hash;   // FNV-1a of the problem files' bytes (CSV; MovingAI maps and scenarios)
};
nlohmann::json identity_components(const Experiment& e, const nlohmann::json& source, std::size_t configured_planners,
                                   const std::vector<PlannerBlueprint>& blueprints,
                                   const std::vector<DatasetFiles>& datasets);
// manifest "identity": {hash, components}; hash is FNV-1a over the components' JSON (keys sorted).
nlohmann::json identity(const nlohmann::json& components);

// One line per difference, "seed: 7 in <then_name>, 8 <now_name>", naming the component by its
// path ("planners.urastar.params.alpha"); empty when equal.
std::vector<std::string> identity_differences(const nlohmann::json& then, const nlohmann::json& now,
                                              const std::string& then_name, const std::string& now_name);

// FNV-1a of a file's bytes (hex); throws core::InputError when it cannot be read.
std::string file_hash(const std::filesystem::path& file);

// The tables' footer from manifest "planners": which parameters differ from the defaults.
std::string parameters_footer(const nlohmann::json& planners);

}  // namespace urabench::harness
