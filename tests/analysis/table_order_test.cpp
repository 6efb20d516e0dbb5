// Tables depend on the set of records, not on their order: the same records shuffled (as shards
// merged in any order, or a resumed run, would give them) produce byte-identical tables.
#include "urabench/analysis/table_order.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>

#include "urabench/analysis/tables.hpp"
#include "urabench/core/error.hpp"

namespace urabench::analysis {
namespace {

// Two datasets, three planners, a replanner, 12 problems on 3 images; lengths, accuracies and
// counters vary between problems (a constant column would make any order look the same), some fail.
std::vector<Record> varied_records() {
  std::mt19937_64 rng(2024);
  std::uniform_real_distribution<double> length(1.0, 2.0), accuracy(40.0, 100.0);
  std::vector<Record> out;
  for (const std::string dataset : {"mrd", "deepglobe"}) {
    for (int image = 0; image < 3; ++image) {
      for (int problem = 0; problem < 4; ++problem) {
        for (const std::string planner : {"astar", "astar30", "urastar", "urdstar"}) {
          Record r;
          r.dataset = dataset;
          r.split = "test";
          r.image = "img" + std::to_string(image);
          r.problem = problem;
          r.planner = planner;
          r.kind = planner == "urdstar" ? "dynamic" : "static";
          r.reached_goal = rng() % 7 != 0;
          if (r.reached_goal) {
            r.normalized_length = length(rng);
            r.path_accuracy = accuracy(rng);
          }
          r.expanded = rng() % 100000;
          r.replans = r.kind == "dynamic" ? rng() % 50 : 0;
          r.seconds = 0.001 * static_cast<double>(rng() % 1000);
          out.push_back(r);
        }
      }
    }
  }
  return out;
}

// Everything write_tables writes, for both kinds.
std::string all_tables(const std::vector<Record>& records, std::uint64_t seed) {
  const auto rows = summarize(records, FailurePenalty::twice_max, seed);
  std::string text;
  for (const std::string kind : {"static", "dynamic"}) {
    text += table_markdown(rows, kind, FailurePenalty::twice_max) + table_latex(rows, kind) + table_csv(rows, kind);
  }
  return text;
}

TEST(TableOrder, ShuffledRecordsGiveByteIdenticalTables) {
  const auto records = varied_records();
  const std::string expected = all_tables(records, 7);
  ASSERT_NE(expected.find("urdstar"), std::string::npos);  // both tables are there
  std::mt19937 rng(11);
  for (int i = 0; i < 20; ++i) {
    auto shuffled = records;
    std::shuffle(shuffled.begin(), shuffled.end(), rng);
    ASSERT_EQ(all_tables(shuffled, 7), expected) << "shuffle " << i;
  }
  auto reversed = records;
  std::reverse(reversed.begin(), reversed.end());
  EXPECT_EQ(all_tables(reversed, 7), expected);
}

TEST(TableOrder, IntervalsFollowTheExperimentSeedAndMeansDoNot) {
  const auto records = varied_records();
  const auto a = summarize(records, FailurePenalty::twice_max, 7);
  const auto b = summarize(records, FailurePenalty::twice_max, 8);
  ASSERT_EQ(a.size(), b.size());
  bool some_interval_differs = false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].normalized_length.mean, b[i].normalized_length.mean);
    some_interval_differs |= a[i].normalized_length.low != b[i].normalized_length.low ||
                             a[i].normalized_length.high != b[i].normalized_length.high;
  }
  EXPECT_TRUE(some_interval_differs);
}

TEST(TableOrder, EveryCellAndMetricHasItsOwnStream) {
  std::set<std::uint64_t> seeds;
  for (const char* kind : {"static", "dynamic"}) {
    for (const char* dataset : {"mrd", "deepglobe"}) {
      for (const char* planner : {"astar", "urastar"}) {
        for (const char* metric : {"normalized_length", "path_accuracy", "expanded", "seconds", "replans"}) {
          seeds.insert(cell_seed(7, kind, dataset, planner, metric));
        }
      }
    }
  }
  EXPECT_EQ(seeds.size(), 2u * 2u * 2u * 5u);
  // Pinned (an independent Python transcription of FNV-1a + splitmix64 gives the same value): the
  // bootstrap intervals of every existing table depend on it.
  EXPECT_EQ(cell_seed(7, "static", "mrd", "astar", "expanded"), 2623540623941910629ull);
  EXPECT_NE(cell_seed(7, "static", "mrd", "astar", "expanded"), cell_seed(8, "static", "mrd", "astar", "expanded"));
  // The parts are separated: moving a character from one part to the next gives another seed.
  EXPECT_NE(cell_seed(7, "static", "mrd", "ab", "c"), cell_seed(7, "static", "mrd", "a", "bc"));
}

TEST(TableOrder, SortedByKeyIsAFunctionOfTheSetEvenWithEqualKeys) {
  auto records = varied_records();
  Record twin = records[5];
  twin.expanded += 1;  // same key, other content
  records.push_back(twin);
  const auto sorted = sorted_by_key(records);
  ASSERT_EQ(sorted.size(), records.size());
  EXPECT_TRUE(std::is_sorted(sorted.begin(), sorted.end(), [](const Record& a, const Record& b) { return a.key() < b.key(); }));
  std::reverse(records.begin(), records.end());
  const auto again = sorted_by_key(records);
  for (std::size_t i = 0; i < sorted.size(); ++i) EXPECT_EQ(to_json(sorted[i]), to_json(again[i])) << i;
}

TEST(TableOrder, SeedFromManifest) {
  EXPECT_EQ(table_seed_from_manifest({{"experiment", {{"seed", 42}}}}), 42u);
  EXPECT_EQ(table_seed_from_manifest({{"experiment", {{"name", "x"}}}}), kDefaultTableSeed);
  EXPECT_EQ(table_seed_from_manifest(nlohmann::json::object()), kDefaultTableSeed);
  EXPECT_THROW(table_seed_from_manifest({{"experiment", {{"seed", "7"}}}}), core::InputError);
  EXPECT_THROW(table_seed_from_manifest({{"experiment", {{"seed", -3}}}}), core::InputError);
}

}  // namespace
}  // namespace urabench::analysis
