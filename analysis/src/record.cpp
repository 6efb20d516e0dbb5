#include "urabench/analysis/record.hpp"

#include <fmt/format.h>

#include <fstream>

#include "urabench/core/error.hpp"

namespace urabench::analysis {
namespace {

nlohmann::json opt(const std::optional<double>& v) { return v ? nlohmann::json(*v) : nlohmann::json(); }
std::optional<double> opt_from(const nlohmann::json& j, const char* key) {
  if (!j.contains(key) || j.at(key).is_null()) return std::nullopt;
  return j.at(key).get<double>();
}

// Columns in CSV order; each knows how to print itself from a Record.
struct Column {
  const char* name;
  std::string (*print)(const Record&);
};

std::string num(const std::optional<double>& v) { return v ? fmt::format("{:.9g}", *v) : ""; }
std::string quote(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) {
    if (c == '"') out += '"';
    out += c == '\n' ? ' ' : c;
  }
  return out + "\"";
}

const std::vector<Column>& columns() {
  static const std::vector<Column> cols = {
      {"dataset", [](const Record& r) { return quote(r.dataset); }},
      {"split", [](const Record& r) { return quote(r.split); }},
      {"image", [](const Record& r) { return quote(r.image); }},
      {"problem", [](const Record& r) { return std::to_string(r.problem); }},
      {"planner", [](const Record& r) { return quote(r.planner); }},
      {"kind", [](const Record& r) { return r.kind; }},
      {"params_hash", [](const Record& r) { return r.params_hash; }},
      {"source", [](const Record& r) { return quote(r.source); }},
      {"start_x", [](const Record& r) { return std::to_string(r.start_x); }},
      {"start_y", [](const Record& r) { return std::to_string(r.start_y); }},
      {"goal_x", [](const Record& r) { return std::to_string(r.goal_x); }},
      {"goal_y", [](const Record& r) { return std::to_string(r.goal_y); }},
      {"grid_width", [](const Record& r) { return std::to_string(r.grid_width); }},
      {"grid_height", [](const Record& r) { return std::to_string(r.grid_height); }},
      {"reached_goal", [](const Record& r) { return std::string(r.reached_goal ? "1" : "0"); }},
      {"path_length", [](const Record& r) { return num(r.path_length); }},
      {"normalized_length", [](const Record& r) { return num(r.normalized_length); }},
      {"path_accuracy", [](const Record& r) { return num(r.path_accuracy); }},
      {"cost", [](const Record& r) { return num(r.cost); }},
      {"expanded", [](const Record& r) { return std::to_string(r.expanded); }},
      {"generated", [](const Record& r) { return std::to_string(r.generated); }},
      {"seconds", [](const Record& r) { return fmt::format("{:.6g}", r.seconds); }},
      {"iterations", [](const Record& r) { return std::to_string(r.iterations); }},
      {"tree_size", [](const Record& r) { return std::to_string(r.tree_size); }},
      {"steps", [](const Record& r) { return std::to_string(r.steps); }},
      {"replans", [](const Record& r) { return std::to_string(r.replans); }},
      {"resets", [](const Record& r) { return std::to_string(r.resets); }},
      {"initial_seconds", [](const Record& r) { return fmt::format("{:.6g}", r.initial_seconds); }},
      {"replan_seconds", [](const Record& r) { return fmt::format("{:.6g}", r.replan_seconds); }},
      {"worst_replan_seconds", [](const Record& r) { return fmt::format("{:.6g}", r.worst_replan_seconds); }},
      {"failure", [](const Record& r) { return quote(r.failure); }},
      {"error", [](const Record& r) { return quote(r.error); }},
      {"bucket", [](const Record& r) { return r.bucket ? std::to_string(*r.bucket) : std::string(); }},
      {"optimal_length", [](const Record& r) { return num(r.optimal_length); }},
      {"optimal_tolerance", [](const Record& r) { return r.optimal_length ? fmt::format("{:.3g}", r.optimal_tolerance) : std::string(); }},
      {"optimality_failure", [](const Record& r) { return quote(r.optimality_failure); }},
  };
  return cols;
}

}  // namespace

std::string Record::make_key(const std::string& dataset, const std::string& split, const std::string& image,
                             int problem, const std::string& planner) {
  return fmt::format("{}/{}/{}/{}/{}", dataset, split, image, problem, planner);
}
std::string Record::key() const { return make_key(dataset, split, image, problem, planner); }

