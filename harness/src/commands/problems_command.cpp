// `urabench problems generate|import|keypoints`: the fixed start/goal problem files under
// datasets/problems/ (docs/datasets.md gives the commands that produced the committed ones).
#include <fmt/format.h>

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <memory>

#include "urabench/core/error.hpp"
#include "urabench/datasets/authors_points.hpp"
#include "urabench/datasets/keypoints.hpp"
#include "urabench/datasets/problem_generator.hpp"
#include "urabench/datasets/scene.hpp"
#include "urabench/harness/cli_parse.hpp"
#include "urabench/harness/commands.hpp"

namespace urabench::harness {
namespace {

namespace ds = urabench::datasets;

struct ProblemsOptions {
  std::string dataset, split = "test", out, data_root, points;
  int per_image = 4;
  int grid = 600;
  std::uint64_t seed = 1;
  double max_snap = 10.0;
};

std::vector<ds::ImageRecord> records_of(const ProblemsOptions& o) {
  std::filesystem::path root = ".";
  if (o.dataset != "synthetic") {
    const auto found = ds::data_root(o.data_root.empty() ? std::nullopt : std::optional<std::filesystem::path>(o.data_root));
    if (!found) {
      throw core::InputError("no data root: pass --data-root, set URABENCH_DATA, or place the datasets in ../shared/datasets");
    }
    root = *found;
  }
  return ds::list_split(o.dataset, o.split, root);
}

void emit(const ProblemsOptions& o, const std::vector<ds::Problem>& problems) {
  if (o.out.empty()) {
    std::cout << ds::problems_csv_text(problems);
  } else {
    ds::write_problems_csv(o.out, problems);
    fmt::print(stderr, "wrote {} problems to {}\n", problems.size(), o.out);
  }
}

// Runs `make(record, truth)` over the labelled images of the split, skipping the others with a message.
template <class Make>
void over_images(const ProblemsOptions& o, Make&& make) {
  std::vector<ds::Problem> all;
  for (const ds::ImageRecord& r : records_of(o)) {
    if (!r.label && r.dataset != "synthetic") {
      fmt::print(stderr, "skipping {}: no ground-truth label\n", r.stem);
      continue;
    }
    const auto [w, h] = ds::planning_grid_size(r, o.grid);
    std::vector<ds::Problem> problems = make(r, ds::load_ground_truth(r, w, h));
    if (problems.empty()) {
      fmt::print(stderr, "skipping {}: no start/goal pair on one traversable component meets the rules\n", r.stem);
    } else if (static_cast<int>(problems.size()) < o.per_image) {
      fmt::print(stderr, "{}: only {} of {} problems\n", r.stem, problems.size(), o.per_image);
    }
    all.insert(all.end(), problems.begin(), problems.end());
  }
  emit(o, all);
}

void add_common(CLI::App* cmd, ProblemsOptions& o) {
  cmd->add_option("--dataset", o.dataset, "dataset name (mrd, deepglobe, aerial-offroad, rural-roads, synthetic, or a folder)")
      ->required();
  cmd->add_option("--split", o.split, "split")->default_val(o.split);
  cmd->add_option("--grid", o.grid, "planning grid width in cells (height keeps the aspect ratio)")->default_val(o.grid);
  cmd->add_option("--out", o.out, "CSV file to write (default: stdout)");
  cmd->add_option("--data-root", o.data_root, "datasets folder (default: $URABENCH_DATA, then ../shared/datasets)");
}

}  // namespace

void add_problems_command(CLI::App& app, int& exit_code) {
  CLI::App* problems = app.add_subcommand("problems", "Make fixed start/goal problem files");
  problems->require_subcommand(1);

  auto g = std::make_shared<ProblemsOptions>();
  CLI::App* generate = problems->add_subcommand(
      "generate", "Random problems: traversable ends on one 8-connected component, >= 1/3 of the grid side apart");
  add_common(generate, *g);
  generate->add_option("--per-image", g->per_image, "problems per image")->default_val(g->per_image);
  generate->add_option("--seed", g->seed, "seed")->default_val(g->seed)
      ->check(CLI::Validator(check_seed_text, "SEED"));
  generate->callback([g, &exit_code] {
    over_images(*g, [&](const ds::ImageRecord& r, const core::BinaryGrid& truth) {
      return ds::generate_problems(r, truth, {.per_image = g->per_image, .seed = g->seed});
    });
    exit_code = 0;
  });

  auto k = std::make_shared<ProblemsOptions>();
  k->per_image = 8;
  CLI::App* keypoints = problems->add_subcommand(
      "keypoints", "Pairs of the aerial-offroad set's reachable keypoints (keypoints-reachable/ discs)");
  add_common(keypoints, *k);
  keypoints->add_option("--per-image", k->per_image, "pairs per image")->default_val(k->per_image);
  keypoints->add_option("--seed", k->seed, "seed of the pair shuffle")->default_val(k->seed)
      ->check(CLI::Validator(check_seed_text, "SEED"));
  keypoints->callback([k, &exit_code] {
    over_images(*k, [&](const ds::ImageRecord& r, const core::BinaryGrid& truth) {
      return ds::keypoint_problems(r, ds::detect_keypoint_discs(ds::keypoints_path(r)), truth, k->per_image, k->seed);
    });
    exit_code = 0;
  });

  auto i = std::make_shared<ProblemsOptions>();
  CLI::App* import = problems->add_subcommand(
      "import", "The URA* authors' points (sample_pred_N = N-th MRD test image), snapped to the nearest road cell");
  import->add_option("--points", i->points, "the authors' point file, e.g. updated_mass_points.csv")->required();
  import->add_option("--dataset", i->dataset, "must be mrd")->required();
  import->add_option("--split", i->split, "must be test")->default_val(i->split);
  import->add_option("--out", i->out, "CSV file to write (default: stdout)");
  import->add_option("--data-root", i->data_root, "datasets folder (default: $URABENCH_DATA, then ../shared/datasets)");
  import->add_option("--max-snap", i->max_snap, "refuse points farther than this from a traversable cell")
      ->default_val(i->max_snap);
  import->callback([i, &exit_code] {
    if (i->dataset != "mrd" || i->split != "test") {
      throw core::InputError(fmt::format(
          "problems import: only --dataset mrd --split test can be mapped (sample_pred_N = N-th MRD test image); the "
          "authors' DeepGlobe and CAVS point files index images that are not available (got {}/{})",
          i->dataset, i->split));
    }
    const auto points = ds::read_authors_points(i->points);
    const ds::AuthorsImport imported = ds::import_authors_points(points, records_of(*i), i->max_snap);
    fmt::print(stderr, "imported {} problems; snap distance max {:.2f}, median {:.2f} cells\n", imported.problems.size(),
               imported.max_snap(), imported.median_snap());
    emit(*i, imported.problems);
    exit_code = 0;
  });
}

}  // namespace urabench::harness
