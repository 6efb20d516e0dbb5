// Learning-curve figure; see learning_curve.hpp.
#include "urabench/analysis/figures/learning_curve.hpp"

#include <fmt/format.h>

#include <map>

#include "urabench/core/csv_file.hpp"

namespace urabench::analysis::figures {
namespace {

constexpr const char* kHeader = "member,epoch,loss,val_dice_loss,val_iou,seconds,learning_rate";

std::string member_name(const std::string& member) {
  if (member == "unet") return "U-Net";
  if (member == "deeplabv3plus") return "DeepLabV3+";
  return member;
}

}  // namespace

std::vector<LearningCurvePoint> read_learning_curve_csv(const std::filesystem::path& file) {
  const auto csv = core::CsvFile::read(file, kHeader, "learning curve");
  std::vector<LearningCurvePoint> out;
  for (std::size_t r = 0; r < csv.rows(); ++r) {
    out.push_back({csv.text(r, 0), csv.integer(r, 1), csv.number(r, 2), csv.number(r, 4)});
  }
  return out;
}

std::vector<LinePlot> learning_curve_plots(const std::vector<LearningCurvePoint>& points) {
  std::vector<std::string> members;
  std::map<std::string, std::vector<const LearningCurvePoint*>> by_member;
  for (const LearningCurvePoint& p : points) {
    if (!by_member.contains(p.member)) members.push_back(p.member);
    by_member[p.member].push_back(&p);
  }
  std::vector<LinePlot> plots;
  for (const bool loss : {true, false}) {
    LinePlot plot{loss ? "training loss per epoch" : "validation IoU per epoch", {}, {}, {}, {}};
    std::vector<double> xs, ys;
    for (const std::string& m : members) {
      Series s{member_name(m), {}, {}, series_colour(plot.series.size()), true, false};
      for (const LearningCurvePoint* p : by_member[m]) {
        s.x.push_back(p->epoch);
        s.y.push_back(loss ? p->loss : 100.0 * p->val_iou);
      }
      xs.insert(xs.end(), s.x.begin(), s.x.end());
      ys.insert(ys.end(), s.y.begin(), s.y.end());
      plot.series.push_back(std::move(s));
    }
    if (!loss) plot.notes.push_back("IoU of the traversable class on the held-out training tiles, not the test split");
    plot.x = fit_axis("epoch", xs);
    plot.y = fit_axis(loss ? "loss (weighted cross-entropy + Dice)" : "validation IoU (%)", ys);
    plots.push_back(std::move(plot));
  }
  return plots;
}

}  // namespace urabench::analysis::figures
