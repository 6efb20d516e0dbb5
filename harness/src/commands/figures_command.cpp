// `urabench figures DIR` (and `urabench run --figures`): the command line of run_figures.hpp.
#include <fmt/format.h>

#include <memory>

#include "urabench/core/error.hpp"
#include "urabench/harness/commands.hpp"
#include "urabench/harness/run_figures.hpp"

namespace urabench::harness {
namespace {

void print_summary(const FiguresSummary& s, const std::filesystem::path& dir) {
  for (const std::string& n : s.notes) fmt::print(stderr, "figures: {}\n", n);
  fmt::print(stderr, "figures: {} figure(s) under {}; report {} and {}\n", s.figures, (dir / "figures").string(),
             (dir / "report.md").string(), (dir / "report.html").string());
}

}  // namespace

void write_run_figures(const std::string& dir, const std::string& data_root) {
  FiguresOptions o;
  o.dir = dir;
  if (!data_root.empty()) o.data_root = data_root;
  print_summary(write_figures(o), o.dir);
}

void add_figures_command(CLI::App& app, int& exit_code) {
  struct Cli {
    std::string dir, data, bench;
    std::vector<std::string> images, preds;
    FiguresOptions options;
  };
  auto o = std::make_shared<Cli>();
  CLI::App* cmd = app.add_subcommand("figures", "Figures (paper Figures 2 and 3), plots and report.md/html of a run directory");
  cmd->add_option("dir", o->dir, "run directory (records.jsonl, manifest.json; paths.jsonl from --save-paths)")->required();
  cmd->add_option("--data", o->data, "data root (default: the run's, else $URABENCH_DATA, else ../shared/datasets)");
  cmd->add_option("--images-per-dataset", o->options.images_per_dataset, "images per dataset, spread over the sorted stems")
      ->default_val(3);
  cmd->add_option("--image", o->images, "draw this image instead (dataset/split/stem; repeatable)");
  cmd->add_option("--problems", o->options.problems_per_image, "path figures per image (its first problems)")->default_val(2);
  cmd->add_option("--pred", o->preds, "MODEL=DIR of <stem>.npy/.png probability maps for Figure 2 (repeatable)");
  cmd->add_option("--bench", o->bench, "Google Benchmark JSON (urabench_bench --benchmark_format=json) for scaling curves");
  cmd->add_option("--anytime", o->options.anytime_problems, "problems per dataset re-planned for the URA* anytime plot")
      ->default_val(3);
  cmd->add_option("--panel", o->options.panel_px, "panel width in pixels")->default_val(300);
  (void)exit_code;  // errors are thrown as core::InputError; main() turns them into exit status 2
  cmd->callback([o] {
    FiguresOptions options = o->options;
    options.dir = o->dir;
    if (!o->data.empty()) options.data_root = o->data;
    if (!o->bench.empty()) options.bench = o->bench;
    options.images = o->images;
    for (const std::string& p : o->preds) {
      const auto eq = p.find('=');
      if (eq == std::string::npos || eq == 0 || eq + 1 == p.size()) {
        throw core::InputError(fmt::format("--pred '{}': expected MODEL=DIR (e.g. unet=runs/seg/unet/pred)", p));
      }
      options.predictions[p.substr(0, eq)] = p.substr(eq + 1);
    }
    print_summary(write_figures(options), options.dir);
  });
}

}  // namespace urabench::harness
