#include "urabench/planners/search/ordered_key.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <limits>
#include <random>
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
  std::vector<float> v = special_values<float>();
  std::mt19937 rng(5);
  while (v.size() < 2000) {
    const float x = std::bit_cast<float>(static_cast<std::uint32_t>(rng()));
    if (!std::isnan(x)) v.push_back(x);
  }
  for (const float a : v) {
    for (const float b : v) {
      ASSERT_EQ(a < b, ordered_bits(a) < ordered_bits(b)) << a << " " << b;
      ASSERT_EQ(a == b, ordered_bits(a) == ordered_bits(b)) << a << " " << b;
    }
  }
}

TEST(OrderedBits, RoundTripsEveryDoubleButNegativeZero) {
  for (const double x : sample_doubles()) {
    const double back = from_ordered_bits(ordered_bits(x));
    ASSERT_EQ(std::bit_cast<std::uint64_t>(back), std::bit_cast<std::uint64_t>(x == 0.0 ? 0.0 : x)) << x;
  }
}

// The heap key compares as FKey does, ties in f (broken by h) and full ties included.
TEST(OrderedFKey, ComparesAsFKey) {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> small(-20, 20);  // few distinct values: many ties
  for (int i = 0; i < 200000; ++i) {
    const double fa = small(rng) * 0.25, fb = small(rng) * 0.25;
    const float ha = static_cast<float>(small(rng)), hb = static_cast<float>(small(rng));
    const FKey a{fa, ha}, b{fb, hb};
    ASSERT_EQ(a < b, OrderedFKey::of(fa, ha) < OrderedFKey::of(fb, hb)) << fa << " " << ha << " " << fb << " " << hb;
    ASSERT_EQ(OrderedFKey::of(fa, ha).f_value(), fa);
  }
}

// Swapping FKey for OrderedFKey in a 4-ary heap must not change which id pops when, ties included:
// URA*'s expansion counts rely on it. Both heaps see the same random operations.
TEST(OrderedFKey, HeapPopsTheSameIdsAsAnFKeyHeap) {
  constexpr std::uint32_t kIds = 400;
  std::vector<std::int32_t> pos_a(kIds, kNotQueued), pos_b(kIds, kNotQueued);
  IndexedHeap<FKey, std::less<FKey>, 4> a(&pos_a);
  IndexedHeap<OrderedFKey, std::less<OrderedFKey>, 4> b(&pos_b);
  std::mt19937 rng(9);
  for (int op = 0; op < 50000; ++op) {
    const std::uint32_t id = rng() % kIds;
    if (rng() % 3 != 0) {
      const double f = static_cast<int>(rng() % 64) - 32.0;
      const float h = static_cast<float>(rng() % 4);
      a.push_or_update(id, {f, h});
      b.push_or_update(id, OrderedFKey::of(f, h));
    } else if (!a.empty()) {
      ASSERT_EQ(a.pop(), b.pop()) << "operation " << op;
    }
    ASSERT_EQ(a.size(), b.size());
  }
  ASSERT_TRUE(b.valid());
}

}  // namespace
}  // namespace urabench::planners::search
