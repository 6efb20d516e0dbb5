#include "urabench/analysis/metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace urabench::analysis {
namespace {

TEST(Metrics, PathLengthSumsEuclideanSteps) {
  const std::vector<Cell> path{{0, 0}, {1, 0}, {2, 1}, {2, 2}};
  EXPECT_NEAR(path_length(path), 2.0 + std::sqrt(2.0), 1e-12);
  EXPECT_DOUBLE_EQ(path_length({}), 0.0);
  EXPECT_DOUBLE_EQ(path_length({{3, 3}}), 0.0);
}

TEST(Metrics, NormalizedLengthDividesByStraightLine) {
  EXPECT_NEAR(*normalized_length(10.0, {0, 0}, {3, 4}), 2.0, 1e-12);
  EXPECT_DOUBLE_EQ(*normalized_length(0.0, {1, 1}, {1, 1}), 1.0);
  EXPECT_FALSE(normalized_length(2.0, {1, 1}, {1, 1}).has_value());
}

TEST(Metrics, PathAccuracyCountsTraversableCells) {
  core::BinaryGrid gt(4, 1, 1);
  gt[{2, 0}] = 0;
  EXPECT_DOUBLE_EQ(*path_accuracy({{0, 0}, {1, 0}, {2, 0}, {3, 0}}, gt), 75.0);
  EXPECT_DOUBLE_EQ(*path_accuracy({{0, 0}, {5, 0}}, gt), 50.0);  // outside the mask counts as blocked
  EXPECT_FALSE(path_accuracy({}, gt).has_value());
}

TEST(Metrics, EightConnectivity) {
  EXPECT_TRUE(is_eight_connected({{0, 0}, {1, 1}, {1, 2}}));
  EXPECT_FALSE(is_eight_connected({{0, 0}, {2, 0}}));
  EXPECT_FALSE(is_eight_connected({{0, 0}, {0, 0}}));
}

TEST(Metrics, MeasurePathLeavesFailuresToTheTables) {
  core::BinaryGrid gt(3, 3, 1);
  const PathMetrics ok = measure_path({{0, 0}, {1, 1}, {2, 2}}, true, {0, 0}, {2, 2}, &gt);
  EXPECT_NEAR(*ok.normalized_length, 1.0, 1e-12);
  EXPECT_DOUBLE_EQ(*ok.path_accuracy, 100.0);
  const PathMetrics failed = measure_path({}, false, {0, 0}, {2, 2}, &gt);
  EXPECT_FALSE(failed.normalized_length.has_value());
  EXPECT_FALSE(failed.path_accuracy.has_value());
}

}  // namespace
}  // namespace urabench::analysis
