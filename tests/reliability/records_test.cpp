// `tables` and `figures` validate their records (docs/reliability.md, "Records"): one schema
// (analysis/record_schema.hpp) drives the writer and every reader; a record outside it, a key
// twice or an empty file is refused naming the file and the line.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <limits>
#include <set>

#include "reliability/scratch.hpp"
#include "support/run_cli.hpp"
#include "urabench/analysis/record.hpp"
#include "urabench/analysis/record_schema.hpp"

namespace urabench::reliability {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using nlohmann::json;

analysis::Record sample(int problem = 0) {
  analysis::Record r;
  r.dataset = "synthetic";
  r.split = "test";
  r.image = "synthetic-000";
  r.problem = problem;
  r.planner = "astar";
  r.params_hash = "abc";
  r.source = "simulated";
  r.start_x = 1, r.start_y = 2, r.goal_x = 30, r.goal_y = 40;
  r.grid_width = r.grid_height = 64;
  r.reached_goal = true;
  r.path_length = 52.0;
  r.normalized_length = 1.2;
  r.path_accuracy = 75.0;
  r.cost = 3.5;
  r.expanded = 100;
  r.generated = 200;
  r.seconds = 0.01;
  return r;
}

std::string line(const json& j) { return j.dump() + "\n"; }
std::string line(const analysis::Record& r) { return line(analysis::to_json(r)); }

class Records : public Scratch {
 protected:
  std::string refusal(const std::string& text) {
    const auto p = write("records.jsonl", text);
    return input_error([&] { analysis::read_records_for_tables(p.string()); });
  }
};

TEST_F(Records, TheWriterWritesExactlyTheKeysItWroteBefore) {
  // The format is data: a change here changes every records.jsonl. (Keys of the writer before the
  // schema table, issue 20.)
  const std::set<std::string> base = {"dataset", "split", "image", "problem", "planner", "kind", "params_hash",
                                      "source", "start", "goal", "grid", "reached_goal", "failure", "error",
                                      "path_length", "normalized_length", "path_accuracy", "cost", "expanded",
                                      "generated", "seconds", "iterations", "tree_size", "steps", "replans", "resets",
                                      "initial_seconds", "replan_seconds", "worst_replan_seconds"};
  std::set<std::string> keys;
  const json written = analysis::to_json(sample());
  for (const auto& [k, v] : written.items()) keys.insert(k);
  EXPECT_EQ(keys, base);
  analysis::Record scen = sample();
  scen.bucket = 3;
  scen.optimal_length = 51.5;
  scen.optimal_tolerance = 1e-6;
  scen.optimality_failure = "cost 52 > 51.5";
  const json j = analysis::to_json(scen);
  for (const char* k : {"bucket", "optimal_length", "optimal_tolerance", "optimality_failure"}) EXPECT_TRUE(j.contains(k)) << k;
  EXPECT_EQ(j["start"], (json{1, 2}));
  EXPECT_TRUE(analysis::to_json(analysis::Record{}).at("path_length").is_null());  // an empty optional is null
  // Reading back gives the same record, hence the same line.
  EXPECT_EQ(analysis::to_json(analysis::record_from_json(j)), j);
}

TEST_F(Records, ADuplicatedKeyIsRefusedNamingBothLines) {
  const std::string m = refusal(line(sample(0)) + line(sample(1)) + line(sample(0)));
  EXPECT_THAT(m, AllOf(HasSubstr("records.jsonl:3: duplicate record for synthetic/test/synthetic-000/0/astar"),
                       HasSubstr("first on line 1")));
  // Resume's reader keeps both (it drops the second copy itself, after a kill between two writes).
  const auto p = write("resume.jsonl", line(sample(0)) + line(sample(0)));
  EXPECT_EQ(analysis::read_records_jsonl(p.string()).size(), 2u);
}

TEST_F(Records, AnEmptyFileADirectoryAndAMissingFileAreNamedAsSuch) {
  EXPECT_THAT(refusal(""), AllOf(HasSubstr("records.jsonl: no records")));
  EXPECT_THAT(refusal("\n\n"), HasSubstr("no records"));
  EXPECT_THAT(refusal("{\"dataset\": \"cut sho"), HasSubstr("no records (only a line cut short)"));
  fs::create_directories(dir_ / "d.jsonl");
  EXPECT_THAT(input_error([&] { analysis::read_records_for_tables((dir_ / "d.jsonl").string()); }),
              HasSubstr("is a directory, not a file"));
  EXPECT_THAT(input_error([&] { analysis::read_records_for_tables((dir_ / "none.jsonl").string()); }),
              HasSubstr("no such file"));
}

TEST_F(Records, ValuesOutsideTheSchemaAreRefusedWithFileAndLine) {
  struct Row {
    const char* key;
    json value;
    const char* expected;
  };
  for (const Row& row : std::vector<Row>{
           {"kind", "dynamc", "field 'kind' = 'dynamc' is not one of static, dynamic"},
           {"normalized_length", 0.5, "field 'normalized_length' must be in [0.999999999, 10000000000000], got 0.5"},
           {"path_accuracy", 100.5, "field 'path_accuracy' must be in [0, 100], got 100.5"},
           {"path_accuracy", -1, "field 'path_accuracy' must be in [0, 100], got -1"},
           {"path_length", 1e308, "field 'path_length' must be in [0, 10000000000000], got 1e+308"},
           {"cost", -2.0, "field 'cost' must be in [0, 1e+30], got -2"},
           {"seconds", "fast", "field 'seconds': expected a number, got \"fast\""},
           {"expanded", -1, "field 'expanded' must be in 0..18446744073709551615, got -1"},
           {"problem", 4294967296ll, "field 'problem' must be in"},
           {"reached_goal", 1, "field 'reached_goal': expected true or false"},
           {"start", json{70, 3}, "field 'start' = (70, 3) is outside the 64x64 grid"},
           {"grid", json{64}, "field 'grid': expected [a, b]"},
       }) {
    json bad = analysis::to_json(sample(1));
    bad[row.key] = row.value;
    EXPECT_THAT(refusal(line(sample(0)) + line(bad) + line(sample(2))),
                AllOf(HasSubstr("records.jsonl:2: "), HasSubstr(row.expected)))
        << row.key << " = " << row.value.dump();
  }
  json missing = analysis::to_json(sample(1));
  missing.erase("planner");
  EXPECT_THAT(refusal(line(missing) + line(sample(2))), HasSubstr("records.jsonl:1: malformed record: no field 'planner'"));
  // Non-finite numbers: JSON has no NaN, and nlohmann refuses 1e999; a Record holding one is refused.
  json no_accuracy = analysis::to_json(sample(1));
  no_accuracy.erase("path_accuracy");
  EXPECT_THAT(refusal("{\"path_accuracy\": 1e999, " + line(no_accuracy).substr(1) + line(sample(2))),
              HasSubstr("records.jsonl:1: not a JSON record"));
  analysis::Record inf = sample();
  inf.path_accuracy = std::numeric_limits<double>::infinity();
  EXPECT_THAT(input_error([&] { analysis::check_record(inf); }), HasSubstr("field 'path_accuracy' must be in [0, 100], got inf"));
  analysis::Record nan = sample();
  nan.seconds = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THAT(input_error([&] { analysis::check_record(nan); }), HasSubstr("field 'seconds' must be in"));
}

TEST_F(Records, TablesAndFiguresRefuseBadRecordsThroughTheCli) {
  const auto run = dir_ / "run";
  fs::create_directories(run);
  std::ofstream(run / "records.jsonl") << line(sample(0)) << line(sample(0));
  const auto tables = testing::run_urabench("tables " + run.string());
  EXPECT_EQ(tables.status, 2) << tables.out;
  EXPECT_THAT(tables.out, AllOf(HasSubstr("records.jsonl:2: duplicate record"), HasSubstr("first on line 1")));
  std::ofstream(run / "manifest.json") << R"({"experiment": {"planners": [{"name": "astar"}]}, "seed": 1})";
  const auto figures = testing::run_urabench("figures " + run.string());
  EXPECT_EQ(figures.status, 2) << figures.out;
  EXPECT_THAT(figures.out, HasSubstr("duplicate record"));
  fs::remove(run / "manifest.json");
  std::ofstream(run / "records.jsonl", std::ios::trunc).flush();
  const auto empty = testing::run_urabench("tables " + run.string());
  EXPECT_EQ(empty.status, 2) << empty.out;
  EXPECT_THAT(empty.out, HasSubstr("records.jsonl: no records"));
  // Sibling: valid records give tables and exit 0.
  std::ofstream(run / "records.jsonl", std::ios::trunc) << line(sample(0)) << line(sample(1));
  const auto ok = testing::run_urabench("tables " + run.string());
  EXPECT_EQ(ok.status, 0) << ok.out;
}

}  // namespace
}  // namespace urabench::reliability
