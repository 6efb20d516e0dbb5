#pragma once
// Replanners are created by name (rrastar, dstarlite, urdstar) with JSON parameter overrides,
// like the static planners in planners/registry.hpp; both are entries of one catalogue
// (planners/catalogue.hpp), to which this library adds its replanners.
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "urabench/planners/catalogue.hpp"
#include "urabench/replanning/replanner.hpp"

namespace urabench::replanning {

// The whole catalogue: planners::catalogue() with this library's replanners added (on the first
// call). What `urabench planners` lists.
const planners::Catalogue& catalogue();

// Throws core::InputError for an unknown name (listing the known ones) or bad parameters.
std::unique_ptr<Replanner> make_replanner(std::string_view name,
                                          const nlohmann::json& overrides = nlohmann::json::object());
std::vector<std::string> replanner_names();
// Its one-line summary (`urabench planners`); InputError for an unknown name.
std::string replanner_summary(std::string_view name);
bool is_replanner(std::string_view name);

}  // namespace urabench::replanning
