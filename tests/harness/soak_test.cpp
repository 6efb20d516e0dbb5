// Soak test of the run directory (issue 20): three concurrent runs into distinct directories and one
// into a directory already in use (refused), a storm of ten SIGKILLs each followed by --resume, and
// a full-disk episode (the URABENCH_TEST_FAIL_WRITE_AFTER hook of core/file_write.hpp: the disk
// fills, stays full for a resume, then frees). Every directory must end with the records of a clean
// run, byte for byte apart from the timings. Prints inputs tried, crashes, hangs and records lost.
#include <gtest/gtest.h>

#include <map>
#include <nlohmann/json.hpp>
#include <random>

#include "support/spawn.hpp"
#include "urabench/analysis/record.hpp"

namespace {

namespace fs = std::filesystem;
using urabench::analysis::Record;
using namespace urabench::testing;

constexpr std::size_t kCases = 6 * 3 * 4;

fs::path write_experiment(const fs::path& dir) {
  const fs::path file = dir / "soak.toml";
  std::ofstream(file) << "name = \"soak\"\nseed = 20\n[source]\ntype = \"simulated\"\n[[datasets]]\nname = \"synthetic\"\n"
                         "problems = \"" URABENCH_SOURCE_DIR "/datasets/problems/synthetic-test.csv\"\nmax_images = 6\n"
                         "max_problems_per_image = 3\n[[planners]]\nname = \"astar\"\n[[planners]]\nname = \"astar30\"\n"
                         "[[planners]]\nname = \"urastar\"\n[[replanners]]\nname = \"dstarlite\"\n";
  return file;
}

// Records by key without their timings (a torn last line is tolerated, as --resume does).
std::map<std::string, std::string> untimed(const fs::path& dir) {
  std::map<std::string, std::string> m;
  if (!fs::exists(dir / "records.jsonl")) return m;
  for (Record r : urabench::analysis::read_records_jsonl((dir / "records.jsonl").string())) {
    r.seconds = r.initial_seconds = r.replan_seconds = r.worst_replan_seconds = 0;
    m.emplace(r.key(), urabench::analysis::to_json(r).dump());
  }
  return m;
}

class Soak : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("urabench_soak_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    config_ = write_experiment(dir_);
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(dir_);
  }

  Child start(const std::string& out, std::vector<std::string> extra = {}, const std::vector<std::string>& env = {}) {
    std::vector<std::string> args{"run", "--quiet", "--threads", "2", "--config", config_.string(), "--out", (dir_ / out).string()};
    args.insert(args.end(), extra.begin(), extra.end());
    ++inputs_;
    return spawn_urabench(args, dir_ / (out + "." + std::to_string(inputs_) + ".log"), env);
  }
  // Waits; a hang or an unexpected signal or exit status 3+ is counted. Returns the exit code (-1: killed).
  int finish(const Child& c, bool killed_by_us = false) {
    const auto status = wait_child(c, std::chrono::seconds(120));
    if (!status) {
      ++hangs_;
      ADD_FAILURE() << "hang: " << slurp_file(c.log);
      return -1;
    }
    if (WIFSIGNALED(*status) && !(killed_by_us && WTERMSIG(*status) == SIGKILL)) {
      ++crashes_;
      ADD_FAILURE() << "signal " << WTERMSIG(*status) << ": " << slurp_file(c.log);
    }
    const int code = exit_code(*status);
    if (code >= 3) {
      ++crashes_;
      ADD_FAILURE() << "exit " << code << ": " << slurp_file(c.log);
    }
    return code;
  }
  // Records lost between two looks at a directory, and records that differ from the clean run's.
  void account(const std::map<std::string, std::string>& before, const std::map<std::string, std::string>& after) {
    for (const auto& [key, value] : before) {
      if (!after.contains(key)) {
        ++lost_;
        ADD_FAILURE() << "lost " << key;
      }
    }
    for (const auto& [key, value] : after) {
      if (!clean_.contains(key) || clean_.at(key) != value) {
        ++lost_;
        ADD_FAILURE() << "changed or foreign " << key;
      }
    }
  }
  void expect_clean(const std::string& out) {
    const auto got = untimed(dir_ / out);
    account({}, got);
    for (const auto& [key, value] : clean_) {
      if (!got.contains(key)) {
        ++lost_;
        ADD_FAILURE() << out << ": missing " << key;
      }
    }
  }

