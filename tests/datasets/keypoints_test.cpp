// Aerial keypoint discs against the dataset's derived/keypoints.tsv, and problems from them.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "shared_data.hpp"
#include "support/oracles.hpp"
#include "urabench/datasets/keypoints.hpp"
#include "urabench/datasets/scene.hpp"

namespace {

namespace ds = urabench::datasets;

struct TsvPoint {
  double x, y;
  int area;
};

// image -> kind -> points, from derived/keypoints.tsv (header: image kind index x y area_px ...).
std::map<std::string, std::map<std::string, std::vector<TsvPoint>>> read_tsv(const std::filesystem::path& p) {
  std::map<std::string, std::map<std::string, std::vector<TsvPoint>>> out;
  std::ifstream in(p);
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    std::istringstream row(line);
    std::string image, kind;
    int index = 0;
    TsvPoint t{};
    row >> image >> kind >> index >> t.x >> t.y >> t.area;
    out[image][kind].push_back(t);
  }
  return out;
}

TEST(Keypoints, CentroidsMatchTheDerivedTable) {
  URABENCH_REQUIRE_SHARED(root);
  const auto tsv = read_tsv(root / "aerial-offroad/derived/keypoints.tsv");
  ASSERT_EQ(tsv.size(), 8u);
  for (const auto& r : ds::list_split("aerial-offroad", "test", root)) {
    for (const std::string kind : {"reachable", "unreachable"}) {
      const auto found = ds::detect_keypoint_discs(ds::keypoints_path(r, kind));
      const auto& expected = tsv.at(r.label->filename().string()).at(kind);
      ASSERT_EQ(found.size(), expected.size()) << r.stem << " " << kind;
      ASSERT_EQ(found.size(), 12u);
      for (const auto& e : expected) {
        const auto nearest = std::min_element(found.begin(), found.end(), [&](auto& a, auto& b) {
          return std::hypot(a.x - e.x, a.y - e.y) < std::hypot(b.x - e.x, b.y - e.y);
        });
        EXPECT_LT(std::hypot(nearest->x - e.x, nearest->y - e.y), 0.5) << r.stem << " " << kind;
        EXPECT_NEAR(nearest->area, e.area, 4) << r.stem << " " << kind;
      }
    }
  }
}

TEST(Keypoints, ReachablePairsBecomeConnectedProblems) {
  URABENCH_REQUIRE_SHARED(root);
  for (const auto& r : ds::list_split("aerial-offroad", "test", root)) {
    const auto truth = ds::load_ground_truth(r, 600, 600);
    const auto points = ds::detect_keypoint_discs(ds::keypoints_path(r));
    const auto problems = ds::keypoint_problems(r, points, truth, 8, 1);
    EXPECT_EQ(problems.size(), 8u) << r.stem;
    std::map<urabench::core::Cell, urabench::testing::OracleResult> reach;
    for (const auto& p : problems) {
      EXPECT_EQ(truth[p.start], 1);
      EXPECT_EQ(truth[p.goal], 1);
      EXPECT_LE(p.snap_distance, 3.0) << r.stem;  // the discs sit on the label's traversable area
      auto it = reach.find(p.start);
      if (it == reach.end()) {
        it = reach.emplace(p.start, urabench::testing::dijkstra_oracle(
                                        600, 600, p.start.x, p.start.y, [&](int x, int y) { return truth[{x, y}] != 0; },
                                        [](int, int, int, int) { return 1.0; }))
                 .first;
      }
      EXPECT_TRUE(std::isfinite(it->second.distance[truth.index(p.goal)])) << r.stem;
    }
    const auto again = ds::keypoint_problems(r, points, truth, 8, 1);
    for (std::size_t i = 0; i < problems.size(); ++i) EXPECT_EQ(problems[i].start, again[i].start);
  }
}

}  // namespace
