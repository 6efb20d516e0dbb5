// ResNet encoder; see resnet_encoder.hpp. Block counts are those of the ResNet paper, Table 1.
#include "resnet_encoder.hpp"

#include <array>

#include "urabench/core/error.hpp"

namespace urabench::segmentation::detail {

torch::nn::Conv2d conv_no_bias(int in, int out, int kernel, int stride, int dilation) {
  return torch::nn::Conv2d(torch::nn::Conv2dOptions(in, out, kernel)
                               .stride(stride)
                               .padding(dilation * (kernel / 2))
                               .dilation(dilation)
                               .bias(false));
}

ResidualBlockImpl::ResidualBlockImpl(bool bottleneck, int in_channels, int width, int stride, int dilation)
    : bottleneck_(bottleneck) {
  const int expansion = bottleneck ? 4 : 1;
  const int out_channels = width * expansion;
  if (bottleneck) {
    // torchvision's ResNet v1.5: the stride sits on the 3x3 conv.
    conv1_ = register_module("conv1", conv_no_bias(in_channels, width, 1));
    bn1_ = register_module("bn1", torch::nn::BatchNorm2d(width));
    conv2_ = register_module("conv2", conv_no_bias(width, width, 3, stride, dilation));
    bn2_ = register_module("bn2", torch::nn::BatchNorm2d(width));
    conv3_ = register_module("conv3", conv_no_bias(width, out_channels, 1));
    bn3_ = register_module("bn3", torch::nn::BatchNorm2d(out_channels));
  } else {
    conv1_ = register_module("conv1", conv_no_bias(in_channels, width, 3, stride, dilation));
    bn1_ = register_module("bn1", torch::nn::BatchNorm2d(width));
    conv2_ = register_module("conv2", conv_no_bias(width, width, 3, 1, dilation));
    bn2_ = register_module("bn2", torch::nn::BatchNorm2d(width));
  }
  if (stride != 1 || in_channels != out_channels) {
    downsample_ = register_module(
        "downsample", torch::nn::Sequential(conv_no_bias(in_channels, out_channels, 1, stride),
                                            torch::nn::BatchNorm2d(out_channels)));
  }
}

torch::Tensor ResidualBlockImpl::forward(torch::Tensor x) {
  torch::Tensor identity = downsample_ ? downsample_->forward(x) : x;
  torch::Tensor y = torch::relu(bn1_(conv1_(x)));
  y = bn2_(conv2_(y));
  if (bottleneck_) y = bn3_(conv3_(torch::relu(y)));
  return torch::relu(y + identity);
}

ResNetEncoderImpl::ResNetEncoderImpl(int depth, int output_stride) {
  std::array<int, 4> blocks{};
  if (depth == 18) {
    blocks = {2, 2, 2, 2};
  } else if (depth == 34 || depth == 50) {
    blocks = {3, 4, 6, 3};
  } else {
    throw core::InputError("ResNet depth must be 18, 34 or 50, got " + std::to_string(depth));
  }
  if (output_stride != 8 && output_stride != 16 && output_stride != 32) {
    throw core::InputError("encoder output stride must be 8, 16 or 32, got " + std::to_string(output_stride));
  }
  bottleneck_ = depth == 50;
  const int expansion = bottleneck_ ? 4 : 1;
  conv1_ = register_module("conv1", conv_no_bias(3, 64, 7, 2));
  bn1_ = register_module("bn1", torch::nn::BatchNorm2d(64));
  layer1_ = register_module("layer1", make_layer(blocks[0], 64, 1, false));
  layer2_ = register_module("layer2", make_layer(blocks[1], 128, 2, false));
  layer3_ = register_module("layer3", make_layer(blocks[2], 256, 2, output_stride == 8));
  layer4_ = register_module("layer4", make_layer(blocks[3], 512, 2, output_stride <= 16));
  channels_ = {64, 64 * expansion, 128 * expansion, 256 * expansion, 512 * expansion};
}

torch::nn::Sequential ResNetEncoderImpl::make_layer(int blocks, int width, int stride, bool dilate) {
  // As torchvision's replace_stride_with_dilation: the first block keeps the previous dilation.
  const int previous_dilation = dilation_;
  if (dilate) {
    dilation_ *= stride;
    stride = 1;
  }
  torch::nn::Sequential layer;
  layer->push_back(ResidualBlock(bottleneck_, in_channels_, width, stride, previous_dilation));
  in_channels_ = width * (bottleneck_ ? 4 : 1);
  for (int i = 1; i < blocks; ++i) layer->push_back(ResidualBlock(bottleneck_, in_channels_, width, 1, dilation_));
  return layer;
}

EncoderFeatures ResNetEncoderImpl::forward(torch::Tensor x) {
  EncoderFeatures f;
  x = torch::relu(bn1_(conv1_(x)));
  f.stages.push_back(x);
  x = torch::max_pool2d(x, 3, 2, 1);
  for (auto* layer : {&layer1_, &layer2_, &layer3_, &layer4_}) {
    x = (*layer)->forward(x);
    f.stages.push_back(x);
  }
  return f;
}

}  // namespace urabench::segmentation::detail
