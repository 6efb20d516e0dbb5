// urabench_imgcodecs_module.so: the only code that links OpenCV's imgcodecs (image_codecs.hpp).
#include <opencv2/imgcodecs.hpp>

#include "imgcodecs_module.hpp"
#include "urabench/core/module.hpp"

URABENCH_MODULE_ENTRY const char* urabench_module_abi() { return URABENCH_MODULE_ABI; }

URABENCH_MODULE_ENTRY void urabench_imgcodecs_read(const std::string& path, int flags, cv::Mat& image) {
  image = cv::imread(path, flags);
}

URABENCH_MODULE_ENTRY bool urabench_imgcodecs_write(const std::string& path, const cv::Mat& image) {
  return cv::imwrite(path, image);
}
