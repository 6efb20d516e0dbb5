// The `urabench` executable loads LibTorch and OMPL only in the processes that need them: it does
// not link either, and the parts that use them (`segment`, the `model` source, `ompl-rrtstar`) work
// through modules loaded on demand, with a clear error when a module is missing. PNGs are decoded
// without OpenCV's imgcodecs; JPEGs and TIFFs load its module.
#include <gtest/gtest.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <string>

#include "support/run_cli.hpp"
#include "urabench/core/map_io.hpp"
#include "urabench/core/npy.hpp"

namespace {

namespace fs = std::filesystem;
using urabench::testing::CommandRun;
using urabench::testing::run_urabench;

// stdout and stderr of a shell command.
std::string shell(const std::string& cmd) {
  FILE* pipe = popen((cmd + " 2>&1").c_str(), "r");
  std::string out;
  std::array<char, 4096> buf;
  while (pipe && std::fgets(buf.data(), buf.size(), pipe)) out += buf.data();
  if (pipe) pclose(pipe);
  return out;
}

bool mentions(const std::string& text, const std::string& what) { return text.find(what) != std::string::npos; }

class Startup : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("urabench_startup_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_ / "empty");
    const urabench::core::ProbabilityGrid m(60, 60, 0.9f);
    urabench::core::write_npy(dir_ / "prob.npy", m);
    urabench::core::write_probability_png16(dir_ / "prob.png", m);
    urabench::core::write_mask_png(dir_ / "gt.png", urabench::core::BinaryGrid(60, 60, 1));
  }
  void TearDown() override { fs::remove_all(dir_); }
  // A .npy map and no --gt: no image is decoded, so the image-codec module is not needed either.
  std::string plan(const std::string& planner) const {
    return "plan --prob " + (dir_ / "prob.npy").string() + " --grid 60 --start 5,5 --goal 50,40 --planner " + planner;
  }
  // With URABENCH_MODULE_DIR set, modules are looked for there only: an empty folder hides them.
  std::string without_modules() const { return "URABENCH_MODULE_DIR=" + (dir_ / "empty").string() + " "; }
  CommandRun run_hidden(const std::string& args) const { return run_urabench(args, without_modules()); }
  fs::path dir_;
};

TEST_F(Startup, ExecutableLinksNeitherLibTorchNorOmpl) {
  // ldd lists every shared library the loader maps at start, NEEDED entries and theirs.
  const std::string libs = shell(std::string("ldd ") + URABENCH_EXE);
  ASSERT_TRUE(mentions(libs, "libc.so")) << libs;  // ldd ran and listed the libraries
  // libopencv_imgcodecs brings GDAL, Poppler, HDF5 and ~130 more: it is a module too.
  for (const char* lib : {"libtorch", "libc10", "libompl", "libopencv_imgcodecs", "libgdal"}) {
    EXPECT_FALSE(mentions(libs, lib)) << lib << "\n" << libs;
  }
  EXPECT_TRUE(mentions(shell(std::string("ldd ") + URABENCH_IMGCODECS_MODULE), "libopencv_imgcodecs"));
#ifdef URABENCH_TORCH_MODULE
  EXPECT_TRUE(mentions(shell(std::string("ldd ") + URABENCH_TORCH_MODULE), "libtorch"));
#endif
#ifdef URABENCH_OMPL_MODULE
  EXPECT_TRUE(mentions(shell(std::string("ldd ") + URABENCH_OMPL_MODULE), "libompl"));
#endif
}

TEST_F(Startup, ModulesCarryNoRegistryAndExportOnlyEntryPoints) {
  // The registries live in the host only, so there is one of each; a module only makes objects.
  for (const std::string& module : {
           std::string(URABENCH_IMGCODECS_MODULE),
#ifdef URABENCH_TORCH_MODULE
           std::string(URABENCH_TORCH_MODULE),
#endif
#ifdef URABENCH_OMPL_MODULE
           std::string(URABENCH_OMPL_MODULE),
#endif
       }) {
    const std::string all = shell("nm -C " + module);
    ASSERT_TRUE(mentions(all, "urabench_module_abi")) << module;
    for (const char* registry : {"register_probability_source", "make_probability_source", "make_static_planner"}) {
      EXPECT_FALSE(mentions(all, registry)) << module << " defines " << registry;
    }
    const std::string exported = shell("nm -D -C --defined-only " + module);
    EXPECT_FALSE(mentions(exported, "urabench::")) << module << " exports C++ symbols:\n" << exported;
  }
}

TEST_F(Startup, CommandsWithoutHeavyLibrariesNeedNoModule) {
  CommandRun r = run_hidden("--version");
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_TRUE(mentions(r.out, "urabench 0.1.0")) << r.out;
  r = run_hidden("--help");
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_TRUE(mentions(r.out, "segment")) << r.out;
  r = run_hidden(plan("astar"));
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_TRUE(nlohmann::json::parse(r.out)["reached_goal"].get<bool>()) << r.out;
}

