#include "urabench/analysis/tables.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "urabench/core/error.hpp"

namespace urabench::analysis {
namespace {

Record make(const std::string& planner, int problem, bool reached, double length, double accuracy) {
  Record r;
  r.dataset = "mrd";
  r.split = "test";
  r.image = "img";
  r.problem = problem;
  r.planner = planner;
  r.reached_goal = reached;
  if (reached) {
    r.normalized_length = length;
    r.path_accuracy = accuracy;
  }
  r.expanded = 10;
  return r;
}

const SummaryRow& row(const std::vector<SummaryRow>& rows, const std::string& planner) {
  for (const auto& r : rows) {
    if (r.planner == planner) return r;
  }
  throw std::runtime_error("no row " + planner);
}

// Two problems, two planners; astar fails on problem 1 where urastar's length is 1.5.
std::vector<Record> two_planners() {
  return {make("astar", 0, true, 1.2, 50.0), make("astar", 1, false, 0, 0),
          make("urastar", 0, true, 1.1, 80.0), make("urastar", 1, true, 1.5, 90.0)};
}

TEST(Tables, TwiceMaxPenaltyUsesTheWorstSuccessOnTheSameProblem) {
  const auto rows = summarize(two_planners(), FailurePenalty::twice_max);
  const auto& a = row(rows, "astar");
  EXPECT_EQ(a.problems, 2u);
  EXPECT_EQ(a.successes, 1u);
  EXPECT_DOUBLE_EQ(a.success_rate, 50.0);
  EXPECT_DOUBLE_EQ(a.normalized_length.mean, (1.2 + 2 * 1.5) / 2);
  EXPECT_DOUBLE_EQ(a.path_accuracy.mean, (50.0 + 0.0) / 2);  // failures count 0 %
  EXPECT_DOUBLE_EQ(row(rows, "urastar").normalized_length.mean, (1.1 + 1.5) / 2);
}

TEST(Tables, MaxAndExcludePenalties) {
  EXPECT_DOUBLE_EQ(row(summarize(two_planners(), FailurePenalty::max), "astar").normalized_length.mean, (1.2 + 1.5) / 2);
  const auto rows = summarize(two_planners(), FailurePenalty::exclude);
  const auto& ex = row(rows, "astar");
  EXPECT_DOUBLE_EQ(ex.normalized_length.mean, 1.2);
  EXPECT_DOUBLE_EQ(ex.path_accuracy.mean, 50.0);
  EXPECT_EQ(ex.normalized_length.n, 1u);
}

TEST(Tables, ErrorRecordsAreCountedNotAveraged) {
  auto records = two_planners();
  Record err = make("astar", 2, false, 0, 0);
  err.error = "corrupt image";
  records.push_back(err);
  const auto rows = summarize(records, FailurePenalty::twice_max);
  const auto& a = row(rows, "astar");
  EXPECT_EQ(a.errors, 1u);
  EXPECT_EQ(a.problems, 2u);
}

TEST(Tables, BootstrapIntervalBracketsTheMeanAndIsDeterministic) {
  std::vector<double> v;
  for (int i = 0; i < 50; ++i) v.push_back(i % 7);
  const Estimate e = estimate_mean(v, 42);
  EXPECT_LE(e.low, e.mean);
  EXPECT_GE(e.high, e.mean);
  EXPECT_LT(e.low, e.high);
  const Estimate again = estimate_mean(v, 42);
  EXPECT_DOUBLE_EQ(e.low, again.low);
  EXPECT_DOUBLE_EQ(e.high, again.high);
  // A constant sample has a zero-width interval.
  const Estimate c = estimate_mean({2.0, 2.0, 2.0}, 1);
  EXPECT_DOUBLE_EQ(c.low, 2.0);
  EXPECT_DOUBLE_EQ(c.high, 2.0);
}

TEST(Tables, MarkdownShowsPaperValuesBesideOurs) {
  const auto md = table_markdown(summarize(two_planners(), FailurePenalty::twice_max), "static", FailurePenalty::twice_max);
  EXPECT_NE(md.find("1.93 / 11.89 / 44.90 / 1190"), std::string::npos) << md;  // paper's MRD A*
  EXPECT_NE(md.find("1.25 / 44.70 / 100.00 / 4192"), std::string::npos) << md;  // paper's MRD URA*
  EXPECT_THROW(parse_failure_penalty("median"), core::InputError);
}

TEST(Tables, RecordsRoundTripThroughJsonAndTruncatedTailIsDropped) {
  const auto dir = std::filesystem::temp_directory_path() / ("urabench_tables_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto file = dir / "records.jsonl";
  {
    std::ofstream out(file);
    for (const auto& r : two_planners()) out << to_json(r).dump() << "\n";
    out << "{\"dataset\": \"mrd\", \"spl";  // a crash mid-write
  }
  bool truncated = false;
  const auto back = read_records_jsonl(file.string(), &truncated);
  EXPECT_TRUE(truncated);
  ASSERT_EQ(back.size(), 4u);
  EXPECT_EQ(back[1].key(), "mrd/test/img/1/astar");
  EXPECT_FALSE(back[1].reached_goal);
  EXPECT_DOUBLE_EQ(*back[3].normalized_length, 1.5);
  {
    std::ofstream out(file);
    out << "garbage\n" << to_json(back[0]).dump() << "\n";
  }
  EXPECT_THROW(read_records_jsonl(file.string()), core::InputError);
  std::filesystem::remove_all(dir);
}

TEST(Tables, CsvHasOneColumnPerHeaderField) {
  Record r = make("a,b", 0, true, 1.0, 100.0);  // a comma in a label is quoted
  r.failure = "said \"no\"";
  const std::string header = csv_header();
  const std::string row_text = to_csv_row(r);
  auto count_fields = [](const std::string& s) {
    int fields = 1;
    bool quoted = false;
    for (char c : s) {
      if (c == '"') quoted = !quoted;
      if (c == ',' && !quoted) ++fields;
    }
    return fields;
  };
  EXPECT_EQ(count_fields(header), count_fields(row_text));
}

}  // namespace
}  // namespace urabench::analysis
