// RRT* on the binary map: collision-free, reproducible paths, bounded below by the straight line
// and by the oracle's 8-connected optimum, never worse with more iterations, and a consistent tree.
#include "urabench/planners/rrtstar.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "support/oracles.hpp"
#include "urabench/analysis/metrics.hpp"
#include "urabench/core/error.hpp"
#include "urabench/planners/registry.hpp"

namespace urabench::planners {
namespace {

using core::Cell;

using Case = testing::PlanningCase;

// Smoothed noise lifted a little so that about a third of the cells are blocked at 0.5, with start
// and goal on free cells far apart.
Case random_case(std::uint64_t seed, int side) {
  Case c{testing::random_probability_map(side, side, seed, 2), {}, {}};
  for (float& v : c.map.values()) v = std::min(1.0f, v + 0.04f);
  std::mt19937_64 rng(seed * 104729);
  std::uniform_int_distribution<int> near(0, side / 4), far(3 * side / 4, side - 1);
  do c.start = {near(rng), near(rng)}; while (c.map[c.start] < 0.5f);
  do c.goal = {far(rng), far(rng)}; while (c.map[c.goal] < 0.5f);
  return c;
}

// The optimum over 8-connected paths on the binary map (corners may be cut, like Bresenham lines).
double octile_optimum(const Case& c) {
  const auto r = testing::dijkstra_oracle(
      c.map.width(), c.map.height(), c.start.x, c.start.y, [&](int x, int y) { return c.map[{x, y}] >= 0.5f; },
      [](int x0, int y0, int x1, int y1) { return std::hypot(x1 - x0, y1 - y0); });
  return r.distance[c.map.index(c.goal)];
}

void expect_valid_path(const PlanResult& r, const Case& c) {
  ASSERT_FALSE(r.path.empty());
  EXPECT_EQ(r.path.front(), c.start);
  EXPECT_EQ(r.path.back(), c.goal);
  EXPECT_TRUE(analysis::is_eight_connected(r.path));
  for (const Cell s : r.path) ASSERT_GE(c.map[s], 0.5f) << "(" << s.x << ", " << s.y << ")";
}

double straight_line(Cell a, Cell b) { return std::hypot(b.x - a.x, b.y - a.y); }

RrtStarParams small(std::uint32_t iterations) { return {.step_size = 3.0, .radius = 15.0, .iterations = iterations}; }

// A Bresenham segment between two cells has the octile length of their offset, and octile length
// is at most 1.0824 x Euclidean (at 22.5 degrees), so the rasterised path, which the oracle's
// optimum bounds from below, is at most 1.0824 x cost: cost >= optimum / 1.0824 > 0.92 x optimum.
TEST(RrtStar, PathsAreCollisionFreeAndBoundedByTheOracle) {
  int solved = 0;
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    const Case c = random_case(seed, 60);
    RrtStar planner("rrtstar", small(3000));
    const PlanResult r = planner.plan({&c.map, c.start, c.goal, seed});
    EXPECT_EQ(planner.check_tree(), "") << "seed " << seed;
    EXPECT_EQ(r.stats.expanded, 3000u);
    EXPECT_EQ(r.stats.iterations, 3000u);
    EXPECT_GE(r.stats.tree_size, 1u);
    const double optimum = octile_optimum(c);
    if (!r.reached_goal) {
      EXPECT_FALSE(r.failure.empty());
      EXPECT_TRUE(r.path.empty());
      continue;
    }
    ++solved;
    ASSERT_TRUE(std::isfinite(optimum)) << "seed " << seed << ": a path where the oracle finds none";
    expect_valid_path(r, c);
    EXPECT_GE(r.cost, straight_line(c.start, c.goal) - 1e-9);
    EXPECT_GE(r.cost, 0.92 * optimum) << "seed " << seed;
    // The rasterised path is 8-connected and free, so the oracle bounds its own length too.
    EXPECT_GE(analysis::path_length(r.path), optimum - 1e-9);
  }
  EXPECT_GT(solved, 20);
}

TEST(RrtStar, SameSeedSamePathAndSeedsMatter) {
  const Case c = random_case(7, 60);
  RrtStar a("rrtstar", small(2000)), b("rrtstar", small(2000));
  const PlanResult first = a.plan({&c.map, c.start, c.goal, 11});
  (void)a.plan({&c.map, c.goal, c.start, 3});  // a reused planner gives the same answer again
  const PlanResult again = a.plan({&c.map, c.start, c.goal, 11});
  const PlanResult fresh = b.plan({&c.map, c.start, c.goal, 11});
  ASSERT_TRUE(first.reached_goal);
  EXPECT_EQ(first.path, again.path);
  EXPECT_EQ(first.path, fresh.path);
  EXPECT_EQ(first.cost, fresh.cost);
  EXPECT_EQ(first.stats.tree_size, fresh.stats.tree_size);
  int differing = 0;
  for (std::uint64_t seed = 12; seed < 17; ++seed) {
    differing += b.plan({&c.map, c.start, c.goal, seed}).path != first.path;
  }
  EXPECT_GE(differing, 4);
}

// The first k iterations of a run do not depend on how many follow (each iteration draws the same
// numbers from the seeded generator and the radius is fixed), so the 8000-iteration tree passes
// through the 2000-iteration tree; after that vertex costs only fall and goal candidates are only
// added, so the best goal connection can only get cheaper.
TEST(RrtStar, MoreIterationsNeverGiveAWorseCost) {
  int improved = 0, compared = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const Case c = random_case(100 + seed, 60);
    RrtStar few("rrtstar", small(2000)), many("rrtstar", small(8000));
    const PlanResult rf = few.plan({&c.map, c.start, c.goal, seed});
    const PlanResult rm = many.plan({&c.map, c.start, c.goal, seed});
    if (!rf.reached_goal) continue;
    ASSERT_TRUE(rm.reached_goal) << "seed " << seed;
    ++compared;
    EXPECT_LE(rm.cost, rf.cost) << "seed " << seed;
    improved += rm.cost < rf.cost;
  }
  EXPECT_GE(compared, 5);
  EXPECT_GE(improved, 1);
}

