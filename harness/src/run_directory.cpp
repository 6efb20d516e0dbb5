#include "urabench/harness/run_directory.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <fstream>
#include <ctime>
#include <iterator>
#include <sstream>

#include "urabench/core/error.hpp"
#include "urabench/core/file_write.hpp"
#include "urabench/core/input_file.hpp"
#include "urabench/core/json_file.hpp"

namespace urabench::harness {
namespace {

namespace fs = std::filesystem;
using core::InputError;

// "NAME.tmp<digits>": what core::write_file_atomic writes before its rename.
bool is_temporary(const std::string& name) {
  const auto at = name.rfind(".tmp");
  if (at == std::string::npos || at + 4 == name.size()) return false;
  return name.find_first_not_of("0123456789", at + 4) == std::string::npos;
}

bool is_layout_file(const std::string& name) {
  if (name == RunDirectory::kManifest || name == RunDirectory::kRecords || name == RunDirectory::kRecordsCsv ||
      name == RunDirectory::kPaths || name == "report.md" || name == "report.html" || name == "figures") {
    return true;
  }
  if (name.rfind("table_", 0) != 0) return false;
  for (const char* ext : {".md", ".tex", ".csv"}) {
    const std::string e = ext;
    if (name.size() > e.size() && name.compare(name.size() - e.size(), e.size(), e) == 0) return true;
  }
  return false;
}

std::string command_line() {
  std::ifstream in("/proc/self/cmdline", std::ios::binary);
  std::string text((std::istreambuf_iterator<char>(in)), {}), out;
  for (char c : text) out += c == '\0' ? ' ' : c;
  while (!out.empty() && out.back() == ' ') out.pop_back();
  return out.empty() ? "unknown" : out;
}

std::string holder_description() {
  std::array<char, 256> host{};
  ::gethostname(host.data(), host.size() - 1);
  const auto now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::array<char, 32> stamp{};
  std::strftime(stamp.data(), stamp.size(), "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  return nlohmann::json{{"pid", ::getpid()}, {"host", host.data()}, {"since", stamp.data()}, {"command", command_line()}}
             .dump() + "\n";
}

// What the lock file says about its holder, for the refusal message.
std::string describe_holder(int fd) {
  std::string text;
  std::array<char, 4096> buf{};
  for (off_t at = 0;;) {
    const ssize_t n = ::pread(fd, buf.data(), buf.size(), at);
    if (n <= 0) break;
    text.append(buf.data(), static_cast<std::size_t>(n));
    at += n;
  }
  const auto j = core::try_parse_json(text);
  if (!j || !j->is_object()) return "another process (it has not written its name yet)";
  return fmt::format("pid {} on host {} since {}: {}", j->value("pid", 0), j->value("host", std::string("?")),
                     j->value("since", std::string("?")), j->value("command", std::string("?")));
}

}  // namespace

bool RunDirectory::holds_run() const {
  std::error_code ec;
  for (const char* f : {kManifest, kRecords, kRecordsCsv, kPaths}) {
    if (fs::exists(dir_ / f, ec)) return true;
  }
  return false;
}

std::optional<nlohmann::json> RunDirectory::read_manifest() const {
  std::error_code ec;
  if (!fs::exists(manifest(), ec)) return std::nullopt;
  auto j = core::read_json_file(manifest(), "run manifest");
  if (!j.is_object()) throw InputError(fmt::format("{}: not a JSON object", manifest().string()));
  return j;
}

nlohmann::json RunDirectory::read_run_manifest() const {
  if (!fs::is_directory(dir_)) throw InputError(fmt::format("{}: not a directory", dir_.string()));
  auto j = read_manifest();
  if (!j) throw InputError(fmt::format("{}: no manifest.json (not an output directory of `urabench run`)", dir_.string()));
  if (!j->contains("experiment") || !j->at("experiment").is_object()) {
    throw InputError(fmt::format("{}: manifest has no 'experiment' object", manifest().string()));
  }
  return std::move(*j);
}

std::optional<std::map<std::string, std::vector<core::Cell>>> RunDirectory::read_paths() const {
  std::error_code ec;
  if (!fs::exists(paths(), ec)) return std::nullopt;
  std::map<std::string, std::vector<core::Cell>> out;
  std::istringstream in(core::read_input_file(paths()));
  std::string line;
  for (std::size_t n = 1; std::getline(in, line); ++n) {
    if (line.empty()) continue;
    const auto j = core::try_parse_json(line);
    if (!j) continue;  // a line cut short by a crash, as in records.jsonl
    try {
      std::vector<core::Cell> path;
      for (const auto& p : j->at("path")) path.push_back({p.at(0).get<int>(), p.at(1).get<int>()});
      out[j->at("key").get<std::string>()] = std::move(path);
    } catch (const nlohmann::json::exception& e) {
      throw InputError(fmt::format("{}:{}: malformed path line: {}", paths().string(), n, e.what()));
    }
  }
  return out;
}

void RunDirectory::write_manifest(const nlohmann::json& manifest_json) const {
  core::write_file_atomic(manifest(), manifest_json.dump(2) + "\n");
}

std::vector<fs::path> RunDirectory::existing_run_files() const {
  std::vector<fs::path> out;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir_, ec)) {
    const std::string name = entry.path().filename().string();
    if (is_layout_file(name) || is_temporary(name)) out.push_back(entry.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

void RunDirectory::clear() const {
  for (const fs::path& p : existing_run_files()) {
    std::error_code ec;
    fs::remove_all(p, ec);
    if (ec) throw InputError(fmt::format("{}: cannot remove: {}", p.string(), ec.message()));
  }
}

void RunDirectory::remove_stale_temporaries() const {
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir_, ec)) {
    if (is_temporary(entry.path().filename().string())) fs::remove(entry.path(), ec);
  }
}

RunDirectoryLock::RunDirectoryLock(const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) {
    throw InputError(fmt::format("{}: cannot create the output directory: {}", dir.string(),
                                 ec ? ec.message() : std::string("a file of that name exists")));
  }
  const fs::path file = dir / RunDirectory::kLock;
  fd_ = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) {
    throw InputError(fmt::format("{}: cannot write into the output directory: {}", dir.string(), std::strerror(errno)));
  }
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int error = errno;
    const std::string holder = error == EWOULDBLOCK ? describe_holder(fd_) : std::string();
    ::close(fd_);
    fd_ = -1;
    if (error == EWOULDBLOCK) {
      throw InputError(fmt::format("{}: the output directory is in use by another urabench process ({}); wait for it "
                                   "to end or choose another --out (two writers in one directory lose records)",
                                   dir.string(), holder));
    }
    throw InputError(fmt::format("{}: cannot lock the output directory: {}", dir.string(), std::strerror(error)));
  }
  // Who holds it: best effort (a full disk must not stop the lock from working; the run's own
  // writes will report it).
  const std::string me = holder_description();
  if (::ftruncate(fd_, 0) == 0) (void)!::pwrite(fd_, me.data(), me.size(), 0);
}

RunDirectoryLock::~RunDirectoryLock() {
  if (fd_ >= 0) ::close(fd_);  // releases the flock
}

}  // namespace urabench::harness
