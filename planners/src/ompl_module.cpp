// urabench_ompl_module.so: the `ompl-rrtstar` planner (the only code of urabench that needs OMPL),
// created through one entry point by the planner registry (registry.cpp).
#include "ompl_module.hpp"

#include <memory>

#include "urabench/core/module.hpp"
#include "urabench/planners/ompl_rrtstar.hpp"

URABENCH_MODULE_ENTRY const char* urabench_module_abi() { return URABENCH_MODULE_ABI; }

URABENCH_MODULE_ENTRY urabench::planners::StaticPlanner* urabench_make_ompl_rrtstar(const nlohmann::json& overrides) {
  using urabench::planners::OmplRrtStar;
  using urabench::planners::OmplRrtStarParams;
  return std::make_unique<OmplRrtStar>("ompl-rrtstar", OmplRrtStarParams{}.with(overrides, "ompl-rrtstar")).release();
}
