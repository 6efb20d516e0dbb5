#pragma once
// Loading traversal-probability maps and ground-truth masks, and resampling both to the planning grid.
#include <filesystem>

#include <opencv2/core.hpp>

#include "urabench/core/grid.hpp"

namespace urabench::core {

// Throws InputError unless the file starts like a PNG, JPEG or TIFF. Call it before any cv::imread:
// OpenCV picks a decoder by content, and some of Debian's (GDCM for DICOM) abort on bad input.
void require_image_signature(const std::filesystem::path& path);

// Probability that a pixel is traversable, from:
//  - .png/.tif/.tiff/.jpg 8-bit (v / 255) or 16-bit (v / 65535) single channel (or 3 equal channels);
//  - .tif/.tiff float32 single channel, values used as they are;
//  - .npy float32/float64 of shape (H, W), or (H, W, 2) where channel 1 is P(traversable).
// Throws InputError for unreadable files, wrong shapes, and NaN/Inf/out-of-[0,1] values.
ProbabilityGrid load_probability_map(const std::filesystem::path& path);

// Ground-truth mask from PNG/JPEG/TIFF: a pixel is traversable when it is at least half of the
// type's full scale (>= 128 for 8-bit), which also removes JPEG ringing near edges.
BinaryGrid load_mask(const std::filesystem::path& path);

// Area-averaged resampling of probabilities to width x height.
ProbabilityGrid resample_probability(const ProbabilityGrid& probability, int width, int height);
// Area-averaged resampling of a 0/1 mask, then >= 0.5.
BinaryGrid resample_mask(const BinaryGrid& mask, int width, int height);

// Throws InputError unless the two sizes have the same aspect ratio within `tolerance` (relative).
void require_same_aspect(int width_a, int height_a, int width_b, int height_b, const std::string& what,
                         double tolerance = 0.01);

// Throws InputError unless a grid_width x grid_height planning grid has the image's aspect ratio,
// within 1 % or the one cell that rounding the height costs: "<what>: the planning grid 600x300
// has another aspect ratio than the image (1500x1500); resampling would distort the map 2:1".
void require_grid_frame(int image_width, int image_height, int grid_width, int grid_height, const std::string& what);

// Conversions to and from OpenCV matrices (CV_32F for probabilities, CV_8U 0/1 for masks).
cv::Mat to_mat(const ProbabilityGrid& grid);
cv::Mat to_mat(const BinaryGrid& grid);
ProbabilityGrid probability_from_mat(const cv::Mat& mat, const std::string& what);

// Writes probabilities as a 16-bit PNG (v * 65535), readable back by load_probability_map.
void write_probability_png16(const std::filesystem::path& path, const ProbabilityGrid& grid);
// Writes a mask as an 8-bit PNG with 0/255 values.
void write_mask_png(const std::filesystem::path& path, const BinaryGrid& mask);

}  // namespace urabench::core
