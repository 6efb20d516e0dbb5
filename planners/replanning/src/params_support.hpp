#pragma once
// Parameter reading shared by the replanners (internal): the initial belief and the heuristic.
#include <string>

#include "urabench/core/error.hpp"
#include "urabench/planners/params.hpp"
#include "urabench/replanning/belief.hpp"
#include "urabench/replanning/replan_heuristic.hpp"

namespace urabench::replanning::detail {

// Turn the names read by a ParamReader into values, with the planner's name in the message.
inline void finish_belief(const std::string& planner, const std::string& name, BeliefSpec& spec) {
  try {
    spec.kind = parse_belief_kind(name);
  } catch (const core::InputError& e) {
    throw core::InputError(planner + ": " + e.what());
  }
}

// The range of belief_threshold, shared by every replanner's reader.
inline constexpr core::ParamRange<float> kBeliefThresholdRange = core::closed(0.0f, 1.0f);

inline ReplanHeuristic::Kind finish_heuristic(const std::string& planner, const std::string& name) {
  try {
    return parse_replan_heuristic(name);
  } catch (const core::InputError& e) {
    throw core::InputError(planner + ": " + e.what());
  }
}

// A two-valued string parameter: false for `first`, true for `second`, else InputError.
inline bool finish_choice(const std::string& planner, const std::string& key, const std::string& value,
                          const std::string& first, const std::string& second) {
  if (value == first) return false;
  if (value == second) return true;
  throw core::InputError(planner + ": " + key + " must be \"" + first + "\" or \"" + second + "\", got \"" + value + "\"");
}

}  // namespace urabench::replanning::detail
