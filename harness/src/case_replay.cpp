// Replaying a finished run's cases; see case_replay.hpp.
#include "urabench/harness/case_replay.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "urabench/core/error.hpp"
#include "urabench/harness/runner.hpp"
#include "urabench/replanning/belief.hpp"
#include "urabench/replanning/ray_cast_sensor.hpp"

namespace urabench::harness {

CaseReplay::CaseReplay(const nlohmann::json& manifest, const std::filesystem::path& manifest_file,
                       const std::optional<std::filesystem::path>& data_root)
    : experiment_(parse_experiment(manifest.at("experiment"), manifest_file)),
      source_(datasets::make_probability_source(experiment_.source)),
      root_(datasets::data_root(data_root ? data_root : experiment_.data_root)),
      simulation_(simulation_options(experiment_.simulation)) {}

CaseReplay::~CaseReplay() = default;

datasets::ImageRecord CaseReplay::image(const std::string& dataset, const std::string& split, const std::string& stem) const {
  datasets::ImageRecord record{dataset, split, stem, {}, {}};
  auto it = listings_.find({dataset, split});
  if (it == listings_.end()) {  // stored only once read: a listing that throws throws again next time
    it = listings_.emplace(std::pair{dataset, split}, datasets::list_split(dataset, split, root_.value_or(std::filesystem::path{}))).first;
  }
  for (const auto& r : it->second) {
    if (r.stem == stem) record = r;
  }
  return record;
}

datasets::SceneMaps CaseReplay::load_maps(const datasets::ImageRecord& image, int width, int height) const {
  return source_->load(image, width, height, image_seed(experiment_.seed, image.dataset, image.split, image.stem));
}

core::BinaryGrid CaseReplay::revealed_cells(const std::vector<core::Cell>& traversed, const datasets::SceneMaps& maps) const {
  replanning::RayCastSensor sensor(simulation_.sensor_radius, simulation_.sensor_rays, simulation_.sensor_pattern);
  sensor.set_obstacles_only(simulation_.sensor_obstacles_only);
  // The belief only receives the scans; which cells a scan reaches depends on the ground truth alone.
  replanning::BeliefMap belief(maps.probability, {replanning::BeliefKind::free, 0.5f});
  std::vector<std::uint32_t> changed;
  std::vector<std::uint8_t> seen(maps.probability.size(), 0);
  std::uint64_t newly = 0;
  for (std::size_t i = 0; i < traversed.size(); ++i) {
    if (i > 0 && traversed[i] == traversed[i - 1]) continue;
    sensor.scan(traversed[i], maps.ground_truth, belief, changed, seen, newly);
    changed.clear();
  }
  core::BinaryGrid out(maps.probability.width(), maps.probability.height());
  std::copy(seen.begin(), seen.end(), out.values().begin());
  return out;
}

std::optional<std::string> CaseReplay::first_static_label(const std::string& name) const {
  for (const PlannerSpec& p : experiment_.planners) {
    if (p.name == name) return p.label;
  }
  return std::nullopt;
}

planners::PlanResult CaseReplay::plan(const std::string& label, const analysis::Record& r,
                                      const core::ProbabilityGrid& probability) const {
  if (!planners_) {
    blueprints_ = make_blueprints(experiment_);
    planners_ = std::make_unique<PlannerSet>(blueprints_);
  }
  const auto it = std::find_if(blueprints_.begin(), blueprints_.end(), [&](const PlannerBlueprint& b) {
    return b.kind == PlannerKind::static_planner && b.label == label;
  });
  if (it == blueprints_.end()) throw core::InputError(fmt::format("the run has no static planner labelled '{}'", label));
  // The runner's case seed (runner.cpp); planners that do not sample ignore it.
  const planners::PlanningProblem problem{&probability, {r.start_x, r.start_y}, {r.goal_x, r.goal_y},
                                          planning_seed(experiment_.seed, r.dataset, r.image, r.problem, label)};
  return planners_->static_planner(static_cast<std::size_t>(it - blueprints_.begin())).plan(problem);
}

}  // namespace urabench::harness
