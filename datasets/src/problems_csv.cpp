// Reading and writing the committed start/goal problem files (header in problems.hpp).
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <charconv>
#include <fstream>
#include <map>
#include <sstream>
#include <tuple>

#include "urabench/core/error.hpp"
#include "urabench/core/input_file.hpp"
#include "urabench/datasets/problems.hpp"

namespace urabench::datasets {
namespace {

namespace fs = std::filesystem;

constexpr std::array<std::string_view, 11> kColumns{"dataset", "split", "image", "problem", "start_x", "start_y",
                                                     "goal_x", "goal_y", "grid_width", "grid_height", "snap_distance"};

std::vector<std::string> split_fields(const std::string& line) {
  std::vector<std::string> out;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, ',')) out.push_back(field);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

std::string trim(std::string s) {
  const auto b = s.find_first_not_of(" \t\r");
  const auto e = s.find_last_not_of(" \t\r");
  return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
}

class RowReader {
 public:
  RowReader(const fs::path& file, int line, const std::vector<std::string>& fields, const std::map<std::string, std::size_t>& index)
      : file_(file), line_(line), fields_(fields), index_(index) {}

  [[noreturn]] void fail(std::string_view column, const std::string& why) const {
    throw core::InputError(fmt::format("{}:{}: field '{}': {}", file_.string(), line_, column, why));
  }
  const std::string& text(std::string_view column) const {
    const std::string& v = fields_[index_.at(std::string(column))];
    if (v.empty()) fail(column, "empty");
    return v;
  }
  int integer(std::string_view column) const {
    const std::string& v = text(column);
    int out = 0;
    const auto [ptr, ec] = std::from_chars(v.data(), v.data() + v.size(), out);
    if (ec != std::errc() || ptr != v.data() + v.size()) fail(column, fmt::format("expected an integer, got '{}'", v));
    return out;
  }
  double number(std::string_view column) const {
    const std::string& v = text(column);
    double out = 0.0;
    const auto [ptr, ec] = std::from_chars(v.data(), v.data() + v.size(), out);
    if (ec != std::errc() || ptr != v.data() + v.size() || !std::isfinite(out)) {
      fail(column, fmt::format("expected a number, got '{}'", v));
    }
    return out;
  }

 private:
  const fs::path& file_;
  int line_;
  const std::vector<std::string>& fields_;
  const std::map<std::string, std::size_t>& index_;
};

Problem parse_row(const RowReader& row) {
  Problem p;
  p.dataset = row.text("dataset");
  p.split = row.text("split");
  p.image = row.text("image");
  p.id = row.integer("problem");
  if (p.id < 0) row.fail("problem", "must be >= 0");
  p.grid_width = row.integer("grid_width");
  p.grid_height = row.integer("grid_height");
  if (p.grid_width < 1) row.fail("grid_width", "must be positive");
  if (p.grid_height < 1) row.fail("grid_height", "must be positive");
  p.start = {row.integer("start_x"), row.integer("start_y")};
  p.goal = {row.integer("goal_x"), row.integer("goal_y")};
  const auto check = [&](std::string_view cx, std::string_view cy, core::Cell c) {
    if (c.x < 0 || c.x >= p.grid_width) row.fail(cx, fmt::format("{} is outside the grid (width {})", c.x, p.grid_width));
    if (c.y < 0 || c.y >= p.grid_height) row.fail(cy, fmt::format("{} is outside the grid (height {})", c.y, p.grid_height));
  };
  check("start_x", "start_y", p.start);
  check("goal_x", "goal_y", p.goal);
  p.snap_distance = row.number("snap_distance");
  if (p.snap_distance < 0.0) row.fail("snap_distance", "must be >= 0");
  return p;
}

}  // namespace

std::vector<Problem> read_problems_csv(const fs::path& path) {
  std::ifstream in = core::open_input_file(path, std::ios::in);  // names a directory, a loop, no permission
  std::string line;
  if (!std::getline(in, line)) throw core::InputError(fmt::format("{}:1: empty file (expected a header)", path.string()));
  std::map<std::string, std::size_t> index;
  const std::vector<std::string> header = split_fields(line);
  for (std::size_t i = 0; i < header.size(); ++i) {
    const std::string name = trim(header[i]);
    if (std::find(kColumns.begin(), kColumns.end(), name) == kColumns.end()) {
      throw core::InputError(fmt::format("{}:1: unknown column '{}'", path.string(), name));
    }
    if (!index.emplace(name, i).second) throw core::InputError(fmt::format("{}:1: column '{}' appears twice", path.string(), name));
  }
  for (std::string_view c : kColumns) {
    if (!index.contains(std::string(c))) throw core::InputError(fmt::format("{}:1: missing column '{}'", path.string(), c));
  }

  std::vector<Problem> out;
  std::map<std::tuple<std::string, std::string, std::string, int>, int> first_line;
  for (int n = 2; std::getline(in, line); ++n) {
    if (trim(line).empty()) continue;
    std::vector<std::string> fields = split_fields(line);
    for (auto& f : fields) f = trim(f);
    if (fields.size() != header.size()) {
      throw core::InputError(fmt::format("{}:{}: expected {} fields, found {}", path.string(), n, header.size(), fields.size()));
    }
    Problem p = parse_row(RowReader(path, n, fields, index));
    const auto [it, inserted] = first_line.emplace(std::tuple{p.dataset, p.split, p.image, p.id}, n);
    if (!inserted) {
      throw core::InputError(fmt::format("{}:{}: field 'problem': duplicate problem {} of {}/{}/{} (first on line {})",
                                         path.string(), n, p.id, p.dataset, p.split, p.image, it->second));
    }
    out.push_back(std::move(p));
  }
  return out;
}

std::string problems_csv_text(const std::vector<Problem>& problems, const std::string& what) {
  std::ostringstream out;
  for (std::size_t i = 0; i < kColumns.size(); ++i) out << (i ? "," : "") << kColumns[i];
  out << "\n";
  for (const Problem& p : problems) {
    for (const std::string* s : {&p.dataset, &p.split, &p.image}) {
      if (s->empty() || s->find_first_of(",\"\n\r") != std::string::npos) {
        throw core::InputError(fmt::format("{}: cannot write name '{}' (empty, or has a comma, quote or newline)",
                                           what, *s));
      }
    }
    out << fmt::format("{},{},{},{},{},{},{},{},{},{},{}\n", p.dataset, p.split, p.image, p.id, p.start.x, p.start.y,
                       p.goal.x, p.goal.y, p.grid_width, p.grid_height, p.snap_distance);
  }
  return out.str();
}

void write_problems_csv(const fs::path& path, const std::vector<Problem>& problems) {
  const std::string text = problems_csv_text(problems, path.string());
  if (path.has_parent_path()) fs::create_directories(path.parent_path());
  std::ofstream file(path);
  if (!file || !(file << text)) throw core::InputError(fmt::format("{}: cannot write", path.string()));
}

}  // namespace urabench::datasets
