#pragma once
// The authors' own outputs (../shared/reference-runs/authors-code, see its README): the Python
// planners of the paper run unmodified on two MRD problems, with a probability map and a ground
// truth that urabench reads too. Tests of urabench's authors' modes compare against the numbers in
// those JSON files, never against numbers urabench printed; they skip when the files are absent.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "urabench/core/cell.hpp"
#include "urabench/core/grid.hpp"
#include "urabench/core/map_io.hpp"

namespace urabench::testing {

inline std::filesystem::path authors_reference_root() {
  return std::filesystem::path(URABENCH_SHARED_DIR) / "reference-runs" / "authors-code";
}

// One problem of the reference run: its maps, start and goal (from problems.csv, fixed here).
struct AuthorsProblem {
  std::string image;
  core::Cell start, goal;
  core::ProbabilityGrid probability;
  core::BinaryGrid truth;
};

inline std::optional<AuthorsProblem> load_authors_problem(const std::string& image, core::Cell start, core::Cell goal) {
  const auto dir = authors_reference_root() / image;
  if (!std::filesystem::exists(dir / "probability.npy") || !std::filesystem::exists(dir / "ground_truth.png")) {
    return std::nullopt;
  }
  return AuthorsProblem{image, start, goal, core::load_probability_map(dir / "probability.npy"),
                        core::load_mask(dir / "ground_truth.png")};
}

// The authors' output `<image>/<kind>/<planner>_0.json` (kind: static or dynamic).
inline std::optional<nlohmann::json> load_authors_output(const std::string& image, const std::string& kind,
                                                         const std::string& planner) {
  const auto file = authors_reference_root() / image / kind / (planner + "_0.json");
  std::ifstream in(file);
  if (!in) return std::nullopt;
  return nlohmann::json::parse(in);
}

// The robot trajectory or static path of that output, from `paths/`.
inline std::optional<std::vector<core::Cell>> load_authors_path(const std::string& image, const std::string& kind,
                                                                const std::string& planner) {
  const auto file = authors_reference_root() / image / kind / "paths" / (planner + "_0.json");
  std::ifstream in(file);
  if (!in) return std::nullopt;
  std::vector<core::Cell> cells;
  for (const auto& p : nlohmann::json::parse(in)) cells.push_back({p.at(0).get<int>(), p.at(1).get<int>()});
  return cells;
}

// 23429080_15, problem 0: the one with the dynamic runs (problems.csv).
inline constexpr core::Cell kDynamicStart{274, 133}, kDynamicGoal{377, 380};

}  // namespace urabench::testing

#define URABENCH_REQUIRE_AUTHORS(var, image, start, goal)                                                \
  const auto var##_opt = ::urabench::testing::load_authors_problem(image, start, goal);                  \
  if (!var##_opt) GTEST_SKIP() << "authors' reference run not found at " << ::urabench::testing::authors_reference_root(); \
  const auto& var = *var##_opt
