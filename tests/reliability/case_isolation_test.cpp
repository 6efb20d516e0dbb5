// Per-case isolation: a case that cannot run becomes a record with its message, the other cases
// run, the exit status is 1 and the tables count the errors.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "reliability/scratch.hpp"
#include "support/run_cli.hpp"
#include "urabench/analysis/record.hpp"

namespace urabench::reliability {
namespace {

using ::testing::HasSubstr;

class CaseIsolation : public Scratch {};

TEST_F(CaseIsolation, FailingCasesAreRecordedAndTheRunGoesOn) {
  const auto csv = write("problems.csv",
                         "dataset,split,image,problem,start_x,start_y,goal_x,goal_y,grid_width,grid_height,snap_distance\n"
                         // Two problems from the committed synthetic-test.csv, which run.
                         "synthetic,test,synthetic-000,0,391,315,526,86,600,600,0\n"
                         "synthetic,test,synthetic-000,1,316,178,567,211,600,600,0\n"
                         "synthetic,test,no-such-scene,0,5,5,50,50,600,600,0\n"
                         "synthetic,test,synthetic-001,0,332,509,68,82,600,600,0\n"
                         "synthetic,test,synthetic-001,1,5,5,60,60,64,64,0\n");  // other grid than its image's maps
  const auto config = write("e.toml", "[[datasets]]\nname = \"synthetic\"\nproblems = \"" + csv.string() +
                                          "\"\n[[planners]]\nname = \"astar\"\n[[replanners]]\nname = \"dstarlite\"\n");
  const auto out = dir_ / "out";
  const auto r = testing::run_urabench("run --quiet --config " + config.string() + " --out " + out.string());
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_THAT(r.out, HasSubstr("4 case(s) could not run"));
  const auto records = analysis::read_records_jsonl((out / "records.jsonl").string());
  ASSERT_EQ(records.size(), 10u);
  int errors = 0;
  for (const auto& rec : records) {
    const bool bad = rec.image == "no-such-scene" || (rec.image == "synthetic-001" && rec.problem == 1);
    EXPECT_EQ(!rec.error.empty(), bad) << rec.key() << ": " << rec.error;
    if (rec.image == "no-such-scene") {
      EXPECT_THAT(rec.error, HasSubstr("no-such-scene"));
    }
    if (rec.image == "synthetic-001" && rec.problem == 1) {
      EXPECT_THAT(rec.error, HasSubstr("64x64"));
    }
    errors += bad;
  }
  EXPECT_EQ(errors, 4);
  std::ostringstream table;
  table << std::ifstream(out / "table_static.md").rdbuf();
  EXPECT_THAT(table.str(), HasSubstr("(+2 errors)"));
  std::ostringstream csv_table;
  csv_table << std::ifstream(out / "table_dynamic.csv").rdbuf();
  EXPECT_THAT(csv_table.str(), HasSubstr("errors"));
}

}  // namespace
}  // namespace urabench::reliability
