// Plain DeepLabV3+ encoder; see plain_encoder.hpp.
#include "plain_encoder.hpp"

#include <string>

#include "network.hpp"
#include "urabench/core/error.hpp"

namespace urabench::segmentation::detail {

PlainEncoderImpl::PlainEncoderImpl(int base_width, int output_stride) : output_stride_(output_stride) {
  if (output_stride != 8 && output_stride != 16) {
    throw core::InputError("plain encoder output stride must be 8 or 16, got " + std::to_string(output_stride));
  }
  const int w = base_width;
  levels_ = register_module("levels", torch::nn::ModuleList());
  levels_->push_back(double_conv_bn_relu(3, w));           // stride 1: edges at full resolution
  levels_->push_back(double_conv_bn_relu(w, 2 * w));       // stride 2
  levels_->push_back(double_conv_bn_relu(2 * w, 4 * w));   // stride 4
  levels_->push_back(double_conv_bn_relu(4 * w, 8 * w));   // stride 8
  // At output stride 16 the fifth level is pooled once more, so its dilation halves.
  levels_->push_back(double_conv_bn_relu(8 * w, 8 * w, output_stride == 8 ? 2 : 1));
  levels_->push_back(double_conv_bn_relu(8 * w, 8 * w, output_stride == 8 ? 4 : 2));
  channels_ = {2 * w, 4 * w, 8 * w, 8 * w, 8 * w};
}

EncoderFeatures PlainEncoderImpl::forward(torch::Tensor x) {
  EncoderFeatures f;
  for (std::size_t level = 0; level < levels_->size(); ++level) {
    const bool pool = (level >= 1 && level <= 3) || (level == 4 && output_stride_ == 16);
    if (pool) x = torch::max_pool2d(x, 2);
    x = levels_[level]->as<torch::nn::SequentialImpl>()->forward(x);
    if (level >= 1) f.stages.push_back(x);
  }
  return f;
}

}  // namespace urabench::segmentation::detail
