// Bad start/goal problem CSVs (docs/reliability.md, "Problem CSVs"): each row is a file that
// read_problems_csv must refuse with file:line, the field, and what was expected.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "reliability/scratch.hpp"
#include "urabench/datasets/problems.hpp"

namespace urabench::reliability {
namespace {

using ::testing::HasSubstr;

const std::string kHeader = "dataset,split,image,problem,start_x,start_y,goal_x,goal_y,grid_width,grid_height,snap_distance\n";
const std::string kRow = "synthetic,test,scene_000,0,1,2,30,40,64,64,0\n";

struct BadCsv {
  std::string name;
  std::string text;
  std::vector<std::string> expected;  // substrings of the message after the file name
};

std::ostream& operator<<(std::ostream& os, const BadCsv& c) { return os << c.name; }

const std::vector<BadCsv> kBadCsvs = {
    {"empty_file", "", {":1: empty file (expected a header)"}},
    {"missing_column", "dataset,split,image,problem,start_x,start_y,goal_x,goal_y,grid_width,grid_height\n",
     {":1: missing column 'snap_distance'"}},
    {"unknown_column", "colour," + kHeader, {":1: unknown column 'colour'"}},
    {"column_twice", "image," + kHeader, {":1: column 'image' appears twice"}},
    {"wrong_field_count", kHeader + "synthetic,test,scene_000,0,1,2\n", {":2: expected 11 fields, found 6"}},
    {"not_a_number", kHeader + "synthetic,test,scene_000,0,1,two,30,40,64,64,0\n",
     {":2: field 'start_y': expected an integer, got 'two'"}},
    {"trailing_garbage", kHeader + "synthetic,test,scene_000,0,1,2,30,40,64,64,0.5x\n",
     {":2: field 'snap_distance': expected a number, got '0.5x'"}},
    {"integer_overflow", kHeader + "synthetic,test,scene_000,0,1,2,30,40,99999999999,64,0\n",
     {":2: field 'grid_width': expected an integer, got '99999999999'"}},
    {"nan_number", kHeader + "synthetic,test,scene_000,0,1,2,30,40,64,64,nan\n",
     {":2: field 'snap_distance': expected a number, got 'nan'"}},
    {"empty_field", kHeader + "synthetic,,scene_000,0,1,2,30,40,64,64,0\n", {":2: field 'split': empty"}},
    {"out_of_grid_x", kHeader + "synthetic,test,scene_000,0,64,2,30,40,64,64,0\n",
     {":2: field 'start_x': 64 is outside the grid (width 64)"}},
    {"out_of_grid_negative", kHeader + kRow + "synthetic,test,scene_000,1,1,2,30,-1,64,64,0\n",
     {":3: field 'goal_y': -1 is outside the grid (height 64)"}},
    {"zero_grid", kHeader + "synthetic,test,scene_000,0,0,0,0,0,0,64,0\n", {":2: field 'grid_width': must be positive"}},
    {"negative_problem", kHeader + "synthetic,test,scene_000,-3,1,2,30,40,64,64,0\n", {":2: field 'problem': must be >= 0"}},
    {"negative_snap", kHeader + "synthetic,test,scene_000,0,1,2,30,40,64,64,-1\n",
     {":2: field 'snap_distance': must be >= 0"}},
    {"duplicate_problem", kHeader + kRow + "\n" + kRow,
     {":4: field 'problem': duplicate problem 0 of synthetic/test/scene_000 (first on line 2)"}},
};

class BadProblemCsv : public Scratch, public ::testing::WithParamInterface<BadCsv> {};

TEST_P(BadProblemCsv, NamesFileLineAndField) {
  const auto p = write("problems.csv", GetParam().text);
  const std::string message = input_error([&] { datasets::read_problems_csv(p); });
  EXPECT_THAT(message, HasSubstr(p.string()));
  for (const auto& e : GetParam().expected) EXPECT_THAT(message, HasSubstr(e));
}

INSTANTIATE_TEST_SUITE_P(Rows, BadProblemCsv, ::testing::ValuesIn(kBadCsvs),
                         [](const auto& info) { return info.param.name; });

class ProblemCsv : public Scratch {};

TEST_F(ProblemCsv, MissingFileIsNamed) {
  const auto p = dir_ / "absent.csv";
  EXPECT_THAT(input_error([&] { datasets::read_problems_csv(p); }), HasSubstr(p.string() + ": no such file"));
}

TEST_F(ProblemCsv, CrlfAndReorderedColumnsAreAccepted) {
  const auto p = write("ok.csv", "problem,image,split,dataset,goal_y,goal_x,start_y,start_x,grid_height,grid_width,"
                                 "snap_distance\r\n7,a,test,mrd,3,4,1,2,8,9,0.5\r\n");
  const auto problems = datasets::read_problems_csv(p);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0].id, 7);
  EXPECT_EQ(problems[0].start, (core::Cell{2, 1}));
  EXPECT_EQ(problems[0].goal, (core::Cell{4, 3}));
  EXPECT_EQ(problems[0].grid_width, 9);
  EXPECT_EQ(problems[0].grid_height, 8);
}

}  // namespace
}  // namespace urabench::reliability
