// libFuzzer target: probability maps and ground-truth masks (core::load_probability_map,
// core::load_mask) through OpenCV's decoders and the .npy path. The first byte picks the file
// extension; a loaded map must hold probabilities in [0, 1] and a mask only 0/1.
#include <opencv2/core/utils/logger.hpp>

#include <array>
#include <cstdint>
#include <cstdlib>

#include "input_file.hpp"
#include "urabench/core/error.hpp"
#include "urabench/core/map_io.hpp"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  // A header may declare a gigapixel image; keep decodes within the fuzzer's memory limit.
  ::setenv("OPENCV_IO_MAX_IMAGE_PIXELS", "4194304", 0);
  cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_SILENT);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  static constexpr std::array<const char*, 5> kExtensions{".png", ".npy", ".tif", ".jpg", ".bmp"};
  const auto path = urabench::fuzz::write_input(data + 1, size - 1, kExtensions[data[0] % kExtensions.size()]);
  try {
    const auto map = urabench::core::load_probability_map(path);
    for (std::size_t i = 0; i < map.size(); ++i) {
      if (!(map.at(i) >= 0.0f && map.at(i) <= 1.0f)) std::abort();
    }
  } catch (const urabench::core::InputError&) {
  }
  try {
    const auto mask = urabench::core::load_mask(path);
    for (std::size_t i = 0; i < mask.size(); ++i) {
      if (mask.at(i) > 1) std::abort();
    }
  } catch (const urabench::core::InputError&) {
  }
  return 0;
}
