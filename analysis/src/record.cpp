#include "urabench/analysis/record.hpp"

#include <fmt/format.h>

#include <fstream>
#include <map>

#include "urabench/analysis/record_schema.hpp"
#include "urabench/core/error.hpp"
#include "urabench/core/input_file.hpp"
#include "urabench/core/json_file.hpp"
#include "urabench/core/param_range.hpp"

namespace urabench::analysis {
namespace {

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

// Both directions walk record_fields() (record_schema.hpp), the one definition of the format.
nlohmann::json to_json(const Record& r) {
  nlohmann::json j = nlohmann::json::object();
  for (const RecordField& f : record_fields()) {
    if (f.written != nullptr && !f.written(r)) continue;
    std::visit(
        [&](auto member) {
          using M = decltype(member);
          if constexpr (std::is_same_v<M, std::pair<int Record::*, int Record::*>>) {
            j[f.key] = {r.*member.first, r.*member.second};
          } else if constexpr (std::is_same_v<M, std::optional<double> Record::*> ||
                               std::is_same_v<M, std::optional<int> Record::*>) {
            j[f.key] = (r.*member).has_value() ? nlohmann::json(*(r.*member)) : nlohmann::json();
          } else {
            j[f.key] = r.*member;
          }
        },
        f.member);
  }
  return j;
}

namespace {

// One JSON value into one member: types are checked (no silent conversion, no integer wrap);
// ranges are check_record's.
template <class T>
T read_value(const nlohmann::json& v, const char* key) {
  const std::string where = fmt::format("field '{}'", key);
  if constexpr (std::is_same_v<T, std::string>) {
    if (!v.is_string()) throw core::InputError(fmt::format("{}: expected a string, got {}", where, v.dump()));
    return v.get<std::string>();
  } else if constexpr (std::is_same_v<T, bool>) {
    if (!v.is_boolean()) throw core::InputError(fmt::format("{}: expected true or false, got {}", where, v.dump()));
    return v.get<bool>();
  } else {
    return core::read_in_range(v, core::ParamRange<T>{}, where);
  }
}

}  // namespace

Record record_from_json(const nlohmann::json& j) {
  if (!j.is_object()) throw core::InputError("malformed record: not a JSON object");
  Record r;
  for (const RecordField& f : record_fields()) {
    if (!j.contains(f.key)) {
      if (f.required) throw core::InputError(fmt::format("malformed record: no field '{}'", f.key));
      continue;
    }
    const nlohmann::json& v = j.at(f.key);
    std::visit(
        [&](auto member) {
          using M = decltype(member);
          if constexpr (std::is_same_v<M, std::pair<int Record::*, int Record::*>>) {
            if (!v.is_array() || v.size() != 2) {
              throw core::InputError(fmt::format("field '{}': expected [a, b], got {}", f.key, v.dump()));
            }
            r.*member.first = read_value<int>(v[0], f.key);
            r.*member.second = read_value<int>(v[1], f.key);
          } else if constexpr (std::is_same_v<M, std::optional<double> Record::*>) {
            if (!v.is_null()) r.*member = read_value<double>(v, f.key);
          } else if constexpr (std::is_same_v<M, std::optional<int> Record::*>) {
            if (!v.is_null()) r.*member = read_value<int>(v, f.key);
          } else {
            using T = std::remove_reference_t<decltype(r.*member)>;
            r.*member = read_value<T>(v, f.key);
          }
        },
        f.member);
  }
  check_record(r);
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

namespace {

struct NumberedRecords {
  std::vector<Record> records;
  std::vector<std::size_t> lines;  // the line of each record, from 1
};

NumberedRecords read_numbered(const std::string& path, bool* truncated_tail) {
  if (const std::string why = core::unreadable_reason(path); !why.empty()) {
    throw core::InputError(fmt::format("{}: cannot open records file ({})", path, why));
  }
  std::ifstream in = core::open_input_file(path, std::ios::in);
  std::vector<std::string> lines;
  std::string line;
  while (std::getline(in, line)) lines.push_back(line);
  if (in.bad()) throw core::InputError(fmt::format("{}: read error", path));
  if (truncated_tail) *truncated_tail = false;
  NumberedRecords out;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (lines[i].empty()) continue;
    // A crash mid-write leaves at most one partial last line; any other line must be JSON.
    const bool last = i + 1 == lines.size();
    const std::optional<nlohmann::json> parsed =
        last ? core::try_parse_json(lines[i]) : std::optional(core::parse_json_line(lines[i], path, i + 1, "record"));
    if (!parsed) {
      if (truncated_tail) *truncated_tail = true;
      break;
    }
    const nlohmann::json& j = *parsed;
    try {
      out.records.push_back(record_from_json(j));
      out.lines.push_back(i + 1);
    } catch (const core::InputError& e) {
      throw core::InputError(fmt::format("{}:{}: {}", path, i + 1, e.what()));
    }
  }
  return out;
}

}  // namespace

std::vector<Record> read_records_jsonl(const std::string& path, bool* truncated_tail) {
  return read_numbered(path, truncated_tail).records;
}

std::vector<Record> read_records_for_tables(const std::string& path) {
  bool truncated = false;
  NumberedRecords in = read_numbered(path, &truncated);
  if (in.records.empty()) {
    throw core::InputError(fmt::format("{}: no records{} (a run that wrote nothing, or the wrong directory?)", path,
                                       truncated ? " (only a line cut short)" : ""));
  }
  std::map<std::string, std::size_t> first_line;
  for (std::size_t i = 0; i < in.records.size(); ++i) {
    const auto [it, fresh] = first_line.emplace(in.records[i].key(), in.lines[i]);
    if (!fresh) {
      throw core::InputError(fmt::format("{}:{}: duplicate record for {} (first on line {}); a record counts once",
                                         path, in.lines[i], in.records[i].key(), it->second));
    }
  }
  return std::move(in.records);
}

}  // namespace urabench::analysis
