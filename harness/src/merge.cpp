#include "urabench/harness/merge.hpp"

#include <fmt/format.h>

#include <fstream>
#include <map>
#include <set>
#include <unordered_map>

#include "urabench/analysis/record.hpp"
#include "urabench/analysis/tables.hpp"
#include "urabench/core/error.hpp"
#include "urabench/core/file_write.hpp"
#include "urabench/core/fnv1a.hpp"
#include "urabench/core/json_file.hpp"
#include "urabench/harness/experiment.hpp"
#include "urabench/harness/experiment_identity.hpp"
#include "urabench/harness/manifest.hpp"
#include "urabench/harness/record_writer.hpp"
#include "urabench/harness/run_directory.hpp"
#include "urabench/harness/runner.hpp"

namespace urabench::harness {
namespace {

namespace fs = std::filesystem;
using analysis::Record;
using core::InputError;
using nlohmann::json;

// One shard's output directory, as read.
struct Part {
  fs::path dir;
  json manifest;
  int shard = 0, shard_count = 0;
  std::uint64_t seed = 0;
  std::string config_hash, commit;
  std::vector<Record> records;
};

Part read_part(const fs::path& dir) {
  Part p;
  p.dir = dir;
  p.manifest = RunDirectory(dir).read_run_manifest();
  const fs::path file = RunDirectory(dir).manifest();
  const json shard = p.manifest.value("shard", json());
  if (!shard.is_array() || shard.size() != 2 || !shard[0].is_number_integer() || !shard[1].is_number_integer() ||
      shard[1].get<int>() < 1 || shard[0].get<int>() < 0 || shard[0].get<int>() >= shard[1].get<int>()) {
    throw InputError(fmt::format("{}: 'shard' is {}, expected [i, N] with 0 <= i < N", file.string(), shard.dump()));
  }
  p.shard = shard[0].get<int>();
  p.shard_count = shard[1].get<int>();
  try {
    p.seed = analysis::table_seed_from_manifest(p.manifest);
  } catch (const InputError& e) {
    throw InputError(fmt::format("{}: {}", file.string(), e.what()));
  }
  p.config_hash = experiment_hash(p.manifest.at("experiment"));
  const json commit = p.manifest.value(json::json_pointer("/git/commit"), json());
  if (!commit.is_string()) throw InputError(fmt::format("{}: no 'git.commit'", file.string()));
  p.commit = commit.get<std::string>();
  bool truncated = false;
  p.records = analysis::read_records_jsonl(RunDirectory(dir).records().string(), &truncated);
  if (truncated) {
    fmt::print(stderr, "merge: {}: ignored a partial last record (the task was killed while writing it)\n",
               RunDirectory(dir).records().string());
  }
  return p;
}

std::string shard_name(int i, int n) { return fmt::format("{}/{}", i, n); }

// The parts must come from the same experiment, seed, commit and split, each shard at most once.
void check_parts_agree(const std::vector<Part>& parts) {
  const Part& ref = parts.front();
  std::map<int, const Part*> by_shard;
  for (const Part& p : parts) {
    const auto differs = [&](const char* what, const std::string& mine, const std::string& theirs) {
      return InputError(fmt::format("{}: {} is {}, but {} has {}", p.dir.string(), what, mine, ref.dir.string(), theirs));
    };
    if (p.seed != ref.seed) throw differs("the experiment seed", std::to_string(p.seed), std::to_string(ref.seed));
    if (p.config_hash != ref.config_hash) {
      throw differs("the experiment configuration (hash)", p.config_hash, ref.config_hash);
    }
    if (p.commit != ref.commit) throw differs("the commit", p.commit, ref.commit);
    if (p.shard_count != ref.shard_count) {
      throw differs("the shard count", std::to_string(p.shard_count), std::to_string(ref.shard_count));
    }
    const json mine = p.manifest.value(json::json_pointer("/identity/components"), json());
    const json theirs = ref.manifest.value(json::json_pointer("/identity/components"), json());
    if (const auto diffs = identity_differences(theirs, mine, ref.dir.string(), "here"); !diffs.empty()) {
      throw InputError(fmt::format("{}: the experiment differs from {}'s:\n  {}", p.dir.string(), ref.dir.string(),
                                   fmt::join(diffs, "\n  ")));
    }
    const auto [it, fresh] = by_shard.emplace(p.shard, &p);
    if (!fresh) {
      throw InputError(fmt::format("{}: shard {} is given twice, here and in {}", p.dir.string(),
                                   shard_name(p.shard, p.shard_count), it->second->dir.string()));
    }
  }
}

// Every case of the experiment, in the runner's order (so that case i belongs to shard i % N).
std::vector<std::string> enumerate_cases(const Part& ref, int shard_count, const std::optional<fs::path>& data_root,
                                         std::vector<std::string>& skipped) {
  const Experiment e = parse_experiment(ref.manifest.at("experiment"), RunDirectory(ref.dir).manifest());
  RunOptions o;
  o.list_only = true;
  o.threads = 1;
  o.shard_count = shard_count;
  o.progress = false;
  o.data_root = data_root;
  RunSummary s = run_experiment(e, o);
  skipped = s.skipped;
  return std::move(s.case_keys);
}

// paths.jsonl lines of the merged records, sorted by key, when every part saved its paths.
std::optional<std::string> merged_paths(const std::vector<Part>& parts, const std::set<std::string>& keys) {
  std::map<std::string, std::string> lines;
  for (const Part& p : parts) {
    std::ifstream in(RunDirectory(p.dir).paths());
    if (!in) return std::nullopt;
    std::string line;
    while (std::getline(in, line)) {
      const auto j = core::try_parse_json(line);
      if (!j || !j->is_object() || !j->contains("key") || !(*j)["key"].is_string()) continue;  // a cut line
      const std::string key = (*j)["key"].get<std::string>();
      if (keys.contains(key)) lines.emplace(key, line);
    }
  }
  std::string text;
  for (const auto& [key, line] : lines) text += line + "\n";
  return text;
}

std::string describe_missing(const std::vector<MissingCase>& missing, std::size_t total,
                             const std::map<int, const Part*>& by_shard, int n) {
  std::map<int, std::size_t> per_shard;
  for (const MissingCase& m : missing) ++per_shard[m.shard];
  std::string text = fmt::format("{} of {} case(s) are missing:", missing.size(), total);
  for (const auto& [shard, count] : per_shard) {
    const auto it = by_shard.find(shard);
    text += fmt::format(" shard {} ({}): {};", shard_name(shard, n),
                        it != by_shard.end() ? it->second->dir.string() : std::string("no directory given"), count);
  }
  constexpr std::size_t kListed = 50;
  for (std::size_t i = 0; i < missing.size() && i < kListed; ++i) {
    text += fmt::format("\n  {} (shard {})", missing[i].key, shard_name(missing[i].shard, n));
  }
  if (missing.size() > kListed) text += fmt::format("\n  ... and {} more", missing.size() - kListed);
  return text;
}

}  // namespace

std::string experiment_hash(const json& experiment) {
  return fmt::format("{:016x}", core::fnv1a(experiment.dump(), core::kRunHashBasis));  // dump() sorts object keys
}

MergeSummary merge_runs(const MergeOptions& options) {
  if (options.parts.empty()) throw InputError("merge: no shard directories given");
  std::vector<Part> parts;
  for (const fs::path& dir : options.parts) {
    if (fs::exists(options.out) && fs::exists(dir) && fs::equivalent(dir, options.out)) {
      throw InputError(fmt::format("{}: --out is one of the shard directories; merge into a new directory", dir.string()));
    }
    parts.push_back(read_part(dir));
  }
  check_parts_agree(parts);
  const int n = parts.front().shard_count;
  std::map<int, const Part*> by_shard;
  for (const Part& p : parts) by_shard[p.shard] = &p;

  std::vector<std::string> skipped;
  const std::vector<std::string> cases = enumerate_cases(parts.front(), n, options.data_root, skipped);
  std::unordered_map<std::string, std::size_t> index;  // case key -> position in the runner's order
  std::vector<std::size_t> per_shard(static_cast<std::size_t>(n), 0);
  for (std::size_t i = 0; i < cases.size(); ++i) {
    index.emplace(cases[i], i);
    ++per_shard[i % static_cast<std::size_t>(n)];
  }
  const std::string skipped_hint =
      skipped.empty() ? "" : fmt::format(" (here: {}; pass --data DIR)", fmt::join(skipped, "; "));

  // Each record once, in the part whose shard owns it; each complete part holds as many cases as
  // the enumeration gives its shard.
  std::map<std::string, const Part*> owner_of;
  std::vector<Record> records;
  for (const Part& p : parts) {
    const json in_shard = p.manifest.value(json::json_pointer("/cases/in_shard"), json());
    if (in_shard.is_number_integer() && in_shard.get<std::size_t>() != per_shard[static_cast<std::size_t>(p.shard)]) {
      throw InputError(fmt::format("{}: its manifest counts {} case(s) in shard {} but the experiment enumerated here "
                                   "gives that shard {}{}",
                                   p.dir.string(), in_shard.get<std::size_t>(), shard_name(p.shard, n),
                                   per_shard[static_cast<std::size_t>(p.shard)], skipped_hint));
    }
    for (const Record& r : p.records) {
      const std::string key = r.key();
      const auto [it, fresh] = owner_of.emplace(key, &p);
      if (!fresh) {
        throw InputError(fmt::format("{}: case {} appears twice (also in {})", p.dir.string(), key,
                                     it->second == &p ? "the same records.jsonl" : it->second->dir.string()));
      }
      const auto at = index.find(key);
      if (at == index.end()) {
        throw InputError(fmt::format("{}: case {} is not a case of the experiment{}", p.dir.string(), key, skipped_hint));
      }
      const int owner = static_cast<int>(at->second % static_cast<std::size_t>(n));
      if (owner != p.shard) {
        throw InputError(fmt::format("{}: case {} belongs to shard {}, but this directory is shard {}", p.dir.string(),
                                     key, shard_name(owner, n), shard_name(p.shard, n)));
      }
      records.push_back(r);
    }
  }

  MergeSummary summary;
  summary.shard_count = n;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    if (!owner_of.contains(cases[i])) summary.missing.push_back({cases[i], static_cast<int>(i % static_cast<std::size_t>(n))});
  }
  if (!summary.missing.empty() && !options.allow_missing) {
    throw InputError(fmt::format("merge refused: {}\nfinish them (`urabench run --shard i/N --resume --out DIR`) or "
                                 "merge anyway with --allow-missing",
                                 describe_missing(summary.missing, cases.size(), by_shard, n)));
  }
  if (!summary.missing.empty()) {
    fmt::print(stderr, "merge: PARTIAL: {}\n", describe_missing(summary.missing, cases.size(), by_shard, n));
  }

