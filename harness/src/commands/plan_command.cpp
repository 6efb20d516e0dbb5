// `urabench plan`: one problem, one planner, one JSON object on stdout.
#include <fmt/format.h>

#include <filesystem>
#include <iostream>
#include <memory>

#include "urabench/analysis/metrics.hpp"
#include "urabench/analysis/overlay.hpp"
#include "urabench/core/error.hpp"
#include "urabench/core/image_codecs.hpp"
#include "urabench/harness/cli_parse.hpp"
#include "urabench/harness/commands.hpp"
#include "urabench/harness/movingai_cases.hpp"
#include "urabench/harness/planning_input.hpp"
#include "urabench/planners/registry.hpp"

namespace urabench::harness {
namespace {

struct PlanOptions {
  std::string prob, gt, map, start, goal, planner, out;
  int grid = 600;
  bool grid_given = false;
  std::uint64_t seed = 1;
  std::vector<std::string> params;
};

nlohmann::json optional_json(const std::optional<double>& v) { return v ? nlohmann::json(*v) : nlohmann::json(); }

// A MovingAI map at its native size, as its own ground truth.
PlanningMaps load_movingai_maps(const std::string& file) {
  datasets::SceneMaps scene = movingai_scene_maps(datasets::movingai::read_map(file));
  return {std::move(scene.probability), std::move(scene.ground_truth)};
}

// The planner with the user's overrides; on a MovingAI map also with the benchmark's movement rule
// (no corner cutting) unless --param corner_cutting says otherwise.
std::unique_ptr<planners::StaticPlanner> make_planner(const PlanOptions& o, bool movingai) {
  nlohmann::json params = parse_key_values(o.params, "--param");
  auto planner = planners::make_static_planner(o.planner, params);  // the user's own mistakes first
  if (!movingai || params.contains("corner_cutting")) return planner;
  params["corner_cutting"] = false;
  try {
    return planners::make_static_planner(o.planner, params);
  } catch (const core::InputError&) {
    throw core::InputError(fmt::format(
        "planner '{}' cannot follow MovingAI's movement rule (8-connected, no corner cutting): it has no "
        "corner_cutting parameter",
        o.planner));
  }
}

void run_plan(const PlanOptions& o, int& exit_code) {
  const bool movingai = !o.map.empty();
  if (movingai == !o.prob.empty()) throw core::InputError("plan: give exactly one of --prob (with --gt) and --map");
  if (movingai && !o.gt.empty()) throw core::InputError("plan: --gt does not apply to --map (the map is its own ground truth)");
  if (movingai && o.grid_given) {
    throw core::InputError("plan: --grid does not apply to --map (MovingAI maps are planned at their native size)");
  }
  const PlanningMaps maps =
      movingai ? load_movingai_maps(o.map)
               : load_planning_maps(o.prob, o.gt.empty() ? std::nullopt : std::optional<std::filesystem::path>(o.gt), o.grid);
  if (!movingai && (maps.native_width != maps.probability.width() || maps.native_height != maps.probability.height())) {
    // Coordinates written in the image's own frame would silently mean other cells: say so.
    fmt::print(stderr,
               "plan: {} is {}x{}; planning on the {}x{} grid of --grid {} (--start and --goal are cells of that grid; "
               "--grid {} plans in the image's own frame)\n",
               o.prob, maps.native_width, maps.native_height, maps.probability.width(), maps.probability.height(),
               o.grid, maps.native_width);
  }
  const core::Cell start = parse_cell(o.start, "--start"), goal = parse_cell(o.goal, "--goal");
  auto planner = make_planner(o, movingai);
  planners::PlanningProblem problem{&maps.probability, start, goal, o.seed};
  const planners::PlanResult r = planner->plan(problem);
  const analysis::PathMetrics m = analysis::measure_path(
      r.path, r.reached_goal, start, goal, maps.ground_truth ? &*maps.ground_truth : nullptr);

  nlohmann::json out;
  out["planner"] = planner->name();
  out["parameters"] = planner->parameters();
  out["grid"] = {maps.probability.width(), maps.probability.height()};
  out["start"] = {start.x, start.y};
  out["goal"] = {goal.x, goal.y};
  out["seed"] = o.seed;
  out["reached_goal"] = r.reached_goal;
  if (!r.failure.empty()) out["failure"] = r.failure;
  out["path_length"] = m.path_length;
  out["normalized_length"] = optional_json(m.normalized_length);
  if (maps.ground_truth) out["path_accuracy"] = optional_json(m.path_accuracy);
  out["cost"] = r.reached_goal ? nlohmann::json(r.cost) : nlohmann::json();
  out["expanded"] = r.stats.expanded;
  out["generated"] = r.stats.generated;
  if (r.stats.iterations > 0) {
    out["iterations"] = r.stats.iterations;
    out["tree_size"] = r.stats.tree_size;
  }
  out["seconds"] = r.stats.seconds;
  out["workspace_bytes"] = r.stats.workspace_bytes;
  if (!r.passes.empty()) {
    auto& passes = out["passes"] = nlohmann::json::array();
    for (const auto& p : r.passes) {
      passes.push_back({{"epsilon", p.epsilon}, {"cost", p.cost}, {"expanded", p.expanded}, {"seconds", p.seconds}});
    }
  }
  auto& path = out["path"] = nlohmann::json::array();
  for (const core::Cell& c : r.path) path.push_back({c.x, c.y});
  std::cout << out.dump() << "\n";

  if (!o.out.empty()) {
    std::filesystem::create_directories(o.out);
    const auto file = std::filesystem::path(o.out) / fmt::format("{}_overlay.png", planner->name());
    if (!core::imwrite(file, analysis::draw_path_overlay(maps.probability, r.path, start, goal))) {
      throw core::InputError(fmt::format("{}: cannot write overlay", file.string()));
    }
  }
  exit_code = 0;
}

}  // namespace

void add_plan_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<PlanOptions>();
  CLI::App* cmd = app.add_subcommand("plan", "Plan one start/goal problem with one planner; print JSON");
  cmd->add_option("--prob", o->prob, "traversal-probability map (.png 8/16-bit, .tif float32, .npy)");
  cmd->add_option("--map", o->map,
                  "a MovingAI .map instead of --prob/--gt: planned at its native size, no corner cutting by default");
  cmd->add_option("--gt", o->gt, "ground-truth mask (white = traversable), for path accuracy");
  cmd->add_option("--start", o->start, "start cell X,Y on the planning grid")->required();
  cmd->add_option("--goal", o->goal, "goal cell X,Y on the planning grid")->required();
  cmd->add_option("--planner", o->planner, "planner name (see `urabench planners`)")->default_val("urastar");
  CLI::Option* grid = cmd->add_option("--grid", o->grid, "planning grid width in cells (height keeps the aspect ratio)")
                          ->default_val(600);
  cmd->add_option("--seed", o->seed, "seed for sampling planners")->default_val(1)
      ->check(CLI::Validator(check_seed_text, "SEED"));
  cmd->add_option("--param", o->params, "planner parameter override key=value (repeatable)");
  cmd->add_option("--out", o->out, "directory for a PNG overlay of the path");
  cmd->callback([o, grid, &exit_code] {
    o->grid_given = grid->count() > 0;
    run_plan(*o, exit_code);
  });
}

}  // namespace urabench::harness
