// The ARA* core (planners/search/ara_star.hpp): the two epsilon schedules, bit for bit, and
// improve_path on a toy space against the Dijkstra oracle, with the CLOSED / INCONS rule checked at
// every call the core makes into the space.
#include "urabench/planners/search/ara_star.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "support/oracles.hpp"

namespace urabench::planners::search {
namespace {

std::vector<double> from_start_by_hand(double e0, double step) {  // eps0 - k * step, then 1
  std::vector<double> out;
  for (int k = 0;; ++k) {
    const double e = e0 - k * step;
    if (e <= 1.0 + 1e-12) break;
    out.push_back(e);
  }
  out.push_back(1.0);
  return out;
}

std::vector<double> repeated_by_hand(double e0, double step) {  // URD*'s tree before the core
  std::vector<double> out;
  double e = std::max(1.0, e0);
  while (true) {
    out.push_back(e);
    if (e <= 1.0) break;
    e = std::max(1.0, e - step);
  }
  return out;
}

// Equal as doubles, bit for bit (EXPECT_EQ on vectors of doubles compares with ==, which is the
// same here: no NaN, no -0).
void expect_bits(const std::vector<double>& got, const std::vector<double>& want, const char* what) {
  ASSERT_EQ(got.size(), want.size()) << what;
  for (std::size_t k = 0; k < got.size(); ++k) {
    EXPECT_EQ(std::bit_cast<std::uint64_t>(got[k]), std::bit_cast<std::uint64_t>(want[k])) << what << " pass " << k;
  }
}

TEST(EpsilonSchedule, EachDecrementGivesExactlyTheArithmeticItsSearchUsedBefore) {
  const double e0s[] = {1.0, 1.0 + 1e-13, 1.5, 2.5, 3.1, 6.2, 7.0, 10.0, 55.5};
  const double steps[] = {0.1, 0.3, 0.5, 0.8, 1.0, 2.5, 0.7};
  for (const double e0 : e0s) {
    for (const double step : steps) {
      expect_bits(EpsilonSchedule(e0, step, EpsilonDecrement::from_start).all(), from_start_by_hand(e0, step),
                  "from_start");
      expect_bits(EpsilonSchedule(e0, step, EpsilonDecrement::repeated).all(), repeated_by_hand(e0, step),
                  "repeated");
    }
  }
}

// Why both are kept: with the paper's 6.2 and 0.8 the two differ in the last bits from the third
// pass on (URA*'s 4.6 against the tree's 4.6000000000000005), and with 3.1 and 0.3 the tree runs a
// pass at 1 + 4 ulps before the pass at 1. Unifying would change keys, so it would be a change of
// results, not a refactor.
TEST(EpsilonSchedule, TheTwoDecrementsDifferInTheLastBitsForThePaperDefaults) {
  const auto a = EpsilonSchedule(6.2, 0.8, EpsilonDecrement::from_start).all();
  const auto b = EpsilonSchedule(6.2, 0.8, EpsilonDecrement::repeated).all();
  ASSERT_EQ(a.size(), 8u);
  ASSERT_EQ(b.size(), 8u);
  EXPECT_EQ(a[0], b[0]);
  EXPECT_EQ(a[1], b[1]);
  EXPECT_NE(a[2], b[2]);
  EXPECT_EQ(a[4], 3.0);
  EXPECT_GT(b[4], 3.0);
  EXPECT_EQ(a.back(), 1.0);
  EXPECT_EQ(b.back(), 1.0);
  const auto c = EpsilonSchedule(3.1, 0.3, EpsilonDecrement::repeated).all();
  ASSERT_EQ(c.size(), 9u);
  EXPECT_GT(c[7], 1.0);
  EXPECT_EQ(c[8], 1.0);
  EXPECT_EQ(EpsilonSchedule(3.1, 0.3, EpsilonDecrement::from_start).all().size(), 8u);
}

TEST(EpsilonSchedule, CursorCountsPassesAndStopsAfterTheLast) {
  EpsilonSchedule s(3.0, 1.0, EpsilonDecrement::from_start);
  EXPECT_EQ(s.pass(), 0u);
  EXPECT_EQ(s.epsilon(), 3.0);
  EXPECT_FALSE(s.last());
  ASSERT_TRUE(s.advance());
  EXPECT_EQ(s.epsilon(), 2.0);
  ASSERT_TRUE(s.advance());
  EXPECT_EQ(s.epsilon(), 1.0);
  EXPECT_TRUE(s.last());
  EXPECT_EQ(s.pass(), 2u);
  EXPECT_FALSE(s.advance());
  EXPECT_EQ(s.epsilon(), 1.0);
  EXPECT_EQ(s.pass(), 2u);
  EXPECT_EQ(EpsilonSchedule(0.5, 1.0, EpsilonDecrement::repeated).all(), std::vector<double>{1.0});
}

// A toy forward search: entering a cell costs its weight, some cells cannot be left, heuristic
// h = Euclidean distance to the goal times `h_scale` (inadmissible above the smallest weight, so
// that later passes improve closed states). Every hook checks what the core promises.
struct ToySpace {
  ToySpace(int width, int height, double heuristic_scale)
      : w(width), h(height), n(static_cast<std::size_t>(width) * static_cast<std::size_t>(height)),
        h_scale(heuristic_scale) {}
  int w, h;
  std::size_t n;
  double h_scale;
  std::vector<double> weight;
  std::vector<bool> dead_end;  // cannot be left
  std::uint32_t goal = 0;
  std::vector<double> gv = std::vector<double>(n, std::numeric_limits<double>::infinity());
  std::vector<bool> closed_now = std::vector<bool>(n, false);
  std::vector<bool> in_incons = std::vector<bool>(n, false);
  std::vector<std::uint32_t> incons;
  std::vector<int> touched = std::vector<int>(n, 0);
  mutable int violations = 0;

