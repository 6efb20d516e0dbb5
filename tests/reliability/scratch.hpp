#pragma once
// Shared pieces of the reliability tests: a per-test scratch folder, hand-made file bytes
// (PNG, .npy) for inputs OpenCV will not write, and the InputError message of a call.
#include <gtest/gtest.h>
#include <unistd.h>
#include <zlib.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "urabench/core/error.hpp"

namespace urabench::reliability {

namespace fs = std::filesystem;

class Scratch : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = std::string(info->test_suite_name()) + "_" + info->name();
    for (char& c : name) c = std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
    dir_ = fs::temp_directory_path() / ("urabench_rel_" + std::to_string(::getpid()) + "_" + name);
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path write(const std::string& name, const std::string& bytes) const {
    std::ofstream(dir_ / name, std::ios::binary) << bytes;
    return dir_ / name;
  }
  fs::path dir_;
};

// The message of the core::InputError that `f` throws; a test failure when it returns or throws
// anything else (a crash would end the test binary, which also fails).
template <class F>
std::string input_error(F&& f) {
  try {
    f();
  } catch (const core::InputError& e) {
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "expected core::InputError, got another exception: " << e.what();
    return {};
  }
  ADD_FAILURE() << "expected core::InputError, but the call succeeded";
  return {};
}

inline std::string be32(std::uint32_t v) {
  return {static_cast<char>(v >> 24), static_cast<char>(v >> 16), static_cast<char>(v >> 8), static_cast<char>(v)};
}

// A PNG with the given IHDR and raw (unfiltered) rows; crc and zlib from zlib.
inline std::string png(std::uint32_t width, std::uint32_t height, int bit_depth, int colour_type,
                       const std::string& rows_with_filter_bytes) {
  const auto chunk = [](const std::string& kind, const std::string& body) {
    const std::string kb = kind + body;
    const auto crc = static_cast<std::uint32_t>(crc32(0, reinterpret_cast<const Bytef*>(kb.data()), static_cast<uInt>(kb.size())));
    return be32(static_cast<std::uint32_t>(body.size())) + kb + be32(crc);
  };
  std::string ihdr = be32(width) + be32(height);
  ihdr += {static_cast<char>(bit_depth), static_cast<char>(colour_type), 0, 0, 0};
  uLongf len = compressBound(static_cast<uLong>(rows_with_filter_bytes.size()));
  std::string z(len, '\0');
  compress(reinterpret_cast<Bytef*>(z.data()), &len, reinterpret_cast<const Bytef*>(rows_with_filter_bytes.data()),
           static_cast<uLong>(rows_with_filter_bytes.size()));
  z.resize(len);
  return std::string("\x89PNG\r\n\x1a\n", 8) + chunk("IHDR", ihdr) + chunk("IDAT", z) + chunk("IEND", "");
}

// A version-1 .npy file: `descr`, `shape` written as a Python tuple, and the raw payload.
inline std::string npy(const std::string& descr, const std::string& shape, const std::string& payload,
                       bool fortran = false) {
  std::string header = "{'descr': '" + descr + "', 'fortran_order': " + (fortran ? "True" : "False") +
                       ", 'shape': " + shape + ", }";
  header.append((64 - (10 + header.size() + 1) % 64) % 64, ' ');
  header.push_back('\n');
  const auto n = static_cast<std::uint16_t>(header.size());
  return std::string("\x93NUMPY\x01\x00", 8) + static_cast<char>(n & 0xff) + static_cast<char>(n >> 8) + header + payload;
}

template <class T>
std::string raw_bytes(const std::vector<T>& values, bool big_endian = false) {
  std::string out(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(T));
  if (big_endian) {
    for (std::size_t i = 0; i < out.size(); i += sizeof(T)) std::reverse(out.begin() + i, out.begin() + i + sizeof(T));
  }
  return out;
}

}  // namespace urabench::reliability

namespace urabench::reliability {

// An experiment on the synthetic scenes that takes a few seconds (8 images x 3 problems x 4
// planners on 600 x 600 grids), for the SIGKILL and time-budget tests.
inline fs::path write_slow_experiment(const fs::path& dir) {
  const auto file = dir / "slow.toml";
  std::ofstream(file) << "name = \"slow\"\nseed = 11\n[source]\ntype = \"simulated\"\n[[datasets]]\nname = \"synthetic\"\n"
                         "problems = \""
                      << URABENCH_SOURCE_DIR
                      << "/datasets/problems/synthetic-test.csv\"\nmax_images = 8\nmax_problems_per_image = 3\n"
                         "[[planners]]\nname = \"astar\"\n[[planners]]\nname = \"astar30\"\n[[planners]]\n"
                         "name = \"urastar\"\n[[replanners]]\nname = \"dstarlite\"\n";
  return file;
}
inline constexpr std::size_t kSlowExperimentCases = 8 * 3 * 4;

}  // namespace urabench::reliability
