#pragma once
// One result row per (dataset, split, image, problem, planner): what the harness appends as each
// case finishes, and the only input of the tables.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace urabench::analysis {

struct Record {
  // Key
  std::string dataset, split, image;
  int problem = 0;
  std::string planner;  // the planner's label in the experiment (usually its registry name)
  // Inputs
  std::string kind = "static";  // "static" or "dynamic"
  std::string params_hash;
  std::string source;  // which probability source produced the map
  int start_x = 0, start_y = 0, goal_x = 0, goal_y = 0;
  int grid_width = 0, grid_height = 0;
  // Outcome
  bool reached_goal = false;
  std::string failure;  // why the planner found no path (a result, not an error)
  std::string error;    // the case could not run (bad input): message; the other fields are empty
  std::optional<double> path_length, normalized_length, path_accuracy, cost;
  std::uint64_t expanded = 0, generated = 0;
  double seconds = 0.0;
  // Sampling planners
  std::uint64_t iterations = 0, tree_size = 0;
  // Replanners
  std::uint64_t steps = 0, replans = 0, resets = 0;
  double initial_seconds = 0.0, replan_seconds = 0.0, worst_replan_seconds = 0.0;
  // Benchmarks with known optima (MovingAI scenarios): the scenario's bucket and optimal length,
  // and, for a planner that guarantees optimal paths, why its result failed that check (empty when
  // it passed or was not checked). Absent from the JSON of problems without an optimum.
  std::optional<int> bucket = std::nullopt;
  std::optional<double> optimal_length = std::nullopt;
  double optimal_tolerance = 0.0;  // how far a cost may lie from optimal_length and still be optimal
  std::string optimality_failure;

  // The resume key "dataset/split/image/problem/planner": a case is done when a record with its key
  // is in records.jsonl. The one formatter of that key; the runner names its cases through make_key.
  std::string key() const;
  static std::string make_key(const std::string& dataset, const std::string& split, const std::string& image,
                              int problem, const std::string& planner);
};

nlohmann::json to_json(const Record& r);
Record record_from_json(const nlohmann::json& j);  // throws core::InputError on a malformed row

// CSV with a fixed column order (the same names as the JSON keys).
std::string csv_header();
std::string to_csv_row(const Record& r);

// Reads a records.jsonl file. A last line cut short by a crash is ignored (reported through
// `truncated_tail`), any other malformed line is an error naming the line.
// Every record is checked against the schema (record_schema.hpp); errors are "<file>:<line>: ...".
std::vector<Record> read_records_jsonl(const std::string& path, bool* truncated_tail = nullptr);

// For `tables` and `figures`: read_records_jsonl, and also refuses a file without records and a
// key written twice (naming both lines), which would otherwise count twice in every mean.
// (--resume keeps its own rule: it drops a record written twice by a kill between two writes.)
std::vector<Record> read_records_for_tables(const std::string& path);

}  // namespace urabench::analysis
