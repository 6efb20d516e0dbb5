#pragma once
// Heuristics of the backward replanners, measured from the robot cell s_start to a state s.
//  octile, euclidean, zero - consistent for costs of at least the move length (D* Lite, RRA*);
//  urd_paper   - URD* (paper, Algorithm 4): u(s) = d(s_start, s) / d(s_start, s_goal),
//                H = u(s) * (gamma * min(dx, dy) + |dx - dy|), h = min(H, d(s_start, s));
//  urd_authors - the same with the authors' u(s) = 1 / (d(s_start, s) / d(s_start, s_goal) + offset).
// The URD* heuristics are not consistent in general (u grows with the distance), so D* Lite's
// optimality guarantee does not hold for them; with h <= d(s_start, s) they are admissible
// whenever every move costs at least its length.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>

#include "urabench/core/cell.hpp"
#include "urabench/core/neighbourhood.hpp"

namespace urabench::replanning {

struct ReplanHeuristic {
  enum class Kind { octile, euclidean, zero, urd_paper, urd_authors };
  Kind kind = Kind::octile;
  core::Cell goal{};
  double gamma = core::kSqrt2;  // URD*: the authors start at sqrt(2)
  double u_offset = 0.7;        // URD*, authors' variant

  double operator()(core::Cell from, core::Cell s) const { return evaluate(from, s, goal_distance(from)); }

  // d(from, goal), the only part of the URD* heuristics that depends on `from` alone: a search
  // computes it once per robot position and calls evaluate.
  double goal_distance(core::Cell from) const {
    const double gx = from.x - goal.x, gy = from.y - goal.y;
    return std::sqrt(gx * gx + gy * gy);
  }
  double evaluate(core::Cell from, core::Cell s, double d_goal) const {
    const int dxi = std::abs(from.x - s.x), dyi = std::abs(from.y - s.y);
    const double dx = dxi, dy = dyi;
    switch (kind) {
      case Kind::zero: return 0.0;
      case Kind::euclidean: return std::sqrt(dx * dx + dy * dy);
      case Kind::octile: return core::octile_distance(dx, dy);
      case Kind::urd_paper:
      case Kind::urd_authors: break;
    }
    const double d = std::sqrt(dx * dx + dy * dy);
    // At the goal (d_goal = 0) the search is over; u = 1 keeps h finite.
    const double ratio = d_goal > 0.0 ? d / d_goal : 1.0;
    const double u = kind == Kind::urd_paper ? ratio : 1.0 / (ratio + u_offset);
    const double big_h = u * (gamma * std::min(dx, dy) + std::abs(dx - dy));
    return std::min(big_h, d);
  }

  // True when this heuristic is >= `other` for every pair of cells: the same kind and goal, and
  // for URD* the same u(s) and a gamma at least as large (H grows with gamma).
  bool dominates(const ReplanHeuristic& other) const noexcept {
    if (kind != other.kind || goal != other.goal) return false;
    if (kind != Kind::urd_paper && kind != Kind::urd_authors) return true;
    return gamma >= other.gamma && (kind == Kind::urd_paper || u_offset == other.u_offset);
  }
};

ReplanHeuristic::Kind parse_replan_heuristic(const std::string& name);  // throws core::InputError
std::string to_string(ReplanHeuristic::Kind kind);

}  // namespace urabench::replanning
