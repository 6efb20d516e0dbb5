// The seeded perception-error model behind the `simulated` probability source (see the header).
#include "urabench/datasets/simulated_source.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "json_config.hpp"
#include "random.hpp"

namespace urabench::datasets {
namespace {

using detail::SplitMix64;

struct Confusion {
  double tp = 0, fn = 0, fp = 0, tn = 0;
};

double ratio_or_one(double num, double den) { return den > 0.0 ? num / den : 1.0; }

double mean_iou(const Confusion& c) {
  return 0.5 * (ratio_or_one(c.tp, c.tp + c.fn + c.fp) + ratio_or_one(c.tn, c.tn + c.fn + c.fp));
}

// Calls visit(index) for the cells of a disc of radius r around c, row by row; stops when visit
// returns false.
template <class Visit>
bool for_disc(const core::BinaryGrid& g, core::Cell c, double r, Visit&& visit) {
  const int R = static_cast<int>(std::ceil(r));
  for (int dy = -R; dy <= R; ++dy) {
    for (int dx = -R; dx <= R; ++dx) {
      const core::Cell n{c.x + dx, c.y + dy};
      if (dx * dx + dy * dy > r * r || !g.contains(n)) continue;
      if (!visit(g.index(n))) return false;
    }
  }
  return true;
}

// Moves `target` cells of class `from_truth` to the other predicted class, in random discs
// centred on cells of that class (missed road segments, or false-positive blobs); returns how many
// moved (fewer where the centres run out).
// When `depth` is given, each disc's cells get one factor drawn from U(1 - shallow, 1) by
// `depth_rng` (a stream of its own, so the discs are the same with or without it).
std::size_t flip_discs(std::vector<std::uint8_t>& pred, const core::BinaryGrid& truth,
                       const std::vector<std::size_t>& centres, std::size_t target, double radius,
                       std::uint8_t from_truth, SplitMix64& rng, double radius_spread,
                       std::vector<float>* depth = nullptr, double shallow = 0.0, SplitMix64* depth_rng = nullptr,
                       const std::vector<float>* keep = nullptr, SplitMix64* keep_rng = nullptr) {
  if (centres.empty()) return 0;
  const std::uint8_t correct = from_truth;  // a cell still predicted as its true class
  std::size_t flipped = 0;
  for (int stall = 0; flipped < target && stall < 100000;) {
    const std::size_t centre = centres[rng.below(centres.size())];
    if (pred[centre] != correct || (keep && keep_rng->uniform() >= (*keep)[centre])) {
      ++stall;
      continue;
    }
    const float factor = depth ? static_cast<float>(std::max(0.1, depth_rng->uniform(1.0 - shallow, 1.0))) : 1.0f;
    const double scale = radius_spread > 0.0 ? std::exp(radius_spread * rng.normal()) : rng.uniform(0.5, 1.5);
    for_disc(truth, truth.cell(centre), std::min(radius * scale, 200.0), [&](std::size_t i) {
      // A disc stops at a road much busier than its centre's: a missed side road leaves the through
      // road it joins.
      const bool busier = keep && (*keep)[i] < 0.5f * (*keep)[centre];
      if (truth.at(i) == from_truth && pred[i] == correct && !busier) {
        pred[i] = static_cast<std::uint8_t>(1 - correct);
        if (depth) (*depth)[i] = factor;
        ++flipped;
      }
      return flipped < target;
    });
  }
  return flipped;
}

// Per cell, the probability that a missed disc centred there is kept: exp(-strength * use), where
// use counts the sampled shortest 8-connected road paths passing within a cell of it, scaled to 1
// at the most used cell. The paths run from 8 road cells to 16 road cells each (within one
// component), every other endpoint drawn from the road cells on the map's border where there are
// any: a road that leaves the tile goes on beyond it, so its end is a through road's, not a
// dead end's.
std::vector<float> miss_keep_probability(const core::BinaryGrid& truth, const std::vector<std::size_t>& traversable,
                                         double strength, SplitMix64& rng) {
  constexpr int kSources = 8, kTargetsPerSource = 16;
  constexpr std::int64_t kUnseen = -2, kRoot = -1;
  const int w = truth.width(), h = truth.height();
  cv::Mat use(h, w, CV_32F, cv::Scalar(0.0));
  std::vector<std::int64_t> parent(truth.size());
  std::vector<std::size_t> queue;
  queue.reserve(traversable.size());
  std::vector<std::size_t> border;
  for (const std::size_t i : traversable) {
    const core::Cell c = truth.cell(i);
    if (c.x == 0 || c.y == 0 || c.x == w - 1 || c.y == h - 1) border.push_back(i);
  }
  std::uint64_t draws = 0;
  const auto endpoint = [&] {
    const auto& from = !border.empty() && draws++ % 2 == 0 ? border : traversable;
    return from[rng.below(from.size())];
  };
  for (int k = 0; k < kSources && !traversable.empty(); ++k) {
    const std::size_t source = endpoint();
    std::fill(parent.begin(), parent.end(), kUnseen);
    parent[source] = kRoot;
    queue.assign(1, source);
    for (std::size_t q = 0; q < queue.size(); ++q) {
      const core::Cell c = truth.cell(queue[q]);
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          const core::Cell n{c.x + dx, c.y + dy};
          if ((dx == 0 && dy == 0) || !truth.contains(n) || !truth[n]) continue;
          const std::size_t i = truth.index(n);
          if (parent[i] != kUnseen) continue;
          parent[i] = static_cast<std::int64_t>(queue[q]);
          queue.push_back(i);
        }
      }
    }
    for (int t = 0; t < kTargetsPerSource; ++t) {
      const std::size_t target = endpoint();
      if (parent[target] == kUnseen) continue;  // another component
      for (auto i = static_cast<std::int64_t>(target); i != kRoot; i = parent[static_cast<std::size_t>(i)]) {
        const core::Cell c = truth.cell(static_cast<std::size_t>(i));
        use.at<float>(c.y, c.x) += 1.0f;
      }
    }
  }
  cv::dilate(use, use, cv::Mat::ones(3, 3, CV_8U));  // over the road's width
  double most = 0.0;
  cv::minMaxLoc(use, nullptr, &most);
  std::vector<float> keep(truth.size(), 1.0f);
  if (most <= 0.0) return keep;
  for (std::size_t i = 0; i < truth.size(); ++i) {
    const core::Cell c = truth.cell(i);
    keep[i] = static_cast<float>(std::exp(-strength * use.at<float>(c.y, c.x) / most));
  }
  return keep;
}

