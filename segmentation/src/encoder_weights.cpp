// Import of torchvision ResNet weights from a TorchScript file (docs/segmentation.md has the script).
// The only translation unit that needs the TorchScript loader.
#include <fmt/format.h>
#include <torch/script.h>

#include <map>

#include "model_impl.hpp"
#include "urabench/core/error.hpp"

namespace urabench::segmentation {

void SegmentationModel::import_encoder_weights(const std::filesystem::path& file) {
  if (!std::filesystem::is_regular_file(file)) {
    throw core::InputError(fmt::format("{}: no such encoder weights file", file.string()));
  }
  if (impl_->config.encoder_depth == 0) {
    throw core::InputError(fmt::format("{}: a plain U-Net has no ResNet encoder to import weights into", file.string()));
  }
  torch::jit::Module source;
  try {
    source = torch::jit::load(file.string(), impl_->device);
  } catch (const c10::Error&) {
    throw core::InputError(fmt::format("{}: not a TorchScript file (see docs/segmentation.md)", file.string()));
  }
  std::map<std::string, torch::Tensor> tensors;
  for (const auto& p : source.named_parameters(true)) tensors[p.name] = p.value;
  for (const auto& b : source.named_buffers(true)) tensors[b.name] = b.value;

  const std::string prefix = "encoder.";
  auto copy = [&](const std::string& name, torch::Tensor& target) {
    if (name.rfind(prefix, 0) != 0) return;
    const std::string key = name.substr(prefix.size());
    const auto it = tensors.find(key);
    if (it == tensors.end()) {
      throw core::InputError(fmt::format("{}: has no tensor '{}' (is it a torchvision resnet{}?)", file.string(), key,
                                         impl_->config.encoder_depth));
    }
    if (it->second.sizes() != target.sizes()) {
      throw core::InputError(fmt::format("{}: tensor '{}' has shape {} but resnet{} needs {}", file.string(), key,
                                         fmt::join(it->second.sizes().vec(), "x"), impl_->config.encoder_depth,
                                         fmt::join(target.sizes().vec(), "x")));
    }
    torch::NoGradGuard no_grad;
    target.copy_(it->second.to(target.device(), target.dtype()));
  };
  for (auto& p : impl_->net->named_parameters()) copy(p.key(), p.value());
  for (auto& b : impl_->net->named_buffers()) copy(b.key(), b.value());
}

}  // namespace urabench::segmentation
