#include "urabench/replanning/simulate.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cstdlib>
#include <stdexcept>

#include "urabench/core/error.hpp"
#include "urabench/replanning/ray_cast_sensor.hpp"

namespace urabench::replanning {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

void validate(const ReplanningProblem& p) {
  if (p.prediction == nullptr || p.prediction->empty()) throw core::InputError("replanning problem has no prediction grid");
  if (p.ground_truth == nullptr || p.ground_truth->empty()) throw core::InputError("replanning problem has no ground truth");
  const auto& m = *p.prediction;
  const auto& t = *p.ground_truth;
  if (m.width() != t.width() || m.height() != t.height()) {
    throw core::InputError(fmt::format("prediction is {}x{} but ground truth is {}x{}", m.width(), m.height(), t.width(), t.height()));
  }
  for (const auto& [what, c] : {std::pair{"start", p.start}, std::pair{"goal", p.goal}}) {
    if (!m.contains(c)) {
      throw core::InputError(fmt::format("{} ({}, {}) is outside the {}x{} grid", what, c.x, c.y, m.width(), m.height()));
    }
  }
  if (t[p.start] == 0) {
    throw core::InputError(fmt::format("start ({}, {}) is an obstacle in the ground truth", p.start.x, p.start.y));
  }
}

}  // namespace

nlohmann::json ReplanningResult::to_json() const {
  return {{"reached_goal", reached_goal},
          {"failure", failure},
          {"steps", steps},
          {"replans", replans},
          {"sensor_replans", sensor_replans},
          {"tree_resets", tree_resets},
          {"repairs", repairs},
          {"expanded", expanded},
          {"initial_expanded", initial_expanded},
          {"replan_expanded", replan_expanded},
          {"initial_seconds", initial_seconds},
          {"replan_seconds", replan_seconds},
          {"max_replan_seconds", max_replan_seconds},
          {"cells_revealed", cells_revealed},
          {"cells_changed", cells_changed},
          {"belief", to_string(belief.kind)},
          {"belief_threshold", belief.threshold}};
}

ReplanningResult simulate(const ReplanningProblem& problem, Replanner& replanner, const SimulationOptions& options) {
  validate(problem);
  RayCastSensor sensor(options.sensor_radius, options.sensor_rays, options.sensor_pattern);
  sensor.set_obstacles_only(options.sensor_obstacles_only);
  const core::BinaryGrid& truth = *problem.ground_truth;
  const int w = truth.width(), h = truth.height();
  const std::uint64_t max_steps = options.max_steps > 0 ? options.max_steps : 10ull * static_cast<std::uint64_t>(w + h);

  ReplanningResult result;
  result.belief = replanner.belief_spec();
  BeliefMap belief(*problem.prediction, result.belief);
  std::vector<std::uint8_t> seen(truth.size(), 0);
  std::vector<std::uint32_t> changed;
  changed.reserve(4096);

  core::Cell robot = problem.start;
  result.path.push_back(robot);
  sensor.scan(robot, truth, belief, changed, seen, result.cells_revealed);
  result.cells_changed += changed.size();

  if (robot == problem.goal) {  // nothing to plan; the replanner is not asked
    result.reached_goal = true;
    if (options.keep_final_belief) result.final_belief = std::move(belief);
    return result;
  }
  {
    const auto t0 = Clock::now();
    replanner.initialise(belief, problem.start, problem.goal);
    result.initial_seconds = seconds_since(t0);
    result.initial_expanded = replanner.expansions();
    if (options.on_replan) options.on_replan(ReplanEvent{replanner, belief, robot, 0});
  }

  while (true) {
    if (robot == problem.goal) {
      result.reached_goal = true;
      break;
    }
    if (result.steps >= max_steps) {
      result.failure = fmt::format("step limit of {} moves reached", max_steps);
      break;
    }
    const auto next = replanner.next_step();
    if (!next) {
      result.failure = "no path to the goal in the robot's belief";
      break;
    }
    if (std::abs(next->x - robot.x) > 1 || std::abs(next->y - robot.y) > 1 || *next == robot || !truth.contains(*next)) {
      throw std::logic_error(fmt::format("{}: next step ({}, {}) is not an 8-neighbour of the robot ({}, {})",
                                         replanner.name(), next->x, next->y, robot.x, robot.y));
    }
    ++result.steps;
    changed.clear();
    if (truth[*next] == 0) {
      // Only possible when the sensor could not see the cell (e.g. radius 0): the robot bumps
      // into it, learns it is an obstacle and stays.
      if (belief.reveal(truth.index(*next), false)) changed.push_back(static_cast<std::uint32_t>(truth.index(*next)));
    } else {
      robot = *next;
      result.path.push_back(robot);
    }
    replanner.move_to(robot);
    sensor.scan(robot, truth, belief, changed, seen, result.cells_revealed);
    result.cells_changed += changed.size();

    const std::uint64_t resets_before = replanner.tree_resets();
    const auto t0 = Clock::now();
    replanner.update(changed);
    const double dt = seconds_since(t0);
    if (!changed.empty() || replanner.tree_resets() != resets_before) {
      if (!changed.empty()) ++result.sensor_replans;
      result.replan_seconds += dt;
      result.max_replan_seconds = std::max(result.max_replan_seconds, dt);
      if (options.keep_replan_times) result.replan_seconds_each.push_back(dt);
      if (options.on_replan) options.on_replan(ReplanEvent{replanner, belief, robot, result.steps});
    }
  }
  result.tree_resets = replanner.tree_resets();
  result.repairs = replanner.repairs();
  result.replans = options.authors_counting ? replanner.authors_replans(result.sensor_replans, result.tree_resets)
                                            : result.sensor_replans + result.tree_resets;
  result.expanded = replanner.expansions();
  result.replan_expanded = result.expanded - result.initial_expanded;
  if (options.keep_final_belief) result.final_belief = std::move(belief);
  return result;
}

}  // namespace urabench::replanning