// The background cells next to (8-connected) a traversable cell, in index order.
std::vector<std::size_t> road_fringe(const core::BinaryGrid& truth) {
  cv::Mat road(truth.height(), truth.width(), CV_8U, const_cast<std::uint8_t*>(truth.values().data())), near;
  cv::dilate(road != 0, near, cv::Mat::ones(3, 3, CV_8U), cv::Point(-1, -1), 1, cv::BORDER_CONSTANT, 0);
  std::vector<std::size_t> fringe;
  for (std::size_t i = 0; i < truth.size(); ++i) {
    if (!truth.at(i) && near.data[i]) fringe.push_back(i);
  }
  return fringe;
}

// Moves up to `target` traversable cells to the predicted background, those nearest the edge of
// the traversable class first (random order among equal distances): thinner roads, same network.
void thin_edges(std::vector<std::uint8_t>& pred, const core::BinaryGrid& truth, std::size_t target, SplitMix64& rng) {
  if (target == 0) return;
  cv::Mat inside(truth.height(), truth.width(), CV_8U), distance;
  for (int y = 0; y < truth.height(); ++y) {
    for (int x = 0; x < truth.width(); ++x) inside.at<std::uint8_t>(y, x) = truth[{x, y}] ? 255 : 0;
  }
  cv::distanceTransform(inside, distance, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  std::vector<std::pair<float, std::size_t>> order;
  for (std::size_t i = 0; i < truth.size(); ++i) {
    if (truth.at(i) && pred[i]) {
      const core::Cell c = truth.cell(i);
      order.push_back({distance.at<float>(c.y, c.x) + static_cast<float>(rng.uniform(0.0, 0.5)), i});
    }
  }
  std::sort(order.begin(), order.end());
  for (std::size_t k = 0; k < std::min(target, order.size()); ++k) pred[order[k].second] = 0;
}

// The false-positive count at which the mean IoU falls to the target (it falls monotonically).
std::size_t false_positives_for(double target, double tp, double fn, double background) {
  const auto iou_at = [&](double fp) { return mean_iou({tp, fn, fp, background - fp}); };
  if (iou_at(0.0) <= target) return 0;
  auto lo = std::size_t{0}, hi = static_cast<std::size_t>(background);
  if (iou_at(static_cast<double>(hi)) >= target) return hi;
  while (hi - lo > 1) {
    const std::size_t mid = lo + (hi - lo) / 2;
    (iou_at(static_cast<double>(mid)) > target ? lo : hi) = mid;
  }
  return hi;
}

// Probability from the predicted classes: 0.5 +- confidence, ramping over `blur` cells from each
// predicted edge, plus the noise field.
// `depth`: per cell, the factor of `confidence` (1 but in shallow missed discs); empty means 1 everywhere.
core::ProbabilityGrid soften(const std::vector<std::uint8_t>& pred, int w, int h, const PerceptionErrorModel& m,
                             const cv::Mat& noise, const std::vector<float>& depth) {
  cv::Mat inside(h, w, CV_8U), outside(h, w, CV_8U);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const bool p = pred[static_cast<std::size_t>(y) * w + x] != 0;
      inside.at<std::uint8_t>(y, x) = p ? 255 : 0;
      outside.at<std::uint8_t>(y, x) = p ? 0 : 255;
    }
  }
  cv::Mat d_in, d_out;
  cv::distanceTransform(inside, d_in, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  cv::distanceTransform(outside, d_out, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  core::ProbabilityGrid out(w, h);
  const double blur = std::max(1.0, m.boundary_blur);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const bool p = inside.at<std::uint8_t>(y, x) != 0;
      const double d = p ? d_in.at<float>(y, x) : d_out.at<float>(y, x);
      const double confidence = p && m.positive_confidence > 0.0
                                    ? m.positive_confidence
                                    : depth.empty() ? m.confidence
                                                    : m.confidence * depth[static_cast<std::size_t>(y) * w + x];
      const double signed_conf = (p ? 1.0 : -1.0) * confidence * std::min(1.0, d / blur);
      const double v = 0.5 + signed_conf + noise.at<float>(y, x);
      out[{x, y}] = static_cast<float>(std::clamp(v, 0.0, 1.0));
    }
  }
  return out;
}

