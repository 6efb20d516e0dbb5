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
// working directory or to the source tree when that exists; nullopt when none exists. An override
// or $URABENCH_DATA that names no directory is an error (core::InputError), not a silent fallback.
std::optional<std::filesystem::path> data_root(const std::optional<std::filesystem::path>& override = std::nullopt);

// Names the loaders know: mrd, deepglobe, aerial-offroad, rural-roads, synthetic. Any other name is
// read as a generic folder <root>/<name> (or a directory path) in the image-folder layout.
std::vector<std::string> known_datasets();

// Lists a split of a dataset below `root`, sorted by stem. Throws core::InputError when the
// dataset or split is not there (callers that want "skip if missing" check dataset_present()).
// "synthetic" needs no root: it lists the generated scenes synthetic-000 ... (see synthetic.hpp).
std::vector<ImageRecord> list_split(const std::string& dataset, const std::string& split,
                                    const std::filesystem::path& root);
bool dataset_present(const std::string& dataset, const std::filesystem::path& root);

// The generic "images + masks paired by file stem" layout (docs/datasets.md): <dir>/images/ beside
// <dir>/masks/ or <dir>/labels/, any of .png/.jpg/.jpeg/.tif/.tiff; split "test" is the whole folder,
// another split reads <dir>/<split>/images. Used for aerial-offroad, rural-roads, CAVS-like sets,
// `urabench synth` output, and any folder named as a dataset.
std::vector<ImageRecord> list_image_folder(const std::filesystem::path& dir, const std::string& dataset,
                                           const std::string& split = "test");

}  // namespace urabench::datasets
