#pragma once
// Aerial RGB input for the segmentation networks, and the MRD no-data convention: pixels that are
// pure white (255, 255, 255) carry no imagery and are left out of losses and scores.
#include <filesystem>
#include <string>

#include <opencv2/core.hpp>

#include "urabench/core/grid.hpp"

namespace urabench::segmentation {

// Reads an image as 8-bit RGB (CV_8UC3, R first). Alpha is dropped. InputError if the file cannot
// be decoded or has one channel (grayscale is not aerial RGB).
cv::Mat load_rgb_image(const std::filesystem::path& path);
// Throws InputError unless `rgb` is a non-empty CV_8UC3 image; `what` names it in the message.
void require_rgb(const cv::Mat& rgb, const std::string& what);
// The networks downsample by 32 (the total stride of every encoder here), so an image smaller
// than this on a side has less than one cell at the deepest layer, and the upscaling that
// image_size would apply to it invents the detail a prediction needs: such images are refused.
inline constexpr int kMinImageSide = 32;
// Throws InputError naming `what` unless both sides are at least kMinImageSide.
void require_predictable_size(long long width, long long height, const std::string& what);
// 1 where the pixel has imagery, 0 on pure white no-data.
core::BinaryGrid valid_pixels(const cv::Mat& rgb);

}  // namespace urabench::segmentation
