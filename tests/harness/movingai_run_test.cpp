// `urabench run` on MovingAI scenarios and `urabench plan --map`: the optimal planners reproduce
// every published optimal length of a map (checked by the run itself and here against the file), a
// wrong optimum in a scenario file fails the run, and planners that cannot follow the benchmark's
// movement rule are refused up front.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "support/run_cli.hpp"
#include "urabench/analysis/record.hpp"
#include "urabench/datasets/movingai.hpp"

namespace {

namespace fs = std::filesystem;
using urabench::testing::run_urabench;

const fs::path kShared = URABENCH_SHARED_DIR;
const fs::path kArena = kShared / "datasets/movingai/arena.map";

class MovingAiRun : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!fs::exists(kArena)) GTEST_SKIP() << "shared MovingAI maps not found at " << kArena;
    dir_ = fs::temp_directory_path() / ("urabench_movingai_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    if (!dir_.empty()) fs::remove_all(dir_);
  }
  fs::path experiment(const fs::path& benchmark, const std::string& planners, const std::string& extra = "") const {
    const fs::path file = dir_ / "movingai.toml";
    std::ofstream(file) << "name = \"movingai-test\"\n[[datasets]]\ntype = \"movingai\"\npath = \"" << benchmark.string()
                        << "\"\n" << extra << "\n" << planners;
    return file;
  }
  fs::path dir_;
};

std::string fmt_cell(urabench::core::Cell c) { return std::to_string(c.x) + "," + std::to_string(c.y); }
// problems,errors,solved,optimal,check_failures of a table_optimality.csv row where all n are optimal.
std::string fmt_row(std::size_t n) {
  const std::string k = std::to_string(n);
  return k + ",0," + k + "," + k + ",0,0,0,";
}

const std::string kOptimalPlanners = "[[planners]]\nname = \"dijkstra\"\n[[planners]]\nname = \"astar\"\n";

TEST_F(MovingAiRun, OptimalPlannersReproduceEveryPublishedLengthOfAMap) {
  const fs::path scen = kShared / "datasets/movingai/arena.map.scen";
  const auto r = run_urabench("run --quiet --config " + experiment(scen, kOptimalPlanners).string() + " --out " +
                              (dir_ / "out").string());
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("Benchmarks with known optima"), std::string::npos) << r.out;
  const auto scenarios = urabench::datasets::movingai::read_scenarios(scen);
  const auto records = urabench::analysis::read_records_jsonl((dir_ / "out/records.jsonl").string());
  ASSERT_EQ(records.size(), 2 * scenarios.size());
  for (const auto& rec : records) {
    ASSERT_TRUE(rec.error.empty()) << rec.error;
    const auto& s = scenarios.at(static_cast<std::size_t>(rec.problem));
    EXPECT_EQ(rec.image, "arena");
    EXPECT_EQ(rec.grid_width, 49);
    ASSERT_TRUE(rec.bucket && rec.optimal_length);
    EXPECT_EQ(*rec.bucket, s.bucket);
    EXPECT_DOUBLE_EQ(*rec.optimal_length, s.optimal_length);
    ASSERT_TRUE(rec.reached_goal) << rec.key();
    EXPECT_NEAR(*rec.cost, s.optimal_length, urabench::datasets::movingai::optimal_length_tolerance(s)) << rec.key();
    EXPECT_EQ(rec.optimality_failure, "") << rec.key();
  }
  std::ifstream table(dir_ / "out/table_optimality.csv");
  std::stringstream text;
  text << table.rdbuf();
  // Every scenario solved at its optimal length by both planners, no check failure.
  const std::string row = fmt_row(scenarios.size());
  EXPECT_NE(text.str().find("movingai,arena,astar," + row), std::string::npos) << text.str();
  EXPECT_NE(text.str().find("movingai,arena,dijkstra," + row), std::string::npos) << text.str();
}

TEST_F(MovingAiRun, AWrongOptimumFailsTheRunAndNamesTheCase) {
  fs::copy_file(kArena, dir_ / "arena.map");
  std::ifstream in(kShared / "datasets/movingai/arena.map.scen");
  std::ofstream out(dir_ / "arena.map.scen");
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    if (++n == 40) line.replace(line.rfind('\t') + 1, std::string::npos, "1.00000000");  // not its optimum
    out << line << "\n";
  }
  out.close();
  const auto r = run_urabench("run --quiet --config " + experiment(dir_, kOptimalPlanners).string() + " --out " +
                              (dir_ / "out").string());
  EXPECT_NE(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("optimality check FAILED for 2 case(s)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("movingai/scen/arena/38/astar"), std::string::npos) << r.out;
}

TEST_F(MovingAiRun, BucketsAndLimitsSelectScenarios) {
  const auto r = run_urabench("run --quiet --config " +
                              experiment(kShared / "datasets/movingai/arena.map.scen", kOptimalPlanners,
                                         "buckets = \"3-4\"\nmax_problems_per_map = 5")
                                  .string() +
                              " --out " + (dir_ / "out").string());
  ASSERT_EQ(r.status, 0) << r.out;
  const auto records = urabench::analysis::read_records_jsonl((dir_ / "out/records.jsonl").string());
  ASSERT_EQ(records.size(), 10u);
  for (const auto& rec : records) EXPECT_TRUE(*rec.bucket == 3 || *rec.bucket == 4) << *rec.bucket;
}

TEST_F(MovingAiRun, PlannersThatCannotFollowTheMovementRuleAreRefused) {
  const auto r = run_urabench("run --quiet --config " +
                              experiment(kShared / "datasets/movingai/arena.map.scen",
                                         kOptimalPlanners + "[[planners]]\nname = \"urastar\"\n")
                                  .string() +
                              " --out " + (dir_ / "out").string());
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("planner 'urastar' (urastar) cannot follow the movement rule"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(dir_ / "out/records.jsonl"));
}

TEST_F(MovingAiRun, PlanOnAMapAtItsNativeSizeWithoutCornerCutting) {
  const auto scenarios = urabench::datasets::movingai::read_scenarios(kShared / "datasets/movingai/arena.map.scen");
  const auto& s = scenarios.back();  // the longest
  const std::string where = fmt_cell(s.start) + " --goal " + fmt_cell(s.goal);
  const auto r = run_urabench("plan --map " + kArena.string() + " --planner astar --start " + where);
  ASSERT_EQ(r.status, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out.substr(r.out.find('{')));
  EXPECT_EQ(j.at("grid"), nlohmann::json::array({49, 49}));
  EXPECT_FALSE(j.at("parameters").at("corner_cutting").get<bool>());
  EXPECT_NEAR(j.at("cost").get<double>(), s.optimal_length, urabench::datasets::movingai::optimal_length_tolerance(s));
  EXPECT_DOUBLE_EQ(j.at("path_accuracy").get<double>(), 100.0);

  const auto urastar = run_urabench("plan --map " + kArena.string() + " --planner urastar --start " + where);
  EXPECT_EQ(urastar.status, 2);
  EXPECT_NE(urastar.out.find("cannot follow MovingAI's movement rule"), std::string::npos) << urastar.out;
  const auto grid = run_urabench("plan --map " + kArena.string() + " --grid 100 --start " + where);
  EXPECT_NE(grid.out.find("--grid does not apply to --map"), std::string::npos) << grid.out;
  const auto both = run_urabench("plan --map " + kArena.string() + " --prob " + kArena.string() + " --start " + where);
  EXPECT_NE(both.out.find("exactly one of --prob"), std::string::npos) << both.out;
}

}  // namespace
