// URA*'s authors' mode against the authors' own runs (../replanning/authors_reference.hpp): their
// URA (one pass: eps never enters their priority, so epsilon0 = 1) on the two MRD reference
// problems. The path lengths must be theirs to 1e-6; with count_expanded = "heap_pops" the
// expansion count is exactly theirs (3262 and 8494: their count includes the stale entries their
// heapq pops), 11-15 % above the distinct states expanded (2846 and 7555), so the check can fail.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "../replanning/authors_reference.hpp"
#include "urabench/analysis/metrics.hpp"
#include "urabench/core/error.hpp"
#include "urabench/planners/registry.hpp"

namespace urabench::planners {
namespace {

struct Reference {
  const char* image;
  core::Cell start, goal;
};
constexpr Reference kProblems[] = {{"18028750_15", {12, 198}, {334, 368}}, {"23429080_15", {274, 133}, {377, 380}}};

TEST(UraStarAuthors, LengthAndHeapPopsAsTheAuthors) {
  for (const Reference& ref : kProblems) {
    URABENCH_REQUIRE_AUTHORS(p, ref.image, ref.start, ref.goal);
    const auto out = urabench::testing::load_authors_output(ref.image, "static", "URA");
    ASSERT_TRUE(out) << "URA_0.json missing for " << ref.image;
    const PlanningProblem problem{&p.probability, p.start, p.goal, 0};
    const PlanResult pops = make_static_planner("urastar", {{"epsilon0", 1.0}, {"count_expanded", "heap_pops"}})->plan(problem);
    const PlanResult states = make_static_planner("urastar", {{"epsilon0", 1.0}})->plan(problem);
    ASSERT_TRUE(pops.reached_goal);
    const double length = analysis::measure_path(pops.path, true, p.start, p.goal, &p.truth).path_length;
    const double theirs = out->at("nodes_expanded").get<double>();
    std::cout << ref.image << ": length " << length << " (authors " << out->at("path_length").get<double>() << "), heap pops "
              << pops.stats.expanded << ", states " << states.stats.expanded << " (authors " << theirs << ")\n";
    EXPECT_NEAR(length, out->at("path_length").get<double>(), 1e-6) << ref.image;
    EXPECT_EQ(pops.path, states.path) << ref.image;
    EXPECT_EQ(static_cast<double>(pops.stats.expanded), theirs) << ref.image;
    EXPECT_GT(std::abs(static_cast<double>(states.stats.expanded) - theirs), 0.05 * theirs) << ref.image;
    // With their heapq's tie order too (paper-authors.toml): the same length and count.
    const PlanResult xy = make_static_planner("urastar", {{"epsilon0", 1.0}, {"count_expanded", "heap_pops"},
                                                          {"tie_breaking", "authors"}})->plan(problem);
    ASSERT_TRUE(xy.reached_goal);
    EXPECT_NEAR(analysis::measure_path(xy.path, true, p.start, p.goal, &p.truth).path_length,
                out->at("path_length").get<double>(), 1e-6) << ref.image;
    EXPECT_EQ(static_cast<double>(xy.stats.expanded), theirs) << ref.image;
  }
}

TEST(UraStarAuthors, CountingIsCheckedAndRecorded) {
  EXPECT_THROW(make_static_planner("urastar", {{"count_expanded", "pushes"}}), core::InputError);
  EXPECT_EQ(make_static_planner("urastar", {{"count_expanded", "heap_pops"}})->parameters().at("count_expanded"), "heap_pops");
  EXPECT_EQ(make_static_planner("urastar")->parameters().at("count_expanded"), "states");
}

// tie_breaking = "authors" orders equal keys as their heapq entries (f, (x, y)) do. On a uniform
// map with a step-length cost every order of the 7 diagonal and 11 straight moves costs the same:
// both rules return a cheapest path, and they return different ones (so the switch is not inert).
TEST(UraStarAuthors, TieBreakingPicksAnotherOfTheEquallyCheapPaths) {
  const core::ProbabilityGrid m(30, 30, 0.5f);
  const PlanningProblem problem{&m, {2, 2}, {20, 9}, 0};
  const nlohmann::json base = {{"epsilon0", 1.0}, {"w_d", 1.0}};
  nlohmann::json authors = base;
  authors["tie_breaking"] = "authors";
  const PlanResult h = make_static_planner("urastar", base)->plan(problem);
  const PlanResult xy = make_static_planner("urastar", authors)->plan(problem);
  ASSERT_TRUE(h.reached_goal);
  ASSERT_TRUE(xy.reached_goal);
  EXPECT_NEAR(h.cost, xy.cost, 1e-9);
  EXPECT_NE(h.path, xy.path);
  EXPECT_THROW(make_static_planner("urastar", {{"tie_breaking", "fifo"}}), core::InputError);
  EXPECT_EQ(make_static_planner("urastar", authors)->parameters().at("tie_breaking"), "authors");
  EXPECT_EQ(make_static_planner("urastar")->parameters().at("tie_breaking"), "h");
}

}  // namespace
}  // namespace urabench::planners
