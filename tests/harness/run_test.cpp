// End-to-end tests of `urabench run` on the synthetic scenes (always available) and on the real
// MRD samples in ../shared (skipped when absent).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <set>

#include "support/run_cli.hpp"
#include "urabench/analysis/record.hpp"
#include "urabench/datasets/dataset.hpp"
#include "urabench/datasets/probability_source.hpp"

namespace {

namespace fs = std::filesystem;
using urabench::analysis::Record;
using urabench::testing::run_urabench;

const fs::path kSource = URABENCH_SOURCE_DIR;

class RunCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("urabench_run_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string quick() const { return (kSource / "experiments/quick.toml").string(); }
  std::string run(const std::string& out, const std::string& extra = "") const {
    const auto r = run_urabench("run --quiet --config " + quick() + " --out " + (dir_ / out).string() + " " + extra);
    EXPECT_EQ(r.status, 0) << r.out;
    return r.out;
  }
  std::vector<Record> records(const std::string& out) const {
    return urabench::analysis::read_records_jsonl((dir_ / out / "records.jsonl").string());
  }
  // Everything but the timings, keyed by record key.
  static std::map<std::string, std::string> untimed(const std::vector<Record>& rs) {
    std::map<std::string, std::string> m;
    for (Record r : rs) {
      r.seconds = r.initial_seconds = r.replan_seconds = r.worst_replan_seconds = 0;
      m[r.key()] = urabench::analysis::to_json(r).dump();
    }
    return m;
  }
  fs::path dir_;
};

TEST_F(RunCommand, WritesRecordsManifestAndTables) {
  const std::string out = run("a");
  EXPECT_NE(out.find("Table II"), std::string::npos) << out;
  for (const char* f : {"records.jsonl", "records.csv", "manifest.json", "table_static.md", "table_static.tex",
                        "table_static.csv", "table_dynamic.md", "table_dynamic.tex", "table_dynamic.csv"}) {
    EXPECT_TRUE(fs::exists(dir_ / "a" / f)) << f;
  }
  const auto rs = records("a");
  EXPECT_EQ(rs.size(), 3u * 2u * 4u);  // max_images 3, max_problems_per_image 2, three planners + a replanner
  const auto manifest = nlohmann::json::parse(std::ifstream(dir_ / "a" / "manifest.json"));
  EXPECT_EQ(manifest["status"], "complete");
  EXPECT_EQ(manifest["experiment"]["name"], "quick");
  EXPECT_TRUE(manifest["git"].contains("commit"));
  for (const Record& r : rs) EXPECT_TRUE(r.error.empty()) << r.key() << ": " << r.error;
}

TEST_F(RunCommand, SameRecordsForAnyThreadCountAndShardSplit) {
  run("t1", "--threads 1");
  run("t2", "--threads 2");
  const auto one = untimed(records("t1"));
  EXPECT_EQ(one, untimed(records("t2")));
  run("s0", "--shard 0/2");
  run("s1", "--shard 1/2");
  auto merged = untimed(records("s0"));
  const auto second = untimed(records("s1"));
  for (const auto& [k, v] : second) EXPECT_TRUE(merged.emplace(k, v).second) << "in both shards: " << k;
  EXPECT_EQ(merged, one);
}

TEST_F(RunCommand, ResumeAfterACrashLosesNothingAndDuplicatesNothing) {
  run("full");
  const auto full = untimed(records("full"));
  // Simulate a crash: keep the first 7 lines and half of the 8th.
  fs::create_directories(dir_ / "crashed");
  std::ifstream in(dir_ / "full" / "records.jsonl");
  std::ofstream cut(dir_ / "crashed" / "records.jsonl");
  std::string line;
  for (int i = 0; i < 7 && std::getline(in, line); ++i) cut << line << "\n";
  std::getline(in, line);
  cut << line.substr(0, line.size() / 2);
  cut.close();
  // A run writes its manifest before any record; --resume checks it.
  fs::copy_file(dir_ / "full" / "manifest.json", dir_ / "crashed" / "manifest.json");
  const std::string out = run("crashed", "--resume");
  const auto resumed = records("crashed");
  std::set<std::string> keys;
  for (const auto& r : resumed) EXPECT_TRUE(keys.insert(r.key()).second) << "duplicate " << r.key();
  EXPECT_EQ(untimed(resumed), full);
}

// The metrics in the records are recomputed here from the saved paths and the ground truth.
TEST_F(RunCommand, RecordsMatchMetricsRecomputedFromSavedPaths) {
  run("p", "--save-paths");
  std::map<std::string, std::vector<std::pair<int, int>>> paths;
  std::ifstream in(dir_ / "p" / "paths.jsonl");
  std::string line;
  while (std::getline(in, line)) {
    const auto j = nlohmann::json::parse(line);
    auto& cells = paths[j["key"].get<std::string>()];
    for (const auto& c : j["path"]) cells.push_back({c[0].get<int>(), c[1].get<int>()});
  }
  const auto source = urabench::datasets::make_probability_source({{"type", "simulated"}});
  const auto images = urabench::datasets::list_split("synthetic", "test", {});
  int checked = 0;
  for (const Record& r : records("p")) {
    ASSERT_TRUE(paths.count(r.key())) << r.key();
    const auto& path = paths[r.key()];
    if (!r.reached_goal) {
      EXPECT_TRUE(path.empty());
      continue;
    }
    ASSERT_FALSE(path.empty());
    EXPECT_EQ(path.front(), std::make_pair(r.start_x, r.start_y));
    EXPECT_EQ(path.back(), std::make_pair(r.goal_x, r.goal_y));
    double length = 0;
    for (std::size_t i = 1; i < path.size(); ++i) {
      length += std::hypot(path[i].first - path[i - 1].first, path[i].second - path[i - 1].second);
    }
    EXPECT_NEAR(*r.path_length, length, 1e-6);
    EXPECT_NEAR(*r.normalized_length, length / std::hypot(r.goal_x - r.start_x, r.goal_y - r.start_y), 1e-6);
    const auto image = std::find_if(images.begin(), images.end(), [&](const auto& i) { return i.stem == r.image; });
    ASSERT_NE(image, images.end());
    const auto maps = source->load(*image, r.grid_width, r.grid_height, 0);
    int good = 0;
    for (const auto& [x, y] : path) good += maps.ground_truth[{x, y}] != 0;
    EXPECT_NEAR(*r.path_accuracy, 100.0 * good / static_cast<double>(path.size()), 1e-6);
    ++checked;
  }
  EXPECT_GT(checked, 5);
}

TEST_F(RunCommand, BadConfigsNameTheFileAndTheField) {
  auto write = [&](const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
    return (dir_ / name).string();
  };
  const std::string problems = (kSource / "datasets/problems/synthetic-test.csv").string();
  const std::string base = "[[datasets]]\nname = \"synthetic\"\nproblems = \"" + problems + "\"\n";
  auto r = run_urabench("run --quiet --out " + (dir_ / "x").string() + " --config " +
                        write("unknown_key.toml", "colour = 1\n" + base + "[[planners]]\nname = \"astar\"\n"));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("unknown key 'colour'"), std::string::npos) << r.out;
  r = run_urabench("run --quiet --out " + (dir_ / "x").string() + " --config " +
                   write("bad_planner.toml", base + "[[planners]]\nname = \"astra\"\n"));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("unknown planner 'astra'"), std::string::npos) << r.out;
  r = run_urabench("run --quiet --out " + (dir_ / "x").string() + " --config " +
                   write("bad_param.toml", base + "[[planners]]\nname = \"astar\"\nparams = { wieght = 2 }\n"));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("wieght"), std::string::npos) << r.out;
  r = run_urabench("run --quiet --out " + (dir_ / "x").string() + " --config " + write("syntax.toml", "name = \n"));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("syntax.toml:1"), std::string::npos) << r.out;
  r = run_urabench("run --quiet --threads -3 --config " + quick());
  EXPECT_EQ(r.status, 2);
  r = run_urabench("run --quiet --shard 2/2 --config " + quick());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("--shard"), std::string::npos) << r.out;
}