  // --out: locked against other writers; a previous merge there is replaced, a run is not.
  const RunDirectory out(options.out);
  const RunDirectoryLock lock(options.out);
  if (const auto previous = out.read_manifest(); previous && !previous->contains("merge")) {
    throw InputError(fmt::format("{}: holds a run of `urabench run`, not a merge; merge into another --out",
                                 options.out.string()));
  } else if (!previous && out.holds_run()) {
    throw InputError(fmt::format("{}: holds records but no manifest; merge into another --out", options.out.string()));
  }
  out.clear();
  records = write_sorted_records(options.out, std::move(records));
  summary.records = records.size();
  std::set<std::string> keys;
  for (const Record& r : records) {
    keys.insert(r.key());
    summary.errors += r.error.empty() ? 0 : 1;
  }
  if (const auto paths = merged_paths(parts, keys)) {
    core::write_file_atomic(out.paths(), *paths);
  }  // else: not every part saved paths, and out.clear() removed any earlier paths.jsonl

  const Part& ref = parts.front();
  const Experiment e = parse_experiment(ref.manifest.at("experiment"), RunDirectory(ref.dir).manifest());
  json manifest = ref.manifest;  // experiment, versions, git, source of the run
  json listed = json::array();
  double seconds = 0.0;
  for (const auto& [shard, p] : by_shard) {
    const double s = p->manifest.value("seconds", 0.0);
    seconds += s;
    listed.push_back({{"dir", fs::absolute(p->dir).lexically_normal().string()},
                      {"shard", {shard, n}},
                      {"status", p->manifest.value("status", std::string("unknown"))},
                      {"records", p->records.size()},
                      {"seconds", s},
                      {"started", p->manifest.value("started", std::string())},
                      {"machine", p->manifest.value("machine", json::object())}});
  }
  json missing = json::array();
  for (const MissingCase& m : summary.missing) missing.push_back({{"key", m.key}, {"shard", m.shard}});
  manifest["shard"] = {0, 1};  // the merged directory is the whole run
  manifest["status"] = summary.missing.empty() ? "complete" : fmt::format("partial ({} case(s) missing)", summary.missing.size());
  manifest["cases"] = {{"in_shard", cases.size()}, {"records", summary.records}, {"errors", summary.errors},
                       {"missing", summary.missing.size()}};
  manifest["skipped"] = skipped;
  manifest["seconds"] = seconds;  // the sum of the parts' wall times, not the elapsed time
  manifest["merge"] = {{"shard_count", n}, {"config_hash", ref.config_hash}, {"parts", listed}, {"missing", missing}};
  out.write_manifest(manifest);

  summary.tables_markdown =
      analysis::write_tables(options.out, records, analysis::parse_failure_penalty(e.failure_penalty), e.seed,
                             summary.missing.size(), parameters_footer(manifest.value("planners", json())));
  return summary;
}

}  // namespace urabench::harness
