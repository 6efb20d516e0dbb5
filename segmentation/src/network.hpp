#pragma once
// The common shape of the two segmentation networks of the URA* paper (Section III-A): an RGB batch
// (N, 3, H, W) in, two-class logits (N, 2, H, W) out; channel 1 is "traversable".
#include <torch/nn.h>

#include <memory>

#include "urabench/segmentation/model_config.hpp"

namespace urabench::segmentation::detail {

inline constexpr int kClasses = 2;
inline constexpr int kTraversableClass = 1;

class SegmentationNetwork : public torch::nn::Module {
 public:
  virtual torch::Tensor forward(torch::Tensor x) = 0;
};

// conv3x3 -> BN -> ReLU, the unit both decoders are built from.
torch::nn::Sequential conv_bn_relu(int in, int out, int kernel = 3, int dilation = 1);

// Two 3x3 conv-BN-ReLU units in one flat Sequential (a Sequential cannot hold Sequentials): a level
// of the classic U-Net, and of the plain encoder.
torch::nn::Sequential double_conv_bn_relu(int in, int out, int dilation = 1);

// Builds the network `config` describes, with random weights drawn from torch's current generator.
std::shared_ptr<SegmentationNetwork> make_network(const ModelConfig& config);

}  // namespace urabench::segmentation::detail