// A corrupt mask and a mask of another aspect ratio become error records naming the file; the
// good image's cases still run, and the exit status says that errors happened.
TEST_F(RunCommand, BadImagesAreRecordedAsErrorsAndTheRunGoesOn) {
  const fs::path set = dir_ / "data" / "bad-set";
  fs::create_directories(set / "images");
  fs::create_directories(set / "masks");
  cv::Mat image(64, 64, CV_8UC3, cv::Scalar(90, 120, 80)), mask(64, 64, CV_8U, cv::Scalar(255));
  for (const char* stem : {"good", "corrupt", "wide"}) cv::imwrite((set / "images" / (std::string(stem) + ".png")).string(), image);
  cv::imwrite((set / "masks" / "good.png").string(), mask);
  std::ofstream(set / "masks" / "corrupt.png") << "not a png at all";
  cv::imwrite((set / "masks" / "wide.png").string(), cv::Mat(32, 64, CV_8U, cv::Scalar(255)));
  std::ofstream csv(dir_ / "problems.csv");
  csv << "dataset,split,image,problem,start_x,start_y,goal_x,goal_y,grid_width,grid_height,snap_distance\n";
  for (const char* stem : {"good", "corrupt", "wide"}) csv << "bad-set,test," << stem << ",0,2,2,60,60,64,64,0\n";
  csv.close();
  // The paper preset: its one cut of this 64x64 all-road map leaves the good image's problem solvable.
  std::ofstream(dir_ / "bad.toml") << "grid = 64\n[source]\ntype = \"simulated\"\npreset = \"paper\"\n"
                                   << "[[datasets]]\nname = \"bad-set\"\nproblems = \""
                                   << (dir_ / "problems.csv").string() << "\"\n[[planners]]\nname = \"astar\"\n";
  const auto r = run_urabench("run --quiet --data " + (dir_ / "data").string() + " --config " +
                              (dir_ / "bad.toml").string() + " --out " + (dir_ / "bad").string());
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("2 case(s) could not run"), std::string::npos) << r.out;
  std::map<std::string, Record> by_image;
  for (const Record& rec : records("bad")) by_image[rec.image] = rec;
  ASSERT_EQ(by_image.size(), 3u);
  EXPECT_TRUE(by_image["good"].error.empty()) << by_image["good"].error;
  EXPECT_TRUE(by_image["good"].reached_goal);
  EXPECT_NE(by_image["corrupt"].error.find("corrupt.png"), std::string::npos) << by_image["corrupt"].error;
  EXPECT_NE(by_image["wide"].error.find("aspect"), std::string::npos) << by_image["wide"].error;
  std::ifstream table(dir_ / "bad" / "table_static.md");
  const std::string md((std::istreambuf_iterator<char>(table)), {});
  EXPECT_NE(md.find("(+2 errors)"), std::string::npos) << md;
}

