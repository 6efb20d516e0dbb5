// Training profiles; see training.hpp. `paper` follows PAPER-FACTS.md section 2.
#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "urabench/core/error.hpp"
#include "urabench/segmentation/training.hpp"

namespace urabench::segmentation {

TrainConfig training_profile(std::string_view profile, Architecture architecture, int encoder_depth) {
  TrainConfig c;
  c.profile = std::string(profile);
  c.model.architecture = architecture;
  c.model.encoder_depth = encoder_depth;
  if (profile == "paper") {
    // 1536 px, 15 epochs, batch 16, Adam; the paper's ResNet-50 is ImageNet-pretrained.
    c.model.image_size = 1536;
    c.model.input_size = 1536;
    c.epochs = 15;
    c.batch_size = 16;
    c.learning_rate = 1e-4;
  } else if (profile == "cpu") {
    // 2 CPU cores: images at 768 px (roads stay ~6 px wide), 256 px windows, several per image.
    c.model.image_size = 768;
    c.model.input_size = 256;
    c.epochs = 10;
    c.batch_size = 8;
    c.learning_rate = 1e-3;
    c.samples_per_image = 4;
  } else if (profile == "smoke") {
    c.model.image_size = 0;
    c.model.input_size = 64;
    c.epochs = 2;
    c.batch_size = 2;
    c.learning_rate = 1e-3;
  } else {
    throw core::InputError(fmt::format("unknown training profile '{}' (expected paper, cpu or smoke)", profile));
  }
  return c;
}

std::string to_json(const TrainConfig& c) {
  const AugmentationConfig& a = c.augmentation;
  nlohmann::json j{{"profile", c.profile},
                   {"model", nlohmann::json::parse(to_json(c.model))},
                   {"epochs", c.epochs},
                   {"batch_size", c.batch_size},
                   {"learning_rate", c.learning_rate},
                   {"samples_per_image", c.samples_per_image},
                   {"augmentation",
                    {{"crop", a.crop},
                     {"horizontal_flip", a.horizontal_flip},
                     {"vertical_flip", a.vertical_flip},
                     {"rotation", a.rotation},
                     {"crop_min_scale", a.crop_min_scale}}},
                   {"seed", c.seed},
                   {"loss", "dice (traversable class, no-data excluded)"},
                   {"optimizer", "adam"},
                   {"encoder_weights", c.encoder_weights}};
  return j.dump(2);
}

}  // namespace urabench::segmentation
