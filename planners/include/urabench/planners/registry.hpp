#pragma once
// Planners are created by name; the harness and the CLI see only names and JSON parameters. The
// names are those of the catalogue's static_planner entries (catalogue.hpp).
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "urabench/planners/planner.hpp"

namespace urabench::planners {

// Throws core::InputError for an unknown name (listing the known ones) or bad parameters.
std::unique_ptr<StaticPlanner> make_static_planner(std::string_view name,
                                                   const nlohmann::json& overrides = nlohmann::json::object());
std::vector<std::string> static_planner_names();
bool is_static_planner(std::string_view name);
// Its one-line summary (`urabench planners`); InputError for an unknown name.
std::string static_planner_summary(std::string_view name);

}  // namespace urabench::planners
