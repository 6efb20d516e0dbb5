#include "urabench/analysis/table_order.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "urabench/core/error.hpp"
#include "urabench/core/fnv1a.hpp"

namespace urabench::analysis {
std::vector<Record> sorted_by_key(std::vector<Record> records) {
  struct Keyed {
    std::string key;
    Record record;
  };
  std::vector<Keyed> keyed;
  keyed.reserve(records.size());
  for (Record& r : records) keyed.push_back({r.key(), std::move(r)});
  std::sort(keyed.begin(), keyed.end(), [](const Keyed& a, const Keyed& b) {
    if (a.key != b.key) return a.key < b.key;
    return to_json(a.record).dump() < to_json(b.record).dump();
  });
  std::vector<Record> out;
  out.reserve(keyed.size());
  for (Keyed& k : keyed) out.push_back(std::move(k.record));
  return out;
}

std::uint64_t cell_seed(std::uint64_t experiment_seed, std::string_view kind, std::string_view dataset,
                        std::string_view planner, std::string_view metric) {
  return core::seed_from_fields(experiment_seed, {kind, dataset, planner, metric});
}

std::uint64_t table_seed_from_manifest(const nlohmann::json& manifest) {
  if (!manifest.is_object() || !manifest.contains("experiment")) return kDefaultTableSeed;
  const auto& e = manifest.at("experiment");
  if (!e.is_object() || !e.contains("seed")) return kDefaultTableSeed;
  const auto& s = e.at("seed");
  if (!s.is_number_integer() || s.get<std::int64_t>() < 0) {
    throw core::InputError(fmt::format("manifest: experiment.seed is {}, expected an integer >= 0", s.dump()));
  }
  return s.get<std::uint64_t>();
}

}  // namespace urabench::analysis
