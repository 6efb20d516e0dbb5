// CaseReplay (case_replay.hpp) against the run it replays: the quick experiment is run in process
// with --save-paths, then every case is replayed. The oracles are the run's own records: the maps'
// source description (it carries the seed and the achieved recall and IoU of the maps the run
// planned on), URA*'s cost and expansions, and the sensor radius for the revealed cells.
#include "urabench/harness/case_replay.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "urabench/analysis/record.hpp"
#include "urabench/core/error.hpp"
#include "urabench/harness/experiment.hpp"
#include "urabench/harness/run_directory.hpp"
#include "urabench/harness/runner.hpp"

namespace urabench::harness {
namespace {

namespace fs = std::filesystem;

class CaseReplayTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("urabench_case_replay_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    RunOptions o;
    o.out = dir_;
    o.threads = 2;
    o.save_paths = true;
    o.progress = false;
    const RunSummary s = run_experiment(load_experiment(fs::path(URABENCH_SOURCE_DIR) / "experiments/quick.toml"), o);
    ASSERT_EQ(s.errors, 0u);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(CaseReplayTest, ReplaysMapsPlansAndSensorOfTheRun) {
  const RunDirectory run(dir_);
  const auto manifest = run.read_run_manifest();
  const auto paths = run.read_paths();
  ASSERT_TRUE(paths);
  const CaseReplay replay(manifest, run.manifest(), std::nullopt);
  ASSERT_EQ(replay.first_static_label("urastar"), std::optional<std::string>("urastar"));
  EXPECT_EQ(replay.first_static_label("no-such-planner"), std::nullopt);
  const int radius = replay.experiment().simulation.value("sensor_radius", 100);

  int urastar = 0, dynamic = 0;
  for (const analysis::Record& r : analysis::read_records_jsonl(run.records().string())) {
    const auto maps = replay.load_maps(replay.image(r.dataset, r.split, r.image), r.grid_width, r.grid_height);
    EXPECT_EQ(maps.source, r.source) << r.key();  // same seed, same maps (achieved recall and IoU match)
    if (r.planner == "urastar") {
      const auto plan = replay.plan("urastar", r, maps.probability);
      EXPECT_EQ(plan.reached_goal, r.reached_goal) << r.key();
      if (r.cost) {
        EXPECT_DOUBLE_EQ(plan.cost, *r.cost) << r.key();
      }
      EXPECT_EQ(plan.stats.expanded, r.expanded) << r.key();
      EXPECT_FALSE(plan.passes.empty());
      ++urastar;
    }
    if (r.kind == "dynamic") {
      const auto& traversed = paths->at(r.key());
      ASSERT_FALSE(traversed.empty());
      const core::BinaryGrid seen = replay.revealed_cells(traversed, maps);
      for (const core::Cell c : traversed) EXPECT_NE(seen[c], 0) << r.key();  // the robot sees its own cell
      // Every revealed cell lies within the sensor radius of some cell of the path.
      std::size_t revealed = 0;
      for (int y = 0; y < seen.height(); ++y) {
        for (int x = 0; x < seen.width(); ++x) {
          if (!seen[core::Cell{x, y}]) continue;
          ++revealed;
          bool near = false;
          for (const core::Cell c : traversed) {
            if (std::hypot(x - c.x, y - c.y) <= radius + 1.0) {
              near = true;
              break;
            }
          }
          ASSERT_TRUE(near) << r.key() << " cell " << x << "," << y;
        }
      }
      EXPECT_GT(revealed, traversed.size()) << r.key();
      ++dynamic;
    }
  }
  EXPECT_EQ(urastar, 6);
  EXPECT_EQ(dynamic, 6);
  const analysis::Record any = analysis::read_records_jsonl(run.records().string()).front();
  EXPECT_THROW((void)replay.plan("dstarlite", any, core::ProbabilityGrid(4, 4)), core::InputError);  // not static
}

// What figures reads through RunDirectory besides the records: paths.jsonl and the manifest.
TEST(RunDirectoryReaders, PathsAndManifestOfAFinishedRun) {
  const fs::path dir = fs::temp_directory_path() / ("urabench_run_readers_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const RunDirectory run(dir);
  EXPECT_EQ(run.read_paths(), std::nullopt);  // --save-paths was not given
  const auto message_of = [](auto&& f) {
    try {
      f();
    } catch (const core::InputError& e) {
      return std::string(e.what());
    }
    return std::string("(no InputError)");
  };
  EXPECT_NE(message_of([&] { (void)run.read_run_manifest(); }).find("no manifest.json"), std::string::npos);
  std::ofstream(run.manifest()) << R"({"seed": 1})";
  EXPECT_NE(message_of([&] { (void)run.read_run_manifest(); }).find("manifest.json: manifest has no 'experiment' object"),
            std::string::npos);
  std::ofstream(run.manifest()) << R"({"experiment": )";
  EXPECT_NE(message_of([&] { (void)run.read_run_manifest(); }).find("manifest.json: not a JSON run manifest ("),
            std::string::npos);
  EXPECT_NE(message_of([&] { (void)RunDirectory(dir / "none").read_run_manifest(); }).find("none: not a directory"),
            std::string::npos);

  // Two paths, a blank line, and a last line cut short by a crash (skipped, as its record was never written).
  std::ofstream(run.paths()) << R"({"key": "a", "path": [[1, 2], [2, 3]]})" << "\n\n"
                             << R"({"key": "b", "path": []})" << "\n" << R"({"key": "c", "pa)";
  const auto paths = run.read_paths();
  ASSERT_TRUE(paths);
  ASSERT_EQ(paths->size(), 2u);
  EXPECT_EQ(paths->at("a"), (std::vector<core::Cell>{{1, 2}, {2, 3}}));
  EXPECT_TRUE(paths->at("b").empty());
  std::ofstream(run.paths()) << R"({"key": "a", "path": [[1, 2]]})" << "\n" << R"({"key": "b", "path": [[1]]})" << "\n";
  EXPECT_NE(message_of([&] { (void)run.read_paths(); }).find("paths.jsonl:2: malformed path line"), std::string::npos);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace urabench::harness
