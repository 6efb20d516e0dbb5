#include "urabench/harness/runner.hpp"

#include <fmt/format.h>
#include <oneapi/tbb/enumerable_thread_specific.h>
#include <oneapi/tbb/global_control.h>
#include <oneapi/tbb/info.h>
#include <oneapi/tbb/parallel_for_each.h>

#include <unistd.h>

#include <chrono>
#include <charconv>
#include <fstream>
#include <limits>
#include <map>
#include <numeric>

#include "urabench/analysis/metrics.hpp"
#include "urabench/analysis/tables.hpp"
#include "urabench/core/error.hpp"
#include "urabench/core/fnv1a.hpp"
#include "urabench/datasets/dataset.hpp"
#include "urabench/datasets/probability_source.hpp"
#include "urabench/datasets/problems.hpp"
#include "urabench/harness/case_runners.hpp"
#include "urabench/harness/experiment_identity.hpp"
#include "urabench/harness/manifest.hpp"
#include "urabench/harness/movingai_cases.hpp"
#include "urabench/harness/progress.hpp"
#include "urabench/harness/record_writer.hpp"
#include "urabench/harness/run_directory.hpp"

namespace urabench::harness {
namespace {

namespace fs = std::filesystem;
using core::InputError;
using nlohmann::json;

// The settings of a dataset that select its cases (not its resolved paths: the files' contents
// are hashed instead).
json dataset_settings(const DatasetSpec& d) {
  json j = {{"type", d.type},
            {"name", d.name},
            {"split", d.split},
            {"max_images", d.max_images},
            {"max_problems_per_image", d.max_problems_per_image}};
  if (d.type == "movingai") {
    j["buckets"] = d.buckets;
    j["corner_cutting"] = d.corner_cutting;
  }
  return j;
}

// Refuses to write where another run is (see RunOptions::resume/overwrite); with resume, checks
// that the directory's experiment is this one and returns whether it saved paths.
bool prepare_directory(const RunDirectory& dir, const RunOptions& options, const json& identity_now) {
  if (!options.resume) {
    if (!dir.holds_run()) return false;
    if (!options.overwrite) {
      throw InputError(fmt::format("{}: already holds a run; finish it with --resume, replace it with --overwrite, "
                                   "or choose another --out",
                                   dir.dir().string()));
    }
    fmt::print(stderr, "run: --overwrite: removing the previous run in {}\n", dir.dir().string());
    dir.clear();
    return false;
  }
  const auto manifest = dir.read_manifest();
  if (!manifest) {
    if (!dir.holds_run()) return false;  // nothing to resume: a fresh start
    throw InputError(fmt::format("{}: holds records but no {}; cannot check what it would resume (start it afresh "
                                 "with --overwrite, or choose another --out)",
                                 dir.dir().string(), RunDirectory::kManifest));
  }
  const json stored = manifest->value("identity", json());
  if (!stored.is_object() || !stored.contains("components")) {
    throw InputError(fmt::format("{}: has no experiment identity (written by an older urabench); cannot check what "
                                 "--resume would resume (start it afresh with --overwrite, or choose another --out)",
                                 dir.manifest().string()));
  }
  std::vector<std::string> diffs =
      identity_differences(stored.at("components"), identity_now.at("components"), "the run directory", "now");
  const json shard = manifest->value("shard", json());
  const json shard_now = {options.shard_index, options.shard_count};
  if (shard != shard_now) {
    diffs.push_back(fmt::format("shard: {} in the run directory, {} now", shard.dump(), shard_now.dump()));
  }
  if (!diffs.empty()) {
    throw InputError(fmt::format("{}: --resume refused: this is not the experiment of the run directory:\n  {}\n"
                                 "resume with the run's own configuration, or start a new run in another --out",
                                 dir.dir().string(), fmt::join(diffs, "\n  ")));
  }
  return manifest->value("save_paths", false);
}

// All problems of one image, with the image's record; maps are loaded once per image.
struct ImageWork {
  datasets::ImageRecord image;
  std::vector<datasets::Problem> problems;
  std::vector<std::size_t> cases;  // indices into the case list
  std::optional<datasets::SceneMaps> maps;  // read while listing (MovingAI maps), else from the source
  const std::vector<std::size_t>* planners = nullptr;  // the blueprint of each experiment planner here
};

struct Case {
  std::size_t image;
  std::size_t problem;
  std::size_t planner;  // index into the planner list (static first, then replanners)
  std::string key;
};

}  // namespace

std::pair<int, int> parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  int i = -1, n = -1;
  // Each side must be all digits: "0/1x", "0/ 1" or "+0/1" are refused, not read as 0/1.
  const auto whole = [](const char* begin, const char* end, int& out) {
    const auto [p, ec] = std::from_chars(begin, end, out);
    if (ec != std::errc() || p != end || begin == end) out = -1;
  };
  if (slash != std::string::npos) {
    whole(text.data(), text.data() + slash, i);
    whole(text.data() + slash + 1, text.data() + text.size(), n);
  }
  if (n < 1 || i < 0 || i >= n) throw InputError(fmt::format("--shard '{}': expected i/N with 0 <= i < N", text));
  return {i, n};
}

