// Table I writer; see segmentation_table.hpp. Paper values: PAPER-FACTS.md section 1.
#include "urabench/segmentation/segmentation_table.hpp"

#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <map>

#include "urabench/core/error.hpp"

namespace urabench::segmentation {
namespace {

struct PaperKey {
  const char* dataset;
  const char* model;
  PaperRow row;
};

constexpr PaperKey kPaper[] = {
    {"mrd", "unet", {0.1820, 0.068, 65.15, 0.47}},       {"mrd", "deeplabv3plus", {0.0637, 0.066, 62.58, 0.37}},
    {"mrd", "ensemble", {0.1558, 0.065, 65.21, 0.50}},   {"deepglobe", "unet", {0.2607, 0.080, 74.09, 0.60}},
    {"deepglobe", "deeplabv3plus", {0.1773, 0.103, 65.30, 0.36}}, {"deepglobe", "ensemble", {0.2647, 0.079, 74.51, 0.62}},
    {"cavs", "unet", {0.2069, 0.102, 62.68, 0.51}},      {"cavs", "deeplabv3plus", {0.1473, 0.102, 56.78, 0.33}},
    {"cavs", "ensemble", {0.2049, 0.093, 61.93, 0.55}},
};

std::string display_name(const std::string& model) {
  if (model == "unet") return "U-Net";
  if (model == "deeplabv3plus") return "DeepLabV3+";
  if (model == "ensemble") return "Ensemble";
  return model;
}

std::string num(double v, int digits) { return std::isnan(v) ? "n/a" : fmt::format("{:.{}f}", v, digits); }

struct Cells {
  std::vector<std::string> ours, paper;
};

Cells cells(const std::string& dataset, const ModelScores& r) {
  const ScoreSummary& s = r.summary;
  Cells c;
  c.ours = {num(s.dice_loss_mean, 4), num(s.dice_loss_sd, 3), num(100 * s.iou_traversable, 2),
            num(100 * s.mean_iou, 2), num(s.recall, 2), std::to_string(s.images)};
  if (const PaperRow* p = paper_segmentation_row(dataset, r.model)) {
    c.paper = {num(p->dice_loss, 4), num(p->dice_sd, 3), num(p->iou_percent, 2), num(p->recall, 2)};
  } else {
    c.paper = {"-", "-", "-", "-"};
  }
  return c;
}

std::ofstream open(const std::filesystem::path& file) {
  std::ofstream out(file);
  if (!out) throw core::InputError(fmt::format("{}: cannot write", file.string()));
  return out;
}

}  // namespace

const PaperRow* paper_segmentation_row(const std::string& dataset, const std::string& model) {
  for (const PaperKey& k : kPaper) {
    if (dataset == k.dataset && model == k.model) return &k.row;
  }
  return nullptr;
}

void write_segmentation_table(const std::filesystem::path& dir, const std::string& dataset,
                              const std::vector<ModelScores>& rows, const std::vector<std::string>& notes) {
  std::filesystem::create_directories(dir);
  const std::vector<std::string> head = {"Dice loss",   "Dice loss SD",   "IoU % (trav.)", "mIoU % (2 classes)",
                                         "recall (trav.)", "images", "paper Dice loss", "paper Dice SD",
                                         "paper IoU %", "paper recall"};
  {
    auto md = open(dir / "table_segmentation.md");
    md << fmt::format("Table I ({}): segmentation of the traversable class\n\n| model |", dataset);
    for (const auto& h : head) md << " " << h << " |";
    md << "\n|---|";
    for (std::size_t i = 0; i < head.size(); ++i) md << "---|";
    md << "\n";
    for (const auto& r : rows) {
      const Cells c = cells(dataset, r);
      md << "| " << display_name(r.model) << " |";
      for (const auto& v : c.ours) md << " " << v << " |";
      for (const auto& v : c.paper) md << " " << v << " |";
      md << "\n";
    }
    md << "\n";
    for (const auto& n : notes) md << "- " << n << "\n";
  }
  {
    auto tex = open(dir / "table_segmentation.tex");
    tex << "% Table I (" << dataset << "), written by urabench segment eval\n"
        << "\\begin{tabular}{lrrrrrr|rrrr}\n\\toprule\n"
        << "Model & Dice loss & SD & IoU\\,\\% & mIoU\\,\\% & Recall & $n$ & \\multicolumn{4}{c}{paper: Dice, SD, "
           "IoU\\,\\%, recall} \\\\\n\\midrule\n";
    for (const auto& r : rows) {
      const Cells c = cells(dataset, r);
      tex << display_name(r.model);
      for (const auto& v : c.ours) tex << " & " << v;
      for (const auto& v : c.paper) tex << " & " << v;
      tex << " \\\\\n";
    }
    tex << "\\bottomrule\n\\end{tabular}\n";
    for (const auto& n : notes) tex << "% " << n << "\n";
  }
  {
    auto csv = open(dir / "table_segmentation.csv");
    csv << "dataset,model,dice_loss,dice_loss_sd,iou_traversable_percent,mean_iou_percent,recall_traversable,images,"
           "paper_dice_loss,paper_dice_sd,paper_iou_percent,paper_recall\n";
    for (const auto& r : rows) {
      const Cells c = cells(dataset, r);
      csv << dataset << "," << r.model;
      for (const auto& v : c.ours) csv << "," << v;
      for (const auto& v : c.paper) csv << "," << (v == "-" ? "" : v);
      csv << "\n";
    }
  }
}

}  // namespace urabench::segmentation
