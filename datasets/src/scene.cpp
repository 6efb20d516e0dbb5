// Loading an ImageRecord's pixels and its ground truth on the planning grid.
#include "urabench/datasets/scene.hpp"

#include <fmt/format.h>

#include <cmath>
#include <opencv2/imgcodecs.hpp>  // the cv::IMREAD_* flags only (core/image_codecs.hpp)

#include "urabench/core/error.hpp"
#include "urabench/core/image_file.hpp"
#include "urabench/core/map_io.hpp"
#include "urabench/datasets/synthetic.hpp"

namespace urabench::datasets {
namespace {

namespace fs = std::filesystem;

const fs::path& require_image(const ImageRecord& r) {
  if (!r.image) throw core::InputError(fmt::format("{}/{}/{}: no image (label-only entry)", r.dataset, r.split, r.stem));
  return *r.image;
}

bool is_embedded_synthetic(const ImageRecord& r) { return r.dataset == "synthetic" && !r.image && !r.label; }

}  // namespace

std::pair<int, int> image_dimensions(const fs::path& path) {
  // From the header alone (no decode), with the checks of the image reader.
  const core::ImageHeader h = core::read_image_header(path);
  const std::uint64_t limit = core::max_image_pixels();
  if (h.width == 0 || h.height == 0 || h.width > limit || h.height > limit / h.width) {
    throw core::InputError(fmt::format("{}: unusable image size {}x{} in its header (the limit is {} pixels)",
                                       path.string(), h.width, h.height, limit));
  }
  return {static_cast<int>(h.width), static_cast<int>(h.height)};
}

cv::Mat load_image(const ImageRecord& record) {
  if (is_embedded_synthetic(record)) {
    return generate_scene(synthetic_seed(record.stem), kSyntheticSceneSide, kSyntheticSceneSide).rgb;
  }
  return core::read_image_file(require_image(record), cv::IMREAD_COLOR);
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
  const double height = std::max(1.0, std::round(static_cast<double>(side) * h / w));
  if (height > 20000) {
    throw core::InputError(fmt::format("{}/{}/{}: a {}-cell-wide grid on its {}x{} image would be {} cells high (at most "
                                       "20000); use a smaller grid",
                                       record.dataset, record.split, record.stem, side, w, h, height));
  }
  return {side, static_cast<int>(height)};
}

void require_grid_frame(const ImageRecord& record, int grid_width, int grid_height) {
  const auto [w, h] = native_size(record);
  core::require_grid_frame(w, h, grid_width, grid_height,
                           fmt::format("{}/{}/{}", record.dataset, record.split, record.stem));
}

core::BinaryGrid load_ground_truth(const ImageRecord& record, int grid_width, int grid_height) {
  const core::BinaryGrid label = load_label(record);
  core::require_grid_frame(label.width(), label.height(), grid_width, grid_height,
                           fmt::format("{}/{}/{}", record.dataset, record.split, record.stem));
  if (record.image) {
    const auto [iw, ih] = image_dimensions(*record.image);
    core::require_same_aspect(iw, ih, label.width(), label.height(),
                              fmt::format("{} against {}", record.label->string(), record.image->string()));
  }
  return core::resample_mask(label, grid_width, grid_height);
}

}  // namespace urabench::datasets
