#pragma once
// The Massachusetts Roads Dataset folders as published on Kaggle (<root>/mrd/png/<split> and
// <split>_labels). A tiny lister kept here so segmentation does not depend on datasets/.
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace urabench::segmentation {

struct ImageLabelPair {
  std::string stem;
  std::filesystem::path image, label;
};

struct SplitListing {
  std::vector<ImageLabelPair> pairs;      // sorted by stem
  std::vector<std::string> missing_image;  // labels without an image (e.g. MRD test 18178780_15)
};

// $URABENCH_DATA, else /work/shared/datasets.
std::filesystem::path default_data_root();
// split: "train" or "test" (and "val" where present). Images may be .png or .jpg (png first).
// InputError when the folders are missing or hold no pair.
SplitListing list_mrd_split(const std::filesystem::path& data_root, std::string_view split);

}  // namespace urabench::segmentation
