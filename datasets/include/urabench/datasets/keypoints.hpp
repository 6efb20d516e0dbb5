#pragma once
// Keypoints of the Aerial Traversability and Planning Dataset (cosmonautd/Aerial, ESWA 2019): each
// keypoints-{reachable,unreachable}/<name>.jpg is black with small white discs, one per point; a
// point is its disc's centroid. Reachable points become fixed problems (pairs of them).
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "urabench/core/grid.hpp"
#include "urabench/datasets/dataset.hpp"
#include "urabench/datasets/problems.hpp"

namespace urabench::datasets {

struct Keypoint {
  double x = 0.0;  // centroid, image pixels (column)
  double y = 0.0;  // (row)
  int area = 0;    // pixels >= 128
};
// Discs of >= min_area pixels, sorted by (y, x). Throws core::InputError for unreadable files.
std::vector<Keypoint> detect_keypoint_discs(const std::filesystem::path& image, int min_area = 20);

// <dataset dir>/keypoints-<kind>/<label file name> for an aerial-offroad record.
std::filesystem::path keypoints_path(const ImageRecord& record, const std::string& kind = "reachable");

// Up to per_image pairs of reachable keypoints, chosen by a seeded shuffle of all unordered pairs,
// keeping pairs whose grid cells (snapped to the nearest traversable cell) share a component.
std::vector<Problem> keypoint_problems(const ImageRecord& record, const std::vector<Keypoint>& keypoints,
                                       const core::BinaryGrid& truth, int per_image, std::uint64_t seed);

}  // namespace urabench::datasets
