#pragma once
// Loading one ImageRecord's pixels: the aerial image, the native label, and the ground truth on the
// planning grid (label -> core::load_mask -> core::resample_mask, after an aspect-ratio check
// against the image, since MRD test images are 1024 px while their labels are 1500 px).
#include <filesystem>
#include <utility>

#include <opencv2/core.hpp>

#include "urabench/core/grid.hpp"
#include "urabench/datasets/dataset.hpp"

namespace urabench::datasets {

// Width and height of an image file, from the PNG/JPEG header when possible (no decoding).
std::pair<int, int> image_dimensions(const std::filesystem::path& path);

// The aerial image as CV_8UC3 BGR (synthetic scenes are generated). Throws when the record has none.
cv::Mat load_image(const ImageRecord& record);
// The label at its native resolution. Throws core::InputError for unlabelled records.
core::BinaryGrid load_label(const ImageRecord& record);
// (width, height) of the label, else of the image.
std::pair<int, int> native_size(const ImageRecord& record);
// The planning grid for a record: `side` cells wide, the height keeping the native aspect ratio.
std::pair<int, int> planning_grid_size(const ImageRecord& record, int side);
// Throws InputError unless grid_width x grid_height keeps the record's native aspect ratio
// (core::require_grid_frame): every probability source calls it before resampling anything.
void require_grid_frame(const ImageRecord& record, int grid_width, int grid_height);
// The ground truth resampled to grid_width x grid_height (after require_grid_frame).
core::BinaryGrid load_ground_truth(const ImageRecord& record, int grid_width, int grid_height);

}  // namespace urabench::datasets