std::uint64_t case_seed(std::uint64_t run_seed, const std::string& a, const std::string& b, const std::string& c,
                        const std::string& d) {
  return core::seed_from_fields(run_seed, {a, b, c, d});
}

std::uint64_t estimate_run_bytes(std::uint64_t cells, std::size_t planners, int threads) {
  const long double per_worker = static_cast<long double>(cells) * (kWorkspaceBytesPerCell * planners + kMapBytesPerCell);
  const long double total = per_worker * std::max(threads, 1);
  constexpr auto kMax = std::numeric_limits<std::uint64_t>::max();
  return total >= static_cast<long double>(kMax) ? kMax : static_cast<std::uint64_t>(total);
}

std::uint64_t available_memory_bytes() {
  // MemAvailable counts reclaimable page cache; _SC_AVPHYS_PAGES (free pages only) is the fallback.
  std::ifstream meminfo("/proc/meminfo");
  std::string key;
  std::uint64_t kib = 0;
  while (meminfo >> key >> kib) {
    if (key == "MemAvailable:") return kib * 1024;
    meminfo.ignore(std::numeric_limits<std::streamsize>::max(), '\n');
  }
  const long pages = ::sysconf(_SC_AVPHYS_PAGES), page = ::sysconf(_SC_PAGESIZE);
  return pages > 0 && page > 0 ? static_cast<std::uint64_t>(pages) * static_cast<std::uint64_t>(page) : 0;
}

void check_run_memory(int grid_width, int grid_height, std::size_t planners, int threads, std::uint64_t available) {
  const std::uint64_t cells = static_cast<std::uint64_t>(grid_width) * static_cast<std::uint64_t>(grid_height);
  const std::uint64_t need = estimate_run_bytes(cells, planners, threads);
  if (available == 0 || need <= available) return;  // 0: unknown, do not guess
  constexpr double kGiB = 1024.0 * 1024.0 * 1024.0;
  throw InputError(fmt::format(
      "a {}x{} grid with {} planner(s) on {} thread(s) needs about {:.1f} GiB ({} B/cell per planner workspace + {} "
      "B/cell of maps, per thread) but only {:.1f} GiB are available; use fewer --threads, fewer planners or a "
      "smaller grid",
      grid_width, grid_height, planners, threads, need / kGiB, kWorkspaceBytesPerCell, kMapBytesPerCell,
      available / kGiB));
}

