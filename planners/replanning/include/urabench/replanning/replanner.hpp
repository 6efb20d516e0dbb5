#pragma once
// The interface of the replanners (RRA*, D* Lite, URD*), shaped after SBPL's incremental planners:
// the shared run loop (simulate.hpp) owns the robot, the belief and the sensor; a replanner only
// builds a plan, hears that the robot moved and which cells changed, and says where to step next.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "urabench/core/cell.hpp"
#include "urabench/planners/planner.hpp"
#include "urabench/replanning/belief.hpp"

namespace urabench::replanning {

// A planner of the catalogue (planners/catalogue.hpp): name() and parameters() from PlannerBase.
class Replanner : public planners::PlannerBase {
 public:
  // How the robot's belief starts for this replanner (a parameter with the authors' default).
  virtual BeliefSpec belief_spec() const = 0;

  // Builds the first plan from start to goal. `belief` stays alive and is updated in place by the
  // run loop until the next initialise.
  virtual void initialise(const BeliefMap& belief, core::Cell start, core::Cell goal) = 0;
  // The robot is now at `robot`: after every step, the same cell when it bumped into an obstacle
  // it had not sensed.
  virtual void move_to(core::Cell robot) = 0;
  // Called after every move with the cells whose belief changed (possibly none): repairs the plan.
  virtual void update(std::span<const std::uint32_t> changed) = 0;
  // The next cell of the current plan; nullopt when the belief has no path to the goal.
  virtual std::optional<core::Cell> next_step() const = 0;
  // The current plan robot..goal (empty when there is none) and its cost in the planner's model.
  virtual std::vector<core::Cell> current_path() const = 0;
  virtual double current_cost() const = 0;

  // Counters: states expanded since initialise (honest: every state taken off the queue and
  // expanded), and URD*'s tree resets.
  virtual std::uint64_t expansions() const = 0;
  virtual std::uint64_t tree_resets() const { return 0; }
  // Searches run to repair the plan since initialise (RRA*'s count; 0 where the replanner does
  // not keep one). With repair = "next_blocked" RRA* repairs less often than the sensor changes
  // cells, and the authors' RRA* reports these repairs as its replans.
  virtual std::uint64_t repairs() const { return 0; }
  // The run's replans as the authors' code of this planner counted them, from the run loop's own
  // counts: their D* Lite and URD* count moves at which the sensor revealed a change, plus URD*'s
  // resets (the loop's count, the default); their RRA* counts its repairs.
  virtual std::uint64_t authors_replans(std::uint64_t sensor_replans, std::uint64_t resets) const {
    return sensor_replans + resets;
  }
  // Peak memory of the planner's search state since initialise (per-cell arrays, queues, edge
  // costs; not the belief, which the run loop owns), for the <= 32 bytes-per-cell budget.
  virtual std::size_t workspace_bytes() const = 0;
};

}  // namespace urabench::replanning
