// Map structure; see map_structure.hpp.
#include "urabench/analysis/map_structure.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <numeric>
#include <opencv2/imgproc.hpp>

#include "urabench/core/error.hpp"

namespace urabench::analysis {
namespace {

// Sizes of the 8-connected components of the non-zero cells of `mask` (CV_8U).
std::vector<int> component_sizes(const cv::Mat& mask) {
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S);
  std::vector<int> sizes;
  sizes.reserve(static_cast<std::size_t>(std::max(0, n - 1)));
  for (int i = 1; i < n; ++i) sizes.push_back(stats.at<int>(i, cv::CC_STAT_AREA));
  return sizes;
}

// Label of each cell's 8-connected component of {M >= threshold}, with `passable` cells forced in.
cv::Mat component_labels(const core::ProbabilityGrid& p, float threshold,
                         const std::vector<std::pair<core::Cell, core::Cell>>& problems) {
  cv::Mat mask(p.height(), p.width(), CV_8U);
  for (int y = 0; y < p.height(); ++y) {
    for (int x = 0; x < p.width(); ++x) mask.at<std::uint8_t>(y, x) = p[{x, y}] >= threshold ? 1 : 0;
  }
  for (const auto& [start, goal] : problems) {
    mask.at<std::uint8_t>(start.y, start.x) = 1;
    mask.at<std::uint8_t>(goal.y, goal.x) = 1;
  }
  cv::Mat labels;
  cv::connectedComponents(mask, labels, 8, CV_32S);
  return labels;
}

// Problems whose start and goal share a label; with `endpoints_at`, only those whose start and
// goal also have M >= endpoints_at.
std::size_t count_connected(const cv::Mat& labels, const std::vector<std::pair<core::Cell, core::Cell>>& problems,
                            const core::ProbabilityGrid* p = nullptr, float endpoints_at = 0.0f) {
  std::size_t n = 0;
  for (const auto& [start, goal] : problems) {
    if (p && ((*p)[start] < endpoints_at || (*p)[goal] < endpoints_at)) continue;
    n += labels.at<int>(start.y, start.x) == labels.at<int>(goal.y, goal.x);
  }
  return n;
}

// Steps from `from` to every cell through the non-zero cells of `mask` (8-connected; `from` and the
// cells in `also` counted passable); -1 where unreachable.
std::vector<int> steps_from(const core::BinaryGrid& mask, core::Cell from, core::Cell also) {
  std::vector<int> steps(mask.size(), -1);
  std::vector<std::size_t> queue{mask.index(from)};
  steps[queue.front()] = 0;
  for (std::size_t q = 0; q < queue.size(); ++q) {
    const core::Cell c = mask.cell(queue[q]);
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        const core::Cell n{c.x + dx, c.y + dy};
        if ((dx == 0 && dy == 0) || !mask.contains(n) || (!mask[n] && !(n == also))) continue;
        const std::size_t i = mask.index(n);
        if (steps[i] >= 0) continue;
        steps[i] = steps[queue[q]] + 1;
        queue.push_back(i);
      }
    }
  }
  return steps;
}

// Nearest-rank quantile of a sorted sample; 0 when it is empty.
double quantile(const std::vector<int>& sorted, double q) {
  if (sorted.empty()) return 0.0;
  const auto rank = static_cast<std::size_t>(std::ceil(q * static_cast<double>(sorted.size())));
  return sorted[std::clamp<std::size_t>(rank, 1, sorted.size()) - 1];
}

double mean(const std::vector<int>& v) {
  return v.empty() ? 0.0 : std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
}

}  // namespace

core::BinaryGrid thin_to_centre_lines(const core::BinaryGrid& mask) {
  const int w = mask.width(), h = mask.height();
  core::BinaryGrid g = mask;
  for (std::size_t i = 0; i < g.size(); ++i) g.at(i) = g.at(i) != 0;
  const auto at = [&](int x, int y) -> int { return x >= 0 && y >= 0 && x < w && y < h && g[{x, y}] != 0; };
  std::vector<std::size_t> marked;
  for (bool changed = true; changed;) {
    changed = false;
    for (int step = 0; step < 2; ++step) {
      marked.clear();
      for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
          if (!g[{x, y}]) continue;
          // P2..P9: north, then clockwise.
          const std::array<int, 8> p = {at(x, y - 1), at(x + 1, y - 1), at(x + 1, y), at(x + 1, y + 1),
                                        at(x, y + 1), at(x - 1, y + 1), at(x - 1, y), at(x - 1, y - 1)};
          const int neighbours = std::accumulate(p.begin(), p.end(), 0);
          int transitions = 0;
          for (int k = 0; k < 8; ++k) transitions += p[k] == 0 && p[(k + 1) % 8] == 1;
          if (neighbours < 2 || neighbours > 6 || transitions != 1) continue;
          const bool keep = step == 0 ? (p[0] && p[2] && p[4]) || (p[2] && p[4] && p[6])
                                      : (p[0] && p[2] && p[6]) || (p[0] && p[4] && p[6]);
          if (!keep) marked.push_back(g.index({x, y}));
        }
      }
      for (std::size_t i : marked) g.at(i) = 0;
      changed = changed || !marked.empty();
    }
  }
  return g;
}