cv::Mat noise_field(int w, int h, const PerceptionErrorModel& m, SplitMix64& rng) {
  cv::Mat n(h, w, CV_32F);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) n.at<float>(y, x) = static_cast<float>(rng.normal());
  }
  if (m.noise <= 0.0) return cv::Mat(h, w, CV_32F, cv::Scalar(0.0));
  if (m.noise_scale >= 0.5) cv::GaussianBlur(n, n, cv::Size(0, 0), m.noise_scale, m.noise_scale, cv::BORDER_REFLECT);
  cv::Scalar mean, sd;
  cv::meanStdDev(n, mean, sd);
  n = (n - mean[0]) * (m.noise / std::max(1e-12, sd[0]));
  return n;
}

}  // namespace

PerceptionErrorModel cpu_ensemble_perception() {
  PerceptionErrorModel m;
  // Searched by hand over ~30 settings with `urabench maps results/mrd-model --source ...`
  // (docs/datasets.md, "Presets"; results/simulated-calibration.md).
  m.recall = 0.67;  // the per-image spread lifts the mean recall to ~0.72
  m.recall_spread = 0.3;
  m.iou = 0.654;
  m.thin_fraction = 0.0;
  m.miss_radius = 2.0;
  m.false_radius = 1.1;
  m.radius_spread = 1.0;
  m.shallow_misses = 1.8;
  m.confidence = 0.48;
  m.positive_confidence = 0.32;
  m.boundary_blur = 1.0;
  m.noise = 0.02;
  return m;
}

PerceptionErrorModel cpu_ensemble_3_perception() {
  PerceptionErrorModel m;
  // Searched by hand over ~30 settings with `urabench maps results/mrd-model-third-recipe --source
  // ...` (results/simulated-calibration.md, "The third recipe's maps").
  m.recall = 0.70;  // the per-image spread lifts the mean recall to ~0.75
  m.recall_spread = 0.3;
  m.iou = 0.78;     // the fixed-point loop ends near 0.756
  m.miss_radius = 3.0;
  m.radius_spread = 1.0;
  m.pinhole_misses = 0.04;
  m.central_roads = 12;
  m.shallow_misses = 0.7;
  m.false_radius = 1.0;
  m.false_radius_spread = 0.6;
  m.fringe_positives = 0.7;
  m.confidence = 0.49;
  m.positive_confidence = 0.32;
  m.boundary_blur = 1.0;
  m.noise = 0.02;
  return m;
}

