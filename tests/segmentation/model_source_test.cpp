// The harness's `model` probability source: the ensemble's per-pixel max, resampled to the grid,
// served from the prediction cache the second time.
#include <gtest/gtest.h>

#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "segmentation/synthetic_scene.hpp"
#include "urabench/core/error.hpp"
#include "urabench/core/map_io.hpp"
#include "urabench/datasets/probability_source.hpp"
#include "urabench/segmentation/ensemble.hpp"
#include "urabench/segmentation/model_source.hpp"
#include "urabench/segmentation/rgb_image.hpp"
#include "urabench/segmentation/segmentation_model.hpp"

namespace {

namespace fs = std::filesystem;
using namespace urabench;

TEST(ModelSource, IsTheResampledEnsembleMaxAndUsesTheCache) {
  const fs::path dir = fs::temp_directory_path() / ("urabench_model_source_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const auto scene = test::synthetic_scene(96, 96, 3);
  cv::Mat bgr;
  cv::cvtColor(scene.rgb, bgr, cv::COLOR_RGB2BGR);
  cv::imwrite((dir / "scene.png").string(), bgr);
  cv::imwrite((dir / "scene_mask.png").string(), scene.label * 255);
  std::vector<std::string> files;
  for (auto arch : {segmentation::Architecture::unet, segmentation::Architecture::deeplabv3plus}) {
    segmentation::ModelConfig c;
    c.architecture = arch;
    c.encoder_depth = 18;
    c.input_size = 64;
    files.push_back((dir / (std::string(to_string(arch)) + ".pt")).string());
    segmentation::SegmentationModel::create(c, 5, "cpu").save(files.back());
  }
  segmentation::register_model_probability_source();
  const auto source = datasets::make_probability_source(
      {{"type", "model"}, {"models", files}, {"cache", (dir / "cache").string()}, {"device", "cpu"}});
  const datasets::ImageRecord record{"folder", "test", "scene", dir / "scene.png", dir / "scene_mask.png"};
  const auto maps = source->load(record, 48, 48, 0);
  ASSERT_EQ(maps.probability.width(), 48);
  EXPECT_EQ(maps.ground_truth.width(), 48);
  EXPECT_NE(maps.source.find("model"), std::string::npos);

  // Independent recomputation: each member on its own, the max, then the same resampling.
  const auto ensemble = segmentation::Ensemble::load({files[0], files[1]}, "cpu");
  const cv::Mat rgb = segmentation::load_rgb_image(dir / "scene.png");
  std::vector<core::ProbabilityGrid> members;
  for (std::size_t m = 0; m < ensemble.size(); ++m) members.push_back(ensemble.member(m).predict(rgb));
  core::ProbabilityGrid fused = members[0];
  for (std::size_t i = 0; i < fused.size(); ++i) fused.at(i) = std::max(members[0].at(i), members[1].at(i));
  const auto expected = core::resample_probability(fused, 48, 48);
  for (std::size_t i = 0; i < expected.size(); ++i) ASSERT_NEAR(maps.probability.at(i), expected.at(i), 1e-5);

  std::size_t cached = 0;
  for (const auto& e : fs::recursive_directory_iterator(dir / "cache")) cached += e.is_regular_file();
  EXPECT_GE(cached, 2u);
  const auto again = source->load(record, 48, 48, 0);
  EXPECT_EQ(again.probability, maps.probability);

  // flips = true: the members predict with test-time flips, and the cache keeps them apart.
  const auto flipped_source = datasets::make_probability_source(
      {{"type", "model"}, {"models", files}, {"cache", (dir / "cache").string()}, {"device", "cpu"}, {"flips", true}});
  const auto flipped = flipped_source->load(record, 48, 48, 0);
  // The members' max at these test-time options, resampled to the grid as the source does.
  const auto fused_at = [&](const segmentation::TilingOptions& options) {
    core::ProbabilityGrid fused = ensemble.member(0).predict(rgb, options);
    const core::ProbabilityGrid second = ensemble.member(1).predict(rgb, options);
    for (std::size_t i = 0; i < fused.size(); ++i) fused.at(i) = std::max(fused.at(i), second.at(i));
    return core::resample_probability(fused, 48, 48);
  };
  segmentation::TilingOptions flips;
  flips.flips = true;
  const auto flipped_expected = fused_at(flips);
  for (std::size_t i = 0; i < flipped_expected.size(); ++i) {
    ASSERT_NEAR(flipped.probability.at(i), flipped_expected.at(i), 1e-5);
  }
  EXPECT_NE(flipped.probability, maps.probability);
  // transposes = true (flips implied): all eight symmetries, again kept apart in the cache.
  const auto symmetric = datasets::make_probability_source(
      {{"type", "model"}, {"models", files}, {"cache", (dir / "cache").string()}, {"device", "cpu"}, {"transposes", true}})
                             ->load(record, 48, 48, 0);
  segmentation::TilingOptions eight;
  eight.flips = eight.transposes = true;
  const auto eight_expected = fused_at(eight);
  for (std::size_t i = 0; i < eight_expected.size(); ++i) {
    ASSERT_NEAR(symmetric.probability.at(i), eight_expected.at(i), 1e-5);
  }
  EXPECT_NE(symmetric.probability, flipped.probability);
  EXPECT_THROW(datasets::make_probability_source({{"type", "model"}, {"models", files}, {"flips", 1}}), core::InputError);
  EXPECT_THROW(datasets::make_probability_source({{"type", "model"}, {"models", files}, {"transposes", "yes"}}),
               core::InputError);

  EXPECT_THROW(datasets::make_probability_source({{"type", "model"}}), core::InputError);
  EXPECT_THROW(datasets::make_probability_source({{"type", "model"}, {"models", {(dir / "missing.pt").string()}}}),
               core::InputError);
  EXPECT_THROW(datasets::make_probability_source({{"type", "model"}, {"models", files}, {"colour", 1}}),
               core::InputError);
  fs::remove_all(dir);
}

}  // namespace
