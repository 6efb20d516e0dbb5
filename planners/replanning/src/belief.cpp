#include "urabench/replanning/belief.hpp"

#include <fmt/format.h>

#include "urabench/core/error.hpp"

namespace urabench::replanning {

BeliefKind parse_belief_kind(const std::string& name) {
  if (name == "free") return BeliefKind::free;
  if (name == "threshold") return BeliefKind::threshold;
  if (name == "probability") return BeliefKind::probability;
  throw core::InputError(fmt::format("unknown belief '{}' (known: free, threshold, probability)", name));
}

std::string to_string(BeliefKind kind) {
  switch (kind) {
    case BeliefKind::threshold: return "threshold";
    case BeliefKind::probability: return "probability";
    case BeliefKind::free: break;
  }
  return "free";
}

BeliefMap::BeliefMap(const core::ProbabilityGrid& prediction, BeliefSpec spec)
    : probability_(prediction.width(), prediction.height(), 1.0f),
      blocked_(prediction.width(), prediction.height(), 0) {
  const auto in = prediction.values();
  auto m = probability_.values();
  auto b = blocked_.values();
  for (std::size_t i = 0; i < in.size(); ++i) {
    switch (spec.kind) {
      case BeliefKind::free: break;
      case BeliefKind::threshold:
        m[i] = in[i] >= spec.threshold ? 1.0f : 0.0f;
        b[i] = in[i] >= spec.threshold ? 0 : 1;
        break;
      case BeliefKind::probability: m[i] = in[i]; break;
    }
  }
}

}  // namespace urabench::replanning
