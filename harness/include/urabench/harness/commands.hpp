#pragma once
// Each `urabench` subcommand registers itself on the CLI11 app; main() only wires them up.
// A command reports a non-zero exit status through `exit_code` (errors that stop it are thrown
// as core::InputError and printed by main).
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

namespace urabench::harness {

void add_plan_command(CLI::App& app, int& exit_code);
void add_run_command(CLI::App& app, int& exit_code);  // run and tables
void add_synth_command(CLI::App& app, int& exit_code);
void add_problems_command(CLI::App& app, int& exit_code);  // problems generate|import|keypoints
void add_segment_command(CLI::App& app, int& exit_code);  // in the LibTorch module (modules/torch_module.hpp)
void add_figures_command(CLI::App& app, int& exit_code);  // figures, plots and report of a run
void add_compare_command(CLI::App& app, int& exit_code);  // benchmark JSON against a baseline (perf gate)
void add_merge_command(CLI::App& app, int& exit_code);  // the shard directories of one run into one
void add_planners_command(CLI::App& app, int& exit_code);  // every planner with its parameters
// What `urabench planners --json` prints: the whole catalogue, [{name, kind, summary, parameters:
// [{name, default, doc, range | values}]}].
nlohmann::json planners_listing();
// The figures and report of a run directory with default choices (`urabench run --figures`);
// an empty data_root uses the run's.
void write_run_figures(const std::string& dir, const std::string& data_root);

}  // namespace urabench::harness
