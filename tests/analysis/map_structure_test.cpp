// Map structure (connectivity, gaps along centre lines, false-positive blobs) on hand-drawn maps
// whose answers are counted by hand.
#include <gtest/gtest.h>

#include <algorithm>

#include "urabench/analysis/map_structure.hpp"
#include "urabench/core/error.hpp"

namespace {

using urabench::analysis::MapStructure;
using urabench::analysis::measure_map_structure;
using urabench::analysis::summarise;
using urabench::analysis::thin_to_centre_lines;
using urabench::core::BinaryGrid;
using urabench::core::Cell;
using urabench::core::ProbabilityGrid;

// A horizontal road of `width` rows centred on row 20 of a 60x41 map.
BinaryGrid road(int width) {
  BinaryGrid g(60, 41);
  for (int y = 20 - width / 2; y < 20 - width / 2 + width; ++y) {
    for (int x = 0; x < 60; ++x) g[{x, y}] = 1;
  }
  return g;
}

ProbabilityGrid prediction_of(const BinaryGrid& truth, float on, float off) {
  ProbabilityGrid p(truth.width(), truth.height());
  for (std::size_t i = 0; i < truth.size(); ++i) p.at(i) = truth.at(i) ? on : off;
  return p;
}

TEST(MapStructure, ThinningLeavesOneCellWideLinesOfTheRoadsLength) {
  const BinaryGrid centre = thin_to_centre_lines(road(7));
  std::size_t cells = 0;
  for (int x = 0; x < 60; ++x) {
    int in_column = 0;
    for (int y = 0; y < 41; ++y) in_column += centre[{x, y}];
    EXPECT_LE(in_column, 1) << "column " << x;
    cells += static_cast<std::size_t>(in_column);
  }
  // Zhang-Suen erodes a bar's ends by about half its width: most of its 60 columns stay.
  EXPECT_GE(cells, 50u);
  EXPECT_LE(cells, 60u);
  // A single cell and an empty map are left as they are.
  BinaryGrid dot(5, 5);
  dot[{2, 2}] = 1;
  const BinaryGrid kept = thin_to_centre_lines(dot);
  for (std::size_t i = 0; i < dot.size(); ++i) EXPECT_EQ(kept.at(i), dot.at(i)) << i;
}

TEST(MapStructure, AGapAcrossTheRoadCutsItsProblemAtOneHalfButNotAtThreeTenths) {
  const BinaryGrid truth = road(5);
  ProbabilityGrid p = prediction_of(truth, 0.9f, 0.1f);
  for (int y = 0; y < 41; ++y) {
    for (int x = 30; x < 37; ++x) p[{x, y}] = truth[{x, y}] ? 0.4f : 0.1f;  // 7 columns below 0.5, above 0.3
  }
  const std::vector<std::pair<Cell, Cell>> problems = {{{2, 20}, {57, 20}}, {{2, 20}, {20, 20}}};
  const MapStructure s = measure_map_structure(p, truth, problems);
  EXPECT_EQ(s.problems, 2u);
  EXPECT_EQ(s.connected_at_05, 1u);  // only the problem left of the gap
  EXPECT_EQ(s.connected_at_03, 2u);
  ASSERT_EQ(s.gap_lengths.size(), 1u);
  EXPECT_EQ(s.gap_lengths[0], 7);
  EXPECT_TRUE(s.false_positive_sizes.empty());
  EXPECT_EQ(s.background_cells, 60u * 41u - 60u * 5u);
}

TEST(MapStructure, FalsePositiveBlobsAreCountedBySize) {
  const BinaryGrid truth = road(3);
  ProbabilityGrid p = prediction_of(truth, 0.8f, 0.2f);
  for (int y = 2; y < 5; ++y) {
    for (int x = 2; x < 5; ++x) p[{x, y}] = 0.7f;  // a 3x3 blob
  }
  p[{50, 35}] = 0.6f;  // a one-cell speck
  // Touching the road: only its cells off the ground truth count, as one blob of 4.
  for (int x = 10; x < 14; ++x) p[{x, 22}] = 0.9f;
  const MapStructure s = measure_map_structure(p, truth, {});
  std::vector<int> sizes = s.false_positive_sizes;
  std::sort(sizes.begin(), sizes.end());
  EXPECT_EQ(sizes, (std::vector<int>{1, 4, 9}));
  EXPECT_TRUE(s.gap_lengths.empty());
  // A start or goal on a blocked cell counts as passable for `connected`, not for `solvable`.
  const MapStructure one = measure_map_structure(p, truth, {{{0, 20}, {3, 3}}});
  EXPECT_EQ(one.connected_at_05, 0u);  // the blob is not joined to the road
  const MapStructure two = measure_map_structure(p, truth, {{{3, 3}, {4, 2}}});
  EXPECT_EQ(two.connected_at_05, 1u);
  EXPECT_EQ(two.solvable_at_05, 1u);
  const MapStructure blocked_goal = measure_map_structure(p, truth, {{{3, 3}, {5, 3}}});  // (5, 3) is at 0.2
  EXPECT_EQ(blocked_goal.connected_at_05, 1u);
  EXPECT_EQ(blocked_goal.solvable_at_05, 0u);
  EXPECT_EQ(blocked_goal.solvable_at_03, 0u);
}

TEST(MapStructure, SummariesPoolImagesAndQuantilesAreNearestRank) {
  MapStructure a, b;
  a.problems = 3, a.connected_at_05 = 1, a.connected_at_03 = 3, a.solvable_at_05 = 0, a.solvable_at_03 = 2;
  a.centre_line_cells = 400, a.gap_lengths = {1, 2, 3};
  a.background_cells = 50000, a.false_positive_sizes = {10};
  b.problems = 1, b.connected_at_05 = 1, b.connected_at_03 = 1, b.solvable_at_05 = 1, b.solvable_at_03 = 1;
  b.centre_line_cells = 600, b.gap_lengths = {4, 100};
  b.background_cells = 50000, b.false_positive_sizes = {20, 30};
  const auto s = summarise({a, b});
  EXPECT_EQ(s.images, 2u);
  EXPECT_DOUBLE_EQ(s.connected_at_05, 0.5);
  EXPECT_DOUBLE_EQ(s.connected_at_03, 1.0);
  EXPECT_DOUBLE_EQ(s.solvable_at_05, 0.25);
  EXPECT_DOUBLE_EQ(s.solvable_at_03, 0.75);
  EXPECT_DOUBLE_EQ(s.gaps_per_1000_cells, 5.0);  // 5 gaps on 1000 cells
  EXPECT_DOUBLE_EQ(s.gap_median, 3);
  EXPECT_DOUBLE_EQ(s.gap_mean, 22);
  EXPECT_DOUBLE_EQ(s.gap_p90, 100);
  EXPECT_DOUBLE_EQ(s.false_positives_per_100k, 3.0);
  EXPECT_DOUBLE_EQ(s.false_positive_median, 20);
  EXPECT_DOUBLE_EQ(summarise({}).gap_median, 0.0);
}

TEST(MapStructure, MismatchedSizesAndOutsideProblemsAreInputErrors) {
  EXPECT_THROW(measure_map_structure(ProbabilityGrid(4, 4), BinaryGrid(5, 4), {}), urabench::core::InputError);
  EXPECT_THROW(measure_map_structure(ProbabilityGrid(4, 4), BinaryGrid(4, 4), {{{0, 0}, {4, 0}}}),
               urabench::core::InputError);
}

}  // namespace

