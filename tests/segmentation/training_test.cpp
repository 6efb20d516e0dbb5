// Training (smoke profile on synthetic scenes): the loss falls, one image is overfitted, resuming
// reproduces an uninterrupted run, tiled inference matches whole-image inference, augmentation.
#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include <cmath>
#include <filesystem>
#include <optional>
#include <set>

#include "segmentation/synthetic_scene.hpp"
#include "urabench/core/error.hpp"
#include "urabench/segmentation/ensemble.hpp"
#include "urabench/segmentation/metrics.hpp"
#include "urabench/segmentation/prediction_cache.hpp"
#include "urabench/segmentation/segmentation_model.hpp"
#include "urabench/segmentation/training.hpp"

namespace {

namespace fs = std::filesystem;
using urabench::core::BinaryGrid;
using urabench::core::InputError;
using urabench::core::ProbabilityGrid;
using namespace urabench::segmentation;

BinaryGrid to_grid(const cv::Mat& label) {
  BinaryGrid g(label.cols, label.rows);
  std::copy(label.datastart, label.dataend, g.data());
  return g;
}

fs::path temp_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("urabench_seg_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// One smoke-profile U-Net overfitted to one 64 px synthetic scene, shared by the tests below.
class Overfitted : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = temp_dir("overfit");
    image_ = urabench::test::synthetic_scene(64, 64, 1);
    TrainConfig c = training_profile("smoke", Architecture::unet, 18);
    c.augmentation = AugmentationConfig::none();
    c.epochs = 25;
    c.batch_size = 4;
    c.samples_per_image = 4;
    c.checkpoint_every = 1000;
    c.device = "cpu";
    report_ = train_model(c, {image_}, {image_}, dir_);
    model_.emplace(SegmentationModel::load(report_.model_file, "cpu"));
  }
  static void TearDownTestSuite() {
    model_.reset();
    fs::remove_all(dir_);
  }
  static inline fs::path dir_;
  static inline LabelledImage image_;
  static inline TrainingReport report_;
  static inline std::optional<SegmentationModel> model_;
};

TEST_F(Overfitted, LossFallsAndTheImageIsLearned) {
  ASSERT_EQ(report_.epochs.size(), 25u);
  EXPECT_LT(report_.epochs.back().loss, 0.5 * report_.epochs.front().loss);
  const SegmentationScores s = score_prediction(model_->predict(image_.rgb), to_grid(image_.label), nullptr);
  EXPECT_GT(s.iou_traversable, 0.9);
  // The validation scores recorded per epoch are those of the same computation.
  EXPECT_NEAR(report_.epochs.back().val_iou, s.iou_traversable, 1e-9);
  for (const char* f : {"model.pt", "checkpoint.pt", "config.json", "data.txt", "metrics.csv"}) {
    EXPECT_TRUE(fs::exists(dir_ / f)) << f;
  }
}

TEST_F(Overfitted, TiledPredictionMatchesWholeImagePredictionWithoutSeams) {
  // 3 x 2 of the model's 64 px inputs and then some, so tiles overlap and the last ones are clipped.
  const LabelledImage big = urabench::test::synthetic_scene(200, 136, 2);
  TilingOptions whole;
  whole.tile = false;
  const ProbabilityGrid reference = model_->predict(big.rgb, whole);
  const ProbabilityGrid tiled = model_->predict(big.rgb);
  ASSERT_EQ(tiled.width(), 200);
  double sum = 0, worst = 0;
  std::size_t disagree = 0;
  for (std::size_t i = 0; i < tiled.size(); ++i) {
    const double d = std::abs(tiled.at(i) - reference.at(i));
    sum += d;
    worst = std::max(worst, d);
    disagree += (tiled.at(i) >= 0.5f) != (reference.at(i) >= 0.5f);
  }
  EXPECT_LT(sum / static_cast<double>(tiled.size()), 0.03);
  EXPECT_LT(static_cast<double>(disagree) / static_cast<double>(tiled.size()), 0.03);
  // Seams: the step across a tile boundary column is no larger than steps elsewhere in the map.
  auto column_step = [&](const ProbabilityGrid& p, int x) {
    double s = 0;
    for (int y = 0; y < p.height(); ++y) s += std::abs(p[{x, y}] - p[{x - 1, y}]);
    return s / p.height();
  };
  double typical = 0;
  for (int x = 1; x < 200; ++x) typical += column_step(reference, x) / 199.0;
  for (int x : {48, 64, 96, 112, 136, 144}) EXPECT_LT(column_step(tiled, x), 3 * typical + 0.02) << "column " << x;
}

