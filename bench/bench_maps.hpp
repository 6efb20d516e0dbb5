#pragma once
// Fixed maps for benchmarks that need no data on disk: a seeded field of soft blobs whose
// thresholded version has long detours, so A* does real work.
#include <cmath>
#include <random>

#include "urabench/core/grid.hpp"

namespace urabench::bench {

inline core::ProbabilityGrid blob_map(int side, std::uint64_t seed = 1) {
  std::mt19937_64 rng(seed);
  core::ProbabilityGrid g(side, side, 0.9f);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const int blobs = side * side / 900;
  for (int b = 0; b < blobs; ++b) {
    const double cx = u(rng) * side, cy = u(rng) * side, r = 3.0 + u(rng) * side / 40.0;
    const int x0 = std::max(0, static_cast<int>(cx - r)), x1 = std::min(side - 1, static_cast<int>(cx + r));
    const int y0 = std::max(0, static_cast<int>(cy - r)), y1 = std::min(side - 1, static_cast<int>(cy + r));
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) {
        const double d = std::hypot(x - cx, y - cy) / r;
        if (d < 1.0) g[{x, y}] = std::min(g[{x, y}], static_cast<float>(0.9 * d * d));
      }
    }
  }
  // Keep the benchmark corners free so that problems between them are always posed.
  for (int y = 0; y < 12; ++y) {
    for (int x = 0; x < 12; ++x) {
      g[{x, y}] = g[{side - 1 - x, side - 1 - y}] = 0.9f;
    }
  }
  return g;
}

}  // namespace urabench::bench
