// MRD folder listing, the prediction cache, and scoring of prediction folders.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>

#include "urabench/core/error.hpp"
#include "urabench/core/map_io.hpp"
#include "urabench/core/npy.hpp"
#include "urabench/segmentation/batch_prediction.hpp"
#include "urabench/segmentation/mrd_split.hpp"
#include "urabench/segmentation/prediction_cache.hpp"

namespace {

namespace fs = std::filesystem;
using urabench::core::BinaryGrid;
using urabench::core::InputError;
using urabench::core::ProbabilityGrid;
using namespace urabench::segmentation;

class TempDir : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("urabench_seg_data_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST(MrdSplit, ListsTheSharedSamples) {
  const fs::path root = fs::path(URABENCH_SHARED_DIR) / "datasets";
  if (!fs::is_directory(root / "mrd")) GTEST_SKIP() << "no shared MRD samples";
  const SplitListing train = list_mrd_split(root, "train");
  EXPECT_EQ(train.pairs.size(), 56u);  // SOURCES.md: 4 PNG + 52 JPEG images
  std::size_t jpg = 0;
  for (const auto& p : train.pairs) jpg += p.image.extension() == ".jpg";
  EXPECT_EQ(jpg, 52u);
  const SplitListing test = list_mrd_split(root, "test");
  EXPECT_EQ(test.pairs.size(), 48u);
  EXPECT_EQ(test.missing_image, std::vector<std::string>{"18178780_15"});
  EXPECT_TRUE(std::is_sorted(test.pairs.begin(), test.pairs.end(),
                             [](const auto& a, const auto& b) { return a.stem < b.stem; }));
  EXPECT_THROW(list_mrd_split(root, "nosuchsplit"), InputError);
}

TEST_F(TempDir, PredictionCacheIsKeyedByContent) {
  std::ofstream(dir_ / "a.bin") << "model A";
  std::ofstream(dir_ / "b.bin") << "model B";
  EXPECT_NE(file_hash(dir_ / "a.bin"), file_hash(dir_ / "b.bin"));
  EXPECT_EQ(file_hash(dir_ / "a.bin"), file_hash(dir_ / "a.bin"));
  EXPECT_THROW(file_hash(dir_ / "none.bin"), InputError);
  const std::string k1 = PredictionCache::key("m", "i", "o"), k2 = PredictionCache::key("m", "j", "o");
  EXPECT_NE(k1, k2);
  const PredictionCache cache(dir_ / "cache");
  EXPECT_FALSE(cache.find(k1).has_value());
  ProbabilityGrid p(5, 4, 0.25f);
  p[{1, 2}] = 0.75f;
  cache.store(k1, p);
  ASSERT_TRUE(cache.find(k1).has_value());
  EXPECT_EQ(*cache.find(k1), p);
  EXPECT_FALSE(cache.find(k2).has_value());
}

// A fake MRD test split: 8x8 RGB images with a white no-data column, 16x16 labels.
TEST_F(TempDir, PredictionFoldersAreScoredAgainstResizedLabelsWithoutNoData) {
  const fs::path images = dir_ / "mrd" / "png" / "test", labels = dir_ / "mrd" / "png" / "test_labels";
  fs::create_directories(images);
  fs::create_directories(labels);
  cv::Mat bgr(8, 8, CV_8UC3, cv::Scalar(40, 90, 60));
  bgr.col(7).setTo(cv::Scalar(255, 255, 255));
  cv::Mat label = cv::Mat::zeros(16, 16, CV_8U);
  label(cv::Rect(0, 0, 8, 16)).setTo(255);  // left half traversable
  for (const char* stem : {"a", "b"}) {
    cv::imwrite((images / (std::string(stem) + ".png")).string(), bgr);
    cv::imwrite((labels / (std::string(stem) + ".png")).string(), label);
  }
  // Predicted: traversable on columns 0..4 and on the no-data column 7.
  ProbabilityGrid p(8, 8, 0.0f);
  for (int y = 0; y < 8; ++y) {
    for (int x : {0, 1, 2, 3, 4, 7}) p[{x, y}] = 1.0f;
  }
  fs::create_directories(dir_ / "pred" / "unet");
  urabench::core::write_npy(dir_ / "pred" / "unet" / "a.npy", p);
  const SplitListing split = list_mrd_split(dir_, "test");
  EXPECT_THROW(evaluate_prediction_folders(dir_ / "pred", split), InputError);  // b.npy missing
  urabench::core::write_npy(dir_ / "pred" / "unet" / "b.npy", p);
  const auto scores = evaluate_prediction_folders(dir_ / "pred", split);
  ASSERT_EQ(scores.size(), 1u);
  EXPECT_EQ(scores[0].model, "unet");
  ASSERT_EQ(scores[0].per_image.size(), 2u);
  const SegmentationScores& s = scores[0].per_image[0].second;
  // Valid: columns 0..6 (56 px). Label (halved): columns 0..3. TP 32, FP 8 (column 4), FN 0.
  EXPECT_EQ(s.pixels, 56u);
  EXPECT_DOUBLE_EQ(s.iou_traversable, 32.0 / 40.0);
  EXPECT_DOUBLE_EQ(s.recall, 1.0);
  EXPECT_DOUBLE_EQ(s.iou_background, 16.0 / 24.0);
}

TEST_F(TempDir, ListImagesFindsImagesOnly) {
  cv::imwrite((dir_ / "b.png").string(), cv::Mat(4, 4, CV_8UC3, cv::Scalar(1, 2, 3)));
  cv::imwrite((dir_ / "a.jpg").string(), cv::Mat(4, 4, CV_8UC3, cv::Scalar(1, 2, 3)));
  std::ofstream(dir_ / "notes.txt") << "x";
  const auto files = list_images(dir_);
  ASSERT_EQ(files.size(), 2u);
  EXPECT_EQ(files[0].filename(), "a.jpg");
  EXPECT_THROW(list_images(dir_ / "none"), InputError);
}

}  // namespace
