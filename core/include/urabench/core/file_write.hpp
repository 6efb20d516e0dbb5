#pragma once
// Checked file writes. Every byte urabench writes into a run directory goes through here, so that a
// full disk (or any other write error) is reported with the file's name instead of being lost:
//  - AppendFile::append writes a whole line or nothing: on a failed or short write the file is cut
//    back to its previous size, so a reader never sees half a line from a failed append.
//  - write_file_atomic writes a temporary file beside the target, checks every write and the close,
//    and renames it over the target; on any failure the temporary file is removed and the target is
//    left as it was.
// Both throw core::InputError naming the file and the system's reason.
//
// Test hook: with the environment variable URABENCH_TEST_FAIL_WRITE_AFTER=N, the first N writes of
// the process succeed and every later one fails with ENOSPC ("No space left on device"), as a disk
// that has filled. It is read once, and announced on stderr, so it cannot act unnoticed.
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace urabench::core {

class AppendFile {
 public:
  AppendFile() = default;
  // Opens (creating) `path` for appending; throws core::InputError when it cannot.
  explicit AppendFile(const std::filesystem::path& path);
  AppendFile(AppendFile&& other) noexcept;
  AppendFile& operator=(AppendFile&& other) noexcept;
  AppendFile(const AppendFile&) = delete;
  AppendFile& operator=(const AppendFile&) = delete;
  ~AppendFile();

  bool is_open() const { return fd_ >= 0; }
  const std::filesystem::path& path() const { return path_; }
  // Appends all of `text` or, on failure, nothing (see above); throws core::InputError.
  void append(std::string_view text);
  void close();

 private:
  std::filesystem::path path_;
  int fd_ = -1;
};

void write_file_atomic(const std::filesystem::path& path, std::string_view text);

// Writes all of text to fd (retrying short writes and EINTR) through the test hook; returns 0 or
// the errno of the failure.
int write_all(int fd, std::string_view text);

}  // namespace urabench::core
