// libFuzzer target: the MovingAI .map reader (datasets::movingai::read_map). A parsed map must be
// what the reader promises (positive size, one terrain value per cell, an octile type); bad input
// must be an InputError.
#include <cstdint>
#include <cstdlib>

#include "input_file.hpp"
#include "urabench/core/error.hpp"
#include "urabench/datasets/movingai.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace movingai = urabench::datasets::movingai;
  const auto path = urabench::fuzz::write_input(data, size, ".map");
  try {
    const movingai::Map map = movingai::read_map(path);
    if (map.width() < 1 || map.height() < 1 || map.type != "octile") std::abort();
    if (map.terrain.size() != static_cast<std::size_t>(map.width()) * static_cast<std::size_t>(map.height())) std::abort();
    const auto mask = movingai::passable_mask(map);
    for (std::size_t i = 0; i < mask.size(); ++i) {
      if ((mask.at(i) != 0) != (map.terrain.at(i) == movingai::Terrain::passable)) std::abort();
    }
  } catch (const urabench::core::InputError&) {
  }
  return 0;
}
