#pragma once
// One trained (or freshly initialised) segmentation network behind a LibTorch-free interface, so
// callers outside segmentation/ never compile LibTorch headers. Model files are LibTorch archives
// holding the weights and the ModelConfig as JSON.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>

#include <opencv2/core.hpp>

#include "urabench/core/grid.hpp"
#include "urabench/segmentation/model_config.hpp"

namespace urabench::segmentation {

struct TilingOptions {
  // false: one pass over the whole (padded) image, however large.
  bool tile = true;
  // Overlap of neighbouring tiles in pixels; < 0 picks input_size / 4.
  int overlap = -1;
  // Tiles per forward pass.
  int batch = 4;
  // Test-time flips: the probability is the mean over the input as it is, mirrored left-right,
  // mirrored top-bottom and both (each prediction mirrored back), at four times the cost.
  bool flips = false;
  // With flips: also the four mirror images of the transposed input (rows for columns), so the
  // mean runs over all eight symmetries of the square, at eight times the cost. Training rotates by
  // right angles, so the networks have seen every one of them.
  bool transposes = false;
};

class SegmentationModel {
 public:
  struct Impl;

  // `device`: "auto" (CUDA when LibTorch has it), "cpu", "cuda" or "cuda:N".
  static SegmentationModel create(const ModelConfig& config, std::uint64_t seed, const std::string& device = "auto");
  // InputError if the file is missing, not a urabench model, or its tensors do not fit its config.
  static SegmentationModel load(const std::filesystem::path& file, const std::string& device = "auto");
  // As load(), and InputError unless the file's config equals `expected` (e.g. the wrong architecture).
  static SegmentationModel load(const std::filesystem::path& file, const ModelConfig& expected,
                                const std::string& device = "auto");
  // Builds `config` and reads only the weights of `file`: InputError when they do not fit.
  static SegmentationModel load_weights(const std::filesystem::path& file, const ModelConfig& config,
                                        const std::string& device = "auto");

  void save(const std::filesystem::path& file) const;
  // Copies encoder weights from a TorchScript file of a torchvision ResNet (docs/segmentation.md
  // shows how to write one); parameter names must match. InputError on a missing or misfitting tensor.
  void import_encoder_weights(const std::filesystem::path& torchscript_file);

  const ModelConfig& config() const;
  std::int64_t parameter_count() const;
  std::string device() const;

  // P(traversable) per pixel of an 8-bit RGB image of any size, at the image's own resolution.
  // Calls on one model are serialised (safe from several threads; LibTorch parallelises inside).
  core::ProbabilityGrid predict(const cv::Mat& rgb, const TilingOptions& tiling = {}) const;

  Impl& impl() const { return *impl_; }

 private:
  explicit SegmentationModel(std::shared_ptr<Impl> impl) : impl_(std::move(impl)) {}
  std::shared_ptr<Impl> impl_;
};

}  // namespace urabench::segmentation
