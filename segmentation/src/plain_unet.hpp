#pragma once
// The classic U-Net of Ronneberger et al. (MICCAI 2015) without a ResNet encoder: four levels of two
// 3x3 conv-BN-ReLU units (widths w, 2w, 4w, 8w; 16-32-64-128 by default), 2x2 max pooling between
// them, and a mirrored decoder that upsamples x2 bilinearly and joins the encoder level of the same
// stride. It has about 0.5 M weights where a ResNet-50 U-Net has 32 M: the encoder that a CPU can
// train from random weights in minutes (docs/segmentation.md, "A CPU recipe").
#include "network.hpp"

namespace urabench::segmentation::detail {

class PlainUNet : public SegmentationNetwork {
 public:
  explicit PlainUNet(int base_width);
  torch::Tensor forward(torch::Tensor x) override;

 private:
  torch::nn::ModuleList down_{nullptr}, up_{nullptr};
  torch::nn::Conv2d head_{nullptr};
};

}  // namespace urabench::segmentation::detail
