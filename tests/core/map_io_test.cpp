#include "urabench/core/map_io.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "urabench/core/error.hpp"
#include "urabench/core/npy.hpp"

namespace urabench::core {
namespace {

namespace fs = std::filesystem;

class MapIo : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("urabench_map_io_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(MapIo, EightBitPngScalesBy255) {
  cv::Mat m(2, 3, CV_8U);
  for (int i = 0; i < 6; ++i) m.at<std::uint8_t>(i / 3, i % 3) = static_cast<std::uint8_t>(i * 51);
  cv::imwrite((dir_ / "p.png").string(), m);
  const ProbabilityGrid g = load_probability_map(dir_ / "p.png");
  ASSERT_EQ(g.width(), 3);
  ASSERT_EQ(g.height(), 2);
  for (int i = 0; i < 6; ++i) EXPECT_FLOAT_EQ(g.at(static_cast<std::size_t>(i)), static_cast<float>(i * 51) / 255.0f);
}

TEST_F(MapIo, SixteenBitPngRoundTripsThroughWriter) {
  ProbabilityGrid g(5, 4);
  for (std::size_t i = 0; i < g.size(); ++i) g.at(i) = static_cast<float>(i) / 19.0f;
  write_probability_png16(dir_ / "p16.png", g);
  const ProbabilityGrid back = load_probability_map(dir_ / "p16.png");
  ASSERT_EQ(back.width(), 5);
  for (std::size_t i = 0; i < g.size(); ++i) EXPECT_NEAR(back.at(i), g.at(i), 1.0 / 65535.0);
}

TEST_F(MapIo, Float32TiffIsReadAsIs) {
  cv::Mat m(2, 2, CV_32F);
  m.at<float>(0, 0) = 0.125f;
  m.at<float>(0, 1) = 0.5f;
  m.at<float>(1, 0) = 0.0f;
  m.at<float>(1, 1) = 1.0f;
  ASSERT_TRUE(cv::imwrite((dir_ / "p.tif").string(), m));
  const ProbabilityGrid g = load_probability_map(dir_ / "p.tif");
  EXPECT_FLOAT_EQ((g[{0, 0}]), 0.125f);
  EXPECT_FLOAT_EQ((g[{1, 1}]), 1.0f);
}

TEST_F(MapIo, NpyTwoChannelUsesChannelOne) {
  // Write an (H, W, 2) float64 file by hand: channel 0 = 1 - p, channel 1 = p.
  const std::string header = "{'descr': '<f8', 'fortran_order': False, 'shape': (1, 2, 2), }";
  std::string h = header;
  while ((10 + h.size() + 1) % 16) h.push_back(' ');
  h.push_back('\n');
  std::ofstream out(dir_ / "p.npy", std::ios::binary);
  out.write("\x93NUMPY\x01\x00", 8);
  const char len[2] = {static_cast<char>(h.size()), 0};
  out.write(len, 2);
  out.write(h.data(), static_cast<std::streamsize>(h.size()));
  const double values[4] = {0.9, 0.1, 0.3, 0.7};
  out.write(reinterpret_cast<const char*>(values), sizeof(values));
  out.close();
  const ProbabilityGrid g = load_probability_map(dir_ / "p.npy");
  ASSERT_EQ(g.width(), 2);
  ASSERT_EQ(g.height(), 1);
  EXPECT_FLOAT_EQ((g[{0, 0}]), 0.1f);
  EXPECT_FLOAT_EQ((g[{1, 0}]), 0.7f);
}

TEST_F(MapIo, NanAndOutOfRangeProbabilitiesAreRejected) {
  ProbabilityGrid g(3, 3, 0.5f);
  g[{1, 2}] = std::numeric_limits<float>::quiet_NaN();
  write_npy(dir_ / "nan.npy", g);
  try {
    load_probability_map(dir_ / "nan.npy");
    FAIL() << "NaN accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("x=1, y=2"), std::string::npos) << e.what();
  }
  g[{1, 2}] = 1.5f;
  write_npy(dir_ / "big.npy", g);
  EXPECT_THROW(load_probability_map(dir_ / "big.npy"), InputError);
}

TEST_F(MapIo, MissingCorruptAndColourFilesAreErrors) {
  EXPECT_THROW(load_probability_map(dir_ / "missing.png"), InputError);
  std::ofstream(dir_ / "corrupt.png") << "this is not a png";
  EXPECT_THROW(load_probability_map(dir_ / "corrupt.png"), InputError);
  EXPECT_THROW(load_mask(dir_ / "corrupt.png"), InputError);
  cv::Mat colour(4, 4, CV_8UC3, cv::Scalar(0, 128, 255));
  cv::imwrite((dir_ / "colour.png").string(), colour);
  EXPECT_THROW(load_probability_map(dir_ / "colour.png"), InputError);
}

TEST_F(MapIo, MaskThresholdsAtHalfScaleAndSurvivesJpegNoise) {
  cv::Mat m(40, 40, CV_8UC3, cv::Scalar(0, 0, 0));
  cv::rectangle(m, cv::Rect(10, 10, 20, 20), cv::Scalar(255, 255, 255), cv::FILLED);
  cv::imwrite((dir_ / "mask.jpg").string(), m, {cv::IMWRITE_JPEG_QUALITY, 70});
  const BinaryGrid mask = load_mask(dir_ / "mask.jpg");
  int wrong = 0;
  for (int y = 0; y < 40; ++y) {
    for (int x = 0; x < 40; ++x) {
      const bool inside = x >= 10 && x < 30 && y >= 10 && y < 30;
      wrong += (mask[{x, y}] != 0) != inside;
    }
  }
  EXPECT_EQ(wrong, 0);
}

TEST(Resample, AreaAveragingOfProbabilities) {
  ProbabilityGrid g(4, 2);
  const float v[8] = {0, 1, 0.5f, 0.5f, 1, 0, 0.25f, 0.75f};
  for (int i = 0; i < 8; ++i) g.at(static_cast<std::size_t>(i)) = v[i];
  const ProbabilityGrid r = resample_probability(g, 2, 1);
  EXPECT_NEAR((r[{0, 0}]), 0.5f, 1e-6);
  EXPECT_NEAR((r[{1, 0}]), 0.5f, 1e-6);
}

TEST(Resample, MaskMajorityAfterAreaAveraging) {
  BinaryGrid m(4, 4, 0);
  // top-left 2x2 block: 3 of 4 set -> 1; top-right: 1 of 4 -> 0; bottom-left: 2 of 4 -> 1 (>= 0.5).
  m[{0, 0}] = m[{1, 0}] = m[{0, 1}] = 1;
  m[{2, 0}] = 1;
  m[{0, 2}] = m[{1, 3}] = 1;
  const BinaryGrid r = resample_mask(m, 2, 2);
  EXPECT_EQ((r[{0, 0}]), 1);
  EXPECT_EQ((r[{1, 0}]), 0);
  EXPECT_EQ((r[{0, 1}]), 1);
  EXPECT_EQ((r[{1, 1}]), 0);
}

TEST(Resample, AspectRatioMismatchIsAnError) {
  EXPECT_NO_THROW(require_same_aspect(1024, 1024, 1500, 1500, "t"));
  EXPECT_THROW(require_same_aspect(1024, 768, 1500, 1500, "t"), InputError);
  EXPECT_THROW(resample_probability(ProbabilityGrid(2, 2), 0, 5), InputError);
}

TEST(SharedData, MrdTestLabelResamplesTo600) {
  const fs::path label = fs::path(URABENCH_SHARED_DIR) / "datasets/mrd/png/test_labels/10378780_15.png";
  if (!fs::exists(label)) GTEST_SKIP() << "../shared/datasets not present: " << label;
  const BinaryGrid full = load_mask(label);
  ASSERT_EQ(full.width(), 1500);
  std::size_t road = 0;
  for (auto v : full.values()) road += v;
  const BinaryGrid grid = resample_mask(full, 600, 600);
  std::size_t road600 = 0;
  for (auto v : grid.values()) road600 += v;
  const double f_full = static_cast<double>(road) / static_cast<double>(full.size());
  const double f_grid = static_cast<double>(road600) / static_cast<double>(grid.size());
  EXPECT_GT(f_full, 0.005);
  EXPECT_NEAR(f_grid, f_full, 0.5 * f_full);  // thin roads may thin or thicken, but stay roads
}

}  // namespace
}  // namespace urabench::core
