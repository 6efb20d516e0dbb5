#include "urabench/planners/search/ordered_key.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <random>
#include <set>
#include <tuple>
#include <vector>

#include "urabench/planners/search/grid_workspace.hpp"
#include "urabench/planners/search/indexed_heap.hpp"

namespace urabench::planners::search {
namespace {

template <class T>
std::vector<T> special_values() {
  using L = std::numeric_limits<T>;
  return {-L::infinity(), -L::max(), T(-1e10), T(-1), -L::min(), -L::denorm_min(), T(-0.0), T(0.0),
          L::denorm_min(), L::min(), T(0.5), T(1), T(1e10), L::max(), L::infinity()};
}

// Doubles with random bit patterns (every exponent), NaN left out, plus the special values.
std::vector<double> sample_doubles() {
  std::vector<double> v = special_values<double>();
  std::mt19937_64 rng(11);
  while (v.size() < 2000) {
    const double x = std::bit_cast<double>(rng());
    if (!std::isnan(x)) v.push_back(x);
  }
  return v;
}

// The same for floats.
std::vector<float> sample_floats() {
  std::vector<float> v = special_values<float>();
  std::mt19937 rng(5);
  while (v.size() < 2000) {
    const float x = std::bit_cast<float>(static_cast<std::uint32_t>(rng()));
    if (!std::isnan(x)) v.push_back(x);
  }
  return v;
}

TEST(OrderedBits, DoubleOrderIsTheValuesOrder) {
  const std::vector<double> v = sample_doubles();
  for (const double a : v) {
    for (const double b : v) {
      ASSERT_EQ(a < b, ordered_bits(a) < ordered_bits(b)) << a << " " << b;
      ASSERT_EQ(a == b, ordered_bits(a) == ordered_bits(b)) << a << " " << b;  // -0 == +0 too
    }
  }
}

TEST(OrderedBits, FloatOrderIsTheValuesOrder) {
  const std::vector<float> v = sample_floats();
  for (const float a : v) {
    for (const float b : v) {
      ASSERT_EQ(a < b, ordered_bits(a) < ordered_bits(b)) << a << " " << b;
      ASSERT_EQ(a == b, ordered_bits(a) == ordered_bits(b)) << a << " " << b;
    }
  }
}

TEST(OrderedBits, RoundTripsEveryFloatButNegativeZero) {
  for (const float x : sample_floats()) {
    const float back = from_ordered_bits(ordered_bits(x));
    ASSERT_EQ(std::bit_cast<std::uint32_t>(back), std::bit_cast<std::uint32_t>(x == 0.0f ? 0.0f : x)) << x;
  }
}

TEST(OrderedBits, RoundTripsEveryDoubleButNegativeZero) {
  for (const double x : sample_doubles()) {
    const double back = from_ordered_bits(ordered_bits(x));
    ASSERT_EQ(std::bit_cast<std::uint64_t>(back), std::bit_cast<std::uint64_t>(x == 0.0 ? 0.0 : x)) << x;
  }
}

// TotalFKey orders as (f, h, id) lexicographically: FKey's order, then the id.
TEST(TotalFKey, ComparesAsFThenHThenId) {
  std::mt19937 rng(13);
  std::uniform_int_distribution<int> small(-20, 20);  // few distinct values: many ties
  for (int i = 0; i < 200000; ++i) {
    const double fa = small(rng) * 0.25, fb = small(rng) * 0.25;
    const float ha = static_cast<float>(small(rng)), hb = static_cast<float>(small(rng));
    const std::uint32_t ia = rng() % 4, ib = i % 7 == 0 ? 0xffffffffu : rng() % 4;
    const auto a = TotalFKey::of(fa, ha, ia), b = TotalFKey::of(fb, hb, ib);
    const FKey fka{fa, ha}, fkb{fb, hb};
    const bool expected = fka < fkb || (!(fkb < fka) && ia < ib);
    ASSERT_EQ(a < b, expected) << fa << " " << ha << " " << ia << " / " << fb << " " << hb << " " << ib;
    ASSERT_EQ(a.id(), ia);
    ASSERT_EQ(a.f_value(), fa);
    ASSERT_EQ(a.h_value(), ha);
    ASSERT_EQ(a.f_bits(), ordered_bits(fa));
  }
  // Every sign of f and h and the extreme ids.
  for (const double f : special_values<double>()) {
    for (const float h : special_values<float>()) {
      const auto lo = TotalFKey::of(f, h, 0), hi = TotalFKey::of(f, h, 0xffffffffu);
      ASSERT_TRUE(lo < hi);
      ASSERT_FALSE(hi < lo);
      ASSERT_EQ(lo < TotalFKey::of(f, h, 0), false);
    }
  }
}

// A heap of keys that carry their id stores no id beside them, and pops exactly in (f, h, id)
// order under random pushes, updates either way, removals and pops (a std::set as the oracle).
TEST(TotalFKey, HeapPopsInTotalOrder) {
  constexpr std::uint32_t kIds = 400;
  using Heap = IndexedHeap<TotalFKey, std::less<TotalFKey>, 4>;
  static_assert(sizeof(Heap::Entry) == 16);
  urabench::planners::search::PositionArray pos(kIds, kNotQueued);
  Heap heap(&pos);
  std::set<std::tuple<double, float, std::uint32_t>> reference;
  std::vector<std::tuple<double, float, std::uint32_t>> current(kIds);
  std::mt19937 rng(17);
  for (int op = 0; op < 60000; ++op) {
    const std::uint32_t id = rng() % kIds;
    const int kind = static_cast<int>(rng() % 6);
    if (kind <= 2) {
      const double f = static_cast<int>(rng() % 32) - 16.0;
      const float h = static_cast<float>(rng() % 3);
      if (heap.contains(id)) reference.erase(current[id]);
      current[id] = {f, h, id};
      reference.insert(current[id]);
      heap.push_or_update(id, TotalFKey::of(f, h, id));
    } else if (kind == 3) {
      if (heap.contains(id)) reference.erase(current[id]);
      heap.remove(id);
    } else if (!reference.empty()) {
      ASSERT_EQ(heap.top_id(), std::get<2>(*reference.begin()));
      ASSERT_EQ(heap.pop(), std::get<2>(*reference.begin())) << "operation " << op;
      reference.erase(reference.begin());
    }
    ASSERT_EQ(heap.size(), reference.size());
  }
  ASSERT_TRUE(heap.valid());
}

// Rebuilding with new keys (ARA*'s re-key between passes) keeps the carried ids right.
TEST(TotalFKey, RebuildRekeysByTheCarriedId) {
  urabench::planners::search::PositionArray pos(64, kNotQueued);
  IndexedHeap<TotalFKey, std::less<TotalFKey>, 4> heap(&pos);
  for (std::uint32_t i = 0; i < 40; ++i) heap.push(i, TotalFKey::of(static_cast<double>(i), 0.0f, i));
  for (std::uint32_t i = 40; i < 64; ++i) heap.push_unordered(i, TotalFKey::of(0.0, 0.0f, i));
  heap.rebuild([](std::uint32_t id) { return TotalFKey::of(id % 8, 0.0f, id); });  // many f ties
  ASSERT_TRUE(heap.valid());
  std::vector<std::uint32_t> popped;
  while (!heap.empty()) popped.push_back(heap.pop());
  std::vector<std::uint32_t> expected(64);
  for (std::uint32_t i = 0; i < 64; ++i) expected[i] = i;
  std::sort(expected.begin(), expected.end(), [](std::uint32_t a, std::uint32_t b) { return std::pair(a % 8, a) < std::pair(b % 8, b); });
  EXPECT_EQ(popped, expected);
}

}  // namespace
}  // namespace urabench::planners::search
