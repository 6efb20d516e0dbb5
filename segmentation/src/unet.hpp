#pragma once
// U-Net (Ronneberger et al., MICCAI 2015) on a ResNet encoder, as the URA* paper's first
// segmentation head (Section III-A). The decoder upsamples x2 five times, concatenating the encoder
// stage of the same stride at each step (the layout of segmentation_models_pytorch's Unet).
#include "network.hpp"
#include "resnet_encoder.hpp"

namespace urabench::segmentation::detail {

class UNetDecoderBlockImpl : public torch::nn::Module {
 public:
  UNetDecoderBlockImpl(int in_channels, int skip_channels, int out_channels);
  torch::Tensor forward(torch::Tensor x, const torch::Tensor* skip);

 private:
  torch::nn::Sequential conv1_{nullptr}, conv2_{nullptr};
};
TORCH_MODULE(UNetDecoderBlock);

class UNet : public SegmentationNetwork {
 public:
  explicit UNet(int encoder_depth);
  torch::Tensor forward(torch::Tensor x) override;

 private:
  ResNetEncoder encoder_{nullptr};
  torch::nn::ModuleList decoder_{nullptr};
  torch::nn::Conv2d head_{nullptr};
};

}  // namespace urabench::segmentation::detail