TEST_F(Overfitted, TestTimeFlipsAverageThePredictionsOfTheFourMirrorImages) {
  // The oracle mirrors the image with OpenCV, predicts each copy without flips and mirrors the
  // prediction back: a flip along the wrong axis, or a missing flip back, breaks the equality.
  // 64 px: one whole-image pass, no padding, so each mirror image sees exactly the mirrored input.
  const cv::Mat rgb = urabench::test::synthetic_scene(64, 64, 5).rgb;
  TilingOptions plain, flipped;
  plain.tile = flipped.tile = false;
  flipped.flips = true;
  const ProbabilityGrid with_flips = model_->predict(rgb, flipped);
  std::vector<double> mean(static_cast<std::size_t>(64 * 64), 0.0);
  for (int code : {2, 1, 0, -1}) {  // 2: as it is; cv::flip's 1: left-right, 0: top-bottom, -1: both
    cv::Mat mirrored = rgb.clone();
    if (code != 2) cv::flip(rgb, mirrored, code);
    const ProbabilityGrid p = model_->predict(mirrored, plain);
    for (int y = 0; y < 64; ++y) {
      for (int x = 0; x < 64; ++x) {
        const int sx = (code == 1 || code == -1) ? 63 - x : x, sy = (code == 0 || code == -1) ? 63 - y : y;
        mean[static_cast<std::size_t>(y * 64 + x)] += p[{sx, sy}] / 4.0;
      }
    }
  }
  double worst = 0, differs_from_plain = 0;
  const ProbabilityGrid without = model_->predict(rgb, plain);
  for (int y = 0; y < 64; ++y) {
    for (int x = 0; x < 64; ++x) {
      worst = std::max(worst, std::abs(with_flips[{x, y}] - mean[static_cast<std::size_t>(y * 64 + x)]));
      differs_from_plain = std::max(differs_from_plain, static_cast<double>(std::abs(with_flips[{x, y}] - without[{x, y}])));
    }
  }
  EXPECT_LT(worst, 1e-4);
  EXPECT_GT(differs_from_plain, 1e-4);  // the flips did something
  EXPECT_NE(tiling_key(flipped), tiling_key(plain));
}

TEST_F(Overfitted, TestTimeTransposesAverageAllEightSymmetriesOfTheSquare) {
  // The oracle: the flips' mean of the image and of its transpose (cv::transpose), the second
  // transposed back. A transpose not undone, or undone on the wrong axes, breaks the equality.
  const cv::Mat rgb = urabench::test::synthetic_scene(64, 64, 6).rgb;
  TilingOptions flipped, all;
  flipped.tile = all.tile = false;
  flipped.flips = all.flips = true;
  all.transposes = true;
  cv::Mat transposed;
  cv::transpose(rgb, transposed);
  const ProbabilityGrid direct = model_->predict(rgb, flipped), across = model_->predict(transposed, flipped);
  const ProbabilityGrid with_all = model_->predict(rgb, all);
  double worst = 0, differs_from_flips = 0;
  for (int y = 0; y < 64; ++y) {
    for (int x = 0; x < 64; ++x) {
      const double expected = (direct[{x, y}] + across[{y, x}]) / 2.0;
      worst = std::max(worst, std::abs(with_all[{x, y}] - expected));
      differs_from_flips = std::max(differs_from_flips, static_cast<double>(std::abs(with_all[{x, y}] - direct[{x, y}])));
    }
  }
  EXPECT_LT(worst, 1e-4);
  EXPECT_GT(differs_from_flips, 1e-4);  // the transposes did something
  EXPECT_NE(tiling_key(all), tiling_key(flipped));
}

TEST_F(Overfitted, EnsembleIsThePerPixelMaxOfItsMembers) {
  // The trained member is sure (near 0 or 1), the random ones are not, so each wins somewhere.
  const cv::Mat rgb = urabench::test::synthetic_scene(64, 64, 9).rgb;
  ModelConfig random_config = model_->config();
  Ensemble e;
  e.add(*model_);
  std::vector<ProbabilityGrid> own{model_->predict(rgb)};
  for (int i = 0; i < 2; ++i) {
    random_config.architecture = i == 0 ? Architecture::deeplabv3plus : Architecture::unet;
    e.add(SegmentationModel::create(random_config, 30 + i, "cpu"));
    own.push_back(e.member(e.size() - 1).predict(rgb));
    const ProbabilityGrid fused = predict_probability(e, rgb);
    std::vector<std::size_t> wins(own.size(), 0);
    for (std::size_t k = 0; k < fused.size(); ++k) {
      float expected = own[0].at(k);
      for (const auto& m : own) expected = std::max(expected, m.at(k));
      ASSERT_EQ(fused.at(k), expected) << "pixel " << k;
      for (std::size_t m = 0; m < own.size(); ++m) wins[m] += own[m].at(k) == expected;
    }
    EXPECT_GT(wins[0], 0u);
    EXPECT_GT(wins.back(), 0u);
  }
}

