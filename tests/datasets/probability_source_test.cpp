// Probability sources: the simulated model's calibration and determinism, the files source round
// trip, the ground-truth source, the model registry, and config errors.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <future>
#include <opencv2/imgproc.hpp>

#include "shared_data.hpp"
#include "urabench/core/error.hpp"
#include "urabench/core/map_io.hpp"
#include "urabench/core/npy.hpp"
#include "urabench/datasets/probability_source.hpp"
#include "urabench/datasets/scene.hpp"
#include "urabench/datasets/simulated_source.hpp"
#include "urabench/datasets/synthetic.hpp"

namespace {

namespace ds = urabench::datasets;
using nlohmann::json;
using ::testing::HasSubstr;

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const urabench::core::InputError& e) {
    return e.what();
  }
  return "(no error)";
}

// MRD test labels when the shared samples are here (the paper's data), else synthetic scenes.
std::vector<ds::ImageRecord> calibration_records() {
  if (const auto root = urabench::testing::shared_datasets()) {
    auto records = ds::list_split("mrd", "test", *root);
    std::vector<ds::ImageRecord> every_fourth;
    for (std::size_t i = 0; i < records.size(); i += 4) every_fourth.push_back(records[i]);
    return every_fourth;
  }
  return ds::list_synthetic(8);
}

TEST(SimulatedSource, AchievesTheTargetRecallAndIouAtThreshold05) {
  const ds::PerceptionErrorModel model;  // defaults: the paper's ensembles
  double recall = 0, iou = 0;
  const auto records = calibration_records();
  for (std::size_t i = 0; i < records.size(); ++i) {
    const auto truth = ds::load_ground_truth(records[i], 600, 600);
    const auto p = ds::simulate_perception(truth, model, 100 + i);
    const auto s = ds::score_prediction(p, truth);
    EXPECT_NEAR(s.recall, model.recall, 0.05) << records[i].stem;
    EXPECT_NEAR(s.mean_iou, model.iou, 0.05) << records[i].stem;
    EXPECT_LT(s.iou_traversable, s.recall);
    recall += s.recall / static_cast<double>(records.size());
    iou += s.mean_iou / static_cast<double>(records.size());
  }
  EXPECT_NEAR(recall, model.recall, 0.02);
  EXPECT_NEAR(iou, model.iou, 0.02);
}

// Thinning road edges instead of cutting discs hits the same targets and leaves the predicted road
// network in fewer pieces.
TEST(SimulatedSource, EdgeThinningKeepsTargetsAndConnectivity) {
  const auto truth = ds::load_ground_truth(ds::list_synthetic(1).front(), 600, 600);
  const auto pieces = [&](const urabench::core::ProbabilityGrid& p) {
    cv::Mat bin(p.height(), p.width(), CV_8U), labels;
    for (int y = 0; y < p.height(); ++y) {
      for (int x = 0; x < p.width(); ++x) bin.at<std::uint8_t>(y, x) = p[{x, y}] >= 0.5f ? 255 : 0;
    }
    return cv::connectedComponents(bin, labels, 8);
  };
  ds::PerceptionErrorModel discs, thin;
  thin.thin_fraction = 0.9;
  const auto pd = ds::simulate_perception(truth, discs, 9), pt = ds::simulate_perception(truth, thin, 9);
  const auto st = ds::score_prediction(pt, truth);
  EXPECT_NEAR(st.recall, thin.recall, 0.05);
  EXPECT_NEAR(st.mean_iou, thin.iou, 0.05);
  EXPECT_LT(pieces(pt), pieces(pd));
  EXPECT_THAT(error_of([] { ds::make_probability_source({{"type", "simulated"}, {"thin_fraction", 1.5}}); }),
              HasSubstr("thin_fraction"));
}

TEST(SimulatedSource, OtherTargetsAreHitToo) {
  const auto truth = ds::load_ground_truth(ds::list_synthetic(1).front(), 600, 600);
  for (const auto& [r, i] : {std::pair{0.35, 0.55}, std::pair{0.8, 0.7}}) {
    ds::PerceptionErrorModel m;
    m.recall = r;
    m.iou = i;
    const auto s = ds::score_prediction(ds::simulate_perception(truth, m, 5), truth);
    EXPECT_NEAR(s.recall, r, 0.04);
    EXPECT_NEAR(s.mean_iou, i, 0.04);
  }
}