TEST(RrtStar, PaperParametersOnALargerMap) {
  const Case c = random_case(3, 200);
  RrtStar planner("rrtstar", RrtStarParams{});
  const PlanResult r = planner.plan({&c.map, c.start, c.goal, 5});
  EXPECT_EQ(planner.check_tree(), "");
  EXPECT_EQ(r.stats.expanded, 10000u);
  ASSERT_TRUE(r.reached_goal) << r.failure;
  expect_valid_path(r, c);
  EXPECT_GE(r.cost, 0.92 * octile_optimum(c));
}

TEST(RrtStar, BlockedEndsAndSeparatedHalvesFail) {
  core::ProbabilityGrid m(40, 40, 1.0f);
  RrtStar planner("rrtstar", small(500));
  m[{0, 0}] = 0.2f;
  PlanResult r = planner.plan({&m, {0, 0}, {39, 39}, 1});
  EXPECT_FALSE(r.reached_goal);
  EXPECT_NE(r.failure.find("start"), std::string::npos);
  r = planner.plan({&m, {39, 39}, {0, 0}, 1});
  EXPECT_FALSE(r.reached_goal);
  EXPECT_NE(r.failure.find("goal"), std::string::npos);
  m[{0, 0}] = 1.0f;
  for (int y = 0; y < 40; ++y) m[{20, y}] = 0.0f;
  r = planner.plan({&m, {0, 0}, {39, 39}, 1});
  EXPECT_FALSE(r.reached_goal);
  EXPECT_TRUE(r.path.empty());
  EXPECT_NE(r.failure.find("sees the goal"), std::string::npos) << r.failure;
  EXPECT_EQ(planner.check_tree(), "");
  EXPECT_THROW(planner.plan({&m, {0, 0}, {40, 0}, 1}), core::InputError);
}

TEST(RrtStar, StartEqualsGoalAndOpenMapIsNearlyStraight) {
  core::ProbabilityGrid m(50, 50, 1.0f);
  RrtStar planner("rrtstar", small(3000));
  PlanResult r = planner.plan({&m, {10, 10}, {10, 10}, 1});
  ASSERT_TRUE(r.reached_goal);
  EXPECT_EQ(r.path, (std::vector<Cell>{{10, 10}}));
  EXPECT_DOUBLE_EQ(r.cost, 0.0);
  r = planner.plan({&m, {2, 3}, {45, 40}, 1});
  ASSERT_TRUE(r.reached_goal);
  EXPECT_LE(r.cost, 1.05 * straight_line({2, 3}, {45, 40}));
}

