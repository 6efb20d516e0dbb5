#include "urabench/analysis/figures/bench_scaling.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <fstream>
#include <optional>

#include "urabench/core/error.hpp"
#include "urabench/core/json_file.hpp"

namespace urabench::analysis::figures {
namespace {

struct Parsed {
  std::string family;
  double cells;
};

// "BM_X/cells:3600/real_time" -> {"BM_X/real_time", 3600}; nullopt without a cells argument.
std::optional<Parsed> parse_name(const std::string& name) {
  Parsed p{"", -1.0};
  std::size_t begin = 0;
  while (begin <= name.size()) {
    std::size_t end = name.find('/', begin);
    if (end == std::string::npos) end = name.size();
    const std::string part = name.substr(begin, end - begin);
    if (part.rfind("cells:", 0) == 0) {
      double v = 0;
      const auto r = std::from_chars(part.data() + 6, part.data() + part.size(), v);
      if (r.ec != std::errc{} || r.ptr != part.data() + part.size() || v <= 0) return std::nullopt;
      p.cells = v;
    } else {
      p.family += (p.family.empty() ? "" : "/") + part;
    }
    begin = end + 1;
  }
  if (p.cells < 0) return std::nullopt;
  return p;
}

// "BM_X/astar/600" with a counter "cells": 360000 -> {"BM_X/astar", 360000}: the size argument is
// dropped from the name, the counter says how many cells it meant.
std::optional<Parsed> from_cells_counter(const std::string& name, const nlohmann::json& b) {
  if (!b.contains("cells") || !b.at("cells").is_number() || !(b.at("cells").get<double>() > 0)) return std::nullopt;
  std::string family = name;
  const auto slash = family.rfind('/');
  if (slash != std::string::npos && slash + 1 < family.size() &&
      family.find_first_not_of("0123456789", slash + 1) == std::string::npos) {
    family.resize(slash);
  }
  return Parsed{family, b.at("cells").get<double>()};
}

double unit_seconds(const std::string& unit) {
  if (unit == "ns") return 1e-9;
  if (unit == "us") return 1e-6;
  if (unit == "ms") return 1e-3;
  if (unit == "s") return 1.0;
  throw core::InputError(fmt::format("benchmark JSON: unknown time_unit '{}'", unit));
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t m = v.size() / 2;
  return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

struct Samples {
  std::vector<double> seconds;
  std::optional<double> median_seconds;  // from a "median" aggregate
  std::map<std::string, std::vector<double>> bytes;
};

}  // namespace

std::vector<ScalingSeries> scaling_series(const nlohmann::json& document) {
  if (!document.is_object() || !document.contains("benchmarks") || !document.at("benchmarks").is_array()) {
    throw core::InputError("benchmark JSON: no 'benchmarks' array (expected --benchmark_format=json output)");
  }
  std::map<std::string, std::map<double, Samples>> by_family;
  for (const auto& b : document.at("benchmarks")) {
    try {
      const std::string run_type = b.value("run_type", "iteration");
      const std::string aggregate = b.value("aggregate_name", "");
      if (run_type == "aggregate" && aggregate != "median") continue;
      if (b.value("error_occurred", false)) continue;
      const std::string name = b.value("run_name", b.at("name").get<std::string>());
      auto parsed = parse_name(name);
      if (!parsed) parsed = from_cells_counter(name, b);
      if (!parsed) continue;
      const double seconds = b.at("real_time").get<double>() * unit_seconds(b.value("time_unit", "ns"));
      Samples& s = by_family[parsed->family][parsed->cells];
      if (run_type == "aggregate") {
        s.median_seconds = seconds;
        continue;
      }
      s.seconds.push_back(seconds);
      for (const auto& [key, value] : b.items()) {
        if (key.find("bytes") == std::string::npos || !value.is_number()) continue;
        // A per-cell counter becomes the total, so that the curve shows memory against cells.
        const bool per_cell = key.ends_with("_per_cell");
        s.bytes[per_cell ? key.substr(0, key.size() - 9) + " (per cell x cells)" : key].push_back(
            value.get<double>() * (per_cell ? parsed->cells : 1.0));
      }
    } catch (const nlohmann::json::exception& e) {
      throw core::InputError(fmt::format("benchmark JSON: malformed entry: {}", e.what()));
    }
  }
  std::vector<ScalingSeries> out;
  for (auto& [family, points] : by_family) {
    ScalingSeries s{family, {}};
    for (auto& [cells, samples] : points) {
      if (samples.seconds.empty() && !samples.median_seconds) continue;
      ScalingPoint p{cells, samples.median_seconds ? *samples.median_seconds : median(samples.seconds), {}};
      for (auto& [key, values] : samples.bytes) p.bytes[key] = median(values);
      s.points.push_back(std::move(p));
    }
    if (!s.points.empty()) out.push_back(std::move(s));
  }
  return out;
}

std::vector<ScalingSeries> read_scaling_series(const std::filesystem::path& file) {
  const auto j = core::read_json_file(file, "benchmark output");
  try {
    return scaling_series(j);
  } catch (const core::InputError& e) {
    throw core::InputError(fmt::format("{}: {}", file.string(), e.what()));
  }
}

}  // namespace urabench::analysis::figures
