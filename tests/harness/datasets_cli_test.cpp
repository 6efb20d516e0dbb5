// Runs the real `urabench synth` and `urabench problems ...` and reads their output back.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "support/run_cli.hpp"
#include "urabench/core/map_io.hpp"
#include "urabench/datasets/dataset.hpp"
#include "urabench/datasets/problem_generator.hpp"
#include "urabench/datasets/problems.hpp"
#include "urabench/datasets/scene.hpp"
#include "urabench/datasets/synthetic.hpp"

namespace {

namespace fs = std::filesystem;
namespace ds = urabench::datasets;
using urabench::testing::run_urabench;
using ::testing::HasSubstr;

class DatasetsCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("urabench_datasets_cli_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(DatasetsCli, SynthWritesScenesTheGenericLoaderReadsBack) {
  const auto r = run_urabench("synth --out " + (dir_ / "s").string() + " --count 2 --size 96 --height 64 --seed 7");
  ASSERT_EQ(r.status, 0) << r.out;
  const auto records = ds::list_image_folder(dir_ / "s", "s");
  ASSERT_EQ(records.size(), 2u);
  EXPECT_EQ(records[1].stem, "synthetic-008");
  const auto scene = ds::generate_scene(8, 96, 64);
  EXPECT_EQ(urabench::core::load_mask(*records[1].label), scene.mask);
  EXPECT_EQ(cv::norm(cv::imread(records[1].image->string()), scene.rgb, cv::NORM_INF), 0.0);
  EXPECT_NE(run_urabench("synth --out " + (dir_ / "t").string() + " --size 8").status, 0);
}

TEST_F(DatasetsCli, GenerateWritesValidProblemsForAFolderDataset) {
  ASSERT_EQ(run_urabench("synth --out " + (dir_ / "s").string() + " --count 2 --size 200").status, 0);
  const auto csv = dir_ / "p.csv";
  const auto r = run_urabench("problems generate --dataset " + (dir_ / "s").string() + " --per-image 3 --seed 5 --grid 100 --out " +
                              csv.string());
  ASSERT_EQ(r.status, 0) << r.out;
  const auto problems = ds::read_problems_csv(csv);
  ASSERT_EQ(problems.size(), 6u);
  const auto records = ds::list_image_folder(dir_ / "s", (dir_ / "s").string());
  for (const auto& p : problems) {
    EXPECT_EQ(p.grid_width, 100);
    const auto& rec = p.image == records[0].stem ? records[0] : records[1];
    const auto truth = ds::load_ground_truth(rec, 100, 100);
    EXPECT_EQ(truth[p.start], 1);
    EXPECT_EQ(truth[p.goal], 1);
  }
  // Same seed, same file; printed to stdout without --out.
  const auto again = run_urabench("problems generate --dataset " + (dir_ / "s").string() + " --per-image 3 --seed 5 --grid 100");
  ASSERT_EQ(again.status, 0);
  EXPECT_EQ(again.out, ds::problems_csv_text(problems));
}

TEST_F(DatasetsCli, BadRequestsAreOneLineErrors) {
  auto r = run_urabench("problems generate --dataset nosuch --data-root " + dir_.string());
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.out, HasSubstr("dataset 'nosuch' not found"));
  r = run_urabench("problems import --points x.csv --dataset deepglobe --data-root " + dir_.string());
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.out, HasSubstr("only --dataset mrd --split test can be mapped"));
  r = run_urabench("problems generate --dataset synthetic --split train");
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.out, HasSubstr("unknown split 'train'"));
  r = run_urabench("problems generate --dataset synthetic --per-image 0");
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.out, HasSubstr("--per-image 0"));
}

TEST_F(DatasetsCli, ImportReportsTheSnapDistances) {
  const fs::path shared = fs::path(URABENCH_SHARED_DIR) / "datasets";
  if (!fs::is_directory(shared / "mrd")) GTEST_SKIP() << "shared datasets not found at " << shared;
  const auto r = run_urabench("problems import --points " + (shared / "reference-points/updated_mass_points.csv").string() +
                              " --dataset mrd --data-root " + shared.string() + " --out " + (dir_ / "a.csv").string());
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_THAT(r.out, HasSubstr("imported 49 problems; snap distance max"));
  EXPECT_EQ(ds::read_problems_csv(dir_ / "a.csv").size(), 49u);
}

}  // namespace
