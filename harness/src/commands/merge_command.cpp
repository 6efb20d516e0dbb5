// `urabench merge SHARD_DIR... --out DIR`: the shards of one run (`urabench run --shard i/N`, e.g. a
// Slurm array) put together into one run directory, checked (harness/merge.hpp).
#include <fmt/format.h>

#include <iostream>
#include <memory>

#include "urabench/harness/commands.hpp"
#include "urabench/harness/merge.hpp"

namespace urabench::harness {

void add_merge_command(CLI::App& app, int& exit_code) {
  struct Cli {
    std::vector<std::string> parts;
    std::string out, data;
    bool allow_missing = false;
  };
  auto o = std::make_shared<Cli>();
  CLI::App* cmd = app.add_subcommand("merge", "Merge the shard directories of one run (records, manifest, tables)");
  cmd->add_option("parts", o->parts, "shard output directories (`urabench run --shard i/N --out DIR`), any order")
      ->required();
  cmd->add_option("--out", o->out, "merged run directory (not one of the shards)")->required();
  cmd->add_option("--data", o->data, "data root used to enumerate the cases (default: as `urabench run`)");
  cmd->add_flag("--allow-missing", o->allow_missing, "write a partial merge (the tables say how many cases are missing)");
  cmd->callback([o, &exit_code] {
    MergeOptions options;
    for (const std::string& p : o->parts) options.parts.emplace_back(p);
    options.out = o->out;
    options.allow_missing = o->allow_missing;
    if (!o->data.empty()) options.data_root = o->data;
    const MergeSummary s = merge_runs(options);
    std::cout << s.tables_markdown;
    fmt::print(stderr, "merge: {} record(s) from {} director{} of {} shard(s), {} error record(s), {} missing -> {}\n",
               s.records, options.parts.size(), options.parts.size() == 1 ? "y" : "ies", s.shard_count, s.errors,
               s.missing.size(), o->out);
    exit_code = 0;
  });
}

}  // namespace urabench::harness
