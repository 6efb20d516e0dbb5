// The run directory (harness/run_directory.hpp): one writer at a time (flock, released by the kernel
// on SIGKILL), every write checked (a failing disk stops the run with whole lines only, and
// --resume finishes it), --resume refuses another experiment naming what differs, a fresh run never
// mixes with an old one, and the manifest lists the planners with their effective parameters.
#include <gtest/gtest.h>

#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>

#include "support/spawn.hpp"
#include "urabench/analysis/record.hpp"
#include "urabench/planners/registry.hpp"
#include "urabench/replanning/registry.hpp"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using urabench::analysis::Record;
using namespace urabench::testing;

const fs::path kSource = URABENCH_SOURCE_DIR;

std::map<std::string, std::string> untimed(const fs::path& dir) {
  std::map<std::string, std::string> m;
  for (Record r : urabench::analysis::read_records_jsonl((dir / "records.jsonl").string())) {
    r.seconds = r.initial_seconds = r.replan_seconds = r.worst_replan_seconds = 0;
    EXPECT_TRUE(m.emplace(r.key(), urabench::analysis::to_json(r).dump()).second) << "duplicate " << r.key();
  }
  return m;
}

// Every line of a JSONL file parses (no torn line).
std::size_t whole_lines(const fs::path& file) {
  std::ifstream in(file);
  std::size_t n = 0;
  for (std::string line; std::getline(in, line); ++n) {
    EXPECT_FALSE(json::parse(line, nullptr, false).is_discarded()) << file << ":" << n + 1 << ": " << line.substr(0, 60);
  }
  return n;
}

std::vector<std::string> temporaries(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().filename().string().find(".tmp") != std::string::npos) out.push_back(e.path().filename().string());
  }
  return out;
}

class RunDirectoryTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("urabench_rundir_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // experiments/quick.toml with `replace` applied to its text (24 cases).
  fs::path config(const std::string& name, const std::vector<std::pair<std::string, std::string>>& replace = {}) const {
    std::string text = slurp_file(kSource / "experiments/quick.toml");
    const std::string problems = (kSource / "datasets/problems/synthetic-test.csv").string();
    text = std::regex_replace(text, std::regex("datasets/problems/synthetic-test.csv"), problems);
    for (const auto& [from, to] : replace) {
      const auto at = text.find(from);
      EXPECT_NE(at, std::string::npos) << from;
      if (at != std::string::npos) text.replace(at, from.size(), to);
    }
    std::ofstream(dir_ / name) << text;
    return dir_ / name;
  }
  struct Result {
    int code;
    std::string out;
  };
  Result run(const fs::path& cfg, const std::string& out, std::vector<std::string> extra = {},
             const std::vector<std::string>& env = {}) const {
    std::vector<std::string> args{"run", "--quiet", "--threads", "2", "--config", cfg.string(), "--out", (dir_ / out).string()};
    args.insert(args.end(), extra.begin(), extra.end());
    const Child c = spawn_urabench(args, dir_ / ("log" + std::to_string(++runs_)), env);
    const auto status = wait_child(c, std::chrono::seconds(300));
    EXPECT_TRUE(status.has_value()) << "hung: " << out;
    return {status ? exit_code(*status) : -2, slurp_file(c.log)};
  }
  fs::path dir_;
  mutable int runs_ = 0;
};

constexpr std::size_t kQuickCases = 24;

// --- one writer per directory --------------------------------------------------------------------