  fs::path dir_, config_;
  std::map<std::string, std::string> clean_;
  int inputs_ = 0, crashes_ = 0, hangs_ = 0, lost_ = 0;
};

TEST_F(Soak, ConcurrentRunsKillStormAndFullDiskLoseNothing) {
  const auto t0 = std::chrono::steady_clock::now();
  ASSERT_EQ(finish(start("clean")), 0);
  const double clean_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  clean_ = untimed(dir_ / "clean");
  ASSERT_EQ(clean_.size(), kCases);
  std::mt19937 random(20261217);

  // 1. Three concurrent runs into distinct directories, and a fourth into the first one's.
  std::vector<Child> three;
  for (const char* out : {"c1", "c2", "c3"}) three.push_back(start(out));
  for (int i = 0; i < 4000 && !fs::exists(dir_ / "c1" / "manifest.json"); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  const Child intruder = start("c1");
  const int intruder_code = finish(intruder);
  EXPECT_EQ(intruder_code, 2) << slurp_file(intruder.log);
  const std::string said = slurp_file(intruder.log);
  const bool locked_out = said.find("in use by another urabench process") != std::string::npos;
  EXPECT_TRUE(locked_out || said.find("already holds a run") != std::string::npos) << said;
  for (const Child& c : three) EXPECT_EQ(finish(c), 0) << slurp_file(c.log);
  for (const char* out : {"c1", "c2", "c3"}) expect_clean(out);

  // 2. A SIGKILL storm: ten kills at random moments, each followed by --resume (the next round).
  std::uniform_real_distribution<double> moment(0.02 * clean_seconds, 0.9 * clean_seconds);
  int interrupted = 0;
  for (int round = 0; round < 10; ++round) {
    const auto before = untimed(dir_ / "storm");
    const Child c = start("storm", {"--resume", "--save-paths"});
    std::this_thread::sleep_for(std::chrono::duration<double>(moment(random)));
    ::kill(c.pid, SIGKILL);
    if (finish(c, true) == -1) ++interrupted;
    account(before, untimed(dir_ / "storm"));
  }
  EXPECT_GE(interrupted, 2) << "few kills landed inside a run (clean run " << clean_seconds << " s)";
  EXPECT_EQ(finish(start("storm", {"--resume", "--save-paths"})), 0);
  expect_clean("storm");

  // 3. A full disk: it fills during the run, stays full for one resume, then frees.
  std::uniform_int_distribution<int> writes(5, 4 + 3 * static_cast<int>(kCases));
  const int fill_at = writes(random);
  const Child full = start("disk", {"--save-paths"}, {"URABENCH_TEST_FAIL_WRITE_AFTER=" + std::to_string(fill_at)});
  EXPECT_EQ(finish(full), 1) << slurp_file(full.log);
  EXPECT_NE(slurp_file(full.log).find("finish with --resume"), std::string::npos) << slurp_file(full.log);
  const auto before_full = untimed(dir_ / "disk");
  const Child still = start("disk", {"--resume", "--save-paths"}, {"URABENCH_TEST_FAIL_WRITE_AFTER=3"});
  EXPECT_NE(finish(still), 0) << slurp_file(still.log);
  account(before_full, untimed(dir_ / "disk"));
  EXPECT_EQ(finish(start("disk", {"--resume", "--save-paths"})), 0);
  expect_clean("disk");
  for (const auto& e : fs::directory_iterator(dir_ / "disk")) {
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << "litter " << e.path();
  }

  const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("soak: inputs tried %d (clean run %.1f s, %d kills inside a run, disk full after %d writes, intruder %s), "
              "crashes %d, hangs %d, records lost %d, %.1f s\n",
              inputs_, clean_seconds, interrupted, fill_at, locked_out ? "locked out" : "refused (run finished)",
              crashes_, hangs_, lost_, total);
  EXPECT_EQ(crashes_, 0);
  EXPECT_EQ(hangs_, 0);
  EXPECT_EQ(lost_, 0);
}

}  // namespace
