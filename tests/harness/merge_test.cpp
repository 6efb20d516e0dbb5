// `urabench merge`: shards of experiments/quick.toml merged in any order equal a single-process run
// (records minus times, tables minus their time columns), and every disagreement is refused with the
// directory and what disagrees.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "support/run_cli.hpp"
#include "urabench/analysis/record.hpp"

namespace {

namespace fs = std::filesystem;
using urabench::analysis::Record;
using urabench::testing::run_urabench;

const fs::path kSource = URABENCH_SOURCE_DIR;

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}
void spit(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::trunc) << text; }
nlohmann::json manifest(const fs::path& dir) { return nlohmann::json::parse(slurp(dir / "manifest.json")); }
void set_manifest(const fs::path& dir, const nlohmann::json& m) { spit(dir / "manifest.json", m.dump(2)); }

// Records without their timings, keyed.
std::map<std::string, std::string> untimed(const fs::path& dir) {
  std::map<std::string, std::string> m;
  for (Record r : urabench::analysis::read_records_jsonl((dir / "records.jsonl").string())) {
    r.seconds = r.initial_seconds = r.replan_seconds = r.worst_replan_seconds = 0;
    m[r.key()] = urabench::analysis::to_json(r).dump();
  }
  return m;
}

std::vector<std::string> split(const std::string& line, char sep) {
  std::vector<std::string> cells;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, sep)) cells.push_back(cell);
  return cells;
}

// A table file without its time column: "time ms"/"time s" in Markdown, "seconds" in CSV, the
// last cell of the static LaTeX table ("Time (ms)").
std::string without_times(const fs::path& file) {
  const std::string ext = file.extension().string();
  std::istringstream in(slurp(file));
  std::string line, out;
  int drop = -1;
  const char sep = ext == ".md" ? '|' : ext == ".csv" ? ',' : '&';
  while (std::getline(in, line)) {
    auto cells = split(line, sep);
    if (ext == ".tex") {
      if (line.find("Time (ms)") != std::string::npos || (cells.size() == 7 && file.filename() == "table_static.tex")) {
        cells.pop_back();
      }
    } else {
      for (std::size_t i = 0; drop < 0 && i < cells.size(); ++i) {
        if (cells[i] == " time ms " || cells[i] == " time s " || cells[i] == "seconds") drop = static_cast<int>(i);
      }
      const bool row = ext == ".csv" ? line.rfind("kind,", 0) != 0 : line.rfind("| ", 0) == 0;
      if (drop >= 0 && static_cast<std::size_t>(drop) < cells.size() && (row || line.rfind("|-", 0) == 0 || ext == ".csv")) {
        cells.erase(cells.begin() + drop);
      }
    }
    for (const auto& c : cells) out += c + sep;
    out += "\n";
  }
  return out;
}

const char* kTables[] = {"table_static.md", "table_static.csv", "table_static.tex",
                         "table_dynamic.md", "table_dynamic.csv", "table_dynamic.tex"};

// One single-process run and its three shards, made once and copied by each test that alters them.
class Merge : public ::testing::Test {
 protected:
  static fs::path root() { return fs::temp_directory_path() / ("urabench_merge_" + std::to_string(::getpid())); }
  static void run(const fs::path& out, const std::string& extra) {
    const auto r = run_urabench("run --quiet --threads 2 --config " + (kSource / "experiments/quick.toml").string() +
                                " --out " + out.string() + " " + extra);
    ASSERT_EQ(r.status, 0) << r.out;
  }
  static void SetUpTestSuite() {
    fs::remove_all(root());
    run(root() / "single", "");
    for (int i = 0; i < 3; ++i) run(root() / shard(i), shard_option(i));
  }
  static void TearDownTestSuite() { fs::remove_all(root()); }

