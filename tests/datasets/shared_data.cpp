#include "shared_data.hpp"

#include <unistd.h>

#include <atomic>
#include <string>

namespace urabench::testing {

std::optional<std::filesystem::path> shared_datasets() {
  const std::filesystem::path p = std::filesystem::path(URABENCH_SHARED_DIR) / "datasets";
  if (std::filesystem::is_directory(p / "mrd")) return p;
  return std::nullopt;
}

TempDir::TempDir(const std::string& name) {
  static std::atomic<int> counter{0};
  path_ = std::filesystem::temp_directory_path() /
          ("urabench_" + name + "_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
  std::filesystem::remove_all(path_);
  std::filesystem::create_directories(path_);
}

TempDir::~TempDir() {
  std::error_code ec;
  std::filesystem::remove_all(path_, ec);
}

}  // namespace urabench::testing
