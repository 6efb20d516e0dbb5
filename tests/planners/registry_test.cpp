#include "urabench/planners/registry.hpp"

#include <gtest/gtest.h>

#include "urabench/core/error.hpp"

namespace urabench::planners {
namespace {

TEST(Registry, KnowsThePaperPlannersAndMakesThemByName) {
  const auto names = static_planner_names();
  for (const char* n : {"astar", "astar30", "dijkstra", "wastar"}) {
    EXPECT_NE(std::find(names.begin(), names.end(), n), names.end()) << n;
    auto p = make_static_planner(n);
    EXPECT_EQ(p->name(), n);
  }
  EXPECT_FLOAT_EQ(make_static_planner("astar30")->parameters().at("threshold").get<float>(), 0.3f);
  EXPECT_EQ(make_static_planner("dijkstra")->parameters().at("heuristic"), "zero");
}

TEST(Registry, UnknownNameListsKnownOnes) {
  try {
    make_static_planner("nope");
    FAIL();
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("astar30"), std::string::npos) << e.what();
  }
}

TEST(Registry, ParameterOverridesAreTypeCheckedAndUnknownKeysRejected) {
  auto p = make_static_planner("astar", {{"weight", 1.5}, {"heuristic", "euclidean"}});
  EXPECT_DOUBLE_EQ(p->parameters().at("weight").get<double>(), 1.5);
  EXPECT_EQ(p->parameters().at("heuristic"), "euclidean");
  EXPECT_THROW(make_static_planner("astar", {{"wieght", 1.5}}), core::InputError);
  EXPECT_THROW(make_static_planner("astar", {{"weight", "heavy"}}), core::InputError);
  EXPECT_THROW(make_static_planner("astar", {{"heuristic", "manhattan"}}), core::InputError);
  EXPECT_THROW(make_static_planner("astar", {{"threshold", 2.0}}), core::InputError);
}

}  // namespace
}  // namespace urabench::planners
