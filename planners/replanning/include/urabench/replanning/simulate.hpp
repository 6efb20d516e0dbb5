#pragma once
// The move-sense-replan loop shared by every replanner (one place, so that RRA*, D* Lite and URD*
// are compared under exactly the same robot and sensor): the robot senses at the start, the
// replanner builds its first plan, then the robot moves one 8-neighbour cell per step along the
// plan, senses, and the changed cells go to the replanner. The run ends at the goal (success),
// when the replanner has no path in its belief, or at the step limit (both failures).
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "urabench/core/grid.hpp"
#include "urabench/replanning/belief.hpp"
#include "urabench/replanning/ray_cast_sensor.hpp"
#include "urabench/replanning/replanner.hpp"

namespace urabench::replanning {

struct ReplanningProblem {
  const core::ProbabilityGrid* prediction = nullptr;  // M(s) from the aerial image
  const core::BinaryGrid* ground_truth = nullptr;     // 1 = traversable, what the sensor reveals
  core::Cell start;
  core::Cell goal;
};

// What the loop shows an observer after each replan (tests check the plan against an oracle).
struct ReplanEvent {
  const Replanner& replanner;
  const BeliefMap& belief;
  core::Cell robot;
  std::uint64_t step;  // 0 for the initial plan
};

struct SimulationOptions {
  int sensor_radius = 100;  // cells (the paper)
  int sensor_rays = 500;    // the paper; the authors' D* Lite used 300
  RayPattern sensor_pattern = RayPattern::urabench;  // "authors": their ray angles, end points, Bresenham
  // false ("all"): every observed cell gets its true state; true ("obstacles", the authors' D* Lite
  // and URD*): only the obstacles found (RayCastSensor::set_obstacles_only).
  bool sensor_obstacles_only = false;
  std::uint64_t max_steps = 0;  // 0: 10 * (width + height)
  // How `replans` is counted: false (urabench, "urabench"): moves at which the sensor changed a
  // cell, plus tree resets; true ("authors"): as the authors' code of the replanner counted
  // (Replanner::authors_replans: RRA*'s repairs, the loop's count for D* Lite and URD*).
  bool authors_counting = false;
  bool keep_final_belief = false;
  bool keep_replan_times = false;
  // Called after the initial plan and after every replan; may throw to stop the run.
  std::function<void(const ReplanEvent&)> on_replan;
};

// One record per run (DESIGN.md "Harness records"); normalized length and path accuracy come from
// analysis::measure_path(result.path, result.reached_goal, start, goal, ground_truth).
struct ReplanningResult {
  bool reached_goal = false;
  std::string failure;               // empty on success
  std::vector<core::Cell> path;      // the traversed cells, start..end of the run
  std::uint64_t steps = 0;           // moves made
  std::uint64_t replans = 0;         // moves at which the sensor changed a cell, plus tree resets
  std::uint64_t sensor_replans = 0;  // of which: moves at which the sensor changed a cell
  std::uint64_t tree_resets = 0;     // URD* only
  std::uint64_t repairs = 0;         // RRA*: repair searches (Replanner::repairs)
  std::uint64_t expanded = 0;        // total, initial plan included
  std::uint64_t initial_expanded = 0;
  std::uint64_t replan_expanded = 0;
  double initial_seconds = 0.0;
  double replan_seconds = 0.0;       // total over replans
  double max_replan_seconds = 0.0;   // worst single replan
  std::uint64_t cells_revealed = 0;  // distinct cells the sensor observed
  std::uint64_t cells_changed = 0;   // belief changes pushed to the replanner
  BeliefSpec belief;
  std::vector<double> replan_seconds_each;   // with keep_replan_times
  std::optional<BeliefMap> final_belief;     // with keep_final_belief

  // The scalar fields (not path, times list or belief) as a record.
  nlohmann::json to_json() const;
};

// Throws core::InputError for a malformed problem: missing grids, different sizes, start or goal
// outside the grid, a start that is an obstacle in the ground truth, bad sensor settings.
ReplanningResult simulate(const ReplanningProblem& problem, Replanner& replanner,
                          const SimulationOptions& options = {});

}  // namespace urabench::replanning