namespace {

// A 1-cell road along row 20 with a 20-cell spur up from (30, 19); the map misses the whole spur
// and the route cell (10, 20). The problem's shortest routes (in 8-connected steps) are the 56
// road cells from x = 2 to 57 and, as a step of the same count past the junction, (30, 19).
TEST(MapStructure, RouteMissesCountTheCellsOnTheProblemsShortestRoutes) {
  const BinaryGrid straight = road(1);
  BinaryGrid truth = straight;
  for (int y = 0; y < 20; ++y) truth[{30, y}] = 1;
  ProbabilityGrid p = prediction_of(straight, 0.9f, 0.1f);  // the spur is missed
  p[{10, 20}] = 0.2f;
  const std::vector<std::pair<Cell, Cell>> problems = {{{2, 20}, {57, 20}}, {{2, 20}, {2, 5}}};  // the second: no route
  const MapStructure s = measure_map_structure(p, truth, problems);
  EXPECT_EQ(s.route_cells, 57u);
  EXPECT_EQ(s.route_missed, 2u);  // (10, 20) and (30, 19)
  EXPECT_EQ(s.road_cells, 80u);
  EXPECT_EQ(s.road_missed, 21u);
  const auto summary = summarise({s, s});
  EXPECT_DOUBLE_EQ(summary.route_miss_rate, 2.0 / 57.0);
  EXPECT_DOUBLE_EQ(summary.road_miss_rate, 21.0 / 80.0);
  EXPECT_EQ(urabench::analysis::to_json(summary).at("route_miss_rate").get<double>(), 2.0 / 57.0);
}

}  // namespace
