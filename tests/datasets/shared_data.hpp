#pragma once
// The shared dataset samples (/work/shared/datasets beside the checkout) for tests that need them;
// tests call URABENCH_REQUIRE_SHARED to skip with a clear message when they are absent.
#include <gtest/gtest.h>

#include <filesystem>
#include <optional>

namespace urabench::testing {

std::optional<std::filesystem::path> shared_datasets();

// A fresh temporary directory removed at destruction.
class TempDir {
 public:
  explicit TempDir(const std::string& name);
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

}  // namespace urabench::testing

#define URABENCH_REQUIRE_SHARED(root)                                                              \
  const auto root##_opt = ::urabench::testing::shared_datasets();                                  \
  if (!root##_opt) GTEST_SKIP() << "shared datasets not found at " URABENCH_SHARED_DIR "/datasets"; \
  const std::filesystem::path root = *root##_opt
