// 8-connected component labelling (breadth-first, flat arrays) and nearest-traversable snapping.
#include "urabench/datasets/components.hpp"

#include <cmath>
#include <limits>
#include <vector>

#include "urabench/core/neighbourhood.hpp"

namespace urabench::datasets {

Components label_components(const core::BinaryGrid& mask) {
  Components out{core::Grid<int>(mask.width(), mask.height(), 0), 0};
  std::vector<core::Cell> queue;
  queue.reserve(mask.size());
  for (std::size_t i = 0; i < mask.size(); ++i) {
    if (!mask.at(i) || out.label.at(i) != 0) continue;
    const int id = ++out.count;
    queue.clear();
    queue.push_back(mask.cell(i));
    out.label.at(i) = id;
    for (std::size_t head = 0; head < queue.size(); ++head) {
      const core::Cell c = queue[head];
      for (const core::Step& s : core::kEightNeighbours) {
        const core::Cell n{c.x + s.dx, c.y + s.dy};
        if (!mask.contains(n) || !mask[n] || out.label[n] != 0) continue;
        out.label[n] = id;
        queue.push_back(n);
      }
    }
  }
  return out;
}

std::optional<Snap> snap_to_traversable(const core::BinaryGrid& mask, core::Cell point) {
  if (mask.empty()) return std::nullopt;
  if (mask.contains(point) && mask[point]) return Snap{point, 0.0};
  // Square rings of growing Chebyshev radius r: every cell on ring r is at least r away, so the
  // search stops once the best distance found is <= r.
  const int max_radius = std::max(mask.width(), mask.height()) +
                         std::max(std::abs(point.x), std::abs(point.y));
  long best_d2 = std::numeric_limits<long>::max();
  core::Cell best{};
  for (int r = 1; r <= max_radius; ++r) {
    for (int y = point.y - r; y <= point.y + r; ++y) {
      const bool edge_row = y == point.y - r || y == point.y + r;
      for (int x = point.x - r; x <= point.x + r; x += edge_row ? 1 : 2 * r) {
        const core::Cell c{x, y};
        if (!mask.contains(c) || !mask[c]) continue;
        const long d2 = static_cast<long>(x - point.x) * (x - point.x) + static_cast<long>(y - point.y) * (y - point.y);
        if (d2 < best_d2 || (d2 == best_d2 && (c.y < best.y || (c.y == best.y && c.x < best.x)))) {
          best_d2 = d2;
          best = c;
        }
      }
    }
    if (best_d2 <= static_cast<long>(r) * r) break;
  }
  if (best_d2 == std::numeric_limits<long>::max()) return std::nullopt;
  return Snap{best, std::sqrt(static_cast<double>(best_d2))};
}

}  // namespace urabench::datasets
