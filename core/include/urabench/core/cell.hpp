#pragma once
// A grid cell in image convention: x = column, y = row.
#include <compare>
#include <cstdint>
#include <functional>

namespace urabench::core {

struct Cell {
  int x = 0;
  int y = 0;
  friend constexpr auto operator<=>(const Cell&, const Cell&) = default;
};

}  // namespace urabench::core

template <>
struct std::hash<urabench::core::Cell> {
  std::size_t operator()(const urabench::core::Cell& c) const noexcept {
    return std::hash<std::uint64_t>{}((static_cast<std::uint64_t>(static_cast<std::uint32_t>(c.x)) << 32) |
                                      static_cast<std::uint32_t>(c.y));
  }
};
