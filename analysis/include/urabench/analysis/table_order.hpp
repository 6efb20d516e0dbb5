#pragma once
// What makes the tables independent of how the cases of a run were scheduled: the same records in any
// order (one process, shards merged in any order, a resumed run) give byte-identical tables.
//  - Records enter every summary sorted by key (`sorted_by_key`), so sums and bootstrap draws see the
//    values in one order.
//  - Each bootstrap interval draws from its own stream, seeded from the experiment's seed and the
//    table cell it belongs to (`cell_seed`), never from a shared generator or the record position.
#include <cstdint>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "urabench/analysis/record.hpp"

namespace urabench::analysis {

// The seed of an experiment that does not set one (Experiment::seed's default).
inline constexpr std::uint64_t kDefaultTableSeed = 1;

// Records ordered by Record::key(); records with equal keys (which a clean run never has) are
// ordered by their whole JSON text, so that even then the order is a function of the set.
std::vector<Record> sorted_by_key(std::vector<Record> records);

// The seed of one table cell's bootstrap: a hash of the experiment seed and the cell's identity
// (record kind, dataset, planner label, metric name). Pure: no global state, no order.
std::uint64_t cell_seed(std::uint64_t experiment_seed, std::string_view kind, std::string_view dataset,
                        std::string_view planner, std::string_view metric);

// The experiment seed recorded in a run's manifest.json (`experiment.seed`); kDefaultTableSeed when
// the experiment did not set one. Throws core::InputError when it is present but not a seed.
std::uint64_t table_seed_from_manifest(const nlohmann::json& manifest);

}  // namespace urabench::analysis
