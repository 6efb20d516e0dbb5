#pragma once
// An experiment: which datasets, problems, planners and probability source a run uses. Written as
// TOML (or JSON) under experiments/; every key is checked, unknown keys are errors.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace urabench::harness {

// A dataset of an experiment. type "images" (the default): aerial images of a known layout or a
// folder (datasets/dataset.hpp) with start/goal problems from a CSV. type "movingai": MovingAI maps
// with their scenarios (datasets/movingai.hpp), planned at their native size with the benchmark's
// movement rule, each map being its own ground truth.
struct DatasetSpec {
  std::string type = "images";
  std::string name;                // images: the layout or folder name; movingai: a label ("movingai")
  std::string split = "test";      // movingai: "scen"
  std::filesystem::path problems;  // images: resolved CSV path
  bool required = false;           // missing data is an error instead of a skip
  int max_images = 0;              // 0 = all (images, or maps)
  int max_problems_per_image = 0;  // 0 = all (problems per image, or scenarios per map)
  // movingai only
  std::filesystem::path path;      // a folder of X.map beside X.map.scen, or one .scen file
  std::string buckets = "all";     // "all", "B" or "B1-B2" (inclusive)
  bool corner_cutting = false;     // false: a diagonal move needs both side cells passable (MovingAI's rule)
};

struct PlannerSpec {
  std::string name;   // registry name
  std::string label;  // name in records and tables (defaults to name)
  nlohmann::json params = nlohmann::json::object();
};

// One point of a perception sweep: the source parameters it overrides, and a label naming them
// ("iou=0.2, recall=0.3").
struct SweepPoint {
  std::string label;
  nlohmann::json source = nlohmann::json::object();
};

struct Experiment {
  std::string name;
  std::string description;
  std::filesystem::path file;
  std::uint64_t seed = 1;
  int grid = 600;
  std::optional<std::filesystem::path> data_root;
  nlohmann::json source = {{"type", "simulated"}};
  std::string failure_penalty = "2max";
  std::vector<DatasetSpec> datasets;
  std::vector<PlannerSpec> planners;    // static planners (Table II)
  std::vector<PlannerSpec> replanners;  // replanners (Table III)
  nlohmann::json simulation = nlohmann::json::object();  // robot/sensor options for replanners
  // A perception sweep ([sweep], sweep.hpp): the experiment runs once per point. Empty: no sweep.
  // [sweep.source] maps source parameters to lists of equal length, zipped into points; `mark` names
  // a finished run directory (e.g. one on model maps) whose results the sweep's figures mark.
  std::vector<SweepPoint> sweep;
  std::optional<std::filesystem::path> sweep_mark;
  nlohmann::json as_json;  // the whole experiment as loaded, for the manifest
};

// Parses and validates; throws core::InputError naming the file and the key.
Experiment load_experiment(const std::filesystem::path& file);
Experiment parse_experiment(const nlohmann::json& j, const std::filesystem::path& file);

// Resolves a path written in an experiment: as is when absolute or present relative to the working
// directory, else relative to the experiment file's folder's parent (the project root for files
// under experiments/), else relative to the source tree.
std::filesystem::path resolve_project_path(const std::filesystem::path& p, const std::filesystem::path& experiment_file);

}  // namespace urabench::harness