TEST(SimulatedSource, DeterministicInRangeAndThreadSafe) {
  const auto truth = ds::load_ground_truth(ds::list_synthetic(3)[2], 300, 300);
  const ds::PerceptionErrorModel m;
  const auto a = ds::simulate_perception(truth, m, 42);
  EXPECT_EQ(a, ds::simulate_perception(truth, m, 42));
  EXPECT_NE(a, ds::simulate_perception(truth, m, 43));
  for (float v : a.values()) ASSERT_TRUE(v >= 0.0f && v <= 1.0f);
  const auto source = ds::make_probability_source({{"type", "simulated"}, {"preset", "paper"}});
  const auto record = ds::list_synthetic(3)[2];
  const auto reference = source->load(record, 300, 300, 42);
  EXPECT_EQ(reference.probability, a);
  EXPECT_EQ(reference.ground_truth, truth);
  EXPECT_THAT(reference.source, HasSubstr("simulated(recall=0.55"));
  std::vector<std::future<ds::SceneMaps>> futures;
  for (int t = 0; t < 4; ++t) futures.push_back(std::async(std::launch::async, [&] { return source->load(record, 300, 300, 42); }));
  for (auto& f : futures) EXPECT_EQ(f.get().probability, reference.probability);
}

TEST(SimulatedSource, ConfigIsValidated) {
  EXPECT_EQ(ds::make_probability_source({{"type", "simulated"}, {"recall", 0.6}})->parameters()["recall"], 0.6);
  EXPECT_THAT(error_of([] { ds::make_probability_source({{"type", "simulated"}, {"recal", 0.6}}); }),
              HasSubstr("unknown key 'recal'"));
  EXPECT_THAT(error_of([] { ds::make_probability_source({{"type", "simulated"}, {"recall", 1.5}}); }),
              HasSubstr("'recall' must be in [0, 1]"));
  EXPECT_THAT(error_of([] { ds::make_probability_source({{"type", "simulated"}, {"noise", "x"}}); }),
              HasSubstr("'noise' expected a number"));
}

// The options that the cpu-ensemble preset adds (all off in the paper preset).
TEST(SimulatedSource, RecallSpreadGivesEachImageItsOwnRecall) {
  const auto truth = ds::load_ground_truth(ds::list_synthetic(1).front(), 300, 300);
  ds::PerceptionErrorModel m;
  m.recall = 0.6;
  m.recall_spread = 0.15;
  double sum = 0, sum2 = 0;
  const int n = 24;
  for (int seed = 0; seed < n; ++seed) {
    const double r = ds::score_prediction(ds::simulate_perception(truth, m, seed), truth).recall;
    sum += r, sum2 += r * r;
  }
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(mean, 0.6, 0.07);
  EXPECT_GT(sd, 0.08);  // without the spread every seed lands within a few points of 0.6
  EXPECT_LT(sd, 0.25);
  m.recall_spread = 0;
  for (int seed = 0; seed < 4; ++seed) {
    EXPECT_NEAR(ds::score_prediction(ds::simulate_perception(truth, m, seed), truth).recall, 0.6, 0.04);
  }
}

TEST(SimulatedSource, ShallowMissesLieBetweenTheThresholdsAndPositiveConfidenceSetsRoadsM) {
  const auto truth = ds::load_ground_truth(ds::list_synthetic(1).front(), 300, 300);
  const auto missed_between = [&](const urabench::core::ProbabilityGrid& p) {
    std::size_t missed = 0, between = 0;
    for (std::size_t i = 0; i < truth.size(); ++i) {
      if (truth.at(i) && p.at(i) < 0.5f) ++missed, between += p.at(i) >= 0.3f;
    }
    return static_cast<double>(between) / static_cast<double>(std::max<std::size_t>(1, missed));
  };
  ds::PerceptionErrorModel deep, shallow;
  deep.noise = shallow.noise = 0;
  shallow.shallow_misses = 1.5;
  shallow.positive_confidence = 0.3;
  const auto pd = ds::simulate_perception(truth, deep, 4), ps = ds::simulate_perception(truth, shallow, 4);
  EXPECT_LT(missed_between(pd), 0.25);  // only the blurred edges of deep misses
  EXPECT_GT(missed_between(ps), 0.4);
  EXPECT_NEAR(ds::score_prediction(ps, truth).recall, shallow.recall, 0.05);  // the targets still hold
  float top = 0;
  for (float v : ps.values()) top = std::max(top, v);
  EXPECT_NEAR(top, 0.8f, 1e-6);  // 0.5 + positive_confidence, no noise
}

