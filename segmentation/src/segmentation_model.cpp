// Model creation and model files; see segmentation_model.hpp.
#include <fmt/format.h>
#include <torch/cuda.h>
#include <torch/utils.h>

#include <map>

#include "deeplabv3plus.hpp"
#include "model_impl.hpp"
#include "plain_unet.hpp"
#include "unet.hpp"
#include "urabench/core/error.hpp"

namespace urabench::segmentation {
namespace detail {
namespace {

std::string first_line(const std::string& s) { return s.substr(0, s.find('\n')); }

}  // namespace

std::shared_ptr<SegmentationNetwork> make_network(const ModelConfig& config) {
  validate(config);
  if (config.architecture == Architecture::unet && config.encoder_depth == 0) {
    return std::make_shared<PlainUNet>(config.base_width);
  }
  if (config.architecture == Architecture::unet) return std::make_shared<UNet>(config.encoder_depth);
  return std::make_shared<DeepLabV3Plus>(config);
}

torch::Device parse_device(const std::string& name) {
  if (name == "auto") return torch::cuda::is_available() ? torch::Device(torch::kCUDA) : torch::Device(torch::kCPU);
  try {
    torch::Device d(name);
    if (d.is_cuda() && !torch::cuda::is_available()) {
      throw core::InputError(fmt::format("device '{}': this LibTorch build has no usable CUDA", name));
    }
    return d;
  } catch (const c10::Error&) {
    throw core::InputError(fmt::format("unknown device '{}' (expected auto, cpu, cuda or cuda:N)", name));
  }
}

std::shared_ptr<SegmentationModel::Impl> make_impl(const ModelConfig& config, std::uint64_t seed,
                                                   const torch::Device& device) {
  auto impl = std::make_shared<SegmentationModel::Impl>();
  impl->config = config;
  impl->device = device;
  torch::manual_seed(seed);
  impl->net = make_network(config);
  impl->net->to(device);
  return impl;
}

void read_weights(SegmentationModel::Impl& impl, torch::serialize::InputArchive& archive, const std::string& what) {
  // Module::load replaces tensors without comparing shapes, so they are checked here.
  std::map<std::string, std::vector<int64_t>> expected;
  for (const auto& p : impl.net->named_parameters()) expected[p.key()] = p.value().sizes().vec();
  for (const auto& b : impl.net->named_buffers()) expected[b.key()] = b.value().sizes().vec();
  try {
    impl.net->load(archive);
  } catch (const c10::Error& e) {
    throw core::InputError(fmt::format("{}: weights do not fit a {} / {} network: {}", what,
                                       to_string(impl.config.architecture), encoder_name(impl.config),
                                       first_line(e.what_without_backtrace())));
  }
  auto check = [&](const std::string& name, const torch::Tensor& t) {
    if (t.sizes().vec() != expected.at(name)) {
      throw core::InputError(fmt::format("{}: tensor '{}' has shape {} but a {} / {} network needs {}", what, name,
                                         fmt::join(t.sizes().vec(), "x"), to_string(impl.config.architecture),
                                         encoder_name(impl.config), fmt::join(expected.at(name), "x")));
    }
  };
  for (const auto& p : impl.net->named_parameters()) check(p.key(), p.value());
  for (const auto& b : impl.net->named_buffers()) check(b.key(), b.value());
  impl.net->to(impl.device);
}

void write_model(const SegmentationModel::Impl& impl, torch::serialize::OutputArchive& archive) {
  archive.write(kConfigKey, c10::IValue(to_json(impl.config)));
  impl.net->save(archive);
}

}  // namespace detail

namespace {

torch::serialize::InputArchive open_archive(const std::filesystem::path& file, const torch::Device& device) {
  if (!std::filesystem::is_regular_file(file)) throw core::InputError(fmt::format("{}: no such model file", file.string()));
  torch::serialize::InputArchive archive;
  try {
    archive.load_from(file.string(), device);
  } catch (const c10::Error&) {
    throw core::InputError(fmt::format("{}: not a LibTorch model archive", file.string()));
  }
  return archive;
}

}  // namespace

SegmentationModel SegmentationModel::create(const ModelConfig& config, std::uint64_t seed, const std::string& device) {
  return SegmentationModel(detail::make_impl(config, seed, detail::parse_device(device)));
}

SegmentationModel SegmentationModel::load(const std::filesystem::path& file, const std::string& device) {
  const torch::Device dev = detail::parse_device(device);
  auto archive = open_archive(file, dev);
  c10::IValue stored;
  if (!archive.try_read(detail::kConfigKey, stored) || !stored.isString()) {
    throw core::InputError(fmt::format("{}: not a urabench segmentation model (no model config inside)", file.string()));
  }
  const ModelConfig config = model_config_from_json(stored.toStringRef(), file.string());
  auto impl = detail::make_impl(config, 0, dev);
  detail::read_weights(*impl, archive, file.string());
  return SegmentationModel(std::move(impl));
}

SegmentationModel SegmentationModel::load(const std::filesystem::path& file, const ModelConfig& expected,
                                          const std::string& device) {
  SegmentationModel m = load(file, device);
  if (!(m.config() == expected)) {
    throw core::InputError(fmt::format("{}: holds {} but {} was expected", file.string(), to_json(m.config()),
                                       to_json(expected)));
  }
  return m;
}

SegmentationModel SegmentationModel::load_weights(const std::filesystem::path& file, const ModelConfig& config,
                                                  const std::string& device) {
  const torch::Device dev = detail::parse_device(device);
  auto archive = open_archive(file, dev);
  auto impl = detail::make_impl(config, 0, dev);
  detail::read_weights(*impl, archive, file.string());
  return SegmentationModel(std::move(impl));
}

void SegmentationModel::save(const std::filesystem::path& file) const {
  if (file.has_parent_path()) std::filesystem::create_directories(file.parent_path());
  torch::serialize::OutputArchive archive;
  detail::write_model(*impl_, archive);
  // Write then rename: an interrupted save never leaves a truncated model behind.
  const std::string tmp = file.string() + ".tmp";
  archive.save_to(tmp);
  std::filesystem::rename(tmp, file);
}

const ModelConfig& SegmentationModel::config() const { return impl_->config; }

std::int64_t SegmentationModel::parameter_count() const {
  std::int64_t n = 0;
  for (const auto& p : impl_->net->parameters()) n += p.numel();
  return n;
}

std::string SegmentationModel::device() const { return impl_->device.str(); }

}  // namespace urabench::segmentation