PerceptionErrorModel perception_model_from_json(const nlohmann::json& config) {
  const std::string what = "probability source 'simulated'";
  detail::require_known_keys(config, {"preset", "recall", "recall_spread", "iou", "thin_fraction", "miss_radius", "false_radius", "shallow_misses", "radius_spread", "boundary_blur", "confidence", "positive_confidence",
                                      "noise", "noise_scale", "calibration_passes", "central_roads", "fringe_positives",
                                      "false_radius_spread", "pinhole_misses"},
                             what);
  PerceptionErrorModel m = cpu_ensemble_3_perception();
  if (config.contains("preset")) {
    const auto& preset = config.at("preset");
    if (preset == "paper") {
      m = PerceptionErrorModel{};
    } else if (preset == "cpu-ensemble") {
      m = cpu_ensemble_perception();
    } else if (preset != "cpu-ensemble-3") {
      throw core::InputError(fmt::format(
          "{}: unknown preset {} (expected \"cpu-ensemble\", \"cpu-ensemble-3\" or \"paper\")", what, preset.dump()));
    }
  }
  // Radii and scales in cells; calibration_passes bounds a loop over the whole image.
  detail::read_number(config, "recall", m.recall, core::closed(0.0, 1.0), what);
  detail::read_number(config, "recall_spread", m.recall_spread, core::closed(0.0, 1.0), what);
  detail::read_number(config, "iou", m.iou, core::closed(0.0, 1.0), what);
  detail::read_number(config, "thin_fraction", m.thin_fraction, core::closed(0.0, 1.0), what);
  detail::read_number(config, "miss_radius", m.miss_radius, core::above(0.0, 1000.0), what);
  detail::read_number(config, "false_radius", m.false_radius, core::above(0.0, 1000.0), what);
  detail::read_number(config, "shallow_misses", m.shallow_misses, core::closed(0.0, 2.0), what);
  detail::read_number(config, "radius_spread", m.radius_spread, core::closed(0.0, 3.0), what);
  detail::read_number(config, "boundary_blur", m.boundary_blur, core::closed(0.0, 1000.0), what);
  detail::read_number(config, "confidence", m.confidence, core::above(0.0, 0.5), what);
  detail::read_number(config, "positive_confidence", m.positive_confidence, core::closed(0.0, 0.5), what);
  detail::read_number(config, "noise", m.noise, core::closed(0.0, 1.0), what);
  detail::read_number(config, "noise_scale", m.noise_scale, core::closed(0.0, 1000.0), what);
  detail::read_number(config, "calibration_passes", m.calibration_passes, core::closed(0, 20), what);
  detail::read_number(config, "central_roads", m.central_roads, core::closed(0.0, 100.0), what);
  detail::read_number(config, "fringe_positives", m.fringe_positives, core::closed(0.0, 1.0), what);
  detail::read_number(config, "pinhole_misses", m.pinhole_misses, core::closed(0.0, 1.0), what);
  detail::read_number(config, "false_radius_spread", m.false_radius_spread, core::closed(-1.0, 3.0), what);
  return m;
}

nlohmann::json to_json(const PerceptionErrorModel& m) {
  nlohmann::json j = {{"recall", m.recall},         {"iou", m.iou},
          {"thin_fraction", m.thin_fraction}, {"miss_radius", m.miss_radius}, {"false_radius", m.false_radius},
          {"boundary_blur", m.boundary_blur}, {"confidence", m.confidence},
          {"noise", m.noise},           {"noise_scale", m.noise_scale},
          {"calibration_passes", m.calibration_passes}};
  // Only when used, so that the identity of experiments without it stays as it was.
  if (m.recall_spread > 0.0) j["recall_spread"] = m.recall_spread;
  if (m.shallow_misses > 0.0) j["shallow_misses"] = m.shallow_misses;
  if (m.radius_spread > 0.0) j["radius_spread"] = m.radius_spread;
  if (m.positive_confidence > 0.0) j["positive_confidence"] = m.positive_confidence;
  if (m.central_roads > 0.0) j["central_roads"] = m.central_roads;
  if (m.fringe_positives > 0.0) j["fringe_positives"] = m.fringe_positives;
  if (m.pinhole_misses > 0.0) j["pinhole_misses"] = m.pinhole_misses;
  if (m.false_radius_spread >= 0.0) j["false_radius_spread"] = m.false_radius_spread;
  return j;
}

SegmentationScore score_prediction(const core::ProbabilityGrid& probability, const core::BinaryGrid& truth,
                                   float threshold) {
  if (probability.width() != truth.width() || probability.height() != truth.height()) {
    throw core::InputError(fmt::format("score: probability {}x{} against ground truth {}x{}", probability.width(),
                                       probability.height(), truth.width(), truth.height()));
  }
  Confusion c;
  for (std::size_t i = 0; i < truth.size(); ++i) {
    const bool p = probability.at(i) >= threshold, t = truth.at(i) != 0;
    (p ? (t ? c.tp : c.fp) : (t ? c.fn : c.tn)) += 1.0;
  }
  SegmentationScore s;
  s.recall = ratio_or_one(c.tp, c.tp + c.fn);
  s.iou_traversable = ratio_or_one(c.tp, c.tp + c.fn + c.fp);
  s.iou_background = ratio_or_one(c.tn, c.tn + c.fn + c.fp);
  s.mean_iou = 0.5 * (s.iou_traversable + s.iou_background);
  return s;
}

