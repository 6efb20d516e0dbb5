// The planner catalogue's public registration API (planners/catalogue.hpp), exercised by a toy
// planner registered from this test alone: with one entry and its fields() declaration it is
// listed with its parameter (default, range, doc) by `urabench planners`' listing, built by name
// with an override, refuses an unknown key and an out-of-range value, and runs through the harness
// into a run's records and manifest - with no other edit anywhere.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "urabench/analysis/record.hpp"
#include "urabench/core/error.hpp"
#include "urabench/harness/commands.hpp"
#include "urabench/harness/experiment.hpp"
#include "urabench/harness/runner.hpp"
#include "urabench/planners/catalogue.hpp"
#include "urabench/planners/registry.hpp"
#include "urabench/replanning/registry.hpp"

namespace {

namespace fs = std::filesystem;
using namespace urabench;
using planners::Cell;

struct ToyParams {
  float threshold = 0.4f;

  template <class V>
  void fields(V& v) {
    v.param("threshold", threshold, core::closed(0.1f, 0.9f), "toy: a cell is free iff M(s) >= threshold");
  }
  ToyParams with(const nlohmann::json& overrides, const std::string& planner) const {
    return planners::read_params(*this, overrides, planner);
  }
};

// Breadth-first search over the 8-connected free cells: the fewest moves, not the shortest path.
class ToyBfs final : public planners::StaticPlanner {
 public:
  ToyBfs(std::string name, ToyParams params) : name_(std::move(name)), params_(params) {}
  std::string_view name() const override { return name_; }
  nlohmann::json parameters() const override { return planners::write_params(params_); }
  planners::PlanResult plan(const planners::PlanningProblem& problem) override {
    planners::validate_problem(problem);
    const core::ProbabilityGrid& m = *problem.probability;
    const auto free = [&](Cell c) { return m.contains(c) && m[c] >= params_.threshold; };
    planners::PlanResult r;
    if (!free(problem.start) || !free(problem.goal)) {
      r.failure = "start or goal blocked";
      return r;
    }
    std::vector<std::int64_t> parent(m.size(), -2);
    std::deque<Cell> queue{problem.start};
    parent[m.index(problem.start)] = -1;
    while (!queue.empty() && parent[m.index(problem.goal)] == -2) {
      const Cell c = queue.front();
      queue.pop_front();
      ++r.stats.expanded;
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          const Cell n{c.x + dx, c.y + dy};
          if ((dx == 0 && dy == 0) || !free(n) || parent[m.index(n)] != -2) continue;
          parent[m.index(n)] = static_cast<std::int64_t>(m.index(c));
          ++r.stats.generated;
          queue.push_back(n);
        }
      }
    }
    if (parent[m.index(problem.goal)] == -2) {
      r.failure = "no path";
      return r;
    }
    for (std::int64_t i = static_cast<std::int64_t>(m.index(problem.goal)); i != -1; i = parent[static_cast<std::size_t>(i)]) {
      r.path.push_back({static_cast<int>(i % m.width()), static_cast<int>(i / m.width())});
    }
    std::reverse(r.path.begin(), r.path.end());
    r.cost = 0.0;
    for (std::size_t i = 1; i < r.path.size(); ++i) {
      r.cost += std::hypot(r.path[i].x - r.path[i - 1].x, r.path[i].y - r.path[i - 1].y);
    }
    r.reached_goal = true;
    return r;
  }

 private:
  std::string name_;
  ToyParams params_;
};

constexpr const char* kToy = "toy-bfs";

// The one line a planner's author adds (here from the test, before anything looks the name up).
void register_toy() {
  static const bool once = [] {
    planners::catalogue().add(planners::static_entry<ToyBfs>(kToy, "toy: BFS on the thresholded map", ToyParams{}));
    return true;
  }();
  (void)once;
}

class Catalogue : public ::testing::Test {
 protected:
  void SetUp() override { register_toy(); }
};

