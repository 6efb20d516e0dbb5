#pragma once
// The fixed problems the planner benchmarks run: the first problems of the MRD test split with the
// authors' start/goal points (datasets/problems/mrd-test-authors.csv) on maps from the simulated
// probability source, or the synthetic test set when the MRD data is absent. Each image's map is
// drawn with the seed `urabench run` gives it under an experiment seed of 1 (experiments/paper.toml),
// so a benchmark problem is the same case as in the paper run's records. The synthetic set
// needs no data on disk, so the CI performance gate (scripts/perf-gate.sh) uses it always.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "urabench/core/grid.hpp"
#include "urabench/datasets/dataset.hpp"
#include "urabench/datasets/probability_source.hpp"
#include "urabench/datasets/problems.hpp"
#include "urabench/harness/runner.hpp"
#include "urabench/planners/planner.hpp"
#include "urabench/replanning/simulate.hpp"

namespace urabench::bench {

struct BenchProblem {
  datasets::Problem problem;
  const datasets::SceneMaps* maps;
};

struct ProblemSet {
  std::string name;  // "mrd" or "synthetic"
  std::map<std::string, datasets::SceneMaps> scenes;
  std::vector<BenchProblem> problems;
};

// The planner inputs of a benchmark problem, built in one place so every benchmark runs the same
// case (a sampling planner's seed is the problem id + 1).
inline planners::PlanningProblem planning_problem(const BenchProblem& bp) {
  return {&bp.maps->probability, bp.problem.start, bp.problem.goal, static_cast<std::uint64_t>(bp.problem.id + 1)};
}
inline replanning::ReplanningProblem replanning_problem(const BenchProblem& bp) {
  return {&bp.maps->probability, &bp.maps->ground_truth, bp.problem.start, bp.problem.goal};
}

#ifndef URABENCH_SOURCE_DIR
#define URABENCH_SOURCE_DIR "."
#endif

// Up to `count` problems, one per image, in file order. `set` is "mrd" (falls back to "synthetic"
// when the data is absent) or "synthetic".
inline ProblemSet load_problem_set(const std::string& set, std::size_t count) {
  namespace ds = urabench::datasets;
  const std::filesystem::path problems_dir = std::filesystem::path(URABENCH_SOURCE_DIR) / "datasets" / "problems";
  const auto root = ds::data_root();
  const bool mrd = set == "mrd" && root && ds::dataset_present("mrd", *root);
  ProblemSet out;
  out.name = mrd ? "mrd" : "synthetic";
  const auto file = problems_dir / (mrd ? "mrd-test-authors.csv" : "synthetic-test.csv");
  const auto listing = ds::list_split(out.name, "test", root.value_or(std::filesystem::path{}));
  // The paper preset, pinned: the benchmark's fixed problems keep the maps (and the perf gate its
  // counters) that they had before the source's default became the cpu-ensemble preset.
  const auto source = ds::make_probability_source({{"type", "simulated"}, {"preset", "paper"}});
  std::vector<ds::Problem> chosen;
  for (const ds::Problem& p : ds::read_problems_csv(file)) {
    if (chosen.size() >= count) break;
    if (out.scenes.contains(p.image)) continue;
    for (const ds::ImageRecord& r : listing) {
      if (r.stem != p.image || (!r.label && out.name != "synthetic")) continue;
      const std::uint64_t seed = harness::case_seed(1, r.dataset, r.split, r.stem);
      out.scenes.emplace(p.image, source->load(r, p.grid_width, p.grid_height, seed));
      chosen.push_back(p);
      break;
    }
  }
  for (const ds::Problem& p : chosen) out.problems.push_back({p, &out.scenes.at(p.image)});
  return out;
}

}  // namespace urabench::bench
