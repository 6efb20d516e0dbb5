// Procedural aerial-like scenes: terrain from value noise (forest, grass, open meadow), a road
// network grown as a tree of meandering polylines (midpoint displacement), buildings beside the
// roads and trees scattered on open ground. The mask marks roads, trails and the meadows they reach
// as traversable; trees and buildings are obstacles. Every random draw comes from SplitMix64.
#include "urabench/datasets/synthetic.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "random.hpp"
#include "urabench/core/error.hpp"
#include "urabench/core/image_codecs.hpp"
#include "urabench/core/map_io.hpp"
#include "urabench/datasets/components.hpp"

namespace urabench::datasets {
namespace {

using detail::SplitMix64;

// Smooth noise in [0, 1]: random values on a lattice `feature` pixels apart, bicubic-upsampled,
// with `octaves` halvings of the feature size at half the weight each.
cv::Mat value_noise(SplitMix64& rng, int w, int h, double feature, int octaves) {
  cv::Mat acc(h, w, CV_32F, cv::Scalar(0.0));
  double amplitude = 1.0, total = 0.0;
  for (int o = 0; o < octaves; ++o) {
    const int gw = static_cast<int>(std::ceil(w / feature)) + 2, gh = static_cast<int>(std::ceil(h / feature)) + 2;
    cv::Mat lattice(gh, gw, CV_32F);
    for (int y = 0; y < gh; ++y) {
      for (int x = 0; x < gw; ++x) lattice.at<float>(y, x) = static_cast<float>(rng.uniform());
    }
    cv::Mat fine;
    cv::resize(lattice, fine, cv::Size(w, h), 0, 0, cv::INTER_CUBIC);
    acc += fine * amplitude;
    total += amplitude;
    amplitude *= 0.5;
    feature = std::max(2.0, feature / 2.0);
  }
  acc /= total;
  cv::min(cv::max(acc, 0.0), 1.0, acc);
  return acc;
}

struct Stroke {
  std::vector<cv::Point> points;
  int width;
  bool trail;  // dirt trail rather than a paved road
};

// A meandering line from a to b: each level displaces segment midpoints sideways by up to
// `wiggle` times the segment length. Points are clamped into the image so the drawn network stays
// connected even where a meander would leave it.
std::vector<cv::Point> meander(SplitMix64& rng, cv::Point2d a, cv::Point2d b, double wiggle, int w, int h) {
  std::vector<cv::Point2d> pts{a, b};
  for (int level = 0; level < 6; ++level) {
    std::vector<cv::Point2d> next;
    for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
      const cv::Point2d p = pts[i], q = pts[i + 1], d = q - p;
      next.push_back(p);
      next.push_back((p + q) * 0.5 + cv::Point2d(-d.y, d.x) * rng.uniform(-wiggle, wiggle));
    }
    next.push_back(pts.back());
    pts = std::move(next);
    wiggle *= 0.6;
  }
  std::vector<cv::Point> out;
  for (const auto& p : pts) {
    out.emplace_back(std::clamp(static_cast<int>(std::lround(p.x)), 0, w - 1),
                     std::clamp(static_cast<int>(std::lround(p.y)), 0, h - 1));
  }
  return out;
}

cv::Point2d edge_point(SplitMix64& rng, int edge, int w, int h) {
  const double u = rng.uniform(0.15, 0.85);
  switch (edge) {
    case 0: return {0.0, u * (h - 1)};
    case 1: return {w - 1.0, u * (h - 1)};
    case 2: return {u * (w - 1), 0.0};
    default: return {u * (w - 1), h - 1.0};
  }
}

// Main roads cross the scene edge to edge (two crossing roads always meet); trails branch from a
// vertex of an earlier stroke, so the whole network is one connected tree.
std::vector<Stroke> road_network(SplitMix64& rng, int w, int h) {
  const int side = std::min(w, h);
  const int road_width = std::max(3, side / 110), trail_width = std::max(2, side / 220);
  std::vector<Stroke> strokes;
  const bool horizontal = rng.below(2) == 0;
  strokes.push_back({meander(rng, edge_point(rng, horizontal ? 0 : 2, w, h), edge_point(rng, horizontal ? 1 : 3, w, h),
                             0.25, w, h),
                     road_width, false});
  if (rng.uniform() < 0.6) {
    strokes.push_back({meander(rng, edge_point(rng, horizontal ? 2 : 0, w, h),
                               edge_point(rng, horizontal ? 3 : 1, w, h), 0.25, w, h),
                       road_width, false});
  }
  const int trails = 3 + rng.below(5);
  for (int t = 0; t < trails; ++t) {
    const Stroke& from = strokes[rng.below(static_cast<int>(strokes.size()))];
    const cv::Point start = from.points[rng.below(static_cast<int>(from.points.size()))];
    cv::Point2d goal;
    for (int tries = 0; tries < 16; ++tries) {
      goal = {rng.uniform(0.05, 0.95) * (w - 1), rng.uniform(0.05, 0.95) * (h - 1)};
      if (cv::norm(goal - cv::Point2d(start)) >= side / 4.0) break;
    }
    strokes.push_back({meander(rng, cv::Point2d(start), goal, 0.3, w, h), trail_width, true});
  }
  return strokes;
}

cv::Vec3f bgr(double r, double g, double b) { return {static_cast<float>(b), static_cast<float>(g), static_cast<float>(r)}; }

double smoothstep(double e0, double e1, double x) {
  const double t = std::clamp((x - e0) / (e1 - e0), 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

struct Terrain {
  cv::Mat cover;    // CV_32F land-cover noise: low = forest, high = meadow
  cv::Mat texture;  // CV_32F fine texture
};

constexpr float kForestBelow = 0.42f, kMeadowAbove = 0.58f;

cv::Mat render_terrain(const Terrain& t, int w, int h) {
  cv::Mat img(h, w, CV_32FC3);
  const cv::Vec3f forest = bgr(45, 70, 40), grass = bgr(110, 130, 70), meadow = bgr(172, 166, 112);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const double c = t.cover.at<float>(y, x);
      const double to_grass = smoothstep(kForestBelow - 0.01, kForestBelow + 0.01, c);
      const double to_meadow = smoothstep(kMeadowAbove - 0.01, kMeadowAbove + 0.01, c);
      cv::Vec3f colour = forest * static_cast<float>(1.0 - to_grass) + grass * static_cast<float>(to_grass);
      colour = colour * static_cast<float>(1.0 - to_meadow) + meadow * static_cast<float>(to_meadow);
      img.at<cv::Vec3f>(y, x) = colour * static_cast<float>(0.75 + 0.5 * t.texture.at<float>(y, x));
    }
  }
  return img;
}

// Tree crowns: a shadow to the lower right, a dark crown and a lit upper-left part.
void draw_tree(cv::Mat& img, cv::Point c, int r, SplitMix64& rng) {
  const double g = rng.uniform(0.8, 1.2);
  cv::circle(img, c + cv::Point(r / 2 + 1, r / 2 + 1), r, cv::Scalar(20, 30, 25), cv::FILLED, cv::LINE_AA);
  cv::circle(img, c, r, cv::Scalar(30 * g, 75 * g, 35 * g), cv::FILLED, cv::LINE_AA);
  cv::circle(img, c - cv::Point(r / 3, r / 3), std::max(1, r / 2), cv::Scalar(45 * g, 100 * g, 55 * g), cv::FILLED,
             cv::LINE_AA);
}

// Whether a filled polygon (a building footprint) covers any set pixel of `blocked`; works on the
// polygon's bounding box only. Sets `empty` when the polygon covers no pixel of the image.
bool polygon_hits(const cv::Mat& blocked, const std::vector<cv::Point>& poly, bool& empty) {
  const cv::Rect box = cv::boundingRect(poly) & cv::Rect(0, 0, blocked.cols, blocked.rows);
  empty = box.area() == 0;
  if (empty) return false;
  cv::Mat footprint(box.size(), CV_8U, cv::Scalar(0));
  std::vector<cv::Point> local;
  for (const auto& p : poly) local.push_back(p - box.tl());
  cv::fillConvexPoly(footprint, local, cv::Scalar(255));
  empty = cv::countNonZero(footprint) == 0;
  cv::Mat both;
  cv::bitwise_and(blocked(box), footprint, both);
  return cv::countNonZero(both) > 0;
}

bool disc_hits(const cv::Mat& blocked, cv::Point c, int r) {
  for (int y = std::max(0, c.y - r); y <= std::min(blocked.rows - 1, c.y + r); ++y) {
    for (int x = std::max(0, c.x - r); x <= std::min(blocked.cols - 1, c.x + r); ++x) {
      if ((x - c.x) * (x - c.x) + (y - c.y) * (y - c.y) <= r * r && blocked.at<std::uint8_t>(y, x)) return true;
    }
  }
  return false;
}

}  // namespace

