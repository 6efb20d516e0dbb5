#pragma once
// The OMPL module (urabench_ompl_module.so): the `ompl-rrtstar` planner, loaded on the first
// request for it (core/module.hpp), so that only processes that plan with it load libompl.
#include <nlohmann/json.hpp>
#include <string_view>

#include "urabench/planners/planner.hpp"

namespace urabench::planners::ompl_module {

inline constexpr std::string_view kName = "urabench_ompl_module";
// A new OmplRrtStar with `overrides` (owned by the caller); throws core::InputError.
inline constexpr std::string_view kMakePlanner = "urabench_make_ompl_rrtstar";
using MakePlanner = StaticPlanner*(const nlohmann::json& overrides);

}  // namespace urabench::planners::ompl_module
