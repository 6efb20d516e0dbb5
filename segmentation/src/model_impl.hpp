#pragma once
// The LibTorch side of SegmentationModel, shared by the few translation units that need it
// (model files, inference, training). Not a public header.
#include <torch/nn.h>
#include <torch/serialize.h>

#include <memory>
#include <mutex>
#include <string>

#include <opencv2/core.hpp>

#include "network.hpp"
#include "urabench/segmentation/segmentation_model.hpp"

namespace urabench::segmentation {

struct SegmentationModel::Impl {
  ModelConfig config;
  torch::Device device{torch::kCPU};
  std::shared_ptr<detail::SegmentationNetwork> net;
  // predict() is const but switches the network to eval mode; callers may share one model.
  std::mutex predict_mutex;
};

namespace detail {

inline constexpr const char* kConfigKey = "urabench_model_config";

// "auto" -> CUDA when available, else CPU; "cpu", "cuda", "cuda:N". InputError otherwise.
torch::Device parse_device(const std::string& name);
// 8-bit RGB images of one size -> normalised float batch (N, 3, H, W) on `device` (ImageNet mean/std,
// the statistics torchvision's pretrained encoders expect).
torch::Tensor to_input_batch(const std::vector<cv::Mat>& rgb, const torch::Device& device);
// P(traversable) for a batch, (N, H, W).
torch::Tensor traversable_probability(detail::SegmentationNetwork& net, const torch::Tensor& batch);
// Builds and randomly initialises (from `seed`) a network on `device`.
std::shared_ptr<SegmentationModel::Impl> make_impl(const ModelConfig& config, std::uint64_t seed,
                                                   const torch::Device& device);
// Reads the network's tensors from `archive` into impl.net, checking every name and shape.
void read_weights(SegmentationModel::Impl& impl, torch::serialize::InputArchive& archive, const std::string& what);
void write_model(const SegmentationModel::Impl& impl, torch::serialize::OutputArchive& archive);

}  // namespace detail
}  // namespace urabench::segmentation
