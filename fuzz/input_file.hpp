#pragma once
// The loaders under test read files, so each fuzz input is written to one per-process scratch file
// whose extension picks the format: in $URABENCH_FUZZ_TMP (scripts/fuzz.sh makes and removes one),
// else /dev/shm (tmpfs), else /tmp.
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace urabench::fuzz {

inline std::filesystem::path write_input(const std::uint8_t* data, std::size_t size, const std::string& extension) {
  static const std::filesystem::path dir = [] {
    if (const char* tmp = std::getenv("URABENCH_FUZZ_TMP")) return std::filesystem::path(tmp);
    return std::filesystem::path(std::filesystem::is_directory("/dev/shm") ? "/dev/shm" : "/tmp");
  }();
  const auto path = dir / ("urabench-fuzz-" + std::to_string(::getpid()) + extension);
  // A new file each time: truncating one in place makes ext4 flush it to disk on close.
  std::filesystem::remove(path);
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path;
}

}  // namespace urabench::fuzz
