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

struct DatasetSpec {
  std::string name;
  std::string split = "test";
  std::filesystem::path problems;  // resolved CSV path
  bool required = false;           // missing data is an error instead of a skip
  int max_images = 0;              // 0 = all
  int max_problems_per_image = 0;  // 0 = all
};

struct PlannerSpec {
  std::string name;   // registry name
  std::string label;  // name in records and tables (defaults to name)
  nlohmann::json params = nlohmann::json::object();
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
