// The paper's published Tables II and III (PAPER-FACTS.md section 1), to print beside ours.
#include <map>
#include <tuple>

#include "urabench/analysis/tables.hpp"

namespace urabench::analysis {

std::optional<PaperValues> paper_values(const std::string& kind, const std::string& dataset, const std::string& planner) {
  // CAVS is not available; the aerial off-road set stands in for it, so its row shows CAVS's values.
  const std::string d = dataset == "aerial-offroad" ? "cavs" : dataset;
  using Key = std::tuple<std::string, std::string, std::string>;
  static const std::map<Key, PaperValues> table = {
      {{"static", "mrd", "astar"}, {1.93, 11.89, 44.90, 1190}},
      {{"static", "mrd", "astar30"}, {1.93, 12.67, 44.90, 1123}},
      {{"static", "mrd", "rrtstar"}, {1.96, 26.14, 40.82, 10000}},
      {{"static", "mrd", "urastar"}, {1.25, 44.70, 100.0, 4192}},
      {{"static", "deepglobe", "astar"}, {2.31, 34.75, 46.43, 6341}},
      {{"static", "deepglobe", "astar30"}, {2.31, 35.94, 46.43, 6368}},
      {{"static", "deepglobe", "rrtstar"}, {2.30, 40.36, 46.43, 10000}},
      {{"static", "deepglobe", "urastar"}, {1.52, 83.37, 100.0, 12842}},
      {{"static", "cavs", "astar"}, {2.10, 14.95, 21.05, 8181}},
      {{"static", "cavs", "astar30"}, {2.07, 16.30, 23.68, 8648}},
      {{"static", "cavs", "rrtstar"}, {2.09, 19.42, 21.05, 10000}},
      {{"static", "cavs", "urastar"}, {1.17, 85.01, 100.0, 30762}},
      {{"dynamic", "mrd", "rrastar"}, {2.32, std::nullopt, std::nullopt, 346}},
      {{"dynamic", "mrd", "dstarlite"}, {2.01, std::nullopt, std::nullopt, 472}},
      {{"dynamic", "mrd", "urdstar"}, {1.36, std::nullopt, std::nullopt, 300}},
      {{"dynamic", "deepglobe", "rrastar"}, {2.33, std::nullopt, std::nullopt, 505}},
      {{"dynamic", "deepglobe", "dstarlite"}, {2.16, std::nullopt, std::nullopt, 664}},
      {{"dynamic", "deepglobe", "urdstar"}, {1.50, std::nullopt, std::nullopt, 490}},
      {{"dynamic", "cavs", "rrastar"}, {1.21, std::nullopt, std::nullopt, 161}},
      {{"dynamic", "cavs", "dstarlite"}, {1.40, std::nullopt, std::nullopt, 359}},
      {{"dynamic", "cavs", "urdstar"}, {1.24, std::nullopt, std::nullopt, 262}},
  };
  const auto it = table.find({kind, d, planner});
  if (it == table.end()) return std::nullopt;
  return it->second;
}

}  // namespace urabench::analysis
