// Runs the real `urabench plan` executable and checks its JSON and its errors.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <string>

#include "urabench/core/map_io.hpp"
#include "support/run_cli.hpp"

namespace {

namespace fs = std::filesystem;

using urabench::testing::CommandRun;

CommandRun run(const std::string& args) { return urabench::testing::run_urabench(args); }

class PlanCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("urabench_plan_cmd_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    // 100x100 map: free everywhere except a wall at x = 50 with a gap at the bottom.
    urabench::core::ProbabilityGrid m(100, 100, 0.9f);
    for (int y = 0; y < 90; ++y) m[{50, y}] = 0.0f;
    urabench::core::write_probability_png16(dir_ / "prob.png", m);
    urabench::core::BinaryGrid gt(100, 100, 1);
    urabench::core::write_mask_png(dir_ / "gt.png", gt);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(PlanCommand, PrintsMetricsAndPathAsJson) {
  const CommandRun r = run("plan --prob " + (dir_ / "prob.png").string() + " --gt " + (dir_ / "gt.png").string() +
                    " --grid 100 --start 10,10 --goal 90,10 --planner astar --out " + (dir_ / "out").string());
  ASSERT_EQ(r.status, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["planner"], "astar");
  EXPECT_TRUE(j["reached_goal"].get<bool>());
  EXPECT_EQ(j["path"].front(), (nlohmann::json{10, 10}));
  EXPECT_EQ(j["path"].back(), (nlohmann::json{90, 10}));
  EXPECT_GT(j["normalized_length"].get<double>(), 2.0);  // must detour around the wall
  EXPECT_DOUBLE_EQ(j["path_accuracy"].get<double>(), 100.0);
  EXPECT_GT(j["expanded"].get<int>(), 0);
  EXPECT_TRUE(fs::exists(dir_ / "out" / "astar_overlay.png"));
}

TEST_F(PlanCommand, BadInputGivesOneLineErrorAndNonZeroExit) {
  const std::string prob = " --prob " + (dir_ / "prob.png").string() + " --grid 100";
  CommandRun r = run("plan --prob /nonexistent.png --start 1,1 --goal 2,2");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.out.find("no such file"), std::string::npos) << r.out;
  r = run("plan" + prob + " --start 1,1 --goal 200,2 --planner astar");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.out.find("outside"), std::string::npos) << r.out;
  r = run("plan" + prob + " --start 1,1 --goal 2,2 --planner bogus");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.out.find("known:"), std::string::npos) << r.out;
  r = run("plan" + prob + " --start '1;1' --goal 2,2 --planner astar");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.out.find("--start"), std::string::npos) << r.out;
}

TEST_F(PlanCommand, BlockedStartIsAFailedPlanNotAnError) {
  const CommandRun r = run("plan --prob " + (dir_ / "prob.png").string() + " --grid 100 --start 50,10 --goal 90,10 --planner astar");
  ASSERT_EQ(r.status, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_FALSE(j["reached_goal"].get<bool>());
  EXPECT_TRUE(j["path"].empty());
  EXPECT_TRUE(j.contains("failure"));
}

}  // namespace
