// DeepLabV3+; see deeplabv3plus.hpp. Plain 3x3 convolutions stand in for the paper's depthwise
// separable ones (the ResNet variant of DeepLabV3+ works with either).
#include "deeplabv3plus.hpp"

namespace urabench::segmentation::detail {
namespace {

constexpr int kAsppChannels = 256;
constexpr int kLowLevelChannels = 48;

torch::Tensor resize_bilinear(const torch::Tensor& x, int64_t h, int64_t w) {
  return torch::nn::functional::interpolate(
      x, torch::nn::functional::InterpolateFuncOptions().size(std::vector<int64_t>{h, w})
             .mode(torch::kBilinear).align_corners(false));
}

}  // namespace

AsppImpl::AsppImpl(int in_channels, int out_channels, const std::vector<int>& rates) {
  branches_ = register_module("branches", torch::nn::ModuleList());
  branches_->push_back(conv_bn_relu(in_channels, out_channels, 1));
  for (int rate : rates) branches_->push_back(conv_bn_relu(in_channels, out_channels, 3, rate));
  // No batch norm on the pooled 1x1 branch, so that training with batch size 1 works.
  pooling_ = register_module(
      "pooling", torch::nn::Sequential(torch::nn::AdaptiveAvgPool2d(1),
                                       torch::nn::Conv2d(torch::nn::Conv2dOptions(in_channels, out_channels, 1)),
                                       torch::nn::ReLU()));
  const int joined = out_channels * static_cast<int>(branches_->size() + 1);
  project_ = register_module("project", conv_bn_relu(joined, out_channels, 1));
}

torch::Tensor AsppImpl::forward(torch::Tensor x) {
  std::vector<torch::Tensor> outs;
  for (const auto& branch : *branches_) outs.push_back(branch->as<torch::nn::SequentialImpl>()->forward(x));
  outs.push_back(resize_bilinear(pooling_->forward(x), x.size(2), x.size(3)));
  return project_->forward(torch::cat(outs, 1));
}

DeepLabV3Plus::DeepLabV3Plus(const ModelConfig& config) {
  std::vector<int> enc;
  int aspp_channels = kAsppChannels, low_level_channels = kLowLevelChannels, fuse_channels = kAsppChannels;
  if (config.encoder_depth == 0) {
    plain_ = register_module("encoder", PlainEncoder(config.base_width, config.output_stride));
    enc = plain_->stage_channels();
    aspp_channels = 8 * config.base_width;
    low_level_channels = 2 * config.base_width;
    fuse_channels = 4 * config.base_width;
    low_level_stage_ = 0;  // stride 2
  } else {
    resnet_ = register_module("encoder", ResNetEncoder(config.encoder_depth, config.output_stride));
    enc = resnet_->stage_channels();
  }
  aspp_ = register_module("aspp", Aspp(enc[4], aspp_channels, config.atrous_rates));
  low_level_ = register_module("low_level", conv_bn_relu(enc[low_level_stage_], low_level_channels, 1));
  // Two conv-BN-ReLU units, flattened (a Sequential cannot hold Sequentials).
  fuse_ = register_module("fuse", torch::nn::Sequential());
  for (int in : {aspp_channels + low_level_channels, fuse_channels}) {
    const torch::nn::Sequential unit = conv_bn_relu(in, fuse_channels);
    for (const auto& m : *unit) fuse_->push_back(m);
  }
  head_ = register_module("head", torch::nn::Conv2d(torch::nn::Conv2dOptions(fuse_channels, kClasses, 1)));
}

torch::Tensor DeepLabV3Plus::forward(torch::Tensor x) {
  const EncoderFeatures f = resnet_ ? resnet_->forward(x) : plain_->forward(x);
  const torch::Tensor& low = f.stages[low_level_stage_];  // stride 4 (ResNet) or 2 (plain)
  torch::Tensor y = resize_bilinear(aspp_->forward(f.stages[4]), low.size(2), low.size(3));
  y = fuse_->forward(torch::cat({y, low_level_->forward(low)}, 1));
  return resize_bilinear(head_(y), x.size(2), x.size(3));
}

}  // namespace urabench::segmentation::detail