TEST(SegmentationTraining, ResumingReproducesAnUninterruptedRun) {
  const std::vector<LabelledImage> train = {urabench::test::synthetic_scene(80, 80, 11),
                                            urabench::test::synthetic_scene(80, 80, 12)};
  TrainConfig c = training_profile("smoke", Architecture::deeplabv3plus, 18);
  c.device = "cpu";
  c.seed = 5;
  const fs::path a = temp_dir("resume_a"), b = temp_dir("resume_b");
  const TrainingReport full = train_model(c, train, {}, a);
  TrainConfig first = c;
  first.epochs = 1;
  train_model(first, train, {}, b);
  const TrainingReport resumed = train_model(c, train, {}, b, true);
  ASSERT_EQ(resumed.epochs.size(), 2u);
  EXPECT_NEAR(resumed.epochs[0].loss, full.epochs[0].loss, 1e-6);
  EXPECT_NEAR(resumed.epochs[1].loss, full.epochs[1].loss, 1e-6);
  const cv::Mat probe = urabench::test::synthetic_scene(64, 64, 13).rgb;
  const ProbabilityGrid pa = SegmentationModel::load(a / "model.pt", "cpu").predict(probe);
  const ProbabilityGrid pb = SegmentationModel::load(b / "model.pt", "cpu").predict(probe);
  for (std::size_t i = 0; i < pa.size(); ++i) ASSERT_NEAR(pa.at(i), pb.at(i), 1e-5);

  TrainConfig other = c;
  other.learning_rate *= 2;
  EXPECT_THROW(train_model(other, train, {}, b, true), InputError);
  fs::remove_all(a);
  fs::remove_all(b);
}

TEST(SegmentationTraining, BadInputIsAnInputError) {
  TrainConfig c = training_profile("smoke", Architecture::unet, 18);
  c.device = "cpu";
  const fs::path d = temp_dir("bad_train");
  EXPECT_THROW(train_model(c, {}, {}, d), InputError);
  LabelledImage wrong = urabench::test::synthetic_scene(64, 64, 1);
  wrong.label = cv::Mat::zeros(32, 32, CV_8U);
  EXPECT_THROW(train_model(c, {wrong}, {}, d), InputError);
  LabelledImage gray = urabench::test::synthetic_scene(64, 64, 1);
  cv::cvtColor(gray.rgb, gray.rgb, cv::COLOR_RGB2GRAY);
  EXPECT_THROW(train_model(c, {gray}, {}, d), InputError);
  EXPECT_THROW(training_profile("gpu", Architecture::unet, 18), InputError);
  fs::remove_all(d);
}

TrainingSample sample_of(const LabelledImage& im) {
  cv::Mat valid(im.rgb.size(), CV_8U, cv::Scalar(1));
  return {im.rgb, im.label, valid};
}

TEST(SegmentationAugmentation, FlipsMoveImageAndLabelTogether) {
  const TrainingSample s = sample_of(urabench::test::synthetic_scene(96, 96, 21));
  AugmentationConfig flips = AugmentationConfig::none();
  flips.horizontal_flip = flips.vertical_flip = 1.0;
  std::mt19937_64 rng(1);
  const TrainingSample out = augment(s, 64, flips, rng);
  ASSERT_EQ(out.rgb.size(), cv::Size(64, 64));
  // The road is the only grey (R > 120) in the scene, so the label must still mark exactly it.
  for (int y = 0; y < 64; ++y) {
    for (int x = 0; x < 64; ++x) {
      ASSERT_EQ(out.label.at<uchar>(y, x), out.rgb.at<cv::Vec3b>(y, x)[0] > 120 ? 1 : 0) << x << "," << y;
    }
  }
}

