// The open-list queues (indexed binary and 4-ary heaps, std::priority_queue with lazy deletion, the
// indexed radix heap) against a std::set of (key, id) on random operation sequences, and the A*
// core with every queue against the independent Dijkstra oracle. Also: the A* and URA* search loops do
// not allocate once their workspaces have grown (a counting global operator new).
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <random>
#include <set>

#include "support/counting_new.hpp"
#include "support/lazy_queue.hpp"
#include "support/oracles.hpp"
#include "urabench/planners/astar.hpp"
#include "urabench/planners/urastar.hpp"
#include "urabench/planners/search/best_first.hpp"
#include "urabench/planners/search/indexed_heap.hpp"
#include "urabench/planners/search/radix_heap.hpp"

namespace urabench::planners::search {
namespace {

using testing::LazyQueue;

// Runs random push / update / remove / pop operations on queue Q and a std::set reference. With
// monotone = true every new key is at least the last popped key (what a radix heap requires).
// Ties may pop in any order, so pops compare keys, and the popped id must hold that key.
template <class Q>
void check_against_set(bool monotone, std::uint32_t seed) {
  constexpr std::uint32_t kIds = 400;
  urabench::planners::search::PositionArray pos(kIds, kNotQueued);
  Q queue(&pos);
  std::set<std::pair<double, std::uint32_t>> reference;
  std::map<std::uint32_t, double> key;
  std::mt19937 rng(seed);
  std::uniform_int_distribution<std::uint32_t> id_dist(0, kIds - 1);
  double floor = 0.0;
  // Coarse keys make ties common; they must not confuse any queue.
  const auto next_key = [&] { return floor + static_cast<double>(rng() % 64) * 0.25; };
  for (int op = 0; op < 30000; ++op) {
    const int kind = static_cast<int>(rng() % 5);
    const std::uint32_t id = id_dist(rng);
    if (kind <= 1) {
      const double k = monotone ? next_key() : static_cast<double>(rng() % 1000) * 0.125;
      if (key.count(id)) reference.erase({key[id], id});
      queue.push_or_update(id, k);
      key[id] = k;
      reference.insert({k, id});
    } else if (kind == 2) {
      queue.remove(id);
      if (key.count(id)) {
        reference.erase({key[id], id});
        key.erase(id);
      }
      ASSERT_FALSE(queue.contains(id));
    } else if (!reference.empty()) {
      const double least = reference.begin()->first;
      ASSERT_EQ(queue.top_key(), least) << "op " << op;
      const std::uint32_t popped = queue.pop();
      ASSERT_TRUE(key.count(popped)) << "op " << op;
      ASSERT_EQ(key[popped], least) << "op " << op;
      reference.erase({key[popped], popped});
      key.erase(popped);
      ASSERT_FALSE(queue.contains(popped));
      floor = least;
    }
    ASSERT_EQ(queue.size(), reference.size());
    ASSERT_EQ(queue.empty(), reference.empty());
  }
  queue.clear();
  EXPECT_TRUE(queue.empty());
  for (std::uint32_t id = 0; id < kIds; ++id) EXPECT_FALSE(queue.contains(id));
}

TEST(Queues, BinaryHeapMatchesOrderedSet) {
  for (std::uint32_t seed = 1; seed <= 3; ++seed) check_against_set<IndexedHeap<double>>(false, seed);
}
TEST(Queues, FourAryHeapMatchesOrderedSet) {
  for (std::uint32_t seed = 1; seed <= 3; ++seed) check_against_set<IndexedHeap<double, std::less<double>, 4>>(false, seed);
}
TEST(Queues, LazyPriorityQueueMatchesOrderedSet) {
  for (std::uint32_t seed = 1; seed <= 3; ++seed) check_against_set<LazyQueue<double>>(false, seed);
}
TEST(Queues, RadixHeapMatchesOrderedSetOnMonotoneKeys) {
  for (std::uint32_t seed = 1; seed <= 5; ++seed) check_against_set<RadixHeap<double>>(true, seed);
}

TEST(Queues, RadixHeapBucketsStayValid) {
  urabench::planners::search::PositionArray pos(1000, kNotQueued);
  RadixHeap<double> heap(&pos);
  std::mt19937 rng(9);
  double floor = 0.0;
  for (int op = 0; op < 20000; ++op) {
    const auto id = static_cast<std::uint32_t>(rng() % 1000);
    if (rng() % 3 != 0) {
      heap.push_or_update(id, floor + std::ldexp(static_cast<double>(rng() % 4096), -static_cast<int>(rng() % 40)));
    } else if (!heap.empty()) {
      floor = heap.top_key();
      heap.pop();
    }
    if (op % 97 == 0) {
      ASSERT_TRUE(heap.valid()) << "op " << op;
    }
  }
  EXPECT_TRUE(heap.valid());
}

// A coarse radix (low bits dropped) may pop keys that share a radix in any order, but never a key
// from a higher radix before a lower one.
TEST(Queues, CoarseRadixHeapOrdersAcrossRadixes) {
  constexpr unsigned kDrop = 44;
  urabench::planners::search::PositionArray pos(2000, kNotQueued);
  RadixHeap<double, DoubleRadix<kDrop>> heap(&pos);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(1.0, 2.0);
  for (std::uint32_t id = 0; id < 2000; ++id) heap.push(id, 100.0 * u(rng));
  std::uint64_t last = 0;
  while (!heap.empty()) {
    const std::uint64_t r = DoubleRadix<kDrop>{}(heap.top_key());
    ASSERT_GE(r, last);
    last = r;
    heap.pop();
  }
}

// The A* core gives the oracle's cost with each queue (weight 1, octile and zero heuristics).
template <class Q>
void check_astar_with_queue() {
  GridWorkspace ws;
  Q open;
  struct Model {
    const float* p;
    bool passable(std::uint32_t i) const { return p[i] >= 0.4f; }
    double cost(std::uint32_t, double step_length) const { return step_length; }
  };
  int solved = 0;
  for (std::uint64_t seed = 1; seed <= 120; ++seed) {
    const int w = 20 + static_cast<int>(seed % 31), h = 15 + static_cast<int>(seed % 19);
    const core::ProbabilityGrid m = testing::random_probability_map(w, h, seed, 1);
    std::mt19937_64 rng(seed);
    const core::Cell start{static_cast<int>(rng() % static_cast<unsigned>(w)), static_cast<int>(rng() % static_cast<unsigned>(h))};
    const core::Cell goal{static_cast<int>(rng() % static_cast<unsigned>(w)), static_cast<int>(rng() % static_cast<unsigned>(h))};
    const auto passable = [&](int x, int y) { return m[{x, y}] >= 0.4f; };
    double expected = std::numeric_limits<double>::infinity();
    if (passable(start.x, start.y) && passable(goal.x, goal.y)) {
      const auto r = testing::dijkstra_oracle(
          w, h, start.x, start.y, passable, [](int x0, int y0, int x1, int y1) { return std::hypot(x1 - x0, y1 - y0); },
          true);
      expected = r.distance[static_cast<std::size_t>(m.index(goal))];
    }
    const Model model{m.data()};
    for (const bool octile : {true, false}) {
      const PlanResult r = octile ? best_first_search(ws, open, w, h, start, goal, model, OctileHeuristic{goal}, {})
                                  : best_first_search(ws, open, w, h, start, goal, model, ZeroHeuristic{goal}, {});
      ASSERT_EQ(r.reached_goal, std::isfinite(expected)) << "seed " << seed;
      if (r.reached_goal) {
        EXPECT_NEAR(r.cost, expected, 1e-9) << "seed " << seed;
        solved += octile ? 1 : 0;
      }
    }
  }
  EXPECT_GT(solved, 30);
}

TEST(Queues, AStarCoreIsOptimalWithEachQueue) {
  check_astar_with_queue<IndexedHeap<FKey>>();
  check_astar_with_queue<IndexedHeap<FKey, std::less<FKey>, 4>>();
  check_astar_with_queue<LazyQueue<FKey>>();
  check_astar_with_queue<RadixHeap<FKey, AStarRadix<kAStarRadixDropBits>>>();
}

// Once a planner's workspace and queues have grown to a problem, planning it again allocates only
// the returned path: the count does not depend on the number of expansions.
TEST(Queues, AStarDoesNotAllocateInsideTheSearchLoop) {
  core::ProbabilityGrid m = testing::random_probability_map(200, 200, 3, 1);
  m[{0, 0}] = m[{199, 199}] = 1.0f;
  for (const char* heuristic : {"octile", "zero", "authors"}) {
    AStar astar("astar", AStarParams{.threshold = 0.45f, .heuristic = parse_heuristic(heuristic)});
    const PlanningProblem p{&m, {0, 0}, {199, 199}, 0};
    ASSERT_TRUE(astar.plan(p).reached_goal) << heuristic;
    const std::size_t before = testing::allocation_count.load();
    const PlanResult r = astar.plan(p);
    const std::size_t during = testing::allocation_count.load() - before;
    ASSERT_GT(r.stats.expanded, 300u) << heuristic;
    // The path vector grows by doubling: at most log2(path length) + 2 allocations.
    EXPECT_LE(during, static_cast<std::size_t>(std::log2(static_cast<double>(r.path.size()))) + 2) << heuristic;
    // Workspace within the 32 bytes per cell budget (queues included).
    EXPECT_LE(r.stats.workspace_bytes, 200u * 200u * 32u) << heuristic;
  }
}

// URA* allocates between passes only (each pass's path is traced and the best one copied out), never
// inside a pass's expansion loop: the count is bounded by the passes and the path length, whatever
// the number of expansions.
TEST(Queues, UraStarAllocatesOnlyBetweenPasses) {
  core::ProbabilityGrid m = testing::random_probability_map(200, 200, 5, 1);
  UraStar urastar("urastar", UraStarParams{});
  const PlanningProblem p{&m, {0, 0}, {199, 199}, 0};
  ASSERT_TRUE(urastar.plan(p).reached_goal);
  const std::size_t before = testing::allocation_count.load();
  const PlanResult r = urastar.plan(p);
  const std::size_t during = testing::allocation_count.load() - before;
  const auto passes = r.passes.size();
  ASSERT_GE(passes, 2u);
  ASSERT_GT(r.stats.expanded, 2000u);
  // Per pass: the traced path (grows by doubling) and a copy of it; plus the pass list and first path.
  // (Earlier passes may return longer paths than the last: +6 leaves room for that.)
  const auto per_pass = static_cast<std::size_t>(std::log2(static_cast<double>(r.path.size()))) + 6;
  EXPECT_LE(during, passes * per_pass + 8) << r.stats.expanded << " expansions";
  EXPECT_LE(r.stats.workspace_bytes, 200u * 200u * 32u);
}

}  // namespace
}  // namespace urabench::planners::search
