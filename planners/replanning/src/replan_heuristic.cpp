#include "urabench/replanning/replan_heuristic.hpp"

#include <fmt/format.h>

#include "urabench/core/error.hpp"

namespace urabench::replanning {

ReplanHeuristic::Kind parse_replan_heuristic(const std::string& name) {
  using K = ReplanHeuristic::Kind;
  if (name == "octile") return K::octile;
  if (name == "euclidean") return K::euclidean;
  if (name == "zero") return K::zero;
  if (name == "paper") return K::urd_paper;
  if (name == "authors") return K::urd_authors;
  throw core::InputError(fmt::format("unknown heuristic '{}' (known: octile, euclidean, zero, paper, authors)", name));
}

std::string to_string(ReplanHeuristic::Kind kind) {
  using K = ReplanHeuristic::Kind;
  switch (kind) {
    case K::euclidean: return "euclidean";
    case K::zero: return "zero";
    case K::urd_paper: return "paper";
    case K::urd_authors: return "authors";
    case K::octile: break;
  }
  return "octile";
}

}  // namespace urabench::replanning
