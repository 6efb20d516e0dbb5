#include "urabench/planners/search/index_divider.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

namespace urabench::planners::search {
namespace {

// The oracle is the compiler's / and %; the divisors cover grid widths, powers of two and their
// neighbours, and the ends of the 32-bit range, the numerators every boundary near a multiple.
TEST(IndexDivider, MatchesDivisionAndRemainder) {
  const std::uint32_t top = std::numeric_limits<std::uint32_t>::max();
  std::vector<std::uint32_t> divisors = {1, 2, 3, 5, 7, 10, 255, 256, 257, 512, 600, 1000, 1023, 1024, 1025, 4800,
                                         65535, 65536, 65537, 1u << 31, (1u << 31) - 1, (1u << 31) + 1, top - 1, top};
  std::mt19937 rng(17);
  for (int i = 0; i < 200; ++i) divisors.push_back(rng() | 1u);
  for (int i = 0; i < 200; ++i) divisors.push_back((rng() % 5000) + 1);
  for (const std::uint32_t d : divisors) {
    const IndexDivider div(d);
    ASSERT_EQ(div.divisor(), d);
    std::vector<std::uint32_t> ns = {0, 1, 2, top, top - 1, top / 2, d - 1, d, d == top ? d : d + 1};
    for (std::uint64_t k : {std::uint64_t{2}, std::uint64_t{3}, std::uint64_t{1000}, std::uint64_t{top / d}}) {
      const std::uint64_t m = k * d;
      if (m <= top) ns.push_back(static_cast<std::uint32_t>(m));
      if (m >= 1 && m - 1 <= top) ns.push_back(static_cast<std::uint32_t>(m - 1));
      if (m + 1 <= top) ns.push_back(static_cast<std::uint32_t>(m + 1));
    }
    for (int i = 0; i < 2000; ++i) ns.push_back(static_cast<std::uint32_t>(rng()));
    for (const std::uint32_t n : ns) {
      ASSERT_EQ(div.quotient(n), n / d) << n << " / " << d;
      ASSERT_EQ(div.remainder(n), n % d) << n << " % " << d;
    }
  }
}

TEST(IndexDivider, EveryIndexOfAGrid) {
  for (const std::uint32_t w : {1u, 3u, 512u, 600u}) {
    const IndexDivider div(w);
    for (std::uint32_t n = 0; n < w * 700u; ++n) {
      ASSERT_EQ(div.quotient(n), n / w);
      ASSERT_EQ(div.remainder(n), n % w);
    }
  }
}

TEST(IndexDivider, RefusesZero) { EXPECT_THROW(IndexDivider(0), std::invalid_argument); }

}  // namespace
}  // namespace urabench::planners::search
