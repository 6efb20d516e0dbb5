// No hang, no wrap (docs/reliability.md, "Parameters"): every numeric parameter of every planner,
// replanner, the simulation and the probability sources has a declared range checked when it is
// read; integers never wrap; URA*'s and URD*'s ARA* pass count is bounded up front.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <limits>
#include <nlohmann/json.hpp>

#include "reliability/scratch.hpp"
#include "support/run_cli.hpp"
#include "urabench/core/map_io.hpp"
#include "urabench/core/param_range.hpp"
#include "urabench/datasets/probability_source.hpp"
#include "urabench/planners/params.hpp"
#include "urabench/planners/registry.hpp"
#include "urabench/replanning/registry.hpp"

namespace urabench::reliability {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using nlohmann::json;

TEST(ParamRanges, IntegersNeverWrap) {
  const core::ParamRange<std::uint32_t> any_u32{};
  EXPECT_THAT(input_error([&] { core::read_in_range(json(4294967297ull), any_u32, "p"); }),
              HasSubstr("p must be in 0..4294967295, got 4294967297"));
  EXPECT_THAT(input_error([&] { core::read_in_range(json(-1), any_u32, "p"); }), HasSubstr("got -1"));
  EXPECT_THAT(input_error([&] { core::read_in_range(json(std::int64_t{1} << 40), core::ParamRange<int>{}, "p"); }),
              HasSubstr("got 1099511627776"));
  EXPECT_THAT(input_error([&] { core::read_in_range(json(1e11), core::ParamRange<int>{}, "p"); }),
              HasSubstr("p: expected an integer, got 100000000000.0"));
  EXPECT_THAT(input_error([&] { core::read_in_range(json("5"), core::ParamRange<int>{}, "p"); }),
              HasSubstr("expected an integer"));
  // The edges are accepted: the whole of 0..2^64-1 for a seed.
  EXPECT_EQ(core::read_in_range(json(std::numeric_limits<std::uint64_t>::max()), core::ParamRange<std::uint64_t>{}, "s"),
            std::numeric_limits<std::uint64_t>::max());
  EXPECT_EQ(core::read_in_range(json(-2147483648ll), core::ParamRange<int>{}, "p"), std::numeric_limits<int>::min());
}

TEST(ParamRanges, RealsAreFiniteAndWithinTheirRange) {
  const auto r = core::above(0.0, 1e9);
  EXPECT_THAT(input_error([&] { core::read_in_range(json(0.0), r, "step"); }), HasSubstr("step must be in (0, 1000000000]"));
  EXPECT_THAT(input_error([&] { core::read_in_range(json(1e308), r, "step"); }), HasSubstr("got 1e+308"));
  EXPECT_THAT(input_error([&] { core::require_in_range(std::numeric_limits<double>::quiet_NaN(), r, "step"); }),
              HasSubstr("step must be in"));
  EXPECT_DOUBLE_EQ(core::read_in_range(json(1e9), r, "step"), 1e9);
  EXPECT_DOUBLE_EQ(core::read_in_range(json(3), r, "step"), 3.0);  // an integer is a number
}

// The examples of issue 20: each refused at once, naming planner, parameter, value and range.
TEST(PlannerParams, TheIssuesExamplesAreRefusedWhenRead) {
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_THAT(input_error([] { planners::make_static_planner("urastar", {{"epsilon0", 1e308}}); }),
              AllOf(HasSubstr("urastar: parameter 'epsilon0' must be in [1, 1000000000], got 1e+308")));
  EXPECT_THAT(input_error([] { planners::make_static_planner("urastar", {{"epsilon_step", 1e-300}}); }),
              AllOf(HasSubstr("urastar: epsilon0 = 6.2 with epsilon_step = 1e-300"), HasSubstr("ARA* passes"),
                    HasSubstr("maximum of 1000")));
  EXPECT_THAT(input_error([] { planners::make_static_planner("urastar", {{"epsilon0", 1e6}, {"epsilon_step", 1.0}}); }),
              HasSubstr("1e+06 ARA* passes"));
  EXPECT_THAT(input_error([] { replanning::make_replanner("urdstar", {{"epsilon_step", 1e-300}}); }),
              AllOf(HasSubstr("urdstar: epsilon0"), HasSubstr("ARA* passes")));
  EXPECT_THAT(input_error([] { planners::make_static_planner("rrtstar", {{"iterations", 4294967297ull}}); }),
              HasSubstr("rrtstar: parameter 'iterations' must be in 0..100000000, got 4294967297"));
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 5.0);
  // The last schedule within the bound still builds: 1000 passes.
  EXPECT_NO_THROW(planners::make_static_planner("urastar", {{"epsilon0", 1000.0}, {"epsilon_step", 1.0}}));
}

