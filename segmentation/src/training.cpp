// Training loop; see training.hpp. Dice loss over the traversable class of the whole batch (URA*
// paper, Section III-A; Milletari et al. 2016), optionally with a weighted cross-entropy beside it,
// with no-data pixels masked out.
#include <fmt/format.h>
#include <torch/optim.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <limits>
#include <numbers>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "model_impl.hpp"
#include "urabench/core/error.hpp"
#include "urabench/segmentation/label_resize.hpp"
#include "urabench/segmentation/metrics.hpp"
#include "urabench/segmentation/rgb_image.hpp"
#include "urabench/segmentation/training.hpp"

namespace urabench::segmentation {
namespace {

namespace fs = std::filesystem;
constexpr const char* kEpochKey = "urabench_epoch";

cv::Mat valid_mat(const cv::Mat& rgb) {
  const core::BinaryGrid v = valid_pixels(rgb);
  return cv::Mat(rgb.rows, rgb.cols, CV_8U, const_cast<std::uint8_t*>(v.data())).clone();
}

// Resizes to the model's working scale and derives the no-data mask.
TrainingSample prepare(const LabelledImage& image, const ModelConfig& model) {
  require_rgb(image.rgb, image.name);
  if (image.label.size() != image.rgb.size() || image.label.type() != CV_8U) {
    throw core::InputError(fmt::format("{}: label must be 8-bit single channel and the image's size", image.name));
  }
  TrainingSample s{image.rgb, image.label.clone(), {}};  // the label is rewritten in place below
  const int longer = std::max(s.rgb.cols, s.rgb.rows);
  if (model.image_size > 0 && longer != model.image_size) {
    const double f = static_cast<double>(model.image_size) / longer;
    const cv::Size size(static_cast<int>(std::lround(s.rgb.cols * f)), static_cast<int>(std::lround(s.rgb.rows * f)));
    cv::resize(s.rgb, s.rgb, size, 0, 0, f < 1 ? cv::INTER_AREA : cv::INTER_LINEAR);
    s.label = resize_label(s.label, size);
  }
  s.label = s.label != 0;
  s.label /= 255;
  s.valid = valid_mat(s.rgb);
  return s;
}

torch::Tensor to_batch(const std::vector<cv::Mat>& masks, const torch::Device& device) {
  std::vector<torch::Tensor> items;
  for (const cv::Mat& m : masks) {
    const cv::Mat c = m.isContinuous() ? m : m.clone();
    items.push_back(torch::from_blob(c.data, {c.rows, c.cols}, torch::kUInt8).to(torch::kFloat32));
  }
  return torch::stack(items).to(device);
}

torch::Tensor dice_loss(const torch::Tensor& p, const torch::Tensor& target, const torch::Tensor& valid) {
  const torch::Tensor pv = p * valid, tv = target * valid;
  return 1.0 - (2.0 * (pv * tv).sum() + kDiceSmooth) / (pv.sum() + tv.sum() + kDiceSmooth);
}

// The configured loss of a batch of logits (N, 2, H, W) against 0/1 targets, over valid pixels. The
// cross-entropy is taken from log-softmax, not from the probability, so it stays finite when the
// network is confident.
torch::Tensor batch_loss(const TrainConfig& config, const torch::Tensor& logits, const torch::Tensor& target,
                         const torch::Tensor& valid) {
  const torch::Tensor log_p = torch::log_softmax(logits, 1);
  const torch::Tensor log_traversable = log_p.select(1, detail::kTraversableClass);
  const torch::Tensor dice = dice_loss(log_traversable.exp(), target, valid);
  if (config.loss == Loss::dice) return dice;
  const torch::Tensor log_other = log_p.select(1, 1 - detail::kTraversableClass);
  const torch::Tensor bce = -(config.positive_weight * target * log_traversable + (1.0 - target) * log_other);
  return (bce * valid).sum() / valid.sum().clamp_min(1.0) + dice;
}

double scheduled_rate(const TrainConfig& config, long step, long total_steps) {
  if (config.schedule == Schedule::constant || total_steps <= 1) return config.learning_rate;
  return config.learning_rate * 0.5 * (1.0 + std::cos(std::numbers::pi * static_cast<double>(step) / static_cast<double>(total_steps)));
}

void set_rate(torch::optim::Adam& optimizer, double rate) {
  for (auto& group : optimizer.param_groups()) static_cast<torch::optim::AdamOptions&>(group.options()).lr(rate);
}

std::string config_without_epochs(const TrainConfig& c) {
  nlohmann::json j = nlohmann::json::parse(to_json(c));
  j.erase("epochs");
  return j.dump();
}

void write_text(const fs::path& file, const std::string& text) {
  std::ofstream out(file);
  if (!out || !(out << text)) throw core::InputError(fmt::format("{}: cannot write", file.string()));
}

std::vector<EpochRecord> read_metrics(const fs::path& file, int up_to_epoch) {
  std::vector<EpochRecord> records;
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    EpochRecord r;
    char comma = 0;
    std::istringstream row(line);
    std::string dl, iou;
    row >> r.epoch >> comma >> r.loss >> comma;
    std::getline(row, dl, ',');
    std::getline(row, iou, ',');
    row >> r.seconds;
    if (row >> comma) row >> r.learning_rate;  // files before the schedule have no such column
    r.val_dice_loss = dl == "nan" ? std::nan("") : std::stod(dl);
    r.val_iou = iou == "nan" ? std::nan("") : std::stod(iou);
    if (r.epoch >= 1 && r.epoch <= up_to_epoch) records.push_back(r);
  }
  return records;
}

void write_metrics(const fs::path& file, const std::vector<EpochRecord>& records) {
  std::ostringstream out;
  out << "epoch,loss,val_dice_loss,val_iou,seconds,learning_rate\n";
  for (const auto& r : records) {
    out << fmt::format("{},{:.6f},{:.6f},{:.6f},{:.2f},{:.6g}\n", r.epoch, r.loss, r.val_dice_loss, r.val_iou,
                       r.seconds, r.learning_rate);
  }
  write_text(file, out.str());
}

void save_checkpoint(const SegmentationModel::Impl& impl, torch::optim::Adam& optimizer, int epoch, const fs::path& file) {
  torch::serialize::OutputArchive archive, model, optim;
  detail::write_model(impl, model);
  optimizer.save(optim);
  archive.write("model", model);
  archive.write("optimizer", optim);
  archive.write(kEpochKey, c10::IValue(static_cast<int64_t>(epoch)));
  const std::string tmp = file.string() + ".tmp";
  archive.save_to(tmp);
  fs::rename(tmp, file);
}

int load_checkpoint(SegmentationModel::Impl& impl, torch::optim::Adam& optimizer, const fs::path& file) {
  torch::serialize::InputArchive archive, model, optim;
  c10::IValue epoch;
  try {
    archive.load_from(file.string(), impl.device);
    archive.read("model", model);
    archive.read("optimizer", optim);
    archive.read(kEpochKey, epoch);
  } catch (const c10::Error&) {
    throw core::InputError(fmt::format("{}: not a urabench training checkpoint", file.string()));
  }
  detail::read_weights(impl, model, file.string());
  optimizer.load(optim);
  return static_cast<int>(epoch.toInt());
}

struct Validation {
  double dice_loss = std::numeric_limits<double>::quiet_NaN(), iou = std::numeric_limits<double>::quiet_NaN();
};

Validation validate_model(const SegmentationModel& model, const std::vector<TrainingSample>& samples) {
  if (samples.empty()) return {};
  std::vector<SegmentationScores> scores;
  for (const auto& s : samples) {
    core::BinaryGrid label(s.label.cols, s.label.rows), valid(s.valid.cols, s.valid.rows);
    std::copy(s.label.datastart, s.label.dataend, label.data());
    std::copy(s.valid.datastart, s.valid.dataend, valid.data());
    scores.push_back(score_prediction(model.predict(s.rgb), label, &valid));
  }
  const ScoreSummary sum = summarize(scores);
  return {sum.dice_loss_mean, sum.iou_traversable};
}

}  // namespace

