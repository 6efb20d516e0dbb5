// Plain U-Net; see plain_unet.hpp.
#include "plain_unet.hpp"

namespace urabench::segmentation::detail {
namespace {

constexpr int kLevels = 4;  // strides 1, 2, 4, 8

}  // namespace

PlainUNet::PlainUNet(int base_width) {
  down_ = register_module("down", torch::nn::ModuleList());
  up_ = register_module("up", torch::nn::ModuleList());
  int in = 3;
  for (int level = 0; level < kLevels; ++level) {
    const int width = base_width << level;
    down_->push_back(double_conv_bn_relu(in, width));
    in = width;
  }
  for (int level = kLevels - 2; level >= 0; --level) {
    const int width = base_width << level;
    up_->push_back(double_conv_bn_relu(in + width, width));
    in = width;
  }
  head_ = register_module("head", torch::nn::Conv2d(torch::nn::Conv2dOptions(in, kClasses, 1)));
}

torch::Tensor PlainUNet::forward(torch::Tensor x) {
  std::vector<torch::Tensor> skips;
  for (int level = 0; level < kLevels; ++level) {
    if (level > 0) x = torch::max_pool2d(x, 2);
    x = down_[static_cast<std::size_t>(level)]->as<torch::nn::SequentialImpl>()->forward(x);
    skips.push_back(x);
  }
  for (std::size_t i = 0; i < up_->size(); ++i) {
    const torch::Tensor& skip = skips[skips.size() - 2 - i];
    x = torch::nn::functional::interpolate(
        x, torch::nn::functional::InterpolateFuncOptions()
               .size(std::vector<int64_t>{skip.size(2), skip.size(3)})
               .mode(torch::kBilinear)
               .align_corners(false));
    x = up_[i]->as<torch::nn::SequentialImpl>()->forward(torch::cat({x, skip}, 1));
  }
  return head_(x);
}

}  // namespace urabench::segmentation::detail