// The class, not the examples: every numeric parameter that a planner reports must refuse a value
// no range admits (1e300 for a real, 2^64 - 1 for an integer, which no count of ours needs).
// A new parameter read without a range fails here.
TEST(PlannerParams, EveryNumericParameterOfEveryPlannerHasABound) {
  const auto check = [](const std::string& name, const json& defaults, auto make) {
    for (const auto& item : defaults.items()) {
      const std::string key = item.key();  // not a structured binding: clang 14 cannot capture one
      const json& value = item.value();
      if (!value.is_number()) continue;
      const json huge = value.is_number_float() ? json(1e300) : json(std::numeric_limits<std::uint64_t>::max());
      const std::string message = input_error([&] { make(json{{key, huge}}); });
      EXPECT_THAT(message, HasSubstr("'" + key + "'")) << name << "." << key;
    }
  };
  for (const std::string& name : planners::static_planner_names()) {
    check(name, planners::make_static_planner(name)->parameters(),
          [&](const json& o) { planners::make_static_planner(name, o); });
  }
  for (const std::string& name : replanning::replanner_names()) {
    check(name, replanning::make_replanner(name)->parameters(), [&](const json& o) { replanning::make_replanner(name, o); });
  }
}

TEST(SourceParams, SimulatedSourceIntegersDoNotWrap) {
  EXPECT_THAT(input_error([] {
                datasets::make_probability_source({{"type", "simulated"}, {"calibration_passes", 4294967297ull}});
              }),
              HasSubstr("'calibration_passes' must be in 0..20, got 4294967297"));
  EXPECT_THAT(input_error([] { datasets::make_probability_source({{"type", "simulated"}, {"recall", 1e308}}); }),
              HasSubstr("'recall' must be in [0, 1]"));
}

// Through the real executable: exit 2, nothing written, for the simulation's loop bounds.
class BadParamConfigs : public Scratch {
 protected:
  testing::CommandRun run_config(const std::string& text) {
    const std::string problems = std::string(URABENCH_SOURCE_DIR) + "/datasets/problems/synthetic-test.csv";
    const auto file = write("e.toml", text + "[[datasets]]\nname = \"synthetic\"\nproblems = \"" + problems +
                                          "\"\nmax_images = 1\nmax_problems_per_image = 1\n");
    return testing::run_urabench("run --quiet --config " + file.string() + " --out " + (dir_ / "out").string());
  }
};

TEST_F(BadParamConfigs, SimulationLoopBoundsAreCheckedBeforeTheRun) {
  const std::string replanner = "[[replanners]]\nname = \"dstarlite\"\n";
  struct Row {
    std::string simulation, expected;
  };
  for (const Row& row : std::vector<Row>{
           {"sensor_rays = 1e11", "simulation: parameter 'sensor_rays': expected an integer, got 100000000000.0"},
           {"sensor_rays = 4294967297", "simulation: parameter 'sensor_rays' must be in 1..100000, got 4294967297"},
           {"sensor_rays = 0", "simulation: parameter 'sensor_rays' must be in 1..100000, got 0"},
           {"sensor_radius = 4294967396", "'sensor_radius' must be in 0..20000"},
           {"max_steps = 1000000000000", "'max_steps' must be in 0..100000000"},
           {"max_steps = -1", "'max_steps' must be in 0..100000000, got -1"},
       }) {
    const auto t0 = std::chrono::steady_clock::now();
    const auto r = run_config("[simulation]\n" + row.simulation + "\n" + replanner);
    EXPECT_EQ(r.status, 2) << row.simulation << "\n" << r.out;
    EXPECT_THAT(r.out, HasSubstr(row.expected)) << row.simulation;
    EXPECT_FALSE(fs::exists(dir_ / "out" / "records.jsonl")) << row.simulation;
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 30.0) << row.simulation;
  }
}

TEST_F(BadParamConfigs, PlannerParametersInTheConfigAreRefusedWithTheirRange) {
  const auto r = run_config("[[planners]]\nname = \"urastar\"\nparams = { epsilon0 = 1e308 }\n");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_THAT(r.out, HasSubstr("urastar: parameter 'epsilon0' must be in [1, 1000000000], got 1e+308"));
  const auto wrap = run_config("[[planners]]\nname = \"rrtstar\"\nparams = { iterations = 4294967297 }\n");
  EXPECT_EQ(wrap.status, 2) << wrap.out;
  EXPECT_THAT(wrap.out, HasSubstr("got 4294967297"));
}

TEST_F(BadParamConfigs, PlanParamOverridesAreCheckedAlike) {
  const auto p = dir_ / "p.png";
  core::write_probability_png16(p, core::ProbabilityGrid(16, 16, 0.9f));
  const auto r = testing::run_urabench("plan --prob " + p.string() +
                                       " --grid 16 --start 1,1 --goal 14,14 --planner urastar --param epsilon_step=1e-300");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_THAT(r.out, HasSubstr("ARA* passes"));
}

}  // namespace
}  // namespace urabench::reliability
