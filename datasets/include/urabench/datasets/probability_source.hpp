#pragma once
// Where the planners' probability map comes from, per experiment: a segmentation model, precomputed
// files, or a seeded perception-error model applied to the ground truth.
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "urabench/core/grid.hpp"
#include "urabench/datasets/dataset.hpp"

namespace urabench::datasets {

// Both maps of one image on the planning grid.
struct SceneMaps {
  core::ProbabilityGrid probability;
  core::BinaryGrid ground_truth;  // empty (0 x 0) only for the `files` source on unlabelled images
  std::string source;  // e.g. "simulated(recall=0.55,...)", "files:/path", "model:..."
};

class ProbabilitySource {
 public:
  virtual ~ProbabilitySource() = default;
  virtual std::string name() const = 0;        // "simulated", "files", "model", "ground-truth"
  virtual nlohmann::json parameters() const = 0;
  // Thread-safe: called concurrently from harness workers. `seed` is derived by the caller from
  // (run seed, dataset, image) so the map does not depend on scheduling.
  virtual SceneMaps load(const ImageRecord& image, int grid_width, int grid_height, std::uint64_t seed) const = 0;
};

// config: {"type": "simulated"|"files"|"model"|"ground-truth", ...type-specific keys}.
// Throws core::InputError for unknown types or keys.
std::unique_ptr<ProbabilitySource> make_probability_source(const nlohmann::json& config);

// Optional modules (the LibTorch segmentation module registers "model") add a source type at
// startup. Registering a built-in type ("simulated", "files", "ground-truth") is a logic error;
// registering a type again replaces it. Thread-safe.
using ProbabilitySourceFactory = std::function<std::unique_ptr<ProbabilitySource>(const nlohmann::json&)>;
void register_probability_source(std::string type, ProbabilitySourceFactory factory);
// Built-in and registered type names, sorted.
std::vector<std::string> probability_source_types();

}  // namespace urabench::datasets
