// `urabench planners [--json]`: every planner a config or `plan --planner` can name, with its
// summary and its parameters (default, range or accepted values, doc).
//
// The list is the catalogue (planners/catalogue.hpp, replanning::catalogue() for the whole of it),
// and each parameter is taken from the same declaration (the params struct's fields(),
// planners/params.hpp) that its reader reads and its parameters() writes, so it cannot drift from
// what a run accepts or records.
#include <fmt/format.h>

#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>

#include "urabench/harness/commands.hpp"
#include "urabench/planners/catalogue.hpp"
#include "urabench/planners/params.hpp"
#include "urabench/replanning/registry.hpp"

namespace urabench::harness {
namespace {

nlohmann::json describe(const planners::CatalogueEntry& e) {
  nlohmann::json params = nlohmann::json::array();
  for (const planners::ParamDoc& d : e.parameters()) {
    nlohmann::json p{{"name", d.name}, {"default", d.default_value}, {"doc", d.doc}};
    if (!d.range.empty()) p["range"] = d.range;
    if (!d.values.empty()) p["values"] = d.values;
    params.push_back(std::move(p));
  }
  return {{"name", e.name}, {"kind", planners::to_string(e.kind)}, {"summary", e.summary}, {"parameters", params}};
}

void print_text(const nlohmann::json& all) {
  for (const auto& p : all) {
    fmt::print("{} ({}): {}\n", p["name"].get<std::string>(), p["kind"].get<std::string>(),
               p["summary"].get<std::string>());
    for (const auto& q : p["parameters"]) {
      std::string accepts;
      if (q.contains("range")) accepts = " in " + q["range"].get<std::string>();
      if (q.contains("values")) {
        for (const auto& v : q["values"]) accepts += (accepts.empty() ? " one of " : " | ") + v.get<std::string>();
      }
      fmt::print("    {:<24} = {:<14}{}\n", q["name"].get<std::string>(), q["default"].dump(), accepts);
      if (!q["doc"].get<std::string>().empty()) fmt::print("        {}\n", q["doc"].get<std::string>());
    }
  }
  fmt::print("\nSet them per planner label in an experiment ([[planners]] params) or with `plan --param key=value`.\n");
}

}  // namespace

nlohmann::json planners_listing() {
  nlohmann::json all = nlohmann::json::array();
  for (const planners::CatalogueEntry* e : replanning::catalogue().entries()) all.push_back(describe(*e));
  return all;
}

void add_planners_command(CLI::App& app, int& exit_code) {
  auto json = std::make_shared<bool>(false);
  CLI::App* cmd = app.add_subcommand("planners", "List the planners and replanners with their parameters");
  cmd->add_flag("--json", *json, "as JSON: [{name, kind, summary, parameters: [{name, default, doc, range | values}]}]");
  cmd->callback([json, &exit_code] {
    const nlohmann::json all = planners_listing();
    if (*json) {
      std::cout << all.dump(2) << "\n";
    } else {
      print_text(all);
    }
    exit_code = 0;
  });
}

}  // namespace urabench::harness
