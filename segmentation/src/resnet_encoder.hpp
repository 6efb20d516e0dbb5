#pragma once
// ResNet-18/34/50 encoder (He et al., "Deep Residual Learning for Image Recognition", CVPR 2016),
// the backbone of both segmentation heads in the URA* paper (Section III-A, ResNet-50 there).
// Module and parameter names follow torchvision's resnet (conv1, bn1, layer1.0.conv1, ...,
// downsample.0/1) so that a torchvision state dict maps onto it name by name.
#include <torch/nn.h>

#include <vector>

namespace urabench::segmentation::detail {

// One residual block: basic (two 3x3 convs, ResNet-18/34) or bottleneck (1x1-3x3-1x1, ResNet-50).
class ResidualBlockImpl : public torch::nn::Module {
 public:
  ResidualBlockImpl(bool bottleneck, int in_channels, int width, int stride, int dilation);
  torch::Tensor forward(torch::Tensor x);

 private:
  bool bottleneck_;
  torch::nn::Conv2d conv1_{nullptr}, conv2_{nullptr}, conv3_{nullptr};
  torch::nn::BatchNorm2d bn1_{nullptr}, bn2_{nullptr}, bn3_{nullptr};
  torch::nn::Sequential downsample_{nullptr};
};
TORCH_MODULE(ResidualBlock);

// The features a decoder needs, from fine to coarse: the stem (stride 2), layer1 (4), layer2 (8),
// layer3 (16) and layer4 (32, or 16/8 when those layers are dilated instead of strided).
struct EncoderFeatures {
  std::vector<torch::Tensor> stages;
};

class ResNetEncoderImpl : public torch::nn::Module {
 public:
  // depth: 18, 34 or 50. output_stride 32 (plain), 16 (layer4 dilated) or 8 (layers 3 and 4).
  ResNetEncoderImpl(int depth, int output_stride);
  EncoderFeatures forward(torch::Tensor x);
  // Channels of each entry of EncoderFeatures::stages.
  const std::vector<int>& stage_channels() const { return channels_; }

 private:
  torch::nn::Sequential make_layer(int blocks, int width, int stride, bool dilate);

  bool bottleneck_;
  int in_channels_ = 64;
  int dilation_ = 1;
  std::vector<int> channels_;
  torch::nn::Conv2d conv1_{nullptr};
  torch::nn::BatchNorm2d bn1_{nullptr};
  torch::nn::Sequential layer1_{nullptr}, layer2_{nullptr}, layer3_{nullptr}, layer4_{nullptr};
};
TORCH_MODULE(ResNetEncoder);

// conv(k x k) without bias, the building block of ResNets and of both decoders.
torch::nn::Conv2d conv_no_bias(int in, int out, int kernel, int stride = 1, int dilation = 1);

}  // namespace urabench::segmentation::detail
