#include "urabench/planners/ompl_rrtstar.hpp"

#include <fmt/format.h>
#include <ompl/base/MotionValidator.h>
#include <ompl/base/PlannerData.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateSampler.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <mutex>

#include "urabench/core/bresenham.hpp"
#include "urabench/core/error.hpp"
#include "urabench/planners/params.hpp"

namespace urabench::planners {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

// The binary map as OMPL sees it: a state is valid iff its cell is traversable.
struct BinaryMap {
  const core::ProbabilityGrid* m;
  float threshold;
  Cell cell_of(const ob::State* s) const {
    const auto* v = s->as<ob::RealVectorStateSpace::StateType>()->values;
    return {std::clamp(static_cast<int>(std::floor(v[0])), 0, m->width() - 1),
            std::clamp(static_cast<int>(std::floor(v[1])), 0, m->height() - 1)};
  }
  bool free(Cell c) const { return (*m)[c] >= threshold; }
};

// A motion is valid iff every cell of the Bresenham line between the two states' cells is free.
class BresenhamMotionValidator final : public ob::MotionValidator {
 public:
  BresenhamMotionValidator(const ob::SpaceInformationPtr& si, BinaryMap map) : ob::MotionValidator(si), map_(map) {}
  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    const bool ok = core::bresenham(map_.cell_of(s1), map_.cell_of(s2), [&](Cell c) { return map_.free(c); });
    ok ? ++valid_ : ++invalid_;
    return ok;
  }
  bool checkMotion(const ob::State* s1, const ob::State* s2, std::pair<ob::State*, double>& last_valid) const override {
    const auto line = core::bresenham_line(map_.cell_of(s1), map_.cell_of(s2));
    std::size_t k = 0;
    while (k < line.size() && map_.free(line[k])) ++k;
    if (k == line.size()) {
      ++valid_;
      return true;
    }
    const double fraction = k == 0 || line.size() < 2 ? 0.0 : static_cast<double>(k - 1) / static_cast<double>(line.size() - 1);
    if (last_valid.first != nullptr) si_->getStateSpace()->interpolate(s1, s2, fraction, last_valid.first);
    last_valid.second = fraction;
    ++invalid_;
    return false;
  }

 private:
  BinaryMap map_;
};

// Uniform samples over the map (and the goal with probability goal_bias) from a generator seeded
// per problem, so a plan does not depend on how many OMPL generators the process made before.
class SeededMapSampler final : public ob::StateSampler {
 public:
  SeededMapSampler(const ob::StateSpace* space, std::uint64_t seed, double goal_bias, Cell goal)
      : ob::StateSampler(space), goal_bias_(goal_bias), goal_(goal) {
    rng_.setLocalSeed(static_cast<std::uint_fast32_t>(seed ^ (seed >> 32)));
  }
  void sampleUniform(ob::State* state) override {
    auto* v = state->as<ob::RealVectorStateSpace::StateType>()->values;
    const auto& b = space_->as<ob::RealVectorStateSpace>()->getBounds();
    const bool to_goal = rng_.uniform01() < goal_bias_;
    const double x = rng_.uniformReal(b.low[0], b.high[0]), y = rng_.uniformReal(b.low[1], b.high[1]);
    v[0] = to_goal ? goal_.x + 0.5 : x;
    v[1] = to_goal ? goal_.y + 0.5 : y;
  }
  void sampleUniformNear(ob::State* state, const ob::State* near, double distance) override {
    auto* v = state->as<ob::RealVectorStateSpace::StateType>()->values;
    const auto* n = near->as<ob::RealVectorStateSpace::StateType>()->values;
    for (int i = 0; i < 2; ++i) v[i] = rng_.uniformReal(n[i] - distance, n[i] + distance);
    space_->enforceBounds(state);
  }
  void sampleGaussian(ob::State* state, const ob::State* mean, double std_dev) override {
    auto* v = state->as<ob::RealVectorStateSpace::StateType>()->values;
    const auto* c = mean->as<ob::RealVectorStateSpace::StateType>()->values;
    for (int i = 0; i < 2; ++i) v[i] = rng_.gaussian(c[i], std_dev);
    space_->enforceBounds(state);
  }