  void SetUp() override {
    dir_ = root() / ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    for (int i = 0; i < 3; ++i) fs::copy(root() / shard(i), dir_ / shard(i));
  }
  // Appended, not prepended: GCC 12's -Wrestrict misfires on "literal" + std::string&& (PR105329).
  static std::string shard(int i) { return std::string("s").append(std::to_string(i)); }
  static std::string shard_option(int i) { return std::string("--shard ").append(std::to_string(i)).append("/3"); }
  fs::path part(int i) const { return dir_ / shard(i); }
  urabench::testing::CommandRun merge(const std::string& parts, const std::string& extra = "") const {
    return run_urabench("merge " + parts + " --out " + (dir_ / "merged").string() + " " + extra);
  }
  std::string all_parts() const { return part(2).string() + " " + part(0).string() + " " + part(1).string(); }
  fs::path dir_;
};

TEST_F(Merge, ShardsInAnyOrderEqualASingleProcessRun) {
  const auto r = merge(all_parts());
  ASSERT_EQ(r.status, 0) << r.out;
  const fs::path merged = dir_ / "merged";
  EXPECT_EQ(untimed(merged), untimed(root() / "single"));
  EXPECT_EQ(untimed(merged).size(), 24u);
  for (const char* t : kTables) {
    EXPECT_EQ(without_times(merged / t), without_times(root() / "single" / t)) << t;
    EXPECT_NE(without_times(merged / t), "") << t;
  }
  const auto m = manifest(merged);
  EXPECT_EQ(m["status"], "complete");
  EXPECT_EQ(m["shard"], nlohmann::json::array({0, 1}));
  EXPECT_EQ(m["merge"]["parts"].size(), 3u);
  EXPECT_EQ(m["merge"]["parts"][1]["shard"], nlohmann::json::array({1, 3}));
  EXPECT_TRUE(m["merge"]["missing"].empty());
  // The tables of the merged directory are those `urabench tables` writes from its records.
  const std::string before = slurp(merged / "table_static.md");
  ASSERT_EQ(run_urabench("tables " + merged.string()).status, 0);
  EXPECT_EQ(slurp(merged / "table_static.md"), before);
}

TEST_F(Merge, TablesOfRecordsConcatenatedByHandInAnyOrderEqualTheRunsOwn) {
  // The report: shards' records.jsonl concatenated by hand, then `urabench tables`.
  const fs::path hand = dir_ / "hand";
  fs::create_directories(hand);
  fs::copy(root() / "single" / "manifest.json", hand / "manifest.json");
  spit(hand / "records.jsonl", slurp(part(2) / "records.jsonl") + slurp(part(0) / "records.jsonl") +
                                   slurp(part(1) / "records.jsonl"));
  const auto r = run_urabench("tables " + hand.string());
  ASSERT_EQ(r.status, 0) << r.out;
  for (const char* t : kTables) EXPECT_EQ(without_times(hand / t), without_times(root() / "single" / t)) << t;
}

TEST_F(Merge, AResumedRunGivesTheSameTables) {
  // A run interrupted after half its cases (its first records kept, in reverse order), then resumed.
  const fs::path resumed = dir_ / "resumed";
  fs::create_directories(resumed);
  const auto lines = split(slurp(root() / "single" / "records.jsonl"), '\n');
  std::string half;
  for (std::size_t i = lines.size() / 2; i-- > 0;) half += lines[i] + "\n";
  spit(resumed / "records.jsonl", half);
  fs::copy_file(root() / "single" / "manifest.json", resumed / "manifest.json");  // a run writes it first
  run(resumed, "--resume");
  EXPECT_EQ(untimed(resumed), untimed(root() / "single"));
  for (const char* t : kTables) EXPECT_EQ(without_times(resumed / t), without_times(root() / "single" / t)) << t;
}

TEST_F(Merge, RefusesADifferentSeed) {
  auto m = manifest(part(1));
  m["experiment"]["seed"] = 8;
  set_manifest(part(1), m);
  const auto r = merge(all_parts());
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find(part(1).string() + ": the experiment seed is 8"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(dir_ / "merged"));
}

TEST_F(Merge, RefusesADifferentConfiguration) {
  auto m = manifest(part(0));
  m["experiment"]["grid"] = 300;
  set_manifest(part(0), m);
  const auto r = merge(all_parts());
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find(part(0).string() + ": the experiment configuration (hash) is"), std::string::npos) << r.out;
}

