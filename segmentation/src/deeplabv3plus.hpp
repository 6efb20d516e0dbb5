#pragma once
// DeepLabV3+ (Chen et al., "Encoder-Decoder with Atrous Separable Convolution", ECCV 2018) on a
// dilated ResNet encoder, the URA* paper's second segmentation head (Section III-A): ASPP on the
// last encoder stage, upsampled x4 and joined with 48 projected channels of the stride-4 features.
// On the plain encoder (plain_encoder.hpp) the widths scale with its base width w (ASPP 8w, decoder
// 4w) and the decoder joins the stride-2 features (2w channels): a road is 3-5 px wide at the
// planning scale, narrower than one stride-4 cell.
#include <vector>

#include "network.hpp"
#include "plain_encoder.hpp"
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
  // config.encoder_depth 18/34/50: a ResNet; 0: the plain encoder of width config.base_width.
  explicit DeepLabV3Plus(const ModelConfig& config);
  torch::Tensor forward(torch::Tensor x) override;

 private:
  // One of the two is set; both register as "encoder".
  ResNetEncoder resnet_{nullptr};
  PlainEncoder plain_{nullptr};
  std::size_t low_level_stage_ = 1;
  Aspp aspp_{nullptr};
  torch::nn::Sequential low_level_{nullptr}, fuse_{nullptr};
  torch::nn::Conv2d head_{nullptr};
};

}  // namespace urabench::segmentation::detail
