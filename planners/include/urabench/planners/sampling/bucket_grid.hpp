#pragma once
// A uniform grid of buckets over the map for the nearest-vertex and radius queries of sampling
// planners (RRT*). With buckets as wide as the query radius a radius query reads at most 3x3
// buckets, and a nearest query reads rings of buckets outward until no closer point can exist.
// Buckets are intrusive singly linked lists in flat arrays: inserting never allocates once the
// capacity has been reserved, and reset() reuses the storage.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "urabench/core/cell.hpp"

namespace urabench::planners::sampling {

class BucketGrid {
 public:
  // Empties the index for a width x height map, buckets of `bucket_size` cells, `capacity` points.
  void reset(int width, int height, double bucket_size, std::size_t capacity) {
    side_ = std::max(1, static_cast<int>(std::ceil(bucket_size)));
    cols_ = (width + side_ - 1) / side_;
    rows_ = (height + side_ - 1) / side_;
    head_.assign(static_cast<std::size_t>(cols_) * static_cast<std::size_t>(rows_), -1);
    next_.clear();
    points_.clear();
    next_.reserve(capacity);
    points_.reserve(capacity);
  }

  // Adds point id = size() at c (ids are dense, in insertion order).
  void insert(core::Cell c) {
    const std::size_t b = bucket(c.x / side_, c.y / side_);
    next_.push_back(head_[b]);
    points_.push_back(c);
    head_[b] = static_cast<std::int32_t>(points_.size() - 1);
  }
  std::size_t size() const { return points_.size(); }

  // Calls visit(id, squared distance) for every point within `radius` of c.
  template <class Visit>
  void for_each_within(core::Cell c, double radius, Visit&& visit) const {
    const double r2 = radius * radius;
    const int reach = static_cast<int>(std::ceil(radius));
    const int bx0 = std::max(0, (c.x - reach) / side_), bx1 = std::min(cols_ - 1, (c.x + reach) / side_);
    const int by0 = std::max(0, (c.y - reach) / side_), by1 = std::min(rows_ - 1, (c.y + reach) / side_);
    for (int by = by0; by <= by1; ++by) {
      for (int bx = bx0; bx <= bx1; ++bx) {
        for (std::int32_t id = head_[bucket(bx, by)]; id >= 0; id = next_[static_cast<std::size_t>(id)]) {
          const double d2 = squared_distance(points_[static_cast<std::size_t>(id)], c);
          if (d2 <= r2) visit(id, d2);
        }
      }
    }
  }

  // The id of a point nearest to c (the first inserted among equals within a bucket order), or -1.
  std::int32_t nearest(core::Cell c) const {
    const int bx = std::clamp(c.x / side_, 0, cols_ - 1), by = std::clamp(c.y / side_, 0, rows_ - 1);
    std::int32_t best = -1;
    double best_d2 = std::numeric_limits<double>::infinity();
    const int max_ring = std::max(cols_, rows_);
    for (int ring = 0; ring <= max_ring; ++ring) {
      // A point in ring r differs from c by more than (r - 1) * side cells along x or y.
      const double bound = static_cast<double>(ring - 1) * side_;
      if (best >= 0 && ring > 0 && bound * bound >= best_d2) break;
      for (int y = by - ring; y <= by + ring; ++y) {
        if (y < 0 || y >= rows_) continue;
        const bool edge_row = y == by - ring || y == by + ring;
        for (int x = bx - ring; x <= bx + ring; x += edge_row ? 1 : 2 * std::max(ring, 1)) {
          if (x < 0 || x >= cols_) continue;
          for (std::int32_t id = head_[bucket(x, y)]; id >= 0; id = next_[static_cast<std::size_t>(id)]) {
            const double d2 = squared_distance(points_[static_cast<std::size_t>(id)], c);
            if (d2 < best_d2 || (d2 == best_d2 && id < best)) {
              best_d2 = d2;
              best = id;
            }
          }
        }
      }
    }
    return best;
  }

  std::size_t bytes() const {
    return head_.capacity() * sizeof(std::int32_t) + next_.capacity() * sizeof(std::int32_t) +
           points_.capacity() * sizeof(core::Cell);
  }

 private:
  static double squared_distance(core::Cell a, core::Cell b) {
    const double dx = a.x - b.x, dy = a.y - b.y;
    return dx * dx + dy * dy;
  }
  std::size_t bucket(int bx, int by) const {
    return static_cast<std::size_t>(by) * static_cast<std::size_t>(cols_) + static_cast<std::size_t>(bx);
  }

  int side_ = 1, cols_ = 0, rows_ = 0;
  std::vector<std::int32_t> head_;
  std::vector<std::int32_t> next_;
  std::vector<core::Cell> points_;
};

}  // namespace urabench::planners::sampling
