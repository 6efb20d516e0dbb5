// libFuzzer target: the start/goal problem CSV reader (datasets::read_problems_csv). A parsed
// problem must satisfy what the reader promises (points inside the grid); bad input must be an
// InputError.
#include <cstdint>
#include <cstdlib>

#include "input_file.hpp"
#include "urabench/core/error.hpp"
#include "urabench/datasets/problems.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = urabench::fuzz::write_input(data, size, ".csv");
  try {
    for (const auto& p : urabench::datasets::read_problems_csv(path)) {
      const bool inside = p.start.x >= 0 && p.start.x < p.grid_width && p.start.y >= 0 && p.start.y < p.grid_height &&
                          p.goal.x >= 0 && p.goal.x < p.grid_width && p.goal.y >= 0 && p.goal.y < p.grid_height;
      if (!inside || p.id < 0 || !(p.snap_distance >= 0.0)) std::abort();
    }
  } catch (const urabench::core::InputError&) {
  }
  return 0;
}
