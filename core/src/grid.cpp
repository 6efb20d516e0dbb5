#include "urabench/core/grid.hpp"

#include <cmath>

#include "urabench/core/bresenham.hpp"
#include "urabench/core/neighbourhood.hpp"

namespace urabench::core {

BinaryGrid threshold(const ProbabilityGrid& probability, float threshold) {
  BinaryGrid out(probability.width(), probability.height(), 0);
  const auto in = probability.values();
  auto dst = out.values();
  for (std::size_t i = 0; i < in.size(); ++i) dst[i] = in[i] >= threshold ? 1 : 0;
  return out;
}

double euclidean_distance(Cell a, Cell b) {
  return std::hypot(static_cast<double>(a.x - b.x), static_cast<double>(a.y - b.y));
}

std::vector<Cell> bresenham_line(Cell from, Cell to) {
  std::vector<Cell> cells;
  cells.reserve(static_cast<std::size_t>(std::max(std::abs(to.x - from.x), std::abs(to.y - from.y))) + 1);
  bresenham(from, to, [&](Cell c) {
    cells.push_back(c);
    return true;
  });
  return cells;
}

}  // namespace urabench::core
