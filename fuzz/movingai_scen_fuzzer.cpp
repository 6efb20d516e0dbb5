// libFuzzer target: the MovingAI .scen reader (datasets::movingai::read_scenarios) and the check of
// a scenario against a fixed 4x3 map. A parsed scenario must lie inside its stated map with a finite,
// non-negative optimal length and tolerance; bad input must be an InputError.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <fstream>

#include "input_file.hpp"
#include "urabench/core/error.hpp"
#include "urabench/datasets/movingai.hpp"

namespace movingai = urabench::datasets::movingai;

namespace {
const movingai::Map& small_map() {
  static const movingai::Map map = [] {
    // Named small.map (scenarios name their map), in a folder of this process beside the inputs.
    const auto folder = urabench::fuzz::write_input(nullptr, 0, ".dir").replace_extension("") += "-map";
    std::filesystem::create_directories(folder);
    const auto path = folder / "small.map";
    std::ofstream(path) << "type octile\nheight 3\nwidth 4\nmap\n.G@S\nOTW.\n....\n";
    return movingai::read_map(path);
  }();
  return map;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const movingai::Map& map = small_map();
  const auto path = urabench::fuzz::write_input(data, size, ".scen");
  try {
    for (const movingai::Scenario& s : movingai::read_scenarios(path)) {
      const auto inside = [&](urabench::core::Cell c) {
        return c.x >= 0 && c.y >= 0 && c.x < s.map_width && c.y < s.map_height;
      };
      if (!inside(s.start) || !inside(s.goal) || s.bucket < 0) std::abort();
      if (!std::isfinite(s.optimal_length) || s.optimal_length < 0.0) std::abort();
      const double tolerance = movingai::optimal_length_tolerance(s);
      if (!std::isfinite(tolerance) || tolerance <= 0.0) std::abort();
      try {
        movingai::check_scenario(s, map, path);
        if (map.terrain[s.start] != movingai::Terrain::passable || map.terrain[s.goal] != movingai::Terrain::passable) {
          std::abort();
        }
      } catch (const urabench::core::InputError&) {
      }
    }
  } catch (const urabench::core::InputError&) {
  }
  return 0;
}