TEST_F(Merge, RefusesADifferentCommit) {
  auto m = manifest(part(0));
  m["git"]["commit"] = "0123abc";
  set_manifest(part(0), m);
  const auto r = merge(all_parts());
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find(part(0).string() + ": the commit is 0123abc"), std::string::npos) << r.out;
}

// The identity is compared component by component (here: the problem files' bytes, which the
// configuration hash cannot see), and the difference is named.
TEST_F(Merge, RefusesADifferentIdentity) {
  auto m = manifest(part(2));
  m["identity"]["components"]["datasets"]["synthetic/test"]["files"] = "0000000000000000";
  set_manifest(part(2), m);
  const auto r = merge(all_parts());
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("the experiment differs from"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("datasets.synthetic/test.files: 0000000000000000"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(dir_ / "merged"));
}

TEST_F(Merge, RefusesToMergeOverARunAndReplacesAMerge) {
  // Over a run of `urabench run`: refused, the run untouched.
  fs::copy(root() / "single", dir_ / "merged");
  const std::string records = slurp(dir_ / "merged" / "records.jsonl");
  auto r = merge(all_parts());
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("holds a run of `urabench run`, not a merge"), std::string::npos) << r.out;
  EXPECT_EQ(slurp(dir_ / "merged" / "records.jsonl"), records);
  // Over an earlier merge: replaced whole, no stale file survives.
  fs::remove_all(dir_ / "merged");
  ASSERT_EQ(merge(all_parts()).status, 0);
  spit(dir_ / "merged" / "paths.jsonl", "{\"key\": \"stale\"}\n");
  spit(dir_ / "merged" / "table_optimality.md", "stale\n");
  r = merge(all_parts());
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_FALSE(fs::exists(dir_ / "merged" / "paths.jsonl"));
  EXPECT_FALSE(fs::exists(dir_ / "merged" / "table_optimality.md"));
  EXPECT_EQ(untimed(dir_ / "merged"), untimed(root() / "single"));
  // The manifest says what ran: the planners with their effective parameters.
  EXPECT_EQ(manifest(dir_ / "merged")["planners"].size(), 4u);
}

TEST_F(Merge, RefusesADifferentShardCount) {
  run(dir_ / "half", "--shard 0/2");
  const auto r = merge(part(0).string() + " " + (dir_ / "half").string());
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find((dir_ / "half").string() + ": the shard count is 2, but " + part(0).string() + " has 3"),
            std::string::npos) << r.out;
}

TEST_F(Merge, RefusesAShardGivenTwice) {
  fs::copy(part(1), dir_ / "again");
  const auto r = merge(all_parts() + " " + (dir_ / "again").string());
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find((dir_ / "again").string() + ": shard 1/3 is given twice, here and in " + part(1).string()),
            std::string::npos) << r.out;
}

TEST_F(Merge, RefusesACaseKeyTwice) {
  const std::string text = slurp(part(2) / "records.jsonl");
  spit(part(2) / "records.jsonl", text + text.substr(0, text.find('\n') + 1));
  const auto r = merge(all_parts());
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find(part(2).string() + ": case "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("appears twice (also in the same records.jsonl)"), std::string::npos) << r.out;
}

TEST_F(Merge, RefusesARecordInTheWrongShard) {
  const std::string text = slurp(part(0) / "records.jsonl");
  const std::string first = text.substr(0, text.find('\n') + 1);
  spit(part(0) / "records.jsonl", text.substr(first.size()));
  spit(part(1) / "records.jsonl", slurp(part(1) / "records.jsonl") + first);
  const auto r = merge(all_parts());
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("belongs to shard 0/3, but this directory is shard 1/3"), std::string::npos) << r.out;
}

