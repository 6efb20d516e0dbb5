// `urabench compare BASELINE CURRENT`: the CI performance regression gate on two Google Benchmark
// JSON files (--benchmark_format=json or --benchmark_out). Two checks per benchmark:
//  - deterministic counters (expanded, generated, cost, replans, ...) must equal the baseline's;
//  - times are ratios to a reference benchmark of the same file (BM_Reference), so a slower or
//    busier machine does not fail; a ratio more than --tolerance above the baseline's fails.
// With repetitions the median aggregate is used, else the median of the iteration rows.
// Exit status: 0 pass, 1 regression, 2 bad input.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <memory>
#include <regex>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "urabench/core/error.hpp"
#include "urabench/core/input_file.hpp"
#include "urabench/core/json_file.hpp"
#include "urabench/harness/commands.hpp"

namespace urabench::harness {
namespace {

struct CompareOptions {
  std::string baseline, current;
  std::string reference = "BM_Reference";
  double tolerance = 0.25;
  std::string counters = "expanded,generated,cost,replans,reached,problems,tree_size,steps,tree_resets";
  std::string filter;  // regex on names; empty: all
};

struct Run {
  double cpu_ns = 0.0;
  std::map<std::string, double> counters;
};

double to_ns(double t, const std::string& unit, const std::string& file) {
  if (unit == "ns") return t;
  if (unit == "us") return t * 1e3;
  if (unit == "ms") return t * 1e6;
  if (unit == "s") return t * 1e9;
  throw core::InputError(fmt::format("{}: unknown time_unit '{}'", file, unit));
}

// Every field the comparison reads, typed: a NaN or a string time is named, not an internal error.
void check_entry(const nlohmann::json& b, const std::string& file) {
  if (!b.is_object() || !b.contains("name") || !b.contains("cpu_time") || !b.contains("time_unit")) {
    throw core::InputError(fmt::format("{}: a benchmark entry lacks name, cpu_time or time_unit", file));
  }
  if (!b["name"].is_string()) throw core::InputError(fmt::format("{}: a benchmark name is not a string ({})", file, b["name"].dump()));
  const std::string name = b["name"].get<std::string>();
  for (const char* key : {"run_name", "run_type", "aggregate_name", "time_unit", "error_message"}) {
    if (b.contains(key) && !b[key].is_string()) {
      throw core::InputError(fmt::format("{}: benchmark {}: '{}' is not a string ({})", file, name, key, b[key].dump()));
    }
  }
  if (b.contains("error_occurred") && !b["error_occurred"].is_boolean()) {
    throw core::InputError(fmt::format("{}: benchmark {}: 'error_occurred' is not true or false", file, name));
  }
  // A median aggregate or an iteration row is timed; "cv" (and other) aggregates may hold NaN.
  const bool timed = b.value("run_type", std::string("iteration")) != "aggregate" ||
                     b.value("aggregate_name", std::string()) == "median";
  const auto& t = b["cpu_time"];
  if (timed && (!t.is_number() || !std::isfinite(t.get<double>()) || t.get<double>() < 0.0)) {
    throw core::InputError(fmt::format("{}: benchmark {}: cpu_time must be a finite number >= 0, got {}", file, name,
                                       t.is_null() ? std::string("NaN or inf") : t.dump()));
  }
}

// run_name -> median CPU time and the counters of that row.
std::map<std::string, Run> read_runs(const std::string& file, const std::set<std::string>& counter_names) {
  const std::string text = core::read_input_file(file);
  if (text.find_first_not_of(" \t\r\n") == std::string::npos) throw core::InputError(fmt::format("{}: empty file", file));
  // Google Benchmark writes NaN / inf (a "cv" aggregate of a zero counter), which JSON lacks.
  static const std::regex non_finite(R"(:\s*-?(NaN|nan|inf|Infinity)\b)");
  const nlohmann::json j = core::parse_json(std::regex_replace(text, non_finite, ": null"), file, "benchmark output");
  if (!j.contains("benchmarks") || !j["benchmarks"].is_array()) {
    throw core::InputError(fmt::format("{}: no \"benchmarks\" array (run with --benchmark_format=json)", file));
  }
  std::map<std::string, std::vector<const nlohmann::json*>> iterations;
  std::map<std::string, const nlohmann::json*> medians;
  for (const auto& b : j["benchmarks"]) {
    check_entry(b, file);
    if (b.value("error_occurred", false)) {
      throw core::InputError(fmt::format("{}: benchmark {} failed: {}", file, b["name"].get<std::string>(),
                                         b.value("error_message", std::string{})));
    }
    const std::string run = b.value("run_name", b["name"].get<std::string>());
    const std::string type = b.value("run_type", std::string("iteration"));
    if (type == "aggregate") {
      if (b.value("aggregate_name", std::string{}) == "median") medians[run] = &b;
    } else {
      iterations[run].push_back(&b);
    }
  }
  std::map<std::string, Run> runs;
  const auto counters_of = [&](const nlohmann::json& b) {
    std::map<std::string, double> c;
    for (const auto& name : counter_names) {
      if (b.contains(name) && b[name].is_number()) c[name] = b[name].get<double>();
    }
    return c;
  };
  for (const auto& [run, median] : medians) iterations[run];  // aggregates-only reports have no iteration rows
  for (auto& [run, rows] : iterations) {
    Run r;
    if (const auto m = medians.find(run); m != medians.end()) {
      r.cpu_ns = to_ns(m->second->at("cpu_time").get<double>(), m->second->at("time_unit"), file);
      r.counters = counters_of(*m->second);
    } else {
      std::vector<double> t;
      for (const auto* b : rows) t.push_back(to_ns(b->at("cpu_time").get<double>(), b->at("time_unit"), file));
      std::sort(t.begin(), t.end());
      r.cpu_ns = t.size() % 2 ? t[t.size() / 2] : 0.5 * (t[t.size() / 2 - 1] + t[t.size() / 2]);
      r.counters = counters_of(*rows.front());
    }
    runs[run] = std::move(r);
  }
  return runs;
}

// Counters are integers or sums of path costs that JSON prints with limited digits.
bool same_counter(double a, double b) { return a == b || std::abs(a - b) <= 1e-9 * std::max(std::abs(a), std::abs(b)); }

int compare(const CompareOptions& o) {
  if (!(o.tolerance >= 0.0)) throw core::InputError("--tolerance must be >= 0");
  std::set<std::string> counter_names;
  std::stringstream list(o.counters);
  for (std::string c; std::getline(list, c, ',');) {
    if (!c.empty()) counter_names.insert(c);
  }
  const auto base = read_runs(o.baseline, counter_names);
  const auto cur = read_runs(o.current, counter_names);
  const auto ref_b = base.find(o.reference), ref_c = cur.find(o.reference);
  if (ref_b == base.end() || ref_c == cur.end() || ref_b->second.cpu_ns <= 0 || ref_c->second.cpu_ns <= 0) {
    throw core::InputError(fmt::format("reference benchmark '{}' missing from {}", o.reference,
                                       ref_b == base.end() || ref_b->second.cpu_ns <= 0 ? o.baseline : o.current));
  }
  std::optional<std::regex> filter;
  if (!o.filter.empty()) {
    try {
      filter.emplace(o.filter);
    } catch (const std::regex_error& e) {
      throw core::InputError(fmt::format("--filter '{}': not a valid regular expression ({})", o.filter, e.what()));
    }
    // A filter that selects nothing would check nothing and pass: a typo must not pass the gate.
    const bool any = std::any_of(base.begin(), base.end(), [&](const auto& kv) {
      return kv.first != o.reference && std::regex_search(kv.first, *filter);
    });
    if (!any) {
      throw core::InputError(fmt::format("--filter '{}' matches no benchmark of {} (besides the reference)", o.filter,
                                         o.baseline));
    }
  }
  int failures = 0;
  if (std::none_of(base.begin(), base.end(), [&](const auto& kv) { return kv.first != o.reference; })) {
    throw core::InputError(fmt::format("{}: no benchmark besides the reference '{}' to compare", o.baseline, o.reference));
  }
  fmt::print("reference {}: {:.3f} ms (baseline) -> {:.3f} ms (current); tolerance +{:.0f}%\n", o.reference,
             ref_b->second.cpu_ns * 1e-6, ref_c->second.cpu_ns * 1e-6, 100.0 * o.tolerance);
  fmt::print("{:<52} {:>10} {:>10} {:>8}  {}\n", "benchmark", "base/ref", "cur/ref", "change", "verdict");
  for (const auto& [name, b] : base) {
    if (name == o.reference || (filter && !std::regex_search(name, *filter))) continue;
    const auto it = cur.find(name);
    if (it == cur.end()) {
      fmt::print("{:<52} {:>10} {:>10} {:>8}  FAIL: missing from the current run\n", name, "", "", "");
      ++failures;
      continue;
    }
    const Run& c = it->second;
    const double rb = b.cpu_ns / ref_b->second.cpu_ns, rc = c.cpu_ns / ref_c->second.cpu_ns;
    const double change = rc / rb - 1.0;
    std::vector<std::string> problems;
    if (change > o.tolerance) problems.push_back(fmt::format("slower by {:.0f}%", 100.0 * change));
    for (const auto& [counter, value] : b.counters) {
      const auto cv = c.counters.find(counter);
      if (cv == c.counters.end()) {
        problems.push_back(fmt::format("counter {} missing", counter));
      } else if (!same_counter(value, cv->second)) {
        problems.push_back(fmt::format("{} {} -> {}", counter, value, cv->second));
      }
    }
    for (const auto& [counter, value] : c.counters) {
      if (!b.counters.contains(counter)) problems.push_back(fmt::format("new counter {} = {}", counter, value));
    }
    std::string verdict = "ok";
    if (!problems.empty()) {
      ++failures;
      verdict = "FAIL: ";
      for (std::size_t i = 0; i < problems.size(); ++i) verdict += (i ? "; " : "") + problems[i];
    }
    fmt::print("{:<52} {:>10.4f} {:>10.4f} {:>+7.1f}%  {}\n", name, rb, rc, 100.0 * change, verdict);
  }
  for (const auto& [name, c] : cur) {
    if (!base.contains(name) && (!filter || std::regex_search(name, *filter))) {
      fmt::print("{:<52} {:>10} {:>10.4f} {:>8}  new (not in the baseline)\n", name, "",
                 c.cpu_ns / ref_c->second.cpu_ns, "");
    }
  }
  fmt::print("{}: {} regression(s)\n", failures ? "FAIL" : "PASS", failures);
  return failures ? 1 : 0;
}

}  // namespace

void add_compare_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<CompareOptions>();
  CLI::App* cmd = app.add_subcommand(
      "compare", "Compare two Google Benchmark JSON files: counters exactly, times as ratios to a reference");
  cmd->add_option("baseline", o->baseline, "baseline JSON (e.g. results/baselines/perf-gate.json)")->required();
  cmd->add_option("current", o->current, "JSON of the run to check")->required();
  cmd->add_option("--reference", o->reference, "benchmark whose time every other time is divided by")
      ->default_val(o->reference);
  cmd->add_option("--tolerance", o->tolerance, "allowed slowdown of a time ratio (0.25: 25%)")->default_val(o->tolerance);
  cmd->add_option("--counters", o->counters, "comma-separated deterministic counters compared exactly")
      ->default_val(o->counters);
  cmd->add_option("--filter", o->filter, "only benchmarks whose name matches this regex");
  cmd->callback([o, &exit_code] { exit_code = compare(*o); });
}

}  // namespace urabench::harness
