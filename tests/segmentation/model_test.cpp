// Networks, model files, the ensemble and bad input, through the LibTorch-free interface.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>

#include "segmentation/synthetic_scene.hpp"
#include "urabench/core/error.hpp"
#include "urabench/segmentation/ensemble.hpp"
#include "urabench/segmentation/rgb_image.hpp"
#include "urabench/segmentation/segmentation_model.hpp"

namespace {

namespace fs = std::filesystem;
using urabench::core::InputError;
using urabench::core::ProbabilityGrid;
using namespace urabench::segmentation;

ModelConfig small(Architecture a, int depth = 18) {
  ModelConfig c;
  c.architecture = a;
  c.encoder_depth = depth;
  c.input_size = 64;
  return c;
}

class ModelFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("urabench_seg_model_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST(SegmentationNetworks, EveryArchitectureAndEncoderGivesProbabilitiesAtImageSize) {
  const cv::Mat rgb = urabench::test::synthetic_scene(70, 50, 3).rgb;  // not a multiple of 32
  for (Architecture a : {Architecture::unet, Architecture::deeplabv3plus}) {
    for (int depth : {18, 34, 50}) {
      const SegmentationModel m = SegmentationModel::create(small(a, depth), 1, "cpu");
      const ProbabilityGrid p = m.predict(rgb);
      ASSERT_EQ(p.width(), 70);
      ASSERT_EQ(p.height(), 50);
      for (float v : p.values()) ASSERT_TRUE(v >= 0.0f && v <= 1.0f);
    }
  }
}

TEST(SegmentationNetworks, SameSeedSameWeights) {
  const cv::Mat rgb = urabench::test::synthetic_scene(64, 64, 4).rgb;
  const auto a = SegmentationModel::create(small(Architecture::unet), 7, "cpu").predict(rgb);
  const auto b = SegmentationModel::create(small(Architecture::unet), 7, "cpu").predict(rgb);
  const auto c = SegmentationModel::create(small(Architecture::unet), 8, "cpu").predict(rgb);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
}

TEST_F(ModelFiles, SaveThenLoadGivesIdenticalOutputs) {
  const cv::Mat rgb = urabench::test::synthetic_scene(96, 80, 5).rgb;
  for (Architecture a : {Architecture::unet, Architecture::deeplabv3plus}) {
    ModelConfig c = small(a);
    c.atrous_rates = {2, 4, 6};
    c.image_size = 128;
    const SegmentationModel m = SegmentationModel::create(c, 3, "cpu");
    const fs::path file = dir_ / "m.pt";
    m.save(file);
    const SegmentationModel loaded = SegmentationModel::load(file, "cpu");
    EXPECT_EQ(loaded.config(), c);
    EXPECT_EQ(loaded.parameter_count(), m.parameter_count());
    EXPECT_EQ(loaded.predict(rgb), m.predict(rgb));
  }
}

TEST_F(ModelFiles, AFileOfAnotherArchitectureIsAnInputError) {
  const fs::path file = dir_ / "deeplab.pt";
  SegmentationModel::create(small(Architecture::deeplabv3plus), 1, "cpu").save(file);
  EXPECT_THROW(SegmentationModel::load(file, small(Architecture::unet), "cpu"), InputError);
  EXPECT_THROW(SegmentationModel::load_weights(file, small(Architecture::unet), "cpu"), InputError);
  // Same architecture, other encoder: ResNet-34 has more blocks, ResNet-50 other shapes.
  const fs::path unet18 = dir_ / "unet18.pt";
  SegmentationModel::create(small(Architecture::unet, 18), 1, "cpu").save(unet18);
  EXPECT_THROW(SegmentationModel::load_weights(unet18, small(Architecture::unet, 34), "cpu"), InputError);
  EXPECT_THROW(SegmentationModel::load_weights(unet18, small(Architecture::unet, 50), "cpu"), InputError);
  EXPECT_NO_THROW(SegmentationModel::load_weights(unet18, small(Architecture::unet, 18), "cpu"));
}

TEST_F(ModelFiles, MissingOrGarbageModelFilesAreInputErrors) {
  EXPECT_THROW(SegmentationModel::load(dir_ / "none.pt", "cpu"), InputError);
  std::ofstream(dir_ / "garbage.pt") << "not a model";
  EXPECT_THROW(SegmentationModel::load(dir_ / "garbage.pt", "cpu"), InputError);
  EXPECT_THROW(Ensemble::load({dir_ / "garbage.pt"}, "cpu"), InputError);
  EXPECT_THROW(SegmentationModel::create(small(Architecture::unet), 1, "cuda:99"), InputError);
  SegmentationModel m = SegmentationModel::create(small(Architecture::unet), 1, "cpu");
  EXPECT_THROW(m.import_encoder_weights(dir_ / "none.pt"), InputError);
  EXPECT_THROW(m.import_encoder_weights(dir_ / "garbage.pt"), InputError);
}

TEST(SegmentationEnsemble, WithoutMembersIsAnInputError) {
  const cv::Mat rgb = urabench::test::synthetic_scene(64, 64, 9).rgb;
  EXPECT_THROW(predict_probability(Ensemble{}, rgb), InputError);
  EXPECT_THROW(fuse_max({}), InputError);
  EXPECT_THROW(fuse_max({ProbabilityGrid(2, 2), ProbabilityGrid(3, 2)}), InputError);
}

TEST_F(ModelFiles, BadImagesAreInputErrors) {
  std::ofstream(dir_ / "broken.png") << "\x89PNG but not really";
  EXPECT_THROW(load_rgb_image(dir_ / "broken.png"), InputError);
  EXPECT_THROW(load_rgb_image(dir_ / "absent.png"), InputError);
  const cv::Mat gray(40, 40, CV_8U, cv::Scalar(100));
  ASSERT_TRUE(cv::imwrite((dir_ / "gray.png").string(), gray));
  EXPECT_THROW(load_rgb_image(dir_ / "gray.png"), InputError);
  const SegmentationModel m = SegmentationModel::create(small(Architecture::unet), 1, "cpu");
  EXPECT_THROW(m.predict(gray), InputError);
  EXPECT_THROW(m.predict(cv::Mat()), InputError);
  cv::Mat rgb = urabench::test::synthetic_scene(40, 40, 1).rgb;
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  ASSERT_TRUE(cv::imwrite((dir_ / "ok.png").string(), bgr));
  EXPECT_EQ(cv::norm(load_rgb_image(dir_ / "ok.png"), rgb, cv::NORM_INF), 0.0);  // loads as RGB
}

TEST(SegmentationNetworks, ImagesSmallerThanTheTotalStrideAreInputErrors) {
  const SegmentationModel m = SegmentationModel::create(small(Architecture::unet), 1, "cpu");
  for (const auto& [w, h] : {std::pair{31, 64}, std::pair{64, 31}, std::pair{1, 1}}) {
    const cv::Mat rgb = urabench::test::synthetic_scene(w, h, 2).rgb;
    try {
      (void)m.predict(rgb);
      ADD_FAILURE() << w << "x" << h << " was predicted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("too small"), std::string::npos) << e.what();
    }
  }
  const ProbabilityGrid p = m.predict(urabench::test::synthetic_scene(kMinImageSide, kMinImageSide, 2).rgb);
  EXPECT_EQ(p.width(), kMinImageSide);
}

TEST(SegmentationConfig, BadConfigsAreInputErrors) {
  EXPECT_THROW(parse_architecture("segnet"), InputError);
  EXPECT_THROW(parse_encoder("resnet101"), InputError);
  ModelConfig c = small(Architecture::unet);
  c.input_size = 100;
  EXPECT_THROW(validate(c), InputError);
  EXPECT_THROW(model_config_from_json("{\"architecture\": \"unet\"}", "x"), InputError);
  const ModelConfig d = small(Architecture::deeplabv3plus, 50);
  EXPECT_EQ(model_config_from_json(to_json(d), "x"), d);
}

}  // namespace
