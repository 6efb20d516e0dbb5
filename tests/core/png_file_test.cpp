// core::decode_png (libpng directly) against the oracle it replaces, cv::imread (OpenCV's own PNG
// decoder, linked into this test): the same type, size and pixels for PNGs of every colour type,
// bit depth, transparency and interlacing, under every imread flag the callers use; the same
// accept/refuse decision on every truncation and every corrupted byte of a small file; and the
// same pixels on every PNG of the shared datasets. The PNGs are written with libpng's writer.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <png.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "urabench/core/error.hpp"
#include "urabench/core/image_file.hpp"
#include "urabench/core/map_io.hpp"
#include "urabench/core/png_file.hpp"

namespace urabench::core {
namespace {

namespace fs = std::filesystem;
using ::testing::AllOf;
using ::testing::HasSubstr;

// What one generated PNG holds.
struct Spec {
  int width = 13, height = 7;  // odd: Adam7's passes end in partial blocks
  int bit_depth = 8;
  int color_type = PNG_COLOR_TYPE_GRAY;
  bool interlaced = false;
  bool trns = false;  // palette: per-entry alpha; grey/RGB: pixel (0,0)'s value is transparent
  bool exif_rotated = false;  // an eXIf chunk with orientation 6 (rotate 90 degrees)
  unsigned seed = 1;
};

int channels_of(int color_type) {
  switch (color_type) {
    case PNG_COLOR_TYPE_RGB: return 3;
    case PNG_COLOR_TYPE_GRAY_ALPHA: return 2;
    case PNG_COLOR_TYPE_RGB_ALPHA: return 4;
    default: return 1;  // grey, palette
  }
}

std::string describe(const Spec& s) {
  return "colour type " + std::to_string(s.color_type) + ", " + std::to_string(s.bit_depth) + " bits" +
         (s.interlaced ? ", Adam7" : "") + (s.trns ? ", tRNS" : "") + (s.exif_rotated ? ", eXIf" : "");
}

// Writes `s` with random pixels (packed rows of random bytes: every bit pattern is a valid sample,
// and a valid index into a palette of 2^depth entries, or of 256 at 8 bits).
void write_png(const fs::path& path, const Spec& s) {
  std::mt19937 rng(s.seed);
  const std::size_t row_bytes = (static_cast<std::size_t>(s.width) * channels_of(s.color_type) * s.bit_depth + 7) / 8;
  std::vector<std::vector<png_byte>> rows(static_cast<std::size_t>(s.height), std::vector<png_byte>(row_bytes));
  for (auto& row : rows) {
    for (auto& b : row) b = static_cast<png_byte>(rng());
  }
  FILE* f = std::fopen(path.c_str(), "wb");
  ASSERT_NE(f, nullptr) << path;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    std::fclose(f);
    FAIL() << "libpng could not write " << describe(s);
  }
  png_init_io(png, f);
  png_set_IHDR(png, info, static_cast<png_uint_32>(s.width), static_cast<png_uint_32>(s.height), s.bit_depth, s.color_type,
               s.interlaced ? PNG_INTERLACE_ADAM7 : PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  std::vector<png_color> palette(static_cast<std::size_t>(1) << s.bit_depth);
  std::vector<png_byte> alpha(palette.size());
  if (s.color_type == PNG_COLOR_TYPE_PALETTE) {
    for (auto& c : palette) c = {static_cast<png_byte>(rng()), static_cast<png_byte>(rng()), static_cast<png_byte>(rng())};
    png_set_PLTE(png, info, palette.data(), static_cast<int>(palette.size()));
  }
  png_color_16 trans{};
  if (s.trns && s.color_type == PNG_COLOR_TYPE_PALETTE) {
    for (auto& a : alpha) a = static_cast<png_byte>(rng());
    png_set_tRNS(png, info, alpha.data(), static_cast<int>(alpha.size()) / 2 + 1, nullptr);
  } else if (s.trns) {
    const auto sample = [&](int i) -> png_uint_16 {  // the i-th sample of row 0
      if (s.bit_depth == 16) return static_cast<png_uint_16>(rows[0][2 * i] << 8 | rows[0][2 * i + 1]);
      if (s.bit_depth == 8) return rows[0][static_cast<std::size_t>(i)];
      return static_cast<png_uint_16>(rows[0][0] >> (8 - s.bit_depth));  // grey: the first pixel's bits
    };
    if (s.color_type == PNG_COLOR_TYPE_GRAY) trans.gray = sample(0);
    else trans = {0, sample(0), sample(1), sample(2), 0};
    png_set_tRNS(png, info, nullptr, 0, &trans);
  }
  // TIFF little-endian, one IFD entry: Orientation (0x0112), SHORT, count 1, value 6.
  std::vector<png_byte> exif = {'I', 'I', 42, 0, 8, 0, 0, 0, 1, 0, 0x12, 0x01, 3, 0, 1, 0, 0, 0, 6, 0, 0, 0, 0, 0, 0, 0};
  if (s.exif_rotated) png_set_eXIf_1(png, info, static_cast<png_uint_32>(exif.size()), exif.data());
  png_write_info(png, info);
  std::vector<png_bytep> pointers;
  for (auto& row : rows) pointers.push_back(row.data());
  png_write_image(png, pointers.data());
  png_write_end(png, info);
  png_destroy_write_struct(&png, &info);
  std::fclose(f);
}

std::string read_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void write_bytes(const fs::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

// Empty when equal, else what differs.
std::string difference(const cv::Mat& ours, const cv::Mat& theirs) {
  if (ours.type() != theirs.type() || ours.size() != theirs.size()) {
    return "ours " + cv::typeToString(ours.type()) + " " + std::to_string(ours.cols) + "x" + std::to_string(ours.rows) +
           ", imread's " + cv::typeToString(theirs.type()) + " " + std::to_string(theirs.cols) + "x" + std::to_string(theirs.rows);
  }
  const std::size_t row = static_cast<std::size_t>(ours.cols) * ours.elemSize();
  for (int y = 0; y < ours.rows; ++y) {
    if (std::memcmp(ours.ptr(y), theirs.ptr(y), row) != 0) return "pixels differ in row " + std::to_string(y);
  }
  return {};
}

// Every flag combination core's callers pass (map_io: UNCHANGED | ANYDEPTH; scenes: COLOR;
// keypoints: GRAYSCALE; RGB images: UNCHANGED) and the others decode_png accepts.
const std::vector<int> kFlags = {cv::IMREAD_UNCHANGED, cv::IMREAD_UNCHANGED | cv::IMREAD_ANYDEPTH,
                                 cv::IMREAD_GRAYSCALE, cv::IMREAD_COLOR, cv::IMREAD_ANYDEPTH,
                                 cv::IMREAD_ANYDEPTH | cv::IMREAD_COLOR, cv::IMREAD_ANYCOLOR,
                                 cv::IMREAD_ANYCOLOR | cv::IMREAD_ANYDEPTH, cv::IMREAD_COLOR | cv::IMREAD_IGNORE_ORIENTATION};

class PngFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("urabench_png_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(PngFile, EveryColourTypeDepthAndFlagDecodesAsImreadDoes) {
  const std::vector<std::pair<int, std::vector<int>>> kinds = {
      {PNG_COLOR_TYPE_GRAY, {1, 2, 4, 8, 16}}, {PNG_COLOR_TYPE_RGB, {8, 16}}, {PNG_COLOR_TYPE_PALETTE, {1, 2, 4, 8}},
      {PNG_COLOR_TYPE_GRAY_ALPHA, {8, 16}},    {PNG_COLOR_TYPE_RGB_ALPHA, {8, 16}}};
  int compared = 0;
  unsigned seed = 0;
  for (const auto& [color_type, depths] : kinds) {
    const bool can_trns = (color_type & PNG_COLOR_MASK_ALPHA) == 0;
    for (const int depth : depths) {
      for (const bool interlaced : {false, true}) {
        for (const bool trns : can_trns ? std::vector<bool>{false, true} : std::vector<bool>{false}) {
          for (const bool exif : {false, true}) {
            const Spec s{13, 7, depth, color_type, interlaced, trns, exif, ++seed};
            const fs::path path = dir_ / "image.png";
            write_png(path, s);
            const std::string bytes = read_bytes(path);
            for (const int flags : kFlags) {
              const cv::Mat theirs = cv::imread(path.string(), flags);
              ASSERT_FALSE(theirs.empty()) << describe(s) << ", flags " << flags;
              const std::optional<cv::Mat> ours = decode_png(bytes, flags, path.string());
              // With an EXIF orientation that imread applies, ours hands the file to imread.
              const bool rotated = exif && flags != cv::IMREAD_UNCHANGED && (flags & cv::IMREAD_IGNORE_ORIENTATION) == 0;
              EXPECT_EQ(ours.has_value(), !rotated) << describe(s) << ", flags " << flags;
              if (ours) {
                EXPECT_EQ(difference(*ours, theirs), "") << describe(s) << ", flags " << flags;
              }
              if (rotated) {
                EXPECT_EQ(theirs.cols, s.height) << "imread no longer rotates: " << describe(s);
              }
              EXPECT_EQ(difference(read_image_file(path, flags), theirs), "") << describe(s) << ", flags " << flags;
              ++compared;
            }
          }
        }
      }
    }
  }
  EXPECT_EQ(compared, 2 * 2 * (5 * 2 + 2 * 2 + 4 * 2 + 2 + 2) * static_cast<int>(kFlags.size()));
}

TEST_F(PngFile, WholeImagesOfEveryKindAreNotAllAlike) {
  // The comparison above could pass on constant images; these decode to varied pixels, in colour.
  const fs::path path = dir_ / "rgb.png";
  write_png(path, Spec{13, 7, 8, PNG_COLOR_TYPE_RGB, false, false, false, 5});
  const cv::Mat m = decode_png(read_bytes(path), cv::IMREAD_COLOR, path.string()).value();
  ASSERT_EQ(m.type(), CV_8UC3);
  double lo = 0, hi = 0;
  cv::minMaxLoc(m.reshape(1), &lo, &hi);
  EXPECT_GT(hi - lo, 100);
}

TEST_F(PngFile, EveryTruncationAndCorruptByteIsDecidedAsImreadDecides) {
  // A small interlaced palette image with tRNS: every cut point and every byte inverted. Where
  // OpenCV refuses, ours is an InputError naming the file; where it decodes, ours decodes the same.
  const fs::path whole = dir_ / "whole.png", bad = dir_ / "bad.png";
  write_png(whole, Spec{9, 5, 4, PNG_COLOR_TYPE_PALETTE, true, true, false, 11});
  const std::string bytes = read_bytes(whole);
  int refused = 0, accepted = 0;
  const auto check = [&](const std::string& variant, const std::string& label) {
    write_bytes(bad, variant);
    for (const int flags : {cv::IMREAD_UNCHANGED, cv::IMREAD_GRAYSCALE}) {
      const cv::Mat theirs = cv::imread(bad.string(), flags);
      if (theirs.empty()) {
        ++refused;
        try {
          read_image_file(bad, flags);
          ADD_FAILURE() << label << ": imread refuses it, ours decoded it";
        } catch (const InputError& e) {
          EXPECT_THAT(e.what(), HasSubstr(bad.string())) << label;
        }
      } else {
        ++accepted;
        try {
          EXPECT_EQ(difference(read_image_file(bad, flags), theirs), "") << label;
        } catch (const InputError& e) {
          ADD_FAILURE() << label << ": imread decodes it, ours refused it: " << e.what();
        }
      }
    }
  };
  for (std::size_t n = 0; n < bytes.size(); ++n) check(bytes.substr(0, n), "cut at " + std::to_string(n));
  for (std::size_t i = 0; i < bytes.size(); ++i) {
    std::string flipped = bytes;
    flipped[i] = static_cast<char>(~flipped[i]);
    check(flipped, "byte " + std::to_string(i) + " inverted");
  }
  EXPECT_GT(refused, static_cast<int>(bytes.size()));  // every cut, at least
  EXPECT_GT(accepted, 0);  // e.g. an ancillary chunk's CRC: libpng warns and goes on
}

TEST_F(PngFile, BadInputIsAnErrorNamingTheFile) {
  const fs::path p = dir_ / "map.png";
  write_png(p, Spec{16, 16, 8, PNG_COLOR_TYPE_GRAY, false, false, false, 3});
  const std::string bytes = read_bytes(p);
  const auto error_of = [&](const std::string& content) {
    write_bytes(p, content);
    try {
      load_mask(p);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_THAT(error_of(bytes.substr(0, bytes.size() - 20)), AllOf(HasSubstr(p.string()), HasSubstr("cannot decode image (PNG: ")));
  EXPECT_THAT(error_of(""), AllOf(HasSubstr(p.string()), HasSubstr("empty file")));
  EXPECT_THAT(error_of("GIF89a not a png at all"), AllOf(HasSubstr(p.string()), HasSubstr("not a PNG, JPEG or TIFF image")));
  std::string zero_width = bytes;
  zero_width[16] = zero_width[17] = zero_width[18] = zero_width[19] = '\0';  // IHDR width = 0
  EXPECT_THAT(error_of(zero_width), HasSubstr(p.string()));
  // Directly, in memory: a signature alone, and flags it leaves to OpenCV.
  EXPECT_THROW(decode_png(bytes.substr(0, 8), cv::IMREAD_UNCHANGED, "x.png"), InputError);
  EXPECT_THROW(decode_png(bytes, cv::IMREAD_REDUCED_GRAYSCALE_2, "x.png"), std::invalid_argument);
  EXPECT_FALSE(png_flags_supported(cv::IMREAD_REDUCED_COLOR_4));
  EXPECT_FALSE(png_flags_supported(cv::IMREAD_LOAD_GDAL));
}

TEST(PngFileData, EverySharedDatasetPngDecodesAsImreadDoes) {
  const fs::path root = fs::path(URABENCH_SHARED_DIR) / "datasets";
  if (!fs::is_directory(root)) GTEST_SKIP() << root << " absent";
  std::vector<fs::path> files;
  for (const auto& e : fs::recursive_directory_iterator(root)) {
    std::string ext = e.path().extension().string();
    for (auto& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (e.is_regular_file() && ext == ".png") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  if (files.empty()) GTEST_SKIP() << "no PNG under " << root;
  for (std::size_t i = 0; i < files.size(); ++i) {
    // Every file as the map and mask loaders read it; every 8th also as scenes (colour) and
    // keypoint images (grey) read it.
    std::vector<int> flags = {cv::IMREAD_UNCHANGED | cv::IMREAD_ANYDEPTH};
    if (i % 8 == 0) flags.insert(flags.end(), {cv::IMREAD_COLOR, cv::IMREAD_GRAYSCALE});
    for (const int f : flags) {
      const cv::Mat theirs = cv::imread(files[i].string(), f);
      ASSERT_FALSE(theirs.empty()) << files[i];
      EXPECT_EQ(difference(read_image_file(files[i], f), theirs), "") << files[i] << ", flags " << f;
    }
  }
  RecordProperty("files", static_cast<int>(files.size()));
}

}  // namespace
}  // namespace urabench::core
