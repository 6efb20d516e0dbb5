// Every committed experiment under experiments/ parses and names only registered planners,
// replanners and committed problem files, so a config cannot rot unnoticed until someone runs it.
#include <gtest/gtest.h>

#include <filesystem>
#include <set>

#include "urabench/harness/experiment.hpp"
#include "urabench/planners/registry.hpp"
#include "urabench/replanning/registry.hpp"

namespace {

namespace fs = std::filesystem;

TEST(CommittedExperiments, AllLoadAndPointAtCommittedProblemFiles) {
  const fs::path dir = fs::path(URABENCH_SOURCE_DIR) / "experiments";
  const auto static_names = urabench::planners::static_planner_names();
  const auto dynamic_names = urabench::replanning::replanner_names();
  const std::set<std::string> planners(static_names.begin(), static_names.end());
  const std::set<std::string> replanners(dynamic_names.begin(), dynamic_names.end());
  std::set<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().extension() != ".toml") continue;
    SCOPED_TRACE(entry.path().string());
    urabench::harness::Experiment e;
    ASSERT_NO_THROW(e = urabench::harness::load_experiment(entry.path()));
    EXPECT_FALSE(e.datasets.empty());
    EXPECT_FALSE(e.planners.empty() && e.replanners.empty());
    for (const auto& d : e.datasets) {
      if (d.type == "movingai") {
        EXPECT_FALSE(d.path.empty());  // data from the data root, checked when the run lists it
      } else {
        EXPECT_TRUE(fs::is_regular_file(d.problems)) << d.problems;
      }
    }
    for (const auto& p : e.planners) EXPECT_TRUE(planners.contains(p.name)) << p.name;
    for (const auto& p : e.replanners) EXPECT_TRUE(replanners.contains(p.name)) << p.name;
    names.insert(e.name);
  }
  // The main job, its halves, the MRD-only run the harness benchmark times, and the quick one.
  for (const char* expected : {"paper", "paper-static", "paper-dynamic", "paper-mrd", "quick", "movingai"}) {
    EXPECT_TRUE(names.contains(expected)) << expected;
  }
}

}  // namespace
