// Seeded random start/goal problems on the ground truth (rules in problem_generator.hpp).
#include "urabench/datasets/problem_generator.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "random.hpp"
#include "urabench/core/error.hpp"
#include "urabench/core/neighbourhood.hpp"
#include "urabench/datasets/components.hpp"

namespace urabench::datasets {
namespace {

// Traversable cells grouped by component (counting sort): members[offset[c] .. offset[c+1]).
struct ComponentCells {
  std::vector<std::size_t> offset;
  std::vector<std::size_t> members;
  std::vector<double> extent;  // bounding-box diagonal: an upper bound on any distance inside
};

ComponentCells group_cells(const Components& comps) {
  const auto n = static_cast<std::size_t>(comps.count);
  ComponentCells g{std::vector<std::size_t>(n + 2, 0), {}, std::vector<double>(n + 1, 0.0)};
  std::vector<int> x0(n + 1, comps.label.width()), y0(n + 1, comps.label.height()), x1(n + 1, -1), y1(n + 1, -1);
  for (std::size_t i = 0; i < comps.label.size(); ++i) {
    const int c = comps.label.at(i);
    if (c == 0) continue;
    ++g.offset[static_cast<std::size_t>(c) + 1];
    const core::Cell cell = comps.label.cell(i);
    const auto k = static_cast<std::size_t>(c);
    x0[k] = std::min(x0[k], cell.x), y0[k] = std::min(y0[k], cell.y);
    x1[k] = std::max(x1[k], cell.x), y1[k] = std::max(y1[k], cell.y);
  }
  for (std::size_t c = 1; c <= n; ++c) g.extent[c] = std::hypot(x1[c] - x0[c], y1[c] - y0[c]);
  for (std::size_t c = 1; c < g.offset.size(); ++c) g.offset[c] += g.offset[c - 1];
  g.members.resize(g.offset.back());
  std::vector<std::size_t> fill(g.offset.begin(), g.offset.end() - 1);
  for (std::size_t i = 0; i < comps.label.size(); ++i) {
    const int c = comps.label.at(i);
    if (c != 0) g.members[fill[static_cast<std::size_t>(c)]++] = i;
  }
  return g;
}

}  // namespace

std::vector<Problem> generate_problems(const ImageRecord& record, const core::BinaryGrid& truth,
                                       const ProblemGeneratorOptions& options) {
  if (options.per_image < 1) throw core::InputError(fmt::format("--per-image {}: expected >= 1", options.per_image));
  const Components comps = label_components(truth);
  const ComponentCells cells = group_cells(comps);
  const double min_distance = options.min_distance_fraction * std::min(truth.width(), truth.height());

  // Start candidates: cells of components wide enough to hold a pair.
  std::vector<std::size_t> starts;
  for (std::size_t c = 1; c + 1 < cells.offset.size(); ++c) {
    if (cells.extent[c] < min_distance) continue;
    starts.insert(starts.end(), cells.members.begin() + static_cast<std::ptrdiff_t>(cells.offset[c]),
                  cells.members.begin() + static_cast<std::ptrdiff_t>(cells.offset[c + 1]));
  }
  std::vector<Problem> out;
  if (starts.empty()) return out;

  detail::SplitMix64 rng(detail::mix_seed(detail::mix_seed(options.seed, detail::hash_name(record.dataset)),
                                          detail::hash_name(record.stem)));
  const auto far_enough = [&](core::Cell a, core::Cell b) { return core::euclidean_distance(a, b) >= min_distance; };
  std::vector<std::size_t> candidates;
  for (int attempt = 0; attempt < options.max_attempts && static_cast<int>(out.size()) < options.per_image; ++attempt) {
    const core::Cell start = truth.cell(starts[rng.below(starts.size())]);
    const auto c = static_cast<std::size_t>(comps.label[start]);
    const std::size_t first = cells.offset[c], count = cells.offset[c + 1] - first;
    std::optional<core::Cell> goal;
    for (int tries = 0; tries < 64 && !goal; ++tries) {
      const core::Cell g = truth.cell(cells.members[first + rng.below(count)]);
      if (far_enough(start, g)) goal = g;
    }
    if (!goal) {  // rare far cells: draw among all of them
      candidates.clear();
      for (std::size_t k = first; k < first + count; ++k) {
        if (far_enough(start, truth.cell(cells.members[k]))) candidates.push_back(cells.members[k]);
      }
      if (candidates.empty()) continue;
      goal = truth.cell(candidates[rng.below(candidates.size())]);
    }
    const bool duplicate = std::any_of(out.begin(), out.end(), [&](const Problem& p) {
      return (p.start == start && p.goal == *goal) || (p.start == *goal && p.goal == start);
    });
    if (duplicate) continue;
    Problem p;
    p.dataset = record.dataset;
    p.split = record.split;
    p.image = record.stem;
    p.id = static_cast<int>(out.size());
    p.start = start;
    p.goal = *goal;
    p.grid_width = truth.width();
    p.grid_height = truth.height();
    out.push_back(std::move(p));
  }
  return out;
}

}  // namespace urabench::datasets