SyntheticScene generate_scene(std::uint64_t seed, int width, int height) {
  if (width < 16 || height < 16 || width > 20000 || height > 20000) {
    throw core::InputError(fmt::format("synthetic scene {}x{}: width and height must be 16..20000", width, height));
  }
  const int w = width, h = height, side = std::min(w, h);
  SplitMix64 rng(detail::mix_seed(seed, 0x5c3e5eedULL));

  Terrain terrain{value_noise(rng, w, h, side / 3.5, 3), value_noise(rng, w, h, std::max(3.0, side / 60.0), 3)};
  cv::Mat img = render_terrain(terrain, w, h);
  const cv::Mat forest = terrain.cover < kForestBelow, meadow = terrain.cover > kMeadowAbove;

  // Forest canopy texture (image only: forest is not traversable anyway).
  const int crowns = cv::countNonZero(forest) / std::max(1, (side / 80) * (side / 80) * 3);
  for (int i = 0; i < crowns; ++i) {
    const cv::Point c(rng.below(w), rng.below(h));
    if (forest.at<std::uint8_t>(c) == 0) continue;
    const double g = rng.uniform(0.6, 1.1);
    cv::circle(img, c, std::max(1, static_cast<int>(rng.uniform(side / 200.0, side / 80.0))),
               cv::Scalar(28 * g, 62 * g, 30 * g), cv::FILLED, cv::LINE_AA);
  }

  const std::vector<Stroke> strokes = road_network(rng, w, h);
  cv::Mat roads(h, w, CV_8U, cv::Scalar(0));
  for (const Stroke& s : strokes) cv::polylines(roads, s.points, false, cv::Scalar(255), s.width, cv::LINE_8);
  cv::Mat near_roads;
  cv::dilate(roads, near_roads, cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(5, 5)));

  // Open meadow counts as traversable where the road network reaches it.
  cv::Mat open = meadow | roads;
  core::BinaryGrid open_grid(w, h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) open_grid[{x, y}] = open.at<std::uint8_t>(y, x) ? 1 : 0;
  }
  const Components comps = label_components(open_grid);
  std::vector<char> reached(static_cast<std::size_t>(comps.count) + 1, 0);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      if (roads.at<std::uint8_t>(y, x)) reached[static_cast<std::size_t>(comps.label[{x, y}])] = 1;
    }
  }
  cv::Mat obstacles(h, w, CV_8U, cv::Scalar(0));

  // Roads: darker shoulders, then asphalt or dirt.
  for (const Stroke& s : strokes) {
    const cv::Scalar shoulder = s.trail ? cv::Scalar(70, 95, 120) : cv::Scalar(80, 85, 88);
    cv::polylines(img, s.points, false, shoulder, s.width + 2, cv::LINE_AA);
  }
  for (const Stroke& s : strokes) {
    const cv::Scalar surface = s.trail ? cv::Scalar(100, 135, 160) : cv::Scalar(118, 122, 125);
    cv::polylines(img, s.points, false, surface, s.width, cv::LINE_AA);
  }

  // Buildings beside the paved roads, aligned with them.
  const int buildings = 2 + rng.below(6);
  for (int b = 0; b < buildings; ++b) {
    const Stroke& road = strokes[rng.below(strokes[1].trail ? 1 : 2)];
    const std::size_t i = static_cast<std::size_t>(rng.below(static_cast<int>(road.points.size()) - 1));
    const cv::Point2d p(road.points[i]), dir = cv::Point2d(road.points[i + 1]) - p;
    const double len = std::max(1e-6, cv::norm(dir));
    const double size = rng.uniform(side / 40.0, side / 18.0);
    const cv::Point2d normal = cv::Point2d(-dir.y, dir.x) * ((rng.below(2) ? 1.0 : -1.0) / len);
    const cv::Point2d centre = p + normal * (road.width / 2.0 + 2.0 + size * 0.6);
    const cv::RotatedRect rect(cv::Point2f(centre), cv::Size2f(static_cast<float>(size), static_cast<float>(size * rng.uniform(0.6, 1.0))),
                               static_cast<float>(std::atan2(dir.y, dir.x) * 180.0 / CV_PI));
    cv::Point2f corners[4];
    rect.points(corners);
    std::vector<cv::Point> poly(corners, corners + 4);
    bool empty = false;
    if (polygon_hits(near_roads, poly, empty) || empty) continue;
    std::vector<cv::Point> shadow;
    for (const auto& c : poly) shadow.push_back(c + cv::Point(static_cast<int>(size / 6) + 1, static_cast<int>(size / 6) + 1));
    cv::fillConvexPoly(img, shadow, cv::Scalar(30, 35, 35), cv::LINE_AA);
    const double roof = rng.uniform();
    const cv::Scalar colour = roof < 0.4 ? cv::Scalar(60, 70, 150) : (roof < 0.7 ? cv::Scalar(150, 150, 155) : cv::Scalar(90, 100, 110));
    cv::fillConvexPoly(img, poly, colour, cv::LINE_AA);
    cv::line(img, (poly[0] + poly[1]) / 2, (poly[2] + poly[3]) / 2, colour * 0.75, std::max(1, side / 300), cv::LINE_AA);
    cv::fillConvexPoly(obstacles, poly, cv::Scalar(255));
  }

  // Trees on grass and meadow; never on a road, so the network stays connected.
  const int trees = static_cast<int>(60.0 * w * h / (600.0 * 600.0)) + rng.below(40);
  for (int t = 0; t < trees; ++t) {
    const cv::Point c(rng.below(w), rng.below(h));
    const int r = std::max(1, static_cast<int>(rng.uniform(side / 150.0, side / 60.0)));
    if (forest.at<std::uint8_t>(c)) continue;
    if (disc_hits(near_roads, c, r)) continue;
    draw_tree(img, c, r, rng);
    cv::circle(obstacles, c, r, cv::Scalar(255), cv::FILLED);
  }

  // Sensor noise and a slight blur, then 8 bits.
  for (int y = 0; y < h; ++y) {
    auto* row = img.ptr<cv::Vec3f>(y);
    for (int x = 0; x < w; ++x) {
      const float n = static_cast<float>(rng.normal() * 5.0);
      row[x] += cv::Vec3f(n, n, n);
    }
  }
  cv::GaussianBlur(img, img, cv::Size(3, 3), 0.8);
  SyntheticScene scene;
  img.convertTo(scene.rgb, CV_8UC3);

  scene.mask = core::BinaryGrid(w, h, 0);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const bool road = roads.at<std::uint8_t>(y, x) != 0;
      const bool open_reached = open_grid[{x, y}] && reached[static_cast<std::size_t>(comps.label[{x, y}])];
      scene.mask[{x, y}] = road || (open_reached && !obstacles.at<std::uint8_t>(y, x)) ? 1 : 0;
    }
  }
  return scene;
}

