#include "urabench/core/npy.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "urabench/core/error.hpp"

namespace urabench::core {
namespace {

// Builds a version-1 .npy byte string by hand (independent of write_npy).
std::string make_npy(const std::string& descr, bool fortran, const std::string& shape, const std::string& data) {
  std::string header = "{'descr': '" + descr + "', 'fortran_order': " + (fortran ? "True" : "False") +
                       ", 'shape': " + shape + ", }";
  while ((10 + header.size() + 1) % 16 != 0) header.push_back(' ');
  header.push_back('\n');
  std::string out = "\x93NUMPY";
  out.push_back('\x01');
  out.push_back('\x00');
  out.push_back(static_cast<char>(header.size() & 0xff));
  out.push_back(static_cast<char>(header.size() >> 8));
  return out + header + data;
}

template <class T>
std::string raw(std::initializer_list<T> values, bool big_endian = false) {
  std::string s;
  for (T v : values) {
    char b[sizeof(T)];
    std::memcpy(b, &v, sizeof(T));
    if (big_endian) std::reverse(b, b + sizeof(T));
    s.append(b, sizeof(T));
  }
  return s;
}

TEST(Npy, ReadsFloat32CRowMajor) {
  const auto a = parse_npy(make_npy("<f4", false, "(2, 3)", raw<float>({0, 1, 2, 3, 4, 5})), "t");
  ASSERT_EQ(a.shape, (std::vector<std::size_t>{2, 3}));
  EXPECT_EQ(a.values, (std::vector<double>{0, 1, 2, 3, 4, 5}));
}

TEST(Npy, ReadsFloat64BigEndian) {
  const auto a = parse_npy(make_npy(">f8", false, "(3,)", raw<double>({0.25, -1.5, 3.0}, true)), "t");
  EXPECT_EQ(a.values, (std::vector<double>{0.25, -1.5, 3.0}));
}

TEST(Npy, FortranOrderIsPermutedToRowMajor) {
  // The 2x3 matrix [[0,1,2],[3,4,5]] stored column by column.
  const auto a = parse_npy(make_npy("<f4", true, "(2, 3)", raw<float>({0, 3, 1, 4, 2, 5})), "t");
  EXPECT_EQ(a.values, (std::vector<double>{0, 1, 2, 3, 4, 5}));
}

TEST(Npy, WriteThenReadRoundTrips) {
  Grid<float> g(4, 3);
  for (std::size_t i = 0; i < g.size(); ++i) g.at(i) = static_cast<float>(i) / 11.0f;
  const auto path = std::filesystem::temp_directory_path() / "urabench_npy_roundtrip.npy";
  write_npy(path, g);
  const auto a = read_npy(path);
  ASSERT_EQ(a.shape, (std::vector<std::size_t>{3, 4}));
  for (std::size_t i = 0; i < g.size(); ++i) EXPECT_FLOAT_EQ(static_cast<float>(a.values[i]), g.at(i));
  // The header is padded to a multiple of 64 bytes as the format asks.
  std::ifstream in(path, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), {});
  EXPECT_EQ((bytes.size() - g.size() * 4) % 64, 0u);
  std::filesystem::remove(path);
}

TEST(Npy, MalformedInputsAreErrorsNotCrashes) {
  EXPECT_THROW(parse_npy("hello", "t"), InputError);
  EXPECT_THROW(parse_npy(make_npy("<f4", false, "(2, 3)", raw<float>({0, 1})), "t"), InputError);  // truncated
  EXPECT_THROW(parse_npy(make_npy("<c8", false, "(1,)", raw<float>({0, 0})), "t"), InputError);    // complex
  EXPECT_THROW(parse_npy(make_npy("<f4", false, "(a, b)", ""), "t"), InputError);
  std::string cut = make_npy("<f4", false, "(1,)", raw<float>({1}));
  EXPECT_THROW(parse_npy(cut.substr(0, 20), "t"), InputError);
  EXPECT_THROW(read_npy("/nonexistent/file.npy"), InputError);
}

}  // namespace
}  // namespace urabench::core