TEST(SimulatedSource, RadiusSpreadMakesMostBlobsSmallAndSomeLarge) {
  const auto truth = ds::load_ground_truth(ds::list_synthetic(1).front(), 400, 400);
  const auto blob_sizes = [&](const urabench::core::ProbabilityGrid& p) {
    cv::Mat fp(p.height(), p.width(), CV_8U), labels, stats, centroids;
    for (int y = 0; y < p.height(); ++y) {
      for (int x = 0; x < p.width(); ++x) fp.at<std::uint8_t>(y, x) = p[{x, y}] >= 0.5f && !truth[{x, y}];
    }
    const int n = cv::connectedComponentsWithStats(fp, labels, stats, centroids, 8);
    std::vector<int> sizes;
    for (int i = 1; i < n; ++i) sizes.push_back(stats.at<int>(i, cv::CC_STAT_AREA));
    std::sort(sizes.begin(), sizes.end());
    return sizes;
  };
  ds::PerceptionErrorModel uniform, spread;
  uniform.noise = spread.noise = 0;
  uniform.false_radius = spread.false_radius = 3;
  spread.radius_spread = 1.0;
  const auto u = blob_sizes(ds::simulate_perception(truth, uniform, 2));
  const auto s = blob_sizes(ds::simulate_perception(truth, spread, 2));
  ASSERT_GT(u.size(), 5u);
  ASSERT_GT(s.size(), 5u);
  const auto ratio = [](const std::vector<int>& v) { return double(v[v.size() * 9 / 10]) / double(v[v.size() / 2]); };
  EXPECT_GT(ratio(s), ratio(u));  // a heavier tail relative to the median
  EXPECT_GT(ratio(s), 3.0);
}

// Whether some cell of `from` and some cell of `to` lie in one 8-connected component of M >= 0.5.
bool joined_at_05(const urabench::core::ProbabilityGrid& p, const std::vector<urabench::core::Cell>& from,
                  const std::vector<urabench::core::Cell>& to) {
  cv::Mat bin(p.height(), p.width(), CV_8U), labels;
  for (int y = 0; y < p.height(); ++y) {
    for (int x = 0; x < p.width(); ++x) bin.at<std::uint8_t>(y, x) = p[{x, y}] >= 0.5f ? 255 : 0;
  }
  cv::connectedComponents(bin, labels, 8);
  for (const auto a : from) {
    for (const auto b : to) {
      const int la = labels.at<int>(a.y, a.x);
      if (la != 0 && la == labels.at<int>(b.y, b.x)) return true;
    }
  }
  return false;
}

