#pragma once
// The image-codec module (urabench_imgcodecs_module.so): OpenCV's imread and imwrite, shared by
// image_codecs.cpp (the host side) and imgcodecs_module.cpp (the module).
#include <opencv2/core.hpp>
#include <string>
#include <string_view>

namespace urabench::core::imgcodecs_module {

inline constexpr std::string_view kName = "urabench_imgcodecs_module";
inline constexpr std::string_view kRead = "urabench_imgcodecs_read";
using Read = void(const std::string& path, int flags, cv::Mat& image);
inline constexpr std::string_view kWrite = "urabench_imgcodecs_write";
using Write = bool(const std::string& path, const cv::Mat& image);

}  // namespace urabench::core::imgcodecs_module
