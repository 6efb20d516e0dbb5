#pragma once
// A search tree over grid cells kept in flat arrays (parent, first child, siblings), so that
// RRA* can cut off the subtree below a cell whose cost changed in time linear in the subtree,
// without hashing or allocating per node.
#include <cstdint>
#include <vector>

namespace urabench::replanning {

class SearchTree {
 public:
  static constexpr std::int32_t kNone = -1;

  void reset(std::size_t n) {
    parent_.assign(n, kNone);
    first_child_.assign(n, kNone);
    next_.assign(n, kNone);
    prev_.assign(n, kNone);
  }
  std::int32_t parent(std::uint32_t i) const noexcept { return parent_[i]; }

  void set_parent(std::uint32_t i, std::uint32_t p) {
    detach(i);
    const auto ii = static_cast<std::int32_t>(i);
    parent_[i] = static_cast<std::int32_t>(p);
    next_[i] = first_child_[p];
    if (first_child_[p] != kNone) prev_[static_cast<std::size_t>(first_child_[p])] = ii;
    first_child_[p] = ii;
  }

  void detach(std::uint32_t i) {
    const std::int32_t p = parent_[i];
    if (p == kNone) return;
    if (prev_[i] != kNone) next_[static_cast<std::size_t>(prev_[i])] = next_[i];
    else first_child_[static_cast<std::size_t>(p)] = next_[i];
    if (next_[i] != kNone) prev_[static_cast<std::size_t>(next_[i])] = prev_[i];
    parent_[i] = next_[i] = prev_[i] = kNone;
  }

  // Appends every proper descendant of `root` to `out` (root excluded), parents before children.
  void descendants(std::uint32_t root, std::vector<std::uint32_t>& out) const {
    const std::size_t begin = out.size();
    for (std::int32_t c = first_child_[root]; c != kNone; c = next_[static_cast<std::size_t>(c)]) {
      out.push_back(static_cast<std::uint32_t>(c));
    }
    for (std::size_t k = begin; k < out.size(); ++k) {
      for (std::int32_t c = first_child_[out[k]]; c != kNone; c = next_[static_cast<std::size_t>(c)]) {
        out.push_back(static_cast<std::uint32_t>(c));
      }
    }
  }

  std::size_t bytes() const noexcept { return 4 * parent_.capacity() * sizeof(std::int32_t); }

 private:
  std::vector<std::int32_t> parent_, first_child_, next_, prev_;
};

}  // namespace urabench::replanning
