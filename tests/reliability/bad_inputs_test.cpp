// No "internal error" for bad input (docs/reliability.md, "Paths, seeds, shards" and "compare"):
// symbolic-link loops, directories and unreadable files are named as such; `compare` refuses a bad
// regex, non-finite or non-numeric times and a filter that selects nothing; shard strings and
// seeds are parsed whole.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "reliability/scratch.hpp"
#include "support/run_cli.hpp"
#include "urabench/datasets/problems.hpp"
#include "urabench/harness/experiment.hpp"

namespace urabench::reliability {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::Not;

const std::string kProblems = std::string(URABENCH_SOURCE_DIR) + "/datasets/problems/synthetic-test.csv";
const std::string kExperiment = "[[datasets]]\nname = \"synthetic\"\nproblems = \"" + kProblems +
                                "\"\nmax_images = 1\nmax_problems_per_image = 1\n[[planners]]\nname = \"astar\"\n";

// A Google Benchmark JSON report with a reference and one benchmark.
std::string bench_json(const std::string& a_time = "2000.0", double expanded = 10) {
  return R"({"context": {}, "benchmarks": [
    {"name": "BM_Reference", "run_name": "BM_Reference", "run_type": "iteration", "cpu_time": 1000.0, "time_unit": "ns"},
    {"name": "BM_A", "run_name": "BM_A", "run_type": "iteration", "cpu_time": )" +
         a_time + R"(, "time_unit": "ns", "expanded": )" + std::to_string(expanded) + "}]}";
}

class BadCompare : public Scratch {
 protected:
  testing::CommandRun compare(const std::string& baseline, const std::string& current, const std::string& extra = "") {
    return testing::run_urabench("compare " + baseline + " " + current + " " + extra);
  }
};

TEST_F(BadCompare, ABadRegexIsAnInputError) {
  const auto b = write("b.json", bench_json()).string();
  const auto r = compare(b, b, "--filter '('");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_THAT(r.out, AllOf(HasSubstr("--filter '(': not a valid regular expression"), Not(HasSubstr("internal error"))));
}

TEST_F(BadCompare, AFilterThatMatchesNothingFails) {
  const auto b = write("b.json", bench_json()).string();
  const auto r = compare(b, b, "--filter BM_Typo");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_THAT(r.out, HasSubstr("--filter 'BM_Typo' matches no benchmark of " + b));
  EXPECT_EQ(compare(b, b, "--filter BM_A").status, 0);  // sibling: a filter that selects one passes
  const auto only_reference = write("r.json", R"({"benchmarks": [{"name": "BM_Reference", "cpu_time": 1.0, "time_unit": "ns"}]})");
  const auto none = compare(only_reference.string(), only_reference.string());
  EXPECT_EQ(none.status, 2) << none.out;
  EXPECT_THAT(none.out, HasSubstr("no benchmark besides the reference"));
}

TEST_F(BadCompare, NanOrStringTimesAreNamedWithTheFile) {
  const auto b = write("b.json", bench_json()).string();
  for (const std::string& t : {std::string("NaN"), std::string("-inf"), std::string("\"fast\""), std::string("-5")}) {
    const auto c = write("c.json", bench_json(t)).string();
    const auto r = compare(b, c);
    EXPECT_EQ(r.status, 2) << t << "\n" << r.out;
    EXPECT_THAT(r.out, AllOf(HasSubstr(c + ": benchmark BM_A: cpu_time must be a finite number >= 0"),
                             Not(HasSubstr("internal error"))))
        << t;
  }
  const auto unit = write("u.json", R"({"benchmarks": [{"name": "BM_Reference", "cpu_time": 1.0, "time_unit": 3}]})");
  EXPECT_THAT(compare(unit.string(), b).out, HasSubstr("'time_unit' is not a string"));
  // Siblings: equal files pass; a changed counter fails with 1 (a regression, not bad input).
  EXPECT_EQ(compare(b, b).status, 0);
  EXPECT_EQ(compare(b, write("d.json", bench_json("2000.0", 11)).string()).status, 1);
}

TEST_F(BadCompare, DirectoriesEmptyFilesAndLoopsAreNotCalledEmpty) {
  const auto b = write("b.json", bench_json()).string();
  fs::create_directories(dir_ / "folder");
  EXPECT_THAT(compare((dir_ / "folder").string(), b).out, HasSubstr("folder: is a directory, not a file"));
  EXPECT_THAT(compare(write("e.json", "").string(), b).out, HasSubstr("e.json: empty file"));
  fs::create_symlink(dir_ / "l2", dir_ / "l1");
  fs::create_symlink(dir_ / "l1", dir_ / "l2");
  const auto loop = compare((dir_ / "l1").string(), b);
  EXPECT_EQ(loop.status, 2) << loop.out;
  EXPECT_THAT(loop.out, HasSubstr("l1: symbolic link loop"));
}

class BadPaths : public Scratch {};

TEST_F(BadPaths, ASymlinkLoopOrADirectoryAsTheConfigIsNamed) {
  fs::create_symlink(dir_ / "b.toml", dir_ / "a.toml");
  fs::create_symlink(dir_ / "a.toml", dir_ / "b.toml");
  const auto loop = testing::run_urabench("run --quiet --config " + (dir_ / "a.toml").string() + " --out " + (dir_ / "o").string());
  EXPECT_EQ(loop.status, 2) << loop.out;
  EXPECT_THAT(loop.out, AllOf(HasSubstr("a.toml: symbolic link loop"), Not(HasSubstr("internal error"))));
  fs::create_directories(dir_ / "d.toml");
  const auto dir = testing::run_urabench("run --quiet --config " + (dir_ / "d.toml").string() + " --out " + (dir_ / "o").string());
  EXPECT_EQ(dir.status, 2) << dir.out;
  EXPECT_THAT(dir.out, HasSubstr("d.toml: is a directory, not a file (the experiment file)"));
}

TEST_F(BadPaths, AProblemsCsvThatIsADirectoryOrALoopIsNotCalledEmpty) {
  fs::create_directories(dir_ / "p.csv");
  EXPECT_THAT(input_error([&] { datasets::read_problems_csv(dir_ / "p.csv"); }),
              AllOf(HasSubstr("is a directory, not a file"), Not(HasSubstr("empty"))));
  fs::create_symlink(dir_ / "y.csv", dir_ / "x.csv");
  fs::create_symlink(dir_ / "x.csv", dir_ / "y.csv");
  const auto config = write("e.toml", "[[datasets]]\nname = \"synthetic\"\nproblems = \"" + (dir_ / "x.csv").string() +
                                          "\"\n[[planners]]\nname = \"astar\"\n");
  const auto r = testing::run_urabench("run --quiet --config " + config.string() + " --out " + (dir_ / "o").string());
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_THAT(r.out, AllOf(HasSubstr("x.csv: symbolic link loop"), Not(HasSubstr("internal error"))));
  if (::geteuid() != 0) {  // root reads every file
    const auto locked = write("locked.csv", "dataset\n");
    fs::permissions(locked, fs::perms::none);
    EXPECT_THAT(input_error([&] { datasets::read_problems_csv(locked); }), AllOf(HasSubstr("cannot open"), Not(HasSubstr("empty"))));
  }
}

TEST_F(BadPaths, ADataRootLoopIsBadInputNotAnInternalError) {
  fs::create_symlink(dir_ / "r2", dir_ / "r1");
  fs::create_symlink(dir_ / "r1", dir_ / "r2");
  const auto config = write("e.toml", kExperiment);
  const auto r = testing::run_urabench("run --quiet --config " + config.string() + " --out " + (dir_ / "o").string() +
                                       " --data " + (dir_ / "r1").string());
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_THAT(r.out, AllOf(HasSubstr("r1"), Not(HasSubstr("internal error"))));
}

class BadShardsAndSeeds : public Scratch {};

TEST_F(BadShardsAndSeeds, ShardStringsAreParsedWhole) {
  const auto config = write("e.toml", kExperiment);
  for (const std::string shard : {"0/1x", "0x/1", "/1", "0/", "0/1/2", "+0/1", "0/-1", "1/1", "0/99999999999"}) {
    const auto r = testing::run_urabench("run --quiet --config " + config.string() + " --out " + (dir_ / "o").string() +
                                         " --shard '" + shard + "'");
    EXPECT_EQ(r.status, 2) << shard << "\n" << r.out;
    EXPECT_THAT(r.out, HasSubstr("--shard '" + shard + "': expected i/N with 0 <= i < N")) << shard;
    EXPECT_FALSE(fs::exists(dir_ / "o" / "records.jsonl")) << shard;
  }
}

TEST_F(BadShardsAndSeeds, SeedsOutsideZeroToTwoToTheSixtyFourAreRefused) {
  const auto run = [&](const std::string& file, const std::string& text) {
    return testing::run_urabench("run --quiet --config " + write(file, text).string() + " --out " + (dir_ / "o").string());
  };
  const auto negative = run("n.toml", "seed = -1\n" + kExperiment);
  EXPECT_EQ(negative.status, 2) << negative.out;
  EXPECT_THAT(negative.out, HasSubstr("n.toml: 'seed' must be in 0..18446744073709551615, got -1"));
  const auto fraction = run("f.toml", "seed = 1.5\n" + kExperiment);
  EXPECT_EQ(fraction.status, 2) << fraction.out;
  EXPECT_THAT(fraction.out, HasSubstr("key 'seed' has the wrong type (1.5)"));
  // JSON can write 2^64 - 1 (accepted: the whole range) and 2^64 (refused; it parses as a float).
  nlohmann::json e = {{"datasets", {{{"name", "synthetic"}, {"problems", kProblems}}}}, {"planners", {{{"name", "astar"}}}}};
  const std::string text = e.dump();
  const std::string max = "{\"seed\": 18446744073709551615, " + text.substr(1);
  EXPECT_EQ(harness::load_experiment(write("max.json", max)).seed, std::numeric_limits<std::uint64_t>::max());
  const auto over = run("over.json", "{\"seed\": 18446744073709551616, " + text.substr(1));
  EXPECT_EQ(over.status, 2) << over.out;
  EXPECT_THAT(over.out, HasSubstr("key 'seed' has the wrong type"));
  // `plan --seed`: CLI11 refuses a negative or too large value for an unsigned 64-bit option.
  for (const std::string seed : {"-1", "18446744073709551616", "1x"}) {
    const auto r = testing::run_urabench("plan --prob none.png --start 0,0 --goal 1,1 --seed " + seed);
    EXPECT_NE(r.status, 0) << seed;
    EXPECT_NE(r.status, 3) << seed << "\n" << r.out;
    EXPECT_THAT(r.out, AllOf(HasSubstr("--seed"), Not(HasSubstr("internal error")))) << seed;
  }
}

}  // namespace
}  // namespace urabench::reliability