RunSummary run_experiment(const Experiment& e, const RunOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  RunSummary summary;
  const int threads = options.threads > 0 ? options.threads : tbb::info::default_concurrency();
  tbb::global_control parallelism(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(threads));

  // Planners are built once up front so that bad names or parameters fail before any work.
  std::vector<PlannerBlueprint> blueprints = make_blueprints(e);
  const std::shared_ptr<const datasets::ProbabilitySource> source =
      options.source ? options.source : datasets::make_probability_source(e.source);
  const auto root = datasets::data_root(options.data_root ? options.data_root : e.data_root);

  // Enumerate cases in a fixed order: datasets as configured, images by stem, problems by id, planners.
  // A dataset with its own movement rule (MovingAI) runs each planner as a variant that follows it.
  std::vector<std::size_t> as_configured(blueprints.size());
  std::iota(as_configured.begin(), as_configured.end(), std::size_t{0});
  std::map<bool, std::vector<std::size_t>> rule_variants;  // corner_cutting -> blueprint per planner
  const std::size_t configured = blueprints.size();
  std::vector<ImageWork> images;
  std::vector<Case> cases;
  std::vector<DatasetFiles> dataset_files;  // for the experiment's identity
  const auto add_cases = [&](std::size_t img) {
    const ImageWork& w = images[img];
    for (std::size_t p = 0; p < w.problems.size(); ++p) {
      for (std::size_t k = 0; k < configured; ++k) {
        const auto& pr = w.problems[p];
        cases.push_back({img, p, (*w.planners)[k],
                         analysis::Record::make_key(pr.dataset, pr.split, pr.image, pr.id, blueprints[k].label)});
      }
    }
  };
  for (const DatasetSpec& d : e.datasets) {
    DatasetFiles& files = dataset_files.emplace_back(DatasetFiles{d.name + "/" + d.split, dataset_settings(d), "not present"});
    if (d.type == "movingai") {
      std::error_code ec;
      if (!fs::exists(d.path, ec)) {
        const std::string why = fmt::format("dataset '{}': {} not found", d.name, d.path.string());
        if (d.required) throw InputError(why);
        fmt::print(stderr, "skipping: {}\n", why);
        summary.skipped.push_back(why);
        continue;
      }
      auto [variant, fresh] = rule_variants.try_emplace(d.corner_cutting);
      if (fresh) {
        for (std::size_t k = 0; k < configured; ++k) {
          blueprints.push_back(follow_movement_rule(blueprints[k], d.corner_cutting, d.name));
          variant->second.push_back(blueprints.size() - 1);
        }
      }
      std::string hashes;
      for (MovingAiMap& m : list_movingai(d)) {
        if (!options.list_only) hashes += file_hash(m.map_file) + file_hash(m.scenario_file);
        images.push_back({std::move(m.image), std::move(m.problems), {}, std::move(m.maps), &variant->second});
        add_cases(images.size() - 1);
      }
      files.files_hash = hash_hex(hashes);
      continue;
    }
    const bool synthetic = d.name == "synthetic";
    if (!synthetic && (!root || !datasets::dataset_present(d.name, *root))) {
      const std::string why = fmt::format("dataset '{}' not found under {}", d.name,
                                          root ? root->string() : "any data root (set --data or URABENCH_DATA)");
      if (d.required) throw InputError(why);
      fmt::print(stderr, "skipping: {}\n", why);
      summary.skipped.push_back(why);
      continue;
    }
    const auto listing = datasets::list_split(d.name, d.split, root.value_or(fs::path{}));
    std::map<std::string, const datasets::ImageRecord*> by_stem;
    for (const auto& r : listing) by_stem[r.stem] = &r;
    std::map<std::string, std::vector<datasets::Problem>> problems_by_image;
    for (const auto& p : datasets::read_problems_csv(d.problems)) {
      if (p.dataset == d.name && p.split == d.split) problems_by_image[p.image].push_back(p);
    }
    files.files_hash = file_hash(d.problems);  // after the reader, whose messages say what is wrong with it
    if (problems_by_image.empty()) {
      throw InputError(fmt::format("{}: no problems for dataset '{}' split '{}'", d.problems.string(), d.name, d.split));
    }
    int taken = 0;
    for (auto& [stem, problems] : problems_by_image) {
      if (d.max_images > 0 && taken >= d.max_images) break;
      const auto it = by_stem.find(stem);
      datasets::ImageRecord record = it != by_stem.end() ? *it->second
                                                         : datasets::ImageRecord{d.name, d.split, stem, {}, {}};
      std::sort(problems.begin(), problems.end(), [](const auto& a, const auto& b) { return a.id < b.id; });
      if (d.max_problems_per_image > 0 && problems.size() > static_cast<std::size_t>(d.max_problems_per_image)) {
        problems.resize(static_cast<std::size_t>(d.max_problems_per_image));
      }
      images.push_back({std::move(record), std::move(problems), {}, std::nullopt, &as_configured});
      ++taken;
      add_cases(images.size() - 1);
    }
  }

  if (options.list_only) {
    for (const Case& c : cases) summary.case_keys.push_back(c.key);
    return summary;
  }

  // Fail before writing anything when the largest grid cannot fit (instead of being killed later).
  const auto largest = std::max_element(images.begin(), images.end(), [](const ImageWork& a, const ImageWork& b) {
    const auto cells = [](const ImageWork& w) {
      std::uint64_t m = 0;
      for (const auto& p : w.problems) m = std::max(m, static_cast<std::uint64_t>(p.grid_width) * p.grid_height);
      return m;
    };
    return cells(a) < cells(b);
  });
  if (largest != images.end()) {
    const auto big = std::max_element(largest->problems.begin(), largest->problems.end(), [](const auto& a, const auto& b) {
      return static_cast<std::uint64_t>(a.grid_width) * a.grid_height < static_cast<std::uint64_t>(b.grid_width) * b.grid_height;
    });
    check_run_memory(big->grid_width, big->grid_height, blueprints.size(), threads, available_memory_bytes());
  }

  // From here on this process is the directory's only writer (run_directory.hpp).
  const json source_json = {{"name", source->name()}, {"parameters", source->parameters()}};
  const json identity_now = identity(identity_components(e, source_json, configured, blueprints, dataset_files));
  const RunDirectory dir(options.out);
  const RunDirectoryLock lock(options.out);
  dir.remove_stale_temporaries();
  bool save_paths = options.save_paths;
  if (prepare_directory(dir, options, identity_now) && !save_paths) {
    fmt::print(stderr, "resume: the run saved its paths, so this one does too ({})\n", dir.paths().string());
    save_paths = true;
  }
  // The manifest goes first: a directory with records always has the manifest that --resume checks.
  nlohmann::json manifest = build_manifest_base(e.as_json, threads);
  manifest["shard"] = {options.shard_index, options.shard_count};
  manifest["status"] = "running";
  manifest["source"] = source_json;
  manifest["save_paths"] = save_paths;
  manifest["planners"] = planner_entries(blueprints);
  manifest["identity"] = identity_now;
  dir.write_manifest(manifest);
  RecordWriter writer(dir, options.resume, save_paths);

  for (std::size_t i = 0; i < cases.size(); ++i) {
    if (static_cast<int>(i % static_cast<std::size_t>(options.shard_count)) != options.shard_index) continue;
    ++summary.cases;
    if (writer.done().contains(cases[i].key)) {
      ++summary.resumed;
      continue;
    }
    images[cases[i].image].cases.push_back(i);
  }
  std::vector<ImageWork*> work;
  for (auto& w : images) {
    if (!w.cases.empty()) work.push_back(&w);
  }

  Progress progress(summary.cases - summary.resumed, options.progress);
  tbb::enumerable_thread_specific<PlannerSet> planner_sets([&] { return PlannerSet(blueprints); });
  std::atomic<std::size_t> ran{0}, not_run{0};
  const auto run_start = std::chrono::steady_clock::now();
  // With a time budget, cases that have not started when it is spent are left for --resume.
  const bool budgeted = options.time_budget_seconds > 0;
  const auto deadline = t0 + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                 std::chrono::duration<double>(budgeted ? std::min(options.time_budget_seconds, 1e9) : 0.0));
  const auto budget_spent = [&] { return budgeted && std::chrono::steady_clock::now() >= deadline; };
  tbb::parallel_for_each(work.begin(), work.end(), [&](ImageWork* w) {
    if (budget_spent() || writer.failed()) {
      not_run.fetch_add(w->cases.size(), std::memory_order_relaxed);
      return;
    }
    const datasets::Problem& first = w->problems.front();
    std::optional<datasets::SceneMaps> maps = std::move(w->maps);
    std::string load_error;
    try {
      if (!maps) {
        maps = source->load(w->image, first.grid_width, first.grid_height,
                            image_seed(e.seed, w->image.dataset, w->image.split, w->image.stem));
      }
    } catch (const std::exception& ex) {
      load_error = ex.what();
    }
    tbb::parallel_for_each(w->cases.begin(), w->cases.end(), [&](std::size_t ci) {
      if (budget_spent() || writer.failed()) {  // a failed write stops scheduling: nothing more could be kept
        not_run.fetch_add(1, std::memory_order_relaxed);
        return;
      }
      const Case& c = cases[ci];
      const datasets::Problem& p = w->problems[c.problem];
      const PlannerBlueprint& bp = blueprints[c.planner];
      CaseContext ctx{e, p, maps ? &*maps : nullptr, load_error, bp,
                      planning_seed(e.seed, p.dataset, p.image, p.id, bp.label)};
      CaseOutcome out = run_case(planner_sets.local(), c.planner, ctx);
      if (!writer.append(out.record, save_paths ? &out.path : nullptr)) {
        not_run.fetch_add(1, std::memory_order_relaxed);
        return;
      }
      progress.tick();
      ran.fetch_add(1, std::memory_order_relaxed);
    });
  });
  progress.finish();
  summary.ran = ran.load();
  summary.not_run = not_run.load();
  if (summary.not_run > 0 && summary.ran > 0) {
    // At the rate this run achieved (its threads, map loading and all).
    const double spent = std::chrono::duration<double>(std::chrono::steady_clock::now() - run_start).count();
    summary.not_run_seconds = spent * static_cast<double>(summary.not_run) / static_cast<double>(summary.ran);
  }

  std::vector<analysis::Record> records;
  std::string write_error;
  if (writer.failed()) {
    write_error = writer.error();
  } else {
    try {
      records = writer.finalize();
    } catch (const InputError& ex) {
      write_error = ex.what();
    }
  }
  if (!write_error.empty()) {
    // Stopped: every record on disk is whole, and --resume finishes the rest once space is back.
    summary.write_error = write_error;
    summary.recorded = writer.recorded();
    summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    manifest["status"] = "incomplete (a write failed; finish with --resume)";
    manifest["write_error"] = write_error;
    try {
      dir.write_manifest(manifest);
    } catch (const InputError&) {
      // the manifest still says "running", which --resume accepts as well
    }
    return summary;
  }
  summary.recorded = records.size();
  for (const auto& r : records) {
    summary.errors += r.error.empty() ? 0 : 1;
    if (!r.optimality_failure.empty()) summary.optimality_failures.push_back(r.key() + ": " + r.optimality_failure);
  }
  summary.tables_markdown = analysis::write_tables(options.out, records, analysis::parse_failure_penalty(e.failure_penalty),
                                                   e.seed, 0, parameters_footer(manifest["planners"]));
  summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  manifest["status"] = summary.not_run > 0 ? "incomplete (time budget spent)" : "complete";
  manifest["cases"] = {{"in_shard", summary.cases}, {"ran", summary.ran},         {"resumed", summary.resumed},
                       {"records", records.size()}, {"errors", summary.errors}, {"not_run", summary.not_run},
                       {"optimality_failures", summary.optimality_failures.size()}};
  manifest["skipped"] = summary.skipped;
  manifest["seconds"] = summary.seconds;
  dir.write_manifest(manifest);
  return summary;
}

}  // namespace urabench::harness
