#include "urabench/harness/experiment.hpp"

#include <fmt/format.h>

#include <fstream>
#include <limits>
#include <set>
#include <sstream>
#include <toml++/toml.h>

#include "urabench/analysis/tables.hpp"
#include "urabench/core/error.hpp"
#include "urabench/core/input_file.hpp"
#include "urabench/core/json_file.hpp"
#include "urabench/core/param_range.hpp"
#include "urabench/datasets/movingai.hpp"

namespace urabench::harness {
namespace {

using core::InputError;
using nlohmann::json;

void require_keys(const json& j, const std::set<std::string>& allowed, const std::string& where) {
  if (!j.is_object()) throw InputError(fmt::format("{}: expected a table", where));
  for (const auto& [k, v] : j.items()) {
    if (!allowed.contains(k)) {
      throw InputError(fmt::format("{}: unknown key '{}' (known: {})", where, k, fmt::join(allowed, ", ")));
    }
  }
}

template <class T>
T get(const json& j, const std::string& key, const T& fallback, const std::string& where) {
  if (!j.contains(key)) return fallback;
  const json& v = j.at(key);
  const bool ok = std::is_same_v<T, bool>          ? v.is_boolean()
                  : std::is_integral_v<T>          ? v.is_number_integer()
                  : std::is_floating_point_v<T>    ? v.is_number()
                  : std::is_same_v<T, std::string> ? v.is_string()
                                                   : true;
  if (!ok) throw InputError(fmt::format("{}: key '{}' has the wrong type ({})", where, key, v.dump()));
  if constexpr (std::is_integral_v<T> && !std::is_same_v<T, bool>) {
    // nlohmann's get<int> would wrap a large value silently.
    const bool fits = v.is_number_unsigned()
                          ? v.get<std::uint64_t>() <= static_cast<std::uint64_t>(std::numeric_limits<T>::max())
                          : v.get<std::int64_t>() >= std::numeric_limits<T>::min() &&
                                v.get<std::int64_t>() <= std::numeric_limits<T>::max();
    if (!fits) throw InputError(fmt::format("{}: key '{}' = {} is out of range", where, key, v.dump()));
  }
  return v.get<T>();
}

std::vector<PlannerSpec> parse_planners(const json& j, const std::string& key, const std::string& where) {
  std::vector<PlannerSpec> out;
  if (!j.contains(key)) return out;
  if (!j.at(key).is_array()) throw InputError(fmt::format("{}: '{}' must be an array of tables ([[{}]])", where, key, key));
  std::set<std::string> labels;
  int i = 0;
  for (const json& p : j.at(key)) {
    const std::string w = fmt::format("{}: {}[{}]", where, key, i++);
    require_keys(p, {"name", "label", "params"}, w);
    PlannerSpec s;
    s.name = get<std::string>(p, "name", "", w);
    if (s.name.empty()) throw InputError(w + ": 'name' is required");
    s.label = get<std::string>(p, "label", s.name, w);
    if (p.contains("params")) {
      if (!p.at("params").is_object()) throw InputError(w + ": 'params' must be a table");
      s.params = p.at("params");
    }
    if (!labels.insert(s.label).second) throw InputError(fmt::format("{}: duplicate planner label '{}'", w, s.label));
    out.push_back(std::move(s));
  }
  return out;
}

DatasetSpec parse_dataset(const json& d, const std::filesystem::path& file, const std::string& w) {
  DatasetSpec s;
  if (!d.is_object()) throw InputError(fmt::format("{}: expected a table", w));
  s.type = get<std::string>(d, "type", "images", w);
  if (s.type == "movingai") {
    require_keys(d, {"type", "name", "path", "buckets", "max_maps", "max_problems_per_map", "corner_cutting",
                     "required"},
                 w);
    s.name = get<std::string>(d, "name", "movingai", w);
    s.split = "scen";
    const std::string path = get<std::string>(d, "path", "", w);
    if (path.empty()) throw InputError(w + ": 'path' (a folder of .map/.map.scen pairs or one .scen file) is required");
    s.path = resolve_project_path(path, file);
    s.buckets = get<std::string>(d, "buckets", "all", w);
    (void)datasets::movingai::parse_buckets(s.buckets, w);
    s.max_images = get<int>(d, "max_maps", 0, w);
    s.max_problems_per_image = get<int>(d, "max_problems_per_map", 0, w);
    s.corner_cutting = get<bool>(d, "corner_cutting", false, w);
  } else if (s.type == "images") {
    require_keys(d, {"type", "name", "split", "problems", "required", "max_images", "max_problems_per_image"}, w);
    s.name = get<std::string>(d, "name", "", w);
    if (s.name.empty()) throw InputError(w + ": 'name' is required");
    s.split = get<std::string>(d, "split", "test", w);
    const std::string problems = get<std::string>(d, "problems", "", w);
    if (problems.empty()) throw InputError(w + ": 'problems' (a CSV under datasets/problems/) is required");
    s.problems = resolve_project_path(problems, file);
    s.max_images = get<int>(d, "max_images", 0, w);
    s.max_problems_per_image = get<int>(d, "max_problems_per_image", 0, w);
  } else {
    throw InputError(fmt::format("{}: type '{}': expected \"images\" or \"movingai\"", w, s.type));
  }
  s.required = get<bool>(d, "required", false, w);
  if (s.max_images < 0 || s.max_problems_per_image < 0) throw InputError(w + ": limits must be >= 0");
  return s;
}

// [sweep]: source = {key = [v1, v2, ...], ...} (scalars, lists of one length >= 2), mark = "run dir".
void parse_sweep(const json& j, const std::filesystem::path& file, Experiment& e, const std::string& where) {
  require_keys(j, {"source", "mark"}, where);
  if (!j.contains("source") || !j.at("source").is_object() || j.at("source").empty()) {
    throw InputError(where + ": needs a [sweep.source] table of source parameters, each a list of values");
  }
  std::size_t points = 0;
  for (const auto& [key, values] : j.at("source").items()) {
    const std::string w = fmt::format("{}.source.{}", where, key);
    if (key == "type") throw InputError(w + ": the source type cannot be swept (a sweep varies one source's parameters)");
    if (!values.is_array() || values.size() < 2) throw InputError(w + ": expected a list of two or more values");
    for (const json& v : values) {
      if (v.is_structured() || v.is_null()) throw InputError(fmt::format("{}: {} is not a number, string or boolean", w, v.dump()));
    }
    if (points != 0 && values.size() != points) {
      throw InputError(fmt::format("{}: {} values, but the other lists have {} (lists are zipped into points)", w,
                                   values.size(), points));
    }
    points = values.size();
  }
  for (std::size_t i = 0; i < points; ++i) {
    SweepPoint p;
    for (const auto& [key, values] : j.at("source").items()) {
      p.source[key] = values.at(i);
      p.label += fmt::format("{}{}={}", p.label.empty() ? "" : ", ", key, values.at(i).dump());
    }
    e.sweep.push_back(std::move(p));
  }
  if (j.contains("mark")) {
    if (!j.at("mark").is_string()) throw InputError(where + ": 'mark' must be the path of a run directory");
    e.sweep_mark = resolve_project_path(j.at("mark").get<std::string>(), file);
  }
}

}  // namespace

std::filesystem::path resolve_project_path(const std::filesystem::path& p, const std::filesystem::path& experiment_file) {
  // Non-throwing: a symbolic-link loop counts as present, so that its reader names it.
  const auto present = [](const std::filesystem::path& q) {
    std::error_code ec;
    return std::filesystem::exists(q, ec) || ec == std::errc::too_many_symbolic_link_levels;
  };
  if (p.is_absolute() || present(p)) return p;
  const auto from_root = experiment_file.parent_path().parent_path() / p;
  if (present(from_root)) return from_root;
#ifdef URABENCH_SOURCE_DIR
  const auto from_source = std::filesystem::path(URABENCH_SOURCE_DIR) / p;
  if (present(from_source)) return from_source;
#endif
  return p;
}

Experiment parse_experiment(const json& j, const std::filesystem::path& file) {
  const std::string where = file.string();
  require_keys(j, {"name", "description", "seed", "grid", "data_root", "source", "failure_penalty", "datasets",
                   "planners", "replanners", "simulation", "sweep"},
               where);
  Experiment e;
  e.file = file;
  e.as_json = j;
  e.name = get<std::string>(j, "name", file.stem().string(), where);
  e.description = get<std::string>(j, "description", "", where);
  // The whole of 0..2^64-1 (JSON can write seeds above 2^63; TOML cannot); a negative or
  // fractional seed is refused, never wrapped.
  if (j.contains("seed")) {
    if (!j.at("seed").is_number_integer()) {
      throw InputError(fmt::format("{}: key 'seed' has the wrong type ({})", where, j.at("seed").dump()));
    }
    e.seed = core::read_in_range(j.at("seed"), core::ParamRange<std::uint64_t>{}, where + ": 'seed'");
  }
  e.grid = get<int>(j, "grid", 600, where);
  if (e.grid < 8 || e.grid > 20000) throw InputError(fmt::format("{}: 'grid' = {} must be in 8..20000", where, e.grid));
  if (j.contains("data_root")) e.data_root = get<std::string>(j, "data_root", "", where);
  if (j.contains("source")) {
    if (!j.at("source").is_object()) throw InputError(where + ": 'source' must be a table with a 'type'");
    e.source = j.at("source");
  }
  e.failure_penalty = get<std::string>(j, "failure_penalty", "2max", where);
  try {
    (void)analysis::parse_failure_penalty(e.failure_penalty);
  } catch (const InputError& err) {
    throw InputError(fmt::format("{}: {}", where, err.what()));
  }
  if (!j.contains("datasets") || !j.at("datasets").is_array() || j.at("datasets").empty()) {
    throw InputError(where + ": needs at least one [[datasets]] table");
  }
  int i = 0;
  for (const json& d : j.at("datasets")) {
    const std::string w = fmt::format("{}: datasets[{}]", where, i++);
    e.datasets.push_back(parse_dataset(d, file, w));
  }
  e.planners = parse_planners(j, "planners", where);
  e.replanners = parse_planners(j, "replanners", where);
  if (e.planners.empty() && e.replanners.empty()) throw InputError(where + ": needs [[planners]] or [[replanners]]");
  if (j.contains("simulation")) {
    if (!j.at("simulation").is_object()) throw InputError(where + ": 'simulation' must be a table");
    e.simulation = j.at("simulation");
  }
  if (j.contains("sweep")) parse_sweep(j.at("sweep"), file, e, where + ": sweep");
  return e;
}

Experiment load_experiment(const std::filesystem::path& file) {
  try {
    core::require_readable_file(file);
  } catch (const InputError& e) {
    throw InputError(fmt::format("{} (the experiment file)", e.what()));
  }
  json j;
  if (file.extension() == ".json") {
    j = core::read_json_file(file);
  } else {
    try {
      const toml::table t = toml::parse_file(file.string());
      std::ostringstream ss;
      ss << toml::json_formatter{t};
      j = json::parse(ss.str(), nullptr, false);
      if (j.is_discarded()) throw InputError(fmt::format("{}: holds a value that JSON cannot represent", file.string()));
    } catch (const toml::parse_error& err) {
      const auto& at = err.source().begin;
      throw InputError(fmt::format("{}:{}:{}: {}", file.string(), at.line, at.column, err.description()));
    }
  }
  return parse_experiment(j, file);
}

}  // namespace urabench::harness
