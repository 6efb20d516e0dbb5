// MRD folder listing; see mrd_split.hpp.
#include "urabench/segmentation/mrd_split.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstdlib>

#include "urabench/core/error.hpp"

namespace urabench::segmentation {

namespace fs = std::filesystem;

fs::path default_data_root() {
  if (const char* env = std::getenv("URABENCH_DATA"); env != nullptr && *env != '\0') return env;
  return "/work/shared/datasets";
}

SplitListing list_mrd_split(const fs::path& data_root, std::string_view split) {
  const fs::path images = data_root / "mrd" / "png" / split;
  const fs::path labels = data_root / "mrd" / "png" / (std::string(split) + "_labels");
  for (const fs::path& dir : {images, labels}) {
    if (!fs::is_directory(dir)) throw core::InputError(fmt::format("MRD split '{}': no folder {}", split, dir.string()));
  }
  SplitListing listing;
  for (const auto& entry : fs::directory_iterator(labels)) {
    if (!entry.is_regular_file() || entry.path().extension() != ".png") continue;
    const std::string stem = entry.path().stem().string();
    fs::path image = images / (stem + ".png");
    if (!fs::is_regular_file(image)) image = images / (stem + ".jpg");
    if (fs::is_regular_file(image)) {
      listing.pairs.push_back({stem, image, entry.path()});
    } else {
      listing.missing_image.push_back(stem);
    }
  }
  std::sort(listing.pairs.begin(), listing.pairs.end(), [](const auto& a, const auto& b) { return a.stem < b.stem; });
  std::sort(listing.missing_image.begin(), listing.missing_image.end());
  if (listing.pairs.empty()) {
    throw core::InputError(fmt::format("MRD split '{}': no image/label pairs under {}", split, images.string()));
  }
  return listing;
}

}  // namespace urabench::segmentation