TEST_F(Catalogue, ToyIsListedWithItsParameter) {
  const nlohmann::json all = harness::planners_listing();
  const nlohmann::json* toy = nullptr;
  bool dstarlite = false;
  for (const auto& p : all) {
    if (p.at("name") == kToy) toy = &p;
    dstarlite = dstarlite || (p.at("name") == "dstarlite" && p.at("kind") == "replanner");
  }
  EXPECT_TRUE(dstarlite) << "the listing holds the replanners too: " << all.dump();
  ASSERT_NE(toy, nullptr) << all.dump();
  EXPECT_EQ(toy->at("kind"), "static");
  EXPECT_EQ(toy->at("summary"), "toy: BFS on the thresholded map");
  ASSERT_EQ(toy->at("parameters").size(), 1u) << toy->dump();
  const auto& q = toy->at("parameters").at(0);
  EXPECT_EQ(q.at("name"), "threshold");
  EXPECT_FLOAT_EQ(q.at("default").get<float>(), 0.4f);
  EXPECT_EQ(q.at("range"), "[0.1, 0.9]");
  EXPECT_EQ(q.at("doc"), "toy: a cell is free iff M(s) >= threshold");
  // And through the registry functions the harness uses.
  EXPECT_TRUE(planners::is_static_planner(kToy));
  EXPECT_FALSE(replanning::is_replanner(kToy));
  const auto names = planners::static_planner_names();
  EXPECT_NE(std::find(names.begin(), names.end(), kToy), names.end());
  EXPECT_EQ(planners::static_planner_summary(kToy), "toy: BFS on the thresholded map");
}

TEST_F(Catalogue, ToyIsBuiltByNameWithOverridesAndRefusesBadOnes) {
  EXPECT_FLOAT_EQ(planners::make_static_planner(kToy)->parameters().at("threshold").get<float>(), 0.4f);
  const auto p = planners::make_static_planner(kToy, {{"threshold", 0.25}});
  EXPECT_EQ(p->name(), kToy);
  EXPECT_FLOAT_EQ(p->parameters().at("threshold").get<float>(), 0.25f);
  EXPECT_EQ(p->parameters().size(), 1u);
  try {
    planners::make_static_planner(kToy, {{"treshold", 0.3}});
    ADD_FAILURE() << "an unknown key was accepted";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("treshold"), std::string::npos) << e.what();
  }
  EXPECT_THROW(planners::make_static_planner(kToy, {{"threshold", 0.95}}), core::InputError);
  EXPECT_THROW(planners::make_static_planner(kToy, {{"threshold", "high"}}), core::InputError);
  EXPECT_THROW(replanning::make_replanner(kToy), core::InputError);  // a static planner, not a replanner
  // A second entry of the same name is refused.
  EXPECT_THROW(planners::catalogue().add(planners::static_entry<ToyBfs>(kToy, "again", ToyParams{})), core::InputError);
}

TEST_F(Catalogue, ToyRunsThroughTheHarnessIntoRecordsAndManifest) {
  const fs::path dir = fs::temp_directory_path() / ("urabench_catalogue_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const nlohmann::json j = {
      {"name", "toy"},
      {"seed", 7},
      {"grid", 600},
      {"source", {{"type", "simulated"}}},
      {"datasets",
       {{{"name", "synthetic"}, {"split", "test"}, {"problems", "datasets/problems/synthetic-test.csv"},
         {"max_images", 2}, {"max_problems_per_image", 2}}}},
      {"planners", {{{"name", kToy}, {"params", {{"threshold", 0.3}}}}, {{"name", "astar"}}}}};
  const harness::Experiment e = harness::parse_experiment(j, fs::path(URABENCH_SOURCE_DIR) / "experiments" / "toy.toml");
  harness::RunOptions o;
  o.out = dir;
  o.threads = 1;
  o.progress = false;
  const harness::RunSummary s = harness::run_experiment(e, o);
  EXPECT_EQ(s.errors, 0u);
  EXPECT_EQ(s.ran, 2u * 2u * 2u);

  const auto manifest = nlohmann::json::parse(std::ifstream(dir / "manifest.json"));
  const nlohmann::json* entry = nullptr;
  for (const auto& p : manifest.at("planners")) {
    if (p.at("name") == kToy) entry = &p;
  }
  ASSERT_NE(entry, nullptr) << manifest.at("planners").dump();
  EXPECT_EQ(entry->at("kind"), "static");
  EXPECT_FLOAT_EQ(entry->at("params").at("threshold").get<float>(), 0.3f);
  EXPECT_FLOAT_EQ(entry->at("non_default").at("threshold").get<float>(), 0.3f);
  EXPECT_FALSE(entry->at("params_hash").get<std::string>().empty());

  std::size_t toy_records = 0, reached = 0;
  for (const auto& r : analysis::read_records_jsonl((dir / "records.jsonl").string())) {
    EXPECT_TRUE(r.error.empty()) << r.key() << ": " << r.error;
    if (r.planner != kToy) continue;
    ++toy_records;
    reached += r.reached_goal ? 1 : 0;
  }
  EXPECT_EQ(toy_records, 2u * 2u);
  EXPECT_GT(reached, 0u);
  fs::remove_all(dir);
}

}  // namespace