TEST_F(Startup, PngMapsNeedNoModule) {
  // PNGs are decoded with libpng (core/png_file.hpp): a PNG probability map and ground truth plan
  // with the modules hidden, and the dynamic loader never maps OpenCV's imgcodecs.
  const std::string args = "plan --prob " + (dir_ / "prob.png").string() + " --gt " + (dir_ / "gt.png").string() +
                           " --grid 60 --start 5,5 --goal 50,40 --planner astar";
  CommandRun r = run_hidden(args);
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_DOUBLE_EQ(nlohmann::json::parse(r.out.substr(r.out.find('{')))["path_accuracy"].get<double>(), 100.0) << r.out;
  r = run_urabench(args, "LD_DEBUG=files ");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_TRUE(mentions(r.out, "libpng16")) << r.out;  // LD_DEBUG listed the libraries it opened
  EXPECT_FALSE(mentions(r.out, "libopencv_imgcodecs")) << r.out;
  EXPECT_FALSE(mentions(r.out, "urabench_imgcodecs_module")) << r.out;
}

TEST_F(Startup, JpegAndTiffNeedTheImageCodecModule) {
  cv::imwrite((dir_ / "prob.tif").string(), cv::Mat(60, 60, CV_8U, cv::Scalar(230)));
  const std::string args = "plan --prob " + (dir_ / "prob.tif").string() + " --gt " + (dir_ / "gt.png").string() +
                           " --grid 60 --start 5,5 --goal 50,40 --planner astar";
  CommandRun r = run_urabench(args);
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_DOUBLE_EQ(nlohmann::json::parse(r.out)["path_accuracy"].get<double>(), 100.0) << r.out;
  r = run_hidden(args);
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_TRUE(mentions(r.out, "urabench: error: module urabench_imgcodecs_module not found")) << r.out;
  EXPECT_TRUE(mentions(r.out, (dir_ / "empty" / "urabench_imgcodecs_module.so").string())) << r.out;
}

TEST_F(Startup, UnknownPlannerStillListsOmplRrtStar) {
  const CommandRun r = run_hidden(plan("nope"));
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_TRUE(mentions(r.out, "unknown planner 'nope'")) << r.out;
#ifdef URABENCH_OMPL_MODULE
  EXPECT_TRUE(mentions(r.out, "ompl-rrtstar")) << r.out;
#endif
}

#ifdef URABENCH_OMPL_MODULE
TEST_F(Startup, OmplRrtStarPlansThroughItsModule) {
  const CommandRun r = run_urabench(plan("ompl-rrtstar") + " --param iterations=3000");
  ASSERT_EQ(r.status, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["planner"], "ompl-rrtstar");
  EXPECT_EQ(j["iterations"], 3000);
  EXPECT_TRUE(j["reached_goal"].get<bool>()) << r.out;
  EXPECT_EQ(j["path"].front(), (nlohmann::json{5, 5}));
  EXPECT_EQ(j["path"].back(), (nlohmann::json{50, 40}));
}

TEST_F(Startup, MissingOmplModuleIsAClearError) {
  const CommandRun r = run_hidden(plan("ompl-rrtstar"));
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_TRUE(mentions(r.out, "urabench: error: module urabench_ompl_module not found")) << r.out;
  EXPECT_TRUE(mentions(r.out, (dir_ / "empty" / "urabench_ompl_module.so").string())) << r.out;
}
#endif

#ifdef URABENCH_TORCH_MODULE
TEST_F(Startup, SegmentHelpComesFromTheModule) {
  const CommandRun r = run_urabench("segment --help");
  ASSERT_EQ(r.status, 0) << r.out;
  for (const char* sub : {"train", "predict", "eval"}) EXPECT_TRUE(mentions(r.out, sub)) << r.out;
  const CommandRun train = run_urabench("segment train --help");
  ASSERT_EQ(train.status, 0) << train.out;
  EXPECT_TRUE(mentions(train.out, "--encoder-weights")) << train.out;
}

TEST_F(Startup, ModelSourceLoadsTheModuleInRun) {
  const fs::path config = dir_ / "model.toml";
  std::ofstream(config) << "name = \"model\"\nseed = 1\ngrid = 60\n[source]\ntype = \"model\"\nmodels = [\""
                        << (dir_ / "missing.pt").string() << "\"]\n[[datasets]]\nname = \"synthetic\"\nsplit = \"test\"\n"
                        << "problems = \"" << URABENCH_SOURCE_DIR << "/datasets/problems/synthetic-test.csv\"\n"
                        << "max_images = 1\n[[planners]]\nname = \"astar\"\n";
  const std::string args = "run --quiet --config " + config.string() + " --out " + (dir_ / "out").string();
  // The module's own check of the model files runs: the source was made by the module.
  CommandRun r = run_urabench(args);
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_TRUE(mentions(r.out, "probability source 'model': model file " + (dir_ / "missing.pt").string() + " not found"))
      << r.out;
  r = run_hidden(args);
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_TRUE(mentions(r.out, "module urabench_torch_module not found")) << r.out;
}

TEST_F(Startup, MissingTorchModuleIsAClearError) {
  const CommandRun r = run_hidden("segment --help");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_TRUE(mentions(r.out, "urabench: error: module urabench_torch_module not found")) << r.out;
  EXPECT_TRUE(mentions(r.out, (dir_ / "empty" / "urabench_torch_module.so").string())) << r.out;
}
#endif

}  // namespace
