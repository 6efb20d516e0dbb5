// Keypoint discs of the Aerial Traversability and Planning Dataset, and problems from reachable pairs.
#include "urabench/datasets/keypoints.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "random.hpp"
#include "urabench/core/error.hpp"
#include "urabench/core/image_file.hpp"
#include "urabench/core/map_io.hpp"
#include "urabench/datasets/components.hpp"
#include "urabench/datasets/scene.hpp"

namespace urabench::datasets {

std::vector<Keypoint> detect_keypoint_discs(const std::filesystem::path& image, int min_area) {
  const cv::Mat grey = core::read_image_file(image, cv::IMREAD_GRAYSCALE);
  // >= 128 as for masks: it drops the JPEG ringing around each disc.
  cv::Mat binary, labels, stats, centroids;
  cv::threshold(grey, binary, 127, 255, cv::THRESH_BINARY);
  const int n = cv::connectedComponentsWithStats(binary, labels, stats, centroids, 8, CV_32S);
  std::vector<Keypoint> out;
  for (int i = 1; i < n; ++i) {
    const int area = stats.at<int>(i, cv::CC_STAT_AREA);
    if (area >= min_area) out.push_back({centroids.at<double>(i, 0), centroids.at<double>(i, 1), area});
  }
  std::sort(out.begin(), out.end(), [](const Keypoint& a, const Keypoint& b) { return a.y != b.y ? a.y < b.y : a.x < b.x; });
  return out;
}

std::filesystem::path keypoints_path(const ImageRecord& record, const std::string& kind) {
  const auto& anchor = record.label ? record.label : record.image;
  if (!anchor) throw core::InputError(fmt::format("{}: no files to locate keypoints from", record.stem));
  return anchor->parent_path().parent_path() / ("keypoints-" + kind) / anchor->filename();
}

std::vector<Problem> keypoint_problems(const ImageRecord& record, const std::vector<Keypoint>& keypoints,
                                       const core::BinaryGrid& truth, int per_image, std::uint64_t seed) {
  if (per_image < 1) throw core::InputError(fmt::format("--per-image {}: expected >= 1", per_image));
  const auto [native_w, native_h] = native_size(record);
  const Components comps = label_components(truth);
  // Centroid -> the grid cell containing it, snapped onto the resampled ground truth.
  std::vector<Snap> cells;
  for (const Keypoint& k : keypoints) {
    const core::Cell c{std::clamp(static_cast<int>(std::floor(k.x * truth.width() / native_w)), 0, truth.width() - 1),
                       std::clamp(static_cast<int>(std::floor(k.y * truth.height() / native_h)), 0, truth.height() - 1)};
    const std::optional<Snap> s = snap_to_traversable(truth, c);
    cells.push_back(s ? *s : Snap{c, -1.0});
  }
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    for (std::size_t j = i + 1; j < cells.size(); ++j) {
      if (cells[i].distance < 0 || cells[j].distance < 0 || cells[i].cell == cells[j].cell) continue;
      if (comps.label[cells[i].cell] == comps.label[cells[j].cell]) pairs.emplace_back(i, j);
    }
  }
  detail::SplitMix64 rng(detail::mix_seed(seed, detail::hash_name(record.stem)));
  for (std::size_t i = pairs.size(); i > 1; --i) std::swap(pairs[i - 1], pairs[rng.below(i)]);  // Fisher-Yates
  pairs.resize(std::min(pairs.size(), static_cast<std::size_t>(per_image)));
  std::vector<Problem> out;
  for (const auto& [i, j] : pairs) {
    Problem p;
    p.dataset = record.dataset;
    p.split = record.split;
    p.image = record.stem;
    p.id = static_cast<int>(out.size());
    p.start = cells[i].cell;
    p.goal = cells[j].cell;
    p.grid_width = truth.width();
    p.grid_height = truth.height();
    p.snap_distance = std::max(cells[i].distance, cells[j].distance);
    out.push_back(std::move(p));
  }
  return out;
}

}  // namespace urabench::datasets
