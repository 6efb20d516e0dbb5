// Limits: a run whose grids cannot fit in memory fails before it starts, with the estimate; a run
// with --time-budget stops scheduling cases once it is spent, keeps what ran, and says what is left.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <nlohmann/json.hpp>
#include <set>

#include "reliability/scratch.hpp"
#include "support/run_cli.hpp"
#include "urabench/analysis/record.hpp"
#include "urabench/harness/runner.hpp"

namespace urabench::reliability {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

constexpr std::uint64_t kGiB = 1024ull * 1024 * 1024;

class Limits : public Scratch {};

TEST_F(Limits, MemoryEstimateCountsWorkspacesMapsAndThreads) {
  // 32 B/cell per planner workspace and 5 B/cell of maps, per worker thread.
  EXPECT_EQ(harness::estimate_run_bytes(1000, 3, 4), 1000u * (32 * 3 + 5) * 4);
  EXPECT_EQ(harness::estimate_run_bytes(1000, 3, 8), 2 * harness::estimate_run_bytes(1000, 3, 4));
  EXPECT_EQ(harness::estimate_run_bytes(~0ull, 100, 64), ~0ull);  // saturates instead of wrapping
  EXPECT_NO_THROW(harness::check_run_memory(600, 600, 7, 16, 4 * kGiB));  // the paper's runs: ~1.3 GiB
  EXPECT_NO_THROW(harness::check_run_memory(20000, 20000, 4, 16, 0));     // 0 = unknown: no check
  EXPECT_THAT(input_error([] { harness::check_run_memory(20000, 20000, 4, 16, 4 * kGiB); }),
              AllOf(HasSubstr(fmt::format("20000x20000 grid with 4 planner(s) on 16 thread(s) needs about {:.1f} GiB",
                                          20000.0 * 20000.0 * (32 * 4 + 5) * 16 / kGiB)),
                    HasSubstr("only 4.0 GiB are available"), HasSubstr("fewer --threads")));
  EXPECT_GT(harness::available_memory_bytes(), 0u);
}

TEST_F(Limits, GridLargerThanMemoryFailsBeforeAnyRecord) {
  const auto csv = write("huge.csv", "dataset,split,image,problem,start_x,start_y,goal_x,goal_y,grid_width,grid_height,"
                                     "snap_distance\nsynthetic,test,synthetic-000,0,1,1,9,9,1000000,1000000,0\n");
  const auto config = write("e.toml", "[[datasets]]\nname = \"synthetic\"\nproblems = \"" + csv.string() +
                                          "\"\n[[planners]]\nname = \"astar\"\n");
  const auto r = testing::run_urabench("run --quiet --threads 1 --config " + config.string() + " --out " +
                                       (dir_ / "out").string());
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_THAT(r.out, AllOf(HasSubstr("a 1000000x1000000 grid with 1 planner(s) on 1 thread(s) needs about"),
                           HasSubstr("GiB are available")));
  EXPECT_FALSE(fs::exists(dir_ / "out" / "records.jsonl"));
}

TEST_F(Limits, TimeBudgetStopsSchedulingReportsTheRestAndResumeFinishes) {
  const auto config = write_slow_experiment(dir_);
  const auto out = dir_ / "out";
  const std::string run = "run --quiet --threads 1 --config " + config.string() + " --out " + out.string();
  // The run takes ~2-4 s on one thread here (scene generation, D* Lite traverses); a budget of a
  // tenth of that keeps the test meaningful on a machine several times faster.
  const auto r = testing::run_urabench(run + " --time-budget 0.2");
  EXPECT_EQ(r.status, 1) << r.out;
  const auto records = analysis::read_records_jsonl((out / "records.jsonl").string());
  const auto manifest = nlohmann::json::parse(std::ifstream(out / "manifest.json"));
  const auto not_run = manifest["cases"]["not_run"].get<std::size_t>();
  EXPECT_GT(not_run, 0u) << "the experiment finished within 0.2 s; make it slower";
  EXPECT_EQ(records.size() + not_run, kSlowExperimentCases);
  EXPECT_EQ(manifest["status"], "incomplete (time budget spent)");
  EXPECT_THAT(r.out, AllOf(HasSubstr("time budget of 0.2 s spent: " + std::to_string(not_run) + " case(s) not run"),
                           HasSubstr("--resume")));
  if (!records.empty()) {
    EXPECT_THAT(r.out, HasSubstr("s more at this run's rate"));
  }

  const auto resumed = testing::run_urabench(run + " --resume");
  EXPECT_EQ(resumed.status, 0) << resumed.out;
  const auto all = analysis::read_records_jsonl((out / "records.jsonl").string());
  EXPECT_EQ(all.size(), kSlowExperimentCases);
  std::set<std::string> keys;
  for (const auto& rec : all) EXPECT_TRUE(keys.insert(rec.key()).second) << "duplicate " << rec.key();
  EXPECT_EQ(nlohmann::json::parse(std::ifstream(out / "manifest.json"))["status"], "complete");
}

}  // namespace
}  // namespace urabench::reliability
