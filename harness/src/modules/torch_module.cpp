// urabench_torch_module.so: everything of urabench that needs LibTorch, behind two entry points.
#include "torch_module.hpp"

#include <memory>

#include "urabench/core/module.hpp"
#include "urabench/harness/commands.hpp"
#include "urabench/segmentation/model_source.hpp"

URABENCH_MODULE_ENTRY const char* urabench_module_abi() { return URABENCH_MODULE_ABI; }

URABENCH_MODULE_ENTRY void urabench_torch_add_segment_command(CLI::App& app, int& exit_code) {
  urabench::harness::add_segment_command(app, exit_code);
}

URABENCH_MODULE_ENTRY urabench::datasets::ProbabilitySource* urabench_torch_make_model_source(
    const nlohmann::json& config) {
  return urabench::segmentation::make_model_probability_source(config).release();
}
