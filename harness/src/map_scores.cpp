// Map scores; see map_scores.hpp.
#include "urabench/harness/map_scores.hpp"

#include <fmt/format.h>
#include <oneapi/tbb/parallel_for.h>

#include <map>
#include <tuple>

#include "urabench/core/csv_file.hpp"
#include "urabench/core/error.hpp"
#include "urabench/datasets/dataset.hpp"
#include "urabench/datasets/probability_source.hpp"
#include "urabench/datasets/simulated_source.hpp"
#include "urabench/harness/run_directory.hpp"
#include "urabench/harness/runner.hpp"

namespace urabench::harness {
namespace {

namespace fs = std::filesystem;
using core::InputError;

constexpr const char* kHeader =
    "dataset,split,image,grid_width,grid_height,recall,iou_traversable,mean_iou,mean_probability_traversable,"
    "mean_probability_blocked";

using Problems = std::vector<std::pair<core::Cell, core::Cell>>;

MapScore score_one(const datasets::SceneMaps& maps, MapScore s, const Problems& problems) {
  if (maps.ground_truth.size() == 0) {
    throw InputError(fmt::format("{}/{}: the map has no ground truth to score it against", s.dataset, s.image));
  }
  const datasets::SegmentationScore q = datasets::score_prediction(maps.probability, maps.ground_truth);
  s.recall = q.recall;
  s.iou_traversable = q.iou_traversable;
  s.mean_iou = q.mean_iou;
  double on = 0, off = 0;
  std::size_t n_on = 0;
  for (std::size_t i = 0; i < maps.ground_truth.size(); ++i) {
    if (maps.ground_truth.at(i) != 0) {
      on += maps.probability.at(i);
      ++n_on;
    } else {
      off += maps.probability.at(i);
    }
  }
  const std::size_t n_off = maps.ground_truth.size() - n_on;
  s.mean_probability_traversable = n_on > 0 ? on / static_cast<double>(n_on) : 0.0;
  s.mean_probability_blocked = n_off > 0 ? off / static_cast<double>(n_off) : 0.0;
  s.structure = analysis::measure_map_structure(maps.probability, maps.ground_truth, problems);
  return s;
}

}  // namespace

std::vector<MapScore> score_maps(const nlohmann::json& source_config, std::uint64_t run_seed,
                                 const std::vector<analysis::Record>& records,
                                 const std::optional<fs::path>& data_root) {
  return score_maps(*datasets::make_probability_source(source_config), run_seed, records, data_root);
}

std::vector<MapScore> score_maps(const datasets::ProbabilitySource& source, std::uint64_t run_seed,
                                 const std::vector<analysis::Record>& records,
                                 const std::optional<fs::path>& data_root) {
  using Key = std::tuple<std::string, std::string, std::string>;
  std::map<Key, MapScore> images;
  std::map<Key, std::map<int, std::pair<core::Cell, core::Cell>>> problems;  // by problem number: one per problem
  for (const analysis::Record& r : records) {
    if (!r.error.empty()) continue;
    problems[{r.dataset, r.split, r.image}][r.problem] = {{r.start_x, r.start_y}, {r.goal_x, r.goal_y}};
    MapScore& s = images[{r.dataset, r.split, r.image}];
    s.dataset = r.dataset, s.split = r.split, s.image = r.image;
    s.grid_width = r.grid_width, s.grid_height = r.grid_height;
  }
  const auto root = datasets::data_root(data_root);
  // The runner's image records: the split's listing where there is one, else the bare stem
  // (synthetic scenes are made from it).
  std::map<std::pair<std::string, std::string>, std::vector<datasets::ImageRecord>> listings;
  for (const auto& [key, s] : images) {
    auto& listing = listings[{s.dataset, s.split}];
    if (listing.empty() && s.dataset != "synthetic" && root && datasets::dataset_present(s.dataset, *root)) {
      listing = datasets::list_split(s.dataset, s.split, *root);
    }
  }
  std::vector<MapScore> out;
  std::vector<datasets::ImageRecord> records_of;
  std::vector<Problems> problems_of;
  for (const auto& entry : images) {
    const MapScore& s = entry.second;  // a named reference: clang's lambdas cannot capture a structured binding
    out.push_back(s);
    Problems& p = problems_of.emplace_back();
    for (const auto& numbered : problems[entry.first]) p.push_back(numbered.second);
    const auto& listing = listings[{s.dataset, s.split}];
    const auto it = std::find_if(listing.begin(), listing.end(), [&](const auto& r) { return r.stem == s.image; });
    records_of.push_back(it != listing.end() ? *it : datasets::ImageRecord{s.dataset, s.split, s.image, {}, {}});
  }
  std::vector<std::string> errors(out.size());
  tbb::parallel_for(std::size_t{0}, out.size(), [&](std::size_t i) {
    try {
      const MapScore& s = out[i];
      const datasets::SceneMaps maps =
          source.load(records_of[i], s.grid_width, s.grid_height, image_seed(run_seed, s.dataset, s.split, s.image));
      out[i] = score_one(maps, s, problems_of[i]);
    } catch (const std::exception& e) {
      errors[i] = fmt::format("{}/{}/{}: {}", out[i].dataset, out[i].split, out[i].image, e.what());
    }
  });
  for (const std::string& e : errors) {
    if (!e.empty()) throw InputError("map scores: " + e);
  }
  return out;
}

std::vector<MapScore> score_run_maps(const fs::path& run_dir, const std::optional<fs::path>& data_root) {
  return score_run_maps(run_dir, nlohmann::json(), data_root);
}

std::vector<MapScore> score_run_maps(const fs::path& run_dir, const nlohmann::json& source_override,
                                     const std::optional<fs::path>& data_root) {
  const RunDirectory dir(run_dir);
  const auto manifest = dir.read_manifest();
  if (!manifest) throw InputError(fmt::format("{}: no manifest.json, so its maps' source is unknown", run_dir.string()));
  const nlohmann::json experiment = manifest->value("experiment", nlohmann::json::object());
  const nlohmann::json source = source_override.is_null()
                                    ? experiment.value("source", nlohmann::json{{"type", "simulated"}})
                                    : source_override;
  const std::uint64_t seed = experiment.value("seed", std::uint64_t{1});
  std::optional<fs::path> root = data_root;
  if (!root && experiment.contains("data_root") && experiment.at("data_root").is_string()) {
    root = experiment.at("data_root").get<std::string>();
  }
  return score_maps(source, seed, analysis::read_records_for_tables(dir.records().string()), root);
}

std::vector<DatasetMapScore> mean_by_dataset(const std::vector<MapScore>& scores) {
  std::map<std::pair<std::string, std::string>, DatasetMapScore> sums;
  for (const MapScore& s : scores) {
    DatasetMapScore& d = sums[{s.dataset, s.split}];
    d.dataset = s.dataset, d.split = s.split;
    ++d.images;
    d.recall += s.recall;
    d.iou_traversable += s.iou_traversable;
    d.mean_iou += s.mean_iou;
    d.mean_probability_traversable += s.mean_probability_traversable;
    d.mean_probability_blocked += s.mean_probability_blocked;
  }
  std::vector<DatasetMapScore> out;
  for (auto& [key, d] : sums) {
    const double n = static_cast<double>(d.images);
    d.recall /= n, d.iou_traversable /= n, d.mean_iou /= n;
    d.mean_probability_traversable /= n, d.mean_probability_blocked /= n;
    out.push_back(d);
  }
  return out;
}

nlohmann::json map_structure_json(const std::vector<MapScore>& scores) {
  std::map<std::string, std::vector<analysis::MapStructure>> structures;
  for (const MapScore& s : scores) structures[s.dataset + "/" + s.split].push_back(s.structure);
  nlohmann::json out = nlohmann::json::object();
  for (const DatasetMapScore& m : mean_by_dataset(scores)) {
    nlohmann::json j = analysis::to_json(analysis::summarise(structures[m.dataset + "/" + m.split]));
    j["recall"] = m.recall;
    j["iou_traversable"] = m.iou_traversable;
    j["mean_iou"] = m.mean_iou;
    j["mean_probability_traversable"] = m.mean_probability_traversable;
    j["mean_probability_blocked"] = m.mean_probability_blocked;
    out[m.dataset + "/" + m.split] = std::move(j);
  }
  return out;
}

std::string map_scores_csv(const std::vector<MapScore>& scores) {
  std::string out = std::string(kHeader) + "\n";
  for (const MapScore& s : scores) {
    out += fmt::format("{},{},{},{},{},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f}\n", s.dataset, s.split, s.image, s.grid_width,
                       s.grid_height, s.recall, s.iou_traversable, s.mean_iou, s.mean_probability_traversable,
                       s.mean_probability_blocked);
  }
  return out;
}

std::vector<MapScore> read_map_scores_csv(const fs::path& file) {
  const auto csv = core::CsvFile::read(file, kHeader, "map scores file");
  std::vector<MapScore> out;
  for (std::size_t r = 0; r < csv.rows(); ++r) {
    out.push_back({csv.text(r, 0), csv.text(r, 1), csv.text(r, 2), csv.integer(r, 3), csv.integer(r, 4), csv.number(r, 5),
                   csv.number(r, 6), csv.number(r, 7), csv.number(r, 8), csv.number(r, 9), {}});
  }
  return out;
}

}  // namespace urabench::harness
