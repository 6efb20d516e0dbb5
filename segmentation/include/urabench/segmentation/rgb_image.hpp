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
// 1 where the pixel has imagery, 0 on pure white no-data.
core::BinaryGrid valid_pixels(const cv::Mat& rgb);

}  // namespace urabench::segmentation
