#pragma once
// RRT* (Karaman & Frazzoli 2011, Algorithm 6) on the binary map "traversable iff M(s) >= 0.5",
// with the paper's constants: step size 5, rewiring radius 50 (fixed, not shrinking with n),
// 10 000 iterations, collision checks along Bresenham lines. Vertices sit on grid cells.
// Unlike the authors' code (PAPER-FACTS.md section 5) the parent is the cheapest collision-free
// neighbour, and the goal is joined to the cheapest vertex within the radius that sees it.
// Like the paper, every iteration runs (no early exit) and the best path at the end is returned.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "urabench/core/param_range.hpp"
#include "urabench/planners/params.hpp"
#include "urabench/planners/planner.hpp"
#include "urabench/planners/sampling/bucket_grid.hpp"
#include "urabench/planners/sampling/rrt_tree.hpp"

namespace urabench::planners {

struct RrtStarParams {
  float threshold = 0.5f;         // binary map, as the paper's A*
  double step_size = 5.0;         // the paper's step size (cells)
  double radius = 50.0;           // the paper's rewiring radius (cells), also the goal connection radius
  std::uint32_t iterations = 10000;
  // Probability of sampling the goal. 0 (uniform sampling, the textbook RRT*): the goal is joined
  // through the radius, so no bias is needed to reach it.
  double goal_bias = 0.0;
  // The authors' RRT* (RRT_star.py), each switch on its own; defaults are the paper's reading.
  // sampling: "uniform" (every cell of the grid, the textbook RRT*) or "free_new" (theirs: a
  // sample is redrawn until it is a traversable cell that is not yet a vertex; sampling stops
  // when no such cell is left);
  bool sample_free_new = false;
  // steering: "round" (the steered end point rounded to the nearest cell) or "truncate" (theirs:
  // int() of the absolute coordinates);
  bool steer_truncate = false;
  // choose_parent: "cheapest" (the paper) or "oldest" (theirs, a defect: their minimum is
  // overwritten by a comparison's truth value, so the first visible vertex within the radius in
  // insertion order wins);
  bool oldest_parent = false;
  // goal_connection: "radius" (a vertex within the radius that sees the goal) or
  // "line_of_sight" (theirs: any vertex that sees the goal, at any distance, after the loop).
  bool goal_any_distance = false;
  // collision_line: "urabench" (core::bresenham) or "tcod" (theirs: tcod.los.bresenham, libtcod's
  // line: the major axis is x only when |dx| > |dy|, the minor coordinate steps when the error
  // falls below 0, so exact ties stay on the major axis); both include the two end points.
  bool tcod_line = false;
  // random_stream: "urabench" (std::mt19937_64 seeded with the problem's seed; every iteration
  // draws a coin and a cell), "python" (Python's random stream seeded with the problem's seed, a
  // cell drawn as randint(0, w - 1), then randint(0, h - 1), no coin unless goal_bias > 0;
  // src/python_random.hpp) or "authors" (the same seeded 0 for every problem, as RRT_star.py's
  // random.seed(0) does, whatever the experiment's seed).
  enum class RandomStream { urabench, python, authors };
  RandomStream random_stream = RandomStream::urabench;
  bool python_stream() const { return random_stream != RandomStream::urabench; }
  bool python_seed_zero() const { return random_stream == RandomStream::authors; }

  // Every parameter, declared once (planners/params.hpp). iterations: the sampling loop's trip
  // count, bounded up front.
  template <class V>
  void fields(V& v) {
    v.param("threshold", threshold, core::closed(0.0f, 1.0f), "a cell is traversable iff M(s) >= threshold");
    v.param("step_size", step_size, core::closed(1.0, 1e6), "steering step (cells)");
    v.param("radius", radius, core::closed(1.0, 1e6), "rewiring and goal connection radius (cells), >= step_size");
    v.param("iterations", iterations, core::closed<std::uint32_t>(0, 100'000'000), "samples drawn");
    v.param("goal_bias", goal_bias, core::closed(0.0, 1.0), "probability of sampling the goal");
    v.choice("sampling", sample_free_new, {{"uniform", false}, {"free_new", true}},
             "every cell, or the authors' redraw until a free cell that is not yet a vertex");
    v.choice("steering", steer_truncate, {{"round", false}, {"truncate", true}},
             "the steered end point rounded, or truncated as the authors' int()");
    v.choice("choose_parent", oldest_parent, {{"cheapest", false}, {"oldest", true}},
             "the cheapest visible vertex in the radius, or the authors' first one");
    v.choice("goal_connection", goal_any_distance, {{"radius", false}, {"line_of_sight", true}},
             "join the goal from a vertex in the radius, or from any that sees it (the authors')");
    v.choice("collision_line", tcod_line, {{"urabench", false}, {"tcod", true}},
             "line test: core::bresenham or libtcod's line (the authors')");
    v.choice("random_stream", random_stream,
             {{"urabench", RandomStream::urabench}, {"python", RandomStream::python}, {"authors", RandomStream::authors}},
             "mt19937_64 by seed, Python's random by seed, or Python's seeded 0 (the authors')");
  }
  nlohmann::json to_json() const { return write_params(*this); }
  // Applies overrides (keys as in fields) on top of *this; throws core::InputError.
  RrtStarParams with(const nlohmann::json& overrides, const std::string& planner) const;
};

class RrtStar final : public StaticPlanner {
 public:
  RrtStar(std::string name, RrtStarParams params);
  std::string_view name() const override { return name_; }
  nlohmann::json parameters() const override { return params_.to_json(); }
  PlanResult plan(const PlanningProblem& problem) override;
  const RrtStarParams& params() const { return params_; }

  // Debug check of the tree of the last plan (see sampling::RrtTree::check), plus every tree edge
  // being collision-free. Empty when all holds. Call only while the last problem's grid is alive.
  std::string check_tree() const;

 private:
  bool traversable(Cell c) const;
  bool line_free(Cell from, Cell to) const;
  Cell steer(Cell from, Cell toward) const;
  std::int32_t choose_parent(Cell c, std::int32_t nearest);
  void rewire(std::int32_t v);
  std::vector<Cell> rasterise(std::int32_t last, Cell goal, double& cost) const;

  std::string name_;
  RrtStarParams params_;
  const core::ProbabilityGrid* map_ = nullptr;  // the last problem's grid
  sampling::RrtTree tree_;
  sampling::BucketGrid index_;
  std::vector<std::int32_t> vertex_at_;                  // per cell: the vertex there, or -1
  int vertex_at_width_ = -1;                              // grid width vertex_at_ is indexed with
  std::vector<std::pair<double, std::int32_t>> near_;    // (cost through, vertex) of a radius query
  std::vector<std::int32_t> goal_candidates_;            // vertices within the radius that see the goal
};

}  // namespace urabench::planners
