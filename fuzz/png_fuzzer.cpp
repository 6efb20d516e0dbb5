// libFuzzer target: core::decode_png (libpng directly) against OpenCV's own PNG decoder
// (cv::imdecode, linked here only). The first byte picks the imread flags. Aborts on a crash and on
// any disagreement: one decoder accepting what the other refuses, or different types, sizes or
// pixels (core/png_file.hpp promises cv::imread's result).
#include <fcntl.h>
#include <unistd.h>

#include <opencv2/core/utils/logger.hpp>
#include <opencv2/imgcodecs.hpp>

#include <array>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <string_view>

#include "urabench/core/error.hpp"
#include "urabench/core/image_file.hpp"
#include "urabench/core/png_file.hpp"

namespace {

constexpr std::uint64_t kMaxPixels = 4194304;  // keeps decodes within the fuzzer's memory limit

[[noreturn]] void disagree(const char* what) {
  std::fprintf(stderr, "png_fuzzer: %s\n", what);
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  // OpenCV's own budget, checked as read_image_file checks ours before it decodes.
  ::setenv("OPENCV_IO_MAX_IMAGE_PIXELS", "4194304", 1);
  cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_SILENT);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  static constexpr std::array<int, 8> kFlags{cv::IMREAD_UNCHANGED, cv::IMREAD_GRAYSCALE, cv::IMREAD_COLOR, cv::IMREAD_ANYDEPTH,
                                             cv::IMREAD_ANYDEPTH | cv::IMREAD_COLOR, cv::IMREAD_ANYCOLOR,
                                             cv::IMREAD_ANYCOLOR | cv::IMREAD_ANYDEPTH,
                                             cv::IMREAD_COLOR | cv::IMREAD_IGNORE_ORIENTATION};
  const int flags = kFlags[data[0] % kFlags.size()];
  const std::string_view bytes(reinterpret_cast<const char*>(data + 1), size - 1);
  try {  // read_image_file's checks before decoding: a PNG, within the pixel budget
    const urabench::core::ImageHeader h = urabench::core::parse_image_header(bytes, "fuzz");
    if (h.format != urabench::core::ImageFormat::png || h.width * h.height > kMaxPixels) return 0;
    if (h.width > (1u << 20) || h.height > (1u << 20)) return 0;
  } catch (const urabench::core::InputError&) {
    return 0;
  }
  bool ours_ok = true;
  std::optional<cv::Mat> ours;
  try {
    ours = urabench::core::decode_png(bytes, flags, "fuzz");
  } catch (const urabench::core::InputError&) {
    ours_ok = false;
  }
  // OpenCV's decoder prints each libpng error on stderr: silenced around the call only, so that
  // libFuzzer's and the sanitizers' reports still come out (but for a crash inside OpenCV).
  static const int devnull = ::open("/dev/null", O_WRONLY);
  const int saved = ::dup(2);
  ::dup2(devnull, 2);
  cv::Mat theirs;
  try {
    theirs = cv::imdecode(cv::Mat(1, static_cast<int>(bytes.size()), CV_8U, const_cast<char*>(bytes.data())), flags);
  } catch (const cv::Exception&) {
  }
  ::dup2(saved, 2);
  ::close(saved);
  if (ours_ok && !ours) return 0;  // an EXIF orientation: read_image_file hands it to OpenCV
  if (ours_ok != !theirs.empty()) disagree(ours_ok ? "ours decoded what OpenCV refuses" : "ours refused what OpenCV decodes");
  if (!ours_ok) return 0;
  if (ours->empty()) disagree("ours returned an empty matrix");
  if (ours->type() != theirs.type() || ours->size() != theirs.size()) disagree("type or size differs");
  const std::size_t row = static_cast<std::size_t>(ours->cols) * ours->elemSize();
  for (int y = 0; y < ours->rows; ++y) {
    if (std::memcmp(ours->ptr(y), theirs.ptr(y), row) != 0) disagree("pixels differ");
  }
  return 0;
}
