// `urabench run`: an experiment end to end (records, manifest, tables); `urabench tables`: the tables
// again from the records of any finished (or interrupted) run.
#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <nlohmann/json.hpp>

#include "urabench/analysis/record.hpp"
#include "urabench/analysis/tables.hpp"
#include "urabench/core/error.hpp"
#include "urabench/core/file_write.hpp"
#include "urabench/core/json_file.hpp"
#include "urabench/harness/commands.hpp"
#include "urabench/harness/experiment.hpp"
#include "urabench/harness/experiment_identity.hpp"
#include "urabench/harness/run_directory.hpp"
#include "urabench/harness/map_scores.hpp"
#include "urabench/harness/runner.hpp"
#include "urabench/harness/sweep.hpp"

namespace urabench::harness {
namespace {

struct RunCli {
  std::string config, out = "runs/latest", shard = "0/1", data;
  int threads = 0;
  double time_budget = 0.0;
  bool resume = false, overwrite = false, save_paths = false, quiet = false;
  bool figures = false;
};

void run_sweep_command(const Experiment& e, const RunOptions& options, const RunCli& o, int& exit_code) {
  if (options.shard_count > 1) throw core::InputError("--shard: a sweep runs whole; shard each point's experiment instead");
  if (o.figures) throw core::InputError("--figures: a sweep writes its own figures; run `urabench figures` on a point's directory");
  const SweepSummary s = run_sweep(e, options);
  for (std::size_t k = 0; k < s.points.size(); ++k) {
    const RunSummary& p = s.points[k];
    if (!p.write_error.empty() || p.not_run > 0) {
      fmt::print(stderr, "sweep '{}' stopped at point {} of {} ({}): {} case(s) not run{}; finish it with --resume\n",
                 e.name, k + 1, e.sweep.size(), e.sweep[k].label, p.not_run,
                 p.write_error.empty() ? "" : ", " + p.write_error);
      exit_code = 1;
      return;
    }
    if (p.errors > 0) exit_code = 1;
  }
  std::cout << s.markdown;
  fmt::print(stderr, "sweep '{}': {} points -> {}/sweep.md, sweep.csv and {} figure file(s) under {}/figures\n", e.name,
             s.points.size(), o.out, s.figures.size(), o.out);
  if (exit_code != 0) fmt::print(stderr, "some cases could not run: see the 'error' column of each point's records.csv\n");
}

void run(const RunCli& o, int& exit_code) {
  const Experiment e = load_experiment(o.config);
  RunOptions options;
  options.out = o.out;
  if (o.threads < 0) throw core::InputError(fmt::format("--threads {}: expected 0 (all cores) or more", o.threads));
  options.threads = o.threads;
  if (!(o.time_budget >= 0.0 && o.time_budget <= 1e9)) {
    throw core::InputError(fmt::format("--time-budget {}: expected seconds in 0..1e9 (0 = no budget)", o.time_budget));
  }
  options.time_budget_seconds = o.time_budget;
  std::tie(options.shard_index, options.shard_count) = parse_shard(o.shard);
  if (o.resume && o.overwrite) throw core::InputError("--resume and --overwrite exclude each other");
  options.resume = o.resume;
  options.overwrite = o.overwrite;
  options.save_paths = o.save_paths;
  if (o.figures) options.save_paths = true;  // the path figures draw paths.jsonl
  options.progress = !o.quiet;
  if (!o.data.empty()) options.data_root = o.data;
  if (!e.sweep.empty()) {
    run_sweep_command(e, options, o, exit_code);
    return;
  }
  const RunSummary s = run_experiment(e, options);
  if (!s.write_error.empty()) {
    fmt::print(stderr, "run '{}' stopped: {}\n{} of {} case(s) of this shard are recorded in {}; no new case was "
               "started after the failure. Free space (or fix the cause) and finish with --resume.\n",
               e.name, s.write_error, s.recorded, s.cases, o.out);
    exit_code = 1;
    return;
  }
  std::cout << s.tables_markdown;
  fmt::print(stderr, "run '{}': {} cases in this shard, {} run now, {} resumed, {} errors, {:.1f} s -> {}\n", e.name,
             s.cases, s.ran, s.resumed, s.errors, s.seconds, o.out);
  if (s.not_run > 0) {
    fmt::print(stderr, "time budget of {} s spent: {} case(s) not run, needing about {}; finish them with --resume\n",
               o.time_budget, s.not_run,
               s.not_run_seconds ? fmt::format("{:.1f} s more at this run's rate", *s.not_run_seconds)
                                 : std::string("an unknown time (no case finished within the budget)"));
    exit_code = 1;
  }
  if (s.errors > 0) {
    fmt::print(stderr, "{} case(s) could not run: see the 'error' column of {}/records.csv\n", s.errors, o.out);
    exit_code = 1;
  }
  if (!s.optimality_failures.empty()) {
    // Like Warthog's --checkopt: an optimal planner that misses a benchmark's optimum is a bug.
    fmt::print(stderr, "optimality check FAILED for {} case(s) (an optimal planner missed the scenario's optimal length):\n",
               s.optimality_failures.size());
    for (std::size_t i = 0; i < std::min<std::size_t>(s.optimality_failures.size(), 10); ++i) {
      fmt::print(stderr, "  {}\n", s.optimality_failures[i]);
    }
    if (s.optimality_failures.size() > 10) fmt::print(stderr, "  ... see 'optimality_failure' in {}/records.csv\n", o.out);
    exit_code = 1;
  }
  if (o.figures) write_run_figures(o.out, o.data);
}

// What the tables of a run directory need besides its records, from its manifest.json: the experiment
// seed (bootstrap streams) and, for a partial merge, how many cases are missing. Without a manifest
// (records put together by hand) the default seed is used, and said.
struct TableInputs {
  std::uint64_t seed = analysis::kDefaultTableSeed;
  std::size_t missing_cases = 0;
  std::string footer;  // the planners' non-default parameters, when the manifest lists them
};
TableInputs table_inputs(const std::filesystem::path& dir) {
  const auto file = dir / "manifest.json";
  TableInputs in;
  if (!std::filesystem::exists(file)) {
    fmt::print(stderr, "tables: no {}; bootstrap intervals use the default seed {}\n", file.string(), in.seed);
    return in;
  }
  const auto manifest = core::read_json_file(file, "run manifest");
  try {
    in.seed = analysis::table_seed_from_manifest(manifest);
  } catch (const core::InputError& e) {
    throw core::InputError(fmt::format("{}: {}", file.string(), e.what()));
  }
  if (manifest.contains("merge") && manifest["merge"].contains("missing") && manifest["merge"]["missing"].is_array()) {
    in.missing_cases = manifest["merge"]["missing"].size();
  }
  if (manifest.contains("planners")) in.footer = parameters_footer(manifest["planners"]);
  return in;
}

}  // namespace

void add_run_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<RunCli>();
  CLI::App* cmd = app.add_subcommand("run", "Run an experiment: every planner on every fixed problem; write records and tables");
  cmd->add_option("--config", o->config, "experiment file (experiments/*.toml)")->default_val("experiments/paper.toml");
  cmd->add_option("--out", o->out, "output directory")->default_val("runs/latest");
  cmd->add_option("--threads", o->threads, "worker threads (0 = all cores)")->default_val(0);
  cmd->add_option("--shard", o->shard, "run shard i of N (i/N), e.g. one Slurm array task")->default_val("0/1");
  cmd->add_option("--data", o->data, "data root (default: $URABENCH_DATA, else ../shared/datasets)");
  cmd->add_option("--time-budget", o->time_budget,
                  "seconds after which no new case starts; the rest is reported, for --resume (0 = none)")
      ->default_val(0);
  cmd->add_flag("--resume", o->resume,
                "keep finished records in --out and run only the rest (refused unless --out holds this experiment)");
  cmd->add_flag("--overwrite", o->overwrite, "replace the run that --out already holds (without it, that is refused)");
  cmd->add_flag("--save-paths", o->save_paths, "also write every path to paths.jsonl");
  cmd->add_flag("--quiet", o->quiet, "no progress output");
  cmd->add_flag("--figures", o->figures, "then write figures and report.md/html (as `urabench figures`; implies --save-paths)");
  cmd->callback([o, &exit_code] { run(*o, exit_code); });

