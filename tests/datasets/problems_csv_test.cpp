// The problem CSV: round trip and every validation error, each naming file, line and field.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

#include "shared_data.hpp"
#include "urabench/core/error.hpp"
#include "urabench/datasets/problems.hpp"

namespace {

namespace ds = urabench::datasets;
using ::testing::HasSubstr;

const std::string kHeader =
    "dataset,split,image,problem,start_x,start_y,goal_x,goal_y,grid_width,grid_height,snap_distance\n";

class ProblemsCsv : public ::testing::Test {
 protected:
  std::filesystem::path write(const std::string& text) {
    const auto p = dir_.path() / "p.csv";
    std::ofstream(p) << text;
    return p;
  }
  std::string error_for(const std::string& text) {
    const auto p = write(text);
    try {
      ds::read_problems_csv(p);
    } catch (const urabench::core::InputError& e) {
      return e.what();
    }
    return "(no error)";
  }
  std::string at(int line) const { return (dir_.path() / "p.csv").string() + ":" + std::to_string(line) + ":"; }
  urabench::testing::TempDir dir_{"problems_csv"};
};

TEST_F(ProblemsCsv, RoundTripKeepsEveryField) {
  std::vector<ds::Problem> in;
  in.push_back({"mrd", "test", "10378780_15", 0, {1, 2}, {599, 598}, 600, 600, 2.23606797749979});
  in.push_back({"mrd", "test", "10378780_15", 1, {0, 0}, {5, 7}, 600, 600, 0.0});
  in.push_back({"deepglobe", "train", "104", 0, {10, 20}, {30, 40}, 300, 200, 1.0 / 3.0});
  const auto p = dir_.path() / "sub" / "out.csv";
  ds::write_problems_csv(p, in);
  const auto out = ds::read_problems_csv(p);
  ASSERT_EQ(out.size(), in.size());
  for (std::size_t i = 0; i < in.size(); ++i) {
    EXPECT_EQ(out[i].dataset, in[i].dataset);
    EXPECT_EQ(out[i].split, in[i].split);
    EXPECT_EQ(out[i].image, in[i].image);
    EXPECT_EQ(out[i].id, in[i].id);
    EXPECT_EQ(out[i].start, in[i].start);
    EXPECT_EQ(out[i].goal, in[i].goal);
    EXPECT_EQ(out[i].grid_width, in[i].grid_width);
    EXPECT_EQ(out[i].grid_height, in[i].grid_height);
    EXPECT_EQ(out[i].snap_distance, in[i].snap_distance);  // shortest round-trip formatting
  }
  EXPECT_EQ(ds::problems_csv_text(in).substr(0, kHeader.size()), kHeader);
}

TEST_F(ProblemsCsv, ColumnsMayComeInAnyOrderAndBlankLinesAreSkipped) {
  const auto p = write("image,dataset,split,problem,goal_x,goal_y,start_x,start_y,grid_width,grid_height,snap_distance\n"
                       "a,mrd,test,3,5,6,1,2,10,10,0.5\n\n");
  const auto out = ds::read_problems_csv(p);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].image, "a");
  EXPECT_EQ(out[0].start, (urabench::core::Cell{1, 2}));
  EXPECT_EQ(out[0].goal, (urabench::core::Cell{5, 6}));
}

TEST_F(ProblemsCsv, MissingUnknownAndRepeatedColumns) {
  EXPECT_THAT(error_for("dataset,split,image,problem,start_x,start_y,goal_x,goal_y,grid_width,grid_height\n"),
              HasSubstr(at(1) + " missing column 'snap_distance'"));
  EXPECT_THAT(error_for("dataset,split,image,problem,start_x,start_y,goal_x,goal_y,grid_width,grid_height,snap_distance,x\n"),
              HasSubstr(at(1) + " unknown column 'x'"));
  EXPECT_THAT(error_for("dataset,dataset,split,image,problem,start_x,start_y,goal_x,goal_y,grid_width,grid_height,snap_distance\n"),
              HasSubstr("column 'dataset' appears twice"));
  EXPECT_THAT(error_for(""), HasSubstr("empty file"));
  EXPECT_THAT(error_for(kHeader + "mrd,test,a,0,1,2,3,4,10,10\n"), HasSubstr(at(2) + " expected 11 fields, found 10"));
}

TEST_F(ProblemsCsv, NonNumbersNameTheField) {
  EXPECT_THAT(error_for(kHeader + "mrd,test,a,0,1,2,3,4,10,10,0\nmrd,test,a,1,x,2,3,4,10,10,0\n"),
              HasSubstr(at(3) + " field 'start_x': expected an integer, got 'x'"));
  EXPECT_THAT(error_for(kHeader + "mrd,test,a,0,1,2,3,4.5,10,10,0\n"), HasSubstr("field 'goal_y': expected an integer"));
  EXPECT_THAT(error_for(kHeader + "mrd,test,a,0,1,2,3,4,10,10,abc\n"),
              HasSubstr(at(2) + " field 'snap_distance': expected a number, got 'abc'"));
  EXPECT_THAT(error_for(kHeader + "mrd,test,a,z,1,2,3,4,10,10,0\n"), HasSubstr("field 'problem'"));
  EXPECT_THAT(error_for(kHeader + ",test,a,0,1,2,3,4,10,10,0\n"), HasSubstr(at(2) + " field 'dataset': empty"));
  EXPECT_THAT(error_for(kHeader + "mrd,test,a,0,1,2,3,4,0,10,0\n"), HasSubstr("field 'grid_width': must be positive"));
  EXPECT_THAT(error_for(kHeader + "mrd,test,a,0,1,2,3,4,10,10,-1\n"), HasSubstr("field 'snap_distance': must be >= 0"));
}

TEST_F(ProblemsCsv, PointsOutsideTheGrid) {
  EXPECT_THAT(error_for(kHeader + "mrd,test,a,0,10,2,3,4,10,10,0\n"),
              HasSubstr(at(2) + " field 'start_x': 10 is outside the grid (width 10)"));
  EXPECT_THAT(error_for(kHeader + "mrd,test,a,0,1,2,3,-1,10,10,0\n"),
              HasSubstr(at(2) + " field 'goal_y': -1 is outside the grid (height 10)"));
  EXPECT_THAT(error_for(kHeader + "mrd,test,a,0,1,2,3,8,10,8,0\n"), HasSubstr("field 'goal_y': 8 is outside"));
}

TEST_F(ProblemsCsv, DuplicateKeys) {
  EXPECT_THAT(error_for(kHeader + "mrd,test,a,0,1,2,3,4,10,10,0\nmrd,test,b,0,1,2,3,4,10,10,0\n"
                                  "mrd,test,a,0,5,5,6,6,10,10,0\n"),
              HasSubstr(at(4) + " field 'problem': duplicate problem 0 of mrd/test/a (first on line 2)"));
}

TEST_F(ProblemsCsv, MissingFileAndUnwritableNames) {
  EXPECT_THROW(ds::read_problems_csv(dir_.path() / "none.csv"), urabench::core::InputError);
  std::vector<ds::Problem> bad{{"mrd", "test", "a,b", 0, {0, 0}, {1, 1}, 10, 10, 0.0}};
  EXPECT_THROW(ds::write_problems_csv(dir_.path() / "bad.csv", bad), urabench::core::InputError);
}

}  // namespace