// A through road across the map with short dead-end spurs off it: misses that avoid the through
// roads fall on the spurs, and the through road stays in one piece more often.
TEST(SimulatedSource, CentralRoadsKeepsTheThroughRoadAndMissesTheSpurs) {
  urabench::core::BinaryGrid truth(300, 300, 0);
  for (int x = 0; x < 300; ++x) truth[{x, 150}] = truth[{x, 151}] = 1;  // the through road, 2 cells wide
  for (int x = 10; x < 300; x += 20) {
    for (int y = 110; y < 150; ++y) truth[{x, y}] = truth[{x + 1, y}] = 1;  // a 40-cell spur above it
  }
  std::size_t trunk = 0, road = 0;
  for (std::size_t i = 0; i < truth.size(); ++i) road += truth.at(i), trunk += truth.at(i) && truth.cell(i).y >= 150;
  const auto trunk_share_of_misses = [&](const urabench::core::ProbabilityGrid& p) {
    std::size_t missed = 0, on_trunk = 0;
    for (std::size_t i = 0; i < truth.size(); ++i) {
      if (truth.at(i) && p.at(i) < 0.5f) ++missed, on_trunk += truth.cell(i).y >= 150;
    }
    return static_cast<double>(on_trunk) / static_cast<double>(std::max<std::size_t>(1, missed));
  };
  const auto trunk_connected = [&](const urabench::core::ProbabilityGrid& p) {
    return joined_at_05(p, {{0, 150}}, {{299, 150}});
  };
  ds::PerceptionErrorModel anywhere, central;
  anywhere.recall = central.recall = 0.8;
  anywhere.iou = central.iou = 0.8;
  anywhere.miss_radius = central.miss_radius = 2.0;
  anywhere.noise = central.noise = 0;
  central.central_roads = 20;
  double share_anywhere = 0, share_central = 0;
  int connected_anywhere = 0, connected_central = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const auto pa = ds::simulate_perception(truth, anywhere, seed), pc = ds::simulate_perception(truth, central, seed);
    share_anywhere += trunk_share_of_misses(pa) / 10;
    share_central += trunk_share_of_misses(pc) / 10;
    connected_anywhere += trunk_connected(pa);
    connected_central += trunk_connected(pc);
    EXPECT_NEAR(ds::score_prediction(pc, truth).recall, central.recall, 0.05);  // the targets still hold
  }
  // Misses anywhere land on the trunk in proportion to its share of the road cells.
  EXPECT_NEAR(share_anywhere, static_cast<double>(trunk) / static_cast<double>(road), 0.15);
  EXPECT_LT(share_central, share_anywhere / 3);
  EXPECT_GT(connected_central, connected_anywhere);
  EXPECT_GE(connected_central, 8);
  EXPECT_THAT(error_of([] { ds::make_probability_source({{"type", "simulated"}, {"central_roads", -1}}); }),
              HasSubstr("central_roads"));
}

