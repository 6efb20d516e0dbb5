#pragma once
// A plain (non-residual) convolutional encoder for DeepLabV3+, the counterpart of the plain U-Net's
// encoder: levels of two 3x3 conv-BN-ReLU units, widths w, 2w, 4w, 8w (16-32-64-128 by default) with
// 2x2 max pooling between them, then two more levels of 8w that are dilated (rates 2 and 4) rather
// than pooled, so the output stride stays 8 (or one more pooling for 16) and thin roads keep a
// feature of their own. It exists because a ResNet-18 learnt from random weights on the 39 MRD road
// tiles stalls near 34 % test IoU (docs/segmentation.md, "DeepLabV3+ on a plain encoder").
#include <torch/nn.h>

#include <vector>

#include "resnet_encoder.hpp"

namespace urabench::segmentation::detail {

class PlainEncoderImpl : public torch::nn::Module {
 public:
  // base_width w >= 4; output_stride 8 or 16.
  PlainEncoderImpl(int base_width, int output_stride);
  // stages: stride 2 (2w channels), 4 (4w), 8 (8w), then two dilated levels of 8w at the output
  // stride: the same five entries, fine to coarse, as the ResNet encoder gives.
  EncoderFeatures forward(torch::Tensor x);
  const std::vector<int>& stage_channels() const { return channels_; }

 private:
  int output_stride_;
  std::vector<int> channels_;
  torch::nn::ModuleList levels_{nullptr};
};
TORCH_MODULE(PlainEncoder);

}  // namespace urabench::segmentation::detail
