#include "urabench/core/image_codecs.hpp"

#include "imgcodecs_module.hpp"
#include "urabench/core/module.hpp"

namespace urabench::core {

cv::Mat imread(const std::filesystem::path& path, int flags) {
  static auto* const read = module_function<imgcodecs_module::Read>(imgcodecs_module::kName, imgcodecs_module::kRead);
  cv::Mat image;
  read(path.string(), flags, image);
  return image;
}

bool imwrite(const std::filesystem::path& path, const cv::Mat& image) {
  static auto* const write = module_function<imgcodecs_module::Write>(imgcodecs_module::kName, imgcodecs_module::kWrite);
  return write(path.string(), image);
}

}  // namespace urabench::core
