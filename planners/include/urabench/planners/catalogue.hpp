#pragma once
// The planner catalogue: every planner a config, `plan --planner`, a benchmark or `urabench
// planners` can name, static planners and replanners alike. An entry is a kind, a name, a one-line
// summary, the declared parameters (defaults, ranges, docs: params.hpp) and a factory that builds
// the planner from JSON overrides.
//
// Why a list that each library adds to, and not self-registering static objects or one table
// here: the planners library sits below the replanning library (replanning may use planners, not
// the reverse), so no table in this library can name D* Lite or URD*. OMPL and nav2 both register
// explicitly rather than through static constructors: OMPL's benchmark takes PlannerAllocators
// that the caller adds, nav2 loads the plugins a configuration names through pluginlib's
// ClassLoader, and neither relies on a global constructor running, which in a static library
// (ours are .a files) the linker drops silently when nothing else references its object file.
// So this library owns the list and fills it with its own planners on first use, the replanning
// library adds its entries the first time replanning::catalogue() is asked for (that function is
// the full catalogue, planners' and replanners'), and anyone else - a test's toy planner, an
// out-of-tree planner - calls catalogue().add() before use.
#include <deque>
#include <functional>
#include <memory>
#include <shared_mutex>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "urabench/planners/params.hpp"
#include "urabench/planners/planner.hpp"

namespace urabench::planners {

enum class EntryKind { static_planner, replanner };
// "static" / "replanner", as `urabench planners` prints them.
std::string_view to_string(EntryKind kind);

struct CatalogueEntry {
  EntryKind kind = EntryKind::static_planner;
  std::string name;
  std::string summary;  // one line
  // The declared parameters, with this entry's defaults (describe_params of its params struct).
  std::function<std::vector<ParamDoc>()> parameters;
  // Builds the planner with `overrides` applied to the defaults; core::InputError for an unknown
  // key or a bad value. A static_planner entry's product is a StaticPlanner, a replanner's a
  // replanning::Replanner.
  std::function<std::unique_ptr<PlannerBase>(const nlohmann::json& overrides)> make;
};

class Catalogue {
 public:
  // Adds an entry; core::InputError when its name is taken or it has no factory.
  void add(CatalogueEntry entry);
  // nullptr for an unknown name. Entries are never removed, so the pointer stays valid.
  const CatalogueEntry* find(std::string_view name) const;
  // Every entry, in the order added.
  std::vector<const CatalogueEntry*> entries() const;
  std::vector<std::string> names(EntryKind kind) const;

 private:
  mutable std::shared_mutex mutex_;
  std::deque<CatalogueEntry> entries_;  // a deque: add() never moves an entry find() returned
};

// The process's catalogue, holding this library's static planners (and whatever else was added;
// replanning::catalogue() adds the replanners).
Catalogue& catalogue();

// An entry for a planner whose parameters are a struct with fields() and with() (params.hpp):
// `make(name, params)` builds it from `defaults` with the overrides applied, and the listing shows
// `defaults` as each parameter's default.
template <class Params, class Make>
CatalogueEntry make_entry(EntryKind kind, std::string name, std::string summary, Params defaults, Make make) {
  return {kind, name, std::move(summary), [defaults] { return describe_params(defaults); },
          [name, defaults, make](const nlohmann::json& o) -> std::unique_ptr<PlannerBase> {
            return make(name, defaults.with(o, name));
          }};
}

// A static planner whose constructor is Planner(std::string name, Params params).
template <class Planner, class Params>
CatalogueEntry static_entry(std::string name, std::string summary, Params defaults) {
  return make_entry(EntryKind::static_planner, std::move(name), std::move(summary), std::move(defaults),
                    [](const std::string& n, Params p) { return std::make_unique<Planner>(n, std::move(p)); });
}

}  // namespace urabench::planners
