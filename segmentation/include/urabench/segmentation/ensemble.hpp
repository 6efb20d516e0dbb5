#pragma once
// The URA* paper's segmentation ensemble (Section III-A): the per-pixel maximum of the members'
// traversable probabilities (two members, U-Net and DeepLabV3+, in the paper; any number here).
#include <filesystem>
#include <string>
#include <vector>

#include "urabench/segmentation/segmentation_model.hpp"

namespace urabench::segmentation {

class Ensemble {
 public:
  Ensemble() = default;
  explicit Ensemble(std::vector<SegmentationModel> members) : members_(std::move(members)) {}
  static Ensemble load(const std::vector<std::filesystem::path>& files, const std::string& device = "auto");

  void add(SegmentationModel member) { members_.push_back(std::move(member)); }
  std::size_t size() const { return members_.size(); }
  const SegmentationModel& member(std::size_t i) const { return members_.at(i); }

 private:
  std::vector<SegmentationModel> members_;
};

// Per-pixel max of equally sized maps; InputError when empty or the sizes differ.
core::ProbabilityGrid fuse_max(const std::vector<core::ProbabilityGrid>& members);

// The ensemble's P(traversable) for an 8-bit RGB image (the `model` probability source).
core::ProbabilityGrid predict_probability(const Ensemble& ensemble, const cv::Mat& rgb,
                                          const TilingOptions& tiling = {});

}  // namespace urabench::segmentation
