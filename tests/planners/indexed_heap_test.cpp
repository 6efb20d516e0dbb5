#include "urabench/planners/search/indexed_heap.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <random>
#include <set>

namespace urabench::planners::search {
namespace {

// Random push / update / remove / pop sequences checked against a std::set of (key, id).
TEST(IndexedHeap, RandomOperationsMatchOrderedSet) {
  constexpr std::uint32_t kIds = 500;
  urabench::planners::search::PositionArray pos(kIds, kNotQueued);
  IndexedHeap<double> heap(&pos);
  std::set<std::pair<double, std::uint32_t>> reference;
  std::map<std::uint32_t, double> key;
  std::mt19937 rng(3);
  std::uniform_int_distribution<std::uint32_t> id_dist(0, kIds - 1);
  std::uniform_real_distribution<double> key_dist(0.0, 100.0);
  for (int op = 0; op < 20000; ++op) {
    const int kind = static_cast<int>(rng() % 4);
    const std::uint32_t id = id_dist(rng);
    if (kind <= 1) {  // push or update (both directions)
      const double k = key_dist(rng);
      if (key.count(id)) reference.erase({key[id], id});
      heap.push_or_update(id, k);
      key[id] = k;
      reference.insert({k, id});
    } else if (kind == 2) {
      heap.remove(id);
      if (key.count(id)) {
        reference.erase({key[id], id});
        key.erase(id);
      }
    } else if (!reference.empty()) {
      ASSERT_DOUBLE_EQ(heap.top_key(), reference.begin()->first);
      const std::uint32_t popped = heap.pop();
      ASSERT_DOUBLE_EQ(key[popped], reference.begin()->first);
      reference.erase({key[popped], popped});
      key.erase(popped);
      ASSERT_FALSE(heap.contains(popped));
    }
    ASSERT_EQ(heap.size(), reference.size());
    if (op % 500 == 0) {
      ASSERT_TRUE(heap.valid());
    }
  }
  ASSERT_TRUE(heap.valid());
}

TEST(IndexedHeap, RebuildRestoresOrderAfterRekeying) {
  urabench::planners::search::PositionArray pos(100, kNotQueued);
  IndexedHeap<double> heap(&pos);
  for (std::uint32_t i = 0; i < 100; ++i) heap.push(i, static_cast<double>(i));
  heap.rebuild([](std::uint32_t id) { return 100.0 - id; });
  ASSERT_TRUE(heap.valid());
  for (std::uint32_t expected = 99; heap.size() > 0; --expected) EXPECT_EQ(heap.pop(), expected);
}

// ARA*'s OPEN u INCONS: ids appended unordered after ordinary pushes and pops, then one rebuild
// with new keys must give a valid heap (positions included) that pops in the new key order.
TEST(IndexedHeap, PushUnorderedThenRebuildPopsInKeyOrder) {
  for (std::uint32_t seed = 1; seed <= 20; ++seed) {
    urabench::planners::search::PositionArray pos(500, kNotQueued);
    IndexedHeap<double, std::less<double>, 4> heap(&pos);
    std::uint64_t state = seed;
    const auto next = [&] {
      state = state * 6364136223846793005ull + 1442695040888963407ull;
      return static_cast<std::uint32_t>(state >> 33);
    };
    std::vector<double> key(500);
    for (std::uint32_t id = 0; id < 300; ++id) heap.push(id, static_cast<double>(next() % 1000));
    for (int k = 0; k < 50; ++k) heap.pop();
    for (std::uint32_t id = 300; id < 500; ++id) heap.push_unordered(id, 0.0);
    for (double& k : key) k = static_cast<double>(next() % 100);  // many ties
    heap.rebuild([&](std::uint32_t id) { return key[id]; });
    ASSERT_TRUE(heap.valid()) << "seed " << seed;
    std::vector<double> expected;
    for (const auto& e : heap.entries()) expected.push_back(key[e.id]);
    std::sort(expected.begin(), expected.end());
    for (const double k : expected) {
      const std::uint32_t id = heap.pop();
      ASSERT_EQ(key[id], k) << "seed " << seed;
      ASSERT_EQ(pos[id], kNotQueued);
    }
  }
}

// rebuild_without: the entries whose new key is cold leave the heap (listed in `out`, no longer
// queued) and the rest pops in the new key order.
TEST(IndexedHeap, RebuildWithoutTakesOutTheColdEntries) {
  for (std::uint32_t seed = 1; seed <= 20; ++seed) {
    urabench::planners::search::PositionArray pos(400, kNotQueued);
    IndexedHeap<double, std::less<double>, 4> heap(&pos);
    std::mt19937 rng(seed);
    std::vector<double> key(400);
    for (std::uint32_t id = 0; id < 400; id += 1 + rng() % 2) heap.push(id, static_cast<double>(rng() % 1000));
    for (double& k : key) k = static_cast<double>(rng() % 100);
    std::vector<std::uint32_t> queued, expected_cold;
    for (const auto& e : heap.entries()) {
      queued.push_back(e.id);
      if (key[e.id] >= 60.0) expected_cold.push_back(e.id);
    }
    std::vector<std::uint32_t> out{7777};  // appended to, not replaced
    heap.rebuild_without([&](std::uint32_t id) { return key[id]; }, [](double k) { return k >= 60.0; }, out);
    ASSERT_TRUE(heap.valid()) << "seed " << seed;
    ASSERT_EQ(out.front(), 7777u);
    std::vector<std::uint32_t> cold(out.begin() + 1, out.end());
    std::sort(cold.begin(), cold.end());
    std::sort(expected_cold.begin(), expected_cold.end());
    EXPECT_EQ(cold, expected_cold) << "seed " << seed;
    for (const std::uint32_t id : cold) EXPECT_FALSE(heap.contains(id));
    ASSERT_EQ(heap.size() + cold.size(), queued.size());
    double last = -1.0;
    while (!heap.empty()) {
      const std::uint32_t id = heap.pop();
      ASSERT_LT(key[id], 60.0);
      ASSERT_GE(key[id], last);
      last = key[id];
    }
  }
}

// pop_leaving_hole(): the root stays empty until the next push fills it (or any other change,
// top(), or fill_hole() fills it as pop() would). Random sequences of every operation, on a
// binary and a 4-ary heap, against a std::set of (key, id): sizes, membership and the pop order
// must match, and the heap must stay valid, below the hole while there is one.
template <unsigned Arity>
void check_hole_against_ordered_set(std::uint32_t seed) {
  constexpr std::uint32_t kIds = 300;
  urabench::planners::search::PositionArray pos(kIds, kNotQueued);
  IndexedHeap<double, std::less<double>, Arity> heap(&pos);
  std::set<std::pair<double, std::uint32_t>> reference;
  std::map<std::uint32_t, double> key;
  std::mt19937 rng(seed);
  const auto pop_min = [&](std::uint32_t popped) {
    ASSERT_FALSE(reference.empty());
    ASSERT_EQ(key.at(popped), reference.begin()->first);  // ties may pop in either order
    reference.erase({key[popped], popped});
    key.erase(popped);
    ASSERT_FALSE(heap.contains(popped));
  };
  bool hole = false;  // the test's own account of when a hole is pending
  int pushes_into_a_hole = 0;
  for (int op = 0; op < 20000; ++op) {
    bool left_hole = false;
    const std::uint32_t id = static_cast<std::uint32_t>(rng() % kIds);
    const double k = static_cast<double>(rng() % 200);  // many ties
    switch (rng() % 8) {
      case 0:
      case 1:  // the search's pattern: pop, then insert successors
        if (!reference.empty()) {
          ASSERT_NO_FATAL_FAILURE(pop_min(heap.pop_leaving_hole()));
          ASSERT_TRUE(heap.valid());  // below the hole
          left_hole = true;
        }
        break;
      case 2:
      case 3:  // insert a new id, or update a queued one either way
        if (key.count(id)) reference.erase({key[id], id});
        pushes_into_a_hole += hole && !key.count(id);
        if (!key.count(id) && rng() % 2 == 0) heap.push(id, k);
        else heap.push_or_update(id, k);
        key[id] = k;
        reference.insert({k, id});
        break;
      case 4:
        heap.remove(id);
        if (key.count(id)) {
          reference.erase({key[id], id});
          key.erase(id);
        }
        break;
      case 5:
        if (!reference.empty()) {
          ASSERT_NO_FATAL_FAILURE(pop_min(heap.pop()));
        }
        break;
      case 6:  // top_key() fills the hole itself; fill_hole() does it explicitly
        if (rng() % 2 == 0) heap.fill_hole();
        if (!reference.empty()) {
          ASSERT_EQ(heap.top_key(), reference.begin()->first);
        }
        ASSERT_TRUE(heap.valid());
        break;
      default:  // a re-key of everything, as between ARA* passes
        if (op % 50 == 0) {
          heap.rebuild([&](std::uint32_t i) { return key.at(i); });
          ASSERT_TRUE(heap.valid());
        }
    }
    ASSERT_EQ(heap.size(), reference.size()) << "op " << op;
    ASSERT_EQ(heap.empty(), reference.empty());
    for (std::uint32_t i = id; i < id + 3 && i < kIds; ++i) ASSERT_EQ(heap.contains(i), key.count(i) == 1);
    hole = left_hole;
  }
  EXPECT_GT(pushes_into_a_hole, 500);
  heap.fill_hole();
  ASSERT_TRUE(heap.valid());
  while (!reference.empty()) ASSERT_NO_FATAL_FAILURE(pop_min(heap.pop()));
  EXPECT_TRUE(heap.empty());
}

TEST(IndexedHeap, PopLeavingHoleMatchesOrderedSet) {
  for (std::uint32_t seed = 1; seed <= 5; ++seed) {
    SCOPED_TRACE(seed);
    check_hole_against_ordered_set<2>(seed);
    check_hole_against_ordered_set<4>(seed);
  }
}

// A push into the hole takes the root's place: nothing else moves below a key that belongs there.
TEST(IndexedHeap, PushIntoTheHoleBecomesTheTopWhenSmallest) {
  urabench::planners::search::PositionArray pos(10, kNotQueued);
  IndexedHeap<double, std::less<double>, 4> heap(&pos);
  for (std::uint32_t i = 1; i < 9; ++i) heap.push(i, 10.0 * i);
  EXPECT_EQ(heap.pop_leaving_hole(), 1u);
  EXPECT_EQ(heap.size(), 7u);
  EXPECT_EQ(pos[1], kNotQueued);
  heap.push(9, 5.0);
  EXPECT_TRUE(heap.valid());
  EXPECT_EQ(heap.top_id(), 9u);
  EXPECT_EQ(heap.size(), 8u);
  EXPECT_EQ(heap.pop_leaving_hole(), 9u);
  EXPECT_EQ(heap.pop(), 2u);  // fills the hole first
  EXPECT_TRUE(heap.valid());
  EXPECT_EQ(heap.size(), 6u);
}

TEST(IndexedHeap, ClearResetsPositions) {
  urabench::planners::search::PositionArray pos(10, kNotQueued);
  IndexedHeap<double> heap(&pos);
  heap.push(3, 1.0);
  heap.push(7, 2.0);
  heap.push(5, 0.5);
  EXPECT_EQ(heap.pop_leaving_hole(), 5u);  // a pending hole is cleared too
  heap.clear();
  EXPECT_TRUE(heap.empty());
  EXPECT_EQ(pos[3], kNotQueued);
  EXPECT_EQ(pos[5], kNotQueued);
  EXPECT_EQ(pos[7], kNotQueued);
}

}  // namespace
}  // namespace urabench::planners::search
