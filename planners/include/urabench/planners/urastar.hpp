#pragma once
// URA* (the paper, Algorithms 1-2): an anytime ARA* search (Likhachev, Gordon & Thrun 2003) on the
// continuous probability map. No cell is an obstacle, so a path always exists.
//   priority   f(s) = g(s) + eps * (d(s, goal) - alpha * M(s))      (d: Euclidean, in cells)
//   step cost  c(s -> s') = w_p * (1 - M(s')) + w_d * L,  L = 1 or sqrt(2)
// eps falls from epsilon0 by epsilon_step per pass and the last pass runs with eps = 1. Each pass is
// ARA*'s ImprovePath; OPEN and INCONS carry over between passes as in ARA* (the authors' code never
// runs a second pass and leaves eps out of the priority: PAPER-FACTS.md section 5).
// With alpha = 0 and w_d >= 1 the heuristic is admissible and consistent, and every pass is
// eps-suboptimal; with the paper's alpha = 1000 the heuristic is a traversability bias, not a bound,
// and a later pass need not be cheaper (on 37 of the 49 MRD problems the 8 passes end above a single
// eps = 1 search: docs/deviations.md). plan() returns the cheapest path over its passes.
#include <string>
#include <vector>

#include "urabench/core/param_range.hpp"
#include "urabench/planners/params.hpp"
#include "urabench/planners/planner.hpp"
#include "urabench/planners/search/ara_star.hpp"
#include "urabench/planners/search/ara_workspace.hpp"
#include "urabench/planners/search/open_list.hpp"

namespace urabench::planners {

struct UraStarParams {
  double alpha = 1000.0;      // weight of M(s) in the heuristic (authors' code)
  double epsilon0 = 6.2;      // first pass (authors' code)
  double epsilon_step = 0.8;  // decrease per pass (authors' code)
  double w_p = 1.0;           // weight of the traversability cost 1 - M(s) (the paper's cost)
  double w_d = 0.0;           // weight of the step length (0: the paper's cost has no distance term)
  double time_budget_s = 0.0;  // 0: run every pass; else stop after the pass in which it ran out
  // count_expanded: "states" (every state taken off OPEN and expanded) or "heap_pops" (as the
  // authors' URA counts: their heapq has no decrease-key, so a state whose key falls is pushed
  // again and its stale entry is popped and counted too; meant for their single pass,
  // epsilon0 = 1). Paths and costs are the same either way.
  bool count_heap_pops = false;
  // tie_breaking: among equal keys f, "h" (the smaller h, then the cell index y * width + x) or
  // "authors" (their heapq entries (f, (x, y)): the smaller x, then the smaller y). Decides which
  // of several equally cheap paths is returned; the cost is the same.
  bool authors_ties = false;

  // Every parameter, declared once (planners/params.hpp). Ranges: weights >= 0 keep step costs
  // non-negative; 1e9 keeps eps * h and the costs far from overflow; the pass count is bounded
  // in `with` (check_ara_passes).
  template <class V>
  void fields(V& v) {
    v.param("alpha", alpha, core::closed(-1e9, 1e9), "weight of M(s) in the heuristic d(s, goal) - alpha * M(s)");
    v.param("epsilon0", epsilon0, core::closed(1.0, 1e9), "inflation eps of the first ARA* pass");
    v.param("epsilon_step", epsilon_step, core::above(0.0, 1e9), "decrease of eps per pass (the last runs at 1)");
    v.param("w_p", w_p, core::closed(0.0, 1e9), "weight of the traversability cost 1 - M(s')");
    v.param("w_d", w_d, core::closed(0.0, 1e9), "weight of the step length (0: the paper's cost)");
    v.param("time_budget_s", time_budget_s, core::closed(0.0, 1e9),
            "stop after the pass in which this many seconds ran out (0: every pass)");
    v.choice("count_expanded", count_heap_pops, {{"states", false}, {"heap_pops", true}},
             "expansions counted as states expanded or as heap pops (the authors' heapq)");
    v.choice("tie_breaking", authors_ties, {{"h", false}, {"authors", true}},
             "among equal f: the smaller h, or the authors' smaller x then y");
  }
  nlohmann::json to_json() const { return write_params(*this); }
  // Applies overrides (keys as in fields) on top of *this; throws core::InputError.
  UraStarParams with(const nlohmann::json& overrides, const std::string& planner) const;
  // eps of each pass: epsilon0 - k * epsilon_step while above 1 (EpsilonDecrement::from_start),
  // then exactly 1.
  search::EpsilonSchedule schedule() const;
  std::vector<double> epsilon_schedule() const;  // schedule().all()
};

class UraStar final : public StaticPlanner {
 public:
  UraStar(std::string name, UraStarParams params);
  std::string_view name() const override { return name_; }
  nlohmann::json parameters() const override { return params_.to_json(); }
  // Throws core::InputError also when a probability the search reads lies outside [0, 1] (a
  // negative step cost); cells it never touches are not read and cannot change the result.
  PlanResult plan(const PlanningProblem& problem) override;
  const UraStarParams& params() const { return params_; }

 private:
  std::string name_;
  UraStarParams params_;
  search::AraWorkspace ws_;
  search::OpenList open_;
  std::vector<std::uint32_t> cold_;  // the rest of OPEN: states that cannot be expanded in this pass
  std::vector<Cell> pass_path_;  // the path traced after a pass, reused
};

}  // namespace urabench::planners