  struct MapsOptions {
    std::string dir, data, source, out;
  };
  auto mo = std::make_shared<MapsOptions>();
  CLI::App* maps = app.add_subcommand(
      "maps", "Score the maps a finished run planned on against the ground truth (map_scores.csv, one row per image; "
              "map_structure.json, connectivity, gaps and false positives pooled per dataset)");
  maps->add_option("dir", mo->dir, "run directory with manifest.json and records.jsonl")->required();
  maps->add_option("--data", mo->data, "data root (default: the run's, else $URABENCH_DATA, else ../shared/datasets)");
  maps->add_option("--source", mo->source,
                   "score another source's maps of the run's images and problems instead, as a JSON [source] table, "
                   "e.g. '{\"type\": \"simulated\", \"recall\": 0.7}' (needs --out)");
  maps->add_option("--out", mo->out, "folder for the two files (default: the run directory)");
  maps->callback([mo] {
    const std::filesystem::path d = mo->dir;
    nlohmann::json source;
    if (!mo->source.empty()) {
      source = core::parse_json(mo->source, "--source");
      if (!source.is_object()) throw core::InputError("--source: expected a JSON object, e.g. {\"type\": \"simulated\"}");
      if (mo->out.empty()) throw core::InputError("--source needs --out: the run's own map scores are not replaced by another source's");
    }
    const std::filesystem::path out = mo->out.empty() ? d : std::filesystem::path(mo->out);
    std::optional<RunDirectoryLock> lock;
    if (mo->out.empty()) lock.emplace(d);  // the run directory's own files
    std::optional<std::filesystem::path> root;
    if (!mo->data.empty()) root = mo->data;
    const std::vector<MapScore> scores = score_run_maps(d, source, root);
    std::filesystem::create_directories(out);
    core::write_file_atomic(out / "map_scores.csv", map_scores_csv(scores));
    const nlohmann::json structure = map_structure_json(scores);
    core::write_file_atomic(out / "map_structure.json", structure.dump(2) + "\n");
    std::cout << "| dataset | split | images | recall | IoU (trav.) | mean IoU | mean M on traversable | mean M elsewhere |\n"
                 "|---|---|---|---|---|---|---|---|\n";
    for (const DatasetMapScore& m : mean_by_dataset(scores)) {
      std::cout << fmt::format("| {} | {} | {} | {:.3f} | {:.3f} | {:.3f} | {:.3f} | {:.3f} |\n", m.dataset, m.split,
                               m.images, m.recall, m.iou_traversable, m.mean_iou, m.mean_probability_traversable,
                               m.mean_probability_blocked);
    }
    std::cout << "\n| dataset/split | problems | connected at 0.5 | at 0.3 | solvable at 0.5 | at 0.3 | gaps per 1000 "
                 "centre-line cells | gap median / mean / p90 | false-positive blobs per 100k | blob median / mean / p90 |\n"
                 "|---|---|---|---|---|---|---|---|---|---|\n";
    for (const auto& [name, j] : structure.items()) {
      std::cout << fmt::format("| {} | {} | {:.3f} | {:.3f} | {:.3f} | {:.3f} | {:.2f} | {:.0f} / {:.1f} / {:.0f} | {:.1f} | {:.0f} / {:.1f} / {:.0f} |\n",
                               name, j.at("problems").get<std::size_t>(), j.at("connected_at_05").get<double>(),
                               j.at("connected_at_03").get<double>(), j.at("solvable_at_05").get<double>(),
                               j.at("solvable_at_03").get<double>(), j.at("gaps_per_1000_cells").get<double>(),
                               j.at("gap_median").get<double>(), j.at("gap_mean").get<double>(),
                               j.at("gap_p90").get<double>(), j.at("false_positives_per_100k").get<double>(),
                               j.at("false_positive_median").get<double>(), j.at("false_positive_mean").get<double>(),
                               j.at("false_positive_p90").get<double>());
    }
    fmt::print(stderr, "maps: {} image(s) scored -> {}, {}\n", scores.size(), (out / "map_scores.csv").string(),
               (out / "map_structure.json").string());
  });

  auto dir = std::make_shared<std::string>();
  auto penalty = std::make_shared<std::string>("2max");
  CLI::App* tables = app.add_subcommand("tables", "Write the tables of a run directory from its records");
  tables->add_option("dir", *dir, "run directory with records.jsonl")->required();
  tables->add_option("--failure-penalty", *penalty, "2max (authors' code), max (paper text) or exclude")->default_val("2max");
  tables->callback([dir, penalty] {
    const std::filesystem::path d = *dir;
    const RunDirectory run_dir(d);
    std::optional<RunDirectoryLock> lock;  // no run or merge may be writing it meanwhile
    if (std::filesystem::is_directory(d)) lock.emplace(d);
    const auto records = analysis::read_records_for_tables(run_dir.records().string());
    const TableInputs in = table_inputs(d);
    std::cout << analysis::write_tables(d, records, analysis::parse_failure_penalty(*penalty), in.seed, in.missing_cases,
                                        in.footer);
  });
}

}  // namespace urabench::harness
