#pragma once
// The LibTorch module (urabench_torch_module.so): the `segment` command and the `model`
// probability source, loaded only by the processes that use one of them (core/module.hpp).
// The host (main.cpp) and the module (torch_module.cpp) share these signatures.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <string_view>

#include "urabench/datasets/probability_source.hpp"

namespace urabench::harness::torch_module {

inline constexpr std::string_view kName = "urabench_torch_module";

// Adds the `segment` subcommand (train, predict, eval) to `app`.
inline constexpr std::string_view kAddSegmentCommand = "urabench_torch_add_segment_command";
using AddSegmentCommand = void(CLI::App& app, int& exit_code);

// A new `model` probability source for `config` (owned by the caller); throws core::InputError.
inline constexpr std::string_view kMakeModelSource = "urabench_torch_make_model_source";
using MakeModelSource = datasets::ProbabilitySource*(const nlohmann::json& config);

}  // namespace urabench::harness::torch_module