// False positives beside the roads: every blob touches or nearly touches a road.
TEST(SimulatedSource, FringePositivesLieBesideTheRoads) {
  const auto truth = ds::load_ground_truth(ds::list_synthetic(1).front(), 400, 400);
  cv::Mat outside(truth.height(), truth.width(), CV_8U), distance;
  for (int y = 0; y < truth.height(); ++y) {
    for (int x = 0; x < truth.width(); ++x) outside.at<std::uint8_t>(y, x) = truth[{x, y}] ? 0 : 255;
  }
  cv::distanceTransform(outside, distance, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  const auto far_share = [&](const urabench::core::ProbabilityGrid& p) {
    std::size_t fp = 0, far = 0;
    for (int y = 0; y < p.height(); ++y) {
      for (int x = 0; x < p.width(); ++x) {
        if (p[{x, y}] < 0.5f || truth[{x, y}]) continue;
        ++fp;
        far += distance.at<float>(y, x) > 3.0f;  // a disc of radius <= 1.5 centred beside a road
      }
    }
    return static_cast<double>(far) / static_cast<double>(std::max<std::size_t>(1, fp));
  };
  ds::PerceptionErrorModel anywhere, beside;
  anywhere.noise = beside.noise = 0;
  anywhere.false_radius = beside.false_radius = 1.0;
  anywhere.recall = beside.recall = 0.7;
  anywhere.iou = beside.iou = 0.75;
  beside.fringe_positives = 1.0;
  const auto pa = ds::simulate_perception(truth, anywhere, 3), pb = ds::simulate_perception(truth, beside, 3);
  EXPECT_GT(far_share(pa), 0.5);
  EXPECT_EQ(far_share(pb), 0.0);
  const auto sb = ds::score_prediction(pb, truth);
  EXPECT_NEAR(sb.recall, beside.recall, 0.05);
  EXPECT_NEAR(sb.mean_iou, beside.iou, 0.05);
  EXPECT_THAT(error_of([] { ds::make_probability_source({{"type", "simulated"}, {"fringe_positives", 2}}); }),
              HasSubstr("fringe_positives"));
}

TEST(SimulatedSource, PresetsStartTheOverrides) {
  const auto paper = ds::make_probability_source({{"type", "simulated"}, {"preset", "paper"}})->parameters();
  EXPECT_EQ(paper, ds::to_json(ds::PerceptionErrorModel{}));
  const auto cpu = ds::make_probability_source({{"type", "simulated"}, {"preset", "cpu-ensemble"}})->parameters();
  EXPECT_EQ(cpu, ds::to_json(ds::cpu_ensemble_perception()));
  EXPECT_NE(cpu, paper);
  EXPECT_GT(ds::cpu_ensemble_perception().recall_spread, 0.0);
  const auto tuned =
      ds::make_probability_source({{"type", "simulated"}, {"preset", "cpu-ensemble"}, {"recall", 0.9}})->parameters();
  EXPECT_EQ(tuned["recall"], 0.9);
  EXPECT_EQ(tuned["miss_radius"], cpu["miss_radius"]);
  const auto third = ds::make_probability_source({{"type", "simulated"}, {"preset", "cpu-ensemble-3"}})->parameters();
  EXPECT_EQ(third, ds::to_json(ds::cpu_ensemble_3_perception()));
  EXPECT_EQ(third, ds::make_probability_source({{"type", "simulated"}})->parameters());  // the default
  EXPECT_NE(third, cpu);
  EXPECT_GT(third["central_roads"], 0.0);  // the options it adds are written only when used
  EXPECT_FALSE(cpu.contains("central_roads"));
  EXPECT_THAT(error_of([] { ds::make_probability_source({{"type", "simulated"}, {"preset", "gpu"}}); }),
              HasSubstr("unknown preset \"gpu\""));
}

// Misses taken one cell at a time dash a 2-cell road's centre line without cutting it.
TEST(SimulatedSource, PinholeMissesDashTheRoadWithoutCuttingIt) {
  urabench::core::BinaryGrid truth(200, 60, 0);
  for (int x = 0; x < 200; ++x) truth[{x, 30}] = truth[{x, 31}] = 1;
  const auto connected = [&](const urabench::core::ProbabilityGrid& p) {
    return joined_at_05(p, {{0, 30}, {0, 31}}, {{199, 30}, {199, 31}});
  };
  ds::PerceptionErrorModel discs, pinholes;
  discs.recall = pinholes.recall = 0.97;
  discs.iou = pinholes.iou = 0.95;
  discs.miss_radius = pinholes.miss_radius = 2.0;
  discs.noise = pinholes.noise = 0;
  discs.boundary_blur = pinholes.boundary_blur = 1;
  pinholes.pinhole_misses = 1.0;
  int cut_by_discs = 0, cut_by_pinholes = 0;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const auto pd = ds::simulate_perception(truth, discs, seed), pp = ds::simulate_perception(truth, pinholes, seed);
    cut_by_discs += !connected(pd);
    cut_by_pinholes += !connected(pp);
    EXPECT_NEAR(ds::score_prediction(pp, truth).recall, pinholes.recall, 0.02);
  }
  EXPECT_EQ(cut_by_discs, 5);  // 12 missed cells in discs of radius ~2 cut a 2-cell road
  EXPECT_LE(cut_by_pinholes, 1);  // single cells cut it only where two fall in one column (~0.2 a map)
  EXPECT_THAT(error_of([] { ds::make_probability_source({{"type", "simulated"}, {"pinhole_misses", 1.5}}); }),
              HasSubstr("pinhole_misses"));
  EXPECT_THAT(error_of([] { ds::make_probability_source({{"type", "simulated"}, {"false_radius_spread", -2}}); }),
              HasSubstr("false_radius_spread"));
}

