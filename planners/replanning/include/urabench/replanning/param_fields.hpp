#pragma once
// The parameters every replanner shares, declared once for their fields() (planners/params.hpp).
#include "urabench/core/param_range.hpp"
#include "urabench/planners/params.hpp"
#include "urabench/replanning/belief.hpp"
#include "urabench/replanning/replan_heuristic.hpp"

namespace urabench::replanning {

// belief and belief_threshold: how the robot's belief starts.
template <class V>
void belief_fields(V& v, BeliefSpec& belief) {
  v.named("belief", belief.kind, [](BeliefKind k) { return to_string(k); }, parse_belief_kind,
          "initial belief: free (all traversable), threshold or probability (the prediction)");
  v.param("belief_threshold", belief.threshold, core::closed(0.0f, 1.0f),
          "belief = threshold: M >= this is free, else blocked");
}

// heuristic: the replanner's h.
template <class V>
void heuristic_field(V& v, ReplanHeuristic::Kind& heuristic) {
  v.named("heuristic", heuristic, [](ReplanHeuristic::Kind k) { return to_string(k); }, parse_replan_heuristic,
          "octile, euclidean, zero, paper (URD*'s) or authors (their u(s) variant)");
}

}  // namespace urabench::replanning
