#pragma once
// A disk cache of probability maps keyed by the model file's and the image file's content hashes
// (and the tiling), so that repeated `predict` runs recompute nothing.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "urabench/core/grid.hpp"
#include "urabench/segmentation/segmentation_model.hpp"

namespace urabench::segmentation {

// 64-bit FNV-1a of a file's bytes, as 16 hex digits; InputError if it cannot be read.
std::string file_hash(const std::filesystem::path& file);

// The part of a cache key that says how a map was predicted (tiling changes the result slightly).
std::string tiling_key(const TilingOptions& tiling);

class PredictionCache {
 public:
  explicit PredictionCache(std::filesystem::path dir) : dir_(std::move(dir)) {}
  static std::string key(const std::string& model_hash, const std::string& image_hash, const std::string& options);
  std::optional<core::ProbabilityGrid> find(const std::string& key) const;
  void store(const std::string& key, const core::ProbabilityGrid& probability) const;

 private:
  std::filesystem::path dir_;
};

}  // namespace urabench::segmentation