TEST(FilesSource, NpyAndPngMapsRoundTrip) {
  urabench::testing::TempDir dir("files_source");
  const auto records = ds::list_synthetic(2);
  urabench::core::ProbabilityGrid m(600, 600);
  for (std::size_t i = 0; i < m.size(); ++i) m.at(i) = static_cast<float>((i * 7919) % 1000) / 999.0f;
  urabench::core::write_npy(dir.path() / "synthetic-000.npy", m);
  urabench::core::write_probability_png16(dir.path() / "synthetic-001.png", m);
  const auto source = ds::make_probability_source({{"type", "files"}, {"dir", dir.path().string()}});
  EXPECT_EQ(source->name(), "files");
  const auto from_npy = source->load(records[0], 600, 600, 0);
  EXPECT_EQ(from_npy.probability, m);
  EXPECT_EQ(from_npy.ground_truth, ds::load_ground_truth(records[0], 600, 600));
  EXPECT_THAT(from_npy.source, HasSubstr("synthetic-000.npy"));
  const auto from_png = source->load(records[1], 600, 600, 0);
  for (std::size_t i = 0; i < m.size(); ++i) ASSERT_NEAR(from_png.probability.at(i), m.at(i), 1.0 / 65535.0);
  const auto smaller = source->load(records[0], 300, 300, 0);
  EXPECT_EQ(smaller.probability, urabench::core::resample_probability(m, 300, 300));
  EXPECT_THAT(error_of([&] { source->load(ds::list_synthetic(3)[2], 600, 600, 0); }),
              HasSubstr("no map for image 'synthetic-002'"));
  urabench::core::write_npy(dir.path() / "synthetic-002.npy", urabench::core::ProbabilityGrid(600, 300, 0.5f));
  EXPECT_THAT(error_of([&] { source->load(ds::list_synthetic(3)[2], 600, 600, 0); }), HasSubstr("aspect ratios differ"));
  EXPECT_THAT(error_of([] { ds::make_probability_source({{"type", "files"}}); }), HasSubstr("'dir'"));
  EXPECT_THAT(error_of([] { ds::make_probability_source({{"type", "files"}, {"dir", "/nonexistent/x"}}); }),
              HasSubstr("not a directory"));
}

TEST(GroundTruthSource, MapIsTheMask) {
  const auto source = ds::make_probability_source({{"type", "ground-truth"}});
  const auto record = ds::list_synthetic(1).front();
  const auto maps = source->load(record, 200, 200, 0);
  for (std::size_t i = 0; i < maps.ground_truth.size(); ++i) {
    ASSERT_EQ(maps.probability.at(i), maps.ground_truth.at(i) ? 1.0f : 0.0f);
  }
  EXPECT_EQ(maps.source, "ground-truth");
}

class FakeModel final : public ds::ProbabilitySource {
 public:
  std::string name() const override { return "model"; }
  json parameters() const override { return {{"fake", true}}; }
  ds::SceneMaps load(const ds::ImageRecord&, int w, int h, std::uint64_t) const override {
    return {urabench::core::ProbabilityGrid(w, h, 0.25f), urabench::core::BinaryGrid(w, h, 0), "model:fake"};
  }
};

TEST(ProbabilitySourceRegistry, ModelNeedsARegisteredModule) {
  EXPECT_THAT(error_of([] { ds::make_probability_source({{"type", "model"}}); }),
              HasSubstr("this build has no segmentation module (configure with URABENCH_WITH_TORCH=ON)"));
  EXPECT_THAT(error_of([] { ds::make_probability_source({{"type", "magic"}}); }),
              HasSubstr("unknown probability source type 'magic' (known: files, ground-truth, simulated"));
  EXPECT_THAT(error_of([] { ds::make_probability_source({{"kind", "model"}}); }), HasSubstr("expected {\"type\""));
  EXPECT_THROW(ds::register_probability_source("files", nullptr), std::logic_error);
  ds::register_probability_source("model", [](const json&) { return std::make_unique<FakeModel>(); });
  const auto model = ds::make_probability_source({{"type", "model"}, {"checkpoint", "x.pt"}});
  EXPECT_EQ(model->name(), "model");
  EXPECT_EQ(model->load(ds::list_synthetic(1).front(), 10, 10, 0).source, "model:fake");
  const auto types = ds::probability_source_types();
  EXPECT_NE(std::find(types.begin(), types.end(), "model"), types.end());
}

}  // namespace
