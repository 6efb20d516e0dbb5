#include "urabench/replanning/registry.hpp"

#include <fmt/format.h>

#include <functional>

#include "urabench/core/error.hpp"
#include "urabench/replanning/dstar_lite.hpp"
#include "urabench/replanning/rra_star.hpp"
#include "urabench/replanning/urd_star.hpp"

namespace urabench::replanning {
namespace {

struct Entry {
  std::string_view name;
  std::string_view summary;
  std::function<std::unique_ptr<Replanner>(const nlohmann::json&)> make;
};

// One line per replanner.
const std::vector<Entry>& entries() {
  static const std::vector<Entry> table = {
      {"rrastar", "Rapidly Replanning A* (Ganganath et al. 2016), all-free initial belief",
       [](const nlohmann::json& o) { return std::make_unique<RraStar>(RraStarParams{}.with(o, "rrastar")); }},
      {"dstarlite", "D* Lite (Koenig & Likhachev 2002), all-free initial belief",
       [](const nlohmann::json& o) { return std::make_unique<DStarLite>(DStarLiteParams{}.with(o, "dstarlite")); }},
      {"urdstar", "URD* (the paper): URA* tree + D* Lite repairs with the URD* heuristic",
       [](const nlohmann::json& o) { return std::make_unique<UrdStar>(UrdStarParams{}.with(o, "urdstar")); }},
  };
  return table;
}

}  // namespace

std::unique_ptr<Replanner> make_replanner(std::string_view name, const nlohmann::json& overrides) {
  for (const Entry& e : entries()) {
    if (e.name == name) return e.make(overrides);
  }
  throw core::InputError(fmt::format("unknown replanner '{}' (known: {})", name, fmt::join(replanner_names(), ", ")));
}

std::vector<std::string> replanner_names() {
  std::vector<std::string> names;
  for (const Entry& e : entries()) names.emplace_back(e.name);
  return names;
}

std::string replanner_summary(std::string_view name) {
  for (const Entry& e : entries()) {
    if (e.name == name) return std::string(e.summary);
  }
  throw core::InputError(fmt::format("unknown replanner '{}' (known: {})", name, fmt::join(replanner_names(), ", ")));
}

bool is_replanner(std::string_view name) {
  for (const Entry& e : entries()) {
    if (e.name == name) return true;
  }
  return false;
}

}  // namespace urabench::replanning
