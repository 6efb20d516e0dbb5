#include "urabench/core/file_write.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <utility>

#include "urabench/core/error.hpp"

namespace urabench::core {
namespace {

// URABENCH_TEST_FAIL_WRITE_AFTER: -1 when unset (no injected failures).
long long failure_threshold() {
  static const long long threshold = [] {
    const char* text = std::getenv("URABENCH_TEST_FAIL_WRITE_AFTER");
    if (text == nullptr || *text == '\0') return -1LL;
    long long n = -1;
    const auto [end, ec] = std::from_chars(text, text + std::strlen(text), n);
    if (ec != std::errc() || *end != '\0' || n < 0) {
      std::fprintf(stderr, "urabench: ignoring URABENCH_TEST_FAIL_WRITE_AFTER='%s' (expected a count >= 0)\n", text);
      return -1LL;
    }
    std::fprintf(stderr, "urabench: test hook URABENCH_TEST_FAIL_WRITE_AFTER=%lld: every write after the first %lld "
                 "fails with ENOSPC\n", n, n);
    return n;
  }();
  return threshold;
}

bool injected_failure() {
  static std::atomic<long long> writes{0};
  const long long threshold = failure_threshold();
  return threshold >= 0 && writes.fetch_add(1, std::memory_order_relaxed) >= threshold;
}

std::string reason(int error) { return std::strerror(error); }

}  // namespace

int write_all(int fd, std::string_view text) {
  if (injected_failure()) {
    // A full disk may take part of the data before it refuses the rest: write a torn prefix.
    if (text.size() > 1) (void)!::write(fd, text.data(), text.size() / 2);
    return ENOSPC;
  }
  while (!text.empty()) {
    const ssize_t n = ::write(fd, text.data(), text.size());
    if (n < 0) {
      if (errno == EINTR) continue;
      return errno;
    }
    if (n == 0) return EIO;
    text.remove_prefix(static_cast<std::size_t>(n));
  }
  return 0;
}

AppendFile::AppendFile(const std::filesystem::path& path) : path_(path) {
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd_ < 0) throw InputError(fmt::format("{}: cannot open for writing: {}", path.string(), reason(errno)));
}

AppendFile::AppendFile(AppendFile&& other) noexcept : path_(std::move(other.path_)), fd_(other.fd_) { other.fd_ = -1; }

AppendFile& AppendFile::operator=(AppendFile&& other) noexcept {
  if (this != &other) {
    close();
    path_ = std::move(other.path_);
    fd_ = other.fd_;
    other.fd_ = -1;
  }
  return *this;
}

AppendFile::~AppendFile() { close(); }

void AppendFile::close() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

void AppendFile::append(std::string_view text) {
  if (fd_ < 0) throw InputError(fmt::format("{}: not open for writing", path_.string()));
  struct stat before {};
  const bool sized = ::fstat(fd_, &before) == 0;
  const int error = write_all(fd_, text);
  if (error == 0) return;
  // Cut a torn line off again (shrinking a file needs no space); O_APPEND makes the next write go
  // to the new end.
  if (sized) (void)!::ftruncate(fd_, before.st_size);
  throw InputError(fmt::format("{}: write failed: {}", path_.string(), reason(error)));
}

void write_file_atomic(const std::filesystem::path& path, std::string_view text) {
  const std::string tmp = path.string() + fmt::format(".tmp{}", ::getpid());
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw InputError(fmt::format("{}: cannot write: {}", path.string(), reason(errno)));
  int error = write_all(fd, text);
  if (::close(fd) != 0 && error == 0) error = errno;
  if (error == 0 && ::rename(tmp.c_str(), path.c_str()) != 0) error = errno;
  if (error != 0) {
    ::unlink(tmp.c_str());
    throw InputError(fmt::format("{}: write failed: {}", path.string(), reason(error)));
  }
}

}  // namespace urabench::core
