#pragma once
// Training of one segmentation network as in the URA* paper (Section III-A): Dice loss on the
// traversable class, Adam, augmentation, seeded; per-epoch loss and validation scores; resumable
// checkpoints. The profiles: `paper` (the paper's settings, for a GPU), `cpu` (a useful model on a
// small CPU in well under an hour), `smoke` (seconds, for tests).
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include <opencv2/core.hpp>

#include "urabench/segmentation/augmentation.hpp"
#include "urabench/segmentation/model_config.hpp"

namespace urabench::segmentation {

// The training loss over the pixels that have imagery. `dice`: the paper's soft Dice loss on the
// traversable class. `bce_dice`: binary cross-entropy, the traversable pixels weighted by
// `positive_weight`, plus the soft Dice loss (docs/segmentation.md says what each bought).
enum class Loss { dice, bce_dice };
// The learning rate per optimizer step: constant, or a cosine from learning_rate down to 0 over all
// the steps of `epochs` epochs (Loshchilov & Hutter 2017, without restarts).
enum class Schedule { constant, cosine };

// InputError for other names.
Loss parse_loss(std::string_view name);
Schedule parse_schedule(std::string_view name);
std::string_view to_string(Loss loss);
std::string_view to_string(Schedule schedule);

struct TrainConfig {
  std::string profile;
  ModelConfig model;
  int epochs = 15;
  int batch_size = 16;
  double learning_rate = 1e-4;
  Loss loss = Loss::dice;
  double positive_weight = 1;  // bce_dice only
  Schedule schedule = Schedule::constant;
  int samples_per_image = 1;  // augmented examples drawn from each training image per epoch
  int checkpoint_every = 1;   // epochs between checkpoints; the last epoch is always saved
  AugmentationConfig augmentation;
  std::uint64_t seed = 1;
  std::string device = "auto";
  int threads = 0;              // LibTorch intra-op threads; 0 keeps LibTorch's default
  std::string encoder_weights;  // TorchScript torchvision ResNet, optional
};

// InputError for an unknown profile name.
TrainConfig training_profile(std::string_view profile, Architecture architecture, int encoder_depth);
std::string to_json(const TrainConfig& config);

// A labelled image as loaded: 8-bit RGB and a 0/1 CV_8U label of the same size.
struct LabelledImage {
  std::string name;
  cv::Mat rgb, label;
};

struct EpochRecord {
  int epoch = 0;  // 1-based
  double loss = 0;  // mean training loss over the epoch's batches
  double learning_rate = 0;  // at the epoch's last step
  double val_dice_loss = 0, val_iou = 0;  // NaN without validation images
  double seconds = 0;
};

struct TrainingReport {
  std::vector<EpochRecord> epochs;  // every epoch, including those of a resumed run
  std::filesystem::path model_file;
};

// Trains into out_dir: model.pt (final weights, what `predict` loads), checkpoint.pt (weights,
// optimizer and epoch after every epoch), config.json, data.txt (training and validation names) and
// metrics.csv. With resume, continues from checkpoint.pt; InputError if config.json differs.
TrainingReport train_model(const TrainConfig& config, const std::vector<LabelledImage>& train,
                           const std::vector<LabelledImage>& validation, const std::filesystem::path& out_dir,
                           bool resume = false, const std::function<void(const EpochRecord&)>& progress = {});

}  // namespace urabench::segmentation
