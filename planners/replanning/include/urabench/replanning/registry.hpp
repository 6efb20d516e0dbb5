#pragma once
// Replanners are created by name (rrastar, dstarlite, urdstar) with JSON parameter overrides,
// like the static planners in planners/registry.hpp.
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "urabench/replanning/replanner.hpp"

namespace urabench::replanning {

// Throws core::InputError for an unknown name (listing the known ones) or bad parameters.
std::unique_ptr<Replanner> make_replanner(std::string_view name,
                                          const nlohmann::json& overrides = nlohmann::json::object());
std::vector<std::string> replanner_names();
// Its one-line summary (`urabench planners`); InputError for an unknown name.
std::string replanner_summary(std::string_view name);
bool is_replanner(std::string_view name);

}  // namespace urabench::replanning
