#pragma once
// The embedded default dataset: procedural aerial-like scenes (a connected road/trail network on
// textured terrain with meadows, forest, trees and buildings) with their ground-truth masks, so the
// benchmark runs with no downloads. Deterministic for a seed on every platform.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "urabench/core/grid.hpp"
#include "urabench/datasets/dataset.hpp"

namespace urabench::datasets {

inline constexpr int kDefaultSyntheticCount = 12;
// Native size of the listed scenes synthetic-000 ...: the paper's planning grid, so no resampling.
inline constexpr int kSyntheticSceneSide = 600;

struct SyntheticScene {
  cv::Mat rgb;             // CV_8UC3, channels in OpenCV's BGR order (cv::imwrite writes it as it is)
  core::BinaryGrid mask;   // 1 = traversable: roads, trails and open meadow, minus trees and buildings
};

// Throws core::InputError unless 16 <= width, height <= 20000.
SyntheticScene generate_scene(std::uint64_t seed, int width, int height);

// synthetic-000 ... synthetic-<count-1>, split "test"; scene "synthetic-N" is generate_scene(N, side, side).
std::vector<ImageRecord> list_synthetic(int count = kDefaultSyntheticCount);
// The seed encoded in a synthetic stem ("synthetic-007" -> 7); throws core::InputError otherwise.
std::uint64_t synthetic_seed(const std::string& stem);
std::string synthetic_stem(std::uint64_t seed);

// Writes scenes seeds first_seed .. first_seed+count-1 as <dir>/images/<stem>.png and
// <dir>/masks/<stem>.png (0/255), the generic layout that list_image_folder reads back.
void write_synthetic_dataset(const std::filesystem::path& dir, int count, int width, int height,
                             std::uint64_t first_seed);

}  // namespace urabench::datasets
