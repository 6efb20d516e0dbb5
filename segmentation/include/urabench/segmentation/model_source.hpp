#pragma once
// The harness's `model` probability source: the segmentation ensemble run on each image (through
// the prediction cache), so one experiment goes image -> probability -> plans.
//
// Config: {"type": "model", "models": ["unet.pt", "deeplab.pt"], "cache": "runs/cache",
//          "device": "auto", "tile": true, "overlap": -1}
#include <memory>

#include <nlohmann/json.hpp>

#include "urabench/datasets/probability_source.hpp"

namespace urabench::segmentation {

// A `model` source for `config`; throws core::InputError for bad keys or missing model files. The
// urabench executable reaches it through the LibTorch module (harness/src/modules/torch_module.hpp).
std::unique_ptr<datasets::ProbabilitySource> make_model_probability_source(const nlohmann::json& config);

// Registers make_model_probability_source as "model" with datasets::register_probability_source
// (for programs that link urabench::segmentation, such as its tests).
void register_model_probability_source();

}  // namespace urabench::segmentation
