#pragma once
// Runs the real urabench executable (path from the URABENCH_EXE compile definition) for CLI tests.
#include <array>
#include <cstdio>
#include <string>
#include <sys/wait.h>

namespace urabench::testing {

struct CommandRun {
  int status;
  std::string out;  // stdout and stderr together
};

// `env_prefix`, e.g. "NAME=value ", is put before the executable in the shell command.
inline CommandRun run_urabench(const std::string& args, const std::string& env_prefix = "") {
  const std::string cmd = env_prefix + std::string(URABENCH_EXE) + " " + args + " 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  std::string out;
  std::array<char, 4096> buf;
  while (pipe && std::fgets(buf.data(), buf.size(), pipe)) out += buf.data();
  const int status = pipe ? pclose(pipe) : -1;
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

}  // namespace urabench::testing
