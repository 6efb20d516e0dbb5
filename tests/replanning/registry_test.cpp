#include "urabench/replanning/registry.hpp"

#include <gtest/gtest.h>

#include "urabench/core/error.hpp"

namespace urabench::replanning {
namespace {

TEST(ReplannerRegistry, MakesThePaperReplannersWithTheAuthorsDefaultBeliefs) {
  EXPECT_EQ(replanner_names(), (std::vector<std::string>{"rrastar", "dstarlite", "urdstar"}));
  for (const auto& n : replanner_names()) {
    EXPECT_TRUE(is_replanner(n));
    EXPECT_EQ(make_replanner(n)->name(), n);
  }
  EXPECT_FALSE(is_replanner("astar"));
  EXPECT_EQ(make_replanner("rrastar")->belief_spec().kind, BeliefKind::free);
  EXPECT_EQ(make_replanner("dstarlite")->belief_spec().kind, BeliefKind::free);
  EXPECT_EQ(make_replanner("urdstar")->belief_spec().kind, BeliefKind::probability);
  const auto urd = make_replanner("urdstar")->parameters();
  EXPECT_DOUBLE_EQ(urd.at("alpha").get<double>(), 1000.0);
  EXPECT_DOUBLE_EQ(urd.at("epsilon0").get<double>(), 6.2);
  EXPECT_DOUBLE_EQ(urd.at("diagonal_step").get<double>(), 1.1);
  EXPECT_EQ(urd.at("heuristic"), "paper");
}

TEST(ReplannerRegistry, OverridesAreCheckedAndUnknownOnesRejected) {
  EXPECT_EQ(make_replanner("dstarlite", {{"belief", "threshold"}})->belief_spec().kind, BeliefKind::threshold);
  EXPECT_THROW(make_replanner("dstarlite", {{"belief", "hopeful"}}), core::InputError);
  EXPECT_THROW(make_replanner("rrastar", {{"heuristic", 3}}), core::InputError);
  EXPECT_THROW(make_replanner("urdstar", {{"gama0", 1.0}}), core::InputError);
  EXPECT_THROW(make_replanner("urdstar", {{"epsilon0", 0.5}}), core::InputError);
  EXPECT_THROW(make_replanner("urdstar", {{"diagonal_step", 0.0}}), core::InputError);
  try {
    make_replanner("dstar");
    FAIL();
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("urdstar"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace urabench::replanning
