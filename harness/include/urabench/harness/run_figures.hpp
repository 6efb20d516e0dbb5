#pragma once
// `urabench figures DIR`: for a finished run, the paper's Figure 2 (segmentation side by side) and
// Figure 3 (planned paths side by side) for a few images per dataset, plots (URA*'s anytime passes,
// per-planner distributions, benchmark scaling, the models' learning curve) and DIR/report.{md,html}.
// The run is read through RunDirectory, its cases replayed through CaseReplay (maps redrawn exactly
// as the run loaded them), and the figures drawn by analysis/figures/run_figures.hpp; this file
// chooses what to draw and writes it.
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace urabench::harness {

struct FiguresOptions {
  std::filesystem::path dir;
  std::optional<std::filesystem::path> data_root;
  int images_per_dataset = 3;
  std::vector<std::string> images;  // "dataset/split/stem"; overrides the automatic choice
  int problems_per_image = 2;
  std::map<std::string, std::filesystem::path> predictions;  // model name -> folder of <stem>.npy/.png
  std::optional<std::filesystem::path> bench;
  int anytime_problems = 3;
  int panel_px = 300;
};

struct FiguresSummary {
  std::size_t figures = 0;
  std::vector<std::string> notes;  // what was skipped, and why
};

// Writes the figures and the report into o.dir; throws core::InputError on bad options or a run
// directory it cannot read.
FiguresSummary write_figures(const FiguresOptions& o);

}  // namespace urabench::harness