TEST_F(RunCommand, RealMrdSamplesProduceCheckedRecords) {
  const fs::path shared = fs::path(URABENCH_SHARED_DIR) / "datasets";
  if (!fs::exists(shared / "mrd")) GTEST_SKIP() << "../shared/datasets/mrd not present";
  const std::string config = (dir_ / "mrd.toml").string();
  std::ofstream(config) << "name = \"mrd-small\"\n[source]\ntype = \"simulated\"\n[[datasets]]\nname = \"mrd\"\n"
                           "split = \"test\"\nrequired = true\nmax_images = 4\nproblems = \""
                        << (kSource / "datasets/problems/mrd-test-authors.csv").string()
                        << "\"\n[[planners]]\nname = \"astar\"\n[[planners]]\nname = \"urastar\"\n";
  const auto r = run_urabench("run --quiet --save-paths --data " + shared.string() + " --config " + config + " --out " +
                              (dir_ / "mrd").string());
  ASSERT_EQ(r.status, 0) << r.out;
  const auto rs = records("mrd");
  ASSERT_EQ(rs.size(), 8u);
  for (const Record& rec : rs) {
    EXPECT_TRUE(rec.error.empty()) << rec.error;
    if (rec.planner == "urastar") {
      EXPECT_TRUE(rec.reached_goal) << "URA* always returns a path";
    }
    if (rec.reached_goal) {
      EXPECT_GE(*rec.normalized_length, 1.0 - 1e-9);
      EXPECT_GE(*rec.path_accuracy, 0.0);
      EXPECT_LE(*rec.path_accuracy, 100.0);
    }
  }
}

}  // namespace
