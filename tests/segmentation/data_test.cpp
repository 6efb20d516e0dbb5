// MRD folder listing, the prediction cache, and scoring of prediction folders.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "urabench/core/error.hpp"
#include "urabench/core/map_io.hpp"
#include "urabench/core/npy.hpp"
#include "urabench/segmentation/batch_prediction.hpp"
#include "urabench/segmentation/mrd_split.hpp"
#include "urabench/segmentation/prediction_cache.hpp"
#include "urabench/segmentation/road_label_check.hpp"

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

TEST(RoadLabelCheck, RoadNetworksPassAndBuildingFootprintsAreNamed) {
  cv::Mat roads = cv::Mat::zeros(600, 600, CV_8U);
  cv::line(roads, {0, 100}, {599, 180}, 255, 7);
  cv::line(roads, {300, 0}, {320, 599}, 255, 7);
  cv::circle(roads, {450, 450}, 80, 255, 6);
  EXPECT_FALSE(road_label_problem(roads).has_value());
  EXPECT_LE(label_shape(roads).components, 3);
  EXPECT_LT(label_shape(roads).thick_fraction, 0.05);  // 7 px lines survive a 9 px erosion only where they cross
  cv::Mat buildings = cv::Mat::zeros(600, 600, CV_8U);
  for (int y = 10; y < 590; y += 30) {
    for (int x = 10; x < 590; x += 30) cv::rectangle(buildings, cv::Rect(x, y, 16, 12), 255, cv::FILLED);
  }
  const auto why = road_label_problem(buildings);
  ASSERT_TRUE(why.has_value());
  EXPECT_NE(why->find("400 separate pieces"), std::string::npos) << *why;
  EXPECT_FALSE(road_label_problem(cv::Mat::zeros(10, 10, CV_8U)).has_value());  // an empty tile is no building map
}

// In the data root, 17 MRD training labels are building footprints (checked by eye on overlays of
// three of them); every test label is a road map.
TEST(RoadLabelCheck, FindsTheBuildingLabelsAmongTheSharedMrdTrainingPairs) {
  const fs::path root = fs::path(URABENCH_SHARED_DIR) / "datasets";
  if (!fs::is_directory(root / "mrd")) GTEST_SKIP() << "no shared MRD samples";
  std::vector<std::string> flagged;
  for (const auto& p : list_mrd_split(root, "train").pairs) {
    if (road_label_problem(cv::imread(p.label.string(), cv::IMREAD_GRAYSCALE))) flagged.push_back(p.stem);
  }
  EXPECT_EQ(flagged.size(), 17u);
  for (const char* stem : {"23429035_15", "23579140_15", "23129065_15", "23878945_15"}) {
    EXPECT_NE(std::find(flagged.begin(), flagged.end(), stem), flagged.end()) << stem;
  }
  for (const char* stem : {"10078735_15", "23279050_15", "26129290_15"}) {  // dense city roads and rural ones
    EXPECT_EQ(std::find(flagged.begin(), flagged.end(), stem), flagged.end()) << stem;
  }
  for (const auto& entry : fs::directory_iterator(root / "mrd" / "png" / "test_labels")) {
    EXPECT_FALSE(road_label_problem(cv::imread(entry.path().string(), cv::IMREAD_GRAYSCALE)).has_value()) << entry.path();
  }
}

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
