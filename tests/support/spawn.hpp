#pragma once
// Starting the real urabench executable as a child process (for tests that run several at once,
// kill them, or give them an environment), and waiting for it with a time limit.
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace urabench::testing {

struct Child {
  pid_t pid = -1;
  std::filesystem::path log;  // stdout and stderr
};

// Starts URABENCH_EXE with `args`; `env` entries ("NAME=value") are added to this process's environment.
inline Child spawn_urabench(const std::vector<std::string>& args, const std::filesystem::path& log,
                            const std::vector<std::string>& env = {}) {
  std::vector<std::string> all{URABENCH_EXE};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  std::vector<std::string> envs(env);
  for (char** e = environ; *e != nullptr; ++e) {
    if (std::string(*e).rfind("URABENCH_TEST_", 0) != 0) envs.emplace_back(*e);
  }
  std::vector<char*> envp;
  for (auto& e : envs) envp.push_back(e.data());
  envp.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  Child c{-1, log};
  if (posix_spawn(&c.pid, argv[0], &actions, nullptr, argv.data(), envp.data()) != 0) c.pid = -1;
  posix_spawn_file_actions_destroy(&actions);
  return c;
}

// The wait status, or nullopt when the child is still running after `limit` (it is then killed
// and reaped: a hang).
inline std::optional<int> wait_child(const Child& c, std::chrono::duration<double> limit) {
  const auto until = std::chrono::steady_clock::now() + limit;
  while (true) {
    int status = 0;
    const pid_t r = ::waitpid(c.pid, &status, WNOHANG);
    if (r == c.pid) return status;
    if (r < 0) return -1;
    if (std::chrono::steady_clock::now() >= until) {
      ::kill(c.pid, SIGKILL);
      ::waitpid(c.pid, &status, 0);
      return std::nullopt;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

inline int exit_code(int status) { return WIFEXITED(status) ? WEXITSTATUS(status) : -1; }

inline std::string slurp_file(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace urabench::testing
