#include "urabench/harness/planning_input.hpp"

#include <fmt/format.h>

#include <cmath>

#include "urabench/core/error.hpp"
#include "urabench/core/map_io.hpp"
#include "urabench/harness/runner.hpp"

namespace urabench::harness {

std::pair<int, int> grid_size_for(int width, int height, int side) {
  if (side < 2 || side > 20000) throw core::InputError(fmt::format("--grid {}: expected 2..20000 cells", side));
  const double h = std::max(1.0, std::round(static_cast<double>(side) * height / width));
  if (h > 20000) {
    throw core::InputError(fmt::format("--grid {}: on a {}x{} map the grid would be {} cells high (at most 20000); "
                                       "use a smaller --grid",
                                       side, width, height, h));
  }
  return {side, static_cast<int>(h)};
}

PlanningMaps load_planning_maps(const std::filesystem::path& probability_file,
                                const std::optional<std::filesystem::path>& ground_truth_file, int grid_side) {
  const core::ProbabilityGrid full = core::load_probability_map(probability_file);
  const auto [w, h] = grid_size_for(full.width(), full.height(), grid_side);
  // The estimate `run` makes, for one planner on one thread, before the grids are allocated.
  check_run_memory(w, h, 1, 1, available_memory_bytes());
  PlanningMaps maps;
  maps.native_width = full.width();
  maps.native_height = full.height();
  maps.probability = core::resample_probability(full, w, h);
  if (ground_truth_file) {
    const core::BinaryGrid mask = core::load_mask(*ground_truth_file);
    core::require_same_aspect(full.width(), full.height(), mask.width(), mask.height(),
                              fmt::format("{} against {}", ground_truth_file->string(), probability_file.string()));
    maps.ground_truth = core::resample_mask(mask, w, h);
  }
  return maps;
}

nlohmann::json parse_key_values(const std::vector<std::string>& pairs, const std::string& option) {
  nlohmann::json out = nlohmann::json::object();
  for (const std::string& kv : pairs) {
    const auto eq = kv.find('=');
    if (eq == std::string::npos || eq == 0) {
      throw core::InputError(fmt::format("{} '{}': expected key=value", option, kv));
    }
    const std::string key = kv.substr(0, eq), value = kv.substr(eq + 1);
    nlohmann::json parsed = nlohmann::json::parse(value, nullptr, false);
    out[key] = parsed.is_discarded() ? nlohmann::json(value) : parsed;
  }
  return out;
}

}  // namespace urabench::harness
