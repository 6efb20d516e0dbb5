#include "urabench/planners/registry.hpp"

#include <fmt/format.h>

#include <functional>

#include "urabench/core/error.hpp"
#include "urabench/planners/astar.hpp"
#include "urabench/planners/rrtstar.hpp"
#include "urabench/planners/urastar.hpp"
#ifdef URABENCH_HAVE_OMPL
#include "ompl_module.hpp"
#include "urabench/core/module.hpp"
#endif

namespace urabench::planners {
namespace {

using Factory = std::function<std::unique_ptr<StaticPlanner>(const nlohmann::json&)>;
struct Entry {
  std::string_view name;
  std::string_view summary;
  Factory make;
};

std::unique_ptr<StaticPlanner> make_astar(std::string_view name, AStarParams base, const nlohmann::json& o) {
  return std::make_unique<AStar>(std::string(name), base.with(o, std::string(name)));
}

// One line per planner: adding a planner is a header, a source file and a line here.
const std::vector<Entry>& entries() {
  static const std::vector<Entry> table = {
      {"astar", "A* on the map thresholded at 0.5",
       [](const nlohmann::json& o) { return make_astar("astar", AStarParams{}, o); }},
      {"astar30", "A** (the paper): A* on the map thresholded at 0.3",
       [](const nlohmann::json& o) { return make_astar("astar30", AStarParams{.threshold = 0.3f}, o); }},
      {"dijkstra", "Dijkstra on the map thresholded at 0.5",
       [](const nlohmann::json& o) {
         return make_astar("dijkstra", AStarParams{.heuristic = search::HeuristicKind::zero}, o);
       }},
      {"wastar", "weighted A* (weight 2) on the map thresholded at 0.5",
       [](const nlohmann::json& o) { return make_astar("wastar", AStarParams{.weight = 2.0}, o); }},
      {"urastar", "URA* (the paper): anytime ARA* on the continuous map, eps 6.2 -> 1",
       [](const nlohmann::json& o) { return std::make_unique<UraStar>("urastar", UraStarParams{}.with(o, "urastar")); }},
      {"rrtstar", "RRT* on the map thresholded at 0.5 (step 5, radius 50, 10000 iterations)",
       [](const nlohmann::json& o) { return std::make_unique<RrtStar>("rrtstar", RrtStarParams{}.with(o, "rrtstar")); }},
#ifdef URABENCH_HAVE_OMPL
      // In its own module, so that only processes that plan with it load libompl (ompl_module.hpp).
      {"ompl-rrtstar", "OMPL's RRTstar on the map thresholded at 0.5 (baseline for rrtstar)",
       [](const nlohmann::json& o) {
         static auto* const make = core::module_function<ompl_module::MakePlanner>(ompl_module::kName,
                                                                                  ompl_module::kMakePlanner);
         return std::unique_ptr<StaticPlanner>(make(o));
       }},
#endif
  };
  return table;
}

}  // namespace

std::unique_ptr<StaticPlanner> make_static_planner(std::string_view name, const nlohmann::json& overrides) {
  for (const Entry& e : entries()) {
    if (e.name == name) return e.make(overrides);
  }
  throw core::InputError(fmt::format("unknown planner '{}' (known: {})", name, fmt::join(static_planner_names(), ", ")));
}

std::vector<std::string> static_planner_names() {
  std::vector<std::string> names;
  for (const Entry& e : entries()) names.emplace_back(e.name);
  return names;
}

std::string static_planner_summary(std::string_view name) {
  for (const Entry& e : entries()) {
    if (e.name == name) return std::string(e.summary);
  }
  throw core::InputError(fmt::format("unknown planner '{}' (known: {})", name, fmt::join(static_planner_names(), ", ")));
}

bool is_static_planner(std::string_view name) {
  for (const Entry& e : entries()) {
    if (e.name == name) return true;
  }
  return false;
}

}  // namespace urabench::planners
