// Crash safety with a real SIGKILL: `urabench run` is killed at seeded random moments, resumed
// each time, and must end with the records of a clean run (timings aside): no finished record
// lost, none duplicated, none changed.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <map>
#include <nlohmann/json.hpp>
#include <random>
#include <set>
#include <thread>

#include "reliability/scratch.hpp"
#include "urabench/analysis/record.hpp"

extern char** environ;

namespace urabench::reliability {
namespace {

using analysis::Record;

// Everything but the timings, by key; also fails on a duplicate key.
std::map<std::string, std::string> untimed(const std::vector<Record>& records) {
  std::map<std::string, std::string> m;
  for (Record r : records) {
    r.seconds = r.initial_seconds = r.replan_seconds = r.worst_replan_seconds = 0;
    EXPECT_TRUE(m.emplace(r.key(), analysis::to_json(r).dump()).second) << "duplicate record " << r.key();
  }
  return m;
}

std::vector<Record> read_records(const fs::path& out) {
  const auto file = out / "records.jsonl";
  if (!fs::exists(file)) return {};
  return analysis::read_records_jsonl(file.string());  // tolerates the one line a kill may cut short
}

class CrashResume : public Scratch {
 protected:
  // Starts `urabench run`; output goes to a log file in the scratch folder.
  pid_t start(const fs::path& config, const fs::path& out, bool resume) const {
    std::vector<std::string> args{URABENCH_EXE, "run",          "--quiet", "--save-paths", "--threads", "2",
                                  "--config",   config.string(), "--out",   out.string()};
    if (resume) args.emplace_back("--resume");
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    const std::string log = (dir_ / "run.log").string();
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
    pid_t pid = -1;
    const int rc = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    EXPECT_EQ(rc, 0) << "cannot start " << argv[0];
    return pid;
  }
  static int wait_for(pid_t pid) {
    int status = 0;
    ::waitpid(pid, &status, 0);
    return status;
  }
};

TEST_F(CrashResume, SigkillAtRandomMomentsThenResumeGivesTheCleanRecords) {
  const auto config = write_slow_experiment(dir_);
  const auto t0 = std::chrono::steady_clock::now();
  const int clean_status = wait_for(start(config, dir_ / "clean", false));
  const double clean_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_TRUE(WIFEXITED(clean_status) && WEXITSTATUS(clean_status) == 0) << "clean run failed";
  const auto clean = untimed(read_records(dir_ / "clean"));
  ASSERT_EQ(clean.size(), kSlowExperimentCases);

  std::mt19937 random(20240607);  // the moments are seeded; where they land in the run is not
  std::uniform_real_distribution<double> moment(0.1 * clean_seconds, 0.8 * clean_seconds);
  const auto out = dir_ / "killed";
  int interrupted = 0;
  for (int round = 0; round < 3; ++round) {
    const auto before = untimed(read_records(out));
    const pid_t pid = start(config, out, round > 0);
    std::this_thread::sleep_for(std::chrono::duration<double>(moment(random)));
    ::kill(pid, SIGKILL);
    const int status = wait_for(pid);
    const auto after = untimed(read_records(out));
    if (WIFSIGNALED(status) && after.size() < clean.size()) ++interrupted;
    // Every record on disk is a clean one, and no record that was there before is lost.
    for (const auto& [key, value] : after) {
      ASSERT_TRUE(clean.contains(key)) << key;
      EXPECT_EQ(value, clean.at(key)) << key;
    }
    for (const auto& [key, value] : before) EXPECT_TRUE(after.contains(key)) << "lost " << key << " in round " << round;
  }
  EXPECT_GE(interrupted, 1) << "no kill landed inside a run (clean run took " << clean_seconds << " s)";

  const int status = wait_for(start(config, out, true));
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  EXPECT_EQ(untimed(read_records(out)), clean);
  // records.csv is rebuilt from the same records: one header plus one row per record.
  std::ifstream csv(out / "records.csv");
  std::size_t rows = 0;
  for (std::string line; std::getline(csv, line);) rows += !line.empty();
  EXPECT_EQ(rows, clean.size() + 1);
  // paths.jsonl: one complete line per record, none for a case that was cut short.
  std::ifstream paths(out / "paths.jsonl");
  std::set<std::string> path_keys;
  for (std::string line; std::getline(paths, line);) {
    const auto j = nlohmann::json::parse(line, nullptr, false);
    ASSERT_FALSE(j.is_discarded()) << "corrupt paths.jsonl line: " << line.substr(0, 80);
    EXPECT_TRUE(path_keys.insert(j["key"].get<std::string>()).second) << "duplicate path " << j["key"];
  }
  std::set<std::string> record_keys;
  for (const auto& [key, value] : clean) record_keys.insert(key);
  EXPECT_EQ(path_keys, record_keys);
}

}  // namespace
}  // namespace urabench::reliability
