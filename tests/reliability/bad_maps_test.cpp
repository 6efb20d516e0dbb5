// Bad images, masks and probability maps (docs/reliability.md, first three tables): each is a
// core::InputError naming the file and what was expected, or is accepted as documented.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <opencv2/imgcodecs.hpp>

#include "reliability/scratch.hpp"
#include "support/run_cli.hpp"
#include "urabench/core/map_io.hpp"

namespace urabench::reliability {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

class BadImages : public Scratch {
 protected:
  std::string grey_png(const std::string& name, int w, int h, unsigned char v) const {
    const auto p = dir_ / name;
    cv::imwrite(p.string(), cv::Mat(h, w, CV_8U, cv::Scalar(v)));
    return p.string();
  }
};

TEST_F(BadImages, MissingFileIsNamed) {
  const auto p = (dir_ / "absent.png").string();
  EXPECT_THAT(input_error([&] { core::load_probability_map(p); }), AllOf(HasSubstr(p), HasSubstr("no such file")));
  EXPECT_THAT(input_error([&] { core::load_mask(p); }), HasSubstr("no such file"));
}

TEST_F(BadImages, GarbageBytesAreNotAnImage) {
  const auto p = write("garbage.png", "this is not an image at all");
  EXPECT_THAT(input_error([&] { core::load_probability_map(p); }),
              AllOf(HasSubstr(p.string()), HasSubstr("not a PNG, JPEG or TIFF image (unrecognised signature)")));
  EXPECT_THAT(input_error([&] { core::load_mask(p); }), HasSubstr("unrecognised signature"));
}

TEST_F(BadImages, OtherFormatsNeverReachOpenCV) {
  // A DICOM preamble: Debian's OpenCV hands it to GDCM, which aborted the process on this file
  // (found by map_loader_fuzzer). Likewise a .npy file given as a mask.
  const auto dicom = write("scan.png", std::string(128, ' ') + "DICM   ");
  EXPECT_THAT(input_error([&] { core::load_mask(dicom); }), HasSubstr("unrecognised signature"));
  const auto npy_mask = write("mask.npy", npy("<f4", "(1, 1)", raw_bytes(std::vector<float>{1.0f})));
  EXPECT_THAT(input_error([&] { core::load_mask(npy_mask); }), HasSubstr("not a PNG, JPEG or TIFF image"));
}

TEST_F(BadImages, TruncatedPngCannotBeDecoded) {
  std::vector<unsigned char> bytes;
  cv::imencode(".png", cv::Mat(64, 64, CV_8U, cv::Scalar(200)), bytes);
  const auto p = write("cut.png", std::string(bytes.begin(), bytes.begin() + static_cast<long>(bytes.size() / 2)));
  EXPECT_THAT(input_error([&] { core::load_probability_map(p); }), HasSubstr("cannot decode"));
}

TEST_F(BadImages, EmptyFileIsNotAnImage) {
  const auto p = write("empty.png", "");
  EXPECT_THAT(input_error([&] { core::load_mask(p); }), HasSubstr("not a PNG, JPEG or TIFF image (empty file)"));
}

TEST_F(BadImages, ZeroSizedPngCannotBeDecoded) {
  const auto p = write("zero.png", png(0, 5, 8, 0, ""));
  EXPECT_THAT(input_error([&] { core::load_probability_map(p); }), HasSubstr(p.string()));
}

TEST_F(BadImages, HugeImageIsRefusedFromItsHeader) {
  // 40000 x 40000 declared in IHDR: over OpenCV's 2^30-pixel limit, refused before any allocation.
  const auto p = write("huge.png", png(40000, 40000, 8, 0, std::string(10, '\0')));
  EXPECT_THAT(input_error([&] { core::load_probability_map(p); }),
              AllOf(HasSubstr(p.string()), HasSubstr("image too large"), HasSubstr("OPENCV_IO_MAX_IMAGE_PIXELS")));
}

TEST_F(BadImages, ColourImageIsRefused) {
  const auto p = (dir_ / "colour.png").string();
  cv::imwrite(p, cv::Mat(4, 4, CV_8UC3, cv::Scalar(0, 100, 200)));
  EXPECT_THAT(input_error([&] { core::load_probability_map(p); }), AllOf(HasSubstr(p), HasSubstr("greyscale")));
  EXPECT_THAT(input_error([&] { core::load_mask(p); }), HasSubstr("greyscale"));
}

TEST_F(BadImages, TwoChannelImageIsRefused) {
  // No codec here writes two channels; the decoded matrix goes through the same check.
  EXPECT_THAT(input_error([] { core::probability_from_mat(cv::Mat(3, 3, CV_8UC2, cv::Scalar(1, 2)), "two.tif"); }),
              AllOf(HasSubstr("two.tif"), HasSubstr("expected 1 or 3 channels, found 2")));
}

TEST_F(BadImages, GreyWithAlphaUsesTheGreyChannel) {
  // Colour type 4 (grey + alpha): OpenCV gives 4 channels; alpha is ignored.
  const auto p = write("alpha.png", png(2, 1, 8, 4, std::string("\0\xff\x10\x00\x00", 5)));
  const auto g = core::load_probability_map(p);
  ASSERT_EQ(g.size(), 2u);
  EXPECT_FLOAT_EQ(g.at(0), 1.0f);
  EXPECT_FLOAT_EQ(g.at(1), 0.0f);
}

TEST_F(BadImages, SixteenBitPngIsScaledByItsFullRange) {
  const auto p = (dir_ / "p16.png").string();
  cv::Mat m(1, 3, CV_16U);
  m.at<std::uint16_t>(0, 0) = 0;
  m.at<std::uint16_t>(0, 1) = 16384;
  m.at<std::uint16_t>(0, 2) = 65535;
  ASSERT_TRUE(cv::imwrite(p, m));
  const auto g = core::load_probability_map(p);
  EXPECT_FLOAT_EQ(g.at(1), 16384.0f / 65535.0f);
  EXPECT_FLOAT_EQ(g.at(2), 1.0f);
  const auto mask = core::load_mask(p);
  EXPECT_EQ(mask.at(1), 0);  // 16384 < 32768: half of the 16-bit full scale
  EXPECT_EQ(mask.at(2), 1);
}

TEST_F(BadImages, Int32TiffIsRefused) {
  const auto p = (dir_ / "int32.tif").string();
  ASSERT_TRUE(cv::imwrite(p, cv::Mat(2, 2, CV_32S, cv::Scalar(1))));
  EXPECT_THAT(input_error([&] { core::load_probability_map(p); }), AllOf(HasSubstr(p), HasSubstr("unsupported pixel type")));
  EXPECT_THAT(input_error([&] { core::load_mask(p); }), HasSubstr("unsupported mask pixel type"));
}

TEST_F(BadImages, FloatTiffOutsideZeroOneIsRefused) {
  const auto p = (dir_ / "f.tif").string();
  cv::Mat m(2, 2, CV_32F, cv::Scalar(0.5));
  m.at<float>(1, 0) = 1.5f;
  ASSERT_TRUE(cv::imwrite(p, m));
  EXPECT_THAT(input_error([&] { core::load_probability_map(p); }),
              AllOf(HasSubstr(p), HasSubstr("1 value(s) are not probabilities in [0, 1]"), HasSubstr("x=0, y=1")));
}

class BadMasks : public BadImages {};

TEST_F(BadMasks, NonBinaryValuesAreThresholdedAtHalfTheFullScale) {
  // Real labels hold JPEG-like grey levels (aerial-offroad: up to 256 values), so this is accepted.
  const auto p = (dir_ / "grey.png").string();
  cv::Mat m(1, 4, CV_8U);
  m.at<std::uint8_t>(0, 0) = 0;
  m.at<std::uint8_t>(0, 1) = 127;
  m.at<std::uint8_t>(0, 2) = 128;
  m.at<std::uint8_t>(0, 3) = 255;
  ASSERT_TRUE(cv::imwrite(p, m));
  const auto mask = core::load_mask(p);
  EXPECT_EQ(std::vector<std::uint8_t>(mask.data(), mask.data() + 4), (std::vector<std::uint8_t>{0, 0, 1, 1}));
}

TEST_F(BadMasks, OtherAspectRatioIsRefusedByPlan) {
  const auto prob = grey_png("prob.png", 40, 20, 255);
  const auto gt = grey_png("gt.png", 30, 30, 255);
  const auto r = testing::run_urabench("plan --prob " + prob + " --gt " + gt + " --start 1,1 --goal 10,5 --grid 40");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_THAT(r.out, AllOf(HasSubstr("aspect ratios differ"), HasSubstr("40x20"), HasSubstr("30x30")));
}

class BadProbabilityMaps : public Scratch {
 protected:
  fs::path f4(const std::string& name, const std::vector<float>& v, const std::string& shape) const {
    return write(name, npy("<f4", shape, raw_bytes(v)));
  }
};

TEST_F(BadProbabilityMaps, NanIsRefusedWithItsCell) {
  const auto p = f4("nan.npy", {0.1f, 0.2f, std::numeric_limits<float>::quiet_NaN(), 0.4f}, "(2, 2)");
  EXPECT_THAT(input_error([&] { core::load_probability_map(p); }),
              AllOf(HasSubstr(p.string()), HasSubstr("not probabilities in [0, 1]"), HasSubstr("x=0, y=1: nan")));
}

TEST_F(BadProbabilityMaps, InfIsRefused) {
  const auto p = f4("inf.npy", {0.1f, std::numeric_limits<float>::infinity()}, "(1, 2)");
  EXPECT_THAT(input_error([&] { core::load_probability_map(p); }), AllOf(HasSubstr("x=1, y=0: inf")));
}

TEST_F(BadProbabilityMaps, OutOfRangeIsRefusedWithTheCount) {
  const auto p = f4("range.npy", {-0.1f, 0.5f, 1.5f, 1.0f}, "(2, 2)");
  EXPECT_THAT(input_error([&] { core::load_probability_map(p); }),
              AllOf(HasSubstr("2 value(s) are not probabilities"), HasSubstr("x=0, y=0: -0.1")));
}

TEST_F(BadProbabilityMaps, IntegerDtypeIsRefused) {
  const auto p = write("int.npy", npy("<i4", "(1, 2)", raw_bytes(std::vector<std::int32_t>{0, 1})));
  EXPECT_THAT(input_error([&] { core::load_probability_map(p); }),
              AllOf(HasSubstr(p.string()), HasSubstr("expected float32 or float64"), HasSubstr("'<i4'")));
}

TEST_F(BadProbabilityMaps, UnknownDtypeIsRefused) {
  const auto p = write("complex.npy", npy("<c8", "(1, 1)", std::string(8, '\0')));
  EXPECT_THAT(input_error([&] { core::load_probability_map(p); }), HasSubstr("unsupported .npy dtype '<c8'"));
}

TEST_F(BadProbabilityMaps, WrongShapeIsRefused) {
  const auto one_d = f4("1d.npy", {0.5f, 0.5f}, "(2,)");
  EXPECT_THAT(input_error([&] { core::load_probability_map(one_d); }), HasSubstr("expected shape (H, W) or (H, W, 2)"));
  const auto rgb = f4("3ch.npy", std::vector<float>(6, 0.5f), "(1, 2, 3)");
  EXPECT_THAT(input_error([&] { core::load_probability_map(rgb); }), HasSubstr("found 3 dimension(s)"));
  const auto empty = f4("0.npy", {}, "(0, 4)");
  EXPECT_THAT(input_error([&] { core::load_probability_map(empty); }), HasSubstr("unusable shape (0, 4)"));
}

TEST_F(BadProbabilityMaps, FortranOrderIsReadInRowMajorOrder) {
  // Column-major bytes of [[0.1, 0.2, 0.3], [0.4, 0.5, 0.6]].
  const auto p = write("f.npy", npy("<f8", "(2, 3)", raw_bytes(std::vector<double>{0.1, 0.4, 0.2, 0.5, 0.3, 0.6}), true));
  const auto g = core::load_probability_map(p);
  ASSERT_EQ(g.width(), 3);
  ASSERT_EQ(g.height(), 2);
  const std::vector<float> expected{0.1f, 0.2f, 0.3f, 0.4f, 0.5f, 0.6f};
  for (std::size_t i = 0; i < expected.size(); ++i) EXPECT_FLOAT_EQ(g.at(i), expected[i]) << i;
}

TEST_F(BadProbabilityMaps, BigEndianIsByteSwapped) {
  const auto p = write("be.npy", npy(">f4", "(1, 3)", raw_bytes(std::vector<float>{0.25f, 0.5f, 1.0f}, true)));
  const auto g = core::load_probability_map(p);
  EXPECT_FLOAT_EQ(g.at(0), 0.25f);
  EXPECT_FLOAT_EQ(g.at(2), 1.0f);
}

TEST_F(BadProbabilityMaps, TruncatedDataIsRefused) {
  const auto p = write("cut.npy", npy("<f4", "(4, 4)", raw_bytes(std::vector<float>(10, 0.5f))));
  EXPECT_THAT(input_error([&] { core::load_probability_map(p); }),
              AllOf(HasSubstr(p.string()), HasSubstr("truncated .npy data: 40 bytes for 16 values")));
}

TEST_F(BadProbabilityMaps, BadMagicAndBadHeadersAreRefused) {
  EXPECT_THAT(input_error([&] { core::load_probability_map(write("magic.npy", "PK\x03\x04 a zip, not npy")); }),
              HasSubstr("bad magic"));
  const std::string header = "{'descr': '<f4', 'fortran_order': False, }\n";
  const std::string no_shape = std::string("\x93NUMPY\x01\x00", 8) + static_cast<char>(header.size()) + '\0' + header;
  EXPECT_THAT(input_error([&] { core::load_probability_map(write("noshape.npy", no_shape)); }),
              HasSubstr("no 'shape' entry"));
  EXPECT_THAT(input_error([&] { core::load_probability_map(write("shape.npy", npy("<f4", "(2, x)", ""))); }),
              HasSubstr("is not a tuple of sizes"));
  EXPECT_THAT(input_error([&] { core::load_probability_map(write("v9.npy", std::string("\x93NUMPY\x09\x00\x00\x00", 10))); }),
              HasSubstr("unsupported .npy format version 9"));
}

}  // namespace
}  // namespace urabench::reliability