TrainingReport train_model(const TrainConfig& config, const std::vector<LabelledImage>& train,
                           const std::vector<LabelledImage>& validation, const fs::path& out_dir, bool resume,
                           const std::function<void(const EpochRecord&)>& progress) {
  validate(config.model);
  if (train.empty()) throw core::InputError("no training images");
  if (config.epochs < 1 || config.batch_size < 1 || config.samples_per_image < 1 || !(config.learning_rate > 0)) {
    throw core::InputError("epochs, batch size and samples per image must be >= 1 and the learning rate > 0");
  }
  if (!(config.positive_weight > 0) || !std::isfinite(config.positive_weight)) {
    throw core::InputError(fmt::format("the positive weight must be a finite number > 0, got {}", config.positive_weight));
  }
  if (config.threads > 0) torch::set_num_threads(config.threads);
  fs::create_directories(out_dir);

  std::vector<TrainingSample> train_set, val_set;
  for (const auto& im : train) train_set.push_back(prepare(im, config.model));
  for (const auto& im : validation) val_set.push_back(prepare(im, config.model));

  const fs::path checkpoint = out_dir / "checkpoint.pt", config_file = out_dir / "config.json";
  SegmentationModel model = SegmentationModel::create(config.model, config.seed, config.device);
  SegmentationModel::Impl& impl = model.impl();
  torch::optim::Adam optimizer(impl.net->parameters(), torch::optim::AdamOptions(config.learning_rate));
  int done = 0;
  TrainingReport report;
  if (resume && fs::exists(checkpoint)) {
    std::ifstream in(config_file);
    std::stringstream stored;
    stored << in.rdbuf();
    bool same = false;
    try {
      nlohmann::json j = nlohmann::json::parse(stored.str());
      j.erase("epochs");  // more epochs may be asked for when resuming
      same = j.dump() == config_without_epochs(config);
    } catch (const nlohmann::json::exception&) {
    }
    if (!same) throw core::InputError(fmt::format("{}: cannot resume, the training config differs", config_file.string()));
    done = load_checkpoint(impl, optimizer, checkpoint);
    report.epochs = read_metrics(out_dir / "metrics.csv", done);
  } else if (!config.encoder_weights.empty()) {
    model.import_encoder_weights(config.encoder_weights);
  }
  write_text(config_file, to_json(config));
  {
    std::ostringstream names;
    for (const auto& im : train) names << "train " << im.name << "\n";
    for (const auto& im : validation) names << "val " << im.name << "\n";
    write_text(out_dir / "data.txt", names.str());
  }

  const int size = config.model.input_size;
  const long windows = static_cast<long>(config.samples_per_image) * static_cast<long>(train_set.size());
  const long steps_per_epoch = (windows + config.batch_size - 1) / config.batch_size;
  const long total_steps = steps_per_epoch * config.epochs;
  for (int epoch = done + 1; epoch <= config.epochs; ++epoch) {
    const auto t0 = std::chrono::steady_clock::now();
    // Seeded per epoch, so a resumed run draws what an uninterrupted one would have.
    std::mt19937_64 rng(config.seed * 1000003u + static_cast<std::uint64_t>(epoch));
    torch::manual_seed(config.seed + static_cast<std::uint64_t>(epoch));
    std::vector<std::size_t> order;
    for (int r = 0; r < config.samples_per_image; ++r) {
      for (std::size_t i = 0; i < train_set.size(); ++i) order.push_back(i);
    }
    std::shuffle(order.begin(), order.end(), rng);

    impl.net->train();
    double loss_sum = 0, rate = config.learning_rate;
    int batches = 0;
    for (std::size_t first = 0; first < order.size(); first += static_cast<std::size_t>(config.batch_size)) {
      const std::size_t last = std::min(order.size(), first + static_cast<std::size_t>(config.batch_size));
      std::vector<cv::Mat> rgb, label, valid;
      for (std::size_t i = first; i < last; ++i) {
        TrainingSample s = augment(train_set[order[i]], size, config.augmentation, rng);
        rgb.push_back(s.rgb);
        label.push_back(s.label);
        valid.push_back(s.valid);
      }
      const torch::Tensor x = detail::to_input_batch(rgb, impl.device);
      torch::Tensor loss = batch_loss(config, impl.net->forward(x), to_batch(label, impl.device), to_batch(valid, impl.device));
      rate = scheduled_rate(config, (epoch - 1) * steps_per_epoch + batches, total_steps);
      set_rate(optimizer, rate);
      optimizer.zero_grad();
      loss.backward();
      optimizer.step();
      loss_sum += loss.item<double>();
      ++batches;
    }
    const Validation v = validate_model(model, val_set);
    EpochRecord rec;
    rec.epoch = epoch;
    rec.loss = loss_sum / batches;
    rec.learning_rate = rate;
    rec.val_dice_loss = v.dice_loss;
    rec.val_iou = v.iou;
    rec.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    report.epochs.push_back(rec);
    if (epoch % std::max(1, config.checkpoint_every) == 0 || epoch == config.epochs) {
      save_checkpoint(impl, optimizer, epoch, checkpoint);
      model.save(out_dir / "model.pt");
    }
    write_metrics(out_dir / "metrics.csv", report.epochs);
    if (progress) progress(rec);
  }
  if (done >= config.epochs) model.save(out_dir / "model.pt");  // resumed a finished run
  report.model_file = out_dir / "model.pt";
  return report;
}

}  // namespace urabench::segmentation
