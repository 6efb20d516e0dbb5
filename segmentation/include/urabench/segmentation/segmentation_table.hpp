#pragma once
// Table I of the URA* paper (segmentation scores per model) with the paper's values beside ours,
// written as Markdown, LaTeX (booktabs) and CSV.
#include <filesystem>
#include <string>
#include <vector>

#include "urabench/segmentation/metrics.hpp"

namespace urabench::segmentation {

struct ModelScores {
  std::string model;  // "unet", "deeplabv3plus", "ensemble" or another prediction folder name
  ScoreSummary summary;
};

// Paper rows for dataset "mrd", "deepglobe" or "cavs"; empty for others or unknown models.
struct PaperRow {
  double dice_loss, dice_sd, iou_percent, recall;
};
const PaperRow* paper_segmentation_row(const std::string& dataset, const std::string& model);

// Writes table_segmentation.{md,tex,csv} into dir; `notes` become the table's footnotes.
void write_segmentation_table(const std::filesystem::path& dir, const std::string& dataset,
                              const std::vector<ModelScores>& rows, const std::vector<std::string>& notes);

}  // namespace urabench::segmentation
