// Every committed experiment under experiments/ parses and names only registered planners,
// replanners and committed problem files, so a config cannot rot unnoticed until someone runs it.
#include <gtest/gtest.h>

#include <filesystem>
#include <set>

#include "urabench/core/error.hpp"
#include "urabench/harness/case_runners.hpp"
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

// paper-authors.toml: every planner and replanner is built with its switches (a misspelt or
// out-of-range switch throws), each has at least one switch away from the paper's reading, and
// its [simulation] reads (the authors' sensor and counting); bad values there are errors.
TEST(CommittedExperiments, PaperAuthorsBuildsEveryAuthorsMode) {
  const auto e = urabench::harness::load_experiment(fs::path(URABENCH_SOURCE_DIR) / "experiments" / "paper-authors.toml");
  for (const auto& p : e.planners) {
    SCOPED_TRACE(p.label);
    ASSERT_NO_THROW(urabench::planners::make_static_planner(p.name, p.params));
    EXPECT_NE(urabench::planners::make_static_planner(p.name, p.params)->parameters(),
              urabench::planners::make_static_planner(p.name)->parameters());
  }
  for (const auto& p : e.replanners) {
    SCOPED_TRACE(p.label);
    ASSERT_NO_THROW(urabench::replanning::make_replanner(p.name, p.params));
    EXPECT_NE(urabench::replanning::make_replanner(p.name, p.params)->parameters(),
              urabench::replanning::make_replanner(p.name)->parameters());
  }
  EXPECT_NO_THROW(urabench::harness::effective_simulation(e.simulation));
  EXPECT_EQ(e.simulation.at("counting"), "authors");
  EXPECT_EQ(e.simulation.at("sensor_writes"), "obstacles");
  for (const auto& [key, bad] : {std::pair{"counting", "both"}, std::pair{"sensor_writes", "free"}}) {
    nlohmann::json sim = e.simulation;
    sim[key] = bad;
    EXPECT_THROW(urabench::harness::effective_simulation(sim), urabench::core::InputError) << key;
  }
}

}  // namespace
