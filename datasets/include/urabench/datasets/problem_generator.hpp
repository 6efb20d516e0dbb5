#pragma once
// Random fixed start/goal problems on the ground truth: both ends traversable, in the same
// 8-connected component, and at least a third of the grid side apart (straight line), so that every
// problem is solvable on the true map and not trivially short. Deterministic for the seed.
#include <cstdint>
#include <vector>

#include "urabench/core/grid.hpp"
#include "urabench/datasets/dataset.hpp"
#include "urabench/datasets/problems.hpp"

namespace urabench::datasets {

struct ProblemGeneratorOptions {
  int per_image = 4;
  std::uint64_t seed = 1;
  double min_distance_fraction = 1.0 / 3.0;  // of min(grid width, grid height)
  int max_attempts = 4000;                   // start cells tried before an image is given up
};

// Problems 0..n-1 for one image, n <= per_image; n = 0 when the image has no qualifying pair.
// The stream depends only on (seed, dataset, stem), not on the other images.
std::vector<Problem> generate_problems(const ImageRecord& record, const core::BinaryGrid& truth,
                                       const ProblemGeneratorOptions& options);

}  // namespace urabench::datasets
