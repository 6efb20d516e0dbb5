#include "urabench/harness/experiment_identity.hpp"

#include <fmt/format.h>

#include <fstream>
#include <iterator>
#include <map>
#include <set>

#include "urabench/core/error.hpp"

namespace urabench::harness {
namespace {

using nlohmann::json;

std::string kind_name(PlannerKind k) { return k == PlannerKind::static_planner ? "static" : "dynamic"; }

std::string shown(const json& j) { return j.is_string() ? j.get<std::string>() : j.dump(); }

void differences(const json& a, const json& b, const std::string& path, const std::string& then_name,
                 const std::string& now_name, std::vector<std::string>& out) {
  if (a == b) return;
  if (a.is_object() && b.is_object()) {
    std::set<std::string> keys;
    for (const auto& [k, v] : a.items()) keys.insert(k);
    for (const auto& [k, v] : b.items()) keys.insert(k);
    for (const std::string& k : keys) {
      const std::string at = path.empty() ? k : path + "." + k;
      if (!a.contains(k)) {
        out.push_back(fmt::format("{}: absent in {}, {} {}", at, then_name, shown(b.at(k)), now_name));
      } else if (!b.contains(k)) {
        out.push_back(fmt::format("{}: {} in {}, absent {}", at, shown(a.at(k)), then_name, now_name));
      } else {
        differences(a.at(k), b.at(k), at, then_name, now_name, out);
      }
    }
    return;
  }
  out.push_back(fmt::format("{}: {} in {}, {} {}", path, shown(a), then_name, shown(b), now_name));
}

}  // namespace

json planner_entries(const std::vector<PlannerBlueprint>& blueprints) {
  json out = json::array();
  std::set<std::pair<std::string, std::string>> seen;
  for (const PlannerBlueprint& b : blueprints) {
    if (!seen.insert({b.label, b.params_hash}).second) continue;
    out.push_back({{"label", b.label},
                   {"name", b.name},
                   {"kind", kind_name(b.kind)},
                   {"params", b.effective},
                   {"params_hash", b.params_hash},
                   {"non_default", b.non_default}});
  }
  return out;
}

json identity_components(const Experiment& e, const json& source, std::size_t configured_planners,
                         const std::vector<PlannerBlueprint>& blueprints, const std::vector<DatasetFiles>& datasets) {
  json planners = json::object();
  for (std::size_t i = 0; i < configured_planners && i < blueprints.size(); ++i) {
    const PlannerBlueprint& b = blueprints[i];
    planners[b.label] = {{"name", b.name}, {"kind", kind_name(b.kind)}, {"params", b.effective}};
  }
  json sets = json::object();
  for (const DatasetFiles& d : datasets) {
    json entry = d.settings;
    entry["files"] = d.files_hash;
    sets[d.key] = entry;
  }
  json c = {{"seed", e.seed}, {"grid", e.grid}, {"source", source}, {"planners", planners}, {"datasets", sets}};
  if (!e.replanners.empty()) c["simulation"] = effective_simulation(e.simulation);
  return c;
}

json identity(const json& components) { return {{"hash", hash_hex(components.dump())}, {"components", components}}; }

std::vector<std::string> identity_differences(const json& then, const json& now, const std::string& then_name,
                                              const std::string& now_name) {
  std::vector<std::string> out;
  differences(then, now, "", then_name, now_name, out);
  return out;
}

std::string file_hash(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw core::InputError(fmt::format("{}: cannot read", file.string()));
  const std::string bytes((std::istreambuf_iterator<char>(in)), {});
  if (in.bad()) throw core::InputError(fmt::format("{}: read error", file.string()));
  return hash_hex(bytes);
}

std::string parameters_footer(const json& planners) {
  if (!planners.is_array()) return "";
  std::vector<std::string> parts;
  std::set<std::string> said;
  for (const json& p : planners) {
    if (!p.is_object() || !p.contains("non_default") || !p["non_default"].is_object()) continue;
    std::vector<std::string> kv;
    for (const auto& [k, v] : p["non_default"].items()) kv.push_back(fmt::format("{} = {}", k, v.dump()));
    if (kv.empty()) continue;
    const std::string line = fmt::format("{} ({}): {}", p.value("label", std::string("?")),
                                         p.value("name", std::string("?")), fmt::join(kv, ", "));
    if (said.insert(line).second) parts.push_back(line);
  }
  if (parts.empty()) return "Parameters: every planner ran with its defaults (manifest.json lists them).";
  return fmt::format("Parameters that differ from the defaults (manifest.json lists all): {}.", fmt::join(parts, "; "));
}

}  // namespace urabench::harness
