// Bad experiment files and `urabench run` options (docs/reliability.md, "Configs"): each row runs
// the real executable, which must exit with status 2 and print the file, the key and what was
// expected, before any record is written.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "reliability/scratch.hpp"
#include "support/run_cli.hpp"

namespace urabench::reliability {
namespace {

using ::testing::HasSubstr;

const std::string kProblems = std::string(URABENCH_SOURCE_DIR) + "/datasets/problems/synthetic-test.csv";
const std::string kDataset = "[[datasets]]\nname = \"synthetic\"\nproblems = \"" + kProblems + "\"\nmax_images = 1\n";
const std::string kPlanner = "[[planners]]\nname = \"astar\"\n";

struct BadConfig {
  std::string name;
  std::string file;  // name of the experiment file (its extension picks TOML or JSON)
  std::string text;
  std::string options;  // extra `urabench run` options
  std::vector<std::string> expected;
};

std::ostream& operator<<(std::ostream& os, const BadConfig& c) { return os << c.name; }

const std::vector<BadConfig> kBadConfigs = {
    {"unknown_key", "e.toml", "colour = 1\n" + kDataset + kPlanner, "", {"e.toml: unknown key 'colour' (known: "}},
    {"unknown_nested_key", "e.toml", kDataset + "max_image = 2\n" + kPlanner, "",
     {"e.toml: datasets[0]: unknown key 'max_image'"}},
    {"wrong_type", "e.toml", "grid = \"600\"\n" + kDataset + kPlanner, "", {"e.toml: key 'grid' has the wrong type (\"600\")"}},
    {"integer_out_of_range", "e.toml", "grid = 4294967896\n" + kDataset + kPlanner, "",
     {"e.toml: key 'grid' = 4294967896 is out of range"}},
    {"grid_out_of_bounds", "e.toml", "grid = 4\n" + kDataset + kPlanner, "", {"'grid' = 4 must be in 8..20000"}},
    {"nan_value", "e.toml", "seed = nan\n" + kDataset + kPlanner, "", {"e.toml: key 'seed' has the wrong type (\"NaN\")"}},
    {"toml_syntax", "e.toml", "name = \n", "", {"e.toml:1:"}},
    {"json_syntax", "e.json", "{\"name\": ", "", {"e.json: not valid JSON"}},
    {"no_datasets", "e.toml", kPlanner, "", {"needs at least one [[datasets]] table"}},
    {"no_planners", "e.toml", kDataset, "", {"needs [[planners]] or [[replanners]]"}},
    {"unknown_planner", "e.toml", kDataset + "[[planners]]\nname = \"astra\"\n", "", {"unknown planner 'astra'"}},
    {"unknown_planner_param", "e.toml", kDataset + kPlanner + "params = { wieght = 2 }\n", "", {"wieght"}},
    {"wrong_param_type", "e.toml", kDataset + kPlanner + "params = { weight = \"heavy\" }\n", "", {"weight"}},
    {"duplicate_label", "e.toml", kDataset + kPlanner + kPlanner, "", {"duplicate planner label 'astar'"}},
    {"unknown_source", "e.toml", "[source]\ntype = \"oracle\"\n" + kDataset + kPlanner, "",
     {"unknown probability source type 'oracle'"}},
    {"missing_problems_file", "e.toml",
     "[[datasets]]\nname = \"synthetic\"\nproblems = \"no/such/problems.csv\"\n" + kPlanner, "", {"no such file"}},
    {"bad_problems_file", "e.toml", "", "", {"problems.csv:2: field 'start_x': expected an integer, got 'x'"}},
    {"required_dataset_absent", "e.toml",
     "[[datasets]]\nname = \"mrd\"\nrequired = true\nproblems = \"" + kProblems + "\"\n" + kPlanner,
     "--data " + std::string(URABENCH_SOURCE_DIR) + "/docs", {"dataset 'mrd' not found under"}},
    {"negative_threads", "e.toml", kDataset + kPlanner, "--threads -3", {"--threads -3: expected 0 (all cores) or more"}},
    {"non_numeric_threads", "e.toml", kDataset + kPlanner, "--threads many", {"Could not convert: --threads = many"}},
    {"bad_shard", "e.toml", kDataset + kPlanner, "--shard 2/2", {"--shard '2/2': expected i/N with 0 <= i < N"}},
    {"negative_time_budget", "e.toml", kDataset + kPlanner, "--time-budget -1", {"--time-budget -1: expected seconds"}},
};

class BadConfigs : public Scratch, public ::testing::WithParamInterface<BadConfig> {};

TEST_P(BadConfigs, ExitTwoWithFileAndKey) {
  const BadConfig& c = GetParam();
  std::string text = c.text;
  if (c.name == "bad_problems_file") {
    const auto csv = write("problems.csv", "dataset,split,image,problem,start_x,start_y,goal_x,goal_y,grid_width,"
                                           "grid_height,snap_distance\nsynthetic,test,s,0,x,1,2,2,8,8,0\n");
    text = "[[datasets]]\nname = \"synthetic\"\nproblems = \"" + csv.string() + "\"\n" + kPlanner;
  }
  const auto file = write(c.file, text);
  const auto out = dir_ / "out";
  const auto r = testing::run_urabench("run --quiet --config " + file.string() + " --out " + out.string() + " " + c.options);
  const int expected_status = c.name == "non_numeric_threads" ? 104 : 2;  // CLI11's ConversionError
  EXPECT_EQ(r.status, expected_status) << r.out;
  for (const auto& e : c.expected) EXPECT_THAT(r.out, HasSubstr(e));
  EXPECT_FALSE(fs::exists(out / "records.jsonl")) << "a bad config must fail before any record is written";
}

INSTANTIATE_TEST_SUITE_P(Rows, BadConfigs, ::testing::ValuesIn(kBadConfigs),
                         [](const auto& info) { return info.param.name; });

class BadModelSource : public Scratch {};

TEST_F(BadModelSource, ModelSourceWithoutAModelIsAnInputError) {
  // Without LibTorch: "this build has no segmentation module"; with it: the model file is checked.
  const auto file = write("m.toml", "[source]\ntype = \"model\"\nmodels = [\"" + (dir_ / "none.pt").string() + "\"]\n" +
                                        kDataset + kPlanner);
  const auto r = testing::run_urabench("run --quiet --config " + file.string() + " --out " + (dir_ / "o").string());
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_THAT(r.out, HasSubstr("model"));
  // With LibTorch the message names the missing file; either way nothing is written.
  if (r.out.find("no segmentation module") == std::string::npos) {
    EXPECT_THAT(r.out, HasSubstr("none.pt"));
  }
  EXPECT_FALSE(fs::exists(dir_ / "o" / "records.jsonl")) << "a missing model must fail before any record is written";
  EXPECT_FALSE(fs::exists(dir_ / "o" / "manifest.json"));
}

}  // namespace
}  // namespace urabench::reliability
