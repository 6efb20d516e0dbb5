// Figures, plots and the run report: sizes follow the layout, drawn paths land on the path's
// cells (pixel positions computed here from the cell geometry, not taken from the drawing code),
// statistics against hand-checkable cases, and one end-to-end `urabench run --figures`.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <regex>
#include <set>

#include "support/run_cli.hpp"
#include "urabench/analysis/figures/bench_scaling.hpp"
#include "urabench/analysis/figures/canvas.hpp"
#include "urabench/analysis/figures/figure_layout.hpp"
#include "urabench/analysis/figures/learning_curve.hpp"
#include "urabench/analysis/figures/panels.hpp"
#include "urabench/analysis/figures/plots.hpp"
#include "urabench/analysis/figures/run_report.hpp"
#include "urabench/core/error.hpp"

namespace {

namespace fs = std::filesystem;
namespace fig = urabench::analysis::figures;
using urabench::core::Cell;

cv::Vec3b bgr(fig::Colour c) { return {c.b, c.g, c.r}; }

// A path with straight and diagonal moves.
std::vector<Cell> sample_path() {
  std::vector<Cell> p;
  for (int x = 3; x <= 20; ++x) p.push_back({x, 5});
  for (int i = 1; i <= 12; ++i) p.push_back({20 + i, 5 + i});
  for (int y = 18; y <= 25; ++y) p.push_back({32, y});
  return p;
}

int chebyshev_to_path(Cell c, const std::vector<Cell>& path) {
  int best = 1 << 30;
  for (const Cell& p : path) best = std::min(best, std::max(std::abs(p.x - c.x), std::abs(p.y - c.y)));
  return best;
}

TEST(Panels, PathPixelsAreOnThePathCellsWhenEnlarged) {
  const urabench::core::ProbabilityGrid map(40, 30, 0.5f);
  const int s = 4;
  cv::Mat panel = fig::render_probability(map, fig::ColourMap::grey, {static_cast<double>(s)});
  ASSERT_EQ(panel.cols, 40 * s);
  ASSERT_EQ(panel.rows, 30 * s);
  const cv::Vec3b background = panel.at<cv::Vec3b>(0, 0);
  const auto path = sample_path();
  const fig::Colour colour = fig::series_colour(2);
  fig::draw_path(panel, path, colour, {static_cast<double>(s)});
  for (const Cell& c : path) {
    EXPECT_EQ(panel.at<cv::Vec3b>(c.y * s + s / 2, c.x * s + s / 2), bgr(colour)) << c.x << "," << c.y;
  }
  // Far from the path nothing changed.
  for (int y = 0; y < map.height(); ++y) {
    for (int x = 0; x < map.width(); ++x) {
      if (chebyshev_to_path({x, y}, path) < 2) continue;
      ASSERT_EQ(panel.at<cv::Vec3b>(y * s + s / 2, x * s + s / 2), background) << x << "," << y;
    }
  }
}

TEST(Panels, PathPixelsFollowTheCellsWhenShrunk) {
  const urabench::core::ProbabilityGrid map(600, 600, 0.2f);
  const auto scale = fig::scale_for_width(600, 300);
  cv::Mat panel = fig::render_probability(map, fig::ColourMap::grey, scale);
  ASSERT_EQ(panel.size(), cv::Size(300, 300));
  std::vector<Cell> path;
  for (int i = 0; i < 200; ++i) path.push_back({100 + i, 50 + i / 2});
  fig::draw_path(panel, path, fig::series_colour(0), scale);
  for (const Cell& c : path) {
    // Cell (x, y) covers pixels [x/2, (x+1)/2): its centre is pixel floor((x + 0.5) / 2).
    const int px = static_cast<int>(std::floor((c.x + 0.5) / 2.0)), py = static_cast<int>(std::floor((c.y + 0.5) / 2.0));
    EXPECT_EQ(panel.at<cv::Vec3b>(py, px), bgr(fig::series_colour(0))) << c.x << "," << c.y;
  }
  EXPECT_EQ(panel.at<cv::Vec3b>(250, 10), panel.at<cv::Vec3b>(0, 299));  // untouched corners
}

TEST(Panels, GreyMapRunsFromBlackToWhiteAndTintTouchesOnlyItsCells) {
  urabench::core::ProbabilityGrid map(4, 2, 0.0f);
  map[{1, 0}] = 1.0f;
  cv::Mat panel = fig::render_probability(map, fig::ColourMap::grey, {3.0});
  EXPECT_EQ(panel.at<cv::Vec3b>(1, 4), cv::Vec3b(255, 255, 255));
  EXPECT_EQ(panel.at<cv::Vec3b>(1, 1), cv::Vec3b(0, 0, 0));
  urabench::core::BinaryGrid cells(4, 2, 0);
  cells[{3, 1}] = 1;
  const cv::Mat before = panel.clone();
  fig::tint_cells(panel, cells, fig::kRevealedColour, 0.5, {3.0});
  cv::Mat diff;
  cv::absdiff(panel, before, diff);
  cv::cvtColor(diff, diff, cv::COLOR_BGR2GRAY);
  EXPECT_EQ(cv::countNonZero(diff), 9);  // the 3 x 3 pixels of cell (3, 1)
  EXPECT_NE(panel.at<cv::Vec3b>(4, 10), before.at<cv::Vec3b>(4, 10));
}

TEST(LearningCurve, OneLinePerMemberInOrderWithIouInPercent) {
  const std::vector<fig::LearningCurvePoint> points = {
      {"unet", 1, 1.5, 0.10}, {"unet", 2, 1.2, 0.25}, {"deeplabv3plus", 1, 1.4, 0.05}};
  const auto plots = fig::learning_curve_plots(points);
  ASSERT_EQ(plots.size(), 2u);
  ASSERT_EQ(plots[0].series.size(), 2u);
  EXPECT_EQ(plots[0].series[0].label, "U-Net");
  EXPECT_EQ(plots[0].series[1].label, "DeepLabV3+");
  EXPECT_EQ(plots[0].series[0].x, (std::vector<double>{1, 2}));
  EXPECT_EQ(plots[0].series[0].y, (std::vector<double>{1.5, 1.2}));
  EXPECT_EQ(plots[1].series[0].y, (std::vector<double>{10, 25}));
  EXPECT_EQ(plots[1].series[1].y, (std::vector<double>{5}));
}

TEST(LearningCurve, BadFilesAreNamedWithTheirLine) {
  const fs::path f = fs::temp_directory_path() / ("urabench_lc_" + std::to_string(::getpid()) + ".csv");
  const std::string header = "member,epoch,loss,val_dice_loss,val_iou,seconds,learning_rate\n";
  for (const auto& [text, where] : {std::pair<std::string, std::string>{"epoch,loss\n", ":1:"},
                                    {header + "unet,1,1.5,0.9\n", ":2: expected 7 fields"},
                                    {header + "unet,1,1.5,0.9,0.1,2,3\nunet,two,1,1,1,1,1\n", ":3:"},
                                    {header + "unet,1,1.5x,0.9,0.1,2,3\n", ":2:"}}) {
    std::ofstream(f) << text;
    try {
      (void)fig::read_learning_curve_csv(f);
      ADD_FAILURE() << text;
    } catch (const urabench::core::InputError& e) {
      EXPECT_NE(std::string(e.what()).find(where), std::string::npos) << e.what();
    }
  }
  std::ofstream(f) << header << "unet,3,0.8,0.7,0.31,18,0.001\n";
  const auto ok = fig::read_learning_curve_csv(f);
  ASSERT_EQ(ok.size(), 1u);
  EXPECT_EQ(ok[0].epoch, 3);
  EXPECT_DOUBLE_EQ(ok[0].val_iou, 0.31);
  fs::remove(f);
}

TEST(FigureLayout, SizeAndPanelPlacementFollowTheLayout) {
  fig::FigureSpec spec;
  spec.title = "t";
  for (int i = 0; i < 3; ++i) {
    spec.panels.push_back({cv::Mat(90, 120, CV_8UC3, cv::Scalar(10 * i, 200, 30)), "panel"});
  }
  spec.legend = {{"A*", fig::series_colour(0)}, {"start", fig::kStartColour, fig::LegendMark::disc}};
  spec.colour_bar = fig::ColourMap::grey;
  const fig::FigureLayout l = fig::layout_figure(spec);
  const cv::Mat out = fig::compose_figure(spec);
  EXPECT_EQ(out.size(), l.size);
  // margin, three panels with gaps, the colour bar (70 px) and its gap, margin.
  EXPECT_EQ(l.size.width, 2 * fig::kFigureMargin + 3 * 120 + 3 * fig::kFigureGap + 70);
  ASSERT_EQ(l.panels.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(l.panels[i].x, fig::kFigureMargin + static_cast<int>(i) * (120 + fig::kFigureGap));
    EXPECT_EQ(l.panels[i].y, fig::kFigureMargin + fig::kTitleHeight + fig::kCaptionHeight);
    cv::Mat diff;
    cv::absdiff(out(l.panels[i]), spec.panels[i].image, diff);
    EXPECT_EQ(cv::countNonZero(diff.reshape(1)), 0) << "panel " << i;
  }
  EXPECT_GT(l.legend.height, 0);
  EXPECT_LE(l.legend.y + l.legend.height, l.size.height);
}

TEST(Plots, RasterMarkersLandAtTheirDataCoordinates) {
  fig::LinePlot plot{"t", {"x", 0.0, 10.0, false}, {"y", 1.0, 1000.0, true}, {}, {}};
  plot.series.push_back({"s", {2.0, 5.0, 8.0}, {10.0, 100.0, 31.6227766}, fig::series_colour(2), false, true});
  fig::RasterCanvas canvas(640, 480);
  fig::draw_line_plot(canvas, plot);
  const fig::PlotFrame f = fig::plot_frame(640, 480, plot.x, plot.y);
  const double w = f.bottom_right.x - f.top_left.x, h = f.bottom_right.y - f.top_left.y;
  // x linear over [0, 10]; y log over [1, 1000]: 10 -> 1/3, 100 -> 2/3, sqrt(1000) -> 1/2 of the height.
  const std::vector<std::pair<double, double>> fractions = {{0.2, 1.0 / 3}, {0.5, 2.0 / 3}, {0.8, 0.5}};
  for (const auto& [fx, fy] : fractions) {
    const int px = static_cast<int>(std::lround(f.top_left.x + fx * w));
    const int py = static_cast<int>(std::lround(f.bottom_right.y - fy * h));
    EXPECT_EQ(canvas.image().at<cv::Vec3b>(py, px), bgr(fig::series_colour(2))) << fx << "," << fy;
  }
}

TEST(Plots, WritePlotWritesSvgAndPngOfTheRequestedSize) {
  const fs::path dir = fs::temp_directory_path() / ("urabench_fig_plot_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  fig::BoxPlot plot;
  plot.title = "a <b> & c";
  plot.y = fig::fit_axis("v", {0.0, 10.0});
  fig::BoxGroup group;
  group.label = "A*";
  group.values = {1, 2, 3, 4, 9};
  group.colour = fig::series_colour(0);
  group.note = "n=5/5";
  plot.groups.push_back(group);
  const auto files = fig::write_plot(dir / "box", 500, 300, [&](fig::PlotCanvas& c) { fig::draw_box_plot(c, plot); });
  ASSERT_EQ(files.size(), 2u);
  const cv::Mat png = cv::imread(files[1].string());
  EXPECT_EQ(png.size(), cv::Size(500, 300));
  std::ifstream in(files[0]);
  const std::string svg((std::istreambuf_iterator<char>(in)), {});
  EXPECT_NE(svg.find(R"(width="500" height="300")"), std::string::npos);
  EXPECT_NE(svg.find("a &lt;b&gt; &amp; c"), std::string::npos);  // escaped, so the SVG stays well-formed
  EXPECT_EQ(svg.find("<b>"), std::string::npos);
  EXPECT_NE(svg.rfind("</svg>"), std::string::npos);
  fs::remove_all(dir);
}

TEST(Plots, BoxStatsMatchTukeysDefinition) {
  const fig::BoxStats b = fig::box_stats({9, 1, 8, 2, 7, 3, 6, 4, 5});
  EXPECT_EQ(b.n, 9u);
  EXPECT_DOUBLE_EQ(b.q1, 3.0);
  EXPECT_DOUBLE_EQ(b.median, 5.0);
  EXPECT_DOUBLE_EQ(b.q3, 7.0);
  EXPECT_DOUBLE_EQ(b.mean, 5.0);
  EXPECT_TRUE(b.outliers.empty());
  const fig::BoxStats o = fig::box_stats({1, 2, 3, 4, 100});  // IQR 2: fence at 4 + 3 = 7
  ASSERT_EQ(o.outliers.size(), 1u);
  EXPECT_EQ(o.outliers[0], 100.0);
  EXPECT_DOUBLE_EQ(o.upper_whisker, 4.0);
  EXPECT_DOUBLE_EQ(o.lower_whisker, 1.0);
  EXPECT_EQ(fig::box_stats({}).n, 0u);
}

TEST(Plots, PowerLawFitRecoversExponentAndTicksAreDecades) {
  std::vector<double> x, y;
  for (double c : {1e3, 1e4, 1e5, 1e6}) {
    x.push_back(c);
    y.push_back(3.0 * std::pow(c, 1.5));
  }
  const auto fit = fig::fit_power_law(x, y);
  ASSERT_TRUE(fit);
  EXPECT_NEAR(fit->exponent, 1.5, 1e-9);
  EXPECT_NEAR(fit->coefficient, 3.0, 1e-6);
  EXPECT_NEAR(fit->r_squared, 1.0, 1e-9);
  EXPECT_FALSE(fig::fit_power_law({5.0}, {2.0}));
  EXPECT_EQ(fig::axis_ticks({"", 1.0, 1e4, true}), (std::vector<double>{1, 10, 100, 1000, 10000}));
  const fig::Axis a = fig::fit_axis("", {3e2, 7e5}, true);
  EXPECT_DOUBLE_EQ(a.min, 100.0);
  EXPECT_DOUBLE_EQ(a.max, 1e6);
}

TEST(BenchScaling, ReadsCellsSeriesPrefersMediansAndRejectsMalformedInput) {
  const auto j = nlohmann::json::parse(R"({"benchmarks": [
    {"name": "BM_A/cells:100", "run_name": "BM_A/cells:100", "run_type": "iteration", "real_time": 2.0, "time_unit": "us", "workspace_bytes": 800},
    {"name": "BM_A/cells:400", "run_name": "BM_A/cells:400", "run_type": "iteration", "real_time": 9.0, "time_unit": "us", "workspace_bytes": 3200},
    {"name": "BM_A/cells:400", "run_name": "BM_A/cells:400", "run_type": "iteration", "real_time": 7.0, "time_unit": "us", "workspace_bytes": 3200},
    {"name": "BM_A/cells:400_median", "run_name": "BM_A/cells:400", "run_type": "aggregate", "aggregate_name": "median", "real_time": 8.0, "time_unit": "us"},
    {"name": "BM_A/cells:400_mean", "run_name": "BM_A/cells:400", "run_type": "aggregate", "aggregate_name": "mean", "real_time": 99.0, "time_unit": "us"},
    {"name": "BM_Heap/1000", "run_type": "iteration", "real_time": 1.0, "time_unit": "ns"}
  ]})");
  const auto series = fig::scaling_series(j);
  ASSERT_EQ(series.size(), 1u);
  EXPECT_EQ(series[0].family, "BM_A");
  ASSERT_EQ(series[0].points.size(), 2u);
  EXPECT_EQ(series[0].points[0].cells, 100.0);
  EXPECT_DOUBLE_EQ(series[0].points[0].seconds, 2e-6);
  EXPECT_DOUBLE_EQ(series[0].points[1].seconds, 8e-6);  // the median aggregate, not the mean
  EXPECT_EQ(series[0].points[1].bytes.at("workspace_bytes"), 3200.0);
  // The bench's scaling benchmarks: the size is the last name argument and `cells` a counter.
  const auto counted = fig::scaling_series(nlohmann::json::parse(R"({"benchmarks": [
    {"name": "BM_ScalingStatic/astar/150", "run_type": "iteration", "real_time": 1.5, "time_unit": "ms", "cells": 22500, "bytes_per_cell": 20},
    {"name": "BM_ScalingStatic/astar/300", "run_type": "iteration", "real_time": 6.0, "time_unit": "ms", "cells": 90000, "bytes_per_cell": 20}]})"));
  ASSERT_EQ(counted.size(), 1u);
  EXPECT_EQ(counted[0].family, "BM_ScalingStatic/astar");
  ASSERT_EQ(counted[0].points.size(), 2u);
  EXPECT_EQ(counted[0].points[1].cells, 90000.0);
  EXPECT_DOUBLE_EQ(counted[0].points[1].seconds, 6e-3);
  EXPECT_DOUBLE_EQ(counted[0].points[1].bytes.at("bytes (per cell x cells)"), 20.0 * 90000);
  EXPECT_THROW(fig::scaling_series(nlohmann::json::object()), urabench::core::InputError);
  EXPECT_THROW(fig::scaling_series(nlohmann::json::parse(R"({"benchmarks": [{"name": "BM/cells:4", "time_unit": "us"}]})")),
               urabench::core::InputError);
  EXPECT_THROW(fig::read_scaling_series("/nonexistent/bench.json"), urabench::core::InputError);
}