TEST_F(RunDirectoryTest, ASecondWriterIsRefusedNamingTheFirstAndTheFirstLosesNothing) {
  // A slower variant of quick (8 images) so that the first run is still running.
  const auto cfg = config("slow.toml", {{"max_images = 3", "max_images = 12"}, {"max_problems_per_image = 2", "max_problems_per_image = 4"}});
  const Child first = spawn_urabench({"run", "--quiet", "--threads", "1", "--config", cfg.string(), "--out",
                                      (dir_ / "shared").string(), "--shard", "0/2"},
                                     dir_ / "first.log");
  // Wait until it holds the lock (it has written its manifest).
  for (int i = 0; i < 2000 && !fs::exists(dir_ / "shared" / "manifest.json"); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ASSERT_TRUE(fs::exists(dir_ / "shared" / "manifest.json"));
  for (const std::vector<std::string>& extra : {std::vector<std::string>{"--shard", "1/2"},
                                                std::vector<std::string>{"--shard", "0/2", "--resume"},
                                                std::vector<std::string>{"--overwrite"}}) {
    const Result second = run(cfg, "shared", extra);
    EXPECT_EQ(second.code, 2) << second.out;
    EXPECT_NE(second.out.find("in use by another urabench process"), std::string::npos) << second.out;
    EXPECT_NE(second.out.find("pid " + std::to_string(first.pid)), std::string::npos) << second.out;
  }
  const auto status = wait_child(first, std::chrono::seconds(300));
  ASSERT_TRUE(status.has_value());
  EXPECT_EQ(exit_code(*status), 0) << slurp_file(first.log);
  EXPECT_EQ(untimed(dir_ / "shared").size(), 12u * 4u * 4u / 2u);
}

TEST_F(RunDirectoryTest, SigkillLeavesNoStaleLock) {
  const auto cfg = config("slow.toml", {{"max_images = 3", "max_images = 8"}});
  const Child first = spawn_urabench({"run", "--quiet", "--threads", "1", "--config", cfg.string(), "--out",
                                      (dir_ / "k").string()},
                                     dir_ / "first.log");
  for (int i = 0; i < 2000 && !fs::exists(dir_ / "k" / "manifest.json"); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ::kill(first.pid, SIGKILL);
  ASSERT_TRUE(wait_child(first, std::chrono::seconds(30)).has_value());
  const Result resumed = run(cfg, "k", {"--resume"});
  EXPECT_EQ(resumed.code, 0) << resumed.out;
  EXPECT_TRUE(fs::exists(dir_ / "k" / ".urabench.lock"));
}

// --- fresh runs and --resume ---------------------------------------------------------------------

TEST_F(RunDirectoryTest, AFreshRunInADirectoryHoldingARunIsRefusedAndOverwriteLeavesNoStaleFile) {
  const auto cfg = config("q.toml");
  ASSERT_EQ(run(cfg, "a", {"--save-paths"}).code, 0);
  const auto records_before = slurp_file(dir_ / "a" / "records.jsonl");
  const Result again = run(cfg, "a");
  EXPECT_EQ(again.code, 2) << again.out;
  EXPECT_NE(again.out.find("already holds a run; finish it with --resume, replace it with --overwrite"),
            std::string::npos) << again.out;
  EXPECT_EQ(slurp_file(dir_ / "a" / "records.jsonl"), records_before);
  EXPECT_TRUE(fs::exists(dir_ / "a" / "paths.jsonl"));
  std::ofstream(dir_ / "a" / "table_old.md") << "stale\n";
  std::ofstream(dir_ / "a" / "records.jsonl.tmp999") << "stale\n";
  std::ofstream(dir_ / "a" / "notes.txt") << "mine\n";
  const Result over = run(cfg, "a", {"--overwrite"});
  EXPECT_EQ(over.code, 0) << over.out;
  EXPECT_FALSE(fs::exists(dir_ / "a" / "paths.jsonl")) << "a stale paths.jsonl survived";
  EXPECT_FALSE(fs::exists(dir_ / "a" / "table_old.md"));
  EXPECT_FALSE(fs::exists(dir_ / "a" / "records.jsonl.tmp999"));
  EXPECT_TRUE(fs::exists(dir_ / "a" / "notes.txt")) << "--overwrite removes only the run's own files";
  EXPECT_EQ(untimed(dir_ / "a").size(), kQuickCases);
  EXPECT_EQ(run(cfg, "a", {"--resume", "--overwrite"}).code, 2);
}

TEST_F(RunDirectoryTest, ResumeIntoAnEmptyOrMissingDirectoryStartsAfresh) {
  const auto cfg = config("q.toml");
  EXPECT_EQ(run(cfg, "new", {"--resume"}).code, 0);
  EXPECT_EQ(untimed(dir_ / "new").size(), kQuickCases);
}

TEST_F(RunDirectoryTest, ResumeRefusesAnotherExperimentAndNamesTheDifference) {
  const auto base = config("base.toml");
  ASSERT_EQ(run(base, "r", {"--time-budget", "1e-9"}).code, 1);  // a run with nothing done yet: every case left
  const std::string problems = slurp_file(kSource / "datasets/problems/synthetic-test.csv");
  // Another problems file with one start moved (the same path would be a copy: only the bytes differ).
  std::string edited = problems;
  const auto at = edited.find(",391,315,");
  ASSERT_NE(at, std::string::npos);
  std::ofstream(dir_ / "edited.csv") << edited.replace(at, 9, ",392,315,");
  struct Change {
    std::string what;
    std::vector<std::pair<std::string, std::string>> edit;
    std::vector<std::string> expected;  // substrings of the refusal
  };
  const std::vector<Change> changes = {
      {"seed", {{"seed = 7", "seed = 8"}}, {"seed: 7 in the run directory, 8 now"}},
      {"grid", {{"grid = 600", "grid = 300"}}, {"grid: 600 in the run directory, 300 now"}},
      {"source", {{"type = \"simulated\"", "type = \"ground-truth\""}},
       {"source.name: simulated in the run directory, ground-truth now"}},
      {"planner parameter", {{"name = \"urastar\"", "name = \"urastar\"\nparams = { alpha = 7.5 }"}},
       {"planners.urastar.params.alpha:", ", 7.5 now"}},
      {"label on another planner", {{"name = \"astar30\"", "name = \"astar\"\nlabel = \"astar30\""}},
       {"planners.astar30.name: astar30 in the run directory, astar now"}},
      {"replanner parameter", {{"name = \"dstarlite\"", "name = \"dstarlite\"\n[simulation]\nsensor_radius = 50"}},
       {"simulation.sensor_radius: 100 in the run directory, 50 now"}},
      {"sensor pattern", {{"name = \"dstarlite\"", "name = \"dstarlite\"\n[simulation]\nsensor_pattern = \"authors\""}},
       {"simulation.sensor_pattern: urabench in the run directory, authors now"}},
      {"sensor writes", {{"name = \"dstarlite\"", "name = \"dstarlite\"\n[simulation]\nsensor_writes = \"obstacles\""}},
       {"simulation.sensor_writes: all in the run directory, obstacles now"}},
      {"counting", {{"name = \"dstarlite\"", "name = \"dstarlite\"\n[simulation]\ncounting = \"authors\""}},
       {"simulation.counting: urabench in the run directory, authors now"}},
      {"problems file content",
       {{(kSource / "datasets/problems/synthetic-test.csv").string(), (dir_ / "edited.csv").string()}},
       {"datasets.synthetic/test.files:"}},
      {"dataset limits", {{"max_images = 3", "max_images = 2"}},
       {"datasets.synthetic/test.max_images: 3 in the run directory, 2 now"}},
      {"planner added", {{"[[replanners]]", "[[planners]]\nname = \"astar\"\nlabel = \"extra\"\n[[replanners]]"}},
       {"planners.extra: absent in the run directory"}},
  };
  const std::string manifest_before = slurp_file(dir_ / "r" / "manifest.json");
  for (const Change& c : changes) {
    const fs::path cfg = config("changed.toml", c.edit);
    const Result r = run(cfg, "r", {"--resume"});
    EXPECT_EQ(r.code, 2) << c.what << ": " << r.out;
    EXPECT_NE(r.out.find("--resume refused"), std::string::npos) << c.what << ": " << r.out;
    for (const std::string& s : c.expected) EXPECT_NE(r.out.find(s), std::string::npos) << c.what << ": " << r.out;
    EXPECT_EQ(slurp_file(dir_ / "r" / "manifest.json"), manifest_before) << c.what << ": the refusal wrote";
  }
  const Result shard = run(base, "r", {"--resume", "--shard", "1/2"});
  EXPECT_EQ(shard.code, 2);
  EXPECT_NE(shard.out.find("shard: [0,1] in the run directory, [1,2] now"), std::string::npos) << shard.out;
  // The same experiment resumes (from another copy of the config file: the path does not matter).
  fs::copy_file(base, dir_ / "copy.toml");
  const Result same = run(dir_ / "copy.toml", "r", {"--resume"});
  EXPECT_EQ(same.code, 0) << same.out;
  EXPECT_EQ(untimed(dir_ / "r").size(), kQuickCases);
}

TEST_F(RunDirectoryTest, ResumeRefusesRecordsWithoutAManifest) {
  fs::create_directories(dir_ / "bare");
  std::ofstream(dir_ / "bare" / "records.jsonl") << "";
  const Result r = run(config("q.toml"), "bare", {"--resume"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("holds records but no manifest.json"), std::string::npos) << r.out;
}

TEST_F(RunDirectoryTest, AnUnwritableOutIsAClearError) {
  std::ofstream(dir_ / "file") << "x";
  const Result r = run(config("q.toml"), "file/sub");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("cannot create the output directory"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("internal error"), std::string::npos) << r.out;
}

// --- checked writes ------------------------------------------------------------------------------

TEST_F(RunDirectoryTest, AFailingDiskStopsTheRunWithWholeLinesAndResumeCompletesIt) {
  const auto cfg = config("q.toml");
  ASSERT_EQ(run(cfg, "clean", {"--save-paths"}).code, 0);
  const auto clean = untimed(dir_ / "clean");
  ASSERT_EQ(clean.size(), kQuickCases);
  // Writes of a run: manifest, records.jsonl, records.csv, paths.jsonl, then path + record + row per
  // case, then the sorted rewrites, the tables and the manifest. Fail at the start, in the middle,
  // and in the final rewrites.
  for (const int after : {0, 1, 4, 5, 6, 30, 4 + 3 * 24, 4 + 3 * 24 + 1, 4 + 3 * 24 + 3}) {
    SCOPED_TRACE("URABENCH_TEST_FAIL_WRITE_AFTER=" + std::to_string(after));
    const std::string out = "fail" + std::to_string(after);
    const Result failed = run(cfg, out, {"--save-paths"}, {"URABENCH_TEST_FAIL_WRITE_AFTER=" + std::to_string(after)});
    EXPECT_NE(failed.code, 0) << failed.out;
    EXPECT_NE(failed.out.find("No space left on device"), std::string::npos) << failed.out;
    EXPECT_EQ(failed.out.find("internal error"), std::string::npos) << failed.out;
    EXPECT_TRUE(temporaries(dir_ / out).empty()) << "litter: " << temporaries(dir_ / out).front();
    if (fs::exists(dir_ / out / "records.jsonl")) {
      const std::size_t lines = whole_lines(dir_ / out / "records.jsonl");
      if (failed.code == 1) {
        EXPECT_NE(failed.out.find(std::to_string(lines) + " of 24 case(s) of this shard are recorded"), std::string::npos)
            << failed.out;
      }
    }
    if (fs::exists(dir_ / out / "paths.jsonl")) whole_lines(dir_ / out / "paths.jsonl");
    // A disk that stays full: the resume fails as cleanly.
    const Result still = run(cfg, out, {"--resume", "--save-paths"}, {"URABENCH_TEST_FAIL_WRITE_AFTER=2"});
    EXPECT_NE(still.code, 0) << still.out;
    EXPECT_TRUE(temporaries(dir_ / out).empty());
    // Space is back.
    const Result resumed = run(cfg, out, {"--resume", "--save-paths"});
    EXPECT_EQ(resumed.code, 0) << resumed.out;
    EXPECT_EQ(untimed(dir_ / out), clean);
    EXPECT_EQ(whole_lines(dir_ / out / "paths.jsonl"), kQuickCases);
    EXPECT_TRUE(temporaries(dir_ / out).empty());
  }
}

// --- what a run ran ------------------------------------------------------------------------------

TEST_F(RunDirectoryTest, ManifestListsEffectiveParametersAndEveryRecordResolvesToOneEntry) {
  const auto cfg = config("p.toml", {{"name = \"urastar\"", "name = \"urastar\"\nparams = { alpha = 7.5 }"},
                                     {"name = \"astar30\"", "name = \"astar\"\nlabel = \"heavy\"\nparams = { weight = 2.5 }"}});
  ASSERT_EQ(run(cfg, "m").code, 0);
  const json manifest = json::parse(slurp_file(dir_ / "m" / "manifest.json"));
  ASSERT_TRUE(manifest["planners"].is_array());
  std::map<std::pair<std::string, std::string>, json> entries;
  for (const json& p : manifest["planners"]) {
    EXPECT_TRUE(entries.emplace(std::pair{p["label"].get<std::string>(), p["params_hash"].get<std::string>()}, p).second);
    // Effective parameters: every parameter the planner has, not only the overrides.
    const json defaults = p["kind"] == "static"
                              ? urabench::planners::make_static_planner(p["name"].get<std::string>())->parameters()
                              : urabench::replanning::make_replanner(p["name"].get<std::string>())->parameters();
    std::set<std::string> keys, default_keys;
    for (const auto& [k, v] : p["params"].items()) keys.insert(k);
    for (const auto& [k, v] : defaults.items()) default_keys.insert(k);
    EXPECT_EQ(keys, default_keys) << p.dump();
  }
  EXPECT_EQ(entries.size(), 4u);
  for (const auto& [key, p] : entries) {
    if (key.first == "urastar") {
      EXPECT_EQ(p["params"]["alpha"], 7.5);
      EXPECT_EQ(p["non_default"], json({{"alpha", 7.5}}));
    }
    if (key.first == "heavy") {
      EXPECT_EQ(p["params"]["weight"], 2.5);
    }
    if (key.first == "astar") {
      EXPECT_TRUE(p["non_default"].empty()) << p.dump();
    }
  }
  std::size_t resolved = 0;
  for (const Record& r : urabench::analysis::read_records_jsonl((dir_ / "m" / "records.jsonl").string())) {
    resolved += entries.count({r.planner, r.params_hash});
    EXPECT_EQ(entries.count({r.planner, r.params_hash}), 1u) << r.key() << " " << r.params_hash;
  }
  EXPECT_EQ(resolved, kQuickCases);
  // The tables' footers name the parameters that differ from the defaults.
  for (const char* f : {"table_static.md", "table_static.tex"}) {
    const std::string text = slurp_file(dir_ / "m" / f);
    EXPECT_NE(text.find("urastar (urastar): alpha = 7.5"), std::string::npos) << f << "\n" << text;
    EXPECT_NE(text.find("heavy (astar): weight = 2.5"), std::string::npos) << f << "\n" << text;
  }
  // `urabench tables` gives the same footer from the manifest.
  fs::remove(dir_ / "m" / "table_static.md");
  const Child t = spawn_urabench({"tables", (dir_ / "m").string()}, dir_ / "tables.log");
  const auto status = wait_child(t, std::chrono::seconds(60));
  ASSERT_TRUE(status && exit_code(*status) == 0) << slurp_file(t.log);
  EXPECT_NE(slurp_file(dir_ / "m" / "table_static.md").find("alpha = 7.5"), std::string::npos);
}

}  // namespace
