#include "urabench/harness/movingai_cases.hpp"

#include <fmt/format.h>

#include "urabench/core/error.hpp"

namespace urabench::harness {

namespace movingai = datasets::movingai;

datasets::SceneMaps movingai_scene_maps(const movingai::Map& map) {
  datasets::SceneMaps maps;
  maps.ground_truth = movingai::passable_mask(map);
  maps.probability = core::ProbabilityGrid(map.width(), map.height(), 0.0f);
  const auto truth = maps.ground_truth.values();
  auto p = maps.probability.values();
  for (std::size_t i = 0; i < truth.size(); ++i) p[i] = truth[i] ? 1.0f : 0.0f;
  maps.source = fmt::format("movingai:{}", map.file.filename().string());
  return maps;
}

std::vector<MovingAiMap> list_movingai(const DatasetSpec& d) {
  const movingai::BucketRange buckets = movingai::parse_buckets(d.buckets, d.name);
  std::vector<MovingAiMap> out;
  for (const movingai::MapScenarios& entry : movingai::list_benchmark(d.path)) {
    if (d.max_images > 0 && out.size() >= static_cast<std::size_t>(d.max_images)) break;
    const movingai::Map map = movingai::read_map(entry.map_file);
    const std::vector<movingai::Scenario> scenarios = movingai::read_scenarios(entry.scenario_file);
    MovingAiMap m;
    m.image = datasets::ImageRecord{d.name, d.split, entry.stem, std::nullopt, entry.map_file};
    m.map_file = entry.map_file;
    m.scenario_file = entry.scenario_file;
    for (std::size_t k = 0; k < scenarios.size(); ++k) {
      const movingai::Scenario& s = scenarios[k];
      movingai::check_scenario(s, map, entry.scenario_file);
      if (!buckets.contains(s.bucket)) continue;
      if (d.max_problems_per_image > 0 && m.problems.size() >= static_cast<std::size_t>(d.max_problems_per_image)) {
        continue;  // keep checking the rest of the file
      }
      datasets::Problem p;
      p.dataset = d.name;
      p.split = d.split;
      p.image = entry.stem;
      p.id = static_cast<int>(k);
      p.start = s.start;
      p.goal = s.goal;
      p.grid_width = map.width();
      p.grid_height = map.height();
      p.bucket = s.bucket;
      p.optimal_length = s.optimal_length;
      p.optimal_tolerance = movingai::optimal_length_tolerance(s);
      m.problems.push_back(std::move(p));
    }
    if (m.problems.empty()) continue;  // no scenario of this map in the chosen buckets
    m.maps = movingai_scene_maps(map);
    out.push_back(std::move(m));
  }
  if (out.empty()) {
    throw core::InputError(fmt::format("dataset '{}': no scenario of {} lies in buckets '{}'", d.name, d.path.string(),
                                       d.buckets));
  }
  return out;
}

}  // namespace urabench::harness
