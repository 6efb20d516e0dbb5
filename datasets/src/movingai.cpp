// Readers of the MovingAI .map and .scen formats (contract in movingai.hpp).
#include "urabench/datasets/movingai.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <set>

#include "urabench/core/error.hpp"
#include "urabench/core/input_file.hpp"

namespace urabench::datasets::movingai {
namespace {

namespace fs = std::filesystem;
using core::InputError;

constexpr int kMaxSide = 1 << 16;  // larger than any published map; keeps W * H in 32 bits

// Reads every line of a file, without its line end ("\n" or "\r\n").
std::vector<std::string> read_lines(const fs::path& file, const char* what) {
  if (const std::string why = core::unreadable_reason(file); !why.empty()) {
    throw InputError(fmt::format("{}: {} not found or not a regular file ({})", file.string(), what, why));
  }
  std::ifstream in = core::open_input_file(file);
  std::vector<std::string> lines;
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    lines.push_back(std::move(line));
  }
  if (in.bad()) throw InputError(fmt::format("{}: read error", file.string()));
  return lines;
}

std::vector<std::string_view> split_fields(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
    if (i == line.size()) break;
    const std::size_t b = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t') ++i;
    out.push_back(line.substr(b, i - b));
  }
  return out;
}

bool is_blank(std::string_view line) {
  return std::all_of(line.begin(), line.end(), [](char c) { return c == ' ' || c == '\t'; });
}

template <class Int>
Int parse_integer(std::string_view text, const fs::path& file, int line, std::string_view field) {
  Int v{};
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || ptr != text.data() + text.size()) {
    throw InputError(fmt::format("{}:{}: {}: expected an integer, got '{}'", file.string(), line, field, text));
  }
  return v;
}

std::string printable(std::string_view s) {
  std::string out;
  for (char c : s.substr(0, 40)) {
    const auto u = static_cast<unsigned char>(c);
    out += (u >= 0x20 && u < 0x7f) ? std::string(1, c) : fmt::format("\\x{:02x}", u);
  }
  return s.size() > 40 ? out + "..." : out;
}

// The last path part of a scenario's map field, which may use either separator.
std::string_view file_name_of(std::string_view map_field) {
  const auto slash = map_field.find_last_of("/\\");
  return slash == std::string_view::npos ? map_field : map_field.substr(slash + 1);
}

}  // namespace

std::optional<Terrain> terrain_of(char c) noexcept {
  switch (c) {
    case '.':
    case 'G':
    case 'S':
      return Terrain::passable;
    case '@':
    case 'O':
    case 'T':
      return Terrain::blocked;
    case 'W':
      return Terrain::water;
    default:
      return std::nullopt;
  }
}

Map read_map(const fs::path& file) {
  const std::vector<std::string> lines = read_lines(file, "map file");
  Map map;
  map.file = file;
  std::optional<int> width, height;
  std::size_t i = 0;
  // The header: key/value lines up to the line "map".
  for (;; ++i) {
    if (i == lines.size()) throw InputError(fmt::format("{}: no 'map' line: the header never ends", file.string()));
    const int line = static_cast<int>(i) + 1;
    const auto fields = split_fields(lines[i]);
    if (fields.empty()) throw InputError(fmt::format("{}:{}: blank line in the header", file.string(), line));
    if (fields[0] == "map") {
      if (fields.size() != 1) throw InputError(fmt::format("{}:{}: 'map' takes no value", file.string(), line));
      break;
    }
    if (fields.size() != 2) {
      throw InputError(fmt::format("{}:{}: expected 'type T', 'height H', 'width W' or 'map', got '{}'",
                                   file.string(), line, printable(lines[i])));
    }
    if (fields[0] == "type") {
      if (!map.type.empty()) throw InputError(fmt::format("{}:{}: 'type' given twice", file.string(), line));
      map.type = std::string(fields[1]);
    } else if (fields[0] == "height" || fields[0] == "width") {
      auto& slot = fields[0] == "height" ? height : width;
      if (slot) throw InputError(fmt::format("{}:{}: '{}' given twice", file.string(), line, fields[0]));
      const int v = parse_integer<int>(fields[1], file, line, fields[0]);
      if (v < 1 || v > kMaxSide) {
        throw InputError(fmt::format("{}:{}: {} {}: expected 1..{}", file.string(), line, fields[0], v, kMaxSide));
      }
      slot = v;
    } else {
      throw InputError(fmt::format("{}:{}: unknown header key '{}'", file.string(), line, printable(fields[0])));
    }
  }
  if (map.type.empty()) throw InputError(fmt::format("{}: the header has no 'type' line", file.string()));
  if (!height || !width) {
    throw InputError(fmt::format("{}: the header has no '{}' line", file.string(), height ? "width" : "height"));
  }
  if (map.type != "octile") {
    throw InputError(fmt::format("{}: map type '{}': only 'octile' (8-connected) maps are supported",
                                 file.string(), printable(map.type)));
  }
  // The rows: exactly `height` of them, then nothing but blank lines. Counted before the grid is
  // allocated, so a header that lies about the size costs nothing.
  const std::size_t first_row = i + 1;
  std::size_t rows = lines.size() - first_row;
  while (rows > 0 && lines[first_row + rows - 1].empty()) --rows;
  if (rows != static_cast<std::size_t>(*height)) {
    throw InputError(fmt::format("{}: the header says height {} but {} row(s) follow the 'map' line", file.string(),
                                 *height, rows));
  }
  map.terrain = core::Grid<Terrain>(*width, *height, Terrain::blocked);
  for (int y = 0; y < *height; ++y) {
    const std::string& row = lines[first_row + static_cast<std::size_t>(y)];
    const int line = static_cast<int>(first_row) + y + 1;
    if (row.size() != static_cast<std::size_t>(*width)) {
      throw InputError(fmt::format("{}:{}: row {} has {} character(s), the header says width {}", file.string(), line, y,
                                   row.size(), *width));
    }
    for (int x = 0; x < *width; ++x) {
      const auto t = terrain_of(row[static_cast<std::size_t>(x)]);
      if (!t) {
        throw InputError(fmt::format("{}:{}: column {}: unknown terrain character '{}' (expected one of . G S @ O T W)",
                                     file.string(), line, x, printable(row.substr(static_cast<std::size_t>(x), 1))));
      }
      map.terrain[{x, y}] = *t;
    }
  }
  return map;
}

