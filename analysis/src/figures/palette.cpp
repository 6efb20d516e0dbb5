#include "urabench/analysis/figures/palette.hpp"

#include <fmt/format.h>

#include <array>
#include <map>

namespace urabench::analysis::figures {

std::string to_hex(Colour c) { return fmt::format("#{:02x}{:02x}{:02x}", c.r, c.g, c.b); }

Colour series_colour(std::size_t i) {
  // Tableau-like hues without green and cyan (the start and goal markers).
  static constexpr std::array<Colour, 8> kSeries = {{{228, 26, 28},
                                                     {255, 127, 0},
                                                     {55, 90, 220},
                                                     {200, 40, 200},
                                                     {160, 90, 40},
                                                     {120, 60, 170},
                                                     {240, 100, 160},
                                                     {90, 90, 90}}};
  return kSeries[i % kSeries.size()];
}

std::string display_name(const std::string& planner) {
  static const std::map<std::string, std::string> kNames = {
      {"astar", "A*"},     {"astar30", "A** (0.3)"}, {"rrtstar", "RRT*"},      {"ompl-rrtstar", "RRT* (OMPL)"},
      {"urastar", "URA*"}, {"rrastar", "RRA*"},      {"dstarlite", "D* Lite"}, {"urdstar", "URD*"},
      {"dijkstra", "Dijkstra"}};
  const auto it = kNames.find(planner);
  return it == kNames.end() ? planner : it->second;
}

}  // namespace urabench::analysis::figures
