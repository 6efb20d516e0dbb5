#pragma once
// Grid<T>: a width x height field stored flat in row-major order (index = y * width + x).
#include <cassert>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "urabench/core/cell.hpp"

namespace urabench::core {

template <class T>
class Grid {
 public:
  Grid() = default;
  Grid(int width, int height, T fill = T{})
      : width_(width), height_(height),
        values_(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), fill) {
    assert(width >= 0 && height >= 0);
  }

  int width() const noexcept { return width_; }
  int height() const noexcept { return height_; }
  std::size_t size() const noexcept { return values_.size(); }
  bool empty() const noexcept { return values_.empty(); }

  bool contains(Cell c) const noexcept {
    return c.x >= 0 && c.y >= 0 && c.x < width_ && c.y < height_;
  }
  std::size_t index(Cell c) const noexcept {
    assert(contains(c));
    return static_cast<std::size_t>(c.y) * static_cast<std::size_t>(width_) +
           static_cast<std::size_t>(c.x);
  }
  Cell cell(std::size_t index) const noexcept {
    assert(index < values_.size());
    return {static_cast<int>(index % static_cast<std::size_t>(width_)),
            static_cast<int>(index / static_cast<std::size_t>(width_))};
  }

  T& operator[](Cell c) noexcept { return values_[index(c)]; }
  const T& operator[](Cell c) const noexcept { return values_[index(c)]; }
  T& at(std::size_t i) noexcept {
    assert(i < values_.size());
    return values_[i];
  }
  const T& at(std::size_t i) const noexcept {
    assert(i < values_.size());
    return values_[i];
  }

  std::span<T> values() noexcept { return values_; }
  std::span<const T> values() const noexcept { return values_; }
  T* data() noexcept { return values_.data(); }
  const T* data() const noexcept { return values_.data(); }

  friend bool operator==(const Grid&, const Grid&) = default;

 private:
  int width_ = 0;
  int height_ = 0;
  std::vector<T> values_;
};

// Per-cell probability that the cell is traversable, M(s) in [0, 1].
using ProbabilityGrid = Grid<float>;
// Per-cell 0/1 traversability (1 = traversable), e.g. a ground-truth mask or a thresholded map.
using BinaryGrid = Grid<std::uint8_t>;

// Cells with M(s) >= threshold become traversable (the paper's A*: 0.5, A**: 0.3).
BinaryGrid threshold(const ProbabilityGrid& probability, float threshold);

}  // namespace urabench::core