core::BinaryGrid passable_mask(const Map& map) {
  core::BinaryGrid mask(map.width(), map.height(), 0);
  const auto terrain = map.terrain.values();
  auto out = mask.values();
  for (std::size_t i = 0; i < terrain.size(); ++i) out[i] = terrain[i] == Terrain::passable ? 1 : 0;
  return mask;
}

std::vector<Scenario> read_scenarios(const fs::path& file) {
  const std::vector<std::string> lines = read_lines(file, "scenario file");
  if (lines.empty()) throw InputError(fmt::format("{}: empty scenario file (expected 'version 1')", file.string()));
  const auto version = split_fields(lines[0]);
  if (version.size() != 2 || version[0] != "version" || (version[1] != "1" && version[1] != "1.0")) {
    throw InputError(fmt::format("{}:1: expected 'version 1', got '{}'", file.string(), printable(lines[0])));
  }
  std::vector<Scenario> out;
  for (std::size_t i = 1; i < lines.size(); ++i) {
    if (is_blank(lines[i])) continue;
    const int line = static_cast<int>(i) + 1;
    const auto f = split_fields(lines[i]);
    if (f.size() != 9) {
      throw InputError(fmt::format("{}:{}: expected 9 fields (bucket, map, width, height, start x, start y, goal x, "
                                   "goal y, optimal length), got {}",
                                   file.string(), line, f.size()));
    }
    Scenario s;
    s.line = line;
    s.bucket = parse_integer<int>(f[0], file, line, "bucket");
    s.map = std::string(f[1]);
    s.map_width = parse_integer<int>(f[2], file, line, "map width");
    s.map_height = parse_integer<int>(f[3], file, line, "map height");
    s.start = {parse_integer<int>(f[4], file, line, "start x"), parse_integer<int>(f[5], file, line, "start y")};
    s.goal = {parse_integer<int>(f[6], file, line, "goal x"), parse_integer<int>(f[7], file, line, "goal y")};
    const std::string_view len = f[8];
    const auto [ptr, ec] = std::from_chars(len.data(), len.data() + len.size(), s.optimal_length);
    if (ec != std::errc() || ptr != len.data() + len.size() || !std::isfinite(s.optimal_length) ||
        s.optimal_length < 0.0) {
      throw InputError(fmt::format("{}:{}: optimal length: expected a number >= 0, got '{}'", file.string(), line,
                                   printable(len)));
    }
    const auto dot = len.find('.');
    s.optimal_decimals = dot == std::string_view::npos ? 0 : static_cast<int>(len.size() - dot - 1);
    if (s.bucket < 0) throw InputError(fmt::format("{}:{}: bucket {}: expected >= 0", file.string(), line, s.bucket));
    if (s.map_width < 1 || s.map_height < 1) {
      throw InputError(fmt::format("{}:{}: map size {}x{}: expected positive", file.string(), line, s.map_width,
                                   s.map_height));
    }
    const auto inside = [&](core::Cell c) { return c.x >= 0 && c.y >= 0 && c.x < s.map_width && c.y < s.map_height; };
    if (!inside(s.start) || !inside(s.goal)) {
      throw InputError(fmt::format("{}:{}: {} ({}, {}) lies outside the {}x{} map", file.string(), line,
                                   inside(s.start) ? "goal" : "start", inside(s.start) ? s.goal.x : s.start.x,
                                   inside(s.start) ? s.goal.y : s.start.y, s.map_width, s.map_height));
    }
    out.push_back(std::move(s));
  }
  return out;
}

