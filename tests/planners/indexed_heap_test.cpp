#include "urabench/planners/search/indexed_heap.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <random>
#include <set>

#include "urabench/planners/search/ordered_key.hpp"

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

// pop() on keys that name their id (TotalFKey) leaves the root empty until the next push fills it;
// any other change fills it first, and top() reads the minimum through it without filling it.
// Random sequences of every operation, on a binary and a 4-ary heap, against a std::set of keys:
// sizes, membership and the exact pop order (the order is total) must match, and the heap must
// stay valid, below the hole while there is one.
template <unsigned Arity>
void check_hole_against_ordered_set(std::uint32_t seed) {
  constexpr std::uint32_t kIds = 300;
  urabench::planners::search::PositionArray pos(kIds, kNotQueued);
  IndexedHeap<TotalFKey, std::less<TotalFKey>, Arity> heap(&pos);
  static_assert(decltype(heap)::kDefersRootRepair);
  const auto& reader = heap;  // top() through a const reference: it cannot fill the hole
  std::set<TotalFKey> reference;
  std::map<std::uint32_t, TotalFKey> key;
  std::mt19937 rng(seed);
  const auto pop_min = [&](std::uint32_t popped) {
    ASSERT_FALSE(reference.empty());
    ASSERT_EQ(popped, reference.begin()->id());
    reference.erase(reference.begin());
    key.erase(popped);
    ASSERT_FALSE(heap.contains(popped));
  };
  int pushes_into_a_hole = 0, tops_through_a_hole = 0;
  for (int op = 0; op < 20000; ++op) {
    const std::uint32_t id = static_cast<std::uint32_t>(rng() % kIds);
    // many ties in f and h: the id decides
    const TotalFKey k = TotalFKey::of(static_cast<double>(rng() % 200), static_cast<float>(rng() % 2), id);
    switch (rng() % 8) {
      case 0:
      case 1:
      case 5:  // the search's pattern: pop, then insert successors
        if (!reference.empty()) {
          ASSERT_NO_FATAL_FAILURE(pop_min(heap.pop()));
          ASSERT_TRUE(heap.has_hole_for_testing());
          ASSERT_TRUE(heap.valid());  // below the hole
        }
        break;
      case 2:
      case 3:  // insert a new id, or update a queued one either way
        if (key.count(id)) reference.erase(key.at(id));
        pushes_into_a_hole += heap.has_hole_for_testing() && !key.count(id);
        if (!key.count(id) && rng() % 2 == 0) heap.push(id, k);
        else heap.push_or_update(id, k);
        key.insert_or_assign(id, k);
        reference.insert(k);
        break;
      case 4:
        heap.remove(id);
        if (key.count(id)) {
          reference.erase(key.at(id));
          key.erase(id);
        }
        break;
      case 6:
        if (!reference.empty()) {
          const bool hole = heap.has_hole_for_testing();
          tops_through_a_hole += hole;
          ASSERT_EQ(reader.top_key(), *reference.begin());
          ASSERT_EQ(reader.top_id(), reference.begin()->id());
          ASSERT_EQ(heap.has_hole_for_testing(), hole);  // top() left it as it was
        }
        ASSERT_TRUE(heap.valid());
        break;
      default:  // a re-key of everything, as between ARA* passes
        if (op % 50 == 0) {
          heap.rebuild([&](std::uint32_t i) { return key.at(i); });
          ASSERT_FALSE(heap.has_hole_for_testing());
          ASSERT_TRUE(heap.valid());
        }
    }
    ASSERT_EQ(heap.size(), reference.size()) << "op " << op;
    ASSERT_EQ(heap.empty(), reference.empty());
    for (std::uint32_t i = id; i < id + 3 && i < kIds; ++i) ASSERT_EQ(heap.contains(i), key.count(i) == 1);
  }
  EXPECT_GT(pushes_into_a_hole, 500);
  EXPECT_GT(tops_through_a_hole, 100);
  while (!reference.empty()) ASSERT_NO_FATAL_FAILURE(pop_min(heap.pop()));
  EXPECT_TRUE(heap.empty());
}

TEST(IndexedHeap, PopLeavesAHoleOnlyForKeysThatNameTheirIdAndMatchesOrderedSet) {
  for (std::uint32_t seed = 1; seed <= 5; ++seed) {
    SCOPED_TRACE(seed);
    check_hole_against_ordered_set<2>(seed);
    check_hole_against_ordered_set<4>(seed);
  }
}

// A push into the hole takes the root's place: nothing else moves below a key that belongs there.
// With a hole, top() is the entry that filling it would bring up.
TEST(IndexedHeap, PushIntoTheHoleBecomesTheTopWhenSmallest) {
  urabench::planners::search::PositionArray pos(10, kNotQueued);
  IndexedHeap<TotalFKey, std::less<TotalFKey>, 4> heap(&pos);
  const auto key = [](std::uint32_t id, double f) { return TotalFKey::of(f, 0.0f, id); };
  for (std::uint32_t i = 1; i < 9; ++i) heap.push(i, key(i, 10.0 * i));
  EXPECT_EQ(heap.pop(), 1u);
  EXPECT_TRUE(heap.has_hole_for_testing());
  EXPECT_EQ(heap.size(), 7u);
  EXPECT_EQ(pos[1], kNotQueued);
  EXPECT_EQ(heap.top_id(), 2u);
  EXPECT_TRUE(heap.has_hole_for_testing());
  heap.push(9, key(9, 5.0));
  EXPECT_FALSE(heap.has_hole_for_testing());
  EXPECT_TRUE(heap.valid());
  EXPECT_EQ(heap.top_id(), 9u);
  EXPECT_EQ(heap.size(), 8u);
  EXPECT_EQ(heap.pop(), 9u);
  EXPECT_EQ(heap.pop(), 2u);  // fills the first hole, leaves another
  EXPECT_TRUE(heap.valid());
  EXPECT_EQ(heap.size(), 6u);
  EXPECT_EQ(heap.top_id(), 3u);
}

// Keys with ties and no id (FKey, double): pop() restores the root at once, so equal keys pop in
// the order the layout gives, as the A* family's counters were measured with.
TEST(IndexedHeap, PopRestoresTheRootAtOnceForKeysWithoutId) {
  urabench::planners::search::PositionArray pos(10, kNotQueued);
  IndexedHeap<double, std::less<double>, 4> heap(&pos);
  static_assert(!decltype(heap)::kDefersRootRepair);
  for (std::uint32_t i = 0; i < 9; ++i) heap.push(i, static_cast<double>(i % 3));
  while (!heap.empty()) {
    heap.pop();
    EXPECT_FALSE(heap.has_hole_for_testing());
    EXPECT_TRUE(heap.valid());
  }
}

TEST(IndexedHeap, ClearResetsPositions) {
  urabench::planners::search::PositionArray pos(10, kNotQueued);
  IndexedHeap<TotalFKey> heap(&pos);
  heap.push(3, TotalFKey::of(1.0, 0.0f, 3));
  heap.push(7, TotalFKey::of(2.0, 0.0f, 7));
  heap.push(5, TotalFKey::of(0.5, 0.0f, 5));
  EXPECT_EQ(heap.pop(), 5u);
  ASSERT_TRUE(heap.has_hole_for_testing());  // a pending hole is cleared too
  heap.clear();
  EXPECT_TRUE(heap.empty());
  EXPECT_EQ(pos[3], kNotQueued);
  EXPECT_EQ(pos[5], kNotQueued);
  EXPECT_EQ(pos[7], kNotQueued);
}

}  // namespace
}  // namespace urabench::planners::search
