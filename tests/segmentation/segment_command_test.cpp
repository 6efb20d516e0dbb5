// Runs the real `urabench segment train|predict|eval` on a fake MRD tree of synthetic scenes.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "support/run_cli.hpp"
#include "segmentation/synthetic_scene.hpp"

namespace {

namespace fs = std::filesystem;

using urabench::testing::CommandRun;

CommandRun run(const std::string& args) { return urabench::testing::run_urabench(args); }

std::string read(const fs::path& f) {
  std::ifstream in(f);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void write_pair(const fs::path& root, const std::string& split, const std::string& stem, std::uint64_t seed) {
  const auto scene = urabench::test::synthetic_scene(96, 96, seed);
  cv::Mat bgr;
  cv::cvtColor(scene.rgb, bgr, cv::COLOR_RGB2BGR);
  fs::create_directories(root / "mrd" / "png" / split);
  fs::create_directories(root / "mrd" / "png" / (split + "_labels"));
  cv::imwrite((root / "mrd" / "png" / split / (stem + (seed % 2 ? ".jpg" : ".png"))).string(), bgr);
  cv::imwrite((root / "mrd" / "png" / (split + "_labels") / (stem + ".png")).string(), scene.label * 255);
}

TEST(SegmentCommand, TrainPredictEvalWritesTableOne) {
  const fs::path d = fs::temp_directory_path() / ("urabench_segment_cmd_" + std::to_string(::getpid()));
  fs::remove_all(d);
  // Literal names: GCC 12 at -O3 warns falsely (-Wrestrict) on "t" + std::to_string(i).
  std::uint64_t seed = 100;
  for (const char* stem : {"t0", "t1", "t2", "t3"}) write_pair(d / "data", "train", stem, seed++);
  for (const char* stem : {"s0", "s1"}) write_pair(d / "data", "test", stem, seed++);
  const std::string data = " --data " + (d / "data").string();

  for (const std::string arch : {"unet", "deeplabv3plus"}) {
    const CommandRun t = run("segment train --dataset mrd --split train --arch " + arch +
                             " --encoder resnet18 --profile smoke --epochs 1 --val-count 1 --device cpu --out " +
                             (d / arch).string() + data);
    ASSERT_EQ(t.status, 0) << t.out;
    EXPECT_NE(t.out.find("epoch 1/1"), std::string::npos) << t.out;
    EXPECT_NE(read(d / arch / "data.txt").find("val "), std::string::npos);
  }
  const std::string predict = "segment predict --device cpu --model " + (d / "unet" / "model.pt").string() +
                              " --model " + (d / "deeplabv3plus" / "model.pt").string() + " --images " +
                              (d / "data" / "mrd" / "png" / "test").string() + " --out " + (d / "pred").string();
  const CommandRun p = run(predict);
  ASSERT_EQ(p.status, 0) << p.out;
  for (const char* m : {"unet", "deeplabv3plus", "ensemble"}) {
    for (const char* suffix : {".npy", "_prob.png", "_mask.png"}) {
      EXPECT_TRUE(fs::exists(d / "pred" / m / (std::string("s0") + suffix))) << m << suffix;
    }
  }
  const CommandRun again = run(predict);
  ASSERT_EQ(again.status, 0) << again.out;
  EXPECT_NE(again.out.find("(cached)"), std::string::npos) << again.out;

  const CommandRun e = run("segment eval --dataset mrd --split test --pred " + (d / "pred").string() + data);
  ASSERT_EQ(e.status, 0) << e.out;
  const std::string md = read(d / "pred" / "table_segmentation.md");
  for (const char* s : {"U-Net", "DeepLabV3+", "Ensemble", "0.1820", "No-data"}) {
    EXPECT_NE(md.find(s), std::string::npos) << s << "\n" << md;
  }
  EXPECT_TRUE(fs::exists(d / "pred" / "table_segmentation.tex"));
  EXPECT_TRUE(fs::exists(d / "pred" / "table_segmentation.csv"));

  // Bad input: a grayscale image, a model file of another kind, an unknown profile.
  cv::imwrite((d / "gray.png").string(), cv::Mat(32, 32, CV_8U, cv::Scalar(9)));
  const CommandRun g = run("segment predict --device cpu --model " + (d / "unet" / "model.pt").string() +
                           " --images " + (d / "gray.png").string() + " --out " + (d / "p2").string());
  EXPECT_EQ(g.status, 2) << g.out;
  EXPECT_NE(g.out.find("grayscale"), std::string::npos) << g.out;
  const CommandRun w = run("segment predict --device cpu --model " + (d / "unet" / "metrics.csv").string() +
                           " --images " + (d / "data" / "mrd" / "png" / "test").string() + " --out " + (d / "p3").string());
  EXPECT_EQ(w.status, 2) << w.out;
  EXPECT_FALSE(fs::exists(d / "p3" / "unet")) << "a bad model file must fail before any map is written";
  // A folder with one image too small for the networks: refused by name before any map is written.
  fs::create_directories(d / "small");
  fs::copy_file(d / "data" / "mrd" / "png" / "test" / "s0.png", d / "small" / "a.png");
  cv::imwrite((d / "small" / "b.png").string(), cv::Mat(20, 48, CV_8UC3, cv::Scalar(9, 9, 9)));
  const CommandRun s = run("segment predict --device cpu --model " + (d / "unet" / "model.pt").string() +
                           " --images " + (d / "small").string() + " --out " + (d / "p4").string());
  EXPECT_EQ(s.status, 2) << s.out;
  EXPECT_NE(s.out.find("b.png"), std::string::npos) << s.out;
  EXPECT_NE(s.out.find("too small"), std::string::npos) << s.out;
  EXPECT_FALSE(fs::exists(d / "p4" / "unet" / "a.npy")) << "nothing is written before the whole folder is checked";
  const CommandRun u = run("segment train --profile huge --out " + (d / "x").string() + data);
  EXPECT_EQ(u.status, 2) << u.out;
  fs::remove_all(d);
}

}  // namespace
