// The synthetic scene generator: determinism, a connected road network, and the synth round trip.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include "shared_data.hpp"
#include "support/oracles.hpp"
#include "urabench/core/error.hpp"
#include "urabench/core/map_io.hpp"
#include "urabench/datasets/components.hpp"
#include "urabench/datasets/scene.hpp"
#include "urabench/datasets/synthetic.hpp"

namespace {

namespace ds = urabench::datasets;
using urabench::core::BinaryGrid;

bool same_image(const cv::Mat& a, const cv::Mat& b) {
  return a.size() == b.size() && a.type() == b.type() && cv::norm(a, b, cv::NORM_INF) == 0.0;
}

double fraction(const BinaryGrid& m) {
  double n = 0;
  for (auto v : m.values()) n += v;
  return n / static_cast<double>(m.size());
}

TEST(Synthetic, DeterministicPerSeedAndDifferentAcrossSeeds) {
  const auto a = ds::generate_scene(5, 300, 200), b = ds::generate_scene(5, 300, 200), c = ds::generate_scene(6, 300, 200);
  EXPECT_EQ(a.rgb.cols, 300);
  EXPECT_EQ(a.rgb.rows, 200);
  EXPECT_EQ(a.rgb.type(), CV_8UC3);
  EXPECT_EQ(a.mask.width(), 300);
  EXPECT_TRUE(same_image(a.rgb, b.rgb));
  EXPECT_EQ(a.mask, b.mask);
  EXPECT_FALSE(same_image(a.rgb, c.rgb));
  EXPECT_NE(a.mask, c.mask);
}

TEST(Synthetic, SizesAreCheckedAndOddSizesWork) {
  EXPECT_THROW(ds::generate_scene(1, 15, 100), urabench::core::InputError);
  EXPECT_THROW(ds::generate_scene(1, 100, 20001), urabench::core::InputError);
  for (auto [w, h] : {std::pair{16, 16}, std::pair{257, 193}, std::pair{90, 400}}) {
    const auto s = ds::generate_scene(3, w, h);
    EXPECT_EQ(s.mask.width(), w);
    EXPECT_EQ(s.mask.height(), h);
    EXPECT_GT(fraction(s.mask), 0.0);
  }
}

// The road network is one component spanning the scene edge to edge, and most of the traversable
// area hangs on it; checked against the independent Dijkstra oracle.
TEST(Synthetic, MaskHasAConnectedNetworkCoveringAPlausibleFraction) {
  for (std::uint64_t seed = 0; seed < 6; ++seed) {
    const auto s = ds::generate_scene(seed, 400, 400);
    const double f = fraction(s.mask);
    EXPECT_GT(f, 0.03) << "seed " << seed;
    EXPECT_LT(f, 0.6) << "seed " << seed;
    const auto comps = ds::label_components(s.mask);
    std::vector<std::size_t> sizes(static_cast<std::size_t>(comps.count) + 1, 0);
    for (int l : comps.label.values()) ++sizes[static_cast<std::size_t>(l)];
    sizes[0] = 0;
    const auto largest = static_cast<int>(std::max_element(sizes.begin(), sizes.end()) - sizes.begin());
    std::size_t first = 0;
    while (comps.label.at(first) != largest) ++first;
    const auto start = s.mask.cell(first);
    const auto oracle = urabench::testing::dijkstra_oracle(
        400, 400, start.x, start.y, [&](int x, int y) { return s.mask[{x, y}] != 0; },
        [](int, int, int, int) { return 1.0; });
    std::size_t reached = 0;
    bool left = false, right = false, top = false, bottom = false;
    for (std::size_t i = 0; i < oracle.distance.size(); ++i) {
      if (!std::isfinite(oracle.distance[i])) continue;
      ++reached;
      const auto c = s.mask.cell(i);
      left |= c.x == 0, right |= c.x == 399, top |= c.y == 0, bottom |= c.y == 399;
    }
    EXPECT_EQ(reached, sizes[static_cast<std::size_t>(largest)]) << "seed " << seed;
    EXPECT_GT(static_cast<double>(reached), 0.7 * f * 400 * 400) << "seed " << seed;
    EXPECT_TRUE((left && right) || (top && bottom)) << "seed " << seed << ": the network does not cross the scene";
  }
}

TEST(Synthetic, ImageSeparatesTheClassesEnoughToLearn) {
  const auto s = ds::generate_scene(2, 300, 300);
  cv::Scalar mean, sd;
  cv::meanStdDev(s.rgb, mean, sd);
  EXPECT_GT(sd[1], 10.0);
  cv::Mat mask = urabench::core::to_mat(s.mask);
  const cv::Scalar on = cv::mean(s.rgb, mask), off = cv::mean(s.rgb, mask == 0);
  EXPECT_GT(std::abs(on[0] - off[0]) + std::abs(on[1] - off[1]) + std::abs(on[2] - off[2]), 30.0);
}

TEST(Synthetic, ListedScenesAreTheSeededScenes) {
  const auto records = ds::list_synthetic();
  ASSERT_EQ(records.size(), 12u);
  EXPECT_EQ(records.front().stem, "synthetic-000");
  EXPECT_EQ(records.back().stem, "synthetic-011");
  EXPECT_EQ(ds::list_synthetic(3).size(), 3u);
  EXPECT_EQ(ds::synthetic_seed("synthetic-011"), 11u);
  EXPECT_THROW(ds::synthetic_seed("synthetic-"), urabench::core::InputError);
  EXPECT_THROW(ds::synthetic_seed("synthetic-1x"), urabench::core::InputError);
  EXPECT_THROW(ds::synthetic_seed("aerial01"), urabench::core::InputError);
  const auto scene = ds::generate_scene(4, ds::kSyntheticSceneSide, ds::kSyntheticSceneSide);
  EXPECT_EQ(ds::load_label(records[4]), scene.mask);
  EXPECT_TRUE(same_image(ds::load_image(records[4]), scene.rgb));
  EXPECT_EQ(ds::load_ground_truth(records[4], 300, 300), urabench::core::resample_mask(scene.mask, 300, 300));
}

TEST(Synthetic, WrittenScenesReadBackThroughTheGenericLoader) {
  urabench::testing::TempDir dir("synth_roundtrip");
  ds::write_synthetic_dataset(dir.path(), 3, 128, 96, 40);
  const auto records = ds::list_image_folder(dir.path(), "synth");
  ASSERT_EQ(records.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    const auto seed = 40 + i;
    EXPECT_EQ(records[i].stem, ds::synthetic_stem(seed));
    const auto scene = ds::generate_scene(seed, 128, 96);
    EXPECT_EQ(ds::load_ground_truth(records[i], 128, 96), scene.mask);
    EXPECT_TRUE(same_image(ds::load_image(records[i]), scene.rgb));
  }
}

}  // namespace
