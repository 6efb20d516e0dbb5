#pragma once
// The harness's `model` probability source: the segmentation ensemble run on each image (through
// the prediction cache), so one experiment goes image -> probability -> plans.
//
// Config: {"type": "model", "models": ["unet.pt", "deeplab.pt"], "cache": "runs/cache",
//          "device": "auto", "tile": true, "overlap": -1}
namespace urabench::segmentation {

// Registers "model" with datasets::register_probability_source; called once at start-up by builds
// that have LibTorch.
void register_model_probability_source();

}  // namespace urabench::segmentation
