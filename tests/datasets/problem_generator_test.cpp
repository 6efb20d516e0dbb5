// The problem generator's rules, checked on every generated problem with the Dijkstra oracle.
#include <gtest/gtest.h>

#include <cmath>

#include "support/oracles.hpp"
#include "urabench/core/error.hpp"
#include "urabench/datasets/components.hpp"
#include "urabench/datasets/problem_generator.hpp"
#include "urabench/datasets/synthetic.hpp"

namespace {

namespace ds = urabench::datasets;
using urabench::core::BinaryGrid;

void expect_rules(const std::vector<ds::Problem>& problems, const BinaryGrid& mask, const ds::ImageRecord& r) {
  const double min_d = std::min(mask.width(), mask.height()) / 3.0;
  for (std::size_t i = 0; i < problems.size(); ++i) {
    const auto& p = problems[i];
    EXPECT_EQ(p.id, static_cast<int>(i));
    EXPECT_EQ(p.image, r.stem);
    EXPECT_EQ(p.dataset, r.dataset);
    EXPECT_EQ(p.grid_width, mask.width());
    EXPECT_EQ(p.grid_height, mask.height());
    ASSERT_TRUE(mask.contains(p.start) && mask.contains(p.goal));
    EXPECT_EQ(mask[p.start], 1);
    EXPECT_EQ(mask[p.goal], 1);
    EXPECT_GE(std::hypot(p.start.x - p.goal.x, p.start.y - p.goal.y), min_d);
    const auto oracle = urabench::testing::dijkstra_oracle(
        mask.width(), mask.height(), p.start.x, p.start.y, [&](int x, int y) { return mask[{x, y}] != 0; },
        [](int, int, int, int) { return 1.0; });
    EXPECT_TRUE(std::isfinite(oracle.distance[mask.index(p.goal)])) << r.stem << " problem " << p.id;
  }
}

bool same(const std::vector<ds::Problem>& a, const std::vector<ds::Problem>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i].start != b[i].start || a[i].goal != b[i].goal) return false;
  }
  return true;
}

TEST(ProblemGenerator, RulesHoldOnSyntheticScenes) {
  for (std::uint64_t seed = 0; seed < 4; ++seed) {
    const auto scene = ds::generate_scene(seed, 240, 240);
    const ds::ImageRecord r{"synthetic", "test", ds::synthetic_stem(seed), {}, {}};
    const auto problems = ds::generate_problems(r, scene.mask, {.per_image = 6, .seed = 9});
    EXPECT_EQ(problems.size(), 6u);
    expect_rules(problems, scene.mask, r);
  }
}

TEST(ProblemGenerator, RulesHoldOnFragmentedRandomMaps) {
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    const auto mask = urabench::core::threshold(urabench::testing::random_probability_map(120, 90, seed, 2), 0.5f);
    const ds::ImageRecord r{"random", "test", "map" + std::to_string(seed), {}, {}};
    expect_rules(ds::generate_problems(r, mask, {.per_image = 5, .seed = seed}), mask, r);
  }
}

TEST(ProblemGenerator, DeterministicForTheSeedAndTheImage) {
  const auto scene = ds::generate_scene(1, 200, 200);
  const ds::ImageRecord a{"synthetic", "test", "synthetic-001", {}, {}}, b{"synthetic", "test", "other", {}, {}};
  const auto p1 = ds::generate_problems(a, scene.mask, {.per_image = 4, .seed = 3});
  EXPECT_TRUE(same(p1, ds::generate_problems(a, scene.mask, {.per_image = 4, .seed = 3})));
  EXPECT_FALSE(same(p1, ds::generate_problems(a, scene.mask, {.per_image = 4, .seed = 4})));
  EXPECT_FALSE(same(p1, ds::generate_problems(b, scene.mask, {.per_image = 4, .seed = 3})));
}

TEST(ProblemGenerator, ImagesWithoutAQualifyingPairGiveNone) {
  const ds::ImageRecord r{"x", "test", "x", {}, {}};
  EXPECT_TRUE(ds::generate_problems(r, BinaryGrid(90, 90, 0), {}).empty());
  BinaryGrid blob(90, 90, 0);  // one component 20 cells wide: shorter than 90 / 3
  for (int y = 10; y < 30; ++y) {
    for (int x = 10; x < 30; ++x) blob[{x, y}] = 1;
  }
  EXPECT_TRUE(ds::generate_problems(r, blob, {}).empty());
  BinaryGrid apart(90, 90, 0);  // two far-apart short lines: far enough, but never connected
  for (int y = 0; y < 20; ++y) apart[{5, y}] = apart[{85, 89 - y}] = 1;
  EXPECT_TRUE(ds::generate_problems(r, apart, {}).empty());
  EXPECT_THROW(ds::generate_problems(r, apart, {.per_image = 0}), urabench::core::InputError);
}

TEST(Components, LabelsAndSnapsAgreeWithBruteForce) {
  const auto mask = urabench::core::threshold(urabench::testing::random_probability_map(40, 30, 7, 1), 0.55f);
  const auto comps = ds::label_components(mask);
  for (std::size_t i = 0; i < mask.size(); i += 37) {
    if (!mask.at(i)) {
      EXPECT_EQ(comps.label.at(i), 0);
      continue;
    }
    const auto c = mask.cell(i);
    const auto oracle = urabench::testing::dijkstra_oracle(
        40, 30, c.x, c.y, [&](int x, int y) { return mask[{x, y}] != 0; }, [](int, int, int, int) { return 1.0; });
    for (std::size_t j = 0; j < mask.size(); ++j) {
      if (mask.at(j)) {
        ASSERT_EQ(std::isfinite(oracle.distance[j]), comps.label.at(j) == comps.label.at(i));
      }
    }
  }
  for (int y = -3; y < 33; y += 4) {
    for (int x = -3; x < 43; x += 5) {
      double best = 1e9;
      for (std::size_t j = 0; j < mask.size(); ++j) {
        if (mask.at(j)) best = std::min(best, std::hypot(mask.cell(j).x - x, mask.cell(j).y - y));
      }
      const auto s = ds::snap_to_traversable(mask, {x, y});
      ASSERT_TRUE(s.has_value());
      EXPECT_DOUBLE_EQ(s->distance, best);
      EXPECT_EQ(mask[s->cell], 1);
    }
  }
  EXPECT_FALSE(ds::snap_to_traversable(BinaryGrid(5, 5, 0), {2, 2}).has_value());
}

}  // namespace
