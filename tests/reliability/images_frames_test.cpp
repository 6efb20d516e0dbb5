// Images that lie and frames that differ (docs/reliability.md, "Images" and "Frames"): a truncated
// JPEG is refused, not decoded with grey filler; a header that declares a huge image is refused
// before decoding; a grid of another aspect ratio than its image is refused; `plan` says when it
// resamples. Every image reader goes through core::read_image_file.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <opencv2/imgcodecs.hpp>

#include "reliability/scratch.hpp"
#include "support/run_cli.hpp"
#include "urabench/analysis/record.hpp"
#include "urabench/core/image_file.hpp"
#include "urabench/core/input_file.hpp"
#include "urabench/core/map_io.hpp"
#include "urabench/datasets/scene.hpp"

namespace urabench::reliability {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

std::string encoded(const std::string& ext, const cv::Mat& m, std::vector<int> params = {}) {
  std::vector<unsigned char> bytes;
  EXPECT_TRUE(cv::imencode(ext, m, bytes, params));
  return {bytes.begin(), bytes.end()};
}

cv::Mat gradient(int w, int h) {
  cv::Mat m(h, w, CV_8U);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) m.at<std::uint8_t>(y, x) = static_cast<std::uint8_t>((x * 7 + y * 3) % 256);
  }
  return m;
}

// A classic little-endian TIFF header with one IFD holding ImageWidth and ImageLength (LONG).
std::string tiff_declaring(std::uint32_t width, std::uint32_t height) {
  const auto le16 = [](std::uint16_t v) { return std::string{static_cast<char>(v & 0xff), static_cast<char>(v >> 8)}; };
  const auto le32 = [&](std::uint32_t v) { return le16(static_cast<std::uint16_t>(v & 0xffff)) + le16(static_cast<std::uint16_t>(v >> 16)); };
  std::string t = "II" + le16(42) + le32(8) + le16(2);
  t += le16(256) + le16(4) + le32(1) + le32(width);
  t += le16(257) + le16(4) + le32(1) + le32(height);
  return t + le32(0);
}

class LyingImages : public Scratch {};

TEST_F(LyingImages, TruncatedJpegIsRefusedNamingTheFile) {
  const std::string jpeg = encoded(".jpg", gradient(96, 64));
  const auto cut = write("cut.jpg", jpeg.substr(0, jpeg.size() / 3));
  for (auto load : {+[](const fs::path& p) { core::load_mask(p); }, +[](const fs::path& p) { core::load_probability_map(p); }}) {
    EXPECT_THAT(input_error([&] { load(cut); }), AllOf(HasSubstr(cut.string()), HasSubstr("corrupt or truncated JPEG")));
  }
  // Also progressive JPEGs (the aerial-offroad labels are), cut anywhere after the header.
  const std::string progressive = encoded(".jpg", gradient(96, 64), {cv::IMWRITE_JPEG_PROGRESSIVE, 1});
  for (const double fraction : {0.3, 0.6, 0.95}) {
    const auto p = write("prog.jpg", progressive.substr(0, static_cast<std::size_t>(progressive.size() * fraction)));
    EXPECT_THAT(input_error([&] { core::load_mask(p); }), HasSubstr("corrupt or truncated JPEG")) << fraction;
  }
  // Siblings: the intact files decode exactly as OpenCV decodes them.
  const auto whole = write("whole.jpg", jpeg);
  const core::BinaryGrid mask = core::load_mask(whole);
  const cv::Mat reference = cv::imread(whole.string(), cv::IMREAD_UNCHANGED);
  ASSERT_EQ(mask.width(), reference.cols);
  for (int x = 0; x < reference.cols; ++x) {
    const core::Cell c{x, 5};
    EXPECT_EQ(mask[c], reference.at<std::uint8_t>(5, x) >= 128 ? 1 : 0);
  }
  EXPECT_NO_THROW(core::load_mask(write("prog_whole.jpg", progressive)));
}