MapStructure measure_map_structure(const core::ProbabilityGrid& probability, const core::BinaryGrid& truth,
                                   const std::vector<std::pair<core::Cell, core::Cell>>& problems) {
  if (probability.width() != truth.width() || probability.height() != truth.height()) {
    throw core::InputError(fmt::format("map structure: a {}x{} map against a {}x{} ground truth", probability.width(),
                                       probability.height(), truth.width(), truth.height()));
  }
  for (const auto& [start, goal] : problems) {
    if (!truth.contains(start) || !truth.contains(goal)) {
      throw core::InputError(fmt::format("map structure: problem ({}, {}) -> ({}, {}) lies outside the {}x{} map",
                                         start.x, start.y, goal.x, goal.y, truth.width(), truth.height()));
    }
  }
  MapStructure s;
  s.problems = problems.size();
  const cv::Mat labels_05 = component_labels(probability, 0.5f, problems);
  const cv::Mat labels_03 = component_labels(probability, 0.3f, problems);
  s.connected_at_05 = count_connected(labels_05, problems);
  s.connected_at_03 = count_connected(labels_03, problems);
  s.solvable_at_05 = count_connected(labels_05, problems, &probability, 0.5f);
  s.solvable_at_03 = count_connected(labels_03, problems, &probability, 0.3f);

  for (const auto& [start, goal] : problems) {
    const std::vector<int> from_start = steps_from(truth, start, goal), from_goal = steps_from(truth, goal, start);
    const int length = from_start[truth.index(goal)];
    if (length < 0) continue;
    for (std::size_t i = 0; i < truth.size(); ++i) {
      if (from_start[i] < 0 || from_goal[i] < 0 || from_start[i] + from_goal[i] != length) continue;
      ++s.route_cells;
      s.route_missed += probability.at(i) < 0.5f;
    }
  }
  for (std::size_t i = 0; i < truth.size(); ++i) {
    if (!truth.at(i)) continue;
    ++s.road_cells;
    s.road_missed += probability.at(i) < 0.5f;
  }

  const core::BinaryGrid centre = thin_to_centre_lines(truth);
  cv::Mat gaps = cv::Mat::zeros(truth.height(), truth.width(), CV_8U);
  cv::Mat false_positive = cv::Mat::zeros(truth.height(), truth.width(), CV_8U);
  for (int y = 0; y < truth.height(); ++y) {
    for (int x = 0; x < truth.width(); ++x) {
      const bool predicted = probability[{x, y}] >= 0.5f;
      if (centre[{x, y}]) {
        ++s.centre_line_cells;
        gaps.at<std::uint8_t>(y, x) = !predicted;
      }
      if (!truth[{x, y}]) {
        ++s.background_cells;
        false_positive.at<std::uint8_t>(y, x) = predicted;
      }
    }
  }
  s.gap_lengths = component_sizes(gaps);
  s.false_positive_sizes = component_sizes(false_positive);
  return s;
}

MapStructureSummary summarise(const std::vector<MapStructure>& images) {
  MapStructureSummary out;
  out.images = images.size();
  std::size_t connected05 = 0, connected03 = 0, solvable05 = 0, solvable03 = 0, centre = 0, background = 0;
  std::size_t route = 0, route_missed = 0, road = 0, road_missed = 0;
  std::vector<int> gaps, blobs;
  for (const MapStructure& s : images) {
    out.problems += s.problems;
    connected05 += s.connected_at_05;
    connected03 += s.connected_at_03;
    solvable05 += s.solvable_at_05;
    solvable03 += s.solvable_at_03;
    centre += s.centre_line_cells;
    route += s.route_cells, route_missed += s.route_missed, road += s.road_cells, road_missed += s.road_missed;
    background += s.background_cells;
    gaps.insert(gaps.end(), s.gap_lengths.begin(), s.gap_lengths.end());
    blobs.insert(blobs.end(), s.false_positive_sizes.begin(), s.false_positive_sizes.end());
  }
  std::sort(gaps.begin(), gaps.end());
  std::sort(blobs.begin(), blobs.end());
  const auto per = [](std::size_t n, std::size_t of, double scale) {
    return of > 0 ? scale * static_cast<double>(n) / static_cast<double>(of) : 0.0;
  };
  out.connected_at_05 = per(connected05, out.problems, 1.0);
  out.connected_at_03 = per(connected03, out.problems, 1.0);
  out.solvable_at_05 = per(solvable05, out.problems, 1.0);
  out.solvable_at_03 = per(solvable03, out.problems, 1.0);
  out.route_miss_rate = per(route_missed, route, 1.0);
  out.road_miss_rate = per(road_missed, road, 1.0);
  out.gaps_per_1000_cells = per(gaps.size(), centre, 1000.0);
  out.gap_median = quantile(gaps, 0.5), out.gap_mean = mean(gaps), out.gap_p90 = quantile(gaps, 0.9);
  out.false_positives_per_100k = per(blobs.size(), background, 1e5);
  out.false_positive_median = quantile(blobs, 0.5), out.false_positive_mean = mean(blobs);
  out.false_positive_p90 = quantile(blobs, 0.9);
  return out;
}

nlohmann::json to_json(const MapStructureSummary& s) {
  return {{"images", s.images},
          {"problems", s.problems},
          {"connected_at_05", s.connected_at_05},
          {"connected_at_03", s.connected_at_03},
          {"solvable_at_05", s.solvable_at_05},
          {"solvable_at_03", s.solvable_at_03},
          {"route_miss_rate", s.route_miss_rate},
          {"road_miss_rate", s.road_miss_rate},
          {"gaps_per_1000_cells", s.gaps_per_1000_cells},
          {"gap_median", s.gap_median},
          {"gap_mean", s.gap_mean},
          {"gap_p90", s.gap_p90},
          {"false_positives_per_100k", s.false_positives_per_100k},
          {"false_positive_median", s.false_positive_median},
          {"false_positive_mean", s.false_positive_mean},
          {"false_positive_p90", s.false_positive_p90}};
}

}  // namespace urabench::analysis
