#pragma once
// RRA*'s search tree over grid cells: one parent per cell, nothing else. A parent is always one of
// its children's eight neighbours, so the subtree below a cell is found by scanning neighbours for
// cells whose parent it is, in time linear in the subtree. Child lists would save the scan but
// cost 12 more bytes a cell (first child, next and previous sibling), which took RRA* over 32.
#include <cstdint>
#include <vector>

#include "urabench/core/neighbourhood.hpp"

namespace urabench::replanning {

class SearchTree {
 public:
  static constexpr std::int32_t kNone = -1;

  void reset(int width, int height) {
    width_ = width;
    height_ = height;
    parent_.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), kNone);
  }
  std::int32_t parent(std::uint32_t i) const noexcept { return parent_[i]; }
  // p must be an 8-neighbour of i (descendants() relies on it).
  void set_parent(std::uint32_t i, std::uint32_t p) noexcept { parent_[i] = static_cast<std::int32_t>(p); }
  void detach(std::uint32_t i) noexcept { parent_[i] = kNone; }

  // Appends every proper descendant of `root` to `out` (root excluded), parents before children.
  void descendants(std::uint32_t root, std::vector<std::uint32_t>& out) const {
    const std::size_t begin = out.size();
    append_children(root, out);
    for (std::size_t k = begin; k < out.size(); ++k) append_children(out[k], out);
  }

  std::size_t bytes() const noexcept { return parent_.capacity() * sizeof(std::int32_t); }

 private:
  void append_children(std::uint32_t p, std::vector<std::uint32_t>& out) const {
    const int x = static_cast<int>(p % static_cast<std::uint32_t>(width_));
    const int y = static_cast<int>(p / static_cast<std::uint32_t>(width_));
    const auto parent_of = static_cast<std::int32_t>(p);
    core::for_each_neighbour_index(p, x, y, width_, height_, [&](std::uint32_t t, core::Step) __attribute__((always_inline)) {
      if (parent_[t] == parent_of) out.push_back(t);
    });
  }

  int width_ = 0, height_ = 0;
  std::vector<std::int32_t> parent_;
};

}  // namespace urabench::replanning
