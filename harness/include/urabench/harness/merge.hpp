#pragma once
// Merges the output directories of the shards of one run (`urabench run --shard i/N`, e.g. the tasks
// of a Slurm array) into one run directory, as if one process had run every case.
//
// Checks, each failure a core::InputError naming the directory and what disagrees:
//  - every part has a readable manifest.json and records.jsonl;
//  - the manifests agree on the experiment (its seed, and a hash of the whole configuration), the
//    commit and the shard count N, and each shard index appears at most once;
//  - no case key appears twice, and every record belongs to the experiment and to its part's shard;
//  - the cases of the experiment (the runner's own enumeration, case i owned by shard i % N) are all
//    present, unless allow_missing: then the missing ones are listed in the manifest and the tables
//    say how many there are.
// Writes records.jsonl/csv (sorted by key), paths.jsonl when every part has one, manifest.json (with
// a "merge" section listing the parts and the missing cases) and the tables.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace urabench::harness {

struct MergeOptions {
  std::vector<std::filesystem::path> parts;  // shard output directories, in any order
  std::filesystem::path out;
  bool allow_missing = false;
  std::optional<std::filesystem::path> data_root;  // to enumerate the cases; default as `urabench run`
};

struct MissingCase {
  std::string key;
  int shard = 0;  // the shard that owns it
};

struct MergeSummary {
  std::size_t records = 0, errors = 0;
  int shard_count = 0;
  std::vector<MissingCase> missing;
  std::string tables_markdown;
};

MergeSummary merge_runs(const MergeOptions& options);

// Hex digest of an experiment's configuration (its JSON, keys sorted): equal for equal experiments.
std::string experiment_hash(const nlohmann::json& experiment);

}  // namespace urabench::harness