TEST(RunReport, ParagraphStatesTheDifferenceFromThePaper) {
  urabench::analysis::SummaryRow row;
  row.kind = "static";
  row.dataset = "mrd";
  row.planner = "urastar";
  row.problems = 4;
  row.successes = 4;
  row.success_rate = 100.0;
  row.normalized_length = {1.5, 1.4, 1.6, 4};  // the paper: 1.25, so +20 %
  row.path_accuracy = {50.0, 40.0, 60.0, 4};
  urabench::analysis::SummaryRow synthetic = row;
  synthetic.dataset = "synthetic";
  const auto cs = fig::compare_with_paper({row, synthetic});
  ASSERT_EQ(cs.size(), 1u);
  EXPECT_DOUBLE_EQ(cs[0].paper_length, 1.25);
  const auto paragraphs = fig::difference_paragraphs(cs, {row, synthetic});
  std::string text;
  for (const auto& p : paragraphs) text += p + "\n";
  EXPECT_NE(text.find("+20.0 %"), std::string::npos) << text;
  EXPECT_NE(text.find("URA*"), std::string::npos) << text;
  EXPECT_NE(text.find("synthetic has no published values"), std::string::npos) << text;
  EXPECT_NE(fig::difference_paragraphs({}, {synthetic}).front().find("No dataset"), std::string::npos);
}

