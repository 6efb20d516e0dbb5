// Dataset loaders for the folder layouts people download: MRD and DeepGlobe (Kaggle), and the
// generic images/ + masks/ (or labels/) layout paired by file stem (aerial-offroad, rural-roads, ...).
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <array>
#include <map>

#include "urabench/core/error.hpp"
#include "urabench/datasets/dataset.hpp"
#include "urabench/datasets/synthetic.hpp"

namespace urabench::datasets {
namespace {

namespace fs = std::filesystem;

// Image extensions in resolution order: a stem present as .png and .jpg resolves to the .png
// (MRD train: Kaggle names .png, the shared samples hold .jpg for most).
constexpr std::array<std::string_view, 5> kImageExtensions{".png", ".jpg", ".jpeg", ".tif", ".tiff"};

int extension_rank(const fs::path& p) {
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  const auto it = std::find(kImageExtensions.begin(), kImageExtensions.end(), ext);
  return it == kImageExtensions.end() ? -1 : static_cast<int>(it - kImageExtensions.begin());
}

// Image files of `dir` by stem, after removing `suffix` from the stem (DeepGlobe "_sat"/"_mask");
// files without the suffix are ignored. Sorted by stem.
std::map<std::string, fs::path> images_by_stem(const fs::path& dir, std::string_view suffix = {}) {
  std::map<std::string, fs::path> out;
  std::map<std::string, int> rank;
  if (!fs::is_directory(dir)) return out;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (!entry.is_regular_file()) continue;
    const int r = extension_rank(entry.path());
    if (r < 0) continue;
    std::string stem = entry.path().stem().string();
    if (!suffix.empty()) {
      if (stem.size() <= suffix.size() || !stem.ends_with(suffix)) continue;
      stem.resize(stem.size() - suffix.size());
    }
    const auto it = rank.find(stem);
    if (it == rank.end() || r < it->second) {
      rank[stem] = r;
      out[stem] = entry.path();
    }
  }
  return out;
}

std::vector<ImageRecord> pair_by_stem(const std::string& dataset, const std::string& split,
                                      const std::map<std::string, fs::path>& images,
                                      const std::map<std::string, fs::path>& labels) {
  std::map<std::string, ImageRecord> records;
  for (const auto& [stem, path] : images) records[stem].image = path;
  for (const auto& [stem, path] : labels) records[stem].label = path;
  std::vector<ImageRecord> out;
  out.reserve(records.size());
  for (auto& [stem, r] : records) {
    r.dataset = dataset;
    r.split = split;
    r.stem = stem;
    out.push_back(std::move(r));
  }
  return out;
}

void require_split(const std::string& dataset, const std::string& split, const std::vector<std::string>& splits) {
  if (std::find(splits.begin(), splits.end(), split) == splits.end()) {
    throw core::InputError(fmt::format("{}: unknown split '{}' (splits: {})", dataset, split, fmt::join(splits, ", ")));
  }
}

// MRD (Kaggle balraj98/massachusetts-roads-dataset): <root>/mrd/{png,tiff}/<split>{,_labels}/.
std::vector<ImageRecord> list_mrd(const std::string& split, const fs::path& root) {
  require_split("mrd", split, {"train", "val", "test"});
  for (const char* layout : {"png", "tiff"}) {
    const fs::path images = root / "mrd" / layout / split, labels = root / "mrd" / layout / (split + "_labels");
    if (fs::is_directory(images) || fs::is_directory(labels)) {
      return pair_by_stem("mrd", split, images_by_stem(images), images_by_stem(labels));
    }
  }
  throw core::InputError(fmt::format("mrd: split '{0}' not found under {1} (looked for png/{0}, png/{0}_labels, "
                                     "tiff/{0}, tiff/{0}_labels)",
                                     split, (root / "mrd").string()));
}

// DeepGlobe road extraction (Kaggle): <root>/deepglobe/<split>/<id>_sat.jpg, labels <id>_mask.png
// in train only; valid/test are listed without labels.
std::vector<ImageRecord> list_deepglobe(const std::string& split, const fs::path& root) {
  require_split("deepglobe", split, {"train", "valid", "test"});
  const fs::path dir = root / "deepglobe" / split;
  if (!fs::is_directory(dir)) {
    throw core::InputError(fmt::format("deepglobe: split '{}' not found ({} is not a directory)", split, dir.string()));
  }
  return pair_by_stem("deepglobe", split, images_by_stem(dir, "_sat"), images_by_stem(dir, "_mask"));
}

// The folder of a generic-layout dataset below root, for the names the project knows.
fs::path generic_dir(const std::string& dataset, const fs::path& root) {
  if (dataset == "aerial-offroad") return root / "aerial-offroad" / "dataset";
  if (dataset == "rural-roads") return root / "rural-roads" / "rural-road-hq686842";
  const fs::path as_path(dataset);
  if (dataset.find('/') != std::string::npos && fs::is_directory(as_path)) return as_path;
  return root / dataset;
}

bool has_generic_layout(const fs::path& dir) {
  return fs::is_directory(dir / "images") || fs::is_directory(dir / "masks") || fs::is_directory(dir / "labels");
}

}  // namespace

std::vector<ImageRecord> list_image_folder(const fs::path& dir, const std::string& dataset, const std::string& split) {
  fs::path base = dir;
  if (!has_generic_layout(base) || split != "test") base = dir / split;
  if (!has_generic_layout(base)) {
    throw core::InputError(fmt::format("{}: split '{}' not found: expected {}/images/ with masks/ or labels/{}", dataset,
                                       split, dir.string(), split == "test" ? "" : fmt::format(", or {}/{}/images/", dir.string(), split)));
  }
  const fs::path labels = fs::is_directory(base / "masks") ? base / "masks" : base / "labels";
  return pair_by_stem(dataset, split, images_by_stem(base / "images"), images_by_stem(labels));
}

std::vector<ImageRecord> list_split(const std::string& dataset, const std::string& split, const fs::path& root) {
  if (dataset == "synthetic") {
    require_split("synthetic", split, {"test"});
    return list_synthetic();
  }
  if (!dataset_present(dataset, root)) {
    throw core::InputError(fmt::format("dataset '{}' not found under data root {} (known: {}; see docs/datasets.md "
                                       "for the layouts)",
                                       dataset, root.string(), fmt::join(known_datasets(), ", ")));
  }
  if (dataset == "mrd") return list_mrd(split, root);
  if (dataset == "deepglobe") return list_deepglobe(split, root);
  return list_image_folder(generic_dir(dataset, root), dataset, split);
}

bool dataset_present(const std::string& dataset, const fs::path& root) {
  if (dataset == "synthetic") return true;
  if (dataset.empty()) return false;
  if (dataset == "mrd") return fs::is_directory(root / "mrd" / "png") || fs::is_directory(root / "mrd" / "tiff");
  if (dataset == "deepglobe") {
    return fs::is_directory(root / "deepglobe" / "train") || fs::is_directory(root / "deepglobe" / "valid") ||
           fs::is_directory(root / "deepglobe" / "test");
  }
  const fs::path dir = generic_dir(dataset, root);
  if (has_generic_layout(dir)) return true;
  // A folder of per-split generic layouts (<dir>/<split>/images).
  if (!fs::is_directory(dir)) return false;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.is_directory() && has_generic_layout(entry.path())) return true;
  }
  return false;
}

}  // namespace urabench::datasets
