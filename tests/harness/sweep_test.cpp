// Perception sweeps ([sweep] in an experiment, harness/sweep.hpp): parsing, the points' experiments,
// and a small sweep on synthetic scenes end to end, checked against each point's own records.
#include <gtest/gtest.h>

#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "urabench/analysis/record.hpp"
#include "urabench/core/error.hpp"
#include "urabench/datasets/probability_source.hpp"
#include "urabench/harness/experiment.hpp"
#include "urabench/harness/map_scores.hpp"
#include "urabench/harness/sweep.hpp"

namespace {

namespace fs = std::filesystem;
using urabench::core::InputError;
using namespace urabench::harness;

const fs::path kSource = URABENCH_SOURCE_DIR;

class Sweep : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("urabench_sweep_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // A small experiment on two synthetic scenes, one problem each, with `sweep` appended.
  Experiment experiment(const std::string& sweep) const {
    const fs::path file = dir_ / "sweep.toml";
    // The paper preset: no per-image recall spread, so two images hit each point's targets.
    std::ofstream(file) << "name = \"tiny\"\nseed = 3\ngrid = 200\n[source]\ntype = \"simulated\"\npreset = \"paper\"\n"
                        << "[[datasets]]\nname = \"synthetic\"\nsplit = \"test\"\nproblems = \""
                        << (kSource / "datasets/problems/synthetic-test.csv").string()
                        << "\"\nmax_images = 2\nmax_problems_per_image = 1\n"
                        << "[[planners]]\nname = \"astar\"\n[[planners]]\nname = \"urastar\"\n"
                        << sweep;
    return load_experiment(file);
  }
  RunOptions options() const {
    RunOptions o;
    o.out = dir_ / "out";
    o.threads = 1;
    o.progress = false;
    return o;
  }
  fs::path dir_;
};

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST_F(Sweep, ListsAreZippedIntoLabelledPoints) {
  const Experiment e = experiment("[sweep.source]\niou = [0.6, 0.9]\nrecall = [0.4, 0.8]\n");
  ASSERT_EQ(e.sweep.size(), 2u);
  EXPECT_EQ(e.sweep[0].label, "iou=0.6, recall=0.4");
  EXPECT_DOUBLE_EQ(e.sweep[1].source.at("recall").get<double>(), 0.8);
  const Experiment p = sweep_point_experiment(e, 1);
  EXPECT_TRUE(p.sweep.empty());
  EXPECT_EQ(p.source.at("type"), "simulated");
  EXPECT_DOUBLE_EQ(p.source.at("iou").get<double>(), 0.9);
  EXPECT_FALSE(p.as_json.contains("sweep"));  // a point's manifest parses as a plain experiment
  EXPECT_DOUBLE_EQ(p.as_json.at("source").at("iou").get<double>(), 0.9);
  EXPECT_NE(p.name.find("iou=0.9"), std::string::npos);
}

TEST_F(Sweep, BadSweepsAreRefusedWithTheirReason) {
  EXPECT_NE(message_of([&] { experiment("[sweep.source]\niou = [0.6, 0.9]\nrecall = [0.4]\n"); }).find("expected a list of two"),
            std::string::npos);
  EXPECT_NE(message_of([&] { experiment("[sweep.source]\niou = [0.6, 0.9]\nrecall = [0.4, 0.5, 0.6]\n"); })
                .find("lists are zipped"),
            std::string::npos);
  EXPECT_NE(message_of([&] { experiment("[sweep.source]\ntype = [\"simulated\", \"files\"]\n"); }).find("cannot be swept"),
            std::string::npos);
  EXPECT_NE(message_of([&] { experiment("[sweep.source]\niou = [[0.6], [0.9]]\n"); }).find("not a number"), std::string::npos);
  EXPECT_NE(message_of([&] { experiment("[sweep]\nmark = 3\n[sweep.source]\niou = [0.6, 0.9]\n"); }).find("'mark'"),
            std::string::npos);
  EXPECT_NE(message_of([&] { experiment("[sweep]\npoints = 3\n"); }).find("unknown key 'points'"), std::string::npos);
  // A value the source refuses fails before any point runs, naming the point.
  const Experiment bad = experiment("[sweep.source]\niou = [0.6, 1.5]\n");
  const std::string why = message_of([&] { run_sweep(bad, options()); });
  EXPECT_NE(why.find("sweep point 2"), std::string::npos) << why;
  EXPECT_FALSE(fs::exists(dir_ / "out" / "points"));
}

TEST_F(Sweep, EachPointIsARunAndTheSummaryAgreesWithItsRecords) {
  const Experiment e = experiment("[sweep.source]\niou = [0.6, 0.95]\nrecall = [0.3, 0.95]\n");
  const SweepSummary s = run_sweep(e, options());
  ASSERT_EQ(s.points.size(), 2u);
  ASSERT_EQ(s.rows.size(), 4u);  // 2 points x 2 planners, one dataset
  std::map<std::pair<std::size_t, std::string>, const SweepRow*> rows;
  for (const SweepRow& r : s.rows) rows[{r.point, r.result.planner}] = &r;
  for (std::size_t k = 0; k < 2; ++k) {
    const fs::path point = dir_ / "out" / "points" / (k == 0 ? "01" : "02");
    const auto records = urabench::analysis::read_records_for_tables((point / "records.jsonl").string());
    ASSERT_EQ(records.size(), 4u);  // 2 images x 1 problem x 2 planners
    for (const char* planner : {"astar", "urastar"}) {
      int reached = 0, n = 0;
      for (const auto& r : records) {
        if (r.planner == planner) ++n, reached += r.reached_goal ? 1 : 0;
      }
      const SweepRow* row = rows.at({k, planner});
      EXPECT_DOUBLE_EQ(row->result.success_rate, 100.0 * reached / n) << planner << " at point " << k + 1;
      EXPECT_EQ(row->maps.images, 2u);
    }
    EXPECT_TRUE(fs::exists(point / "map_scores.csv"));
  }
  // The maps follow the swept targets: the simulated source hits its recall target within a few
  // points, and the better point's maps score a higher IoU.
  EXPECT_NEAR(rows.at({0, "astar"})->maps.recall, 0.3, 0.05);
  EXPECT_NEAR(rows.at({1, "astar"})->maps.recall, 0.95, 0.05);
  EXPECT_GT(rows.at({1, "astar"})->maps.iou_traversable, rows.at({0, "astar"})->maps.iou_traversable + 0.3);
  EXPECT_GT(rows.at({0, "astar"})->maps.mean_probability_traversable, 0.0);
  for (const auto& f : s.figures) EXPECT_GT(fs::file_size(f), 500u) << f;
  EXPECT_EQ(s.figures.size(), 6u);  // 3 metrics x (svg, png), static only
  EXPECT_TRUE(fs::exists(dir_ / "out" / "sweep.csv"));
  std::ifstream csv(dir_ / "out" / "sweep.csv");
  int lines = 0;
  for (std::string l; std::getline(csv, l);) ++lines;
  EXPECT_EQ(lines, 5);

  // A second sweep into the same directory is refused; --resume runs nothing again.
  EXPECT_NE(message_of([&] { run_sweep(e, options()); }).find("already holds a sweep"), std::string::npos);
  RunOptions resume = options();
  resume.resume = true;
  const SweepSummary again = run_sweep(e, resume);
  ASSERT_EQ(again.points.size(), 2u);
  EXPECT_EQ(again.points[0].ran + again.points[1].ran, 0u);
  EXPECT_EQ(again.points[0].resumed + again.points[1].resumed, 8u);

  // Another run's results can be marked: here point 2's directory stands in for a model run.
  const fs::path mark = dir_ / "mark";
  fs::copy(dir_ / "out" / "points" / "02", mark, fs::copy_options::recursive);
  fs::remove(mark / "map_scores.csv");  // scored again from its manifest
  std::ofstream(dir_ / "sweep.toml", std::ios::app) << "";
  Experiment marked = experiment("[sweep]\nmark = \"" + mark.string() + "\"\n[sweep.source]\niou = [0.6, 0.95]\nrecall = [0.3, 0.95]\n");
  RunOptions o = options();
  o.out = dir_ / "marked";
  const SweepSummary m = run_sweep(marked, o);
  EXPECT_EQ(m.figures.size(), 6u);
  const auto mark_scores = score_run_maps(mark, std::nullopt);
  ASSERT_EQ(mark_scores.size(), 2u);
  EXPECT_NEAR(mean_by_dataset(mark_scores).front().iou_traversable, rows.at({1, "astar"})->maps.iou_traversable, 1e-9);
  // Another source's maps of the same run: point 1's source on point 2's images, problems and seed
  // gives point 1's own scores; every image's one problem is in its map structure.
  const nlohmann::json point1_source = {{"type", "simulated"}, {"preset", "paper"}, {"iou", 0.6}, {"recall", 0.3}};
  const auto as_point1 = score_run_maps(dir_ / "out" / "points" / "02", point1_source, std::nullopt);
  const auto point1 = score_run_maps(dir_ / "out" / "points" / "01", std::nullopt);
  ASSERT_EQ(as_point1.size(), point1.size());
  for (std::size_t i = 0; i < point1.size(); ++i) {
    EXPECT_DOUBLE_EQ(as_point1[i].iou_traversable, point1[i].iou_traversable) << i;
    EXPECT_EQ(as_point1[i].structure.problems, 1u);
    EXPECT_EQ(as_point1[i].structure.connected_at_05, point1[i].structure.connected_at_05);
  }
  EXPECT_NE(as_point1[0].iou_traversable, mark_scores[0].iou_traversable);
  const nlohmann::json structure = map_structure_json(point1);
  ASSERT_TRUE(structure.contains("synthetic/test")) << structure.dump();
  EXPECT_EQ(structure.at("synthetic/test").at("problems").get<int>(), 2);
  EXPECT_NEAR(structure.at("synthetic/test").at("recall").get<double>(), rows.at({0, "astar"})->maps.recall, 1e-12);
  Experiment missing = experiment("[sweep]\nmark = \"" + (dir_ / "nothing").string() + "\"\n[sweep.source]\niou = [0.6, 0.95]\n");
  o.out = dir_ / "missing";
  EXPECT_NE(message_of([&] { run_sweep(missing, o); }).find("no records.jsonl"), std::string::npos);
}

// A model source loads its networks when it is built; a sweep must build each point's source once,
// not once to validate it, once to run and once to score the maps. A stand-in "model" type counts.
TEST_F(Sweep, EachPointBuildsItsSourceOnce) {
  static std::atomic<int> built{0};
  urabench::datasets::register_probability_source("model", [](const nlohmann::json& config) {
    ++built;
    nlohmann::json simulated = config;
    simulated["type"] = "simulated";
    return urabench::datasets::make_probability_source(simulated);
  });
  Experiment e = experiment("[sweep.source]\niou = [0.6, 0.95]\n");
  e.source["type"] = "model";
  built = 0;
  const SweepSummary s = run_sweep(e, options());
  ASSERT_EQ(s.points.size(), 2u);
  EXPECT_EQ(s.rows.size(), 4u);
  EXPECT_EQ(built.load(), 2);
}

TEST(MapScores, CsvRoundTripsAndBadFilesAreNamed) {
  const std::vector<MapScore> scores = {{"mrd", "test", "a", 600, 600, 0.5, 0.4, 0.7, 0.6, 0.1, {}}};
  const fs::path f = fs::temp_directory_path() / ("urabench_map_scores_" + std::to_string(::getpid()) + ".csv");
  std::ofstream(f) << map_scores_csv(scores);
  const auto back = read_map_scores_csv(f);
  ASSERT_EQ(back.size(), 1u);
  EXPECT_EQ(back[0].image, "a");
  EXPECT_DOUBLE_EQ(back[0].iou_traversable, 0.4);
  std::ofstream(f) << "dataset,split\nx,y\n";
  EXPECT_THROW(read_map_scores_csv(f), InputError);
  fs::remove(f);
}

}  // namespace
