#include "urabench/replanning/ray_cast_sensor.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <set>

#include "replan_support.hpp"
#include "urabench/core/bresenham.hpp"
#include "urabench/core/error.hpp"

namespace urabench::replanning {
namespace {

using core::Cell;

// Brute force, from scratch per scan: each ray is rasterised from the robot (not from offsets
// precomputed at the origin), walked until it leaves the grid or hits an obstacle (inclusive).
std::set<std::size_t> brute_force_seen(Cell robot, const core::BinaryGrid& truth, int radius, int rays) {
  std::set<std::size_t> seen;
  for (int r = 0; r < rays; ++r) {
    const double a = 2.0 * std::numbers::pi * static_cast<double>(r) / static_cast<double>(rays);
    const Cell end{robot.x + static_cast<int>(std::lround(radius * std::cos(a))),
                   robot.y + static_cast<int>(std::lround(radius * std::sin(a)))};
    for (const Cell c : core::bresenham_line(robot, end)) {
      if (!truth.contains(c)) break;
      seen.insert(truth.index(c));
      if (truth[c] == 0) break;
    }
  }
  return seen;
}

TEST(RayCastSensor, RevealsExactlyWhatABruteForceRayWalkReveals) {
  for (std::uint64_t seed = 1; seed <= 120; ++seed) {
    std::mt19937_64 rng(seed);
    const int w = 10 + static_cast<int>(seed % 31), h = 8 + static_cast<int>(seed % 23);
    const auto world = testing_support::random_world(seed, w, h);
    const int radius = std::vector<int>{0, 1, 2, 5, 9, 30}[seed % 6];
    const int rays = std::vector<int>{1, 3, 8, 50, 500}[seed % 5];
    const RayCastSensor sensor(radius, rays);
    // Start from a belief that differs from the truth everywhere it can: all free, or the
    // prediction thresholded (so some sensed cells do not change).
    BeliefMap belief(world.prediction, {seed % 2 ? BeliefKind::free : BeliefKind::threshold, 0.5f});
    std::uniform_int_distribution<int> ux(0, w - 1), uy(0, h - 1);
    for (int scan = 0; scan < 5; ++scan) {
      const Cell robot{ux(rng), uy(rng)};
      const BeliefMap before = belief;
      std::vector<std::uint32_t> changed{123456789u};  // scan appends, never clears
      sensor.scan(robot, world.truth, belief, changed);
      ASSERT_EQ(changed.front(), 123456789u);
      const std::set<std::size_t> seen = brute_force_seen(robot, world.truth, radius, rays);
      std::set<std::size_t> expected_changed;
      for (std::size_t i = 0; i < belief.size(); ++i) {
        const bool was_seen = seen.contains(i);
        const bool t = world.truth.at(i) != 0;
        const float m = was_seen ? (t ? 1.0f : 0.0f) : before.probability(i);
        const bool b = was_seen ? !t : before.blocked(i);
        ASSERT_EQ(belief.probability(i), m) << "seed " << seed << " cell " << i;
        ASSERT_EQ(belief.blocked(i), b) << "seed " << seed << " cell " << i;
        if (was_seen && (before.probability(i) != m || before.blocked(i) != b)) expected_changed.insert(i);
      }
      const std::set<std::size_t> got(changed.begin() + 1, changed.end());
      ASSERT_EQ(got.size(), changed.size() - 1) << "a changed cell was reported twice";
      ASSERT_EQ(got, expected_changed) << "seed " << seed;
    }
  }
}

// The simulation's scan skips cells it has seen before; along a walk it must leave the same belief
// and report the same changes, in the same order, as the plain scan (checked above against brute
// force), and count exactly the cells observed for the first time.
TEST(RayCastSensor, SeenCellsSkippedChangeNothing) {
  for (std::uint64_t seed = 1; seed <= 60; ++seed) {
    std::mt19937_64 rng(seed);
    const int w = 20 + static_cast<int>(seed % 50), h = 16 + static_cast<int>(seed % 41);
    const auto world = testing_support::random_world(seed, w, h);
    const int radius = std::vector<int>{1, 3, 7, 12, 40}[seed % 5];  // disks inside and across the border
    const RayCastSensor sensor(radius, std::vector<int>{8, 90, 500}[seed % 3]);
    BeliefMap plain(world.prediction, {seed % 2 ? BeliefKind::free : BeliefKind::threshold, 0.5f});
    BeliefMap skipping = plain;
    std::vector<std::uint8_t> seen(world.truth.size(), 0);
    std::set<std::size_t> observed;
    std::uint64_t newly_seen = 0;
    Cell robot{static_cast<int>(rng() % static_cast<unsigned>(w)), static_cast<int>(rng() % static_cast<unsigned>(h))};
    for (int step = 0; step < 40; ++step) {
      std::vector<std::uint32_t> a, b;
      sensor.scan(robot, world.truth, plain, a);
      sensor.scan(robot, world.truth, skipping, b, seen, newly_seen);
      ASSERT_EQ(a, b) << "seed " << seed << " step " << step;
      for (const std::size_t i : brute_force_seen(robot, world.truth, radius, sensor.rays())) observed.insert(i);
      ASSERT_EQ(newly_seen, observed.size()) << "seed " << seed << " step " << step;
      robot.x = std::clamp(robot.x + static_cast<int>(rng() % 3) - 1, 0, w - 1);
      robot.y = std::clamp(robot.y + static_cast<int>(rng() % 3) - 1, 0, h - 1);
    }
    for (std::size_t i = 0; i < plain.size(); ++i) {
      ASSERT_EQ(plain.probability(i), skipping.probability(i)) << "seed " << seed;
      ASSERT_EQ(plain.blocked(i), skipping.blocked(i)) << "seed " << seed;
    }
  }
}

TEST(RayCastSensor, RadiusZeroSeesOnlyTheRobotCell) {
  core::ProbabilityGrid pred(5, 5, 0.0f);
  core::BinaryGrid truth(5, 5, 1);
  BeliefMap belief(pred, {BeliefKind::threshold, 0.5f});  // everything believed blocked
  std::vector<std::uint32_t> changed;
  RayCastSensor(0, 16).scan({2, 3}, truth, belief, changed);
  EXPECT_EQ(changed, (std::vector<std::uint32_t>{3 * 5 + 2}));
}

TEST(RayCastSensor, RaysStopAtTheFirstObstacleAndSeeIt) {
  core::ProbabilityGrid pred(9, 1, 1.0f);
  core::BinaryGrid truth(9, 1, 1);
  truth[{5, 0}] = 0;
  truth[{7, 0}] = 0;
  BeliefMap belief(pred, {BeliefKind::free, 0.5f});
  std::vector<std::uint32_t> changed;
  RayCastSensor(8, 4).scan({1, 0}, truth, belief, changed);
  EXPECT_EQ(changed, (std::vector<std::uint32_t>{5}));  // free cells were already believed free
  EXPECT_TRUE(belief.blocked(5));
  EXPECT_FALSE(belief.blocked(7)) << "the cell behind the first obstacle is not seen";
}

TEST(RayCastSensor, RaysLeavingTheGridAreClipped) {
  core::ProbabilityGrid pred(4, 3, 0.0f);
  core::BinaryGrid truth(4, 3, 1);
  BeliefMap belief(pred, {BeliefKind::threshold, 0.5f});
  std::vector<std::uint32_t> changed;
  RayCastSensor(200, 720).scan({0, 0}, truth, belief, changed);
  EXPECT_EQ(changed.size(), 12u) << "every cell of the small grid is seen, nothing outside it";
  for (const auto i : changed) EXPECT_LT(i, 12u);
}

TEST(RayCastSensor, RejectsBadSettings) {
  EXPECT_THROW(RayCastSensor(-1, 10), core::InputError);
  EXPECT_THROW(RayCastSensor(5, 0), core::InputError);
}

}  // namespace
}  // namespace urabench::replanning
