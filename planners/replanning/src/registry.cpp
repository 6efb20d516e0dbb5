#include "urabench/replanning/registry.hpp"

#include <fmt/format.h>

#include "urabench/core/error.hpp"
#include "urabench/replanning/dstar_lite.hpp"
#include "urabench/replanning/rra_star.hpp"
#include "urabench/replanning/urd_star.hpp"

namespace urabench::replanning {
namespace {

using planners::CatalogueEntry;
using planners::EntryKind;

// A replanner whose constructor is Planner(Params params).
template <class Planner, class Params>
CatalogueEntry replanner_entry(std::string name, std::string summary, Params defaults) {
  return planners::make_entry(EntryKind::replanner, std::move(name), std::move(summary), std::move(defaults),
                              [](const std::string&, Params p) { return std::make_unique<Planner>(std::move(p)); });
}

// This library's replanners: adding one is its header and source file and one entry here.
void add_replanners(planners::Catalogue& c) {
  c.add(replanner_entry<RraStar>("rrastar", "Rapidly Replanning A* (Ganganath et al. 2016), all-free initial belief",
                                 RraStarParams{}));
  c.add(replanner_entry<DStarLite>("dstarlite", "D* Lite (Koenig & Likhachev 2002), all-free initial belief",
                                   DStarLiteParams{}));
  c.add(replanner_entry<UrdStar>("urdstar", "URD* (the paper): URA* tree + D* Lite repairs with the URD* heuristic",
                                 UrdStarParams{}));
}

[[noreturn]] void unknown(std::string_view name) {
  throw core::InputError(fmt::format("unknown replanner '{}' (known: {})", name, fmt::join(replanner_names(), ", ")));
}

const CatalogueEntry* find_replanner(std::string_view name) {
  const CatalogueEntry* e = catalogue().find(name);
  return e != nullptr && e->kind == EntryKind::replanner ? e : nullptr;
}

}  // namespace

const planners::Catalogue& catalogue() {
  // Once per process, thread-safe (a function-local static's initialisation).
  static const bool added = [] {
    add_replanners(planners::catalogue());
    return true;
  }();
  (void)added;
  return planners::catalogue();
}

std::unique_ptr<Replanner> make_replanner(std::string_view name, const nlohmann::json& overrides) {
  const CatalogueEntry* e = find_replanner(name);
  if (e == nullptr) unknown(name);
  std::unique_ptr<planners::PlannerBase> made = e->make(overrides);
  auto* replanner = dynamic_cast<Replanner*>(made.get());
  if (replanner == nullptr) throw std::logic_error("catalogue entry '" + e->name + "' did not make a replanner");
  made.release();
  return std::unique_ptr<Replanner>(replanner);
}

std::vector<std::string> replanner_names() { return catalogue().names(EntryKind::replanner); }

std::string replanner_summary(std::string_view name) {
  const CatalogueEntry* e = find_replanner(name);
  if (e == nullptr) unknown(name);
  return e->summary;
}

bool is_replanner(std::string_view name) { return find_replanner(name) != nullptr; }

}  // namespace urabench::replanning
