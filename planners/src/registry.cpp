#include "urabench/planners/registry.hpp"

#include <fmt/format.h>

#include <mutex>

#include "urabench/core/error.hpp"
#include "urabench/planners/astar.hpp"
#include "urabench/planners/catalogue.hpp"
#include "urabench/planners/ompl_rrtstar.hpp"
#include "urabench/planners/rrtstar.hpp"
#include "urabench/planners/urastar.hpp"
#ifdef URABENCH_HAVE_OMPL
#include "ompl_module.hpp"
#include "urabench/core/module.hpp"
#endif

namespace urabench::planners {

std::string_view to_string(EntryKind kind) { return kind == EntryKind::static_planner ? "static" : "replanner"; }

void Catalogue::add(CatalogueEntry entry) {
  if (entry.name.empty() || !entry.make) throw core::InputError("a catalogue entry needs a name and a factory");
  if (!entry.parameters) entry.parameters = [] { return std::vector<ParamDoc>{}; };
  std::unique_lock lock(mutex_);
  for (const CatalogueEntry& e : entries_) {
    if (e.name == entry.name) throw core::InputError(fmt::format("planner '{}' is registered twice", entry.name));
  }
  entries_.push_back(std::move(entry));
}

const CatalogueEntry* Catalogue::find(std::string_view name) const {
  std::shared_lock lock(mutex_);
  for (const CatalogueEntry& e : entries_) {
    if (e.name == name) return &e;
  }
  return nullptr;
}

std::vector<const CatalogueEntry*> Catalogue::entries() const {
  std::shared_lock lock(mutex_);
  std::vector<const CatalogueEntry*> out;
  for (const CatalogueEntry& e : entries_) out.push_back(&e);
  return out;
}

std::vector<std::string> Catalogue::names(EntryKind kind) const {
  std::vector<std::string> out;
  for (const CatalogueEntry* e : entries()) {
    if (e->kind == kind) out.push_back(e->name);
  }
  return out;
}

namespace {

// This library's planners: adding one is its header and source file and one entry here.
void add_static_planners(Catalogue& c) {
  c.add(static_entry<AStar>("astar", "A* on the map thresholded at 0.5", AStarParams{}));
  c.add(static_entry<AStar>("astar30", "A** (the paper): A* on the map thresholded at 0.3",
                            AStarParams{.threshold = 0.3f}));
  c.add(static_entry<AStar>("dijkstra", "Dijkstra on the map thresholded at 0.5",
                            AStarParams{.heuristic = search::HeuristicKind::zero}));
  c.add(static_entry<AStar>("wastar", "weighted A* (weight 2) on the map thresholded at 0.5", AStarParams{.weight = 2.0}));
  c.add(static_entry<UraStar>("urastar", "URA* (the paper): anytime ARA* on the continuous map, eps 6.2 -> 1",
                              UraStarParams{}));
  c.add(static_entry<RrtStar>("rrtstar", "RRT* on the map thresholded at 0.5 (step 5, radius 50, 10000 iterations)",
                              RrtStarParams{}));
#ifdef URABENCH_HAVE_OMPL
  // In its own module, so that only processes that plan with it load libompl (ompl_module.hpp);
  // its parameters are listed from the header's declarations without loading it.
  c.add({EntryKind::static_planner, "ompl-rrtstar", "OMPL's RRTstar on the map thresholded at 0.5 (baseline for rrtstar)",
         [] { return describe_params(OmplRrtStarParams{}); },
         [](const nlohmann::json& o) -> std::unique_ptr<PlannerBase> {
           static auto* const make = core::module_function<ompl_module::MakePlanner>(ompl_module::kName,
                                                                                    ompl_module::kMakePlanner);
           return std::unique_ptr<StaticPlanner>(make(o));
         }});
#endif
}

[[noreturn]] void unknown(std::string_view name) {
  throw core::InputError(fmt::format("unknown planner '{}' (known: {})", name, fmt::join(static_planner_names(), ", ")));
}

const CatalogueEntry* find_static(std::string_view name) {
  const CatalogueEntry* e = catalogue().find(name);
  return e != nullptr && e->kind == EntryKind::static_planner ? e : nullptr;
}

}  // namespace

Catalogue& catalogue() {
  static Catalogue* const c = [] {
    auto* made = new Catalogue();  // never destroyed: planners may be built during static destruction
    add_static_planners(*made);
    return made;
  }();
  return *c;
}

std::unique_ptr<StaticPlanner> make_static_planner(std::string_view name, const nlohmann::json& overrides) {
  const CatalogueEntry* e = find_static(name);
  if (e == nullptr) unknown(name);
  std::unique_ptr<PlannerBase> made = e->make(overrides);
  auto* planner = dynamic_cast<StaticPlanner*>(made.get());
  if (planner == nullptr) throw std::logic_error("catalogue entry '" + e->name + "' did not make a static planner");
  made.release();
  return std::unique_ptr<StaticPlanner>(planner);
}

std::vector<std::string> static_planner_names() { return catalogue().names(EntryKind::static_planner); }

std::string static_planner_summary(std::string_view name) {
  const CatalogueEntry* e = find_static(name);
  if (e == nullptr) unknown(name);
  return e->summary;
}

bool is_static_planner(std::string_view name) { return find_static(name) != nullptr; }

}  // namespace urabench::planners