TEST(RunReport, MarkdownAndHtmlLinkTheSameFilesAndNeedNoNetwork) {
  fig::ReportDocument doc("r <1>");
  doc.heading(2, "Figures");
  doc.image("figures/a b.png", "paths & <failures>");
  doc.link("table_static.md", "table");
  doc.table({"a", "b|c"}, {{"1", "2"}});
  const std::string md = doc.markdown(), html = doc.html();
  EXPECT_NE(md.find("![paths & <failures>](figures/a%20b.png)"), std::string::npos) << md;
  EXPECT_NE(md.find("| a | b\\|c |"), std::string::npos) << md;
  EXPECT_NE(html.find(R"(<img src="figures/a b.png")"), std::string::npos) << html;
  EXPECT_NE(html.find("paths &amp; &lt;failures&gt;"), std::string::npos);
  EXPECT_NE(html.find("<title>r &lt;1&gt;</title>"), std::string::npos);
  EXPECT_EQ(html.find("http"), std::string::npos);  // no external resource of any kind
  EXPECT_EQ(html.find("<script"), std::string::npos);
}

// End to end: `urabench run --figures` on the quick experiment, then checks on what it drew.
class FiguresCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("urabench_figures_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(FiguresCommand, RunWithFiguresDrawsEveryPathOnItsCells) {
  const fs::path quick = fs::path(URABENCH_SOURCE_DIR) / "experiments/quick.toml";
  const auto r = urabench::testing::run_urabench("run --quiet --threads 2 --figures --config " + quick.string() +
                                                 " --out " + (dir_ / "run").string());
  ASSERT_EQ(r.status, 0) << r.out;
  const fs::path run = dir_ / "run";
  ASSERT_TRUE(fs::exists(run / "report.md"));
  ASSERT_TRUE(fs::exists(run / "report.html"));

  // Every figure the report shows exists.
  std::ifstream md_in(run / "report.md");
  const std::string md((std::istreambuf_iterator<char>(md_in)), {});
  std::set<std::string> images;
  const std::regex image_link(R"(!\[[^\]]*\]\(([^)]+)\))");
  for (auto it = std::sregex_iterator(md.begin(), md.end(), image_link); it != std::sregex_iterator(); ++it) {
    images.insert((*it)[1]);
  }
  EXPECT_EQ(images.size(), 6u + 4u + 1u);  // 3 images x 2 problems, 2 kinds x 2 distributions, URA* anytime
  for (const auto& i : images) EXPECT_TRUE(fs::exists(run / i)) << i;

  // The quick experiment: astar, astar30, urastar, then dstarlite; panels are image, prediction,
  // one per planner, all paths: 7 panels of 300 px and the colour bar.
  const std::string key_prefix = "synthetic/test/synthetic-000/0/";
  const cv::Mat figure = cv::imread((run / "figures/synthetic/paths_synthetic-000_p0.png").string());
  ASSERT_FALSE(figure.empty());
  EXPECT_EQ(figure.cols, 2 * fig::kFigureMargin + 7 * 300 + 7 * fig::kFigureGap + 70);
  EXPECT_GT(figure.rows, fig::kFigureMargin + fig::kTitleHeight + fig::kCaptionHeight + 300);

  std::ifstream paths_in(run / "paths.jsonl");
  std::string line;
  int checked = 0;
  const std::vector<std::string> planners = {"astar", "astar30", "urastar", "dstarlite"};
  while (std::getline(paths_in, line)) {
    const auto j = nlohmann::json::parse(line);
    const std::string key = j["key"];
    if (key.rfind(key_prefix, 0) != 0) continue;
    const std::string planner = key.substr(key_prefix.size());
    const auto index = static_cast<std::size_t>(std::find(planners.begin(), planners.end(), planner) - planners.begin());
    ASSERT_LT(index, planners.size()) << planner;
    const auto& path = j["path"];
    if (path.empty()) continue;
    const int panel_x = fig::kFigureMargin + static_cast<int>(2 + index) * (300 + fig::kFigureGap);
    const int panel_y = fig::kFigureMargin + fig::kTitleHeight + fig::kCaptionHeight;
    const Cell start{path.front()[0], path.front()[1]}, goal{path.back()[0], path.back()[1]};
    for (const auto& p : path) {
      const Cell c{p[0], p[1]};
      // The start and goal markers (radius 6 px with antialiasing, i.e. up to 16 cells) cover the path there.
      if (std::max(std::abs(c.x - start.x), std::abs(c.y - start.y)) <= 18) continue;
      if (std::max(std::abs(c.x - goal.x), std::abs(c.y - goal.y)) <= 18) continue;
      const int px = panel_x + static_cast<int>(std::floor((c.x + 0.5) / 2.0));
      const int py = panel_y + static_cast<int>(std::floor((c.y + 0.5) / 2.0));
      ASSERT_EQ(figure.at<cv::Vec3b>(py, px), bgr(fig::series_colour(index))) << planner << " cell " << c.x << "," << c.y;
      ++checked;
    }
  }
  EXPECT_GT(checked, 100);

  // Figures alone again, with a benchmark file and a prediction folder.
  const fs::path pred = dir_ / "pred";
  fs::create_directories(pred);
  cv::imwrite((pred / "synthetic-000.png").string(), cv::Mat(600, 600, CV_8U, cv::Scalar(200)));
  std::ofstream(dir_ / "bench.json") << R"({"benchmarks": [
    {"name": "BM_A/cells:10000", "run_type": "iteration", "real_time": 10, "time_unit": "us", "workspace_bytes": 1e5},
    {"name": "BM_A/cells:1000000", "run_type": "iteration", "real_time": 1000, "time_unit": "us", "workspace_bytes": 1e7}]})";
  const auto f = urabench::testing::run_urabench("figures " + run.string() + " --image synthetic/test/synthetic-000 --problems 1"
                                                 " --pred unet=" + pred.string() + " --bench " + (dir_ / "bench.json").string());
  ASSERT_EQ(f.status, 0) << f.out;
  const cv::Mat seg = cv::imread((run / "figures/synthetic/segmentation_synthetic-000.png").string());
  EXPECT_EQ(seg.cols, 2 * fig::kFigureMargin + 3 * 300 + 3 * fig::kFigureGap + 70);  // image, unet, ground truth
  EXPECT_TRUE(fs::exists(run / "figures/bench/scaling_time.svg"));
  EXPECT_TRUE(fs::exists(run / "figures/bench/scaling_memory.png"));
  std::ifstream svg_in(run / "figures/bench/scaling_time.svg");
  const std::string svg((std::istreambuf_iterator<char>(svg_in)), {});
  EXPECT_NE(svg.find("cells^1.00"), std::string::npos);  // 100x the cells, 100x the time

  // A run that carries its models' learning curve shows it in the report; a broken one is named.
  std::ofstream(run / "learning_curve.csv") << "member,epoch,loss,val_dice_loss,val_iou,seconds,learning_rate\n"
                                               "unet,1,1.5,0.9,0.10,20,0.002\nunet,2,1.2,0.8,0.25,20,0.001\n"
                                               "deeplabv3plus,1,1.4,0.95,0.05,60,0.002\n";
  const auto lc = urabench::testing::run_urabench("figures " + run.string() + " --problems 0");
  ASSERT_EQ(lc.status, 0) << lc.out;
  EXPECT_TRUE(fs::exists(run / "figures/learning_curve_loss.png"));
  EXPECT_TRUE(fs::exists(run / "figures/learning_curve_val_iou.svg"));
  std::ifstream report_in(run / "report.md");
  const std::string report((std::istreambuf_iterator<char>(report_in)), {});
  EXPECT_NE(report.find("figures/learning_curve_loss.png"), std::string::npos) << report;
  std::ofstream(run / "learning_curve.csv") << "member,epoch,loss\nunet,1,x\n";
  const auto broken = urabench::testing::run_urabench("figures " + run.string() + " --problems 0");
  EXPECT_EQ(broken.status, 2) << broken.out;
  EXPECT_NE(broken.out.find("learning_curve.csv:1"), std::string::npos) << broken.out;
  fs::remove(run / "learning_curve.csv");

  const auto bad = urabench::testing::run_urabench("figures " + run.string() + " --pred unet");
  EXPECT_EQ(bad.status, 2) << bad.out;
  EXPECT_NE(bad.out.find("expected MODEL=DIR"), std::string::npos) << bad.out;
  const auto missing = urabench::testing::run_urabench("figures " + (dir_ / "nothing").string());
  EXPECT_EQ(missing.status, 2) << missing.out;
}

}  // namespace