  int width() const { return w; }
  int height() const { return h; }
  double heuristic(std::uint32_t i) const {
    const double dx = static_cast<int>(i % w) - static_cast<int>(goal % w);
    const double dy = static_cast<int>(i / w) - static_cast<int>(goal / w);
    return h_scale * std::sqrt(dx * dx + dy * dy);
  }
  double goal_g() const { return gv[goal]; }
  double goal_heuristic() const { return heuristic(goal); }
  double g(std::uint32_t i) const { return gv[i]; }
  bool expandable(std::uint32_t s) const { return !dead_end[s]; }
  bool closed(std::uint32_t s) const { return closed_now[s]; }
  void close(std::uint32_t s) {
    violations += closed_now[s];  // expanded twice in one pass
    closed_now[s] = true;
  }
  void add_incons(std::uint32_t s) {
    violations += !closed_now[s];
    if (in_incons[s]) return;
    in_incons[s] = true;
    incons.push_back(s);
  }
  void touch(std::uint32_t t) { ++touched[t]; }
  double cost(std::uint32_t s, std::uint32_t t, core::Step step) const {
    // t is s's neighbour by `step`
    const int sx = static_cast<int>(s % w), sy = static_cast<int>(s / w);
    const bool ok = static_cast<std::uint32_t>((sy + step.dy) * w + sx + step.dx) == t;
    violations += !ok;
    return weight[t] * step.length;
  }
  void improve(std::uint32_t t, double gt, std::uint32_t) { gv[t] = gt; }
  TotalFKey key(std::uint32_t t, double gt, int x, int y, double eps) const {
    violations += closed_now[t] || gt != gv[t] || static_cast<std::uint32_t>(y * w + x) != t;
    const double ht = heuristic(t);
    return TotalFKey::of(gt + eps * ht, static_cast<float>(ht), t);
  }
  // ARA* between passes: INCONS joins OPEN, every key recomputed, CLOSED empties.
  void next_pass(OpenList& open, double eps) {
    for (const std::uint32_t s : incons) {
      in_incons[s] = false;
      if (!open.contains(s)) open.push_unordered(s, TotalFKey::of(0.0, 0.0f, s));
    }
    incons.clear();
    closed_now.assign(closed_now.size(), false);
    open.rebuild([&](std::uint32_t s) { return key(s, gv[s], static_cast<int>(s % w), static_cast<int>(s / w), eps); });
  }
};
static_assert(AraSpace<ToySpace>);

TEST(ImprovePath, TheLastPassMatchesTheDijkstraOracleAndInconsHoldsOnlyClosedStates) {
  int improved_by_later_passes = 0;
  for (std::uint32_t seed = 1; seed <= 60; ++seed) {
    std::mt19937 rng(seed);
    const int w = 6 + static_cast<int>(seed % 11), h = 5 + static_cast<int>(seed % 7);
    std::uniform_real_distribution<double> weight(1.0, 4.0);
    ToySpace space(w, h, 3.0);
    const std::size_t n = space.n;
    for (std::size_t i = 0; i < n; ++i) {
      space.weight.push_back(weight(rng));
      space.dead_end.push_back(rng() % 7 == 0);
    }
    const std::uint32_t start = 0;
    space.goal = static_cast<std::uint32_t>(n - 1);
    space.dead_end[start] = false;
    PositionArray positions(n, kNotQueued);
    OpenList open(&positions);
    EpsilonSchedule schedule(4.0, 1.0, EpsilonDecrement::from_start);
    space.gv[start] = 0.0;
    open.push(start, space.key(start, 0.0, 0, 0, schedule.epsilon()));
    double first_g = 0.0;
    std::uint64_t expanded = 0;
    do {
      if (schedule.pass() > 0) space.next_pass(open, schedule.epsilon());
      expanded += improve_path(open, space, schedule.epsilon());
      if (schedule.pass() == 0) first_g = space.goal_g();
    } while (schedule.advance());
    EXPECT_EQ(space.violations, 0) << "seed " << seed;
    EXPECT_GT(expanded, 0u);
    // The oracle, with the same dead ends: a dead end may be entered but not left.
    const auto oracle = testing::dijkstra_oracle(
        w, h, 0, 0, [](int, int) { return true; },
        [&](int x0, int y0, int x1, int y1) {
          if (space.dead_end[static_cast<std::size_t>(y0 * w + x0)]) return std::numeric_limits<double>::infinity();
          return space.weight[static_cast<std::size_t>(y1 * w + x1)] * std::hypot(x1 - x0, y1 - y0);
        });
    const double optimum = oracle.distance[space.goal];
    if (std::isinf(optimum)) {
      EXPECT_TRUE(std::isinf(space.goal_g())) << "seed " << seed;
      continue;
    }
    // The last pass has eps = 1 but an inadmissible h (scale 3 > min weight 1): not always
    // optimal, never cheaper than the optimum, and never worse than the first pass.
    EXPECT_GE(space.goal_g(), optimum - 1e-9) << "seed " << seed;
    EXPECT_LE(space.goal_g(), first_g) << "seed " << seed;
    improved_by_later_passes += space.goal_g() < first_g - 1e-9;
  }
  EXPECT_GT(improved_by_later_passes, 5);  // the INCONS path was exercised
}

TEST(ImprovePath, WithAConsistentHeuristicAndEpsOneIsOptimalAndNeverUsesIncons) {
  for (std::uint32_t seed = 1; seed <= 40; ++seed) {
    std::mt19937 rng(seed);
    const int w = 7 + static_cast<int>(seed % 9), h = 6 + static_cast<int>(seed % 5);
    std::uniform_real_distribution<double> weight(1.0, 4.0);
    ToySpace space(w, h, 1.0);  // Euclidean with weights >= 1: consistent
    const std::size_t n = space.n;
    for (std::size_t i = 0; i < n; ++i) {
      space.weight.push_back(weight(rng));
      space.dead_end.push_back(false);
    }
    space.goal = static_cast<std::uint32_t>(n - 1 - static_cast<std::size_t>(seed % 3));
    PositionArray positions(n, kNotQueued);
    OpenList open(&positions);
    space.gv[0] = 0.0;
    open.push(0, space.key(0, 0.0, 0, 0, 1.0));
    improve_path(open, space, 1.0);
    const auto oracle = testing::dijkstra_oracle(
        w, h, 0, 0, [](int, int) { return true; },
        [&](int x0, int y0, int x1, int y1) {
          return space.weight[static_cast<std::size_t>(y1 * w + x1)] * std::hypot(x1 - x0, y1 - y0);
        });
    EXPECT_NEAR(space.goal_g(), oracle.distance[space.goal], 1e-9) << "seed " << seed;
    EXPECT_TRUE(space.incons.empty()) << "seed " << seed;
    EXPECT_EQ(space.violations, 0);
  }
}

}  // namespace
}  // namespace urabench::planners::search
