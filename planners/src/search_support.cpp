#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include <unistd.h>

#include "urabench/core/error.hpp"
#include "urabench/planners/params.hpp"
#include "urabench/planners/planner.hpp"
#include "urabench/planners/search/grid_workspace.hpp"
#include "urabench/planners/search/heuristics.hpp"

namespace urabench::planners {

void validate_problem(const PlanningProblem& problem) {
  if (problem.probability == nullptr || problem.probability->empty()) {
    throw core::InputError("planning problem has no probability grid");
  }
  const auto& g = *problem.probability;
  for (const auto& [what, c] : {std::pair{"start", problem.start}, std::pair{"goal", problem.goal}}) {
    if (!g.contains(c)) {
      throw core::InputError(fmt::format("{} ({}, {}) is outside the {}x{} grid", what, c.x, c.y, g.width(), g.height()));
    }
  }
}

ParamReader::ParamReader(const nlohmann::json& overrides, std::string planner)
    : overrides_(overrides.is_null() ? nlohmann::json::object() : overrides), planner_(std::move(planner)) {
  if (!overrides_.is_object()) throw core::InputError(planner_ + ": parameters must be a table of key = value");
}

void ParamReader::finish() const {
  for (const auto& [key, value] : overrides_.items()) {
    if (!known_.contains(key)) {
      std::string known;
      for (const auto& k : known_) known += (known.empty() ? "" : ", ") + k;
      throw core::InputError(fmt::format("{}: unknown parameter '{}' (known: {})", planner_, key, known));
    }
  }
}

void check_ara_passes(double epsilon0, double epsilon_step, const std::string& planner) {
  // Both are finite and in range here (the readers check them first): the quotient is finite.
  const double passes = std::ceil((epsilon0 - 1.0) / epsilon_step) + 1.0;
  if (passes > kMaxAraPasses) {
    throw core::InputError(fmt::format(
        "{}: epsilon0 = {} with epsilon_step = {} gives {:.3g} ARA* passes, more than the maximum of {} "
        "(raise epsilon_step or lower epsilon0)",
        planner, epsilon0, epsilon_step, passes, kMaxAraPasses));
  }
}

namespace search {

HeuristicKind parse_heuristic(const std::string& name) {
  if (name == "octile") return HeuristicKind::octile;
  if (name == "euclidean") return HeuristicKind::euclidean;
  if (name == "authors") return HeuristicKind::authors;
  if (name == "zero" || name == "none") return HeuristicKind::zero;
  throw core::InputError(fmt::format("unknown heuristic '{}' (known: octile, euclidean, authors, zero)", name));
}

std::string to_string(HeuristicKind kind) {
  switch (kind) {
    case HeuristicKind::zero: return "zero";
    case HeuristicKind::euclidean: return "euclidean";
    case HeuristicKind::authors: return "authors";
    case HeuristicKind::octile: break;
  }
  return "octile";
}

std::size_t level2_cache_bytes() {
  static const std::size_t bytes = [] {
    const long l2 = sysconf(_SC_LEVEL2_CACHE_SIZE);
    return l2 > 0 ? static_cast<std::size_t>(l2) : std::size_t{512} << 10;
  }();
  return bytes;
}

std::vector<core::Cell> trace_path(const GridWorkspace& ws, std::uint32_t goal, int width) {
  std::vector<core::Cell> path;
  for (std::int32_t i = static_cast<std::int32_t>(goal); i != kNoParent; i = ws.cell[static_cast<std::size_t>(i)].parent) {
    path.push_back({i % width, i / width});
  }
  std::reverse(path.begin(), path.end());
  return path;
}

}  // namespace search
}  // namespace urabench::planners