std::string synthetic_stem(std::uint64_t seed) { return fmt::format("synthetic-{:03}", seed); }

std::uint64_t synthetic_seed(const std::string& stem) {
  constexpr std::string_view prefix = "synthetic-";
  std::uint64_t seed = 0;
  const char* first = stem.data() + prefix.size();
  const char* last = stem.data() + stem.size();
  if (!stem.starts_with(prefix) || first == last || std::from_chars(first, last, seed).ptr != last) {
    throw core::InputError(fmt::format("'{}' is not a synthetic scene name (expected synthetic-NNN)", stem));
  }
  return seed;
}

std::vector<ImageRecord> list_synthetic(int count) {
  if (count < 1 || count > 100000) throw core::InputError(fmt::format("synthetic count {}: expected 1..100000", count));
  std::vector<ImageRecord> out;
  for (int i = 0; i < count; ++i) out.push_back({"synthetic", "test", synthetic_stem(static_cast<std::uint64_t>(i)), {}, {}});
  return out;
}

void write_synthetic_dataset(const std::filesystem::path& dir, int count, int width, int height,
                             std::uint64_t first_seed) {
  if (count < 1 || count > 100000) throw core::InputError(fmt::format("--count {}: expected 1..100000", count));
  std::filesystem::create_directories(dir / "images");
  std::filesystem::create_directories(dir / "masks");
  for (int i = 0; i < count; ++i) {
    const std::uint64_t seed = first_seed + static_cast<std::uint64_t>(i);
    const SyntheticScene scene = generate_scene(seed, width, height);
    const auto image = dir / "images" / (synthetic_stem(seed) + ".png");
    if (!core::imwrite(image, scene.rgb)) throw core::InputError(fmt::format("{}: cannot write PNG", image.string()));
    core::write_mask_png(dir / "masks" / (synthetic_stem(seed) + ".png"), scene.mask);
  }
}

}  // namespace urabench::datasets
