// Loading an ImageRecord's pixels and its ground truth on the planning grid.
#include "urabench/datasets/scene.hpp"

#include <fmt/format.h>

#include <array>
#include <cmath>
#include <fstream>

#include "urabench/core/error.hpp"
#include "urabench/core/image_codecs.hpp"
#include "urabench/core/map_io.hpp"
#include "urabench/datasets/synthetic.hpp"

namespace urabench::datasets {
namespace {

namespace fs = std::filesystem;

int be16(const unsigned char* p) { return (p[0] << 8) | p[1]; }
int be32(const unsigned char* p) {
  return static_cast<int>((static_cast<unsigned>(p[0]) << 24) | (p[1] << 16) | (p[2] << 8) | p[3]);
}

// PNG: the IHDR chunk follows the 8-byte signature.
std::optional<std::pair<int, int>> png_dimensions(std::ifstream& in) {
  std::array<unsigned char, 24> h{};
  if (!in.read(reinterpret_cast<char*>(h.data()), h.size())) return std::nullopt;
  if (h[0] != 0x89 || h[1] != 'P' || h[2] != 'N' || h[3] != 'G' || h[12] != 'I' || h[13] != 'H') return std::nullopt;
  return std::pair{be32(&h[16]), be32(&h[20])};
}

// JPEG: walk the marker segments to the first start-of-frame (SOF0..SOF15 except DHT/JPG/DAC).
std::optional<std::pair<int, int>> jpeg_dimensions(std::ifstream& in) {
  std::array<unsigned char, 2> soi{};
  if (!in.read(reinterpret_cast<char*>(soi.data()), 2) || soi[0] != 0xFF || soi[1] != 0xD8) return std::nullopt;
  for (int segments = 0; segments < 4096; ++segments) {
    int c = in.get();
    while (c == 0xFF) c = in.get();  // fill bytes
    if (c == EOF) return std::nullopt;
    const int marker = c;
    if (marker == 0xD8 || marker == 0x01 || (marker >= 0xD0 && marker <= 0xD7)) continue;  // no length
    std::array<unsigned char, 2> len{};
    if (!in.read(reinterpret_cast<char*>(len.data()), 2)) return std::nullopt;
    const int length = be16(len.data());
    if (length < 2) return std::nullopt;
    if (marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC) {
      std::array<unsigned char, 5> sof{};
      if (!in.read(reinterpret_cast<char*>(sof.data()), 5)) return std::nullopt;
      return std::pair{be16(&sof[3]), be16(&sof[1])};
    }
    in.seekg(length - 2, std::ios::cur);
  }
  return std::nullopt;
}

const fs::path& require_image(const ImageRecord& r) {
  if (!r.image) throw core::InputError(fmt::format("{}/{}/{}: no image (label-only entry)", r.dataset, r.split, r.stem));
  return *r.image;
}

bool is_embedded_synthetic(const ImageRecord& r) { return r.dataset == "synthetic" && !r.image && !r.label; }

}  // namespace

std::pair<int, int> image_dimensions(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw core::InputError(fmt::format("{}: no such file", path.string()));
  if (auto d = png_dimensions(in); d && d->first > 0 && d->second > 0) return *d;
  in.clear();
  in.seekg(0);
  if (auto d = jpeg_dimensions(in); d && d->first > 0 && d->second > 0) return *d;
  core::require_image_signature(path);
  const cv::Mat m = core::imread(path, cv::IMREAD_UNCHANGED);  // TIFF and the rest: decode
  if (m.empty()) throw core::InputError(fmt::format("{}: cannot decode image", path.string()));
  return {m.cols, m.rows};
}

cv::Mat load_image(const ImageRecord& record) {
  if (is_embedded_synthetic(record)) {
    return generate_scene(synthetic_seed(record.stem), kSyntheticSceneSide, kSyntheticSceneSide).rgb;
  }
  const fs::path& path = require_image(record);
  if (!fs::exists(path)) throw core::InputError(fmt::format("{}: no such file", path.string()));
  core::require_image_signature(path);
  cv::Mat m = core::imread(path, cv::IMREAD_COLOR);
  if (m.empty()) throw core::InputError(fmt::format("{}: cannot decode image", path.string()));
  return m;
}

core::BinaryGrid load_label(const ImageRecord& record) {
  if (is_embedded_synthetic(record)) {
    return generate_scene(synthetic_seed(record.stem), kSyntheticSceneSide, kSyntheticSceneSide).mask;
  }
  if (!record.label) {
    throw core::InputError(fmt::format("{}/{}/{}: no ground-truth label (unlabelled split)", record.dataset,
                                       record.split, record.stem));
  }
  return core::load_mask(*record.label);
}

std::pair<int, int> native_size(const ImageRecord& record) {
  if (is_embedded_synthetic(record)) return {kSyntheticSceneSide, kSyntheticSceneSide};
  if (record.label) return image_dimensions(*record.label);
  return image_dimensions(require_image(record));
}

std::pair<int, int> planning_grid_size(const ImageRecord& record, int side) {
  if (side < 2 || side > 20000) throw core::InputError(fmt::format("grid side {}: expected 2..20000 cells", side));
  const auto [w, h] = native_size(record);
  return {side, std::max(1, static_cast<int>(std::lround(static_cast<double>(side) * h / w)))};
}

core::BinaryGrid load_ground_truth(const ImageRecord& record, int grid_width, int grid_height) {
  const core::BinaryGrid label = load_label(record);
  if (record.image) {
    const auto [iw, ih] = image_dimensions(*record.image);
    core::require_same_aspect(iw, ih, label.width(), label.height(),
                              fmt::format("{} against {}", record.label->string(), record.image->string()));
  }
  return core::resample_mask(label, grid_width, grid_height);
}

}  // namespace urabench::datasets
