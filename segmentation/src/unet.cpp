// U-Net decoder; see unet.hpp.
#include "unet.hpp"

#include <array>

namespace urabench::segmentation::detail {

torch::nn::Sequential conv_bn_relu(int in, int out, int kernel, int dilation) {
  return torch::nn::Sequential(conv_no_bias(in, out, kernel, 1, dilation), torch::nn::BatchNorm2d(out),
                               torch::nn::ReLU(torch::nn::ReLUOptions(true)));
}

torch::nn::Sequential double_conv_bn_relu(int in, int out, int dilation) {
  // The parts are named so that they outlive the loops (a temporary in a range-for's initializer is
  // destroyed before the loop runs).
  torch::nn::Sequential unit;
  const torch::nn::Sequential first = conv_bn_relu(in, out, 3, dilation), second = conv_bn_relu(out, out, 3, dilation);
  for (const auto& m : *first) unit->push_back(m);
  for (const auto& m : *second) unit->push_back(m);
  return unit;
}

UNetDecoderBlockImpl::UNetDecoderBlockImpl(int in_channels, int skip_channels, int out_channels) {
  conv1_ = register_module("conv1", conv_bn_relu(in_channels + skip_channels, out_channels));
  conv2_ = register_module("conv2", conv_bn_relu(out_channels, out_channels));
}

torch::Tensor UNetDecoderBlockImpl::forward(torch::Tensor x, const torch::Tensor* skip) {
  x = torch::upsample_nearest2d(x, {x.size(2) * 2, x.size(3) * 2});
  if (skip != nullptr) x = torch::cat({x, *skip}, 1);
  return conv2_->forward(conv1_->forward(x));
}

UNet::UNet(int encoder_depth) {
  encoder_ = register_module("encoder", ResNetEncoder(encoder_depth, 32));
  const std::vector<int>& enc = encoder_->stage_channels();
  // Decoder widths of segmentation_models_pytorch's default Unet.
  constexpr std::array<int, 5> kWidths{256, 128, 64, 32, 16};
  decoder_ = register_module("decoder", torch::nn::ModuleList());
  int in = enc[4];
  for (std::size_t i = 0; i < kWidths.size(); ++i) {
    // Step i joins stage 3 - i (strides 16, 8, 4, 2); the last step has no skip.
    const int skip = i < 4 ? enc[3 - i] : 0;
    decoder_->push_back(UNetDecoderBlock(in, skip, kWidths[i]));
    in = kWidths[i];
  }
  head_ = register_module("head", torch::nn::Conv2d(torch::nn::Conv2dOptions(in, kClasses, 3).padding(1)));
}

torch::Tensor UNet::forward(torch::Tensor x) {
  const EncoderFeatures f = encoder_->forward(x);
  torch::Tensor y = f.stages[4];
  for (std::size_t i = 0; i < decoder_->size(); ++i) {
    const torch::Tensor* skip = i < 4 ? &f.stages[3 - i] : nullptr;
    y = decoder_[i]->as<UNetDecoderBlockImpl>()->forward(y, skip);
  }
  return head_(y);
}

}  // namespace urabench::segmentation::detail
