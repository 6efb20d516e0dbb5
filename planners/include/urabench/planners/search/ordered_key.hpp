#pragma once
// FKey's order (f, then h) on integers: each value is mapped to unsigned bits that compare as the
// value does, so that the comparison is two integer compares the compiler turns into flag
// arithmetic, and a 4-ary heap picks its smallest child with conditional moves instead of
// branches that mispredict about half the time. The order is exactly FKey's (the mapping is
// strictly monotone and -0 is folded into +0), so a search pops the same states in the same
// order. With FKey's double compares the same heap measured no faster (BM_PerProblem/urastar:
// integer keys 5 % faster; IndexedHeap's 4-ary tournament needs both).
#include <bit>
#include <cstdint>

namespace urabench::planners::search {

// Monotone: a < b (as doubles, no NaN) exactly when ordered_bits(a) < ordered_bits(b).
constexpr std::uint64_t ordered_bits(double x) noexcept {
  const auto u = std::bit_cast<std::uint64_t>(x + 0.0);  // + 0.0 turns -0 into +0
  return (u >> 63) != 0 ? ~u : u | (std::uint64_t{1} << 63);
}
constexpr std::uint32_t ordered_bits(float x) noexcept {
  const auto u = std::bit_cast<std::uint32_t>(x + 0.0f);
  return (u >> 31) != 0 ? ~u : u | (std::uint32_t{1} << 31);
}
// The inverse of ordered_bits(double).
constexpr double from_ordered_bits(std::uint64_t o) noexcept {
  return std::bit_cast<double>((o >> 63) != 0 ? o & ~(std::uint64_t{1} << 63) : ~o);
}

// 12 bytes packed, so a heap entry (key + 32-bit id) stays 16 bytes, as with FKey.
struct [[gnu::packed]] OrderedFKey {
  std::uint64_t f;
  std::uint32_t h;

  static constexpr OrderedFKey of(double f, float h) noexcept { return {ordered_bits(f), ordered_bits(h)}; }
  constexpr double f_value() const noexcept { return from_ordered_bits(f); }
  // Non-short-circuit on purpose: no branch.
  friend constexpr bool operator<(const OrderedFKey& a, const OrderedFKey& b) noexcept {
    return (a.f < b.f) | ((a.f == b.f) & (a.h < b.h));
  }
};
static_assert(sizeof(OrderedFKey) == 12);

}  // namespace urabench::planners::search