TEST_F(LyingImages, TruncatedSharedDataJpegsAreRefused) {
  // The example: the first third of a real label (aerial-offroad) and of an MRD image.
  const fs::path shared = fs::path(URABENCH_SHARED_DIR) / "datasets";
  const fs::path label = shared / "aerial-offroad/dataset/labels/aerial01.jpg";
  const fs::path image = shared / "mrd/png/train/10078735_15.jpg";
  if (!fs::exists(label) || !fs::exists(image)) GTEST_SKIP() << "shared datasets not found under " << shared;
  for (const fs::path& source : {label, image}) {
    ASSERT_EQ(core::read_image_header(source).format, core::ImageFormat::jpeg) << source;
    const std::string bytes = core::read_input_file(source);
    EXPECT_NO_THROW(core::read_image_file(source, cv::IMREAD_UNCHANGED)) << source;  // the whole file is fine
    const auto cut = write("third.jpg", bytes.substr(0, bytes.size() / 3));
    EXPECT_THAT(input_error([&] { core::read_image_file(cut, cv::IMREAD_UNCHANGED); }),
                AllOf(HasSubstr(cut.string()), HasSubstr("corrupt or truncated JPEG")))
        << source;
  }
}

TEST_F(LyingImages, HugeDeclaredSizeIsRefusedBeforeDecoding) {
  // 32000 x 32000 in a tiny PNG: under OpenCV's own 2^30 limit, which would decode it (9 GB, a minute).
  const auto png_file = write("huge.png", png(32000, 32000, 8, 0, std::string(10, '\0')));
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_THAT(input_error([&] { core::load_probability_map(png_file); }),
              AllOf(HasSubstr(png_file.string()), HasSubstr("image too large: its header declares 32000x32000 = 1024000000"),
                    HasSubstr("limit of 2^27"), HasSubstr("OPENCV_IO_MAX_IMAGE_PIXELS")));
  EXPECT_LT(seconds_since(t0), 1.0);
  // The same from a TIFF directory and a JPEG frame header.
  const auto tiff = write("huge.tif", tiff_declaring(20000, 20000));
  EXPECT_THAT(input_error([&] { core::load_mask(tiff); }), HasSubstr("declares 20000x20000"));
  std::string jpeg = encoded(".jpg", gradient(16, 16));
  const std::size_t sof = jpeg.find("\xff\xc0");
  ASSERT_NE(sof, std::string::npos);
  jpeg[sof + 5] = jpeg[sof + 7] = '\x7f';  // height and width: 0x7f10 = 32528
  EXPECT_THAT(input_error([&] { core::load_mask(write("huge.jpg", jpeg)); }), HasSubstr("declares 32528x32528"));
  // Sibling: just under the budget is decoded (a 1 x 2^27 header is not allocated here: 1 x 64).
  EXPECT_EQ(core::load_mask(write("ok.png", encoded(".png", gradient(64, 1)))).width(), 64);
}

TEST_F(LyingImages, ThePixelBudgetFollowsOpenCVsVariable) {
  const auto p = write("small.png", encoded(".png", gradient(20, 10)));
  ASSERT_EQ(::setenv("OPENCV_IO_MAX_IMAGE_PIXELS", "100", 1), 0);
  EXPECT_THAT(input_error([&] { core::load_mask(p); }), AllOf(HasSubstr("200 pixels"), HasSubstr("limit of 100")));
  ASSERT_EQ(::setenv("OPENCV_IO_MAX_IMAGE_PIXELS", "lots", 1), 0);
  EXPECT_THAT(input_error([&] { core::load_mask(p); }), HasSubstr("OPENCV_IO_MAX_IMAGE_PIXELS='lots'"));
  ASSERT_EQ(::unsetenv("OPENCV_IO_MAX_IMAGE_PIXELS"), 0);
  EXPECT_EQ(core::max_image_pixels(), std::uint64_t{1} << 27);
  EXPECT_EQ(core::load_mask(p).size(), 200u);
}