core::ProbabilityGrid simulate_perception(const core::BinaryGrid& truth, const PerceptionErrorModel& model,
                                          std::uint64_t seed) {
  const int w = truth.width(), h = truth.height();
  std::vector<std::size_t> traversable, background;
  for (std::size_t i = 0; i < truth.size(); ++i) (truth.at(i) ? traversable : background).push_back(i);
  const double positives = static_cast<double>(traversable.size());

  SplitMix64 noise_rng(detail::mix_seed(seed, 3));
  const cv::Mat noise = noise_field(w, h, model, noise_rng);
  double target_recall = model.recall;
  if (model.recall_spread > 0.0) {
    SplitMix64 spread_rng(detail::mix_seed(seed, 5));
    target_recall = std::clamp(model.recall + model.recall_spread * spread_rng.normal(), 0.02, 1.0);
  }
  std::vector<float> keep;  // only where misses avoid the through roads
  if (model.central_roads > 0.0) {
    SplitMix64 use_rng(detail::mix_seed(seed, 7));
    keep = miss_keep_probability(truth, traversable, model.central_roads, use_rng);
  }
  const std::vector<std::size_t> fringe =
      model.fringe_positives > 0.0 ? road_fringe(truth) : std::vector<std::size_t>{};
  double recall = target_recall, iou = model.iou;
  core::ProbabilityGrid out;
  for (int pass = 0; pass <= model.calibration_passes; ++pass) {
    // The same streams every pass: a pass differs from the last only by its amounts.
    SplitMix64 miss_rng(detail::mix_seed(seed, 1)), false_rng(detail::mix_seed(seed, 2)),
        thin_rng(detail::mix_seed(seed, 4));
    SplitMix64 depth_rng(detail::mix_seed(seed, 6)), keep_rng(detail::mix_seed(seed, 8)),
        fringe_rng(detail::mix_seed(seed, 9)), pinhole_rng(detail::mix_seed(seed, 10));
    std::vector<std::uint8_t> pred(truth.values().begin(), truth.values().end());
    std::vector<float> depth;  // only shallow misses need a per-cell factor
    if (model.shallow_misses > 0.0) depth.assign(truth.size(), 1.0f);
    const auto missed = static_cast<std::size_t>(std::lround((1.0 - recall) * positives));
    const auto thinned = static_cast<std::size_t>(std::lround(model.thin_fraction * static_cast<double>(missed)));
    const auto pinholes = std::min(missed - thinned, static_cast<std::size_t>(std::lround(
                                                         model.pinhole_misses * static_cast<double>(missed))));
    flip_discs(pred, truth, traversable, missed - thinned - pinholes, model.miss_radius, 1, miss_rng,
               model.radius_spread, model.shallow_misses > 0.0 ? &depth : nullptr, model.shallow_misses, &depth_rng,
               keep.empty() ? nullptr : &keep, &keep_rng);
    // Radius 0.4 times U(0.5, 1.5) is below one cell: the centre alone.
    flip_discs(pred, truth, traversable, pinholes, 0.4, 1, pinhole_rng, 0.0);
    thin_edges(pred, truth, thinned, thin_rng);
    if (!traversable.empty()) {
      const double tp = positives - static_cast<double>(missed);
      const std::size_t fp = false_positives_for(iou, tp, static_cast<double>(missed), static_cast<double>(background.size()));
      const auto beside = static_cast<std::size_t>(std::lround(model.fringe_positives * static_cast<double>(fp)));
      // Beside the roads first; what the fringe cannot hold goes anywhere.
      const double spread = model.false_radius_spread < 0.0 ? model.radius_spread : model.false_radius_spread;
      const std::size_t placed = flip_discs(pred, truth, fringe, beside, model.false_radius, 0, fringe_rng, spread);
      flip_discs(pred, truth, background, fp - placed, model.false_radius, 0, false_rng, spread);
    }
    out = soften(pred, w, h, model, noise, depth);
    if (pass == model.calibration_passes || traversable.empty()) break;
    const SegmentationScore s = score_prediction(out, truth);
    recall = std::clamp(recall + (target_recall - s.recall), 0.0, 1.0);
    iou = std::clamp(iou + (model.iou - s.mean_iou), 0.0, 1.0);
  }
  return out;
}

}  // namespace urabench::datasets
