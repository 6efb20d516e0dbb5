// Dataset listing in the published layouts, data_root(), and loading maps of one record.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <stdlib.h>

#include <fstream>
#include <opencv2/imgcodecs.hpp>

#include "shared_data.hpp"
#include "urabench/core/error.hpp"
#include "urabench/core/map_io.hpp"
#include "urabench/datasets/dataset.hpp"
#include "urabench/datasets/scene.hpp"

namespace {

namespace fs = std::filesystem;
namespace ds = urabench::datasets;
using urabench::core::InputError;
using urabench::testing::TempDir;
using ::testing::HasSubstr;

void touch(const fs::path& p) {
  fs::create_directories(p.parent_path());
  std::ofstream(p) << "x";
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(SharedListing, MrdTestHas49LabelsAnd48Images) {
  URABENCH_REQUIRE_SHARED(root);
  const auto records = ds::list_split("mrd", "test", root);
  ASSERT_EQ(records.size(), 49u);
  int with_image = 0;
  for (const auto& r : records) {
    EXPECT_TRUE(r.label.has_value()) << r.stem;
    with_image += r.image.has_value();
    EXPECT_EQ(r.dataset, "mrd");
    EXPECT_EQ(r.split, "test");
  }
  EXPECT_EQ(with_image, 48);
  EXPECT_TRUE(std::is_sorted(records.begin(), records.end(), [](auto& a, auto& b) { return a.stem < b.stem; }));
  EXPECT_EQ(records.front().stem, "10378780_15");
  const auto label_only = std::find_if(records.begin(), records.end(), [](auto& r) { return !r.image; });
  EXPECT_EQ(label_only->stem, "18178780_15");
}

TEST(SharedListing, MrdTrainResolvesJpegImagesAndPngLabels) {
  URABENCH_REQUIRE_SHARED(root);
  const auto records = ds::list_split("mrd", "train", root);
  ASSERT_EQ(records.size(), 56u);  // SOURCES.md: 4 PNG + 52 JPEG images, PNG labels
  int png = 0, jpg = 0;
  for (const auto& r : records) {
    ASSERT_TRUE(r.image && r.label) << r.stem;
    (r.image->extension() == ".png" ? png : jpg) += 1;
    EXPECT_EQ(r.label->extension(), ".png");
  }
  EXPECT_EQ(png, 4);
  EXPECT_EQ(jpg, 52);
}

TEST(SharedListing, DeepGlobeTrainHasFourPairsAndMissingSplitsAreClear) {
  URABENCH_REQUIRE_SHARED(root);
  const auto records = ds::list_split("deepglobe", "train", root);
  ASSERT_EQ(records.size(), 4u);
  const std::vector<std::string> ids{"104", "113", "343", "388"};
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(records[i].stem, ids[i]);
    ASSERT_TRUE(records[i].image && records[i].label);
    EXPECT_EQ(records[i].image->filename(), ids[i] + "_sat.jpg");
    EXPECT_EQ(records[i].label->filename(), ids[i] + "_mask.png");
  }
  EXPECT_THAT(error_of([&] { ds::list_split("deepglobe", "valid", root); }), HasSubstr("'valid' not found"));
  EXPECT_THAT(error_of([&] { ds::list_split("mrd", "val", root); }), HasSubstr("png/val_labels"));
}

TEST(SharedListing, GenericFolderSets) {
  URABENCH_REQUIRE_SHARED(root);
  const auto aerial = ds::list_split("aerial-offroad", "test", root);
  ASSERT_EQ(aerial.size(), 8u);
  for (const auto& r : aerial) {
    ASSERT_TRUE(r.image && r.label) << r.stem;
    EXPECT_EQ(r.label->parent_path().filename(), "labels");
  }
  EXPECT_EQ(aerial.front().stem, "aerial01");
  const auto rural = ds::list_split("rural-roads", "test", root);
  ASSERT_EQ(rural.size(), 4u);
  for (const auto& r : rural) EXPECT_EQ(r.label->parent_path().filename(), "masks");
  for (const auto& name : ds::known_datasets()) EXPECT_TRUE(ds::dataset_present(name, root)) << name;
}

TEST(SharedListing, GroundTruthOfA1024ImageWithA1500LabelComesOnTheGrid) {
  URABENCH_REQUIRE_SHARED(root);
  const auto records = ds::list_split("mrd", "test", root);
  const auto& r = records.front();
  EXPECT_EQ(ds::image_dimensions(*r.image), (std::pair{1024, 1024}));
  EXPECT_EQ(ds::native_size(r), (std::pair{1500, 1500}));
  EXPECT_EQ(ds::planning_grid_size(r, 600), (std::pair{600, 600}));
  const auto gt = ds::load_ground_truth(r, 600, 600);
  EXPECT_EQ(gt.width(), 600);
  const auto reference = urabench::core::resample_mask(urabench::core::load_mask(*r.label), 600, 600);
  EXPECT_EQ(gt, reference);
  const auto rural = ds::list_split("rural-roads", "test", root);
  EXPECT_EQ(ds::image_dimensions(*rural.front().image), (std::pair{512, 512}));
}

TEST(Listing, MrdTiffLayoutAndLabelOnlyEntries) {
  TempDir dir("mrd_layout");
  touch(dir.path() / "mrd/tiff/test/a.tiff");
  touch(dir.path() / "mrd/tiff/test/b.tiff");
  touch(dir.path() / "mrd/tiff/test_labels/a.tif");
  touch(dir.path() / "mrd/tiff/test_labels/c.tif");
  touch(dir.path() / "mrd/tiff/test_labels/notes.txt");
  const auto r = ds::list_split("mrd", "test", dir.path());
  ASSERT_EQ(r.size(), 3u);
  EXPECT_TRUE(r[0].image && r[0].label);
  EXPECT_TRUE(r[1].image && !r[1].label);
  EXPECT_TRUE(!r[2].image && r[2].label);
  EXPECT_EQ(r[2].stem, "c");
}

TEST(Listing, PngWinsOverJpegForTheSameStem) {
  TempDir dir("ext_order");
  touch(dir.path() / "mrd/png/train/s.jpg");
  touch(dir.path() / "mrd/png/train/s.png");
  touch(dir.path() / "mrd/png/train/t.jpg");
  const auto r = ds::list_split("mrd", "train", dir.path());
  ASSERT_EQ(r.size(), 2u);
  EXPECT_EQ(r[0].image->filename(), "s.png");
  EXPECT_EQ(r[1].image->filename(), "t.jpg");
}

TEST(Listing, DeepGlobeUnlabelledSplitAndGenericLabelsFolder) {
  TempDir dir("dg_layout");
  touch(dir.path() / "deepglobe/valid/7_sat.jpg");
  touch(dir.path() / "deepglobe/valid/8_sat.jpg");
  const auto valid = ds::list_split("deepglobe", "valid", dir.path());
  ASSERT_EQ(valid.size(), 2u);
  EXPECT_FALSE(valid[0].label.has_value());
  EXPECT_EQ(valid[1].stem, "8");
  touch(dir.path() / "mine/images/x.png");
  touch(dir.path() / "mine/labels/x.png");
  touch(dir.path() / "mine/labels/y.jpg");
  const auto mine = ds::list_split("mine", "test", dir.path());
  ASSERT_EQ(mine.size(), 2u);
  EXPECT_EQ(mine[0].dataset, "mine");
  EXPECT_TRUE(mine[0].image && mine[0].label);
  EXPECT_FALSE(mine[1].image.has_value());
  touch(dir.path() / "split/train/images/z.png");
  EXPECT_EQ(ds::list_image_folder(dir.path() / "split", "split", "train").size(), 1u);
}

TEST(Listing, MissingDatasetsAndSplitsAreClearErrors) {
  TempDir dir("missing");
  EXPECT_FALSE(ds::dataset_present("mrd", dir.path()));
  EXPECT_FALSE(ds::dataset_present("nothing", dir.path()));
  EXPECT_TRUE(ds::dataset_present("synthetic", dir.path()));
  EXPECT_THAT(error_of([&] { ds::list_split("mrd", "test", dir.path()); }), HasSubstr("dataset 'mrd' not found"));
  touch(dir.path() / "mrd/png/test/a.png");
  EXPECT_THAT(error_of([&] { ds::list_split("mrd", "bogus", dir.path()); }), HasSubstr("splits: train, val, test"));
  EXPECT_THAT(error_of([&] { ds::list_split("synthetic", "train", dir.path()); }), HasSubstr("unknown split"));
  EXPECT_EQ(ds::list_split("synthetic", "test", dir.path()).size(), 12u);
}

TEST(Listing, DataRootOrder) {
  TempDir dir("root");
  EXPECT_EQ(ds::data_root(dir.path()), dir.path());
  EXPECT_THAT(error_of([&] { ds::data_root(dir.path() / "nope"); }), HasSubstr("no such directory"));
  ::setenv("URABENCH_DATA", dir.path().c_str(), 1);
  EXPECT_EQ(ds::data_root(), dir.path());
  ::setenv("URABENCH_DATA", (dir.path() / "nope").c_str(), 1);
  EXPECT_THAT(error_of([&] { ds::data_root(); }), HasSubstr("URABENCH_DATA"));
  ::unsetenv("URABENCH_DATA");
  if (urabench::testing::shared_datasets()) {
    const auto found = ds::data_root();
    ASSERT_TRUE(found.has_value());
    EXPECT_TRUE(fs::equivalent(*found, *urabench::testing::shared_datasets()));
  }
}

TEST(Scene, AspectMismatchAndMissingLabelAreErrors) {
  TempDir dir("aspect");
  fs::create_directories(dir.path() / "images");
  fs::create_directories(dir.path() / "masks");
  cv::imwrite((dir.path() / "images/a.png").string(), cv::Mat(50, 100, CV_8UC3, cv::Scalar(1, 2, 3)));
  cv::imwrite((dir.path() / "masks/a.png").string(), cv::Mat(100, 100, CV_8U, cv::Scalar(255)));
  cv::imwrite((dir.path() / "images/b.jpg").string(), cv::Mat(23, 37, CV_8UC3, cv::Scalar(9, 9, 9)));
  const auto r = ds::list_image_folder(dir.path(), "tmp");
  ASSERT_EQ(r.size(), 2u);
  EXPECT_THAT(error_of([&] { ds::load_ground_truth(r[0], 10, 10); }), HasSubstr("aspect ratios differ"));
  EXPECT_THAT(error_of([&] { ds::load_ground_truth(r[1], 10, 10); }), HasSubstr("no ground-truth label"));
  EXPECT_EQ(ds::image_dimensions(*r[0].image), (std::pair{100, 50}));
  EXPECT_EQ(ds::image_dimensions(*r[1].image), (std::pair{37, 23}));
  EXPECT_EQ(ds::load_image(r[1]).cols, 37);
}

}  // namespace