TEST(SegmentationAugmentation, RotationMarksUncoveredCornersAsNoDataAndIsSeeded) {
  const TrainingSample s = sample_of(urabench::test::synthetic_scene(64, 64, 22));
  AugmentationConfig rot = AugmentationConfig::none();
  rot.rotation = 1.0;
  rot.crop = 1.0;
  std::mt19937_64 r1(7), r2(7);
  const TrainingSample a = augment(s, 64, rot, r1), b = augment(s, 64, rot, r2);
  EXPECT_EQ(cv::norm(a.rgb, b.rgb, cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::norm(a.label, b.label, cv::NORM_INF), 0.0);
  double lo, hi;
  cv::minMaxLoc(a.label, &lo, &hi);
  EXPECT_LE(hi, 1.0);
  // Any rotation far from a multiple of 90 degrees uncovers corners; count them over many draws.
  int uncovered = 0;
  std::mt19937_64 rng(8);
  for (int i = 0; i < 10; ++i) {
    const TrainingSample r = augment(s, 64, rot, rng);
    for (int y = 0; y < 64; ++y) {
      for (int x = 0; x < 64; ++x) {
        if (r.valid.at<uchar>(y, x) == 0) {
          ++uncovered;
          ASSERT_EQ(r.rgb.at<cv::Vec3b>(y, x), cv::Vec3b(255, 255, 255));
          ASSERT_EQ(r.label.at<uchar>(y, x), 0);
        }
      }
    }
  }
  EXPECT_GT(uncovered, 0);
}

// Every architecture must be able to learn one scene by heart with the CPU recipe's loss and
// schedule. A network that cannot (a decoder that drops the low-level features, logits upsampled to
// the wrong size, a loss on the wrong channel) fails here in seconds instead of training for an hour
// to a low IoU. This is the check that tells a broken DeepLabV3+ from a starved one.
struct OverfitCase {
  const char* name;
  Architecture architecture;
  int encoder_depth;
};

class EveryArchitecture : public ::testing::TestWithParam<OverfitCase> {};

TEST_P(EveryArchitecture, OverfitsOneSceneWithTheCpuRecipesLoss) {
  const LabelledImage image = urabench::test::synthetic_scene(64, 64, 3);
  TrainConfig c = training_profile("cpu", GetParam().architecture, GetParam().encoder_depth);
  c.model.image_size = 0;
  c.model.input_size = 64;
  c.augmentation = AugmentationConfig::none();
  c.epochs = 80;  // 80 Adam steps: DeepLabV3+ reaches 0.90 after 60, 0.93 after 80; the plain U-Net 0.99
  c.samples_per_image = 4;
  c.checkpoint_every = 1000;
  c.device = "cpu";
  const fs::path d = temp_dir(std::string("overfit_") + GetParam().name);
  const TrainingReport r = train_model(c, {image}, {}, d);
  const SegmentationScores s =
      score_prediction(SegmentationModel::load(r.model_file, "cpu").predict(image.rgb), to_grid(image.label), nullptr);
  EXPECT_GT(s.iou_traversable, 0.9) << GetParam().name;
  EXPECT_LT(r.epochs.back().loss, 0.5 * r.epochs.front().loss);
  // The cosine schedule: the full rate at the start, close to zero at the end.
  EXPECT_GT(r.epochs.front().learning_rate, 0.9 * c.learning_rate);
  EXPECT_LT(r.epochs.back().learning_rate, 0.01 * c.learning_rate);
  fs::remove_all(d);
}

INSTANTIATE_TEST_SUITE_P(Segmentation, EveryArchitecture,
                         ::testing::Values(OverfitCase{"plain_unet", Architecture::unet, 0},
                                           OverfitCase{"deeplabv3plus_resnet18", Architecture::deeplabv3plus, 18},
                                           OverfitCase{"deeplabv3plus_plain", Architecture::deeplabv3plus, 0}),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(SegmentationAugmentation, RightAngleRotationTurnsImageAndLabelExactly) {
  const TrainingSample s = sample_of(urabench::test::synthetic_scene(64, 64, 23));
  AugmentationConfig turn = AugmentationConfig::none();
  turn.right_angle_rotation = 1.0;
  std::mt19937_64 rng(3);
  std::set<int> seen;
  for (int i = 0; i < 20; ++i) {
    const TrainingSample r = augment(s, 64, turn, rng);
    EXPECT_EQ(cv::countNonZero(r.valid), 64 * 64);  // nothing uncovered
    int matched = -1;
    const cv::RotateFlags turns[] = {cv::ROTATE_90_CLOCKWISE, cv::ROTATE_180, cv::ROTATE_90_COUNTERCLOCKWISE};
    for (int k = 0; k < 3; ++k) {
      cv::Mat rgb, label;
      cv::rotate(s.rgb, rgb, turns[k]);
      cv::rotate(s.label, label, turns[k]);
      if (cv::norm(rgb, r.rgb, cv::NORM_INF) == 0 && cv::norm(label, r.label, cv::NORM_INF) == 0) matched = k;
    }
    ASSERT_GE(matched, 0) << "draw " << i << " is not a right-angle turn of image and label together";
    seen.insert(matched);
  }
  EXPECT_EQ(seen.size(), 3u);
}

TEST(SegmentationAugmentation, WindowsAvoidNoDataWhenAsked) {
  // A 256 px tile whose left half is no-data (MRD training tiles are 25-83 % no-data).
  TrainingSample s = sample_of(urabench::test::synthetic_scene(256, 256, 5));
  s.valid(cv::Rect(0, 0, 128, 256)).setTo(0);
  s.rgb(cv::Rect(0, 0, 128, 256)).setTo(cv::Scalar(255, 255, 255));
  auto valid_fractions = [&](double min_valid) {
    AugmentationConfig c = AugmentationConfig::none();
    c.min_valid_fraction = min_valid;
    std::mt19937_64 rng(11);
    std::vector<double> out;
    for (int i = 0; i < 200; ++i) out.push_back(cv::countNonZero(augment(s, 64, c, rng).valid) / (64.0 * 64.0));
    return out;
  };
  const std::vector<double> anywhere = valid_fractions(0), mostly_imagery = valid_fractions(0.9);
  // A uniform 64 px window has 90 % imagery with probability 71/193; asked for it, 16 draws miss
  // with probability (122/193)^16 < 0.1 %.
  EXPECT_GT(std::count_if(anywhere.begin(), anywhere.end(), [](double v) { return v < 0.9; }), 100);
  EXPECT_GE(std::count_if(mostly_imagery.begin(), mostly_imagery.end(), [](double v) { return v >= 0.9; }), 198);
  // The pixels still agree: no-data stays white, labels stay 0/1.
  AugmentationConfig c = AugmentationConfig::none();
  c.min_valid_fraction = 0.9;
  std::mt19937_64 rng(2);
  const TrainingSample r = augment(s, 64, c, rng);
  cv::Mat white;
  cv::inRange(r.rgb, cv::Scalar(255, 255, 255), cv::Scalar(255, 255, 255), white);
  EXPECT_EQ(cv::countNonZero(white & (r.valid != 0)), 0);
}

TEST(SegmentationTraining, RecipeNamesAndBadValuesAreChecked) {
  EXPECT_EQ(parse_loss("bce_dice"), Loss::bce_dice);
  EXPECT_EQ(parse_schedule("cosine"), Schedule::cosine);
  EXPECT_THROW(parse_loss("focal"), InputError);
  EXPECT_THROW(parse_schedule("step"), InputError);
  // DeepLabV3+ on the plain encoder is valid, at output stride 8 with rates scaled to its window.
  const ModelConfig plain_deeplab = training_profile("cpu", Architecture::deeplabv3plus, 0).model;
  EXPECT_NO_THROW(validate(plain_deeplab));
  EXPECT_EQ(plain_deeplab.output_stride, 8);
  EXPECT_EQ(plain_deeplab.atrous_rates, (std::vector<int>{4, 8, 12}));
  EXPECT_THROW(validate(training_profile("cpu", Architecture::deeplabv3plus, 101).model), InputError);
  TrainConfig c = training_profile("smoke", Architecture::unet, 0);
  c.device = "cpu";
  c.loss = Loss::bce_dice;
  c.positive_weight = -1;
  const fs::path d = temp_dir("bad_recipe");
  EXPECT_THROW(train_model(c, {urabench::test::synthetic_scene(64, 64, 1)}, {}, d), InputError);
  // A plain U-Net file says what it holds, and does not load as a ResNet U-Net.
  ModelConfig plain = c.model;
  plain.base_width = 8;
  SegmentationModel::create(plain, 1, "cpu").save(d / "plain.pt");
  const SegmentationModel loaded = SegmentationModel::load(d / "plain.pt", "cpu");
  EXPECT_EQ(loaded.config().encoder_depth, 0);
  EXPECT_EQ(loaded.config().base_width, 8);
  ModelConfig resnet = plain;
  resnet.encoder_depth = 18;
  EXPECT_THROW(SegmentationModel::load_weights(d / "plain.pt", resnet, "cpu"), InputError);
  fs::remove_all(d);
}

}  // namespace