 private:
  double goal_bias_;
  Cell goal_;
};

void configure_ompl_once() {
  static std::once_flag once;
  std::call_once(once, [] {
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    ompl::RNG::setSeed(1);  // global: fixes the generators OMPL makes itself (nearest-neighbour pivots)
  });
}

// The solution's vertices rasterised like rrtstar's path: Bresenham between consecutive cells.
std::vector<Cell> rasterise(const std::vector<Cell>& vertices) {
  std::vector<Cell> path{vertices.front()};
  for (std::size_t i = 1; i < vertices.size(); ++i) {
    core::bresenham(vertices[i - 1], vertices[i], [&](Cell c) {
      if (c != path.back()) path.push_back(c);
      return true;
    });
  }
  return path;
}

}  // namespace

OmplRrtStar::OmplRrtStar(std::string name, OmplRrtStarParams params) : name_(std::move(name)), params_(params) {}

PlanResult OmplRrtStar::plan(const PlanningProblem& problem) {
  validate_problem(problem);
  configure_ompl_once();
  const auto t0 = std::chrono::steady_clock::now();
  const core::ProbabilityGrid& m = *problem.probability;
  const BinaryMap map{&m, params_.threshold};
  PlanResult result;
  if (!map.free(problem.start) || !map.free(problem.goal)) {
    result.failure = !map.free(problem.start) ? "start cell is not traversable" : "goal cell is not traversable";
    return result;
  }

  auto space = std::make_shared<ob::RealVectorStateSpace>(2);
  ob::RealVectorBounds bounds(2);
  bounds.setLow(0, 0.0);
  bounds.setHigh(0, m.width());
  bounds.setLow(1, 0.0);
  bounds.setHigh(1, m.height());
  space->setBounds(bounds);
  const std::uint64_t seed = problem.seed;
  const double goal_bias = params_.goal_bias;
  const Cell goal = problem.goal;
  space->setStateSamplerAllocator([seed, goal_bias, goal](const ob::StateSpace* s) {
    return std::make_shared<SeededMapSampler>(s, seed, goal_bias, goal);
  });
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker([map](const ob::State* s) { return map.free(map.cell_of(s)); });
  si->setMotionValidator(std::make_shared<BresenhamMotionValidator>(si, map));
  si->setup();

  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  ob::ScopedState<ob::RealVectorStateSpace> start(space), goal_state(space);
  start[0] = problem.start.x + 0.5;
  start[1] = problem.start.y + 0.5;
  goal_state[0] = goal.x + 0.5;
  goal_state[1] = goal.y + 0.5;
  pdef->setStartAndGoalStates(start, goal_state, 0.5);  // within half a cell of the goal's centre

  auto planner = std::make_shared<og::RRTstar>(si);
  planner->setRange(params_.range);
  planner->setGoalBias(0.0);  // the sampler does the goal biasing with its seeded generator
  planner->setRewireFactor(params_.rewire_factor);
  planner->setProblemDefinition(pdef);
  planner->setup();
  const std::uint32_t iterations = params_.iterations;
  const ob::PlannerTerminationCondition ptc([&] { return planner->numIterations() >= iterations; });
  planner->solve(ptc);

  ob::PlannerData data(si);
  planner->getPlannerData(data);
  result.stats.iterations = planner->numIterations();
  result.stats.expanded = planner->numIterations();  // as rrtstar: the paper's "nodes expanded"
  result.stats.tree_size = data.numVertices();
  if (!pdef->hasExactSolution()) {
    result.failure = fmt::format("OMPL RRTstar found no exact solution after {} iterations", iterations);
  } else {
    const auto path = pdef->getSolutionPath()->as<og::PathGeometric>();
    std::vector<Cell> vertices;
    for (const ob::State* s : path->getStates()) vertices.push_back(map.cell_of(s));
    if (vertices.front() != problem.start) vertices.insert(vertices.begin(), problem.start);
    if (vertices.back() != goal) vertices.push_back(goal);
    result.path = rasterise(vertices);
    result.cost = path->length();  // OMPL's own objective: Euclidean length in continuous coordinates
    result.reached_goal = true;
  }
  result.stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

}  // namespace urabench::planners
