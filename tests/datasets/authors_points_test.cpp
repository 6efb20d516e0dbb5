// Importing the URA* authors' start/goal points onto the MRD test labels.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <set>

#include "shared_data.hpp"
#include "urabench/core/error.hpp"
#include "urabench/datasets/authors_points.hpp"
#include "urabench/datasets/scene.hpp"

namespace {

namespace ds = urabench::datasets;
using ::testing::HasSubstr;

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const urabench::core::InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(AuthorsPoints, ParsesTheAuthorsFormatAndRejectsBadLines) {
  urabench::testing::TempDir dir("authors_points");
  const auto file = dir.path() / "p.csv";
  std::ofstream(file) << "sample_pred_0.png \"(68, 43)\" \"(185, 271)\"\r\n\nsample_pred_12.png \"(1,2)\" \"( 3 , 4 )\"\n";
  const auto points = ds::read_authors_points(file);
  ASSERT_EQ(points.size(), 2u);
  EXPECT_EQ(points[0].prediction_index, 0);
  EXPECT_EQ(points[0].start, (urabench::core::Cell{68, 43}));
  EXPECT_EQ(points[0].goal, (urabench::core::Cell{185, 271}));
  EXPECT_EQ(points[1].prediction_index, 12);
  EXPECT_EQ(points[1].goal, (urabench::core::Cell{3, 4}));
  EXPECT_EQ(points[1].line, 3);
  const auto bad = [&](const std::string& text) {
    std::ofstream(file) << text;
    return error_of([&] { ds::read_authors_points(file); });
  };
  EXPECT_THAT(bad("sample_pred_0.png \"(1, 2)\"\n"), HasSubstr(file.string() + ":1: expected `sample_pred_N.png"));
  EXPECT_THAT(bad("sample_pred_0.png \"(1, 2)\" \"(600, 2)\"\n"), HasSubstr(":1: point (600, 2) is outside the 600x600 grid"));
  EXPECT_THAT(bad("sample_pred_1.png \"(1, 2)\" \"(3, 2)\"\nsample_pred_1.png \"(1, 2)\" \"(3, 2)\"\n"),
              HasSubstr(":2: sample_pred_1 already given on line 1"));
  EXPECT_THROW(ds::read_authors_points(dir.path() / "none.csv"), urabench::core::InputError);
}

TEST(AuthorsPoints, MrdImportSnapsAll49ProblemsByAFewCells) {
  URABENCH_REQUIRE_SHARED(root);
  const auto points = ds::read_authors_points(root / "reference-points/updated_mass_points.csv");
  ASSERT_EQ(points.size(), 49u);
  const auto records = ds::list_split("mrd", "test", root);
  const auto imported = ds::import_authors_points(points, records);
  ASSERT_EQ(imported.problems.size(), 49u);
  ASSERT_EQ(imported.snaps.size(), 98u);
  // PAPER-FACTS.md section 2: every point within 6 cells of a road, median 2.
  EXPECT_LE(imported.max_snap(), 6.0);
  EXPECT_LE(imported.median_snap(), 3.0);
  std::set<std::string> images;
  for (const auto& p : imported.problems) {
    images.insert(p.image);
    EXPECT_EQ(p.id, 0);
    const auto record = std::find_if(records.begin(), records.end(), [&](auto& r) { return r.stem == p.image; });
    const auto truth = ds::load_ground_truth(*record, 600, 600);
    EXPECT_EQ(truth[p.start], 1) << p.image;
    EXPECT_EQ(truth[p.goal], 1) << p.image;
  }
  EXPECT_EQ(images.size(), 49u);
  // sample_pred_0 is the first test image in sorted order.
  const auto first = std::find_if(points.begin(), points.end(), [](auto& p) { return p.prediction_index == 0; });
  const auto& p0 = imported.problems.front();
  EXPECT_EQ(p0.image, records.front().stem);
  EXPECT_LE(std::hypot(p0.start.x - first->start.x, p0.start.y - first->start.y), p0.snap_distance + 1e-9);
}

TEST(AuthorsPoints, OtherDatasetsAreRefused) {
  URABENCH_REQUIRE_SHARED(root);
  const auto deepglobe = ds::read_authors_points(root / "reference-points/deepglobepoints.csv");
  EXPECT_THAT(error_of([&] { ds::import_authors_points(deepglobe, ds::list_split("deepglobe", "train", root)); }),
              HasSubstr("only be mapped to the MRD test split"));
  EXPECT_THAT(error_of([&] { ds::import_authors_points(deepglobe, ds::list_split("mrd", "test", root)); }),
              HasSubstr("has no MRD test image"));
  // CAVS indices fit in 0..48, but its points lie nowhere near the MRD roads: the snap limit refuses them.
  const auto cavs = ds::read_authors_points(root / "reference-points/cavs_points.csv");
  EXPECT_THAT(error_of([&] { ds::import_authors_points(cavs, ds::list_split("mrd", "test", root)); }),
              HasSubstr("the points do not match this image"));
}

}  // namespace
