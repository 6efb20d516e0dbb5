// RGB loading and the MRD no-data mask; see rgb_image.hpp.
#include "urabench/segmentation/rgb_image.hpp"

#include <fmt/format.h>

#include <opencv2/imgproc.hpp>

#include "urabench/core/error.hpp"
#include "urabench/core/image_file.hpp"
#include "urabench/core/map_io.hpp"

namespace urabench::segmentation {

cv::Mat load_rgb_image(const std::filesystem::path& path) {
  const cv::Mat raw = core::read_image_file(path, cv::IMREAD_UNCHANGED);
  if (raw.channels() != 3 && raw.channels() != 4) {
    throw core::InputError(fmt::format("{}: expected an RGB aerial image, got {} channel(s) (grayscale?)",
                                       path.string(), raw.channels()));
  }
  cv::Mat rgb;
  cv::cvtColor(raw, rgb, raw.channels() == 4 ? cv::COLOR_BGRA2RGB : cv::COLOR_BGR2RGB);
  if (rgb.depth() != CV_8U) {
    // 16-bit RGB: scale to 8 bits, which is what the networks are normalised for.
    rgb.convertTo(rgb, CV_8U, rgb.depth() == CV_16U ? 1.0 / 257.0 : 255.0);
  }
  return rgb;
}

void require_rgb(const cv::Mat& rgb, const std::string& what) {
  if (rgb.empty()) throw core::InputError(fmt::format("{}: empty image", what));
  if (rgb.type() != CV_8UC3) {
    throw core::InputError(fmt::format("{}: expected 8-bit 3-channel RGB, got {} channel(s) of depth {}", what,
                                       rgb.channels(), rgb.depth()));
  }
}

void require_predictable_size(long long width, long long height, const std::string& what) {
  if (width < kMinImageSide || height < kMinImageSide) {
    throw core::InputError(fmt::format("{}: a {}x{} image is too small for the networks (they need at least {} px on "
                                       "each side: their total stride)",
                                       what, width, height, kMinImageSide));
  }
}

core::BinaryGrid valid_pixels(const cv::Mat& rgb) {
  require_rgb(rgb, "valid_pixels");
  core::BinaryGrid valid(rgb.cols, rgb.rows, 1);
  for (int y = 0; y < rgb.rows; ++y) {
    const auto* row = rgb.ptr<cv::Vec3b>(y);
    for (int x = 0; x < rgb.cols; ++x) {
      const cv::Vec3b& p = row[x];
      if (p[0] == 255 && p[1] == 255 && p[2] == 255) valid[{x, y}] = 0;
    }
  }
  return valid;
}

}  // namespace urabench::segmentation
