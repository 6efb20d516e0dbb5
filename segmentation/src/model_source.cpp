#include "urabench/segmentation/model_source.hpp"

#include <fmt/format.h>

#include <mutex>

#include "urabench/core/error.hpp"
#include "urabench/core/map_io.hpp"
#include "urabench/core/param_range.hpp"
#include "urabench/datasets/probability_source.hpp"
#include "urabench/datasets/scene.hpp"
#include "urabench/segmentation/ensemble.hpp"
#include "urabench/segmentation/prediction_cache.hpp"
#include "urabench/segmentation/rgb_image.hpp"

namespace urabench::segmentation {
namespace {

namespace fs = std::filesystem;

class ModelSource final : public datasets::ProbabilitySource {
 public:
  explicit ModelSource(const nlohmann::json& config) : config_(config) {
    const std::string what = "probability source 'model'";
    for (const auto& [key, value] : config.items()) {
      if (key != "type" && key != "models" && key != "cache" && key != "device" && key != "tile" && key != "overlap" &&
          key != "flips" && key != "transposes") {
        throw core::InputError(
            fmt::format("{}: unknown key '{}' (known: models, cache, device, tile, overlap, flips, transposes)", what, key));
      }
    }
    if (!config.contains("models") || !config.at("models").is_array() || config.at("models").empty()) {
      throw core::InputError(what + ": 'models' must list one or more model files (urabench segment train)");
    }
    for (const auto& m : config.at("models")) {
      if (!m.is_string()) throw core::InputError(what + ": 'models' entries must be file paths");
      models_.emplace_back(m.get<std::string>());
      if (!fs::is_regular_file(models_.back())) {
        throw core::InputError(fmt::format("{}: model file {} not found (train one with `urabench segment train`)",
                                           what, models_.back().string()));
      }
      model_hashes_.push_back(file_hash(models_.back()));
    }
    const auto text = [&](const char* key, const char* fallback) {
      if (!config.contains(key)) return std::string(fallback);
      if (!config.at(key).is_string()) throw core::InputError(fmt::format("{}: '{}' must be a string", what, key));
      return config.at(key).get<std::string>();
    };
    cache_dir_ = text("cache", "runs/cache");
    if (config.contains("tile")) {
      if (!config.at("tile").is_boolean()) throw core::InputError(what + ": 'tile' must be true or false");
      tiling_.tile = config.at("tile").get<bool>();
    }
    if (config.contains("flips")) {
      if (!config.at("flips").is_boolean()) throw core::InputError(what + ": 'flips' must be true or false");
      tiling_.flips = config.at("flips").get<bool>();
    }
    if (config.contains("transposes")) {  // with the flips: all eight symmetries of the square
      if (!config.at("transposes").is_boolean()) throw core::InputError(what + ": 'transposes' must be true or false");
      tiling_.transposes = config.at("transposes").get<bool>();
      tiling_.flips = tiling_.flips || tiling_.transposes;
    }
    // -1: a quarter of the tile; inference clamps it to half the tile.
    if (config.contains("overlap")) {
      tiling_.overlap = core::read_in_range(config.at("overlap"), core::closed(-1, 100'000), what + ": 'overlap'");
    }
    ensemble_ = Ensemble::load(models_, text("device", "auto"));
  }

  std::string name() const override { return "model"; }
  nlohmann::json parameters() const override {
    nlohmann::json p = config_;
    p["model_hashes"] = model_hashes_;
    return p;
  }

  datasets::SceneMaps load(const datasets::ImageRecord& image, int grid_width, int grid_height,
                           std::uint64_t) const override {
    if (!image.image) {
      throw core::InputError(fmt::format("{}/{}: no image file, so the model cannot predict it", image.dataset, image.stem));
    }
    datasets::require_grid_frame(image, grid_width, grid_height);
    const std::string image_hash = file_hash(*image.image);
    const PredictionCache cache(cache_dir_);
    std::vector<core::ProbabilityGrid> members;
    cv::Mat rgb;
    for (std::size_t m = 0; m < ensemble_.size(); ++m) {
      const std::string key = PredictionCache::key(model_hashes_[m], image_hash, tiling_key(tiling_));
      if (auto hit = cache.find(key)) {
        members.push_back(std::move(*hit));
        continue;
      }
      if (rgb.empty()) {
        rgb = load_rgb_image(*image.image);
        require_predictable_size(rgb.cols, rgb.rows, image.image->string());
      }
      // One network at a time: LibTorch parallelises inside each forward pass already.
      std::lock_guard lock(inference_mutex_);
      members.push_back(ensemble_.member(m).predict(rgb, tiling_));
      cache.store(key, members.back());
    }
    datasets::SceneMaps maps;
    maps.probability = core::resample_probability(fuse_max(members), grid_width, grid_height);
    if (image.label) maps.ground_truth = datasets::load_ground_truth(image, grid_width, grid_height);
    maps.source = fmt::format("model(ensemble of {})", ensemble_.size());
    return maps;
  }

 private:
  nlohmann::json config_;
  std::vector<fs::path> models_;
  std::vector<std::string> model_hashes_;
  fs::path cache_dir_;
  TilingOptions tiling_;
  Ensemble ensemble_;
  mutable std::mutex inference_mutex_;
};

}  // namespace

std::unique_ptr<datasets::ProbabilitySource> make_model_probability_source(const nlohmann::json& config) {
  return std::make_unique<ModelSource>(config);
}

}  // namespace urabench::segmentation
