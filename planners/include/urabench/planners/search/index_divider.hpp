#pragma once
// A cell index's column and row without a division instruction: the search loops split every
// expanded index into x = i % width and y = i / width, and a 32-bit div (14-40 cycles on the
// machines here) sat on the path from the pop to the neighbour loads. Lemire, Kaser & Kurz 2019
// ("Faster remainder by direct computation: applications to compilers and software libraries",
// Software: Practice and Experience 49(6)) prove that with M = floor((2^64 - 1) / d) + 1,
// floor(n / d) = floor(M * n / 2^64) and n mod d = floor((M * n mod 2^64) * d / 2^64) for every
// 32-bit n and 1 < d < 2^32; d = 1 (M wraps to 0) is kept apart. tests/planners/index_divider_test.cpp
// checks both against the / and % operators.
#include <cstdint>
#include <stdexcept>

namespace urabench::planners::search {

class IndexDivider {
  __extension__ using Wide = unsigned __int128;  // GCC's and Clang's; the mulhi of x86-64 and AArch64

 public:
  explicit IndexDivider(std::uint32_t divisor) : d_(divisor), m_(divisor > 1 ? ~std::uint64_t{0} / divisor + 1 : 0) {
    if (divisor == 0) throw std::invalid_argument("IndexDivider: division by zero");
  }
  std::uint32_t divisor() const noexcept { return d_; }
  [[gnu::always_inline]] std::uint32_t quotient(std::uint32_t n) const noexcept {
    return m_ == 0 ? n : static_cast<std::uint32_t>((static_cast<Wide>(m_) * n) >> 64);
  }
  [[gnu::always_inline]] std::uint32_t remainder(std::uint32_t n) const noexcept {
    const std::uint64_t low = m_ * n;
    return static_cast<std::uint32_t>((static_cast<Wide>(low) * d_) >> 64);
  }

 private:
  std::uint32_t d_;
  std::uint64_t m_;
};

}  // namespace urabench::planners::search
