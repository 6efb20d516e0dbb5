#include "urabench/harness/manifest.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <opencv2/core/version.hpp>
#include <oneapi/tbb/version.h>
#include <thread>


namespace urabench::harness {
namespace {

std::string command_output(const std::string& cmd) {
  std::string out;
  if (FILE* p = popen(cmd.c_str(), "r")) {
    std::array<char, 256> buf;
    while (std::fgets(buf.data(), buf.size(), p)) out += buf.data();
    pclose(p);
  }
  while (!out.empty() && (out.back() == '\n' || out.back() == ' ')) out.pop_back();
  return out;
}

std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
  }
  return "unknown";
}

}  // namespace

nlohmann::json build_manifest_base(const nlohmann::json& experiment, int threads) {
  std::array<char, 256> host{};
  ::gethostname(host.data(), host.size() - 1);
  std::string commit, dirty;
#ifdef URABENCH_SOURCE_DIR
  commit = command_output(fmt::format("git -C '{}' rev-parse HEAD 2>/dev/null", URABENCH_SOURCE_DIR));
  dirty = command_output(fmt::format("git -C '{}' status --porcelain --untracked-files=no 2>/dev/null | head -1", URABENCH_SOURCE_DIR));
#endif
  const auto now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::array<char, 32> stamp{};
  std::strftime(stamp.data(), stamp.size(), "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  return {
      {"experiment", experiment},
      {"started", stamp.data()},
      {"versions",
       {{"urabench", "0.1.0"}, {"opencv", CV_VERSION}, {"tbb", TBB_VERSION_STRING}, {"compiler", __VERSION__}}},
      {"machine",
       {{"hostname", host.data()}, {"cpu", cpu_model()}, {"hardware_threads", std::thread::hardware_concurrency()},
        {"threads_used", threads}}},
      {"git", {{"commit", commit.empty() ? "unknown" : commit}, {"dirty", !dirty.empty()}}},
  };
}


}  // namespace urabench::harness
