#pragma once
// `urabench segment predict` and `eval` as library calls: probability maps for a folder of images
// from one or more models (and their ensemble), and Table I scores of such prediction folders.
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "urabench/segmentation/metrics.hpp"
#include "urabench/segmentation/mrd_split.hpp"
#include "urabench/segmentation/segmentation_model.hpp"
#include "urabench/segmentation/segmentation_table.hpp"

namespace urabench::segmentation {

struct PredictionJob {
  std::vector<std::filesystem::path> models;
  std::vector<std::filesystem::path> images;
  std::filesystem::path out_dir;
  std::filesystem::path cache_dir;  // empty: no cache
  TilingOptions tiling;
  std::string device = "auto";
};

struct ImagePrediction {
  std::string image;
  std::vector<bool> cached;  // per model
  double seconds = 0;        // network time for this image, all models (0 when all cached)
};

// Writes <out>/<member>/<stem>.npy, <stem>_prob.png (16-bit) and <stem>_mask.png (>= 0.5) per model,
// members named by architecture ("unet", "deeplabv3plus", suffixed _2, _3 on repeats), and the same
// under <out>/ensemble when there are two or more models. Returns the member folder names.
std::vector<std::string> run_prediction(const PredictionJob& job,
                                        const std::function<void(const ImagePrediction&)>& progress = {});

// Image files (png, jpg, jpeg, tif, tiff) in a folder, sorted; a single file is returned as it is.
std::vector<std::filesystem::path> list_images(const std::filesystem::path& folder_or_file);

struct FolderScores {
  std::string model;
  std::vector<std::pair<std::string, SegmentationScores>> per_image;
};

// Scores every sub-folder of pred_dir that holds <stem>.npy maps against the split's labels (resized
// to the prediction with nearest neighbour), excluding no-data pixels of the split's images.
// InputError when a folder lacks a map for an image of the split.
std::vector<FolderScores> evaluate_prediction_folders(const std::filesystem::path& pred_dir, const SplitListing& split);

}  // namespace urabench::segmentation
