// Folder-level prediction and scoring; see batch_prediction.hpp.
#include "urabench/segmentation/batch_prediction.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <opencv2/imgproc.hpp>
#include <set>

#include "urabench/core/error.hpp"
#include "urabench/core/image_file.hpp"
#include "urabench/core/map_io.hpp"
#include "urabench/core/npy.hpp"
#include "urabench/segmentation/ensemble.hpp"
#include "urabench/segmentation/label_resize.hpp"
#include "urabench/segmentation/prediction_cache.hpp"
#include "urabench/segmentation/rgb_image.hpp"

namespace urabench::segmentation {

namespace fs = std::filesystem;

namespace {

void write_maps(const fs::path& dir, const std::string& stem, const core::ProbabilityGrid& p) {
  fs::create_directories(dir);
  core::write_npy(dir / (stem + ".npy"), p);
  core::write_probability_png16(dir / (stem + "_prob.png"), p);
  core::write_mask_png(dir / (stem + "_mask.png"), core::threshold(p, kDecisionThreshold));
}

core::BinaryGrid resize_nearest(const core::BinaryGrid& mask, int width, int height) {
  if (mask.width() == width && mask.height() == height) return mask;
  const cv::Mat out = resize_label(core::to_mat(mask), {width, height});
  core::BinaryGrid g(width, height);
  std::copy(out.datastart, out.dataend, g.data());
  return g;
}

}  // namespace

std::vector<fs::path> list_images(const fs::path& folder_or_file) {
  if (fs::is_regular_file(folder_or_file)) return {folder_or_file};
  if (!fs::is_directory(folder_or_file)) throw core::InputError(fmt::format("{}: no such image folder", folder_or_file.string()));
  static const std::set<std::string> kExt = {".png", ".jpg", ".jpeg", ".tif", ".tiff"};
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(folder_or_file)) {
    std::string ext = e.path().extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (e.is_regular_file() && kExt.count(ext)) files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  if (files.empty()) throw core::InputError(fmt::format("{}: no images", folder_or_file.string()));
  return files;
}

std::vector<std::string> run_prediction(const PredictionJob& job, const std::function<void(const ImagePrediction&)>& progress) {
  if (job.models.empty()) throw core::InputError("predict: at least one --model is needed");
  Ensemble ensemble = Ensemble::load(job.models, job.device);
  // Every image is checked from its header before the first map is written, so a bad one in the
  // middle of a folder leaves no half-written prediction folder behind.
  for (const fs::path& image : job.images) {
    const core::ImageHeader header = core::read_image_header(image);
    require_predictable_size(static_cast<long long>(header.width), static_cast<long long>(header.height),
                             image.string());
  }
  std::vector<std::string> names, model_hashes;
  std::map<std::string, int> seen;
  for (std::size_t m = 0; m < ensemble.size(); ++m) {
    const std::string base(to_string(ensemble.member(m).config().architecture));
    const int n = ++seen[base];
    names.push_back(n == 1 ? base : fmt::format("{}_{}", base, n));
    model_hashes.push_back(file_hash(job.models[m]));
  }
  const PredictionCache cache(job.cache_dir);
  for (const fs::path& image : job.images) {
    const cv::Mat rgb = load_rgb_image(image);
    const std::string image_hash = file_hash(image), stem = image.stem().string();
    ImagePrediction info{image.string(), {}, 0};
    std::vector<core::ProbabilityGrid> maps;
    for (std::size_t m = 0; m < ensemble.size(); ++m) {
      const std::string key = PredictionCache::key(model_hashes[m], image_hash, tiling_key(job.tiling));
      std::optional<core::ProbabilityGrid> p;
      if (!job.cache_dir.empty()) p = cache.find(key);
      info.cached.push_back(p.has_value());
      if (!p) {
        const auto t0 = std::chrono::steady_clock::now();
        p = ensemble.member(m).predict(rgb, job.tiling);
        info.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        if (!job.cache_dir.empty()) cache.store(key, *p);
      }
      write_maps(job.out_dir / names[m], stem, *p);
      maps.push_back(std::move(*p));
    }
    if (maps.size() >= 2) write_maps(job.out_dir / "ensemble", stem, fuse_max(maps));
    if (progress) progress(info);
  }
  if (ensemble.size() >= 2) names.push_back("ensemble");
  return names;
}

std::vector<FolderScores> evaluate_prediction_folders(const fs::path& pred_dir, const SplitListing& split) {
  if (!fs::is_directory(pred_dir)) throw core::InputError(fmt::format("{}: no such prediction folder", pred_dir.string()));
  std::vector<fs::path> folders;
  for (const auto& e : fs::directory_iterator(pred_dir)) {
    if (!e.is_directory()) continue;
    bool has_maps = false;
    for (const auto& f : fs::directory_iterator(e.path())) has_maps = has_maps || f.path().extension() == ".npy";
    if (has_maps && e.path().filename() != "cache") folders.push_back(e.path());
  }
  std::sort(folders.begin(), folders.end());
  if (folders.empty()) throw core::InputError(fmt::format("{}: no sub-folder holds .npy probability maps", pred_dir.string()));

  std::vector<FolderScores> result;
  for (const fs::path& folder : folders) result.push_back({folder.filename().string(), {}});
  for (const ImageLabelPair& pair : split.pairs) {
    const core::BinaryGrid valid = valid_pixels(load_rgb_image(pair.image));
    const core::BinaryGrid label = core::load_mask(pair.label);
    for (std::size_t f = 0; f < folders.size(); ++f) {
      const fs::path map = folders[f] / (pair.stem + ".npy");
      if (!fs::exists(map)) throw core::InputError(fmt::format("{}: missing (predict the whole split first)", map.string()));
      const core::ProbabilityGrid p = core::load_probability_map(map);
      if (p.width() != valid.width() || p.height() != valid.height()) {
        throw core::InputError(fmt::format("{}: {}x{} map for a {}x{} image", map.string(), p.width(), p.height(),
                                           valid.width(), valid.height()));
      }
      const core::BinaryGrid l = resize_nearest(label, p.width(), p.height());
      result[f].per_image.emplace_back(pair.stem, score_prediction(p, l, &valid));
    }
  }
  return result;
}

}  // namespace urabench::segmentation
