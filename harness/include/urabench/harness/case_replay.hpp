#pragma once
// The cases of a finished run, replayed as the runner ran them (for `urabench figures`): the
// experiment read back from the run's manifest (parse_experiment, as `merge` does), each image's
// maps from the same probability source with the same per-image seed (case_seed, runner.hpp), the
// cells a replanner's sensor revealed along its traversed path (the run's [simulation] options),
// and fresh plans by a static planner built from its blueprint as the runner builds it. No drawing
// and no files here.
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "urabench/analysis/record.hpp"
#include "urabench/core/grid.hpp"
#include "urabench/datasets/dataset.hpp"
#include "urabench/datasets/probability_source.hpp"
#include "urabench/harness/case_runners.hpp"
#include "urabench/harness/experiment.hpp"
#include "urabench/planners/planner.hpp"
#include "urabench/replanning/simulate.hpp"

namespace urabench::harness {

class CaseReplay {
 public:
  // `manifest` as RunDirectory reads it (its "experiment" is parsed strictly; errors name
  // `manifest_file`); `data_root` overrides the run's, as `urabench run --data` does.
  CaseReplay(const nlohmann::json& manifest, const std::filesystem::path& manifest_file,
             const std::optional<std::filesystem::path>& data_root);
  ~CaseReplay();
  CaseReplay(const CaseReplay&) = delete;
  CaseReplay& operator=(const CaseReplay&) = delete;

  const Experiment& experiment() const { return experiment_; }

  // The image's record in the data root; when the data root no longer lists it, a record with only
  // its names (the source then says what is missing).
  datasets::ImageRecord image(const std::string& dataset, const std::string& split, const std::string& stem) const;
  // The image's maps exactly as the run loaded them: the run's source, seed case_seed(run seed,
  // dataset, split, stem), the records' grid size.
  datasets::SceneMaps load_maps(const datasets::ImageRecord& image, int width, int height) const;
  // The union of the sensor's scans from every cell of `traversed`: the cells the replanner saw. The
  // sensor is deterministic and what it sees depends only on the ground truth, so replaying the
  // traversed path reproduces the run's observations.
  core::BinaryGrid revealed_cells(const std::vector<core::Cell>& traversed, const datasets::SceneMaps& maps) const;
  // The label of the run's first static planner with registry name `name` ("urastar"); nullopt when
  // there is none.
  std::optional<std::string> first_static_label(const std::string& name) const;
  // A fresh plan of `record`'s problem on `probability` by the static planner labelled `label`, with
  // the parameters and the case seed the run gave it. Throws core::InputError for an unknown label.
  planners::PlanResult plan(const std::string& label, const analysis::Record& record,
                            const core::ProbabilityGrid& probability) const;

 private:
  Experiment experiment_;
  // Built on the first plan(), so that drawing a run's maps and paths does not need every planner
  // of the run to be available in this build (e.g. OMPL's).
  mutable std::vector<PlannerBlueprint> blueprints_;
  std::unique_ptr<datasets::ProbabilitySource> source_;
  std::optional<std::filesystem::path> root_;  // as datasets::data_root resolves it
  replanning::SimulationOptions simulation_;
  mutable std::unique_ptr<PlannerSet> planners_;  // built on the first plan()
  // Each (dataset, split)'s listing, read on its first image() (figures ask for several images of one split).
  mutable std::map<std::pair<std::string, std::string>, std::vector<datasets::ImageRecord>> listings_;
};

}  // namespace urabench::harness
