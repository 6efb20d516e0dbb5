#pragma once
// cv::imread and cv::imwrite through the image-codec module (urabench_imgcodecs_module.so, see
// module.hpp). Debian's OpenCV imgcodecs pulls in GDAL, Poppler, HDF5 and ~140 libraries in all:
// linked into every program, it cost each process about 0.12 s of CPU and 40 MB before main(). Now
// only a process that reads or writes an image loads it, on its first read or write.
// Same arguments, results and exceptions (cv::Exception) as the OpenCV functions; throws
// InputError when the module cannot be loaded. The IMREAD_* flags come from OpenCV's header.
#include <filesystem>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>  // the cv::IMREAD_* flags only: nothing links opencv_imgcodecs but the module

namespace urabench::core {

cv::Mat imread(const std::filesystem::path& path, int flags);
bool imwrite(const std::filesystem::path& path, const cv::Mat& image);

}  // namespace urabench::core
