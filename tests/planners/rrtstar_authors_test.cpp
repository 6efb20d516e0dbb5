// RRT*'s authors' mode against the authors' own runs (../replanning/authors_reference.hpp): their
// RRT_star.py on the two MRD reference problems, 10 000 iterations, step 5, radius 50, the map
// thresholded at 0.5. With their random stream replayed (Python's random, seeded 0 as theirs is)
// the authors' mode grows a tree of exactly their size on both problems (the issue asks for 10 %);
// urabench's paper reading (uniform samples over the grid, rounded steering) grows a tree 9-4 times
// smaller. Other seeds give other sizes (1414-2866 and 31-128 for seeds 0-3): the tree size of one
// run says little, which is why the match is checked on their seed.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <iostream>
#include <string>

#include "../../planners/src/python_random.hpp"
#include "../replanning/authors_reference.hpp"
#include "urabench/core/error.hpp"
#include "urabench/planners/registry.hpp"

namespace urabench::planners {
namespace {

const nlohmann::json kRrtStarAuthors = {
    {"sampling", "free_new"}, {"steering", "truncate"}, {"choose_parent", "oldest"}, {"goal_connection", "line_of_sight"},
    {"collision_line", "tcod"}, {"random_stream", "authors"}};

struct Reference {
  const char* image;
  core::Cell start, goal;
};
// problems.csv of the reference run.
constexpr Reference kProblems[] = {{"18028750_15", {12, 198}, {334, 368}}, {"23429080_15", {274, 133}, {377, 380}}};

std::size_t tree_size(const urabench::testing::AuthorsProblem& p, const nlohmann::json& params, std::uint64_t seed,
                      bool* reached = nullptr) {
  auto planner = make_static_planner("rrtstar", params);
  const PlanResult r = planner->plan(PlanningProblem{&p.probability, p.start, p.goal, seed});
  if (reached) *reached = r.reached_goal;
  return r.stats.tree_size;
}

TEST(RrtStarAuthors, TreeSizeWithinTenPercentOfTheAuthors) {
  for (const Reference& ref : kProblems) {
    URABENCH_REQUIRE_AUTHORS(p, ref.image, ref.start, ref.goal);
    const auto out = urabench::testing::load_authors_output(ref.image, "static", "RRTSTAR");
    ASSERT_TRUE(out) << "RRTSTAR_0.json missing for " << ref.image;
    ASSERT_EQ(out->at("nodes_expanded").get<int>(), 10000);
    const double theirs = out->at("tree_size").get<double>();
    constexpr std::uint64_t kTheirSeed = 0;  // RRT_star.py: random.seed(0)
    bool reached = true;
    // random_stream = "authors" seeds 0 whatever the problem's seed; "python" takes the seed.
    const double ours = static_cast<double>(tree_size(p, kRrtStarAuthors, 12345, &reached));
    nlohmann::json python_stream = kRrtStarAuthors;
    python_stream["random_stream"] = "python";
    EXPECT_EQ(tree_size(p, python_stream, kTheirSeed), static_cast<std::size_t>(ours)) << ref.image;
    const double paper = static_cast<double>(tree_size(p, nlohmann::json::object(), kTheirSeed));
    std::cout << ref.image << ": tree " << ours << " (authors' mode), " << paper << " (paper reading); authors "
              << theirs << "\n";
    EXPECT_NEAR(ours, theirs, 0.10 * theirs) << ref.image;
    EXPECT_EQ(ours, theirs) << ref.image << ": the replayed stream should give their tree exactly";
    // They fail on both problems, and so does the authors' mode.
    EXPECT_EQ(reached, out->at("success").get<bool>()) << ref.image;
    // The paper reading is far from it: the check above can fail.
    EXPECT_GT(std::abs(paper - theirs), 0.10 * theirs) << ref.image;
  }
}

// What CPython 3 prints for random.seed(0); [random.getrandbits(32) for _ in range(3)], then
// random.seed(0); [random.randint(0, 599) for _ in range(6)], and the same for seed 12345678901
// (a two-word key).
TEST(RrtStarAuthors, PythonStreamIsCPythons) {
  PythonRandom a(0);
  EXPECT_EQ(a.next_uint32(), 3626764237u);
  EXPECT_EQ(a.next_uint32(), 1654615998u);
  EXPECT_EQ(a.next_uint32(), 3255389356u);
  PythonRandom b(0);
  for (const int expected : {394, 430, 41, 265, 523, 497}) EXPECT_EQ(b.randint(0, 599), expected);
  PythonRandom c(12345678901ull);
  for (const int expected : {335, 393, 362}) EXPECT_EQ(c.randint(0, 599), expected);
}

TEST(RrtStarAuthors, SwitchesAreCheckedAndRecorded) {
  for (const char* key : {"sampling", "steering", "choose_parent", "goal_connection", "collision_line", "random_stream"}) {
    EXPECT_THROW(make_static_planner("rrtstar", {{key, "other"}}), core::InputError) << key;
  }
  const auto params = make_static_planner("rrtstar", kRrtStarAuthors)->parameters();
  for (const auto& [key, value] : kRrtStarAuthors.items()) EXPECT_EQ(params.at(key), value) << key;
  const auto defaults = make_static_planner("rrtstar")->parameters();
  EXPECT_EQ(defaults.at("sampling"), "uniform");
  EXPECT_EQ(defaults.at("steering"), "round");
  EXPECT_EQ(defaults.at("choose_parent"), "cheapest");
  EXPECT_EQ(defaults.at("goal_connection"), "radius");
}

}  // namespace
}  // namespace urabench::planners
