// `urabench planners [--json]`: every planner a config or `plan --planner` can name, with its
// summary and its parameters (defaults, and the range each reader checks).
//
// The list is taken from the planners themselves: each is built with no overrides inside a
// ParamDeclarationCapture (planners/params.hpp), which records every key its reader reads and the
// range it checks; the defaults are what the built planner reports as its parameters() (the values
// a run records in its manifest). A key one side has and the other lacks is reported, never hidden.
#include <fmt/format.h>

#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>

#include "urabench/harness/commands.hpp"
#include "urabench/planners/params.hpp"
#include "urabench/planners/registry.hpp"
#include "urabench/replanning/registry.hpp"

namespace urabench::harness {
namespace {

nlohmann::json describe(const std::string& name, const std::string& kind, const std::string& summary,
                        const nlohmann::json& defaults, const std::vector<planners::ParamDeclaration>& read) {
  nlohmann::json params = nlohmann::json::array();
  for (const auto& [key, value] : defaults.items()) {
    nlohmann::json p{{"name", key}, {"default", value}};
    for (const planners::ParamDeclaration& d : read) {
      if (d.key == key && !d.range.empty()) p["range"] = d.range;
    }
    params.push_back(std::move(p));
  }
  // Keys the reader accepts that parameters() does not report (none today; shown if one appears).
  for (const planners::ParamDeclaration& d : read) {
    if (!defaults.contains(d.key)) params.push_back({{"name", d.key}, {"default", nullptr}, {"range", d.range}});
  }
  return {{"name", name}, {"kind", kind}, {"summary", summary}, {"parameters", params}};
}

nlohmann::json catalogue() {
  nlohmann::json all = nlohmann::json::array();
  for (const std::string& name : planners::static_planner_names()) {
    planners::ParamDeclarationCapture capture;
    const auto planner = planners::make_static_planner(name);
    all.push_back(describe(name, "static", planners::static_planner_summary(name), planner->parameters(),
                           capture.declarations()));
  }
  for (const std::string& name : replanning::replanner_names()) {
    planners::ParamDeclarationCapture capture;
    const auto replanner = replanning::make_replanner(name);
    all.push_back(describe(name, "replanner", replanning::replanner_summary(name), replanner->parameters(),
                           capture.declarations()));
  }
  return all;
}

void print_text(const nlohmann::json& all) {
  for (const auto& p : all) {
    fmt::print("{} ({}): {}\n", p["name"].get<std::string>(), p["kind"].get<std::string>(),
               p["summary"].get<std::string>());
    for (const auto& q : p["parameters"]) {
      fmt::print("    {:<24} = {:<14}{}\n", q["name"].get<std::string>(), q["default"].dump(),
                 q.contains("range") ? " in " + q["range"].get<std::string>() : std::string());
    }
  }
  fmt::print("\nSet them per planner label in an experiment ([[planners]] params) or with `plan --param key=value`.\n");
}

}  // namespace

void add_planners_command(CLI::App& app, int& exit_code) {
  auto json = std::make_shared<bool>(false);
  CLI::App* cmd = app.add_subcommand("planners", "List the planners and replanners with their parameters");
  cmd->add_flag("--json", *json, "as JSON: [{name, kind, summary, parameters: [{name, default, range}]}]");
  cmd->callback([json, &exit_code] {
    const nlohmann::json all = catalogue();
    if (*json) {
      std::cout << all.dump(2) << "\n";
    } else {
      print_text(all);
    }
    exit_code = 0;
  });
}

}  // namespace urabench::harness
