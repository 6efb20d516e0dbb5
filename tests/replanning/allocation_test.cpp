// The replanners' repair loops do not allocate: once a replanner has run one traverse of a
// problem (its buffers have grown), a second traverse of the same problem makes no allocation
// inside update(), over a hundred repairs and up to tens of thousands of expansions. Counted with a
// replaced global operator new, so this test has a binary of its own.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "replan_support.hpp"
#include "support/counting_new.hpp"
#include "urabench/replanning/ray_cast_sensor.hpp"
#include "urabench/replanning/registry.hpp"

namespace urabench::replanning {
namespace {

struct Traverse {
  std::size_t allocations_in_update = 0;
  std::size_t updates_with_changes = 0;
  std::uint64_t expansions = 0;
  bool reached = false;
};

// The move-sense-replan loop of simulate(), with the allocation count read around update() only.
Traverse traverse(Replanner& replanner, const testing_support::World& world) {
  const RayCastSensor sensor(8, 120);  // short range: obstacles keep appearing, so repairs keep coming
  BeliefMap belief(world.prediction, replanner.belief_spec());
  std::vector<std::uint8_t> seen(world.truth.size(), 0);
  std::vector<std::uint32_t> changed;
  changed.reserve(world.truth.size());
  std::uint64_t revealed = 0;
  core::Cell robot = world.start;
  sensor.scan(robot, world.truth, belief, changed, seen, revealed);
  replanner.initialise(belief, robot, world.goal);
  const std::uint64_t after_initial = replanner.expansions();
  Traverse t;
  for (int step = 0; step < 4 * (world.truth.width() + world.truth.height()) && robot != world.goal; ++step) {
    const auto next = replanner.next_step();
    if (!next) break;
    if (world.truth[*next] != 0) robot = *next;
    replanner.move_to(robot);
    changed.clear();
    sensor.scan(robot, world.truth, belief, changed, seen, revealed);
    const std::size_t before = urabench::testing::allocation_count.load();
    replanner.update(changed);
    t.allocations_in_update += urabench::testing::allocation_count.load() - before;
    t.updates_with_changes += changed.empty() ? 0 : 1;
  }
  t.expansions = replanner.expansions() - after_initial;
  t.reached = robot == world.goal;
  return t;
}

TEST(ReplannerAllocations, RepairsAllocateNothingOnceBuffersHaveGrown) {
  for (const std::string name : {"dstarlite", "rrastar", "urdstar"}) {
    for (std::uint64_t seed = 3; seed <= 5; ++seed) {
      auto world = testing_support::random_world(seed, 160, 140, 0.44f);
      world.start = {2, 2};  // corner to corner: a long traverse with many discoveries
      world.goal = {157, 137};
      world.truth[world.start] = world.truth[world.goal] = 1;
      const auto replanner = make_replanner(name);
      traverse(*replanner, world);  // grows every buffer to this problem
      const Traverse t = traverse(*replanner, world);
      SCOPED_TRACE(name + " seed " + std::to_string(seed));
      ASSERT_TRUE(t.reached);
      ASSERT_GT(t.updates_with_changes, 50u);  // not vacuous: many repairs, and search work in them
      EXPECT_GT(t.expansions, 50u);
      EXPECT_EQ(t.allocations_in_update, 0u) << "over " << t.updates_with_changes << " repairs and " << t.expansions
                                             << " expansions";
    }
  }
}

}  // namespace
}  // namespace urabench::replanning