nlohmann::json to_json(const Record& r) {
  nlohmann::json j = {{"dataset", r.dataset}, {"split", r.split}, {"image", r.image}, {"problem", r.problem},
          {"planner", r.planner}, {"kind", r.kind}, {"params_hash", r.params_hash}, {"source", r.source},
          {"start", {r.start_x, r.start_y}}, {"goal", {r.goal_x, r.goal_y}},
          {"grid", {r.grid_width, r.grid_height}}, {"reached_goal", r.reached_goal},
          {"failure", r.failure}, {"error", r.error}, {"path_length", opt(r.path_length)},
          {"normalized_length", opt(r.normalized_length)}, {"path_accuracy", opt(r.path_accuracy)},
          {"cost", opt(r.cost)}, {"expanded", r.expanded}, {"generated", r.generated}, {"seconds", r.seconds},
          {"iterations", r.iterations}, {"tree_size", r.tree_size}, {"steps", r.steps}, {"replans", r.replans},
          {"resets", r.resets}, {"initial_seconds", r.initial_seconds}, {"replan_seconds", r.replan_seconds},
          {"worst_replan_seconds", r.worst_replan_seconds}};
  if (r.bucket) j["bucket"] = *r.bucket;
  if (r.optimal_length) {
    j["optimal_length"] = *r.optimal_length;
    j["optimal_tolerance"] = r.optimal_tolerance;
  }
  if (!r.optimality_failure.empty()) j["optimality_failure"] = r.optimality_failure;
  return j;
}

Record record_from_json(const nlohmann::json& j) {
  Record r;
  try {
    r.dataset = j.at("dataset").get<std::string>();
    r.split = j.at("split").get<std::string>();
    r.image = j.at("image").get<std::string>();
    r.problem = j.at("problem").get<int>();
    r.planner = j.at("planner").get<std::string>();
    r.kind = j.value("kind", "static");
    r.params_hash = j.value("params_hash", "");
    r.source = j.value("source", "");
    r.start_x = j.at("start").at(0).get<int>();
    r.start_y = j.at("start").at(1).get<int>();
    r.goal_x = j.at("goal").at(0).get<int>();
    r.goal_y = j.at("goal").at(1).get<int>();
    r.grid_width = j.at("grid").at(0).get<int>();
    r.grid_height = j.at("grid").at(1).get<int>();
    r.reached_goal = j.at("reached_goal").get<bool>();
    r.failure = j.value("failure", "");
    r.error = j.value("error", "");
    r.path_length = opt_from(j, "path_length");
    r.normalized_length = opt_from(j, "normalized_length");
    r.path_accuracy = opt_from(j, "path_accuracy");
    r.cost = opt_from(j, "cost");
    r.expanded = j.value("expanded", std::uint64_t{0});
    r.generated = j.value("generated", std::uint64_t{0});
    r.seconds = j.value("seconds", 0.0);
    r.iterations = j.value("iterations", std::uint64_t{0});
    r.tree_size = j.value("tree_size", std::uint64_t{0});
    r.steps = j.value("steps", std::uint64_t{0});
    r.replans = j.value("replans", std::uint64_t{0});
    r.resets = j.value("resets", std::uint64_t{0});
    r.initial_seconds = j.value("initial_seconds", 0.0);
    r.replan_seconds = j.value("replan_seconds", 0.0);
    r.worst_replan_seconds = j.value("worst_replan_seconds", 0.0);
    if (j.contains("bucket") && !j.at("bucket").is_null()) r.bucket = j.at("bucket").get<int>();
    r.optimal_length = opt_from(j, "optimal_length");
    r.optimal_tolerance = j.value("optimal_tolerance", 0.0);
    r.optimality_failure = j.value("optimality_failure", "");
  } catch (const nlohmann::json::exception& e) {
    throw core::InputError(fmt::format("malformed record: {}", e.what()));
  }
  return r;
}

std::string csv_header() {
  std::string h;
  for (const Column& c : columns()) {
    if (!h.empty()) h += ',';
    h += c.name;
  }
  return h;
}

std::string to_csv_row(const Record& r) {
  std::string row;
  bool first = true;
  for (const Column& c : columns()) {
    if (!first) row += ',';
    row += c.print(r);
    first = false;
  }
  return row;
}

std::vector<Record> read_records_jsonl(const std::string& path, bool* truncated_tail) {
  std::ifstream in(path);
  if (!in) throw core::InputError(fmt::format("{}: cannot open records file", path));
  std::vector<std::string> lines;
  std::string line;
  while (std::getline(in, line)) lines.push_back(line);
  if (truncated_tail) *truncated_tail = false;
  std::vector<Record> records;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (lines[i].empty()) continue;
    const auto j = nlohmann::json::parse(lines[i], nullptr, false);
    if (j.is_discarded()) {
      if (i + 1 == lines.size()) {  // a crash mid-write leaves at most one partial last line
        if (truncated_tail) *truncated_tail = true;
        break;
      }
      throw core::InputError(fmt::format("{}:{}: not a JSON record", path, i + 1));
    }
    try {
      records.push_back(record_from_json(j));
    } catch (const core::InputError& e) {
      throw core::InputError(fmt::format("{}:{}: {}", path, i + 1, e.what()));
    }
  }
  return records;
}

}  // namespace urabench::analysis