void check_scenario(const Scenario& s, const Map& map, const fs::path& scenario_file) {
  const std::string map_name = map.file.filename().string();
  if (file_name_of(s.map) != map_name) {
    throw InputError(fmt::format("{}:{}: the scenario is for map '{}', not {}", scenario_file.string(), s.line,
                                 printable(s.map), map.file.string()));
  }
  if (s.map_width != map.width() || s.map_height != map.height()) {
    throw InputError(fmt::format("{}:{}: the scenario says the map is {}x{} but {} is {}x{}", scenario_file.string(),
                                 s.line, s.map_width, s.map_height, map_name, map.width(), map.height()));
  }
  for (const auto& [what, c] : {std::pair{"start", s.start}, std::pair{"goal", s.goal}}) {
    const Terrain t = map.terrain[c];
    if (t == Terrain::blocked) {
      throw InputError(fmt::format("{}:{}: the {} ({}, {}) is on a blocked cell of {}", scenario_file.string(), s.line,
                                   what, c.x, c.y, map_name));
    }
    if (t == Terrain::water) {
      throw InputError(fmt::format("{}:{}: the {} ({}, {}) is on water in {}: urabench plans on per-cell "
                                   "passability, where water (entered only from water) is blocked",
                                   scenario_file.string(), s.line, what, c.x, c.y, map_name));
    }
  }
}

double optimal_length_tolerance(const Scenario& s) {
  // The published files write 8 decimals, or 6 significant digits with trailing zeros dropped
  // ("3.41421", "4786"): a value is exact to at least 6 significant digits either way.
  const double magnitude = std::floor(std::log10(std::max(s.optimal_length, 1.0)));
  const int decimals = std::max(s.optimal_decimals, static_cast<int>(5.0 - magnitude));
  const double written = 0.5 * std::pow(10.0, -std::clamp(decimals, 0, 15));
  return written + 1e-7 * (s.optimal_length + 1.0) + 1e-9;
}

std::vector<MapScenarios> list_benchmark(const fs::path& folder_or_scen) {
  std::error_code ec;
  std::vector<MapScenarios> out;
  if (fs::is_regular_file(folder_or_scen, ec)) {
    if (folder_or_scen.extension() != ".scen") {
      throw InputError(fmt::format("{}: expected a folder of .map/.map.scen pairs or one .scen file",
                                   folder_or_scen.string()));
    }
    const auto scenarios = read_scenarios(folder_or_scen);
    if (scenarios.empty()) throw InputError(fmt::format("{}: no scenarios", folder_or_scen.string()));
    std::set<std::string> names;
    for (const auto& s : scenarios) names.insert(std::string(file_name_of(s.map)));
    if (names.size() != 1) {
      throw InputError(fmt::format("{}: scenarios for {} different maps; one .scen file must name one map",
                                   folder_or_scen.string(), names.size()));
    }
    const fs::path map_file = folder_or_scen.parent_path() / *names.begin();
    if (!fs::is_regular_file(map_file, ec)) {
      throw InputError(fmt::format("{}: its map {} is not beside it", folder_or_scen.string(), map_file.string()));
    }
    out.push_back({map_file.stem().string(), map_file, folder_or_scen});
    return out;
  }
  if (!fs::is_directory(folder_or_scen, ec)) {
    throw InputError(fmt::format("{}: no such folder or .scen file", folder_or_scen.string()));
  }
  std::error_code list_ec;
  for (const auto& entry : fs::directory_iterator(folder_or_scen, list_ec)) {
    const fs::path p = entry.path();
    if (p.extension() != ".map" || !entry.is_regular_file(ec)) continue;
    fs::path scen = p;
    scen += ".scen";
    if (!fs::is_regular_file(scen, ec)) continue;  // a map without scenarios poses no problem
    out.push_back({p.stem().string(), p, scen});
  }
  if (list_ec) throw InputError(fmt::format("{}: cannot list: {}", folder_or_scen.string(), list_ec.message()));
  if (out.empty()) {
    throw InputError(fmt::format("{}: no X.map beside X.map.scen in this folder", folder_or_scen.string()));
  }
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.stem < b.stem; });
  return out;
}

BucketRange parse_buckets(const std::string& text, const std::string& what) {
  if (text == "all") return {};
  const auto dash = text.find('-');
  const auto number = [&](std::string_view t) {
    int v = -1;
    const auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    if (t.empty() || ec != std::errc() || ptr != t.data() + t.size() || v < 0) {
      throw InputError(fmt::format("{}: buckets '{}': expected \"all\", \"B\" or \"B1-B2\" with 0 <= B1 <= B2", what,
                                   text));
    }
    return v;
  };
  const std::string_view s = text;
  BucketRange r;
  r.first = number(s.substr(0, dash));
  r.last = dash == std::string::npos ? r.first : number(s.substr(dash + 1));
  if (r.last < r.first) {
    throw InputError(fmt::format("{}: buckets '{}': the range is empty (B1 > B2)", what, text));
  }
  return r;
}

}  // namespace urabench::datasets::movingai