TEST_F(LyingImages, HeadersGiveTheDecodedSize) {
  // The header parsers against OpenCV's decoders, for each format OpenCV writes.
  for (const std::string ext : {".png", ".jpg", ".tif"}) {
    const auto p = write("size" + ext, encoded(ext, gradient(37, 23)));
    const core::ImageHeader h = core::read_image_header(p);
    EXPECT_EQ(h.width, 37u) << ext;
    EXPECT_EQ(h.height, 23u) << ext;
  }
  const auto big_endian = write("be.tif", std::string("MM\0\x2a\0\0\0\x08\0\x02", 10) +
                                              std::string("\x01\x00\x00\x03\x00\x00\x00\x01\x00\x05\x00\x00", 12) +
                                              std::string("\x01\x01\x00\x03\x00\x00\x00\x01\x00\x07\x00\x00", 12));
  EXPECT_EQ(core::read_image_header(big_endian).width, 5u);
  EXPECT_EQ(core::read_image_header(big_endian).height, 7u);
}

TEST_F(LyingImages, TruncatedTiffAndPngAreRefused) {
  const std::string tiff = encoded(".tif", gradient(64, 64));
  const auto cut = write("cut.tif", tiff.substr(0, tiff.size() / 2));
  EXPECT_THAT(input_error([&] { core::load_mask(cut); }), HasSubstr(cut.string()));
  const auto header_only = write("header.tif", tiff.substr(0, 6));
  EXPECT_THAT(input_error([&] { core::load_mask(header_only); }), HasSubstr("no size in its header"));
  const auto png_ihdr_only = write("ihdr.png", png(8, 8, 8, 0, "").substr(0, 33));
  EXPECT_THAT(input_error([&] { core::load_mask(png_ihdr_only); }), HasSubstr("cannot decode image"));
}

// Found by the map_loader fuzzer: a BigTIFF whose first directory offset is 2^64 - 1 wrapped the
// bounds check (offset + width) and read before the buffer.
TEST_F(LyingImages, ADirectoryOffsetNearTwoToTheSixtyFourIsRefused) {
  std::string big_tiff("II\x2b\x00\x08\x00\x00\x00", 8);
  big_tiff += std::string(8, '\xff');  // the first IFD at 0xFFFFFFFFFFFFFFFF
  big_tiff += std::string(32, '\0');
  EXPECT_THROW(core::parse_image_header(big_tiff, "wrap.tif"), core::InputError);
  const auto file = write("wrap.tif", big_tiff);
  EXPECT_THAT(input_error([&] { core::load_mask(file); }), HasSubstr("no size in its header"));
}

TEST_F(LyingImages, DirectoriesLoopsAndUnreadableFilesAreNamed) {
  fs::create_directories(dir_ / "folder.png");
  EXPECT_THAT(input_error([&] { core::load_mask(dir_ / "folder.png"); }), HasSubstr("is a directory, not a file"));
  fs::create_symlink(dir_ / "b.png", dir_ / "a.png");
  fs::create_symlink(dir_ / "a.png", dir_ / "b.png");
  EXPECT_THAT(input_error([&] { core::load_probability_map(dir_ / "a.png"); }), HasSubstr("symbolic link loop"));
  EXPECT_THAT(input_error([&] { core::load_probability_map(dir_ / "a.npy"); }), HasSubstr("no such file"));
  const auto locked = write("locked.png", encoded(".png", gradient(4, 4)));
  fs::permissions(locked, fs::perms::none);
  if (::geteuid() != 0) {  // root reads every file
    EXPECT_THAT(input_error([&] { core::load_mask(locked); }), AllOf(HasSubstr("cannot open"), HasSubstr("ermission")));
  }
}

TEST_F(LyingImages, ATallMapIsRefusedByPlanNotAnInternalError) {
  // 3 x 100000: a 600-wide grid would be 600 x 20000000 cells (48 GB of workspace).
  cv::Mat tall(100000, 3, CV_8U, cv::Scalar(230));
  const auto p = dir_ / "tall.png";
  ASSERT_TRUE(cv::imwrite(p.string(), tall));
  const auto t0 = std::chrono::steady_clock::now();
  const auto r = testing::run_urabench("plan --prob " + p.string() + " --start 1,1 --goal 2,500");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_THAT(r.out, AllOf(HasSubstr("--grid 600: on a 3x100000 map the grid would be 20000000 cells high"),
                           HasSubstr("use a smaller --grid")));
  EXPECT_LT(seconds_since(t0), 20.0);
  // Sibling: a grid that fits the side limit is planned (3 x 15000 at its own size).
  const auto fits = dir_ / "fits.png";
  ASSERT_TRUE(cv::imwrite(fits.string(), cv::Mat(15000, 3, CV_8U, cv::Scalar(230))));
  const auto ok = testing::run_urabench("plan --prob " + fits.string() + " --grid 3 --start 1,1 --goal 1,50 --planner astar");
  EXPECT_EQ(ok.status, 0) << ok.out.substr(0, 500);
}

