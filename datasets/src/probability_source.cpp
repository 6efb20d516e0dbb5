// make_probability_source(): the built-in sources (simulated, files, ground-truth) and the
// registry through which optional modules (the segmentation module's "model") add theirs.
#include "urabench/datasets/probability_source.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <map>
#include <mutex>

#include "json_config.hpp"
#include "urabench/core/error.hpp"
#include "urabench/core/map_io.hpp"
#include "urabench/datasets/scene.hpp"
#include "urabench/datasets/simulated_source.hpp"

namespace urabench::datasets {
namespace {

namespace fs = std::filesystem;

const std::vector<std::string> kBuiltIn{"files", "ground-truth", "simulated"};

core::ProbabilityGrid as_probability(const core::BinaryGrid& mask) {
  core::ProbabilityGrid p(mask.width(), mask.height());
  for (std::size_t i = 0; i < mask.size(); ++i) p.at(i) = mask.at(i) ? 1.0f : 0.0f;
  return p;
}

class GroundTruthSource final : public ProbabilitySource {
 public:
  std::string name() const override { return "ground-truth"; }
  nlohmann::json parameters() const override { return nlohmann::json::object(); }
  SceneMaps load(const ImageRecord& image, int w, int h, std::uint64_t) const override {
    SceneMaps maps;
    maps.ground_truth = load_ground_truth(image, w, h);
    maps.probability = as_probability(maps.ground_truth);
    maps.source = "ground-truth";
    return maps;
  }
};

class SimulatedSource final : public ProbabilitySource {
 public:
  explicit SimulatedSource(PerceptionErrorModel model) : model_(model) {}
  std::string name() const override { return "simulated"; }
  nlohmann::json parameters() const override { return to_json(model_); }
  SceneMaps load(const ImageRecord& image, int w, int h, std::uint64_t seed) const override {
    SceneMaps maps;
    maps.ground_truth = load_ground_truth(image, w, h);
    maps.probability = simulate_perception(maps.ground_truth, model_, seed);
    const SegmentationScore s = score_prediction(maps.probability, maps.ground_truth);
    maps.source = fmt::format("simulated(recall={},iou={},seed={};achieved recall={:.3f},iou={:.3f})", model_.recall,
                              model_.iou, seed, s.recall, s.mean_iou);
    return maps;
  }

 private:
  PerceptionErrorModel model_;
};

// Precomputed maps <dir>/<stem>.{npy,png,tif,tiff}, e.g. exported from the authors' notebooks.
class FilesSource final : public ProbabilitySource {
 public:
  explicit FilesSource(fs::path dir) : dir_(std::move(dir)) {
    if (!fs::is_directory(dir_)) {
      throw core::InputError(fmt::format("probability source 'files': dir '{}' is not a directory", dir_.string()));
    }
  }
  std::string name() const override { return "files"; }
  nlohmann::json parameters() const override { return {{"dir", dir_.string()}}; }
  SceneMaps load(const ImageRecord& image, int w, int h, std::uint64_t) const override {
    require_grid_frame(image, w, h);
    const fs::path file = find(image.stem);
    const core::ProbabilityGrid full = core::load_probability_map(file);
    SceneMaps maps;
    if (image.label || (image.dataset == "synthetic" && !image.image)) {
      const auto [lw, lh] = native_size(image);
      core::require_same_aspect(full.width(), full.height(), lw, lh,
                                fmt::format("{} against the label of {}", file.string(), image.stem));
      maps.ground_truth = load_ground_truth(image, w, h);
    } else if (image.image) {
      const auto [iw, ih] = image_dimensions(*image.image);
      core::require_same_aspect(full.width(), full.height(), iw, ih, fmt::format("{} against {}", file.string(), image.image->string()));
    }
    maps.probability = core::resample_probability(full, w, h);
    maps.source = "files:" + file.string();
    return maps;
  }

 private:
  fs::path find(const std::string& stem) const {
    for (const char* ext : {".npy", ".png", ".tif", ".tiff"}) {
      const fs::path candidate = dir_ / (stem + ext);
      if (fs::exists(candidate)) return candidate;
    }
    throw core::InputError(fmt::format("probability source 'files': no map for image '{0}' in {1} (looked for {0}.npy, "
                                       "{0}.png, {0}.tif, {0}.tiff)",
                                       stem, dir_.string()));
  }
  fs::path dir_;
};

struct Registry {
  std::mutex mutex;
  std::map<std::string, ProbabilitySourceFactory> factories;
};
Registry& registry() {
  static Registry r;
  return r;
}

}  // namespace

void register_probability_source(std::string type, ProbabilitySourceFactory factory) {
  if (std::find(kBuiltIn.begin(), kBuiltIn.end(), type) != kBuiltIn.end()) {
    throw std::logic_error("register_probability_source: '" + type + "' is a built-in source type");
  }
  Registry& r = registry();
  const std::lock_guard lock(r.mutex);
  r.factories[std::move(type)] = std::move(factory);
}

std::vector<std::string> probability_source_types() {
  std::vector<std::string> out = kBuiltIn;
  {
    Registry& r = registry();
    const std::lock_guard lock(r.mutex);
    for (const auto& [name, f] : r.factories) out.push_back(name);
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::unique_ptr<ProbabilitySource> make_probability_source(const nlohmann::json& config) {
  if (!config.is_object() || !config.contains("type") || !config.at("type").is_string()) {
    throw core::InputError(fmt::format("probability source: expected {{\"type\": \"simulated\"|\"files\"|\"model\"|"
                                       "\"ground-truth\", ...}}, got {}",
                                       config.dump()));
  }
  const std::string type = config.at("type").get<std::string>();
  if (type == "simulated") return std::make_unique<SimulatedSource>(perception_model_from_json(config));
  if (type == "ground-truth") {
    detail::require_known_keys(config, {}, "probability source 'ground-truth'");
    return std::make_unique<GroundTruthSource>();
  }
  if (type == "files") {
    const std::string what = "probability source 'files'";
    detail::require_known_keys(config, {"dir"}, what);
    std::string dir;
    detail::read_string(config, "dir", dir, what);
    if (dir.empty()) throw core::InputError(what + ": 'dir' (the folder of <stem>.npy/.png/.tif maps) is required");
    return std::make_unique<FilesSource>(dir);
  }
  ProbabilitySourceFactory factory;
  {
    Registry& r = registry();
    const std::lock_guard lock(r.mutex);
    if (const auto it = r.factories.find(type); it != r.factories.end()) factory = it->second;
  }
  if (factory) return factory(config);
  if (type == "model") {
    throw core::InputError("probability source 'model': this build has no segmentation module (configure with "
                           "URABENCH_WITH_TORCH=ON)");
  }
  throw core::InputError(fmt::format("unknown probability source type '{}' (known: {})", type,
                                     fmt::join(probability_source_types(), ", ")));
}

}  // namespace urabench::datasets
