#pragma once
// What defines one segmentation network of the URA* paper (Section III-A): a ResNet encoder, a
// U-Net or DeepLabV3+ decoder, a two-class softmax head, and the image geometry it was trained at.
// Stored inside every model file, so a file always says what it holds.
#include <string>
#include <string_view>
#include <vector>

namespace urabench::segmentation {

enum class Architecture { unet, deeplabv3plus };

std::string_view to_string(Architecture a);
// "unet" or "deeplabv3plus" (also "deeplab"); anything else is an InputError.
Architecture parse_architecture(std::string_view name);
// "resnet18" / "resnet34" / "resnet50" -> 18 / 34 / 50, "plain" -> 0 (no ResNet: the classic
// U-Net encoder, or its DeepLabV3+ counterpart in plain_encoder.hpp); anything else is an InputError.
int parse_encoder(std::string_view name);

struct ModelConfig {
  Architecture architecture = Architecture::unet;
  int encoder_depth = 50;  // ResNet-18, -34 or -50 (the paper's); 0 = the plain encoder
  // Plain encoder only: the width of its first level (then x2 per level).
  int base_width = 16;
  // Side of the square network input in pixels; larger images are tiled (multiple of 32).
  int input_size = 256;
  // Every image is first resized so that its longer side is image_size (the paper: 1536), and the
  // prediction is resized back; 0 keeps the native resolution.
  int image_size = 0;
  // DeepLabV3+ only: encoder output stride (8 or 16) and ASPP atrous rates (the DeepLabV3+ paper's
  // 6/12/18 for stride 16; doubled for stride 8).
  int output_stride = 16;
  std::vector<int> atrous_rates{6, 12, 18};

  friend bool operator==(const ModelConfig&, const ModelConfig&) = default;
};

// "resnet50", "plain", ...: the encoder as --encoder spells it.
std::string encoder_name(const ModelConfig& config);
// Throws InputError naming the first bad field.
void validate(const ModelConfig& config);
std::string to_json(const ModelConfig& config);
// Parses and validates; `what` names the source in error messages.
ModelConfig model_config_from_json(const std::string& json, const std::string& what);

}  // namespace urabench::segmentation