TEST(RrtStar, ParametersOverrideAndUnknownKeysAreRejected) {
  auto p = make_static_planner("rrtstar", {{"iterations", 500}, {"goal_bias", 0.1}});
  EXPECT_EQ(p->name(), "rrtstar");
  EXPECT_EQ(p->parameters().at("iterations").get<int>(), 500);
  EXPECT_DOUBLE_EQ(p->parameters().at("goal_bias").get<double>(), 0.1);
  const auto defaults = make_static_planner("rrtstar")->parameters();
  EXPECT_DOUBLE_EQ(defaults.at("step_size").get<double>(), 5.0);
  EXPECT_DOUBLE_EQ(defaults.at("radius").get<double>(), 50.0);
  EXPECT_EQ(defaults.at("iterations").get<int>(), 10000);
  EXPECT_FLOAT_EQ(defaults.at("threshold").get<float>(), 0.5f);
  EXPECT_THROW(make_static_planner("rrtstar", {{"iteration", 5}}), core::InputError);
  EXPECT_THROW(make_static_planner("rrtstar", {{"iterations", -5}}), core::InputError);
  EXPECT_THROW(make_static_planner("rrtstar", {{"iterations", 2.5}}), core::InputError);
  EXPECT_THROW(make_static_planner("rrtstar", {{"radius", 2.0}}), core::InputError);
  EXPECT_THROW(make_static_planner("rrtstar", {{"goal_bias", 1.5}}), core::InputError);
}

TEST(RrtStar, GoalBiasStillGivesValidPaths) {
  const Case c = random_case(9, 60);
  RrtStar planner("rrtstar", RrtStarParams{.step_size = 3.0, .radius = 15.0, .iterations = 2000, .goal_bias = 0.2});
  const PlanResult r = planner.plan({&c.map, c.start, c.goal, 2});
  EXPECT_EQ(planner.check_tree(), "");
  if (r.reached_goal) expect_valid_path(r, c);
}

// The spatial index against a linear scan: same nearest distance, same set within the radius.
TEST(BucketGrid, NearestAndRadiusQueriesMatchALinearScan) {
  std::mt19937_64 rng(3);
  for (const double bucket : {1.0, 7.0, 50.0}) {
    std::uniform_int_distribution<int> ux(0, 119), uy(0, 79);
    sampling::BucketGrid index;
    index.reset(120, 80, bucket, 300);
    std::vector<Cell> points;
    for (int i = 0; i < 300; ++i) {
      points.push_back({ux(rng), uy(rng)});
      index.insert(points.back());
      for (int q = 0; q < 5; ++q) {
        const Cell c{ux(rng), uy(rng)};
        double best = std::numeric_limits<double>::infinity();
        for (const Cell p : points) best = std::min(best, std::hypot(p.x - c.x, p.y - c.y));
        const std::int32_t n = index.nearest(c);
        ASSERT_GE(n, 0);
        const Cell got = points[static_cast<std::size_t>(n)];
        ASSERT_DOUBLE_EQ(std::hypot(got.x - c.x, got.y - c.y), best) << "bucket " << bucket;
        std::vector<std::int32_t> within, expected;
        index.for_each_within(c, bucket, [&](std::int32_t id, double) { within.push_back(id); });
        for (std::size_t k = 0; k < points.size(); ++k) {
          if (std::hypot(points[k].x - c.x, points[k].y - c.y) <= bucket) expected.push_back(static_cast<std::int32_t>(k));
        }
        std::sort(within.begin(), within.end());
        ASSERT_EQ(within, expected);
      }
    }
  }
  sampling::BucketGrid empty;
  empty.reset(10, 10, 5.0, 0);
  EXPECT_EQ(empty.nearest({3, 3}), -1);
}

#ifdef URABENCH_HAVE_OMPL
TEST(OmplRrtStar, PathsAreCollisionFreeAndReproducible) {
  int solved = 0;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    const Case c = random_case(seed, 60);
    auto planner = make_static_planner("ompl-rrtstar", {{"iterations", 3000}, {"range", 3.0}});
    const PlanResult r = planner->plan({&c.map, c.start, c.goal, seed});
    EXPECT_EQ(r.stats.iterations, 3000u);
    if (!r.reached_goal) continue;
    ++solved;
    expect_valid_path(r, c);
    EXPECT_GE(analysis::path_length(r.path), octile_optimum(c) - 1e-9);
    const PlanResult again = planner->plan({&c.map, c.start, c.goal, seed});
    EXPECT_EQ(r.path, again.path) << "seed " << seed;
  }
  EXPECT_GE(solved, 2);
}
#endif

}  // namespace
}  // namespace urabench::planners
