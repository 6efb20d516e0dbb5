#pragma once
// Datasets in their published folder layouts, listed as (image, label) records.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace urabench::datasets {

// One image of a dataset split. `label` is absent for unlabelled splits (DeepGlobe valid/test)
// and `image` is absent for label-only entries (MRD 18178780_15 in the shared samples).
struct ImageRecord {
  std::string dataset;  // "mrd", "deepglobe", "aerial-offroad", "rural-roads", "synthetic", or a folder name
  std::string split;    // "train", "val", "test", ...
  std::string stem;     // file stem, the image's key in problem files and records
  std::optional<std::filesystem::path> image;
  std::optional<std::filesystem::path> label;
};

// The data root: `override` if given, else $URABENCH_DATA, else ../shared/datasets relative to the
// working directory or to the source tree when that exists; nullopt when none exists.
std::optional<std::filesystem::path> data_root(const std::optional<std::filesystem::path>& override = std::nullopt);

// Names the loaders know: mrd, deepglobe, aerial-offroad, rural-roads, synthetic.
std::vector<std::string> known_datasets();

// Lists a split of a dataset below `root`, sorted by stem. Throws core::InputError when the
// dataset or split is not there (callers that want "skip if missing" check dataset_present()).
// "synthetic" needs no root: it lists the generated scenes synthetic-000 ... (see synthetic.hpp).
std::vector<ImageRecord> list_split(const std::string& dataset, const std::string& split,
                                    const std::filesystem::path& root);
bool dataset_present(const std::string& dataset, const std::filesystem::path& root);

}  // namespace urabench::datasets