class Frames : public Scratch {};

TEST_F(Frames, AGridOfAnotherAspectRatioIsRefused) {
  EXPECT_THAT(input_error([] { core::require_grid_frame(1500, 1500, 600, 300, "mrd/test/x"); }),
              AllOf(HasSubstr("mrd/test/x: the planning grid 600x300 has another aspect ratio than the image (1500x1500)"),
                    HasSubstr("distort the map 2:1")));
  EXPECT_THAT(input_error([] { core::require_grid_frame(1000, 500, 100, 100, "w"); }), HasSubstr("2:1"));
  // Siblings accepted: the same shape, and the cell that rounding the height costs on a small grid.
  EXPECT_NO_THROW(core::require_grid_frame(1500, 1500, 600, 600, "a"));
  EXPECT_NO_THROW(core::require_grid_frame(1500, 1000, 600, 400, "b"));
  EXPECT_NO_THROW(core::require_grid_frame(1024, 1000, 8, 8, "c"));
  EXPECT_NO_THROW(core::require_grid_frame(3, 100000, 3, 100000, "d"));
}

TEST_F(Frames, AProblemCsvWithADistortingGridGivesErrorRecordsNamingBothSizes) {
  // The embedded synthetic scenes are square; a 600x300 grid would stretch them 2:1.
  const auto csv = write("problems.csv",
                         "dataset,split,image,problem,start_x,start_y,goal_x,goal_y,grid_width,grid_height,snap_distance\n"
                         "synthetic,test,synthetic-000,0,10,10,500,200,600,300,0\n"
                         "synthetic,test,synthetic-001,0,332,509,68,82,600,600,0\n");
  const auto config = write("e.toml", "[[datasets]]\nname = \"synthetic\"\nproblems = \"" + csv.string() +
                                          "\"\n[[planners]]\nname = \"astar\"\n");
  const auto out = dir_ / "out";
  const auto r = testing::run_urabench("run --quiet --config " + config.string() + " --out " + out.string());
  EXPECT_EQ(r.status, 1) << r.out;
  const auto records = analysis::read_records_jsonl((out / "records.jsonl").string());
  ASSERT_EQ(records.size(), 2u);
  for (const auto& rec : records) {
    if (rec.image == "synthetic-000") {
      EXPECT_THAT(rec.error, AllOf(HasSubstr("600x300"), HasSubstr("another aspect ratio"), HasSubstr("2:1")));
    } else {
      EXPECT_EQ(rec.error, "") << "the square problem of the other image runs";
    }
  }
}

TEST_F(Frames, PlanSaysWhenItResamples) {
  core::write_probability_png16(dir_ / "m.png", core::ProbabilityGrid(100, 100, 0.9f));
  const std::string prob = " --prob " + (dir_ / "m.png").string() + " --planner astar";
  // The example: goal 90,95 in the image's frame is another cell of the 600-wide grid.
  const auto resampled = testing::run_urabench("plan" + prob + " --start 1,1 --goal 90,95");
  EXPECT_EQ(resampled.status, 0) << resampled.out;
  EXPECT_THAT(resampled.out, AllOf(HasSubstr("is 100x100; planning on the 600x600 grid of --grid 600"),
                                   HasSubstr("--grid 100 plans in the image's own frame")));
  const auto native = testing::run_urabench("plan" + prob + " --grid 100 --start 1,1 --goal 90,95");
  EXPECT_EQ(native.status, 0) << native.out;
  EXPECT_THAT(native.out, ::testing::Not(HasSubstr("planning on the")));
}

}  // namespace
}  // namespace urabench::reliability
