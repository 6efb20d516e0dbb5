// `urabench segment train|predict|eval`: the URA* paper's segmentation stage (Section III-A, Table I).
// Only LibTorch-free segmentation headers are included here.
#include <fmt/format.h>

#include <fstream>

#include <algorithm>
#include <filesystem>
#include <memory>
#include <numeric>
#include <optional>
#include <random>

#include "urabench/core/error.hpp"
#include "urabench/core/map_io.hpp"
#include "urabench/harness/cli_parse.hpp"
#include "urabench/harness/commands.hpp"
#include "urabench/segmentation/batch_prediction.hpp"
#include "urabench/segmentation/mrd_split.hpp"
#include "urabench/segmentation/rgb_image.hpp"
#include "urabench/segmentation/segmentation_table.hpp"
#include "urabench/segmentation/road_label_check.hpp"
#include "urabench/segmentation/training.hpp"

namespace urabench::harness {
namespace {

namespace fs = std::filesystem;
namespace seg = urabench::segmentation;

struct TrainOptions {
  std::string dataset = "mrd", split = "train", data, arch = "unet", encoder = "resnet50", profile = "cpu", out;
  std::optional<int> epochs, batch, input_size, image_size, samples_per_image, threads;
  std::optional<double> lr, aug_prob, positive_weight, min_valid;
  std::optional<std::string> loss, schedule;
  std::uint64_t seed = 1;
  int val_count = -1, limit = 0;
  bool resume = false, keep_all_labels = false;
  std::string device = "auto", encoder_weights;
};

struct PredictOptions {
  std::vector<std::string> models;
  std::string images, out, cache, device = "auto";
  bool no_cache = false, no_tile = false, flips = false, transposes = false;
  int overlap = -1;
};

struct EvalOptions {
  std::string pred, dataset = "mrd", split = "test", data, out;
};

fs::path data_root(const std::string& option) { return option.empty() ? seg::default_data_root() : fs::path(option); }

void require_mrd(const std::string& dataset) {
  if (dataset != "mrd") throw core::InputError(fmt::format("--dataset {}: only mrd is supported by segment", dataset));
}

seg::LabelledImage load_pair(const seg::ImageLabelPair& pair) {
  seg::LabelledImage im{pair.stem, seg::load_rgb_image(pair.image), {}};
  const core::BinaryGrid mask = core::load_mask(pair.label);
  if (mask.width() != im.rgb.cols || mask.height() != im.rgb.rows) {
    throw core::InputError(fmt::format("{}: label is {}x{} but the image is {}x{}", pair.label.string(), mask.width(),
                                       mask.height(), im.rgb.cols, im.rgb.rows));
  }
  im.label = core::to_mat(mask).clone();
  return im;
}

void run_train(const TrainOptions& o) {
  require_mrd(o.dataset);
  seg::TrainConfig c = seg::training_profile(o.profile, seg::parse_architecture(o.arch), seg::parse_encoder(o.encoder));
  if (o.epochs) c.epochs = *o.epochs;
  if (o.batch) c.batch_size = *o.batch;
  if (o.input_size) c.model.input_size = *o.input_size;
  if (o.image_size) c.model.image_size = *o.image_size;
  if (o.samples_per_image) c.samples_per_image = *o.samples_per_image;
  if (o.lr) c.learning_rate = *o.lr;
  if (o.loss) c.loss = seg::parse_loss(*o.loss);
  if (o.positive_weight) c.positive_weight = *o.positive_weight;
  if (o.schedule) c.schedule = seg::parse_schedule(*o.schedule);
  if (o.aug_prob) c.augmentation.crop = c.augmentation.horizontal_flip = c.augmentation.vertical_flip =
      c.augmentation.rotation = *o.aug_prob;
  if (o.min_valid) c.augmentation.min_valid_fraction = *o.min_valid;
  if (o.threads) c.threads = *o.threads;
  c.seed = o.seed;
  c.device = o.device;
  c.encoder_weights = o.encoder_weights;

  const fs::path root = data_root(o.data);
  std::vector<seg::ImageLabelPair> pairs = seg::list_mrd_split(root, o.split).pairs;
  // Labels that are not road maps (seg::road_label_problem) are left out before the split, and named.
  std::vector<std::string> excluded;
  if (!o.keep_all_labels) {
    std::erase_if(pairs, [&](const seg::ImageLabelPair& p) {
      const auto problem = seg::road_label_problem(core::to_mat(core::load_mask(p.label)));
      if (problem) excluded.push_back(fmt::format("{}: {}", p.label.string(), *problem));
      return problem.has_value();
    });
    if (!excluded.empty()) {
      fmt::print(stderr, "segment train: left out {} pair(s) whose label is not a road map (--keep-all-labels keeps them):\n",
                 excluded.size());
      for (const auto& e : excluded) fmt::print(stderr, "  {}\n", e);
    }
    if (pairs.empty()) throw core::InputError(fmt::format("MRD split '{}': no pair has a road label", o.split));
  }
  if (o.limit > 0 && static_cast<std::size_t>(o.limit) < pairs.size()) pairs.resize(static_cast<std::size_t>(o.limit));
  std::vector<seg::ImageLabelPair> val_pairs;
  if (o.val_count < 0 && fs::is_directory(root / "mrd" / "png" / "val")) {
    val_pairs = seg::list_mrd_split(root, "val").pairs;
  } else {
    // No val split here: hold out a seeded tenth of the training pairs (or --val-count of them).
    const std::size_t k = o.val_count >= 0 ? static_cast<std::size_t>(o.val_count) : pairs.size() / 10;
    if (k >= pairs.size()) throw core::InputError("--val-count leaves no training images");
    std::mt19937_64 rng(o.seed);
    std::shuffle(pairs.begin(), pairs.end(), rng);
    val_pairs.assign(pairs.begin(), pairs.begin() + static_cast<std::ptrdiff_t>(k));
    pairs.erase(pairs.begin(), pairs.begin() + static_cast<std::ptrdiff_t>(k));
    auto by_stem = [](const auto& a, const auto& b) { return a.stem < b.stem; };
    std::sort(pairs.begin(), pairs.end(), by_stem);
    std::sort(val_pairs.begin(), val_pairs.end(), by_stem);
  }
  {
    fs::create_directories(o.out);
    std::ofstream list(fs::path(o.out) / "excluded.txt");
    list << "# training pairs left out, and why (segmentation/road_label_check.hpp)\n";
    for (const auto& e : excluded) list << e << "\n";
    if (!list) throw core::InputError(fmt::format("{}: cannot write excluded.txt", o.out));
  }
  std::vector<seg::LabelledImage> train, val;
  for (const auto& p : pairs) train.push_back(load_pair(p));
  for (const auto& p : val_pairs) val.push_back(load_pair(p));
  fmt::print("training {} {} ({} profile) on {} images, validating on {}; {} epochs, batch {}, {} px windows "
             "of images at {} px\n",
             o.arch, seg::encoder_name(c.model), c.profile, train.size(), val.size(), c.epochs, c.batch_size,
             c.model.input_size, c.model.image_size);
  std::fflush(stdout);
  double seconds_so_far = 0;
  int epochs_this_run = 0;
  const seg::TrainingReport r = seg::train_model(c, train, val, o.out, o.resume, [&](const seg::EpochRecord& e) {
    // The ETA extrapolates this process's mean epoch time (a resumed run's earlier epochs ran elsewhere).
    seconds_so_far += e.seconds;
    ++epochs_this_run;
    const double eta = seconds_so_far / epochs_this_run * (c.epochs - e.epoch);
    fmt::print("epoch {}/{}  loss {:.4f}  val Dice loss {:.4f}  val IoU {:.2f}%  lr {:.2g}  ({:.1f} s, ETA {:.0f} min)\n",
               e.epoch, c.epochs, e.loss, e.val_dice_loss, 100 * e.val_iou, e.learning_rate, e.seconds, eta / 60);
    std::fflush(stdout);
  });
  fmt::print("model: {}\n", r.model_file.string());
}

void run_predict(const PredictOptions& o) {
  seg::PredictionJob job;
  for (const auto& m : o.models) job.models.emplace_back(m);
  job.images = seg::list_images(o.images);
  job.out_dir = o.out;
  if (!o.no_cache) job.cache_dir = o.cache.empty() ? fs::path(o.out) / "cache" : fs::path(o.cache);
  job.tiling.tile = !o.no_tile;
  job.tiling.overlap = o.overlap;
  job.tiling.flips = o.flips || o.transposes;
  job.tiling.transposes = o.transposes;
  job.device = o.device;
  double total = 0;
  int computed = 0;
  const auto names = seg::run_prediction(job, [&](const seg::ImagePrediction& p) {
    const auto cached = static_cast<std::size_t>(std::count(p.cached.begin(), p.cached.end(), true));
    fmt::print("{}  {:.2f} s{}\n", p.image, p.seconds, cached == p.cached.size() ? "  (cached)" : "");
    std::fflush(stdout);
    if (cached < p.cached.size()) {
      total += p.seconds;
      ++computed;
    }
  });
  fmt::print("wrote {} for {} images under {}", fmt::join(names, ", "), job.images.size(), o.out);
  if (computed > 0) fmt::print("; {:.2f} s per image for all models", total / computed);
  fmt::print("\n");
}

void run_eval(const EvalOptions& o) {
  require_mrd(o.dataset);
  const seg::SplitListing split = seg::list_mrd_split(data_root(o.data), o.split);
  const auto folders = seg::evaluate_prediction_folders(o.pred, split);
  std::vector<seg::ModelScores> rows;
  for (const auto& f : folders) {
    std::vector<seg::SegmentationScores> s;
    for (const auto& [stem, score] : f.per_image) s.push_back(score);
    rows.push_back({f.model, seg::summarize(s)});
  }
  auto rank = [](const std::string& m) { return m == "unet" ? 0 : m == "deeplabv3plus" ? 1 : m == "ensemble" ? 2 : 3; };
  std::stable_sort(rows.begin(), rows.end(), [&](const auto& a, const auto& b) { return rank(a.model) < rank(b.model); });
  std::vector<std::string> notes = {
      fmt::format("{} {} images{}.", split.pairs.size(), o.split,
                  split.missing_image.empty() ? "" : fmt::format(" ({} label(s) without an image skipped: {})",
                                                                 split.missing_image.size(), fmt::join(split.missing_image, ", "))),
      "No-data pixels (pure white RGB, (255,255,255)) are excluded from every score.",
      "Dice loss: soft Dice on P(traversable) per image (smoothing 1), mean and sample SD over images.",
      "IoU % and recall: traversable class at P >= 0.5, mean over images; mIoU: mean of the traversable and "
      "background IoU. The paper's IoU exceeds its recall, which the traversable-class IoU cannot, so it is "
      "probably a mean over both classes: compare it with mIoU.",
      "Labels are resized to the image with nearest neighbour (most MRD test images are 1024 px, labels 1500 px).",
  };
  const fs::path out = o.out.empty() ? fs::path(o.pred) : fs::path(o.out);
  seg::write_segmentation_table(out, o.dataset, rows, notes);
  for (const auto& f : folders) {
    std::string csv = "image,dice_loss,iou_traversable,iou_background,recall,valid_pixels\n";
    for (const auto& [stem, s] : f.per_image) {
      csv += fmt::format("{},{:.6f},{:.6f},{:.6f},{:.6f},{}\n", stem, s.dice_loss, s.iou_traversable, s.iou_background,
                         s.recall, s.pixels);
    }
    const fs::path file = out / fmt::format("scores_{}.csv", f.model);
    if (FILE* fp = std::fopen(file.string().c_str(), "w")) {
      std::fputs(csv.c_str(), fp);
      std::fclose(fp);
    }
  }
  for (const auto& r : rows) {
    fmt::print("{:<14} Dice loss {:.4f} (SD {:.3f})  IoU {:.2f}%  mIoU {:.2f}%  recall {:.2f}  ({} images)\n", r.model,
               r.summary.dice_loss_mean, r.summary.dice_loss_sd, 100 * r.summary.iou_traversable,
               100 * r.summary.mean_iou, r.summary.recall, r.summary.images);
  }
  fmt::print("wrote {}\n", (out / "table_segmentation.md").string());
}

}  // namespace

void add_segment_command(CLI::App& app, int& exit_code) {
  CLI::App* seg_cmd = app.add_subcommand("segment", "Segmentation (U-Net, DeepLabV3+, ensemble): train, predict, eval");
  seg_cmd->require_subcommand(1);

  auto t = std::make_shared<TrainOptions>();
  CLI::App* train = seg_cmd->add_subcommand("train", "Train one segmentation network");
  train->add_option("--dataset", t->dataset, "dataset (mrd)")->capture_default_str();
  train->add_option("--split", t->split, "training split")->capture_default_str();
  train->add_option("--data", t->data, "data root (default $URABENCH_DATA or /work/shared/datasets)");
  train->add_option("--arch", t->arch, "unet or deeplabv3plus")->capture_default_str();
  train->add_option("--encoder", t->encoder, "resnet18, resnet34, resnet50, or plain (no ResNet)")->capture_default_str();
  train->add_option("--profile", t->profile, "paper, cpu or smoke")->capture_default_str();
  train->add_option("--out", t->out, "output folder (model.pt, checkpoint.pt, config.json, metrics.csv)")->required();
  train->add_option("--epochs", t->epochs, "epochs (profile default)");
  train->add_option("--batch", t->batch, "batch size (profile default)");
  train->add_option("--input-size", t->input_size, "network input side in px, multiple of 32 (profile default)");
  train->add_option("--image-size", t->image_size, "resize images to this longer side first; 0 = native");
  train->add_option("--samples-per-image", t->samples_per_image, "augmented windows per image and epoch");
  train->add_option("--lr", t->lr, "Adam learning rate (profile default)");
  train->add_option("--loss", t->loss, "dice or bce_dice (profile default)");
  train->add_option("--pos-weight", t->positive_weight, "bce_dice: weight of the traversable pixels (profile default)");
  train->add_option("--schedule", t->schedule, "learning rate: constant or cosine (profile default)");
  train->add_option("--aug-prob", t->aug_prob, "probability of each augmentation (default 0.75)");
  train->add_option("--min-valid", t->min_valid,
                    "least fraction of a training window with imagery; windows are redrawn up to 16 times "
                    "(cpu profile 0.9, others 0)")
      ->check(CLI::Range(0.0, 1.0));
  train->add_option("--seed", t->seed, "seed")->capture_default_str()
      ->check(CLI::Validator(check_seed_text, "SEED"));
  train->add_option("--val-count", t->val_count, "training images held out for validation (default: a tenth)");
  train->add_option("--limit", t->limit, "use only the first N training pairs");
  train->add_flag("--keep-all-labels", t->keep_all_labels,
                  "also train on pairs whose label is not a road map (by default they are left out and listed)");
  train->add_flag("--resume", t->resume, "continue from <out>/checkpoint.pt");
  train->add_option("--device", t->device, "auto, cpu, cuda or cuda:N")->capture_default_str();
  train->add_option("--threads", t->threads, "LibTorch threads");
  train->add_option("--encoder-weights", t->encoder_weights, "TorchScript torchvision ResNet (docs/segmentation.md)");
  train->callback([t, &exit_code] {
    run_train(*t);
    exit_code = 0;
  });

  auto p = std::make_shared<PredictOptions>();
  CLI::App* predict = seg_cmd->add_subcommand("predict", "Probability maps for a folder of images");
  predict->add_option("--model", p->models, "model file (repeat for an ensemble)")->required();
  predict->add_option("--images", p->images, "image folder or file")->required();
  predict->add_option("--out", p->out, "output folder")->required();
  predict->add_option("--cache", p->cache, "cache folder (default <out>/cache)");
  predict->add_flag("--no-cache", p->no_cache, "recompute everything");
  predict->add_flag("--no-tile", p->no_tile, "one pass over the whole image instead of tiles");
  predict->add_option("--overlap", p->overlap, "tile overlap in px (default input size / 4)");
  predict->add_flag("--flips", p->flips, "test-time flips: average the image and its three mirror images (4x the time)");
  predict->add_flag("--transposes", p->transposes,
                    "with the flips, the four mirror images of the transposed image too: all 8 symmetries "
                    "of the square (8x the time)");
  predict->add_option("--device", p->device, "auto, cpu, cuda or cuda:N")->capture_default_str();
  predict->callback([p, &exit_code] {
    run_predict(*p);
    exit_code = 0;
  });

  auto e = std::make_shared<EvalOptions>();
  CLI::App* eval = seg_cmd->add_subcommand("eval", "Table I from prediction folders");
  eval->add_option("--pred", e->pred, "folder written by `segment predict`")->required();
  eval->add_option("--dataset", e->dataset, "dataset (mrd)")->capture_default_str();
  eval->add_option("--split", e->split, "split with labels")->capture_default_str();
  eval->add_option("--data", e->data, "data root (default $URABENCH_DATA or /work/shared/datasets)");
  eval->add_option("--out", e->out, "where table_segmentation.{md,tex,csv} go (default --pred)");
  eval->callback([e, &exit_code] {
    run_eval(*e);
    exit_code = 0;
  });
}

}  // namespace urabench::harness
