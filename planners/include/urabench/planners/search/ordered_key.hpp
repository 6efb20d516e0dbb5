#pragma once
// Heap keys on integers: each double or float is mapped to unsigned bits that compare as the value
// does (strictly monotone, -0 folded into +0), so that comparing keys is integer arithmetic without
// branches, and a 4-ary heap picks its smallest child with masks instead of branches that
// mispredict about half the time. The order is exactly FKey's, then the state's id.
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
// The inverses of ordered_bits.
constexpr double from_ordered_bits(std::uint64_t o) noexcept {
  return std::bit_cast<double>((o >> 63) != 0 ? o & ~(std::uint64_t{1} << 63) : ~o);
}
constexpr float from_ordered_bits(std::uint32_t o) noexcept {
  return std::bit_cast<float>((o >> 31) != 0 ? o & ~(std::uint32_t{1} << 31) : ~o);
}

// FKey's order (f, then h) with the remaining ties broken by the state's id: a total order, held
// in one 128-bit integer compared with one subtraction (cmp + sbb), which is also the whole
// 16-byte heap entry (IndexedHeap stores a key that carries its id as the entry itself). Since no
// two keys are equal, the pop order does not depend on the heap's layout: any correct priority
// queue pops the same sequence. Measurements: docs/benchmarks.md, "Design notes of the search
// headers".
struct TotalFKey {
  std::uint64_t low;   // ordered_bits(h) << 32 | id
  std::uint64_t high;  // ordered_bits(f)

  static constexpr TotalFKey of(double f, float h, std::uint32_t id) noexcept {
    return {(std::uint64_t{ordered_bits(h)} << 32) | id, ordered_bits(f)};
  }
  // The same order with another second key in place of h: `tie` (smaller first), then the id.
  static constexpr TotalFKey with_tie(double f, std::uint32_t tie, std::uint32_t id) noexcept {
    return {(std::uint64_t{tie} << 32) | id, ordered_bits(f)};
  }
  constexpr std::uint32_t id() const noexcept { return static_cast<std::uint32_t>(low); }
  constexpr std::uint64_t f_bits() const noexcept { return high; }  // ordered_bits(f)
  constexpr double f_value() const noexcept { return from_ordered_bits(high); }
  constexpr float h_value() const noexcept { return from_ordered_bits(static_cast<std::uint32_t>(low >> 32)); }
  friend constexpr bool operator<(const TotalFKey& a, const TotalFKey& b) noexcept { return a.bits() < b.bits(); }
  friend constexpr bool operator==(const TotalFKey&, const TotalFKey&) noexcept = default;

 private:
  __extension__ typedef unsigned __int128 Bits;  // a GCC/Clang extension on 64-bit targets
  constexpr Bits bits() const noexcept { return (static_cast<Bits>(high) << 64) | low; }
};
static_assert(sizeof(TotalFKey) == 16);

}  // namespace urabench::planners::search