TEST_F(Merge, RefusesAPartialMergeAndListsTheMissingCasesWithTheirShard) {
  // Shard 1 not given at all; shard 2 lost its last two records (killed mid-run).
  const std::string text = slurp(part(2) / "records.jsonl");
  std::vector<std::string> lines = split(text, '\n');
  ASSERT_EQ(lines.size(), 8u);
  std::string kept;
  for (std::size_t i = 0; i + 2 < lines.size(); ++i) kept += lines[i] + "\n";
  spit(part(2) / "records.jsonl", kept);
  const std::string lost = nlohmann::json::parse(lines.back())["image"].get<std::string>();
  const auto r = merge(part(0).string() + " " + part(2).string());
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("10 of 24 case(s) are missing: shard 1/3 (no directory given): 8; shard 2/3 (" +
                       part(2).string() + "): 2;"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("/" + lost + "/"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("(shard 2/3)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("--allow-missing"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(dir_ / "merged" / "records.jsonl"));

  const auto partial = merge(part(0).string() + " " + part(2).string(), "--allow-missing");
  ASSERT_EQ(partial.status, 0) << partial.out;
  const fs::path merged = dir_ / "merged";
  EXPECT_EQ(untimed(merged).size(), 14u);
  EXPECT_NE(slurp(merged / "table_static.md").find("PARTIAL: 10 case(s) of the experiment are missing"), std::string::npos);
  const auto m = manifest(merged);
  EXPECT_EQ(m["status"], "partial (10 case(s) missing)");
  ASSERT_EQ(m["merge"]["missing"].size(), 10u);
  int in_shard1 = 0;
  for (const auto& c : m["merge"]["missing"]) in_shard1 += c["shard"] == 1;
  EXPECT_EQ(in_shard1, 8);
  // `urabench tables` on the partial merge keeps saying so.
  ASSERT_EQ(run_urabench("tables " + merged.string()).status, 0);
  EXPECT_NE(slurp(merged / "table_dynamic.md").find("PARTIAL: 10 case(s)"), std::string::npos);
}

TEST_F(Merge, RefusesToEnumerateWithoutTheDataTheShardsRan) {
  const fs::path data = fs::path(URABENCH_SHARED_DIR) / "datasets";
  if (!fs::exists(data / "mrd")) GTEST_SKIP() << "no MRD samples under " << data;
  // quick.toml plus one optional MRD image: skipped, not an error, where the data is absent.
  const fs::path config = dir_ / "with-mrd.toml";
  spit(config, slurp(kSource / "experiments/quick.toml") +
                   "\n[[datasets]]\nname = \"mrd\"\nsplit = \"test\"\nproblems = \"" +
                   (kSource / "datasets/problems/mrd-test-authors.csv").string() +
                   "\"\nmax_images = 1\nmax_problems_per_image = 1\n");
  for (const char* shard : {"0/2", "1/2"}) {
    const auto r = run_urabench("run --quiet --config " + config.string() + " --data " + data.string() + " --out " +
                                (dir_ / (std::string("m") + shard[0])).string() + " --shard " + shard);
    ASSERT_EQ(r.status, 0) << r.out;
  }
  fs::create_directories(dir_ / "no-data");
  const std::string parts = (dir_ / "m0").string() + " " + (dir_ / "m1").string();
  const auto r = merge(parts, "--data " + (dir_ / "no-data").string());
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("but the experiment enumerated here gives that shard"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("pass --data DIR"), std::string::npos) << r.out;
  const auto ok = merge(parts, "--data " + data.string());
  EXPECT_EQ(ok.status, 0) << ok.out;
}

TEST_F(Merge, RefusesDirectoriesThatAreNotRuns) {
  fs::create_directories(dir_ / "empty");
  auto r = merge((dir_ / "empty").string());
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find((dir_ / "empty").string() + ": no manifest.json"), std::string::npos) << r.out;
  r = merge((dir_ / "nowhere").string());
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find((dir_ / "nowhere").string() + ": not a directory"), std::string::npos) << r.out;
  r = run_urabench("merge " + all_parts() + " --out " + part(1).string());
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("--out is one of the shard directories"), std::string::npos) << r.out;
  fs::remove(part(0) / "records.jsonl");
  r = merge(all_parts());
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find((part(0) / "records.jsonl").string() + ": cannot open"), std::string::npos) << r.out;
}

}  // namespace
