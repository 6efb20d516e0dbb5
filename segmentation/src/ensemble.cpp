// Ensemble fusion; see ensemble.hpp.
#include "urabench/segmentation/ensemble.hpp"

#include <algorithm>

#include "urabench/core/error.hpp"

namespace urabench::segmentation {

Ensemble Ensemble::load(const std::vector<std::filesystem::path>& files, const std::string& device) {
  Ensemble e;
  for (const auto& f : files) e.add(SegmentationModel::load(f, device));
  return e;
}

core::ProbabilityGrid fuse_max(const std::vector<core::ProbabilityGrid>& members) {
  if (members.empty()) throw core::InputError("ensemble has no members");
  core::ProbabilityGrid fused = members.front();
  for (std::size_t m = 1; m < members.size(); ++m) {
    if (members[m].width() != fused.width() || members[m].height() != fused.height()) {
      throw core::InputError("ensemble members predicted maps of different sizes");
    }
    for (std::size_t i = 0; i < fused.size(); ++i) fused.at(i) = std::max(fused.at(i), members[m].at(i));
  }
  return fused;
}

core::ProbabilityGrid predict_probability(const Ensemble& ensemble, const cv::Mat& rgb, const TilingOptions& tiling) {
  if (ensemble.size() == 0) throw core::InputError("ensemble has no members");
  std::vector<core::ProbabilityGrid> maps;
  for (std::size_t i = 0; i < ensemble.size(); ++i) maps.push_back(ensemble.member(i).predict(rgb, tiling));
  return fuse_max(maps);
}

}  // namespace urabench::segmentation
