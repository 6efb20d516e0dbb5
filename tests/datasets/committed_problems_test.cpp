// The committed problem files under datasets/problems/: readable, consistent with the data, and
// (for the synthetic set, which needs no data) exactly what the generator produces for its seed.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "shared_data.hpp"
#include "urabench/datasets/components.hpp"
#include "urabench/datasets/problem_generator.hpp"
#include "urabench/datasets/problems.hpp"
#include "urabench/datasets/scene.hpp"
#include "urabench/datasets/synthetic.hpp"

namespace {

namespace fs = std::filesystem;
namespace ds = urabench::datasets;

const fs::path kProblems = fs::path(URABENCH_SOURCE_DIR) / "datasets" / "problems";

struct Expectation {
  std::string file;
  std::size_t count;
  bool min_distance;    // generated with the distance rule (not imported or keypoint pairs)
  bool same_component;  // all but the authors' points, which are only snapped
};

const std::vector<Expectation> kFiles{
    {"synthetic-test.csv", 48, true, true},       {"mrd-test.csv", 196, true, true},
    {"mrd-test-authors.csv", 49, false, false},   {"deepglobe-train.csv", 32, true, true},
    {"aerial-offroad-test.csv", 64, false, true}, {"rural-roads-test.csv", 32, true, true}};

TEST(CommittedProblems, SyntheticSetIsWhatTheGeneratorGives) {
  const auto committed = ds::read_problems_csv(kProblems / "synthetic-test.csv");
  std::vector<ds::Problem> regenerated;
  for (const auto& r : ds::list_synthetic()) {
    const auto [w, h] = ds::planning_grid_size(r, 600);
    for (auto& p : ds::generate_problems(r, ds::load_ground_truth(r, w, h), {.per_image = 4, .seed = 1})) {
      regenerated.push_back(p);
    }
  }
  EXPECT_EQ(ds::problems_csv_text(committed), ds::problems_csv_text(regenerated));
}

TEST(CommittedProblems, EveryFileIsValidAgainstItsGroundTruth) {
  const auto root = urabench::testing::shared_datasets();
  for (const auto& e : kFiles) {
    SCOPED_TRACE(e.file);
    const auto problems = ds::read_problems_csv(kProblems / e.file);
    EXPECT_EQ(problems.size(), e.count);
    if (problems.empty()) continue;
    if (problems.front().dataset != "synthetic" && !root) {
      std::cout << "[ SKIPPED ] " << e.file << ": shared datasets not found at " URABENCH_SHARED_DIR "/datasets\n";
      continue;
    }
    std::map<std::string, ds::ImageRecord> records;
    for (auto& r : ds::list_split(problems.front().dataset, problems.front().split, root.value_or("."))) {
      records[r.stem] = r;
    }
    std::string loaded;
    urabench::core::BinaryGrid truth;
    ds::Components comps;
    for (const auto& p : problems) {
      ASSERT_TRUE(records.contains(p.image)) << p.image;
      if (loaded != p.image) {
        truth = ds::load_ground_truth(records[p.image], p.grid_width, p.grid_height);
        comps = ds::label_components(truth);
        loaded = p.image;
      }
      EXPECT_EQ(truth[p.start], 1) << p.image << " " << p.id;
      EXPECT_EQ(truth[p.goal], 1) << p.image << " " << p.id;
      if (e.same_component) {
        EXPECT_EQ(comps.label[p.start], comps.label[p.goal]) << p.image << " " << p.id;
      }
      if (e.min_distance) {
        EXPECT_GE(std::hypot(p.start.x - p.goal.x, p.start.y - p.goal.y), 200.0) << p.image << " " << p.id;
      }
    }
  }
}

}  // namespace
