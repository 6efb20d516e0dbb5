#pragma once
// The URA* authors' fixed start/goal points (shaswata09/Offroad-Path-Planning, data/*.csv), one line
// per problem: `sample_pred_N.png "(x, y)" "(x, y)"` on the 600 x 600 grid. For MRD, sample_pred_N
// is the N-th test image in sorted stem order (PAPER-FACTS.md section 2); each point is snapped to
// the nearest ground-truth-traversable cell.
#include <filesystem>
#include <vector>

#include "urabench/core/cell.hpp"
#include "urabench/datasets/dataset.hpp"
#include "urabench/datasets/problems.hpp"

namespace urabench::datasets {

inline constexpr int kAuthorsGridSide = 600;

struct AuthorsPoint {
  int prediction_index = 0;  // N of sample_pred_N
  core::Cell start;
  core::Cell goal;
  int line = 0;
};
// Throws core::InputError with file:line for malformed lines, duplicate indices, points off the grid.
std::vector<AuthorsPoint> read_authors_points(const std::filesystem::path& path);

struct AuthorsImport {
  std::vector<Problem> problems;  // sorted by image stem; snap_distance = max of start and goal snaps
  std::vector<double> snaps;      // every point's snap distance (start and goal)
  double max_snap() const;
  double median_snap() const;
};
// `test_records`: the dataset's test split sorted by stem (list_split order). Refuses datasets other
// than mrd, indices without an image, and any point farther than max_snap cells from a road.
AuthorsImport import_authors_points(const std::vector<AuthorsPoint>& points,
                                    const std::vector<ImageRecord>& test_records, double max_snap = 10.0);

}  // namespace urabench::datasets
