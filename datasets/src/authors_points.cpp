// Importing the URA* authors' fixed start/goal points (format and mapping in authors_points.hpp).
#include "urabench/datasets/authors_points.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <fstream>
#include <map>
#include <regex>

#include "urabench/core/error.hpp"
#include "urabench/core/input_file.hpp"
#include "urabench/datasets/components.hpp"
#include "urabench/datasets/scene.hpp"

namespace urabench::datasets {

std::vector<AuthorsPoint> read_authors_points(const std::filesystem::path& path) {
  std::ifstream in = core::open_input_file(path, std::ios::in);
  static const std::regex row(
      R"re(^\s*sample_pred_(\d+)\.png\s+"\(\s*(-?\d+)\s*,\s*(-?\d+)\s*\)"\s+"\(\s*(-?\d+)\s*,\s*(-?\d+)\s*\)"\s*$)re");
  std::vector<AuthorsPoint> out;
  std::map<int, int> seen;
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::smatch m;
    if (!std::regex_match(line, m, row)) {
      throw core::InputError(fmt::format("{}:{}: expected `sample_pred_N.png \"(x, y)\" \"(x, y)\"`, got '{}'",
                                         path.string(), n, line));
    }
    AuthorsPoint p;
    try {
      p.prediction_index = std::stoi(m[1].str());
      p.start = {std::stoi(m[2].str()), std::stoi(m[3].str())};
      p.goal = {std::stoi(m[4].str()), std::stoi(m[5].str())};
    } catch (const std::out_of_range&) {
      throw core::InputError(fmt::format("{}:{}: number out of range", path.string(), n));
    }
    p.line = n;
    for (const core::Cell c : {p.start, p.goal}) {
      if (c.x < 0 || c.y < 0 || c.x >= kAuthorsGridSide || c.y >= kAuthorsGridSide) {
        throw core::InputError(fmt::format("{}:{}: point ({}, {}) is outside the {}x{} grid", path.string(), n, c.x,
                                           c.y, kAuthorsGridSide, kAuthorsGridSide));
      }
    }
    if (const auto [it, inserted] = seen.emplace(p.prediction_index, n); !inserted) {
      throw core::InputError(fmt::format("{}:{}: sample_pred_{} already given on line {}", path.string(), n,
                                         p.prediction_index, it->second));
    }
    out.push_back(p);
  }
  return out;
}

double AuthorsImport::max_snap() const { return snaps.empty() ? 0.0 : *std::max_element(snaps.begin(), snaps.end()); }

double AuthorsImport::median_snap() const {
  if (snaps.empty()) return 0.0;
  std::vector<double> s = snaps;
  std::sort(s.begin(), s.end());
  const std::size_t n = s.size();
  return n % 2 ? s[n / 2] : 0.5 * (s[n / 2 - 1] + s[n / 2]);
}

AuthorsImport import_authors_points(const std::vector<AuthorsPoint>& points, const std::vector<ImageRecord>& test_records,
                                    double max_snap) {
  if (!test_records.empty() && (test_records.front().dataset != "mrd" || test_records.front().split != "test")) {
    throw core::InputError(fmt::format(
        "the authors' point files can only be mapped to the MRD test split (sample_pred_N = N-th test image); "
        "their DeepGlobe and CAVS indices refer to images that are not available (got {}/{})",
        test_records.front().dataset, test_records.front().split));
  }
  for (const AuthorsPoint& p : points) {  // all indices first: a file for another dataset fails here
    if (p.prediction_index < 0 || static_cast<std::size_t>(p.prediction_index) >= test_records.size()) {
      throw core::InputError(fmt::format("line {}: sample_pred_{} has no MRD test image (the split has {})", p.line,
                                         p.prediction_index, test_records.size()));
    }
  }
  AuthorsImport out;
  for (const AuthorsPoint& p : points) {
    const ImageRecord& record = test_records[static_cast<std::size_t>(p.prediction_index)];
    const core::BinaryGrid truth = load_ground_truth(record, kAuthorsGridSide, kAuthorsGridSide);
    Problem problem;
    problem.dataset = record.dataset;
    problem.split = record.split;
    problem.image = record.stem;
    problem.grid_width = kAuthorsGridSide;
    problem.grid_height = kAuthorsGridSide;
    std::array<core::Cell*, 2> ends{&problem.start, &problem.goal};
    std::array<core::Cell, 2> given{p.start, p.goal};
    for (std::size_t k = 0; k < 2; ++k) {
      const std::optional<Snap> snap = snap_to_traversable(truth, given[k]);
      if (!snap || snap->distance > max_snap) {
        throw core::InputError(fmt::format(
            "line {}: sample_pred_{} ({}, {}) is {} from a traversable cell of {} (limit {} cells): the points do not "
            "match this image",
            p.line, p.prediction_index, given[k].x, given[k].y,
            snap ? fmt::format("{:.1f} cells", snap->distance) : std::string("infinitely far"), record.stem, max_snap));
      }
      *ends[k] = snap->cell;
      out.snaps.push_back(snap->distance);
      problem.snap_distance = std::max(problem.snap_distance, snap->distance);
    }
    out.problems.push_back(std::move(problem));
  }
  std::sort(out.problems.begin(), out.problems.end(),
            [](const Problem& a, const Problem& b) { return a.image < b.image; });
  for (std::size_t i = 1; i < out.problems.size(); ++i) {
    if (out.problems[i].image == out.problems[i - 1].image) out.problems[i].id = out.problems[i - 1].id + 1;
  }
  return out;
}

}  // namespace urabench::datasets
