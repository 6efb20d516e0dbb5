#pragma once
// Baseline: OMPL's geometric::RRTstar (Sucan, Moll & Kavraki 2012; Karaman & Frazzoli 2011) on the
// same binary map as our RRT*, so the two implementations can be compared on the same problems.
// Built only when OMPL is found (URABENCH_HAVE_OMPL); no OMPL type appears in this header.
// Where it differs from `rrtstar` (by OMPL's design, not by choice):
//  - states are continuous in [0, W) x [0, H), a state lies in cell (floor x, floor y);
//  - OMPL caps the radius version's rewiring radius at the range (5), so the k-nearest version
//    (OMPL's default, k = ceil(rewire_factor * e * 1.5 * log n), about 42 at n = 10 000) stands in
//    for the paper's radius 50;
//  - the goal is reached by steering onto it (goal_bias, OMPL's default 0.05), not joined through
//    a radius;
//  - the iteration count is enforced by a termination condition that reads RRTstar's own counter.
#include <cstdint>
#include <string>

#include "urabench/core/param_range.hpp"
#include "urabench/planners/params.hpp"
#include "urabench/planners/planner.hpp"

namespace urabench::planners {

struct OmplRrtStarParams {
  float threshold = 0.5f;
  double range = 5.0;  // the paper's step size
  std::uint32_t iterations = 10000;
  double goal_bias = 0.05;      // OMPL's default
  double rewire_factor = 1.1;   // OMPL's default

  // Every parameter, declared once (planners/params.hpp). iterations: the sampling loop's trip
  // count, bounded up front as for rrtstar.
  template <class V>
  void fields(V& v) {
    v.param("threshold", threshold, core::closed(0.0f, 1.0f), "a cell is traversable iff M(s) >= threshold");
    v.param("range", range, core::above(0.0, 1e6), "OMPL's range: the longest motion (cells)");
    v.param("iterations", iterations, core::closed<std::uint32_t>(0, 100'000'000), "samples drawn");
    v.param("goal_bias", goal_bias, core::closed(0.0, 1.0), "probability of sampling the goal");
    v.param("rewire_factor", rewire_factor, core::closed(1.0, 1e6), "OMPL's k-nearest rewiring factor");
  }
  nlohmann::json to_json() const { return write_params(*this); }
  OmplRrtStarParams with(const nlohmann::json& overrides, const std::string& planner) const {
    return read_params(*this, overrides, planner);
  }
};

class OmplRrtStar final : public StaticPlanner {
 public:
  OmplRrtStar(std::string name, OmplRrtStarParams params);
  std::string_view name() const override { return name_; }
  nlohmann::json parameters() const override { return params_.to_json(); }
  // Samples come from a sampler seeded with problem.seed, so a plan is reproducible; OMPL's
  // global seed (used by its nearest-neighbour structure) is fixed once per process.
  PlanResult plan(const PlanningProblem& problem) override;

 private:
  std::string name_;
  OmplRrtStarParams params_;
};

}  // namespace urabench::planners
