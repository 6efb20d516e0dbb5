#include "urabench/core/map_io.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <initializer_list>
#include <opencv2/imgproc.hpp>

#include "urabench/core/error.hpp"
#include "urabench/core/image_codecs.hpp"
#include "urabench/core/image_file.hpp"
#include "urabench/core/input_file.hpp"
#include "urabench/core/npy.hpp"

namespace urabench::core {
namespace {

std::string lower_extension(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

cv::Mat read_image(const std::filesystem::path& path) {
  return read_image_file(path, cv::IMREAD_UNCHANGED | cv::IMREAD_ANYDEPTH);
}

// Reduces a 3/4-channel image whose colour channels are equal to one channel.
cv::Mat single_channel(const cv::Mat& m, const std::string& what) {
  if (m.channels() == 1) return m;
  if (m.channels() != 3 && m.channels() != 4) {
    throw InputError(fmt::format("{}: expected 1 or 3 channels, found {}", what, m.channels()));
  }
  std::vector<cv::Mat> ch;
  cv::split(m, ch);
  cv::Mat diff;
  cv::absdiff(ch[0], ch[1], diff);
  double d01 = cv::norm(diff, cv::NORM_INF);
  cv::absdiff(ch[1], ch[2], diff);
  double d12 = cv::norm(diff, cv::NORM_INF);
  // JPEG chroma noise can make grey pixels differ by a few levels.
  const double tolerance = m.depth() == CV_8U ? 8.0 : (m.depth() == CV_16U ? 2048.0 : 0.03);
  if (d01 > tolerance || d12 > tolerance) {
    throw InputError(fmt::format("{}: a probability map or mask must be greyscale; this image has colour", what));
  }
  return ch[0];
}

void validate_probabilities(const ProbabilityGrid& g, const std::string& what) {
  std::size_t bad = 0, first = 0;
  for (std::size_t i = 0; i < g.size(); ++i) {
    const float v = g.at(i);
    if (!(v >= 0.0f && v <= 1.0f)) {  // also catches NaN
      if (bad++ == 0) first = i;
    }
  }
  if (bad > 0) {
    const Cell c = g.cell(first);
    throw InputError(fmt::format("{}: {} value(s) are not probabilities in [0, 1] (first at x={}, y={}: {})",
                                 what, bad, c.x, c.y, g.at(first)));
  }
}

}  // namespace

// cv::imread picks a decoder by content, not extension, and Debian's OpenCV also has DICOM (GDCM),
// HDR, PxM, ... decoders; GDCM aborts the process on some malformed files. Only PNG, JPEG and TIFF
// reach OpenCV.
void require_image_signature(const std::filesystem::path& path) {
  std::ifstream in = open_input_file(path);
  std::array<unsigned char, 8> b{};
  in.read(reinterpret_cast<char*>(b.data()), b.size());
  const auto n = static_cast<std::size_t>(in.gcount());
  const auto starts = [&](std::initializer_list<unsigned char> magic) {
    return n >= magic.size() && std::equal(magic.begin(), magic.end(), b.begin());
  };
  const bool png = starts({0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'});
  const bool jpeg = starts({0xff, 0xd8, 0xff});
  const bool tiff = starts({'I', 'I', 42, 0}) || starts({'M', 'M', 0, 42}) || starts({'I', 'I', 43, 0}) ||
                    starts({'M', 'M', 0, 43});  // classic and BigTIFF
  if (!png && !jpeg && !tiff) {
    throw InputError(fmt::format("{}: not a PNG, JPEG or TIFF image ({})", path.string(),
                                 n == 0 ? "empty file" : "unrecognised signature"));
  }
}

ProbabilityGrid probability_from_mat(const cv::Mat& input, const std::string& what) {
  cv::Mat m = single_channel(input, what);
  cv::Mat f;
  switch (m.depth()) {
    case CV_8U: m.convertTo(f, CV_32F, 1.0 / 255.0); break;
    case CV_16U: m.convertTo(f, CV_32F, 1.0 / 65535.0); break;
    case CV_32F: f = m; break;
    case CV_64F: m.convertTo(f, CV_32F); break;
    default: throw InputError(fmt::format("{}: unsupported pixel type (expected 8/16-bit integer or float)", what));
  }
  ProbabilityGrid g(f.cols, f.rows);
  for (int y = 0; y < f.rows; ++y) {
    const float* row = f.ptr<float>(y);
    std::copy(row, row + f.cols, g.data() + static_cast<std::size_t>(y) * f.cols);
  }
  validate_probabilities(g, what);
  return g;
}

ProbabilityGrid load_probability_map(const std::filesystem::path& path) {
  const std::string what = path.string();
  if (lower_extension(path) == ".npy") {
    const NpyArray a = read_npy(path);
    int channel = -1;
    if (a.shape.size() == 3 && a.shape[2] == 2) channel = 1;  // authors' (H, W, 2): channel 1 = traversable
    else if (a.shape.size() != 2) {
      throw InputError(fmt::format("{}: expected shape (H, W) or (H, W, 2), found {} dimension(s)", what, a.shape.size()));
    }
    if (a.dtype.substr(1) != "f4" && a.dtype.substr(1) != "f8") {
      throw InputError(fmt::format("{}: expected float32 or float64 probabilities, found dtype '{}'", what, a.dtype));
    }
    if (a.shape[0] == 0 || a.shape[1] == 0 || a.shape[0] > 1u << 20 || a.shape[1] > 1u << 20) {
      throw InputError(fmt::format("{}: unusable shape ({}, {})", what, a.shape[0], a.shape[1]));
    }
    ProbabilityGrid g(static_cast<int>(a.shape[1]), static_cast<int>(a.shape[0]));
    const std::size_t stride = channel < 0 ? 1 : 2;
    const std::size_t offset = channel < 0 ? 0 : 1;
    for (std::size_t i = 0; i < g.size(); ++i) g.at(i) = static_cast<float>(a.values[i * stride + offset]);
    validate_probabilities(g, what);
    return g;
  }
  return probability_from_mat(read_image(path), what);
}

BinaryGrid load_mask(const std::filesystem::path& path) {
  const std::string what = path.string();
  cv::Mat m = single_channel(read_image(path), what);
  double full_scale;
  switch (m.depth()) {
    case CV_8U: full_scale = 255.0; break;
    case CV_16U: full_scale = 65535.0; break;
    case CV_32F:
    case CV_64F: full_scale = 1.0; break;
    default: throw InputError(fmt::format("{}: unsupported mask pixel type", what));
  }
  cv::Mat f;
  m.convertTo(f, CV_32F, 1.0 / full_scale);
  BinaryGrid g(f.cols, f.rows, 0);
  for (int y = 0; y < f.rows; ++y) {
    const float* row = f.ptr<float>(y);
    for (int x = 0; x < f.cols; ++x) g[{x, y}] = row[x] >= 0.5f ? 1 : 0;
  }
  return g;
}

cv::Mat to_mat(const ProbabilityGrid& grid) {
  cv::Mat m(grid.height(), grid.width(), CV_32F);
  for (int y = 0; y < grid.height(); ++y) {
    std::copy_n(grid.data() + static_cast<std::size_t>(y) * grid.width(), grid.width(), m.ptr<float>(y));
  }
  return m;
}

cv::Mat to_mat(const BinaryGrid& grid) {
  cv::Mat m(grid.height(), grid.width(), CV_8U);
  for (int y = 0; y < grid.height(); ++y) {
    std::copy_n(grid.data() + static_cast<std::size_t>(y) * grid.width(), grid.width(), m.ptr<std::uint8_t>(y));
  }
  return m;
}

ProbabilityGrid resample_probability(const ProbabilityGrid& probability, int width, int height) {
  if (width <= 0 || height <= 0) throw InputError(fmt::format("grid size {}x{} must be positive", width, height));
  if (probability.width() == width && probability.height() == height) return probability;
  cv::Mat out;
  cv::resize(to_mat(probability), out, cv::Size(width, height), 0, 0, cv::INTER_AREA);
  ProbabilityGrid g(width, height);
  for (int y = 0; y < height; ++y) {
    const float* row = out.ptr<float>(y);
    for (int x = 0; x < width; ++x) g[{x, y}] = std::clamp(row[x], 0.0f, 1.0f);
  }
  return g;
}

BinaryGrid resample_mask(const BinaryGrid& mask, int width, int height) {
  if (width <= 0 || height <= 0) throw InputError(fmt::format("grid size {}x{} must be positive", width, height));
  if (mask.width() == width && mask.height() == height) return mask;
  cv::Mat f, out;
  to_mat(mask).convertTo(f, CV_32F);
  cv::resize(f, out, cv::Size(width, height), 0, 0, cv::INTER_AREA);
  BinaryGrid g(width, height, 0);
  for (int y = 0; y < height; ++y) {
    const float* row = out.ptr<float>(y);
    for (int x = 0; x < width; ++x) g[{x, y}] = row[x] >= 0.5f ? 1 : 0;
  }
  return g;
}

void require_same_aspect(int width_a, int height_a, int width_b, int height_b, const std::string& what,
                         double tolerance) {
  const double a = static_cast<double>(width_a) / height_a;
  const double b = static_cast<double>(width_b) / height_b;
  if (std::abs(a - b) > tolerance * std::max(a, b)) {
    throw InputError(fmt::format("{}: aspect ratios differ ({}x{} against {}x{})", what, width_a, height_a,
                                 width_b, height_b));
  }
}

void require_grid_frame(int image_width, int image_height, int grid_width, int grid_height, const std::string& what) {
  const double expected_height = static_cast<double>(grid_width) * image_height / image_width;
  const double expected_width = static_cast<double>(grid_height) * image_width / image_height;
  const auto near = [](double value, double expected) { return std::abs(value - expected) <= std::max(1.0, 0.01 * expected); };
  if (near(grid_height, expected_height) || near(grid_width, expected_width)) return;
  const double distortion = (static_cast<double>(grid_width) / grid_height) / (static_cast<double>(image_width) / image_height);
  throw InputError(fmt::format("{}: the planning grid {}x{} has another aspect ratio than the image ({}x{}); resampling "
                               "would distort the map {:.3g}:1 (coordinates are cells of the grid, which must keep the "
                               "image's shape)",
                               what, grid_width, grid_height, image_width, image_height,
                               distortion >= 1.0 ? distortion : 1.0 / distortion));
}

void write_probability_png16(const std::filesystem::path& path, const ProbabilityGrid& grid) {
  cv::Mat m;
  to_mat(grid).convertTo(m, CV_16U, 65535.0);
  if (!core::imwrite(path, m)) throw InputError(fmt::format("{}: cannot write PNG", path.string()));
}

void write_mask_png(const std::filesystem::path& path, const BinaryGrid& mask) {
  cv::Mat m = to_mat(mask) * 255;
  if (!core::imwrite(path, m)) throw InputError(fmt::format("{}: cannot write PNG", path.string()));
}

}  // namespace urabench::core
