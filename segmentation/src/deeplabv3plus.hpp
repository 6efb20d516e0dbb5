#pragma once
// DeepLabV3+ (Chen et al., "Encoder-Decoder with Atrous Separable Convolution", ECCV 2018) on a
// dilated ResNet encoder, the URA* paper's second segmentation head (Section III-A): ASPP on the
// last encoder stage, upsampled x4 and joined with 48 projected channels of the stride-4 features.
#include <vector>

#include "network.hpp"
#include "resnet_encoder.hpp"

namespace urabench::segmentation::detail {

// Atrous spatial pyramid pooling: a 1x1 branch, one 3x3 branch per atrous rate, image pooling.
class AsppImpl : public torch::nn::Module {
 public:
  AsppImpl(int in_channels, int out_channels, const std::vector<int>& rates);
  torch::Tensor forward(torch::Tensor x);

 private:
  torch::nn::ModuleList branches_{nullptr};
  torch::nn::Sequential pooling_{nullptr}, project_{nullptr};
};
TORCH_MODULE(Aspp);

class DeepLabV3Plus : public SegmentationNetwork {
 public:
  DeepLabV3Plus(int encoder_depth, int output_stride, const std::vector<int>& atrous_rates);
  torch::Tensor forward(torch::Tensor x) override;

 private:
  ResNetEncoder encoder_{nullptr};
  Aspp aspp_{nullptr};
  torch::nn::Sequential low_level_{nullptr}, fuse_{nullptr};
  torch::nn::Conv2d head_{nullptr};
};

}  // namespace urabench::segmentation::detail
