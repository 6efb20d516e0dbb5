// ModelConfig parsing, validation and JSON form; see model_config.hpp.
#include "urabench/segmentation/model_config.hpp"

#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "urabench/core/error.hpp"

namespace urabench::segmentation {

std::string_view to_string(Architecture a) {
  return a == Architecture::unet ? "unet" : "deeplabv3plus";
}

Architecture parse_architecture(std::string_view name) {
  if (name == "unet") return Architecture::unet;
  if (name == "deeplabv3plus" || name == "deeplab") return Architecture::deeplabv3plus;
  throw core::InputError(fmt::format("unknown architecture '{}' (expected unet or deeplabv3plus)", name));
}

int parse_encoder(std::string_view name) {
  if (name == "resnet18") return 18;
  if (name == "resnet34") return 34;
  if (name == "resnet50") return 50;
  if (name == "plain") return 0;
  throw core::InputError(fmt::format("unknown encoder '{}' (expected resnet18, resnet34, resnet50 or plain)", name));
}

std::string encoder_name(const ModelConfig& c) {
  return c.encoder_depth == 0 ? std::string("plain") : fmt::format("resnet{}", c.encoder_depth);
}

void validate(const ModelConfig& c) {
  if (c.encoder_depth != 0 && c.encoder_depth != 18 && c.encoder_depth != 34 && c.encoder_depth != 50) {
    throw core::InputError(fmt::format("encoder depth must be 18, 34 or 50 (or 0, plain), got {}", c.encoder_depth));
  }
  if (c.base_width < 4 || c.base_width > 256) {
    throw core::InputError(fmt::format("base width must be in 4..256, got {}", c.base_width));
  }
  if (c.input_size < 32 || c.input_size % 32 != 0) {
    throw core::InputError(fmt::format("input size must be a positive multiple of 32, got {}", c.input_size));
  }
  if (c.image_size < 0) throw core::InputError(fmt::format("image size must be >= 0, got {}", c.image_size));
  if (c.output_stride != 8 && c.output_stride != 16) {
    throw core::InputError(fmt::format("output stride must be 8 or 16, got {}", c.output_stride));
  }
  if (c.architecture == Architecture::deeplabv3plus && c.atrous_rates.empty()) {
    throw core::InputError("DeepLabV3+ needs at least one atrous rate");
  }
  for (int r : c.atrous_rates) {
    if (r < 1) throw core::InputError(fmt::format("atrous rates must be >= 1, got {}", r));
  }
}

std::string to_json(const ModelConfig& c) {
  nlohmann::json j{{"architecture", to_string(c.architecture)}, {"encoder", encoder_name(c)},
                   {"input_size", c.input_size},      {"image_size", c.image_size},
                   {"output_stride", c.output_stride}, {"atrous_rates", c.atrous_rates}};
  if (c.encoder_depth == 0) j["base_width"] = c.base_width;  // older files never hold a plain encoder
  return j.dump();
}

ModelConfig model_config_from_json(const std::string& text, const std::string& what) {
  ModelConfig c;
  try {
    const nlohmann::json j = nlohmann::json::parse(text);
    c.architecture = parse_architecture(j.at("architecture").get<std::string>());
    c.encoder_depth = parse_encoder(j.at("encoder").get<std::string>());
    c.input_size = j.at("input_size").get<int>();
    c.image_size = j.at("image_size").get<int>();
    c.output_stride = j.at("output_stride").get<int>();
    c.atrous_rates = j.at("atrous_rates").get<std::vector<int>>();
    if (j.contains("base_width")) c.base_width = j.at("base_width").get<int>();
  } catch (const nlohmann::json::exception& e) {
    throw core::InputError(fmt::format("{}: bad model config: {}", what, e.what()));
  } catch (const core::InputError& e) {
    throw core::InputError(fmt::format("{}: {}", what, e.what()));
  }
  validate(c);
  return c;
}

}  // namespace urabench::segmentation
